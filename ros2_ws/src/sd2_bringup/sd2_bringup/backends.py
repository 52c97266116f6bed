"""What a scenario run writes, whichever backend ran it, and the batch backend itself.

No ROS here.

run_stack.py runs a scenario either on the ROS graph (launcher.Stack: each
node a process) or with `--backend batch` through `run_batch`: the same
episodes (scenarios.episodes), the same cores in one loop
(batch.run_scenario), one RunMonitor for the whole run as the launcher has.
Both end in `scenario_summary`, so summary.json has the same keys and
meanings; scripts/sweep.py calls `run_batch` for every cell.
"""
from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any, Callable, Optional

from sd2_control.config import gait_from_params
from sd2_common.fileio import nan_to_none

from .batch import run_scenario
from .monitor import RunMonitor
from .scenarios import episodes
from .stack_params import write_params_file

BACKENDS = ("graph", "batch")
DEFAULT_SLOPE = {"level-walk": 0.0, "slope-walk": 5.0, "static": 3.0}


def scenario_summary(a, backend: str, status: str, error: str, wall: float, results: list[dict],
                     info: dict, monitor: Optional[RunMonitor]) -> dict[str, Any]:
    """summary.json of a run (a = run_stack's options)."""
    summary = {
        "scenario": a.scenario, "seed": a.seed, "mode": a.mode, "backend": backend,
        "slope_deg": a.slope if a.slope is not None else DEFAULT_SLOPE.get(a.scenario, 5.0),
        "status": status, "error": error,
        "wall_time_s": wall,
        "episodes": results, **info,
    }
    if monitor is not None:
        s = monitor.summary()
        summary.update(s)
        summary["real_time_factor"] = s["sim_time_s"] / wall if wall > 0 else 0.0
    return nan_to_none(summary)


def prepare_episode(ep) -> Path:
    """Do what the launcher does before it starts an episode's nodes.

    The robot in the home posture of the gait it will walk (PP0), unless given.
    """
    if not ep.params["sim_node"].get("initial_positions"):
        _, walker = gait_from_params(ep.params["gait_memory"])
        ep.params["sim_node"]["initial_positions"] = [float(x) for x in walker.current_gait.pps[0]]
    return ep


def run_batch(a, out: Path, progress: Optional[Callable] = None,
              eps: Optional[list] = None) -> tuple[RunMonitor, list[dict]]:
    """Run the scenario's episodes (default: scenarios.episodes(a, out)) through the batch runner.

    Params files as the launcher writes them.
    Returns the monitor and one dict per episode (label, stop_reason) as the
    launcher's `episodes` list.
    """
    monitor = RunMonitor()
    eps = list(episodes(a, out)) if eps is None else eps
    for ep in eps:
        prepare_episode(ep)
        write_params_file(ep.params, out / f"params{('_' + ep.label) if ep.label else ''}.yaml")
    res = run_scenario(eps, progress=progress, monitor=monitor)
    return monitor, [{"label": ep.label, "stop_reason": r.stop_reason} for ep, r in zip(eps, res)]


def run_batch_to_folder(a, out: Path) -> dict[str, Any]:
    """One batch run into `out` (summary.json, params*.yaml, neuron files).

    What `run_stack.py --backend batch` writes, for callers without a CLI
    (scripts/sweep.py). Returns the summary.
    """
    out.mkdir(parents=True, exist_ok=True)
    wall0 = time.monotonic()
    monitor, results, status, error = None, [], "ok", ""
    try:
        monitor, results = run_batch(a, out)
    except (ValueError, FileNotFoundError) as e:
        status, error = "error", str(e)
    summary = scenario_summary(a, "batch", status, error, time.monotonic() - wall0, results, {}, monitor)
    from .launcher import write_results     # the one results writer (imports rclpy; no node is made)
    write_results(out, summary, a.neurons_out)
    return json.loads((out / "summary.json").read_text())
