"""The foot's width: the default robot's toe-heel lines 10 mm outward of the ankles (docs/climb.md "The wide foot").

Since session 21 the default robot's toe and heel contact points sit 10 mm
outward of each ankle (RobotParams.toe_outward, heel_outward) and the landing
re-seek is on; the sessions 1-20 robot (the points under the ankles, no
re-seek) is the overlay sd2_sim/config/foot_narrow.yaml with its own gait file.
Checked: both gait files have the same PPs, each is what the design makes; the
default's level single-support margins are wider; the level gait alone holds
PP2 on +7 deg at 10 and 20 mm (at 20 mm only with the plate: without it, it
falls before PP2, session 9); and a +10 deg climb (seed 5), which the narrow
robot walks with a smallest margin ratio of 0.28 (PP3), meets every target of
the climb issue with the default robot (docs/climb.md "Session 21: the wide
foot is the default").
"""
from pathlib import Path

import numpy as np
import pytest
import yaml

from sd2_bringup import gait_design as dg
from sd2_bringup.batch import run_episode, run_scenario
from sd2_bringup.scenarios import episodes, scenario_args
from sd2_control.config import load_gait
from sd2_learning.driver import DriverConfig
from sd2_sim.robot_params import RobotParams

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "ros2_ws" / "src" / "sd2_sim" / "config"
NARROW = CONFIG / "foot_narrow.yaml"
GAIT_NARROW = ROOT / "ros2_ws" / "src" / "sd2_control" / "config" / "gait_level_narrow.yaml"


def test_the_narrow_overlay_loads_the_default_pps_with_the_narrow_foots_own_reference():
    p = RobotParams()
    assert (p.toe_outward, p.heel_outward) == (0.01, 0.01) and DriverConfig().su_landing_restop
    over = yaml.safe_load(NARROW.read_text())
    sim = over["sim_node"]["ros__parameters"]
    assert sim == {"toe_outward": 0.0, "heel_outward": 0.0}          # the plate as the default robot's
    for node in ("gait_memory", "adaptive_unit"):
        assert ROOT / over[node]["ros__parameters"]["gait_file"] == GAIT_NARROW
    assert over["adaptive_unit"]["ros__parameters"]["su_landing_restop"] is False
    foot, _, _, path = dg.FOOT_VARIANTS["narrow"]
    assert path == GAIT_NARROW and foot == sim
    over20 = yaml.safe_load((CONFIG / "foot_wide20.yaml").read_text())
    foot20, _, _, path20 = dg.FOOT_VARIANTS["wide20"]
    assert over20["sim_node"]["ros__parameters"] == foot20 == {"toe_outward": 0.02, "heel_outward": 0.02}
    assert ROOT / over20["gait_memory"]["ros__parameters"]["gait_file"] == path20
    # the variants measured on the narrow robot keep it (their numbers in docs/climb.md are its)
    for name in ("foot_midlength.yaml", "gauge_heel.yaml"):
        o = yaml.safe_load((CONFIG / name).read_text())
        sim = o["sim_node"]["ros__parameters"]
        assert sim["toe_outward"] == 0.0 == sim["heel_outward"]
        assert o["adaptive_unit"]["ros__parameters"]["su_landing_restop"] is False
    narrow, default = load_gait(str(GAIT_NARROW)), load_gait("")
    np.testing.assert_allclose(load_gait(str(path20)).pps, default.pps, atol=1e-6)
    np.testing.assert_allclose(dg.foot_gait("narrow").pps, narrow.pps, atol=1e-9)
    np.testing.assert_allclose(dg.foot_gait("quarter-back").pps, default.pps, atol=1e-9)
    np.testing.assert_allclose(narrow.pps, default.pps, atol=1e-6)      # the design frame is the ankle plane
    # the single-support PPs (1, 2, 5, 6) stand 65-98 % further inside the stance triangle on level ground
    w, d = (np.asarray(g.support_margin_level_m)[[1, 2, 5, 6]] for g in (default, narrow))
    assert np.all(w > 1.5 * d), (w, d)
    # the sagittal reading is the lever rule's centre of pressure, so the level X/L hardly moves
    assert np.max(np.abs(np.subtract(default.x_over_l_level, narrow.x_over_l_level))) < 0.02


@pytest.mark.slow
def test_the_level_gait_alone_holds_pp2_on_7_deg_at_20_mm_only_with_the_sole_plate():
    held = {}
    for out, plate in ((0.01, True), (0.02, True), (0.02, False)):
        sim = {"toe_outward": out, "heel_outward": out, "sole_plate_contact": plate}
        s = run_episode(dg.episode_params("", 7.0, hold_pp=2, sim=sim),
                        max_ticks=500 + 720).summary          # to PP2 (500 ticks), then 20 s held
        held[out, plate] = (not s["fell"], s["cog_x_over_l_by_pp"][2] is not None)
    assert held == {(0.01, True): (True, True), (0.02, True): (True, True), (0.02, False): (False, False)}, held


@pytest.mark.slow
def test_on_10_degrees_the_default_robot_meets_every_climb_target_and_the_narrow_one_does_not(
        tmp_path, monkeypatch):
    """+10 deg, seed 3, 8 steps, one edge: both climb; the default robot keeps the margin too.

    The narrow robot's smallest margin ratio ends at 0.30; the default robot's every ratio is 0.82 or more, the
    last step's X/L within 0.042 of level, and the last 3 steps train nothing (session 23, the seat reflex on;
    before it, seed 5 showed the same with 0.28 and 0.84, sessions 20-21).
    """
    monkeypatch.chdir(ROOT)          # the overlay's gait file is relative to the project root

    def climb(params):
        out = tmp_path / ("narrow" if params else "default")
        out.mkdir()
        return run_scenario(list(episodes(scenario_args("climb", slope=10.0, steps=8, seed=3, params=params),
                                          out)))[-1].summary

    narrow = climb(str(NARROW))
    assert not narrow["fell"] and narrow["steps_completed"] >= 8, narrow["fall_reason"]
    assert min(narrow["support_margin_ratio_by_pp"]) < 0.5, narrow["support_margin_ratio_by_pp"]
    wide = climb(None)
    assert not wide["fell"] and wide["steps_completed"] >= 8, wide["fall_reason"]
    assert wide["rounds"] and all(r["converged"] for r in wide["rounds"])
    assert min(wide["support_margin_ratio_by_pp"]) >= 0.8, wide["support_margin_ratio_by_pp"]   # the target
    ref, last = wide["reference_x_over_l_by_pp"], wide["cog_x_over_l_by_step"][-1]
    assert all(abs(x - r) < 0.15 for x, r in zip(last, ref)), (last, ref)                        # the tolerance
    assert wide["steps_without_training_at_end"] >= 2
