#!/usr/bin/env python3
"""Run the whole SD-2 graph for one scenario, record it to MCAP, summarise it.

    python scripts/run_stack.py level-walk --steps 2
    python scripts/run_stack.py slope-walk --slope 5 --steps 1
    python scripts/run_stack.py static --slope 3 --pp 2 --rounds 1 --neurons-out n3.json
    python scripts/run_stack.py pseudo-dynamic --slope 5 --rounds 6
    python scripts/run_stack.py course --slope 5 --steps 4
    python scripts/run_stack.py climb --slope 3 --steps 8      # level, then the slope, learning where needed

Every node runs as its own process, with its package's YAML parameters, then
--params FILE (repeatable: later files win), then the scenario's settings. `--backend batch` runs the same
episodes through the batch runner instead (the same cores in one loop, no
DDS; bit-identical to the lockstep graph) and writes the same summary.json
(with --record the same bag topics and messages; no ROS domain is used). Output in --out DIR (default
runs/<time>-<scenario>/): summary.json, params*.yaml, logs/, bag/ (rosbag2
layout, MCAP). Exit 0 on success, 1 on a failure (message on stderr), 2 on
refused input (options, parameter files, --out, a busy ROS domain: nothing is
started and no folder is made), 130 on Ctrl-C and 143 on SIGTERM (the bag is
still finalised). The graph's ROS domain: --domain-id, else $ROS_DOMAIN_ID,
else 0; refused if other nodes are already there (--join to run beside them,
--domain-id auto for a free one).
"""
from __future__ import annotations

import argparse
import os
import signal
import sys
import time
from datetime import datetime
from pathlib import Path

from sd2_bringup.backends import BACKENDS, run_batch, scenario_summary
from sd2_bringup.run_io import (COMPOSE_CHOICES, LaunchError, Progress, StallWatch, Terminated, domain_arg,
                                positive_int, prepare_out_dir, write_results)
from sd2_bringup.scenarios import SCENARIOS, course_blend_error, episodes
from sd2_bringup.stack_params import check_stack_params
from sd2_common.discovery import local_discovery

local_discovery()

ROOT = Path(__file__).resolve().parents[1]


