"""The torso inclinometer and the climb's roll reflex (docs/climb.md "The roll reflex").

The inclinometer (sd2_sim: Observation.tilt, /imu) reads the torso's roll and
pitch with its own noise stream; the reflex (sd2_learning.sensor_unit) turns a
roll into the weight-shift pattern's change of the PP ahead.
"""
import math
from pathlib import Path

import numpy as np
import pytest

from sd2_common import checks
from sd2_common.tilt import quaternion_of_tilt, through_quaternion, tilt_of_quaternion
from sd2_learning.driver import DriverConfig, GaitPosition, TickResult
from sd2_learning.sensor_unit import ROLL_PATTERN, SensorUnit, liftoff_phase
from sd2_learning.adaptive_unit import AdaptiveUnit, AUParams
from sd2_sim.messages import imu_msg
from sd2_sim.robot_params import RobotParams
from sd2_sim.sensors import tilt_of
from sd2_sim.simulator import Simulator
from sd2_sim.terrain import Terrain

N = 10
SWING = ("none", "right", "right", "none", "none", "left", "left", "none")
DF_BAL = np.zeros(8)
REF = np.full(8, 1.0)
GAUGES = [25.0, 25.0, 25.0, 25.0]


def su(**kw):
    c = dict(mode="climb", su_touchdown_reflex=False, su_landing_stop=False, su_landing_follow=False,
             su_tolerance_xl=10.0, su_roll_reflex=True, su_roll_gain=0.5, su_roll_deadband_deg=0.1,
             su_roll_max_deg=1.0)
    c.update(kw)
    return SensorUnit(AdaptiveUnit(AUParams(), seed=1), DriverConfig(**c), REF, DF_BAL, SWING)


def pos(phase, index, holding=False, step=0):
    return GaitPosition(phase % 8, phase, index, N, holding, step)


def test_quaternion_round_trip_and_the_checks_on_it():
    for roll, pitch in ((0.0, 0.0), (0.3, -0.2), (-1.2, 1.4), (math.radians(2.5), math.radians(-7.0))):
        q = quaternion_of_tilt(roll, pitch)
        assert sum(c * c for c in q) == pytest.approx(1.0, abs=1e-15)
        r2, p2 = tilt_of_quaternion(*q)
        assert (r2, p2) == pytest.approx((roll, pitch), abs=1e-14)
        assert checks.tilt_quaternion(*q) == through_quaternion((roll, pitch))
    with pytest.raises(checks.Rejected, match="unit quaternion"):
        checks.tilt_quaternion(0.0, 0.0, 0.0, 0.9)
    with pytest.raises(checks.Rejected) as e:
        checks.tilt_quaternion(math.nan, 0.0, 0.0, 1.0)
    assert e.value.reason == "non_finite"


def test_the_inclinometer_reads_the_torso_tilt_with_its_own_noise_stream():
    terrain = Terrain.slope(5.0)
    noisy, ideal = Simulator(seed=4), Simulator(RobotParams(tilt_noise_std=0.0), seed=4)
    a, b = noisy.reset(terrain, seed=4), ideal.reset(terrain, seed=4)
    # placed perpendicular to the +5 deg surface: pitched back 5 deg, not rolled
    assert (math.degrees(b.tilt[0]), math.degrees(b.tilt[1])) == pytest.approx((0.0, -5.0), abs=1e-9)
    cmd = np.zeros(8)         # unpowered, it folds up and tips over: roll and pitch of every kind
    errs = []
    for _ in range(200):
        gt = noisy.ground_truth()
        assert b.tilt[0] == ideal.ground_truth().torso_roll and b.tilt[1] == ideal.ground_truth().torso_pitch
        errs.append(a.tilt - [gt.torso_roll, gt.torso_pitch])
        # the pots and gauges draw from the simulator's stream alone: the same readings either way
        assert np.array_equal(a.q, b.q) and np.array_equal(a.gauges, b.gauges)
        a, b = noisy.step(cmd), ideal.step(cmd)
    errs = np.array(errs)
    assert np.std(errs) == pytest.approx(RobotParams().tilt_noise_std, rel=0.15)
    assert abs(np.mean(errs)) < 3 * RobotParams().tilt_noise_std / math.sqrt(errs.size)


def test_tilt_of_matches_a_rotation_of_roll_then_pitch():
    roll, pitch = 0.2, -0.35
    rx = np.array([[1, 0, 0], [0, math.cos(roll), -math.sin(roll)], [0, math.sin(roll), math.cos(roll)]])
    ry = np.array([[math.cos(pitch), 0, math.sin(pitch)], [0, 1, 0], [-math.sin(pitch), 0, math.cos(pitch)]])
    assert tilt_of(ry @ rx) == pytest.approx((roll, pitch), abs=1e-14)


