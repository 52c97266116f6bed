"""The mid-length foot, a model variant (docs/climb.md "The mid-length foot").

Its parameter overlay (sd2_sim/config/foot_midlength.yaml) puts the third
contact point at mid-length and loads the gait designed for it. Checked: the
gait file is what the design makes; on 7 deg its level gait alone falls
before PP2 and static learning's approach trains PP1 first; a uniform -3 deg
climb restores X/L and every ground-truth margin to >= 0.8 of level (with
the default foot the same climb does not: tests/test_climb_stack.py, xfail).
"""
from pathlib import Path

import numpy as np
import pytest
import yaml

from sd2_bringup import gait_design as dg
from sd2_bringup.batch import run_episode, run_planned_episode, run_scenario
from sd2_bringup.scenarios import episodes, scenario_args
from sd2_control.config import load_gait

ROOT = Path(__file__).resolve().parents[1]
OVERLAY = ROOT / "ros2_ws" / "src" / "sd2_sim" / "config" / "foot_midlength.yaml"
GAIT = ROOT / "ros2_ws" / "src" / "sd2_control" / "config" / "gait_level_midlength.yaml"


def _run(tmp_path, scenario, **kw):
    (ep,) = list(episodes(scenario_args(scenario, params=str(OVERLAY), **kw), tmp_path))
    return run_planned_episode(ep)


def test_the_overlay_loads_the_designed_midlength_gait():
    over = yaml.safe_load(OVERLAY.read_text())
    assert over["sim_node"]["ros__parameters"]["third_point_back"] == 0.0
    for node in ("gait_memory", "adaptive_unit"):
        assert ROOT / over[node]["ros__parameters"]["gait_file"] == GAIT
    sim, targets, _, path = dg.FOOT_VARIANTS["midlength"]
    assert path == GAIT
    assert sim == {"third_point_back": 0.0, "sole_plate_contact": False, "toe_outward": 0.0, "heel_outward": 0.0}
    gait = load_gait(str(GAIT))
    np.testing.assert_allclose(dg.foot_gait("midlength").pps, gait.pps, atol=1e-9)
    assert gait.x_over_l_level is not None and gait.support_margin_level_m is not None
    # wider single-support margins than the narrow foot's level gait (PP1, PP2), on which it was measured
    narrow = load_gait(str(ROOT / "ros2_ws" / "src" / "sd2_control" / "config" / "gait_level_narrow.yaml"))
    mid, narrow = (np.asarray(g.support_margin_level_m)[[1, 2]] for g in (gait, narrow))
    assert np.all(mid > 1.5 * narrow), (mid, narrow)


@pytest.mark.slow
def test_on_7_degrees_the_approach_trains_pp1_before_the_held_pp2(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)          # the overlay's gait files are relative to the project root
    alone = run_episode({**dg.episode_params(str(GAIT), 7.0, hold_pp=2, sim=dg.FOOT_VARIANTS["midlength"][0])},
                        max_ticks=500 + 180).summary
    assert alone["fell"] and alone["cog_x_over_l_by_pp"][2] is None      # never reached PP2
    s = _run(tmp_path, "static", slope=7.0, pp=2, rounds=1, seed=11).summary
    assert not s["fell"], s["fall_reason"]
    r1, r2 = s["rounds"]
    assert r1["pp"] == 1 and r1["converged"] and r1["cog_x_over_l_start"] < 0.7     # 0.4 off the level 0.99
    assert abs(r1["cog_x_over_l_end"] - 1.0) < 0.05
    assert r2["pp"] == 2 and r2["converged"] and abs(r2["cog_x_over_l_end"] - 1.1) < 0.05


@pytest.mark.slow
def test_a_uniform_minus_3_deg_climb_restores_x_over_l_and_the_margins(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    a = scenario_args("climb", slope=-3.0, steps=3, seed=1, course_start=-1.0, params=str(OVERLAY))
    s = run_scenario(list(episodes(a, tmp_path)))[-1].summary
    assert not s["fell"] and s["steps_completed"] >= 3
    assert s["rounds"] and all(r["converged"] for r in s["rounds"])
    ref, last = s["reference_x_over_l_by_pp"], s["cog_x_over_l_by_step"][-1]
    assert all(abs(x - r) < 0.08 for x, r in zip(last, ref)), (last, ref)
    assert min(s["support_margin_ratio_by_pp"]) >= 0.8, s["support_margin_ratio_by_pp"]
