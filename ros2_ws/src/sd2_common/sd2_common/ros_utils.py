"""The little rclpy glue every sd2 node shares.

Parameters declared from the cores' specs (with descriptors and ranges),
stamps, QoS, and main().
"""
from __future__ import annotations

import faulthandler
import math
import os
import signal
import sys
import threading
import time
from typing import Any, Callable, Mapping, Optional, Sequence

import rclpy
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import ParameterException, ParameterUninitializedException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from .discovery import local_discovery
from .params import ParamSpec, resolve
from .stamps import stamp_ns, to_stamp  # noqa: F401 - the nodes' stamp helpers, re-exported

# Lockstep must lose nothing: reliable, and deep enough for a slow subscriber.
LOCKSTEP_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=200,
                          reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE)

_EMPTY_TYPES = {float: Parameter.Type.DOUBLE_ARRAY, str: Parameter.Type.STRING_ARRAY}


READ_ONLY_REASON = "read-only: the node builds its core from it at start; restart the node to change it"


def declare_specs(node: Node, specs: Mapping[str, ParamSpec],
                  empty_list_types: Optional[Mapping[str, type]] = None,
                  live: Optional[Mapping[str, str]] = None) -> dict[str, Any]:
    """Declare every parameter of `specs` and return the resolved, validated values.

    Names in `live` (name -> what a change does) can be set at run time (see
    on_live_parameters); the others are read-only (the cores are built once
    at start), with the reason in their descriptor.
    """
    empty_list_types = empty_list_types or {}
    live = live or {}
    values: dict[str, Any] = {}
    for name, (default, desc, rng) in specs.items():
        ro = name not in live
        note = READ_ONLY_REASON if ro else "settable at run time: " + live[name]
        d = ParameterDescriptor(description=f"{desc} [{note}]", read_only=ro)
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


def on_live_parameters(node: Node, specs: Mapping[str, ParamSpec], values: Mapping[str, Any],
                       apply: Callable[[dict[str, Any]], None]) -> None:
    """Check and apply run-time changes (`ros2 param set`, set_parameters) of the live parameters.

    The new set of values is checked as at start (type, range, the core's own checks
    in `apply`) and applied as a whole, or refused with the reason; nothing changes
    on a refusal. (Read-only names are refused by rclpy before this is called.)
    """
    from rcl_interfaces.msg import SetParametersResult
    current = dict(values)

    def callback(params) -> SetParametersResult:
        cand = dict(current)
        for prm in params:
            if prm.name in specs:
                v = prm.value
                cand[prm.name] = list(v) if isinstance(v, (list, tuple)) or hasattr(v, "tolist") else v
        if cand == current:
            return SetParametersResult(successful=True)
        try:
            new = resolve(specs, cand, node.get_name())
            apply(new)
        except (ValueError, TypeError) as e:
            node.get_logger().error(f"parameter change refused: {e}")
            return SetParametersResult(successful=False, reason=str(e))
        changed = {k: new[k] for k in new if new[k] != current.get(k)}
        current.update(new)
        node.get_logger().info(f"parameters set at run time: {changed}")
        return SetParametersResult(successful=True)

    node.add_on_set_parameters_callback(callback)


def check_no_unknown_overrides(node: Node, specs: Mapping[str, Any]) -> None:
    """Refuse a --params-file or -p name this node does not declare.

    It would be ignored by rclpy without a word: refuse it, naming it and the node.
    """
    given = set(getattr(node, "_parameter_overrides", {}) or {})
    unknown = sorted(given - set(specs) - {"use_sim_time"})
    if unknown:
        raise ValueError(f"{node.get_name()}: unknown parameter(s) {unknown}")


EXECUTORS = ("single", "events")


def executor_choice(args=None, default: str = "single") -> str:
    """Return the `--executor single|events` of a node's command line (before --ros-args); ValueError if unknown.

    single: rclpy's SingleThreadedExecutor (what rclpy.spin uses); events:
    rclpy.experimental.EventsExecutor, which takes a message with much less
    Python per callback (it does not rebuild a wait set for each one).
    """
    from rclpy.utilities import remove_ros_args
    argv = remove_ros_args(list(sys.argv if args is None else args))[1:]
    if "--executor" not in argv:
        return default
    i = argv.index("--executor")
    choice = argv[i + 1] if i + 1 < len(argv) else ""
    if choice not in EXECUTORS:
        raise ValueError(f"--executor must be one of {', '.join(EXECUTORS)}, not {choice!r}")
    return choice


