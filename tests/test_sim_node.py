"""sim_node as a user meets it.

A real process in paced mode; bad commands are rejected with a log line and
a count while the simulation keeps running; the terrain and reset services
work; ground truth reports the slope.
"""
import math
import os
import signal
import subprocess
import time

import pytest
import rclpy
from ament_index_python.packages import get_package_prefix
from rclpy.node import Node
from sensor_msgs.msg import JointState

from sd2_msgs.msg import GroundTruth, JointCommand
from sd2_msgs.srv import ResetRobot, SetTerrain
from sd2_common.robot import JOINT_NAMES
from sd2_common.ros_utils import LOCKSTEP_QOS

pytestmark = pytest.mark.graph


@pytest.fixture(scope="module")
def sim(tmp_path_factory):
    log = tmp_path_factory.mktemp("sim") / "sim.log"
    exe = os.path.join(get_package_prefix("sd2_sim"), "lib", "sd2_sim", "sim_node")
    with open(log, "w") as f:
        p = subprocess.Popen([exe, "--ros-args", "-p", "lockstep:=false", "-p", "real_time_factor:=4.0"],
                             stdout=f, stderr=subprocess.STDOUT, env=dict(os.environ, PYTHONUNBUFFERED="1"))
    rclpy.init()
    node = Node("sim_node_test")
    yield p, node, log
    node.destroy_node()
    rclpy.try_shutdown()
    p.send_signal(signal.SIGINT)
    assert p.wait(timeout=15) == 0


def spin_until(node, cond, timeout=20.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end and not cond():
        rclpy.spin_once(node, timeout_sec=0.05)
    return cond()


def test_bad_commands_are_rejected_and_the_sim_keeps_running(sim):
    p, node, log = sim
    states = []
    node.create_subscription(JointState, "/joint_states", states.append, LOCKSTEP_QOS)
    pub = node.create_publisher(JointCommand, "/joint_commands", LOCKSTEP_QOS)
    assert spin_until(node, lambda: len(states) > 5), "no joint states from the sim"
    bad = [JointCommand(mode=0, name=list(JOINT_NAMES), command=[math.nan] + [0.0] * 7),
           JointCommand(mode=0, name=[], command=[0.0] * 5),
           JointCommand(mode=0, name=["knee"] * 8, command=[0.0] * 8),
           JointCommand(mode=1, name=list(JOINT_NAMES), command=[0.0] * 8)]
    for m in bad:
        pub.publish(m)
    n0 = len(states)
    assert spin_until(node, lambda: log.read_text().count("rejected /joint_commands") >= 4)
    assert spin_until(node, lambda: len(states) > n0 + 10), "the sim stopped after bad commands"
    assert "(4 so far)" in log.read_text()
    for reason in ("non_finite", "wrong_length", "unknown_names", "wrong_mode"):
        assert f"): {reason}: " in log.read_text(), reason     # every rejection logged with its reason
    assert p.poll() is None
    t = [s.header.stamp.sec + s.header.stamp.nanosec * 1e-9 for s in states]
    assert all(b > a for a, b in zip(t, t[1:]))


def test_paced_commands_stale_future_or_out_of_band_are_not_applied(sim):
    """Issue #12: a 12 V command stamped t = 0 arriving later was applied and
    the robot fell; one of 1e6 V was accepted. Each is refused, by reason."""
    import json
    from std_srvs.srv import Trigger
    from sd2_common.ros_utils import to_stamp
    p, node, log = sim
    states = []
    node.create_subscription(JointState, "/joint_states", states.append, LOCKSTEP_QOS)
    pub = node.create_publisher(JointCommand, "/joint_commands", LOCKSTEP_QOS)
    # rtf 4 and a 0.5 s command timeout: older than 2 s of sim time is stale
    assert spin_until(node, lambda: states and states[-1].header.stamp.sec >= 4)
    rej = node.create_client(Trigger, "/sim_node/rejections")
    assert rej.wait_for_service(timeout_sec=10)

    def counts():
        f = rej.call_async(Trigger.Request())
        assert spin_until(node, f.done)
        return json.loads(f.result().message)
    before = counts()
    now = states[-1].header.stamp
    for stamp, u in ((to_stamp(0), 12.0), (to_stamp((now.sec + 1000) * 10**9), 12.0), (now, 1e6)):
        header = states[-1].header.__class__(stamp=stamp)
        pub.publish(JointCommand(mode=0, name=list(JOINT_NAMES), command=[u] * 8, header=header))
    assert spin_until(node, lambda: log.read_text().count("stamp") >= 2 and "outside" in log.read_text())
    after = counts()
    added = {k: after.get(k, 0) - before.get(k, 0) for k in after}
    assert added == {**{k: 0 for k in after}, "stale_stamp": 1, "future_stamp": 1, "out_of_band": 1}
    assert p.poll() is None


def test_terrain_and_reset_services(sim):
    p, node, log = sim
    gts = []
    node.create_subscription(GroundTruth, "/ground_truth", gts.append, LOCKSTEP_QOS)
    set_t = node.create_client(SetTerrain, "/sim_node/set_terrain")
    reset = node.create_client(ResetRobot, "/sim_node/reset")
    assert set_t.wait_for_service(timeout_sec=10) and reset.wait_for_service(timeout_sec=10)
    f = reset.call_async(ResetRobot.Request(kind=SetTerrain.Request.SLOPE, slope_deg=4.0))
    assert spin_until(node, f.done) and f.result().success, f.result()
    gts.clear()
    assert spin_until(node, lambda: len(gts) > 3)
    assert gts[-1].slope_deg == pytest.approx(4.0)
    f = set_t.call_async(SetTerrain.Request(kind=SetTerrain.Request.SLOPE, slope_deg=30.0))
    assert spin_until(node, f.done) and not f.result().success     # outside -20..20: refused
    assert "20" in f.result().message
