"""The composition's one /clock subscription (sd2_common.ros_utils.share_sim_clock).

Nodes in one process, on one executor, as stack_container runs them: the
use_sim_time nodes' clocks follow /clock through one subscription, and each
node's use_sim_time parameter still decides its own clock.
"""
import time

import pytest
import rclpy
from builtin_interfaces.msg import Time as TimeMsg
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from sd2_common.ros_utils import share_sim_clock

pytestmark = pytest.mark.graph


def clock_subscriptions(nodes):
    return sum(1 for n in nodes for s in n.subscriptions if s.topic_name == "/clock")


def test_one_clock_subscription_drives_every_sim_time_node():
    ctx = Context()
    rclpy.init(context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    sim_time = [Parameter("use_sim_time", Parameter.Type.BOOL, True)]
    try:
        source = Node("clock_source", context=ctx)           # the sim: publishes /clock, wall time itself
        a, b, c = (Node(n, context=ctx, parameter_overrides=sim_time) for n in ("node_a", "node_b", "node_c"))
        nodes = [source, a, b, c]
        for n in nodes:
            ex.add_node(n)
        assert clock_subscriptions(nodes) == 3
        assert share_sim_clock(nodes) == 2
        assert clock_subscriptions(nodes) == 1
        assert [s.topic_name for s in a.subscriptions].count("/clock") == 1     # the first keeps its own
        pub = source.create_publisher(Clock, "/clock", 10)

        def publish_until(sec):
            end = time.monotonic() + 10.0
            while time.monotonic() < end:
                pub.publish(Clock(clock=TimeMsg(sec=sec)))
                ex.spin_once(timeout_sec=0.05)
                if all(n.get_clock().now().nanoseconds == sec * 10**9 for n in (a, b, c)
                       if n.get_parameter("use_sim_time").value):
                    return True
            return False
        assert publish_until(42), "the sim-time nodes' clocks did not follow /clock"
        assert b.get_clock().ros_time_is_active and c.get_clock().ros_time_is_active
        assert source.get_clock().now().nanoseconds > 10**18            # wall time (ns since 1970)
        # a node's own parameter still decides its clock
        b.set_parameters([Parameter("use_sim_time", Parameter.Type.BOOL, False)])
        assert not b.get_clock().ros_time_is_active
        assert b.get_clock().now().nanoseconds > 10**18
        assert publish_until(43)
        assert c.get_clock().now().nanoseconds == 43 * 10**9
    finally:
        ex.shutdown()
        for n in ex.get_nodes():
            n.destroy_node()
        rclpy.try_shutdown(context=ctx)