def make_executor(choice: str):
    """Return a new executor of one of EXECUTORS (see executor_choice)."""
    if choice == "events":
        from rclpy.experimental import EventsExecutor
        return EventsExecutor()
    if choice == "single":
        return SingleThreadedExecutor()
    raise ValueError(f"executor must be one of {', '.join(EXECUTORS)}, not {choice!r}")


def spin_node(factory: Callable[[], Node], args=None) -> int:
    """Run one node: the main() of every node (see spin_nodes), on the executor `--executor` names."""
    try:
        choice = executor_choice(args)
    except ValueError as e:
        print(f"[error] {e}", flush=True)
        return 2
    return spin_nodes([factory], args, events_executor=choice == "events")


def spin_until_stopped(executor, stop: dict) -> None:
    """spin_once until stop["requested"] is set (the signal handlers set it) or the context is shut down."""
    while not stop["requested"] and rclpy.ok():
        executor.spin_once(timeout_sec=0.1)


def share_sim_clock(nodes: Sequence[Node]) -> int:
    """Drive a composition's use_sim_time clocks from one /clock subscription; return how many were dropped.

    Each rclpy node's TimeSource subscribes to /clock on its own: in one process that is one
    delivery, one Clock message built in Python and one callback per node per tick, for the
    same time. The first node whose TimeSource is on sim time keeps its subscription; the
    others' clocks are attached to that TimeSource and their own subscriptions destroyed. Their
    clocks read the same /clock stamps (set by one callback instead of several), their
    use_sim_time parameter stays as given, and setting it false still puts that node's clock
    back on the system time (its own TimeSource keeps the clock and its parameter callback).
    """
    shared = None
    dropped = 0
    for node in nodes:
        ts = getattr(node, "_time_source", None)      # rclpy.node.Node's TimeSource (no public accessor)
        if ts is None or not ts.ros_time_is_active or ts._clock_sub is None:
            continue
        if shared is None:
            shared = ts
            continue
        ts.detach_node()                  # destroys this node's /clock subscription
        shared.attach_clock(node.get_clock())
        dropped += 1
    return dropped


