"""Parameters at run time (issue #12).

The PI gains and the learning constants can be set on a running node (set_parameters, as
`ros2 param set` does), are checked as on start and refused with the reason; every other
parameter is read-only, with the reason in its descriptor.
"""
import os
import signal
import subprocess
import time

import numpy as np
import pytest
import rclpy
from ament_index_python.packages import get_package_prefix
from rcl_interfaces.srv import DescribeParameters, SetParameters
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from sensor_msgs.msg import JointState

from sd2_bringup.launcher import free_domain_id
from sd2_common.robot import JOINT_NAMES
from sd2_common.ros_utils import LOCKSTEP_QOS, to_stamp
from sd2_msgs.msg import JointCommand

pytestmark = pytest.mark.graph


@pytest.fixture
def graph(tmp_path):
    d = free_domain_id(10 + (os.getpid() * 17) % 80)
    procs = {}
    for pkg, exe in (("sd2_control", "pi_controller"), ("sd2_learning", "adaptive_unit")):
        path = os.path.join(get_package_prefix(pkg), "lib", pkg, exe)
        log = open(tmp_path / f"{exe}.log", "w")
        procs[exe] = subprocess.Popen([path], stdout=log, stderr=subprocess.STDOUT,
                                      env=dict(os.environ, ROS_DOMAIN_ID=str(d), PYTHONUNBUFFERED="1"))
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=d)
    node = Node("param_test", context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    yield node, ex
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)
    for p in procs.values():
        alive = p.poll() is None
        p.send_signal(signal.SIGINT)
        assert p.wait(timeout=20) == 0 and alive


def call(node, ex, srv, name, req):
    c = node.create_client(srv, name)
    assert c.wait_for_service(timeout_sec=60), name
    f = c.call_async(req)
    end = time.monotonic() + 20
    while not f.done() and time.monotonic() < end:
        ex.spin_once(timeout_sec=0.05)
    return f.result()


def set_param(node, ex, target, name, value):
    req = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
    return call(node, ex, SetParameters, f"/{target}/set_parameters", req).results[0]


def test_live_gains_and_learning_constants_are_checked_and_applied(graph):
    node, ex = graph
    ok = set_param(node, ex, "pi_controller", "p", [50.0] * 8)
    assert ok.successful, ok.reason
    for value, words in (([-1.0] * 8, "outside"), ([1.0, 2.0, 3.0], "1 or 8 values"),
                         ([float("nan")] * 8, "finite")):
        r = set_param(node, ex, "pi_controller", "p", value)
        assert not r.successful and words in r.reason, (value, r.reason)
    r = set_param(node, ex, "pi_controller", "control_period", 0.01)
    assert not r.successful and "read-only" in r.reason.lower()
    r = set_param(node, ex, "adaptive_unit", "c1", 99.0)
    assert not r.successful and "c1" in r.reason and "out of range" in r.reason   # the descriptor range
    assert set_param(node, ex, "adaptive_unit", "c1", 0.05).successful
    r = set_param(node, ex, "adaptive_unit", "round", 3)
    assert not r.successful
    d = call(node, ex, DescribeParameters, "/adaptive_unit/describe_parameters",
             DescribeParameters.Request(names=["round", "c1"])).descriptors
    assert d[0].read_only and "read-only: the node builds its core" in d[0].description
    assert not d[1].read_only and "settable at run time" in d[1].description
    # the command uses the new gain (p = 50, not 200), after the refusals changed nothing
    cmds = []
    node.create_subscription(JointCommand, "/joint_commands", cmds.append, LOCKSTEP_QOS)
    js = node.create_publisher(JointState, "/joint_states", LOCKSTEP_QOS)
    sp = node.create_publisher(JointState, "/joint_setpoints", LOCKSTEP_QOS)
    end = time.monotonic() + 30
    while (js.get_subscription_count() < 1 or sp.get_subscription_count() < 1) and time.monotonic() < end:
        ex.spin_once(timeout_sec=0.05)
    for pub, v in ((sp, 0.01), (js, 0.0)):
        m = JointState(name=list(JOINT_NAMES), position=[v] * 8)
        m.header.stamp = to_stamp(10**9)
        pub.publish(m)
    end = time.monotonic() + 20
    while not cmds and time.monotonic() < end:
        ex.spin_once(timeout_sec=0.05)
    assert cmds and np.allclose(cmds[0].command, [0.5] * 8)      # 50 V/rad x 0.01 rad, no integral yet
