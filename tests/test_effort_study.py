"""The ankle-roll effort as a lateral centre-of-pressure sensor (scripts/climb_trace.py --record, effort_study.py).

docs/climb.md "The ankle-roll effort as a lateral sensor" rests on these: the
lateral COP and COG distances of the trace, the three-point estimate from the
effort and the gauges, and the level-ground fit of the stance ankle-roll
effort on load x lateral COP.
"""
import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _script(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


trace = _script("climb_trace")
study = _script("effort_study")


def _feet(slope_y=0.0):
    """(6, 2) (along, y) contact places: feet 0.17 m apart, third points 70 mm medial, a quarter L back."""
    left = [(0.10, 0.085), (-0.10, 0.085), (-0.05, 0.015)]
    right = [(0.10, -0.085), (-0.10, -0.085), (-0.05, -0.015)]
    return np.array(left + right) + np.array([0.0, slope_y])


def test_lateral_cop_and_cog_are_medial_positive_for_both_feet():
    along = _feet()
    forces = np.array([30.0, 50.0, 20.0, 10.0, 10.0, 0.0])
    cop, cogm = trace.lateral(along, forces, np.array([0.0, 0.075]))
    assert cop[0] == pytest.approx(20.0 * 0.070 / 100.0)     # third point's share x its 70 mm
    assert cop[1] == pytest.approx(0.0)                      # toe and heel only: on the line
    assert cogm[0] == pytest.approx(0.010)                   # 10 mm medial of the left line
    assert cogm[1] == pytest.approx(0.160)                   # and 160 mm medial of the right one
    # a COG outside the left foot (lateral of its toe-heel line) reads negative
    assert trace.lateral(along, forces, np.array([0.0, 0.095]))[1][0] == pytest.approx(-0.010)
    # a foot without load has no centre of pressure
    assert np.isnan(trace.lateral(along, np.array([0, 0, 0, 40.0, 40.0, 5.0]), np.zeros(2))[0][0])


def test_three_points_inverts_the_lever_rule_and_the_effort():
    a, b, back, medial = 0.8, 0.35, 0.25, 0.07
    toe, heel, third = np.array([0.0, 40.0]), np.array([13.6, 30.0]), np.array([76.7, 10.0])
    share = 0.5 - back
    gauges = np.array([toe[0] + share * third[0], heel[0] + (1 - share) * third[0],
                       toe[1] + share * third[1], heel[1] + (1 - share) * third[1]])
    eroll = a * third * medial + b
    d = {"gauges": np.tile(gauges, (5, 1)), "eroll": np.tile(eroll, (5, 1)),
         "third_point_back": back, "third_point_medial": medial}
    e = study.three_points(d, np.arange(5), a, b)
    np.testing.assert_allclose(e["third"], third)
    np.testing.assert_allclose(e["toe"], toe, atol=1e-12)
    np.testing.assert_allclose(e["heel"], heel)
    np.testing.assert_allclose(e["cop"], 1000 * medial * third / (toe + heel + third))


@pytest.mark.slow
def test_level_stance_ankle_roll_effort_measures_the_lateral_cop(tmp_path):
    # two level steps, every tick recorded, the narrow robot (sessions 1-20; the lateral reflex's fit is
    # its): in single support the stance ankle-roll effort is 0.80 x load x lateral COP + 0.34 N m (27
    # level steps: residual 0.18 N m, correlation 0.96)
    f = tmp_path / "level.npz"
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "climb_trace.py"), "--slope", "0", "--seed", "0",
                        "--steps", "3", "--record", str(f),
                        "--params", str(ROOT / "ros2_ws/src/sd2_sim/config/foot_narrow.yaml")],
                       capture_output=True, text=True, timeout=280, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    d = study.load(str(f))
    assert not bool(d["fell"])
    a, b, res, corr = study.fit([d])
    assert 0.7 < a < 0.9
    assert 0.2 < b < 0.5
    assert res < 0.3 and corr > 0.9
    # the effort and the gauges give the single-support lateral COP within a few mm of the truth
    errs = []
    for step, phase, idx in study.phase_ends(d):
        if step >= 1 and phase in (2, 3, 6, 7):
            foot = study.STANCE[phase]
            errs.append(study.three_points(d, idx, a, b)["cop"][foot] - 1000 * np.nanmean(d["cop"][idx, foot]))
    # measured with the landing rule's level band (session 15), seeds 0/1/2: rms 2.6/2.3/2.3 mm, largest 5.8/4.4/3.6
    # (before it, seed 0: rms 1.5, largest 3.0); the effort itself fits as before (a 0.80-0.81, corr 0.96)
    assert len(errs) == 8
    assert np.sqrt(np.mean(np.square(errs))) < 3.0 and np.max(np.abs(errs)) < 6.5, errs
