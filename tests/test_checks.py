"""The validation layer every node uses (sd2_common.checks).

Each reason, the bands from the robot's parameters, the stamp rule (issue #12).
"""
import math

import numpy as np
import pytest

from sd2_common import checks
from sd2_common.checks import Bands, Rejected
from sd2_common.robot import JOINT_NAMES, by_joint_name
from sd2_sim.robot_params import RobotParams

N = list(JOINT_NAMES)


def reason(fn, *a, **kw):
    with pytest.raises(Rejected) as e:
        fn(*a, **kw)
    return e.value.reason


def test_default_bands_are_the_default_robots():
    """pi_controller, gait_memory and adaptive_unit do not load the simulator.

    Their default bands must be the ones sim_node derives from RobotParams.
    """
    assert Bands.from_robot(RobotParams()) == Bands()
    b = Bands()
    assert b.command_limit == 12.0
    assert b.gauge_max_n == pytest.approx(4 * RobotParams().total_mass * 9.81)
    assert b.joint_limit_rad[1] == pytest.approx(math.radians(40.0))
    torque = Bands.from_robot(RobotParams(actuator_mode="torque"))
    assert torque.command_limit == pytest.approx(RobotParams().max_torque)


def test_joint_vectors():
    assert np.allclose(checks.joint_vector(N[::-1], np.arange(8.0)[::-1] * 0.01, "q"), np.arange(8) * 0.01)
    assert reason(checks.joint_positions, N, [0.0] * 7, "q") == "wrong_length"
    assert reason(checks.joint_positions, N[:7] + ["knee"], [0.0] * 8, "q") == "unknown_names"
    assert reason(checks.joint_positions, N[:7] + [N[0]], [0.0] * 8, "q") == "unknown_names"
    assert reason(checks.joint_positions, N, [0.0] * 7 + [math.nan], "q") == "non_finite"
    assert reason(checks.joint_positions, N, [0.0] * 7 + [math.inf], "q") == "non_finite"
    # a setpoint of 1.5 rad (issue #12) is outside every joint's range
    assert reason(checks.joint_positions, N, [1.5] + [0.0] * 7, "q", measured=False) == "out_of_band"
    lim = math.radians(70.0)
    checks.joint_positions(N, [lim + 0.05] + [0.0] * 7, "q", measured=True)      # overshoot: measured only
    assert reason(checks.joint_positions, N, [lim + 0.05] + [0.0] * 7, "q", measured=False) == "out_of_band"
    with pytest.raises(ValueError):          # by_joint_name is the same check, a ValueError
        by_joint_name(N, [0.0] * 5)


def test_commands_corrections_gauges_gait_states():
    checks.joint_command([], [12.0] * 8)
    assert reason(checks.joint_command, [], [1e6] + [0.0] * 7) == "out_of_band"
    assert reason(checks.joint_command, [], [0.0] * 9) == "wrong_length"
    modes = (0, 1)
    checks.correction(N, [math.radians(0.015)] * 8, 2, 0, modes)
    checks.correction(N, [math.radians(-21.0)] + [0.0] * 7, 2, 0, modes)   # a landing stop's whole roll change
    assert reason(checks.correction, N, [1.0] + [0.0] * 7, 2, 0, modes) == "out_of_band"
    assert reason(checks.correction, N, [0.0] * 8, 8, 0, modes) == "bad_field"
    assert reason(checks.correction, N, [0.0] * 8, 2, 7, modes) == "bad_field"
    checks.gauges([30.0, 30.0, 30.0, -0.5])
    assert reason(checks.gauges, [5000.0, 0, 0, 0]) == "out_of_band"
    assert reason(checks.gauges, [-50.0, 0, 0, 0]) == "out_of_band"
    assert reason(checks.gauges, [math.nan, 0, 0, 0]) == "non_finite"
    checks.gait_position(2, 2, 0, 250, 0.028)
    checks.gait_position(0, 8, 249, 250, 0.028)
    for bad in [(3, 2, 0, 250, 0.028), (0, 9, 0, 250, 0.028), (2, 2, 250, 250, 0.028),
                (2, 2, 0, 0, 0.028), (2, 2, 0, 250, -1.0)]:
        assert reason(checks.gait_position, *bad) == "bad_field", bad
    assert reason(checks.gait_position, 2, 2, 0, 250, math.nan) == "non_finite"


def test_stamps():
    s = 10**9
    checks.check_stamp(100 * s, 100 * s)
    checks.check_stamp(100 * s + s // 2, 100 * s)             # a tick or a few ahead of the clock
    assert reason(checks.check_stamp, 1100 * s, 100 * s) == "future_stamp"
    assert reason(checks.check_stamp, 0, 100 * s) == "stale_stamp"
    checks.check_stamp(0, 100 * s, max_age_s=None)             # lockstep: a stamp is an identity
    checks.check_stamp(1100 * s, 0)                            # no clock yet: nothing to compare
    # lockstep, /clock late under load (3.5 s seen): the tick after the last one answered is good,
    # a stamp far ahead of both still is not
    last, tick = 114_560_000_000, 28_000_000
    assert reason(checks.check_stamp, last + tick, 111 * s, None) == "future_stamp"
    checks.check_stamp(last + tick, 111 * s, None, last_ns=last)
    assert reason(checks.check_stamp, last + 1000 * s, 111 * s, None, last_ns=last) == "future_stamp"
    checks.check_stamp(100 * s + s // 2, 100 * s, last_ns=-1)   # nothing answered yet: the clock decides
    # the nodes' form: lockstep takes the last tick answered and no age limit, paced neither
    checks.check_node_stamp(last + tick, 111 * s, True, last)
    checks.check_node_stamp(0, 100 * s, True, -1)
    assert reason(checks.check_node_stamp, last + tick, 111 * s, False, last) == "future_stamp"
    assert reason(checks.check_node_stamp, 0, 100 * s, False, -1) == "stale_stamp"
    # the clock as a function: read only where the answer depends on it, the same answers
    reads = []

    def clock(now):
        return lambda: reads.append(now) or now
    checks.check_node_stamp(last + tick, clock(111 * s), True, last)
    checks.check_node_stamp(last + s, clock(0), True, last)         # 1 s past the last tick: no clock needed
    assert reads == []
    assert reason(checks.check_node_stamp, last + 1000 * s, clock(111 * s), True, last) == "future_stamp"
    checks.check_node_stamp(last + 2 * s, clock(last + 2 * s), True, last)   # the clock explains it
    assert reason(checks.check_node_stamp, last + tick, clock(111 * s), False, last) == "future_stamp"
    assert reads == [111 * s, last + 2 * s, 111 * s]


def test_counter_adds_up():
    c = checks.RejectionCounter()
    for r in ["non_finite", "non_finite", "future_stamp"]:
        c.add("t", Rejected(r, "x"))
    assert c.by_reason == {"non_finite": 2, "future_stamp": 1} and c.total == 3 and c.by_topic == {"t": 3}
