"""The report's statistics from training traces (scripts/reproduce_paper.py), on hand-made traces."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))
import reproduce_paper as rp  # noqa: E402

DQ = math.radians(0.015)


def trace(choices, lag, effect, noise=0.0, seed=0, err0=20.0):
    """Return monitor training-trace rows of a plant with a delayed response.

    A choice (joint, dir) lowers the error by effect[joint] N per -dq, seen `lag` steps later;
    z = previous error - this error (eq. 11), df_bal = 0 so error = -df.
    """
    rng = np.random.default_rng(seed)
    err, rows, jc = err0, [], np.zeros(8)
    pending = [0.0] * lag
    prev = None
    for j, d in choices:
        pending.append(-d * effect.get(j, 0.0) if j else 0.0)
        err -= pending.pop(0)
        reading = err + (rng.normal(0.0, noise) if noise else 0.0)
        if j:
            jc[list(rp.NEURON_JOINTS[j])] += d * DQ
        rows.append({"df": -reading, "df_bal": 0.0, "z": 0.0 if prev is None else prev - reading,
                     "joint": j, "direction": d, "joint_change": jc.tolist(), "w": [0.0, 0.0, 0.0],
                     "converged": abs(reading) < 1.0})
        prev = reading
    return rows


def test_z_lag_fit_finds_where_a_choice_is_rewarded():
    rng = np.random.default_rng(1)
    choices = [(int(rng.integers(1, 3)), int(rng.choice([-1, 1]))) for _ in range(3000)]
    for lag in (1, 3):
        st = rp._trace_stats(trace(choices, lag, {1: 0.1, 2: 0.2}, noise=0.3, err0=200.0))
        fit = rp.z_lag_fit([st])
        for j, eff in ((1, 0.1), (2, 0.2)):
            got = [-c for c, _ in fit[j]]          # signed reward per -dq choice at lags 1..4
            se = [s for _, s in fit[j]]
            assert got[lag - 1] == pytest.approx(eff, abs=4 * se[lag - 1])
            assert all(abs(g) < 4 * s for i, (g, s) in enumerate(zip(got, se)) if i != lag - 1)
            assert 0.005 < se[0] < 0.03


def test_trace_stats_first_move_commit_and_paper_rule_step():
    # 100 alternating choices (hip, ankle, each +dq and -dq in turn: no net move), then 300 ankle -dq:
    # the ankle is 0.5 deg (34 dq) from its start at step 100 + 34; the error 20 N falls by 0.1 N a
    # step from step 101 and is within eps (1 N) after 191 ankle steps. From step i on the ankle takes
    # (100 - i) / 2 + 300 of 400 - i choices: 90 % from i = 25, the 26th step.
    choices = [(1 + i % 2, 1 - 2 * (i % 4 < 2)) for i in range(100)] + [(2, -1)] * 300
    st = rp._trace_stats(trace(choices, 1, {1: 0.0, 2: 0.1}))
    assert st["commit_step"] == 26
    assert st["first_move_step"] == 100 + 34
    assert st["first_within_eps"] == 100 + 191
    assert st["joints_moved"] == [2]
    assert st["z"]["2-"][2] == 300 - 1 + 25           # rewards that followed a left-ankle -dq choice
