"""Recorder node: raw subscriptions to the graph's topics -> rosbag2 MCAP bag.

A thin rclpy shell around :class:`sd2_bag.mcap_bag.BagWriter`. QoS is
adapted to the publishers as rosbag2 does (reliable / transient local only if
every publisher offers it); the offered profiles and the type hash go into the
bag. The log time of a message is this node's clock when the message was
taken, so with use_sim_time it is simulated time.

SIGINT and SIGTERM stop spinning, the messages already delivered to the
process are taken and written, then the bag is finished; exit code 0.
"""
from __future__ import annotations

import importlib
import os
import re
import signal
import sys
import time
from typing import Dict, List, Optional

import rclpy
from rcl_interfaces.msg import ParameterDescriptor, ParameterType
from rclpy.exceptions import ParameterUninitializedException
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile,
                       ReliabilityPolicy)
from rclpy.signals import SignalHandlerOptions
from sd2_common.discovery import local_discovery
from sd2_bag.mcap_bag import DEFAULT_CHUNK_SIZE, BagWriter, QosProfile, qos_profiles_yaml
from sd2_common.ros_utils import ParentWatch, executor_choice, make_executor, serve_matched, spin_until_stopped


def get_message_class(type_name: str):
    """'pkg/msg/Type' -> the Python message class."""
    try:
        from rosidl_runtime_py.utilities import get_message  # not in the PyPI wheels
        return get_message(type_name)
    except ImportError:
        pass
    parts = type_name.split("/")
    if len(parts) != 3:
        raise ValueError(f"invalid message type {type_name!r}")
    module = importlib.import_module(f"{parts[0]}.{parts[1]}")
    return getattr(module, parts[2])


def _policy_name(policy) -> str:
    return policy.name.lower()


def to_bag_qos(profile: QoSProfile) -> QosProfile:
    """Convert an rclpy QoSProfile (as offered by a publisher) to mcap_bag.QosProfile."""
    return QosProfile(
        history=_policy_name(profile.history), depth=int(profile.depth),
        reliability=_policy_name(profile.reliability),
        durability=_policy_name(profile.durability),
        deadline_ns=int(profile.deadline.nanoseconds),
        lifespan_ns=int(profile.lifespan.nanoseconds),
        liveliness=_policy_name(profile.liveliness),
        liveliness_lease_duration_ns=int(profile.liveliness_lease_duration.nanoseconds),
        avoid_ros_namespace_conventions=bool(profile.avoid_ros_namespace_conventions))


def adapt_request_qos(offered: List[QoSProfile], depth: int) -> QoSProfile:
    """Choose a subscription QoS compatible with every offering publisher."""
    reliable = bool(offered) and all(p.reliability == ReliabilityPolicy.RELIABLE for p in offered)
    latched = bool(offered) and all(
        p.durability == DurabilityPolicy.TRANSIENT_LOCAL for p in offered)
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
        liveliness=LivelinessPolicy.SYSTEM_DEFAULT)


