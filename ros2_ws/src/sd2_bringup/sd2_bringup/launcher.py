"""The stack launcher behind scripts/run_stack.py.

Starts every node as its own process (as `ros2 launch` would: the executable
from the ament index, a merged parameter file), waits until the graph is
connected, runs a scenario, watches it, stops everything, and writes the run
folder.

The watching node (`stack_monitor`) feeds the same RunMonitor the batch
runner uses, so summary.json means the same thing for both.
"""
from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Optional

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.experimental import EventsExecutor
from rclpy.logging import LoggingSeverity
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from std_srvs.srv import Trigger

from sd2_bag.mcap_bag import recover_if_abandoned
from sd2_bag.recorder_node import RecorderNode, drain
from sd2_common import topics
from sd2_common.discovery import localhost_profile
from sd2_common.ros_utils import LAUNCHER_PID_ENV, TEARDOWN_EXIT, matched_counts, serve_matched, stamp_ns
from sd2_common.ticks import TickPairer
from sd2_control.cog import force_difference
from sd2_control.config import gait_from_params
from sd2_learning.config import reads_effort, reads_tilt
from sd2_msgs.msg import AdaptiveUnitState, FootForces, GaitState, GroundTruth

from .monitor import RunMonitor
from .run_io import (COMPOSE_CHOICES, MAX_DOMAIN_ID, LaunchError, Progress, StallWatch, Terminated,  # noqa: F401
                     domain_arg, positive_int, prepare_out_dir, write_results)
from .scenarios import Episode
from .stack_params import write_params_file

EXECUTABLES = {"sim_node": ("sd2_sim", "sim_node"), "pi_controller": ("sd2_control", "pi_controller"),
               "gait_memory": ("sd2_control", "gait_memory"),
               "adaptive_unit": ("sd2_learning", "adaptive_unit"), "recorder": ("sd2_bag", "recorder"),
               "stack_container": ("sd2_bringup", "stack_container")}


def executable(package: str, name: str) -> str:
    """Return what `ros2 run package name` runs: <prefix>/lib/<package>/<name>."""
    from ament_index_python.packages import PackageNotFoundError, get_package_prefix
    try:
        prefix = get_package_prefix(package)
    except PackageNotFoundError:
        raise LaunchError(f"package {package} not found: did you `source scripts/env.sh`?") from None
    path = os.path.join(prefix, "lib", package, name)
    if not os.access(path, os.X_OK):
        raise LaunchError(f"{path} is not an executable")
    return path


def child_env() -> dict[str, str]:
    env = localhost_profile(dict(os.environ))   # DDS on loopback; the faster discovery profile unless the user has one
    env["PYTHONUNBUFFERED"] = "1"
    env[LAUNCHER_PID_ENV] = str(os.getpid())    # the nodes stop when this process is gone
    return env


@dataclass
class Proc:
    name: str
    popen: subprocess.Popen
    log: Any

    def alive(self) -> bool:
        return self.popen.poll() is None


class ProcessGroup:
    """Node processes, started and stopped as a launch file would."""

    def __init__(self, log_dir: Path) -> None:
        self.log_dir = log_dir
        self.procs: list[Proc] = []

    def start(self, name: str, params_file: Path, extra: tuple[str, ...] = (),
              pre: tuple[str, ...] = ()) -> Proc:
        pkg, exe = EXECUTABLES[name]
        cmd = [executable(pkg, exe), *pre, "--ros-args", "--params-file", str(params_file), *extra]
        log = open(self.log_dir / f"{name}.log", "ab")
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=child_env(),
                             stdin=subprocess.DEVNULL, start_new_session=True)
        proc = Proc(name, p, log)
        self.procs.append(proc)
        return proc

    def dead(self) -> list[Proc]:
        return [p for p in self.procs if not p.alive()]

    def stop(self, names: Optional[set[str]] = None, timeout: float = 10.0) -> dict[str, int]:
        """SIGINT (what Ctrl-C sends a launch file's children), then SIGTERM, then SIGKILL for anything still there.

        Returns exit codes.
        """
        sel = [p for p in self.procs if names is None or p.name in names]
        for p in sel:
            if p.alive():
                p.popen.send_signal(signal.SIGINT)
        codes = {}
        deadline = time.monotonic() + timeout
        for p in sel:
            try:
                codes[p.name] = p.popen.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.popen.terminate()
                try:
                    codes[p.name] = p.popen.wait(3.0)
                except subprocess.TimeoutExpired:
                    p.popen.kill()
                    codes[p.name] = p.popen.wait()
            p.log.close()
        self.procs = [p for p in self.procs if p not in sel]
        return codes


