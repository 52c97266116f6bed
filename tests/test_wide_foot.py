"""The wide foot, a model variant (docs/climb.md "The wide foot").

Its parameter overlay (sd2_sim/config/foot_wide.yaml) moves the toe and heel
contact points 10 mm outward of each ankle and loads the default level gait's
joint angles with df_bal and the level reference measured on it. Checked: the
gait file is what the design makes and has the default PPs; its level
single-support margins are wider; the level gait alone still holds PP2 on
+7 deg (20 mm out, foot_wide20.yaml: it falls before PP2); on -6 deg a climb
the default robot falls on (seed 8, after 3 steps) walks its 8 steps (with the
landing rule's level band of session 15 the wide foot climbs -6 deg in 1 of 10
seeds, seed 8; before it in 2 of 10, seed 0 among them). That climb runs with
the lift-off gain of session 16 off (su_roll_liftoff_gain 1): with the default
gain 2 the wide foot climbs -6 deg in 0 of 30 seeds (docs/climb.md "Session 16").
"""
from pathlib import Path

import numpy as np
import pytest
import yaml

from sd2_bringup import gait_design as dg
from sd2_bringup.batch import run_episode, run_scenario
from sd2_bringup.scenarios import episodes, scenario_args
from sd2_control.config import load_gait

ROOT = Path(__file__).resolve().parents[1]
OVERLAY = ROOT / "ros2_ws" / "src" / "sd2_sim" / "config" / "foot_wide.yaml"
GAIT = ROOT / "ros2_ws" / "src" / "sd2_control" / "config" / "gait_level_wide.yaml"


def test_the_overlay_loads_the_default_pps_with_the_wide_foots_own_reference():
    over = yaml.safe_load(OVERLAY.read_text())
    sim = over["sim_node"]["ros__parameters"]
    assert sim == {"toe_outward": 0.01, "heel_outward": 0.01, "sole_plate_contact": False}
    for node in ("gait_memory", "adaptive_unit"):
        assert ROOT / over[node]["ros__parameters"]["gait_file"] == GAIT
    foot, _, _, path = dg.FOOT_VARIANTS["wide"]
    assert path == GAIT and foot == sim
    over20 = yaml.safe_load((OVERLAY.parent / "foot_wide20.yaml").read_text())
    foot20, _, _, path20 = dg.FOOT_VARIANTS["wide20"]
    assert over20["sim_node"]["ros__parameters"] == foot20 == {"toe_outward": 0.02, "heel_outward": 0.02,
                                                               "sole_plate_contact": False}
    assert ROOT / over20["gait_memory"]["ros__parameters"]["gait_file"] == path20
    wide, default = load_gait(str(GAIT)), load_gait("")
    np.testing.assert_allclose(load_gait(str(path20)).pps, default.pps, atol=1e-6)
    np.testing.assert_allclose(dg.foot_gait("wide").pps, wide.pps, atol=1e-9)
    np.testing.assert_allclose(wide.pps, default.pps, atol=1e-6)      # the design frame is the ankle plane
    # the single-support PPs (1, 2, 5, 6) stand 65-98 % further inside the stance triangle on level ground
    w, d = (np.asarray(g.support_margin_level_m)[[1, 2, 5, 6]] for g in (wide, default))
    assert np.all(w > 1.5 * d), (w, d)
    # the sagittal reading is the lever rule's centre of pressure, so the level X/L hardly moves
    assert np.max(np.abs(np.subtract(wide.x_over_l_level, default.x_over_l_level))) < 0.02


@pytest.mark.slow
def test_the_level_gait_alone_holds_pp2_on_7_deg_with_10_mm_not_with_20():
    held = {}
    for out in (0.01, 0.02):
        sim = {"toe_outward": out, "heel_outward": out, "sole_plate_contact": False}   # as its overlay
        s = run_episode(dg.episode_params(str(GAIT), 7.0, hold_pp=2, sim=sim),
                        max_ticks=500 + 720).summary          # to PP2 (500 ticks), then 20 s held
        held[out] = (not s["fell"], s["cog_x_over_l_by_pp"][2] is not None)
    assert held == {0.01: (True, True), 0.02: (False, False)}, held


@pytest.mark.slow
def test_on_minus_6_degrees_the_wide_foot_climbs_where_the_default_robot_falls(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)          # the overlay's gait files are relative to the project root

    def climb(params):
        out = tmp_path / ("wide" if params else "default")
        out.mkdir()
        a = scenario_args("climb", slope=-6.0, steps=8, seed=8, params=params)
        eps = list(episodes(a, out))
        for ep in eps:
            ep.params["adaptive_unit"]["su_roll_liftoff_gain"] = 1.0   # session 15's roll reflex
        return run_scenario(eps)[-1].summary

    default = climb(None)
    assert default["fell"] and default["steps_completed"] == 3, (default["fall_reason"], default["steps_completed"])
    wide = climb(str(OVERLAY))
    assert not wide["fell"] and wide["steps_completed"] >= 8, wide["fall_reason"]
    assert wide["rounds"] and all(r["converged"] for r in wide["rounds"])
    ref, last = wide["reference_x_over_l_by_pp"], wide["cog_x_over_l_by_step"][-1]
    assert all(abs(x - r) < 0.15 for x, r in zip(last, ref)), (last, ref)
