"""A fresh noise seed per round, derived from the run's seed (sd2_common.params.round_seed)."""
from __future__ import annotations

import numpy as np
import pytest

from sd2_bringup.batch import run_scenario
from sd2_bringup.scenarios import episodes, scenario_args
from sd2_learning.config import au_from_params
from sd2_sim.config import sim_setup
from sd2_common.params import SEED_STREAMS, round_seed


def test_round_seed_is_a_fixed_function_of_seed_round_and_stream():
    seeds = {(s, r, st): round_seed(s, r, st) for s in (0, 1, 11) for r in (1, 2, 3, 5) for st in SEED_STREAMS}
    assert len(set(seeds.values())) == len(seeds)           # no two rounds or streams share a seed
    assert all(0 <= v < 2**31 for v in seeds.values())      # fits the parameters' range
    assert round_seed(11, 3, "sim_node") == round_seed(11, 3, "sim_node")
    # The rule as documented: SeedSequence([seed, round, stream index]), first word, 31 bits.
    want = int(np.random.SeedSequence([11, 3, SEED_STREAMS.index("sim_node")]).generate_state(1)[0] & 0x7FFFFFFF)
    assert round_seed(11, 3, "sim_node") == want


def test_static_scenario_gives_each_round_its_own_sim_and_au_streams(tmp_path):
    eps = list(episodes(scenario_args("static", slope=3.0, rounds=3, seed=4), tmp_path))
    sim = [sim_setup(ep.params["sim_node"]).seed for ep in eps]
    au = [ep.params["adaptive_unit"] for ep in eps]
    assert [ep.params["sim_node"]["round"] for ep in eps] == [1, 2, 3]
    assert [p["round"] for p in au] == [1, 2, 3] and all(p["seed"] == 4 for p in au)
    # The adaptive unit of round 1 draws from round_seed(4, 1, "adaptive_unit").
    drv = au_from_params(au[0])[1]
    ref = np.random.Generator(np.random.PCG64(round_seed(4, 1, "adaptive_unit")))
    assert drv.au._rng.bit_generator.state == ref.bit_generator.state
    assert sim == [round_seed(4, r, "sim_node") for r in (1, 2, 3)]
    assert len(set(sim)) == 3


def _two_rounds(tmp_path, seed):
    tmp_path.mkdir(parents=True, exist_ok=True)
    a = scenario_args("static", slope=3.0, rounds=2, seed=seed)
    eps = list(episodes(a, tmp_path))
    for ep in eps:
        ep.params["adaptive_unit"]["max_training_steps"] = 20
    res = run_scenario(eps, record=True)
    return [r.trace["gauges"] for r in res], [r.monitor.training_trace for r in res]


@pytest.mark.slow
def test_rounds_differ_and_the_same_seed_gives_the_same_bits(tmp_path):
    g1, t1 = _two_rounds(tmp_path / "a", seed=9)
    g2, t2 = _two_rounds(tmp_path / "b", seed=9)
    assert len(g1) == 2 and min(len(g) for g in g1) > 500
    n = min(len(g1[0]), len(g1[1]))
    # Round 2 reads different sensor noise from round 1 (the same robot, placed the same way).
    assert np.mean(g1[0][:n] != g1[1][:n]) > 0.5
    # Same seed, same bits: every gauge reading and every training decision.
    for a, b in zip(g1, g2):
        assert np.array_equal(a, b)
    for a, b in zip(t1, t2):
        assert [x["z"] for x in a] == [x["z"] for x in b]
        assert [x["joint"] for x in a] == [x["joint"] for x in b]