# Each node process runs on rclpy's EventsExecutor (`ros2 run` without the flag: the SingleThreadedExecutor,
# as rclpy.spin): a per-node lockstep walk, recorded, ran at RTF 7.05 against 4.35 (docs/benchmarks.md).
NODE_EXECUTOR = ("--executor", "events")
TRACE_ENV = "SD2_STARTUP_TRACE"   # a file: one JSON line per episode, the start-up's events (seconds from launch)
FORCES_KEPT_NS = 60 * 10**9     # sim time the monitor keeps the forces of each tick for the training steps
# The monitor only watches, and may fall behind the lockstep graph under load: a reader history of
# LOCKSTEP_QOS's 200 overwrote forces it had not taken yet (training steps then went uncounted).
MONITOR_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=100_000, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.VOLATILE)


def unmatched(reports: dict[str, dict]) -> list[str]:
    """List the endpoints in `reports` (node -> sd2_common.ros_utils.matched_counts) not yet matched with all others.

    A publisher must have matched at least every subscription of its topic that the
    reports name, a subscription every publisher: ["node pub /topic 1/2", ...].
    """
    n_pub: dict[str, int] = {}
    n_sub: dict[str, int] = {}
    for r in reports.values():
        for t, ms in r["pub"].items():
            n_pub[t] = n_pub.get(t, 0) + len(ms)
        for t, ms in r["sub"].items():
            n_sub[t] = n_sub.get(t, 0) + len(ms)
    short = []
    for node, r in reports.items():
        for kind, want in (("pub", n_sub), ("sub", n_pub)):
            for t, ms in r[kind].items():
                short += [f"{node} {kind} {t} {m}/{want.get(t, 0)}" for m in ms if m < want.get(t, 0)]
    return short


