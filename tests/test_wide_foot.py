"""The wide foot, a model variant (docs/climb.md "The wide foot").

Its parameter overlay (sd2_sim/config/foot_wide.yaml) moves the toe and heel
contact points 10 mm outward of each ankle and loads the default level gait's
joint angles with df_bal and the level reference measured on it; its sole
plate meets the ground as the default robot's does (session 20). Checked: the
gait file is what the design makes and has the default PPs; its level
single-support margins are wider; the level gait alone holds PP2 on +7 deg
at 10 and 20 mm (at 20 mm only with the plate: without it, it falls before
PP2, session 9); and a +10 deg climb (seed 5), which the default robot walks
with a smallest margin ratio of 0.28 (PP3), meets every target of the climb
issue with the wide foot and the landing re-seek
(sd2_sim/config/foot_wide_restop.yaml; docs/climb.md "The wide foot with the
sole plate").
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
    assert sim == {"toe_outward": 0.01, "heel_outward": 0.01}          # the plate as the default robot's
    for node in ("gait_memory", "adaptive_unit"):
        assert ROOT / over[node]["ros__parameters"]["gait_file"] == GAIT
    foot, _, _, path = dg.FOOT_VARIANTS["wide"]
    assert path == GAIT and foot == sim
    over20 = yaml.safe_load((OVERLAY.parent / "foot_wide20.yaml").read_text())
    foot20, _, _, path20 = dg.FOOT_VARIANTS["wide20"]
    assert over20["sim_node"]["ros__parameters"] == foot20 == {"toe_outward": 0.02, "heel_outward": 0.02}
    combined = yaml.safe_load((OVERLAY.parent / "foot_wide_restop.yaml").read_text())
    assert combined["sim_node"] == over["sim_node"]
    assert combined["adaptive_unit"]["ros__parameters"]["su_landing_restop"] is True
    for node in ("gait_memory", "adaptive_unit"):
        assert ROOT / combined[node]["ros__parameters"]["gait_file"] == GAIT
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
def test_the_level_gait_alone_holds_pp2_on_7_deg_at_20_mm_only_with_the_sole_plate():
    held = {}
    for out, plate in ((0.01, True), (0.02, True), (0.02, False)):
        sim = {"toe_outward": out, "heel_outward": out, "sole_plate_contact": plate}
        s = run_episode(dg.episode_params(str(GAIT), 7.0, hold_pp=2, sim=sim),
                        max_ticks=500 + 720).summary          # to PP2 (500 ticks), then 20 s held
        held[out, plate] = (not s["fell"], s["cog_x_over_l_by_pp"][2] is not None)
    assert held == {(0.01, True): (True, True), (0.02, True): (True, True), (0.02, False): (False, False)}, held


@pytest.mark.slow
def test_on_10_degrees_the_wide_foot_with_the_re_seek_meets_every_climb_target(tmp_path, monkeypatch):
    """+10 deg, seed 5, 8 steps, one edge: the default climbs; the wide foot with the re-seek keeps the margin too.

    The default robot's PP3 margin ratio ends at 0.28; the wide foot alone ends with 0.64 at PP4 (not run
    here); with the landing re-seek every ratio is 0.84 or more, the last step's X/L within 0.046 of level,
    and the last 3 steps train nothing (session 20).
    """
    monkeypatch.chdir(ROOT)          # the overlay's gait files are relative to the project root

    def climb(params):
        out = tmp_path / ("wide" if params else "default")
        out.mkdir()
        return run_scenario(list(episodes(scenario_args("climb", slope=10.0, steps=8, seed=5, params=params),
                                          out)))[-1].summary

    default = climb(None)
    assert not default["fell"] and default["steps_completed"] >= 8, default["fall_reason"]
    assert min(default["support_margin_ratio_by_pp"]) < 0.5, default["support_margin_ratio_by_pp"]
    wide = climb(str(OVERLAY.parent / "foot_wide_restop.yaml"))
    assert not wide["fell"] and wide["steps_completed"] >= 8, wide["fall_reason"]
    assert wide["rounds"] and all(r["converged"] for r in wide["rounds"])
    assert min(wide["support_margin_ratio_by_pp"]) >= 0.8, wide["support_margin_ratio_by_pp"]   # the target
    ref, last = wide["reference_x_over_l_by_pp"], wide["cog_x_over_l_by_step"][-1]
    assert all(abs(x - r) < 0.15 for x, r in zip(last, ref)), (last, ref)                        # the tolerance
    assert wide["steps_without_training_at_end"] >= 2
