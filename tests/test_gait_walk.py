"""The designed level gait walked by the batch runner (default sensor noise).

The numbers are those of docs/gait.md: the level walk stays on the design,
slopes shift X/L at PP2 heel-ward in order, and PP2 holds on 7 deg.
"""
from __future__ import annotations

import numpy as np
import pytest

from sd2_bringup import gait_design as dg
from sd2_bringup.batch import run_episode, run_planned_episode
from sd2_control.config import load_gait
from sd2_control.gait import Gait
from sd2_learning.driver import DriverConfig
from sd2_learning.sensor_unit import landing_df, landing_rule_foot

GAIT = str(dg.GAIT_FILE)
HOLD_TICKS = 500 + 180          # phases 1-2, then PP2 held for 5 s


@pytest.fixture(scope="module")
def gait() -> Gait:
    return load_gait(GAIT)


@pytest.fixture(scope="module")
def pp2_by_slope() -> dict:
    out = {}
    for slope in (3.0, 5.0, 7.0):
        s = run_episode(dg.episode_params(GAIT, slope, hold_pp=2), max_ticks=HOLD_TICKS).summary
        out[slope] = s
    return out


def test_gait_file_validates_and_matches_the_design(gait):
    assert gait.name == "level" and not gait.learned and gait.slope_deg == 0.0
    np.testing.assert_allclose(gait.x_over_l_design, dg.X_OVER_L_DESIGN)
    assert gait.df_bal.shape == (8,) and np.all(np.isfinite(gait.df_bal))
    assert gait.df_bal_trace.shape == (8, gait.setpoints_per_phase)
    assert np.all(np.isfinite(gait.df_bal_trace))
    # The trace ends each phase where df_bal was taken (last setpoints of the phase).
    ends = gait.df_bal_trace[[7, 0, 1, 2, 3, 4, 5, 6], -5:].mean(axis=1)
    np.testing.assert_allclose(ends, gait.df_bal, atol=1e-2)
    # Deterministic IK: re-running the design gives the stored PPs.
    np.testing.assert_allclose(dg.design_gait().pps, gait.pps, atol=1e-9)
    # Kinematic X/L of PP0-3 equals the IK targets (the true COG; the gauges read
    # the design values, checked on a walk below); the swing foot is 4 cm up at PP2.
    kin = dg.DesignKinematics()
    for k in range(4):
        assert abs(dg.describe(kin, gait.pps[k])["x_over_l"] - dg.GaitTargets().x_over_l[k]) < 1e-4
    assert abs(dg.describe(kin, gait.pps[2])["right_min_z"] - dg.GaitTargets().swing_clearance) < 1e-4


@pytest.mark.slow
def test_level_walk_two_steps_on_the_design(gait):
    # the landing foot's toe - heel against the recorded level band, as the landing-ankle rule reads it
    c = DriverConfig()
    half = c.su_landing_band_sigma * gait.landing_df_spread + c.su_landing_band_floor_n
    band = {"read": 0, "outside": 0}

    def observer(k, sim, obs, gs):
        if gs is None:
            return
        foot = landing_rule_foot(gait.swing_leg, gs.phase % 8)
        if foot is not None:
            i, j = gs.phase - 1, gs.setpoint_index
            band["read"] += 1
            band["outside"] += abs(landing_df(obs.gauges, foot) - gait.landing_df_level[i, j]) > half[i, j]

    s = run_episode(dg.episode_params(GAIT), max_ticks=4010, stop_steps=2, observer=observer).summary
    # a level walk stays inside its own band (measured: 1 of 2000 readings outside, in step 0)
    assert band["read"] > 1900 and band["outside"] <= 0.01 * band["read"], band
    assert not s["fell"] and s["steps_completed"] == 2
    xl = np.array(s["cog_x_over_l_by_pp"], float)
    # The recorded level reference (record_level_reference.py: the same gauges, other seeds and steps).
    assert np.all(np.abs(xl - np.asarray(gait.x_over_l_level)) < 0.03), (xl, gait.x_over_l_level)
    # The IK design targets the kinematic COG; the gauges read up to 0.061 off it at PP7 and 0.040 at PP3
    # (the landed foot's third point and its place, docs/climb.md), 0.026 or less at the other PPs (the
    # narrow robot of sessions 1-20: 0.053 at PP3).
    assert np.all(np.abs(xl - gait.x_over_l_design) < 0.07), xl
    assert abs(xl[2] - 1.10) < 0.03
    # df at the PPs repeats the stored level record (same seed, first 2 of its 10 steps).
    assert np.all(np.abs(np.array(s["df_by_pp"]) - gait.df_bal) < 5.0)
    # The feet do not slip in yaw on level ground (the robot has no yaw joint to turn back): the heading
    # stays within 0.3 deg (measured: 0.09 and -0.18 deg at the ends of steps 0 and 1, seed 0).
    assert len(s["torso_yaw_deg_by_step"]) == 2 and s["max_abs_torso_yaw_deg"] < 0.3, s["torso_yaw_deg_by_step"]


@pytest.mark.slow
def test_uphill_shifts_pp2_heelward_in_order(pp2_by_slope):
    level = 1.10
    x3, x5 = (pp2_by_slope[d]["cog_x_over_l_by_pp"][2] for d in (3.0, 5.0))
    assert not pp2_by_slope[3.0]["fell"] and not pp2_by_slope[5.0]["fell"]
    assert x3 < level - 0.12 and x5 < x3 - 0.08, (x3, x5)


@pytest.mark.slow
def test_pp2_holds_on_7_degrees(pp2_by_slope):
    s = pp2_by_slope[7.0]
    assert not s["fell"], s["fall_reason"]
    assert s["sim_time_s"] >= (HOLD_TICKS - 1) * 0.028 - 1e-9     # ran to the end: 5 s of hold
    x7 = s["cog_x_over_l_by_pp"][2]
    assert 0.55 < x7 < pp2_by_slope[5.0]["cog_x_over_l_by_pp"][2] - 0.08


@pytest.mark.slow
def test_on_minus_6_degrees_static_learning_with_the_approach_trains_pp1_then_pp2(tmp_path):
    """The level gait alone falls on -6 deg; with static_approach on, PP1 is trained first, then PP2.

    Alone it fell before PP2 until the sole plate met the ground (session 18); on the plate it reaches PP2
    0.37 off the level X/L, trains it for 898 steps and falls.
    """
    from sd2_bringup.scenarios import episodes, scenario_args

    def run(approach):
        out = tmp_path / str(approach)
        out.mkdir()
        (ep,) = list(episodes(scenario_args("static", slope=-6.0, pp=2, rounds=1, seed=11), out))
        ep.params["adaptive_unit"]["static_approach"] = approach
        return run_planned_episode(ep).summary

    alone = run(False)
    assert alone["fell"] and alone["cog_x_over_l_by_pp"][2] > 1.3 and not alone["rounds"][0]["converged"]
    s = run(True)
    assert not s["fell"], s["fall_reason"]
    r1, r2 = s["rounds"]
    assert r1["pp"] == 1 and r1["converged"] and r1["cog_x_over_l_start"] > 1.25     # 0.33 off the level 1.008
    assert r2["pp"] == 2 and r2["converged"] and abs(r2["cog_x_over_l_end"] - 1.07) < 0.05