class StackMonitor(Node):
    """Watches the graph for the launcher.

    Pairs the forces of t with the gait state of t - period (as the
    adaptive unit does) and feeds RunMonitor.
    """

    def __init__(self, monitor: RunMonitor) -> None:
        super().__init__("stack_monitor")
        self.monitor = monitor
        self.pairer = TickPairer()
        self.forces_by_ns: dict[int, tuple] = {}
        self.fell, self.fall_reason = False, ""
        self.margin: Optional[float] = None
        self.au_last: Optional[AdaptiveUnitState] = None
        self.au_pending: list[AdaptiveUnitState] = []
        self.au_done = False
        self.au_done_pp = -1     # static: only the round at this PP ends the episode
        self.df = math.nan
        self.create_subscription(GaitState, topics.GAIT_STATE, self.on_gait, MONITOR_QOS)
        self.create_subscription(FootForces, topics.FOOT_FORCES, self.on_forces, MONITOR_QOS)
        self.create_subscription(GroundTruth, topics.GROUND_TRUTH, self.on_gt, MONITOR_QOS)
        self.create_subscription(AdaptiveUnitState, topics.ADAPTIVE_UNIT_STATE, self.on_au, MONITOR_QOS)
        self.start_client = self.create_client(Trigger, topics.SIM_START)
        self.rejection_clients = {n: self.create_client(Trigger, topics.rejections_service(n))
                                  for n in Stack.NODES}
        self.matched_clients = {n: self.create_client(Trigger, topics.matched_service(n))
                                for n in (*Stack.NODES, "recorder")}

    def on_gt(self, m: GroundTruth) -> None:
        if m.fell and not self.fell:
            self.fell, self.fall_reason = True, m.fall_reason
        self.margin = m.support_margin
        self.monitor.on_support_margin(stamp_ns(m.header.stamp) * 1e-9, m.support_margin, m.torso_yaw)

    def on_gait(self, m: GaitState) -> None:
        self.pairer.add_state(stamp_ns(m.header.stamp), m, int(round(m.setpoint_period * 1e9)))
        self._drain()

    def on_forces(self, m: FootForces) -> None:
        if self.pairer.add_forces(stamp_ns(m.header.stamp), m):
            self._drain()

    def _drain(self) -> None:
        for ns, m, gs in self.pairer.ready():
            g = (m.left_toe, m.left_heel, m.right_toe, m.right_heel)
            self.df = force_difference(g)
            self.monitor.on_tick(ns * 1e-9, g, gs, self.fell, self.fall_reason, self.margin)
            self.forces_by_ns[ns] = (g, gs.phase if gs is not None else 8)
        self._drain_au()
        # Keep a minute of sim time: under load this executor has taken /adaptive_unit/state
        # more than 1 s (the old window) behind /foot_forces, and the training steps whose
        # forces were already pruned went uncounted (35 of 1817 seen; bag and summary disagreed).
        cut = self.pairer.last_ns - FORCES_KEPT_NS
        while self.forces_by_ns:          # handed out in stamp order: the oldest is first
            oldest = next(iter(self.forces_by_ns))
            if oldest >= cut:
                break
            del self.forces_by_ns[oldest]

    def on_au(self, m: AdaptiveUnitState) -> None:
        self.au_pending.append(m)
        self._drain_au()

    def _drain_au(self) -> None:
        """Hand training steps to the monitor once the forces of their stamp have been handed to it."""
        while self.au_pending and stamp_ns(self.au_pending[0].header.stamp) <= self.pairer.last_ns:
            m = self.au_pending.pop(0)
            ns = stamp_ns(m.header.stamp)
            if ns not in self.forces_by_ns:
                continue     # from before this monitor saw the graph
            g, phase = self.forces_by_ns[ns]
            self.monitor.on_training_step(ns * 1e-9, g, phase, m, converged=m.converged,
                                          round_over=not m.active)
            self.au_last = m
            if not m.active and (self.au_done_pp < 0 or int(m.pp) == self.au_done_pp):
                # the round at the episode's PP is over (a static approach's round at an earlier PP is not
                # the end: the batch runner stops on the driver's done, after the held PP's round)
                self.au_done = True


