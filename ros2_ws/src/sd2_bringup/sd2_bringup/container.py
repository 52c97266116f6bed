"""All robot-side nodes of the graph in one process, on one executor.

    stack_container [--nodes sim_node,pi_controller,...] [--executor single|events] --ros-args --params-file F

What a component container does in C++ (rclcpp_components), for the rclpy
nodes of this project: the same node classes, parameters (one file, one
section per node name), topics and services as when each node runs as its
own process, but one Python interpreter (one import of rclpy and MuJoCo:
faster start-up) and no context switch between processes per lockstep tick.
`run_stack.py --compose` starts this instead of one process per node
(with $SD2_CONTAINER_PROFILE=PATH set, under --profile PATH);
scripts/benchmark.py measures both. Ctrl-C / SIGTERM stops every node,
each closing its own files, as their own main() would.
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Callable, Optional

from rclpy.node import Node
from rclpy.utilities import remove_ros_args

from sd2_common.ros_utils import EXECUTORS, spin_nodes


def _sim() -> Node:
    from sd2_sim.sim_node import SimNode
    return SimNode()


def _pi() -> Node:
    from sd2_control.pi_controller_node import PIControllerNode
    return PIControllerNode()


def _gait() -> Node:
    from sd2_control.gait_memory_node import GaitMemoryNode
    return GaitMemoryNode()


def _au() -> Node:
    from sd2_learning.adaptive_unit_node import AdaptiveUnitNode
    return AdaptiveUnitNode()


FACTORIES: dict[str, Callable[[], Node]] = {
    "sim_node": _sim, "pi_controller": _pi, "gait_memory": _gait, "adaptive_unit": _au}


def parse(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="stack_container", description=__doc__.split("\n")[0])
    ap.add_argument("--nodes", default=",".join(FACTORIES),
                    help=f"comma-separated node names to run (default: all of {', '.join(FACTORIES)})")
    ap.add_argument("--executor", choices=EXECUTORS, default="single",
                    help="rclpy SingleThreadedExecutor (default) or rclpy.experimental.EventsExecutor")
    ap.add_argument("--profile", default=None, metavar="PATH",
                    help="run under cProfile and write the stats here at exit (python -m pstats PATH)")
    a = ap.parse_args(argv)
    names = [n for n in a.nodes.split(",") if n]
    unknown = [n for n in names if n not in FACTORIES]
    if unknown or not names:
        ap.error(f"unknown node(s) {unknown}; known: {sorted(FACTORIES)}")
    a.names = names
    return a


def main(args: Optional[list[str]] = None) -> int:
    argv = list(sys.argv if args is None else args)
    a = parse(remove_ros_args(argv)[1:])
    run = lambda: spin_nodes([FACTORIES[n] for n in a.names], argv,   # noqa: E731
                             events_executor=a.executor == "events")
    if not a.profile:
        return run()
    import cProfile
    import time
    # $SD2_PROFILE_CLOCK=thread: the main thread's CPU time (not the wall clock, which counts waiting)
    prof = cProfile.Profile(time.thread_time) if os.environ.get("SD2_PROFILE_CLOCK") == "thread" else cProfile.Profile()
    try:
        return prof.runcall(run)
    finally:
        prof.dump_stats(a.profile)


if __name__ == "__main__":
    raise SystemExit(main())