def test_imu_msg_carries_the_tilt_the_adaptive_unit_decodes():
    class Obs:
        tilt = np.array([0.01, -0.05])
    m = imu_msg(28_000_000, Obs(), 0.001)
    q = m.orientation
    assert checks.tilt_quaternion(q.x, q.y, q.z, q.w) == through_quaternion(Obs.tilt)
    assert m.orientation_covariance[0] == pytest.approx(1e-6) and m.orientation_covariance[8] >= 1e6
    assert m.angular_velocity_covariance[0] == -1.0 and m.linear_acceleration_covariance[0] == -1.0
    assert m.header.frame_id == "torso" and m.header.stamp.nanosec == 28_000_000


def test_reflex_moves_the_pp_ahead_against_the_roll_within_its_cap():
    s = su()
    db = math.radians(0.1)
    roll = math.radians(0.5)
    r = s.on_tick(GAUGES, pos(2, 3), tilt=(roll, 0.0))
    want = -0.5 * (roll - db)
    assert r.correction_pp == 2 and r.correction_mode == "static"
    assert np.allclose(r.correction_delta, want * ROLL_PATTERN, rtol=0, atol=1e-15)
    # ROLL_PATTERN: hip rolls +1, ankle rolls -1 of both legs (the weight shift's pattern)
    assert list(ROLL_PATTERN) == [0, 1, 0, -1, 0, 1, 0, -1]
    # a roll the other way: the other sign; inside the deadband: nothing
    r = s.on_tick(GAUGES, pos(2, 4), tilt=(-roll, 0.0))
    assert np.allclose(r.correction_delta, -want * ROLL_PATTERN, rtol=0, atol=1e-15)
    assert s.on_tick(GAUGES, pos(2, 5), tilt=(math.radians(0.09), 0.0)).correction_pp == -1
    # at most su_roll_max_deg per PP and step: a big roll is capped, then nothing more that way
    total = 0.0
    for i in range(6, 9):
        d = s.on_tick(GAUGES, pos(2, i), tilt=(math.radians(-5.0), 0.0)).correction_delta
        total += 0.0 if d is None else d[1]
    assert math.degrees(total) == pytest.approx(1.0, abs=1e-9)     # from 0: the net change was 0 after two ticks
    assert s.roll_capped >= 1 and s.roll_summary()["max_deg_by_pp"]["2"] == pytest.approx(1.0)
    # the next step starts a new account for the same PP
    assert s.on_tick(GAUGES, pos(2, 1, step=1), tilt=(math.radians(-5.0), 0.0)).correction_pp == 2