def parse_args(argv=None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", choices=SCENARIOS)
    ap.add_argument("--steps", type=positive_int, default=None,
                    help="steps to walk (level-walk, slope-walk, course, climb)")
    ap.add_argument("--slope", type=float, default=None, help="slope, deg, uphill positive")
    ap.add_argument("--pp", type=int, default=2, help="static: primitive point trained (0..7)")
    ap.add_argument("--rounds", type=int, default=1, help="static: training rounds; pseudo-dynamic: steps in all")
    ap.add_argument("--neurons-in", default=None, help="neuron values to start from (JSON)")
    ap.add_argument("--neurons-out", default=None, help="write the trained neuron values here (JSON)")
    ap.add_argument("--course-start", type=float, default=None,
                    help="course, climb: m of level ground before the slope (default course 0.3, climb 0.7)")
    ap.add_argument("--course-blend", type=float, default=None, metavar="M",
                    help="course, climb: a staged course, the inclination growing over M m of ground in "
                         "pieces of at most 1 deg (default: one edge; at most 10 m)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=None, help="run folder (default runs/<time>-<scenario>)")
    ap.add_argument("--mode", choices=("lockstep", "paced"), default="lockstep")
    ap.add_argument("--backend", choices=BACKENDS, default="graph",
                    help="graph: every node a process on DDS; batch: the same cores in one loop "
                         "(lockstep only; the same summary.json and bag)")
    ap.add_argument("--rtf", type=float, default=1.0, help="paced: real-time factor")
    ap.add_argument("--params", action="append", default=None, metavar="FILE",
                    help="ROS 2 parameter file with overrides (node_name: ros__parameters:); repeat it to layer "
                         "several, later files win (as several --params-file for one node)")
    ap.add_argument("--no-record", action="store_true", help="graph: do not record a bag (recorded by default)")
    ap.add_argument("--record", action="store_true",
                    help="batch: write OUT/bag/ too (the graph's topics and messages; slower). The graph always "
                         "records unless --no-record")
    ap.add_argument("--video", action="store_true",
                    help="render the run offscreen into OUT/run<N>.gif (one per episode; slower)")
    ap.add_argument("--compose", choices=COMPOSE_CHOICES, default="off",
                    help="graph: 'off' runs each node in its own process (as `ros2 run`); 'single' or 'events' "
                         "runs them all in one stack_container process on that rclpy executor (the recorder then runs "
                         "in run_stack's own process)")
    ap.add_argument("--timeout", type=float, default=3000.0, help="wall-clock limit, s")
    ap.add_argument("--stall-timeout", type=float, default=120.0,
                    help="graph: stop with an error when simulated time has not moved for this many s of wall "
                         "time (a node refused or lost a message; 0: never)")
    ap.add_argument("--domain-id", type=domain_arg, default=None,
                    help="ROS_DOMAIN_ID of the graph: an integer, or 'auto' for one on which no other "
                         "node is seen (default: $ROS_DOMAIN_ID if set, else 0). A domain with other "
                         "nodes on it is refused unless --join")
    ap.add_argument("--join", action="store_true",
                    help="run even if other nodes are already on the domain (they will see each other)")
    a = ap.parse_args(argv)
    if a.slope is not None and not -20.0 <= a.slope <= 20.0:
        ap.error("--slope must be within -20..20 deg")
    if not 0 <= a.pp <= 7:
        ap.error("--pp must be 0..7")
    if a.rounds < 1:
        ap.error("--rounds must be >= 1")
    if a.scenario == "pseudo-dynamic" and a.rounds < 3:
        ap.error("pseudo-dynamic needs --rounds >= 3 (round 1 level, 2 slope unlearned, learning from 3)")
    if a.neurons_in and not os.path.exists(a.neurons_in):
        ap.error(f"--neurons-in {a.neurons_in} does not exist")
    try:
        StallWatch(a.stall_timeout)       # the launcher's own check, before anything starts
    except ValueError as e:
        ap.error(f"--stall-timeout: {e}")
    if a.record and a.no_record:
        ap.error("--record and --no-record contradict each other")
    if course_blend_error(a.scenario, a.course_blend):
        ap.error(course_blend_error(a.scenario, a.course_blend))
    if a.backend == "batch" and a.mode != "lockstep":
        ap.error("--backend batch runs in lockstep only (there is no wall clock to pace)")
    return a


def run_batch_backend(a, out: Path, eps):
    """--backend batch: the scenario through the batch runner (progress on a TTY)."""
    prog = Progress(sys.stderr.isatty())

    def show(k, m):
        el = time.monotonic() - prog.wall0
        prog.show(f"[batch] t={m.sim_time:7.2f} s  rtf {m.sim_time / el if el > 0 else 0:5.1f}  "
                  f"step {m.steps_completed}  training steps {sum(r.training_steps for r in m.rounds)}")
    if a.video:   # as the graph's loop below: one GIF per episode
        for i, ep in enumerate(eps):
            ep.params["sim_node"]["video_path"] = str(out / f"run{i + 1}.gif")
    try:
        return run_batch(a, out, progress=show, eps=eps, bag=a.record)
    finally:
        prog.done()


def graph_launcher():
    """Import the graph launcher (rclpy) for --backend graph only: a batch run never loads rclpy."""
    from sd2_bringup import launcher
    return launcher


def refuse(msg: str) -> int:
    print(f"run_stack: error: {msg}", file=sys.stderr)
    return 2


def main(argv=None) -> int:
    a = parse_args(argv)
    out = Path(a.out) if a.out else ROOT / "runs" / f"{datetime.now():%Y%m%d-%H%M%S}-{a.scenario}"
    # Everything a user gave is checked before anything starts or is made.
    try:
        eps = list(episodes(a, out))
        for ep in eps:
            check_stack_params(ep.params, " + ".join(a.params) if a.params else "parameters")
    except (ValueError, FileNotFoundError) as e:
        return refuse(str(e))
    try:
        if a.backend == "graph":
            os.environ["ROS_DOMAIN_ID"] = str(graph_launcher().choose_domain(a.domain_id, a.join))
        prepare_out_dir(out)
    except LaunchError as e:
        return refuse(str(e))
    wall0 = time.monotonic()
    stack = None
    m = None
    results, status, error = [], "ok", ""

    signals_seen: list[int] = []

    def on_signal(signum, frame):
        signals_seen.append(signum)
        raise (Terminated if signum == signal.SIGTERM else KeyboardInterrupt)
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    try:
        if a.backend == "batch":
            m, results = run_batch_backend(a, out, eps)
        else:
            stack = graph_launcher().Stack(out, record=not a.no_record, wall_timeout=a.timeout, compose=a.compose,
                                           stall_timeout=a.stall_timeout)
        for ep in (eps if stack is not None else ()):
            ep.params["sim_node"]["time_offset"] = (stack.monitor.sim_time + 0.028) if results else 0.0
            if a.video:
                ep.params["sim_node"]["video_path"] = str(out / f"run{len(results) + 1}.gif")
            res = stack.run_episode(ep)
            res["label"] = ep.label
            results.append(res)
            if res["bad_exits"]:
                raise LaunchError(f"nodes exited badly: {res['bad_exits']} (see {out / 'logs'})")
            if res["stop_reason"] == "fell":
                break
    except KeyboardInterrupt:
        status, error = "interrupted", "interrupted by the user (SIGINT)"
    except Terminated:
        status, error = "terminated", "terminated by SIGTERM"
    except (LaunchError, ValueError, FileNotFoundError) as e:
        # before RuntimeError, which LaunchError is: a stall or the wall timeout is a failed run with its
        # summary.json, not a traceback
        status, error = "error", str(e)
    except RuntimeError:
        # Raised inside rclpy's C++ take (pybind11 cannot carry the signal
        # handler's exception out of it, SIGTERM's or Ctrl-C's alike): the
        # signal is what happened, not an error.
        if not signals_seen:
            raise
        status, error = (("interrupted", "interrupted by the user (SIGINT)") if signals_seen[0] == signal.SIGINT
                         else ("terminated", "terminated by SIGTERM"))
    finally:
        info = stack.close() if stack is not None else {}
    wall = time.monotonic() - wall0
    m = stack.monitor if stack is not None else m
    summary = scenario_summary(a, a.backend, status, error, wall, results, info, m)
    done = write_results(out, summary, a.neurons_out)
    if a.neurons_out and done["neurons_out"] is None:
        print(f"warning: {a.neurons_out} not written: the run did not succeed", file=sys.stderr)
    print(f"run folder: {out}" + (f" (graph on ROS_DOMAIN_ID={os.environ['ROS_DOMAIN_ID']})"
                                  if a.backend == "graph" else " (batch backend)"))
    if m is not None:
        xl = ", ".join("-" if x is None else f"{x:.3f}" for x in summary.get("cog_x_over_l_by_pp", []))
        print(f"{a.scenario}: sim {summary.get('sim_time_s', 0):.1f} s in {wall:.1f} s wall "
              f"(rtf {summary.get('real_time_factor', 0):.2f}), steps {summary.get('steps_completed')}, "
              f"fell {summary.get('fell')}; X/L by PP: {xl}")
        for r in summary.get("rounds", []):
            print(f"  round {r['round']}: {r['training_steps']} training steps, converged {r['converged']}, "
                  f"X/L {r['cog_x_over_l_start']} -> {r['cog_x_over_l_end']}"
                  + (f" (mean over 1 s held after: {r['cog_x_over_l_after']:.4f})"
                     if r.get("cog_x_over_l_after") is not None else ""))
    if status != "ok":
        print(f"error: {error}", file=sys.stderr)
        return {"interrupted": 130, "terminated": 143}.get(status, 1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