class RecorderNode(Node):
    def __init__(self, **kwargs) -> None:
        super().__init__("recorder", **kwargs)
        d = ParameterDescriptor
        self.declare_parameter("bag_dir", "", d(
            type=ParameterType.PARAMETER_STRING, read_only=True,
            description="folder of the bag to write (must not exist or be empty); required"))
        self.declare_parameter("topics", Parameter.Type.STRING_ARRAY, d(
            type=ParameterType.PARAMETER_STRING_ARRAY, read_only=True,
            description="topics to record; empty = every topic discovered"))
        self.declare_parameter("exclude", ["/rosout", "/parameter_events"], d(
            type=ParameterType.PARAMETER_STRING_ARRAY, read_only=True,
            description="regular expressions (full match) of topics not to record"))
        self.declare_parameter("chunk_size", DEFAULT_CHUNK_SIZE, d(
            type=ParameterType.PARAMETER_INTEGER, read_only=True,
            description="bytes of messages per MCAP chunk"))
        self.declare_parameter("compression", "zstd", d(
            type=ParameterType.PARAMETER_STRING, read_only=True,
            description="MCAP chunk compression: zstd, lz4 or none"))
        self.declare_parameter("queue_depth", 1000, d(
            type=ParameterType.PARAMETER_INTEGER, read_only=True,
            description="history depth of each subscription"))
        self.declare_parameter("discovery_period", 0.5, d(
            type=ParameterType.PARAMETER_DOUBLE, read_only=True,
            description="s (wall time), how often new topics are looked for"))

        bag_dir = self.get_parameter("bag_dir").value
        if not bag_dir:
            raise ValueError("parameter bag_dir is required")
        try:
            topics = self.get_parameter("topics").value or []
        except ParameterUninitializedException:   # declared by type only: not given
            topics = []
        self._topics = [t for t in topics if t]
        self._exclude = [re.compile(p) for p in (self.get_parameter("exclude").value or []) if p]
        self._depth = int(self.get_parameter("queue_depth").value)
        if self._depth < 1:
            raise ValueError("queue_depth must be >= 1")
        period = float(self.get_parameter("discovery_period").value)
        if not period > 0:
            raise ValueError("discovery_period must be > 0")
        self.writer = BagWriter(bag_dir, chunk_size=int(self.get_parameter("chunk_size").value),
                                compression=self.get_parameter("compression").value)
        self.counts: Dict[str, int] = {}
        self._subs = {}
        self._warned: set = set()
        # Wall-time timers: discovery and buffering bounds must work with a paused sim clock.
        from rclpy.clock import Clock, ClockType
        wall = Clock(clock_type=ClockType.STEADY_TIME)
        self._discovery_timer = self.create_timer(period, self._discover, clock=wall)
        self._flush_timer = self.create_timer(0.25, self.writer.flush_if_due, clock=wall)
        self._status_timer = self.create_timer(5.0, self._log_status, clock=wall)
        self.get_logger().info(f"recording to {self.writer.path}")
        self._discover()

    def _wanted(self, topic: str) -> bool:
        if self._topics and topic not in self._topics:
            return False
        return not any(p.fullmatch(topic) for p in self._exclude)

    def _discover(self) -> None:
        for topic, types in self.get_topic_names_and_types():
            if topic in self._subs or not self._wanted(topic):
                continue
            if len(types) != 1:
                if topic not in self._warned:
                    self.get_logger().warn(f"{topic} has several types {types}; not recorded")
                    self._warned.add(topic)
                continue
            infos = self.get_publishers_info_by_topic(topic)
            if not infos:
                continue  # wait for a publisher: its QoS decides ours
            type_name = types[0]
            try:
                msg_class = get_message_class(type_name)
                self.writer.add_topic(
                    topic, type_name, qos_profiles_yaml([to_bag_qos(i.qos_profile) for i in infos]),
                    str(infos[0].topic_type_hash))
            except (ImportError, AttributeError, FileNotFoundError, ValueError) as e:
                if topic not in self._warned:
                    self.get_logger().error(f"cannot record {topic} ({type_name}): {e}")
                    self._warned.add(topic)
                continue
            qos = adapt_request_qos([i.qos_profile for i in infos], self._depth)
            self.counts[topic] = 0
            self._subs[topic] = self.create_subscription(
                msg_class, topic, lambda data, t=topic: self._on_message(t, data), qos, raw=True)
            self.get_logger().info(f"recording {topic} [{type_name}]")

    def _on_message(self, topic: str, data: bytes) -> None:
        self.writer.write(topic, data, self.get_clock().now().nanoseconds)
        self.counts[topic] += 1

    def _log_status(self) -> None:
        self.get_logger().info(
            "messages: " + ", ".join(f"{t}={n}" for t, n in sorted(self.counts.items())))

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())

    def close(self) -> None:
        if not self.writer.closed:
            path = self.writer.close()
            self.get_logger().info(f"bag finished: {self.message_count} messages, {path}")


def drain(executor, node: RecorderNode, quiet_s: float = 0.2, max_s: float = 2.0) -> None:
    """Take what has arrived until `quiet_s` pass without a new message (at most `max_s`), before close()."""
    deadline = time.monotonic() + max_s
    quiet_since, last = time.monotonic(), node.message_count
    while rclpy.ok(context=node.context) and time.monotonic() < deadline and time.monotonic() - quiet_since < quiet_s:
        executor.spin_once(timeout_sec=0.02)
        if node.message_count != last:
            last, quiet_since = node.message_count, time.monotonic()


def main(args: Optional[List[str]] = None) -> int:
    """Record until SIGINT/SIGTERM; with $SD2_RECORDER_PROFILE=PATH under cProfile, stats written to PATH."""
    path = os.environ.get("SD2_RECORDER_PROFILE")
    if not path:
        return _main(args)
    import cProfile
    import time
    # $SD2_PROFILE_CLOCK=thread: the main thread's CPU time (not the wall clock, which counts waiting)
    prof = cProfile.Profile(time.thread_time) if os.environ.get("SD2_PROFILE_CLOCK") == "thread" else cProfile.Profile()
    try:
        return prof.runcall(_main, args)
    finally:
        prof.dump_stats(path)


def _main(args: Optional[List[str]] = None) -> int:
    local_discovery()
    # Own signal handling: on SIGINT/SIGTERM we stop spinning but keep the
    # context alive, so messages already in the process can still be taken.
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = {"requested": False}

    def on_signal(signum, frame):
        if stop["requested"]:
            raise KeyboardInterrupt  # second signal: give up draining
        stop["requested"] = True

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    node = None
    # recorder [--executor single|events] --ros-args ...: the launcher asks for rclpy's EventsExecutor,
    # which takes a message with less Python per callback than the SingleThreadedExecutor (it does not
    # rebuild a wait set each time): running RTF of a recorded per-node walk 2.67-3.31 with single,
    # 2.88-3.76 with events, 4 alternating pairs (docs/benchmarks.md).
    try:
        choice = executor_choice(args)
    except ValueError as e:
        print(f"[error] {e}", flush=True)
        return 2
    executor = make_executor(choice)
    parent = ParentWatch().start()     # SIGTERM to this process when the launcher dies
    try:
        node = RecorderNode()
        serve_matched(node)      # the launcher's start-up handshake
        executor.add_node(node)
        spin_until_stopped(executor, stop)
        if parent.gone():
            node.get_logger().error(f"the launcher (pid {parent.ppid}) is gone; finishing the bag")
        drain(executor, node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.close()
            executor.remove_node(node)
            node.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