def test_reflex_is_stronger_late_in_the_weight_shift_before_a_leg_lifts():
    # phases 1 and 5 shift the weight onto one foot, and the next phase swings the other leg
    assert [p for p in range(1, 9) if liftoff_phase(SWING, p)] == [1, 5]
    roll, db = math.radians(0.3), math.radians(0.1)
    base = -0.5 * (roll - db)

    def change(phase, index, holding=False, **kw):
        r = su(**kw)._roll(roll, pos(phase, index, holding), TickResult(None))
        return r.correction_delta[1] / ROLL_PATTERN[1]

    for phase in (1, 5):
        assert change(phase, N // 2 - 1) == pytest.approx(base, rel=1e-12)       # first half: the plain gain
        assert change(phase, N // 2) == pytest.approx(2.0 * base, rel=1e-12)     # from su_roll_liftoff_from on
        assert change(phase, N - 2) == pytest.approx(2.0 * base, rel=1e-12)
        assert change(phase, N - 2, su_roll_liftoff_gain=5.0) == pytest.approx(5.0 * base, rel=1e-12)
        assert change(phase, N // 2, su_roll_liftoff_gain=1.0) == pytest.approx(base, rel=1e-12)
        assert change(phase, 2, su_roll_liftoff_from=0.2) == pytest.approx(2.0 * base, rel=1e-12)
        assert change(phase, N - 1, holding=True) == pytest.approx(base, rel=1e-12)  # a held PP lifts nothing
    for phase in (2, 3, 4, 6, 7, 8):
        assert change(phase, N - 2) == pytest.approx(base, rel=1e-12)
    # still within su_roll_max_deg per PP and step
    s = su()
    deltas = [s._roll(math.radians(5.0), pos(1, i), TickResult(None)).correction_delta for i in range(5, 9)]
    assert deltas[1:] == [None] * 3                       # the first one reached the cap
    total = deltas[0][1]
    assert math.degrees(-total) == pytest.approx(1.0, abs=1e-9)
    for bad in (dict(su_roll_liftoff_gain=0.5), dict(su_roll_liftoff_from=1.0), dict(su_roll_liftoff_from=-0.1)):
        with pytest.raises(ValueError, match="su_roll_liftoff"):
            su(**bad)


def test_the_lift_off_gain_keeps_a_level_walk_up_that_rolls_out_without_it(tmp_path, monkeypatch):
    # level ground, seed 7, the narrow robot (sessions 1-20, sd2_sim/config/foot_narrow.yaml): with the plain
    # gain it rolls out over the right foot's toe-heel line as the left foot lifts (phase 5) after 8 steps;
    # the lift-off gain walks it on (docs/climb.md "Session 16"). The default robot walks on with either.
    from sd2_bringup.batch import run_scenario
    from sd2_bringup.scenarios import episodes, scenario_args
    root = Path(__file__).resolve().parents[1]
    monkeypatch.chdir(root)          # the overlay's gait file is relative to the project root

    def walk(name, **au):
        out = tmp_path / name
        out.mkdir()
        eps = list(episodes(scenario_args("climb", slope=0.0, steps=12, seed=7,
                                          params=str(root / "ros2_ws/src/sd2_sim/config/foot_narrow.yaml")),
                            out))
        for ep in eps:
            ep.params["adaptive_unit"].update(au)
        return run_scenario(eps)[-1].summary

    # the seat reflex (session 23) off in both, as in session 16: with it this walk stays up with the plain gain too
    on, off = walk("on", su_seat_reflex=False), walk("off", su_roll_liftoff_gain=1.0, su_seat_reflex=False)
    assert not on["fell"] and on["steps_completed"] == 12
    assert off["fell"] and off["steps_completed"] < 12


def test_reflex_is_silent_where_no_pp_lies_ahead_and_without_a_reading():
    s = su()
    big = (math.radians(3.0), 0.0)
    # the phase's last setpoint: the next one starts the next phase from this PP as it is
    assert s.on_tick(GAUGES, pos(2, N - 1), tilt=big).correction_pp == -1
    assert s.on_tick(GAUGES, pos(2, 3)).correction_pp == -1                 # no inclinometer reading
    assert su(su_roll_reflex=False).on_tick(GAUGES, pos(2, 3), tilt=big).correction_pp == -1
    # while a PP is held: that PP, unless su_roll_in_holds is off
    assert su(su_roll_in_holds=False)._roll(big[0], pos(4, N - 1, holding=True), TickResult(None)).correction_pp == -1
    r = s._roll(big[0], pos(4, N - 1, holding=True), TickResult(None))
    assert r.correction_pp == 4


def test_reflex_adds_to_a_change_of_the_same_pp_and_leaves_another_pp_alone():
    s = su()
    own = np.zeros(8)
    own[2] = 0.01                                              # say, the landing rule's ankle pitch turn
    mine = TickResult(None, correction_pp=3, correction_mode="static", delta=own)
    r = s._roll(math.radians(1.0), pos(3, 5), mine)
    assert r.correction_delta[2] == 0.01 and r.correction_delta[1] < 0 < r.correction_delta[3]
    other = TickResult(None, correction_pp=2, correction_mode="static", delta=own)
    assert s._roll(math.radians(1.0), pos(3, 5), other) is other


def test_one_rule_says_who_reads_the_inclinometer_and_the_batch_refuses_a_graph_that_would_wait(tmp_path):
    from sd2_bringup.batch import run_episode
    from sd2_bringup.scenarios import episodes, scenario_args
    from sd2_learning.config import reads_tilt
    assert reads_tilt({"mode": "climb"}) and not reads_tilt({"mode": "climb", "su_roll_reflex": False})
    assert not reads_tilt({"mode": "static"}) and not reads_tilt({})
    (ep,) = episodes(scenario_args("climb", slope=3.0, steps=1, seed=1), tmp_path)
    assert ep.params["sim_node"]["publish_imu"] is True           # the climb scenario publishes it for the reflex
    ep.params["sim_node"]["publish_imu"] = False
    with pytest.raises(ValueError, match="publish_imu"):
        run_episode(ep.params, 10)
    (off,) = episodes(scenario_args("climb", slope=3.0, steps=1, seed=1), tmp_path / "off")
    off.params["adaptive_unit"]["su_roll_reflex"] = False
    off.params["sim_node"]["publish_imu"] = False
    assert not reads_tilt(off.params["adaptive_unit"])