def spin_nodes(factories: Sequence[Callable[[], Node]], args=None, events_executor: bool = False) -> int:
    """Run nodes in this process on one executor until Ctrl-C (SIGINT) or SIGTERM.

    Then close each node (its own files first), destroy them and shut down
    cleanly (exit 0). One factory is a node's own main(); several are a
    composition (sd2_bringup's stack_container), as a component container
    would run them.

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
    nodes: list[Node] = []
    executor = make_executor("events" if events_executor else "single")
    rc = 0
    parent = ParentWatch().start()
    try:
        for factory in factories:
            nodes.append(factory())
            serve_matched(nodes[-1])
            executor.add_node(nodes[-1])
        share_sim_clock(nodes)
        spin_until_stopped(executor, stop)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ValueError, ParameterException, FileNotFoundError) as e:   # bad parameters
        print(f"[error] {e}", flush=True)
        rc = 2
    finally:
        for node in nodes:
            if parent.gone():
                node.get_logger().error(f"the launcher (pid {parent.ppid}) is gone; shutting down")
                node.orphaned = True     # close(): what the node writes now marks the run as failed
            close = getattr(node, "close", None)
            if close is not None:
                close()          # the node's own results (files) first
        # Tearing down the DDS entities has been seen to hang for over 13 s
        # (a node SIGKILLed by the launcher after a finished round); everything
        # the node owes is done by now, so do not let it hang the graph's stop.
        guard = threading.Timer(TEARDOWN_TIMEOUT_S, _forced_exit, args=(rc,))
        guard.daemon = True
        guard.start()
        # The guard is a Python thread: a teardown stuck in C++ with the GIL held starves it (seen in CI:
        # gait_memory logged its close() and was SIGKILLed 13 s later, the guard's line never printed).
        # faulthandler's watchdog is a C thread: it prints every thread's Python stack, so the next such
        # hang says where it was. Then, after a clean run, the kernel ends the process (SIGALRM's default
        # action needs no GIL): TEARDOWN_EXIT, which the launcher reads as the Python guard's exit, a clean
        # run whose teardown hung (check 10 saw exit 1 here fail a static round whose results were written).
        # After a failed run (rc != 0) faulthandler exits with 1, which stays a failure.
        faulthandler.dump_traceback_later(TEARDOWN_TIMEOUT_S + 1.5, exit=rc != 0)
        if rc == 0:
            signal.signal(signal.SIGALRM, signal.SIG_DFL)
            signal.alarm(int(TEARDOWN_TIMEOUT_S + 2.0))
        for node in nodes:
            executor.remove_node(node)
            node.destroy_node()
        executor.shutdown()
        rclpy.try_shutdown()
        signal.alarm(0)
        faulthandler.cancel_dump_traceback_later()
        guard.cancel()
    return rc


TEARDOWN_TIMEOUT_S = 5.0
TEARDOWN_EXIT = -signal.SIGALRM
"""Popen return code of a node whose run ended cleanly but whose DDS teardown hung with the GIL held."""


class Rejections:
    """The node side of sd2_common.checks.

    Every rejected message is counted per reason and logged with its reason;
    `~/rejections` (std_srvs/Trigger) answers the counts as JSON {reason: count},
    which the launcher puts in summary.json (`rejected_messages`); close() logs
    them.
    """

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


# Topics every rclpy node has, which no sd2 node relies on: left out of ~/matched.
UNMATCHED_TOPICS = ("/rosout", "/parameter_events")


def matched_counts(node: Node) -> dict:
    """{"pub": {topic: [matched subscriptions of each publisher]}, "sub": {topic: [matched publishers ...]}}.

    The DDS side of each of the node's endpoints (what the launcher's graph view
    cannot see): a reliable message reaches a subscription only once its publisher
    has matched it, so a lockstep graph's first tick waits for these.
    """
    out: dict = {"pub": {}, "sub": {}}
    for p in node.publishers:
        if p.topic_name not in UNMATCHED_TOPICS:
            out["pub"].setdefault(p.topic_name, []).append(p.get_subscription_count())
    for s in node.subscriptions:
        if s.topic_name not in UNMATCHED_TOPICS:
            out["sub"].setdefault(s.topic_name, []).append(s.get_publisher_count())
    return out


def serve_matched(node: Node) -> None:
    """Give `node` the `~/matched` service (std_srvs/Trigger, JSON of matched_counts) the launcher asks at start-up."""
    import json

    from std_srvs.srv import Trigger

    def serve(req, res):
        res.success, res.message = True, json.dumps(matched_counts(node), sort_keys=True)
        return res
    node.create_service(Trigger, "~/matched", serve)


LAUNCHER_PID_ENV = "SD2_LAUNCHER_PID"


class ParentWatch:
    """Watch whether the process that started this one died.

    A node started by a launcher stops, finishing its files, when the launcher dies
    however it died (kill -9 included): its parent pid changes when it is
    re-parented. The launcher names itself in $SD2_LAUNCHER_PID, so a node that was
    still importing when the launcher died (already re-parented when this starts)
    stops too. Without it, the parent at start is watched; a node whose parent is
    init from the start is never stopped by this.

    start() polls in a daemon thread and sends this process SIGTERM (the node's own
    clean stop) when the parent is gone, so it works while the node is still being
    built, not only while it spins.
    """

    def __init__(self, period_s: float = 0.25) -> None:
        env = os.environ.get(LAUNCHER_PID_ENV, "")
        self.ppid = int(env) if env.isdigit() else os.getppid()
        self.period_s = period_s
        self.fired = False

    def gone(self) -> bool:
        return self.ppid != 1 and os.getppid() != self.ppid

    def start(self) -> "ParentWatch":
        def run() -> None:
            while not self.gone():
                time.sleep(self.period_s)
            self.fired = True
            print(f"[error] the launcher (pid {self.ppid}) is gone; shutting down", flush=True)
            os.kill(os.getpid(), signal.SIGTERM)
        threading.Thread(target=run, name="parent_watch", daemon=True).start()
        return self


def _forced_exit(rc: int) -> None:
    print(f"[warn] ROS teardown did not finish in {TEARDOWN_TIMEOUT_S:.0f} s; exiting", flush=True)
    os._exit(rc)