class Stack:
    """Runs episodes on one DDS graph, with one recorder for the whole run."""

    NODES = ("sim_node", "pi_controller", "gait_memory", "adaptive_unit")

    def __init__(self, out: Path, record: bool = True, wall_timeout: float = 3000.0,
                 compose: str = "off", stall_timeout: float = 120.0) -> None:
        if compose not in COMPOSE_CHOICES:
            raise LaunchError(f"compose must be one of {COMPOSE_CHOICES}, not {compose!r}")
        self.compose = compose      # "off": a process per node; else one stack_container and its executor
        self.out = out
        self.log_dir = out / "logs"
        self.log_dir.mkdir(parents=True, exist_ok=True)
        self.group = ProcessGroup(self.log_dir)
        self.record = record
        self.wall_timeout = wall_timeout
        StallWatch(stall_timeout)          # refuse a bad limit before any process starts
        self.stall_timeout = stall_timeout
        self.progress = Progress(sys.stderr.isatty())
        localhost_profile()     # this process's participant too, before rclpy.init
        # Ctrl-C must reach run_stack as KeyboardInterrupt (so it stops the nodes
        # and finishes the bag), not shut the context down mid-take: that makes
        # the executor raise a RuntimeError instead (seen: exit 1, not 130).
        # No use_sim_time: the monitor reads the messages' stamps, never its clock, and a /clock
        # subscription here is one more delivery to another process per tick.
        rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
        self.monitor = RunMonitor()
        self.node = StackMonitor(self.monitor)
        # The EventsExecutor: this monitor takes four messages a tick from the running graph; with the
        # SingleThreadedExecutor that cost 16.8 s of CPU in a 30 s composed walk (5.3 s with this one), on
        # a machine whose 2 cores the graph needs (docs/benchmarks.md, "Executors").
        self.executor = EventsExecutor()
        self.executor.add_node(self.node)
        self.recorder: Optional[Proc] = None     # the recorder process (a process per node)
        self.recorder_node: Optional[RecorderNode] = None     # or the recorder in this process (composed)
        self.wall0 = time.monotonic()
        self.interrupted = False
        self.rejected: dict[str, dict[str, int]] = {}     # node -> reason -> messages
        self.teardown_timeouts: list[str] = []     # nodes whose teardown was cut short, per episode
        self.trace_path = os.environ.get(TRACE_ENV)
        self.trace: list[tuple[float, str]] = []
        self.trace_t0 = time.monotonic()

    def _mark(self, what: str) -> None:
        if self.trace_path:
            self.trace.append((round(time.monotonic() - self.trace_t0, 4), what))

    # ---- graph plumbing
    def spin_for(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=min(0.05, max(0.0, end - time.monotonic())))

    def _check_children(self) -> None:
        dead = self.group.dead()
        if dead:
            p = dead[0]
            tail = (self.log_dir / f"{p.name}.log").read_text(errors="replace").strip().splitlines()[-5:]
            raise LaunchError(f"{p.name} exited with code {p.popen.returncode}:\n  " + "\n  ".join(tail))

    def wait_connected(self, topics_subs: dict[str, int], matched: tuple[str, ...] = (),
                       timeout: float = 60.0) -> None:
        """Until every topic has at least the given number of subscribers and the sim's start service answers.

        And the ~/matched services of the nodes named in `matched` (see wait_matched).
        """
        end = time.monotonic() + timeout
        seen: dict[str, int] = {}
        while True:
            self._check_children()
            counts = {t: self.node.count_subscribers(t) for t in topics_subs}
            if self.trace_path:
                counts["(start service)"] = int(self.node.start_client.service_is_ready())
                for t, c in counts.items():
                    if c != seen.get(t, 0):
                        self._mark(f"{t} {c}")
                        seen[t] = c
            missing = {t: (counts[t], n) for t, n in topics_subs.items() if counts[t] < n}
            services = [self.node.start_client] + [self.node.matched_clients[n] for n in matched]
            if not missing and all(c.service_is_ready() for c in services):
                break
            if time.monotonic() > end:
                raise LaunchError(f"graph not connected after {timeout:.0f} s: subscribers (have, want) {missing}")
            self.spin_for(0.025)
        self._mark("connected")

    def wait_matched(self, names: list[str], timeout: float = 20.0) -> dict:
        """Until every publisher of the graph has matched every subscription of its topic, and back.

        Asks each node's ~/matched (its DDS endpoints' match counts) and compares them with the
        endpoints that the nodes and this monitor report: a lockstep message published before its
        publisher has matched a subscription never reaches it (the first tick's gait state was
        lost so under load). This replaced a fixed 0.5 s wait ("let the matching settle"), which
        cost 0.5 s of every start-up. Returns the last reports.
        """
        end = time.monotonic() + timeout
        while True:
            self._check_children()
            futs = {n: self.node.matched_clients[n].call_async(Trigger.Request()) for n in names}
            t_ask = time.monotonic()
            while not all(f.done() for f in futs.values()) and time.monotonic() - t_ask < 2.0:
                self.executor.spin_once(timeout_sec=0.01)
            reports = {n: json.loads(f.result().message) for n, f in futs.items()
                       if f.done() and f.result() is not None}
            reports["(launcher)"] = matched_counts(self.node)
            short = unmatched(reports) if len(reports) == len(names) + 1 else ["(no answer)"]
            if not short:
                self._mark("matched")
                return reports
            if time.monotonic() > end:
                raise LaunchError(f"graph not matched after {timeout:.0f} s: {short[:4]}")
            self.spin_for(0.01)

    def start_recorder(self, params_file: Path) -> None:
        overrides = {"bag_dir": str(self.out / "bag"), "use_sim_time": True, "discovery_period": 0.1}
        if self.compose != "off":
            # A composed graph's recorder is a node of this process, on this executor, as the monitor is: the
            # graph's topics then go to one process besides the container, not two (the four the monitor
            # reads were sent twice), and one interpreter fewer shares the 2 cores. Recorded 2-step composed
            # walks, alternating: monitor + recorder CPU 6.2-7.0 s against 8.2-10.2 s, running RTF 9.1-10.2
            # against 7.0-9.7 (docs/benchmarks.md, session 17). The cost: a kill -9 of run_stack leaves
            # the bag without its end (its chunks are readable; analyze_bag.py recovers it).
            # Its topic list and 5 s counts went to logs/recorder.log as a process; here they would break the
            # progress line: warnings and errors only, and the counts in logs/recorder.log at the end (close)
            rclpy.logging.set_logger_level("recorder", LoggingSeverity.WARN)
            try:
                self.recorder_node = RecorderNode(
                    parameter_overrides=[Parameter(k, value=v) for k, v in overrides.items()])
            except (ValueError, OSError) as e:
                raise LaunchError(f"recorder: {e}") from e
            serve_matched(self.recorder_node)      # the same start-up handshake as the recorder process
            self.executor.add_node(self.recorder_node)
            return
        # discovery_period 0.1 s (default 0.5 s): the recorder subscribes to a topic at its first poll
        # after it has seen the topic's publisher, and the first tick waits for that (start-up).
        # --executor events: rclpy's EventsExecutor takes each message with less Python (recording RTF).
        self.recorder = self.group.start("recorder", params_file, tuple(
            a for k, v in overrides.items() for a in ("-p", f"{k}:={str(v).lower() if v is True else v}")),
            pre=("--executor", "events"))

    # ---- one episode
    def run_episode(self, ep: Episode) -> dict:
        _, walker = gait_from_params(ep.params["gait_memory"])
        level = walker.library.level_gait
        self.monitor.set_reference(level.x_over_l_level, level.support_margin_level_m)
        if not ep.params["sim_node"].get("initial_positions"):
            # The robot starts in the home posture of the gait it will walk (PP0).
            ep.params["sim_node"]["initial_positions"] = [float(x) for x in walker.current_gait.pps[0]]
        pfile = self.out / f"params{('_' + ep.label) if ep.label else ''}.yaml"
        write_params_file(ep.params, pfile)
        wall_launch = time.monotonic()
        self.trace, self.trace_t0 = [], wall_launch
        if self.record and self.recorder is None and self.recorder_node is None:
            self.start_recorder(pfile)
        if self.compose == "off":
            for name in self.NODES:
                extra = () if name == "sim_node" else ("-p", "use_sim_time:=true")
                self.group.start(name, pfile, extra, pre=NODE_EXECUTOR)
        else:
            # One process: use_sim_time per node section (the sim is the clock's source).
            cfile = pfile.with_name(pfile.stem + "_composed.yaml")
            write_params_file({n: (dict(v) if n == "sim_node" else {**v, "use_sim_time": True})
                               for n, v in ep.params.items()}, cfile)
            pre = ("--nodes", ",".join(self.NODES), "--executor", self.compose)
            if os.environ.get("SD2_CONTAINER_PROFILE"):     # by hand: the per-tick profile in docs/benchmarks.md
                pre += ("--profile", os.environ["SD2_CONTAINER_PROFILE"])
            self.group.start("stack_container", cfile, pre=pre)
        self._mark("processes started")
        learning = ep.params["adaptive_unit"].get("mode", "off") != "off"
        want = {topics.JOINT_STATES: 2, topics.FOOT_FORCES: 2 if learning else 1, topics.JOINT_COMMANDS: 1,
                topics.JOINT_SETPOINTS: 1, topics.GAIT_STATE: 2 if learning else 1}
        if learning:
            want[topics.PP_CORRECTIONS] = 1
            if reads_tilt(ep.params["adaptive_unit"]):
                want[topics.IMU] = 1       # the adaptive unit's roll reflex
            if reads_effort(ep.params["adaptive_unit"]):
                want[topics.JOINT_STATES] += 1   # the adaptive unit's seat reflex reads the efforts
        if self.record:
            want = {t: n + 1 for t, n in want.items()}
            want[topics.GROUND_TRUTH] = 2
        handshake = (*self.NODES, *(("recorder",) if self.record else ()))
        self.wait_connected(want, handshake)
        if self.record:
            self._wait_recorder_topics(want)
            self._mark("recorder subscribed")
        self.wait_matched(list(handshake))
        if ep.learning:   # the round starts at the episode's first tick (as in the batch runner)
            self.monitor.start_round(ep.round_number, ep.pp, float(ep.params["sim_node"].get("time_offset", 0.0)))
        self.node.au_done = False
        self.node.au_done_pp = ep.pp if ep.stop_on_au_done else -1
        self.node.pairer.reset()      # a new sim: its first tick has no gait state before it
        fut = self.node.start_client.call_async(Trigger.Request())
        t_start = time.monotonic()
        while not fut.done():
            self.executor.spin_once(timeout_sec=0.01)     # not spin_for: it would wait out its 0.05 s
            if time.monotonic() - t_start > 10:
                raise LaunchError("sim_node did not answer ~/start")
        wall_first_tick = time.monotonic()
        self._mark("first tick")
        if self.trace_path:
            with open(self.trace_path, "a") as f:
                f.write(json.dumps({"compose": self.compose, "record": self.record, "wall_launch_epoch":
                                    time.time() - (time.monotonic() - wall_launch), "events": self.trace}) + "\n")
        sim_t0 = self.monitor.sim_time
        reason = self._watch(ep)
        wall_stop = time.monotonic()
        self.collect_rejections()
        codes = self.group.stop(self._node_procs())
        # TEARDOWN_EXIT: the node closed its files, then its DDS teardown hung and was cut short (ros_utils)
        hung = sorted(n for n, c in codes.items() if c == TEARDOWN_EXIT)
        if hung:
            self.teardown_timeouts.extend(hung)
            print(f"[warn] {', '.join(hung)}: DDS teardown hung after a clean close; cut short "
                  f"(stacks in logs/)", file=sys.stderr, flush=True)
        bad = {n: c for n, c in codes.items() if c not in (0, -2, 130, TEARDOWN_EXIT)}
        # startup: node processes started -> graph connected and the first tick
        # published; running: first tick -> stop seen (the lockstep loop alone).
        return {"stop_reason": reason, "exit_codes": codes, "bad_exits": bad,
                "startup_wall_s": wall_first_tick - wall_launch, "running_wall_s": wall_stop - wall_first_tick,
                "running_sim_s": self.monitor.sim_time - sim_t0,
                "stop_wall_s": time.monotonic() - wall_stop}

    def collect_rejections(self, timeout: float = 3.0) -> None:
        """Add up each node's count of rejected messages per reason.

        From its ~/rejections service, added up over the episodes.
        """
        futs = {n: c.call_async(Trigger.Request()) for n, c in self.node.rejection_clients.items()
                if c.service_is_ready()}
        end = time.monotonic() + timeout
        while time.monotonic() < end and not all(f.done() for f in futs.values()):
            self.executor.spin_once(timeout_sec=0.05)
        for n, f in futs.items():
            if not f.done() or f.result() is None:
                self.rejected.setdefault(n, {})["(no answer)"] = 1
                continue
            counts = self.rejected.setdefault(n, {})
            for reason, k in json.loads(f.result().message).items():
                counts[reason] = self.rejected.get(n, {}).get(reason, 0) + int(k)

    def _wait_recorder_topics(self, want: dict[str, int], timeout: float = 20.0) -> None:
        """Wait until the recorder subscribed to every topic (it does once it has seen a publisher)."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self._check_children()
            ok = all(any(i.node_name == "recorder" for i in self.node.get_subscriptions_info_by_topic(t))
                     for t in want)
            if ok:
                return
            self.spin_for(0.025)
        raise LaunchError("the recorder did not subscribe to every topic in time")

    def _watch(self, ep: Episode) -> str:
        m = self.monitor
        t_ep0 = m.sim_time
        next_look = 0.0
        stall = StallWatch(self.stall_timeout)
        while True:
            self.executor.spin_once(timeout_sec=0.05)     # one message (EventsExecutor), several per tick
            now = time.monotonic()
            elapsed = now - self.wall0
            au = self.node.au_last
            if now >= next_look:
                # The node processes' liveness (a waitpid each) and the progress line ten times a second,
                # not after every message: they were 8 % of this process's CPU, which shares the 2 cores
                # with the lockstep chain. The stop conditions below are still looked at per message.
                next_look = now + 0.1
                self._check_children()
                rtf = (m.sim_time / elapsed) if elapsed > 0 else 0.0
                train = (f"train {au.training_step} df {au.df:+.1f} N (bal {au.df_bal:+.1f})" if au is not None
                         else f"df {self.node.df:+.1f} N")
                self.progress.show(f"[{ep.label or 'run'}] t={m.sim_time:7.2f} s  rtf {rtf:5.2f}  "
                                   f"step {m.steps_completed}  {train}")
                idle = stall.stalled(m.sim_time, now)
                if idle is not None:
                    raise LaunchError(f"simulated time has not moved for {idle:.0f} s of wall time (t = "
                                      f"{m.sim_time:.3f} s, --stall-timeout {self.stall_timeout:g}): a node "
                                      f"refused or lost a message; see {self.log_dir}")
            if self.node.fell or m.fell:
                if not m.fell:     # seen in /ground_truth before the forces of that tick
                    m.fell, m.fall_reason = True, self.node.fall_reason
                return "fell"
            if ep.stop_steps is not None and m.steps_completed >= ep.stop_steps:
                return "steps"
            if ep.stop_on_au_done and self.node.au_done and not m.post_round_pending():
                # after the round's end X/L (1 s held, RunMonitor.POST_ROUND_SETPOINTS), as the batch runner
                return "converged" if (au is not None and au.converged) else "max_training_steps"
            if m.sim_time - t_ep0 > ep.max_sim_time:
                return "max_sim_time"
            if elapsed > self.wall_timeout:
                raise LaunchError(f"wall-clock timeout after {elapsed:.0f} s")

    def _node_procs(self) -> set[str]:
        return set(self.NODES) if self.compose == "off" else {"stack_container"}

    # ---- the end
    def close(self) -> dict:
        self.progress.done()
        self.group.stop(self._node_procs())
        info: dict[str, Any] = {"rejected_messages": self.rejected, "teardown_timeouts": self.teardown_timeouts}
        if self.recorder_node is not None:
            drain(self.executor, self.recorder_node)
            self.recorder_node.close()
            counts = self.recorder_node.counts
            (self.log_dir / "recorder.log").write_text(
                f"recorder in run_stack (composed graph): {sum(counts.values())} messages to {self.out / 'bag'}\n"
                + "".join(f"  {t}: {n}\n" for t, n in sorted(counts.items())))
            self.executor.remove_node(self.recorder_node)
            self.recorder_node.destroy_node()
            info["recorder_exit"] = 0
        if self.recorder is not None:
            codes = self.group.stop({"recorder"}, timeout=15.0)
            info["recorder_exit"] = codes.get("recorder")
            # A recorder that died before finishing: the rewritten bag holds every readable message
            # of the damaged file (no .partial copy beside it, see recover_if_abandoned)
            rep = recover_if_abandoned(self.out / "bag")
            if rep is not None:
                info["bag_recovered"] = {"messages": rep.message_count, "error": rep.error}
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown()
        return info


def nodes_on_domain(domain: int, listen_s: float = 1.0) -> list[str]:
    """List the nodes seen on ROS_DOMAIN_ID `domain` within listen_s (this probe's own node excluded)."""
    localhost_profile()     # Fast DDS reads its profile once per process: set it before the first participant
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain, signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = Node("sd2_domain_probe", context=ctx)
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        end = time.monotonic() + listen_s
        others: list[str] = []
        while time.monotonic() < end and not others:
            ex.spin_once(timeout_sec=0.1)
            others = sorted({n for n, _ in node.get_node_names_and_namespaces() if n != "sd2_domain_probe"})
        ex.shutdown()
        node.destroy_node()
    finally:
        rclpy.try_shutdown(context=ctx)
    return others


def free_domain_id(start: int, tries: int = 20, listen_s: float = 3.0) -> int:
    """Find a ROS_DOMAIN_ID on which no other node is seen.

    So that two runs on one machine never mix their topics (same-domain runs did: a
    level walk was stopped by a concurrent run's fall). Tries start, start+1, ...
    (10..99).
    """
    for k in range(tries):
        d = 10 + (start - 10 + k) % 90
        if not nodes_on_domain(d, listen_s):
            return d
    raise LaunchError(f"no free ROS_DOMAIN_ID found in {tries} tries; pass --domain-id")


# Discovery on loopback: a process's first probe sees a node in ~0.05 s, a
# later probe in the same process only after 2.2-3.1 s (measured on the
# loaded 2-core machine); a probe stops as soon as it sees a node.
DOMAIN_LISTEN_S = 5.0


def choose_domain(requested: Optional[str], join: bool = False, env: Optional[dict] = None,
                  listen_s: float = DOMAIN_LISTEN_S) -> int:
    """Choose the graph's ROS_DOMAIN_ID as ROS users expect it.

    --domain-id, else $ROS_DOMAIN_ID, else 0 (so `ros2 topic echo` in another shell
    sees the graph). A domain on which other nodes are already seen is refused (a
    second graph there answered the first one's joint states and knocked its robot
    over) unless `join`; 'auto' searches for a free domain.
    """
    env = os.environ if env is None else env
    if requested == "auto":
        return free_domain_id(start=10 + os.getpid() % 90)
    if requested is not None:
        d = int(requested)
    else:
        text = env.get("ROS_DOMAIN_ID", "").strip()
        try:
            d = int(text) if text else 0
        except ValueError:
            raise LaunchError(f"$ROS_DOMAIN_ID={text!r} is not an integer domain id") from None
        if not 0 <= d <= MAX_DOMAIN_ID:
            raise LaunchError(f"$ROS_DOMAIN_ID={d} is outside 0..{MAX_DOMAIN_ID}")
    if not join:
        others = nodes_on_domain(d, listen_s)
        if others:
            shown = ", ".join(others[:6]) + (", ..." if len(others) > 6 else "")
            raise LaunchError(f"ROS domain {d} is in use: nodes {shown} are already running there. "
                              f"Stop them, pick another domain (--domain-id N or --domain-id auto), "
                              f"or pass --join to run beside them")
    return d
