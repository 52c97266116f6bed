"""The little rclpy glue every sd2 node shares.

Parameters declared from the cores' specs (with descriptors and ranges),
stamps, QoS, and main().
"""
from __future__ import annotations

import math
import os
import signal
import threading
from typing import Any, Callable, Mapping, Optional

import rclpy
from builtin_interfaces.msg import Time
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import ParameterException, ParameterUninitializedException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from .discovery import local_discovery
from .params import ParamSpec, resolve

# Lockstep must lose nothing: reliable, and deep enough for a slow subscriber.
LOCKSTEP_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=200,
                          reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)

_EMPTY_TYPES = {float: Parameter.Type.DOUBLE_ARRAY, str: Parameter.Type.STRING_ARRAY}


def declare_specs(node: Node, specs: Mapping[str, ParamSpec],
                  empty_list_types: Optional[Mapping[str, type]] = None) -> dict[str, Any]:
    """Declare every parameter of `specs` and return the resolved, validated values.

    Read-only: the cores are built once at start.
    """
    empty_list_types = empty_list_types or {}
    values: dict[str, Any] = {}
    for name, (default, desc, rng) in specs.items():
        d = ParameterDescriptor(description=desc, read_only=True)
        if rng is not None and isinstance(default, float) and not isinstance(default, bool):
            d.floating_point_range = [FloatingPointRange(from_value=float(rng[0]), to_value=float(rng[1]))]
        elif rng is not None and isinstance(default, int) and not isinstance(default, bool):
            d.integer_range = [IntegerRange(from_value=int(rng[0]), to_value=int(rng[1]), step=1)]
        if isinstance(default, list) and not default:
            ptype = _EMPTY_TYPES[empty_list_types.get(name, float)]
            node.declare_parameter(name, ptype, d)
            try:
                v = node.get_parameter(name).value
            except ParameterUninitializedException:   # declared by type only, not given
                v = None
            if v is not None:
                values[name] = list(v)
            continue
        if isinstance(default, float) and math.isnan(default):
            d.floating_point_range = []   # NaN ("unknown") is outside any range
        v = node.declare_parameter(name, default, d).value
        if isinstance(v, (list, tuple)) or hasattr(v, "tolist"):
            v = list(v)
        values[name] = v
    check_no_unknown_overrides(node, specs)
    return resolve(specs, values, node.get_name())


def check_no_unknown_overrides(node: Node, specs: Mapping[str, Any]) -> None:
    """A --params-file or -p name this node does not declare would be
    ignored by rclpy without a word: refuse it, naming it and the node."""
    given = set(getattr(node, "_parameter_overrides", {}) or {})
    unknown = sorted(given - set(specs) - {"use_sim_time"})
    if unknown:
        raise ValueError(f"{node.get_name()}: unknown parameter(s) {unknown}")


def stamp_ns(t: Time) -> int:
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


def to_stamp(ns: int) -> Time:
    return Time(sec=int(ns // 1_000_000_000), nanosec=int(ns % 1_000_000_000))


def spin_node(factory: Callable[[], Node], args=None) -> int:
    """Run a node: the main() of every node.

    Spin until Ctrl-C (SIGINT) or SIGTERM, then close, destroy the
    node and shut down cleanly (exit 0).

    The signals only set a flag that the spin loop checks: letting rclpy's
    own handler shut the context down while the executor is taking a message
    makes the take fail with a RuntimeError instead of a clean exit.
    """
    local_discovery()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = {"requested": False}

    def on_signal(signum, frame):
        stop["requested"] = True

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    node = None
    executor = SingleThreadedExecutor()
    rc = 0
    parent = ParentWatch()
    try:
        node = factory()
        executor.add_node(node)
        while rclpy.ok() and not stop["requested"]:
            executor.spin_once(timeout_sec=0.1)
            if parent.gone():
                node.get_logger().error(f"the launcher (pid {parent.ppid}) is gone; shutting down")
                break
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ValueError, ParameterException, FileNotFoundError) as e:   # bad parameters
        print(f"[error] {e}", flush=True)
        rc = 2
    finally:
        if node is not None:
            close = getattr(node, "close", None)
            if close is not None:
                close()          # the node's own results (files) first
        # Tearing down the DDS entities has been seen to hang for over 13 s
        # (a node SIGKILLed by the launcher after a finished round); everything
        # the node owes is done by now, so do not let it hang the graph's stop.
        guard = threading.Timer(TEARDOWN_TIMEOUT_S, _forced_exit, args=(rc,))
        guard.daemon = True
        guard.start()
        if node is not None:
            executor.remove_node(node)
            node.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown()
        guard.cancel()
    return rc


TEARDOWN_TIMEOUT_S = 5.0


class Rejections:
    """The node side of sd2_common.checks: every rejected message is counted
    per reason and logged with its reason; `~/rejections` (std_srvs/Trigger)
    answers the counts as JSON {reason: count}, which the launcher puts in
    summary.json (`rejected_messages`); close() logs them."""

    def __init__(self, node: Node) -> None:
        from std_srvs.srv import Trigger

        from .checks import RejectionCounter
        self.node = node
        self.counter = RejectionCounter()
        node.create_service(Trigger, "~/rejections", self._serve)

    def reject(self, topic: str, err) -> None:
        n = self.counter.add(topic, err)
        try:
            name = self.node.resolve_topic_name(topic)
        except Exception:  # noqa: BLE001 - only for the log line
            name = topic
        self.node.get_logger().error(f"rejected {name} ({n} so far): {err}")

    def now_ns(self) -> int:
        return self.node.get_clock().now().nanoseconds

    def _serve(self, req, res):
        import json
        res.success, res.message = True, json.dumps(self.counter.by_reason, sort_keys=True)
        return res

    def log_summary(self) -> None:
        if self.counter.total:
            self.node.get_logger().warn(f"messages rejected: {self.counter.by_reason} "
                                        f"(by topic {self.counter.by_topic})")


class ParentWatch:
    """Did the process that started this one die? (Its children are then
    re-parented.) A node started by a launcher stops, finishing its files,
    when the launcher dies however it died, kill -9 included; a node started
    from a shell or by init (parent pid 1 from the start) is not affected
    until its parent changes."""

    def __init__(self) -> None:
        self.ppid = os.getppid()

    def gone(self) -> bool:
        return self.ppid != 1 and os.getppid() != self.ppid


def _forced_exit(rc: int) -> None:
    print(f"[warn] ROS teardown did not finish in {TEARDOWN_TIMEOUT_S:.0f} s; exiting", flush=True)
    os._exit(rc)
