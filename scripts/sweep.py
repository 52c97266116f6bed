#!/usr/bin/env python3
"""A grid of batch runs: one scenario over slopes x seeds, on all cores or on Ray.

    python scripts/sweep.py static --slopes 3,5,7 --seeds 10 --pp 2 --out runs/sweep_static
    python scripts/sweep.py slope-walk --slopes 0,3,5 --seeds 0,1 --steps 1 --jobs 2 --out D
    python scripts/sweep.py static --slopes 3,5 --seeds 4 --ray --out D             # local Ray instance
    python scripts/sweep.py static --slopes 3,5 --seeds 4 --ray HEAD:6379 --out D   # a Ray cluster (docs/scaling.md)

Every cell is `run_stack.py SCENARIO --slope S --seed K [options] --backend
batch` (the same episodes, cores and summary.json), run in a worker process
or as a Ray task, into OUT/runs/<cell>/. OUT/results.csv has one row per
cell, sorted by slope and seed, taken from the cells' summary.json files: it
does not depend on --jobs or --ray (only wall_time_s does). A cell whose
summary.json exists is not run again (resume by running the same command).
OUT/sweep.png: success and training steps against the slope.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")

from sd2_bringup.scenarios import SCENARIOS, course_blend_error  # noqa: E402
from sd2_bringup.sweep import LOCAL_RAY, make_cells, plot_sweep, run_sweep  # noqa: E402


def floats(text: str) -> list[float]:
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma list of numbers: {text!r}") from None


def seeds(text: str) -> list[int]:
    """N (seeds 0..N-1) or a comma list."""
    try:
        if "," not in text:
            n = int(text)
            if n < 1:
                raise argparse.ArgumentTypeError("--seeds N needs N >= 1")
            return list(range(n))
        return [int(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seeds wants N or a comma list of integers, got {text!r}") from None


def parse_args(argv=None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", choices=SCENARIOS)
    ap.add_argument("--slopes", type=floats, required=True, help="comma list, deg (uphill positive)")
    ap.add_argument("--seeds", type=seeds, default=[0], help="N (0..N-1) or a comma list")
    ap.add_argument("--steps", type=int, default=None, help="as run_stack.py")
    ap.add_argument("--pp", type=int, default=None, help="as run_stack.py (static)")
    ap.add_argument("--rounds", type=int, default=None, help="as run_stack.py")
    ap.add_argument("--neurons-in", default=None, help="as run_stack.py (a path every worker can read)")
    ap.add_argument("--course-start", type=float, default=None, help="as run_stack.py")
    ap.add_argument("--course-blend", type=float, default=None, metavar="M", help="as run_stack.py")
    ap.add_argument("--params", action="append", default=None, metavar="FILE",
                    help="as run_stack.py, repeatable (paths every worker can read)")
    ap.add_argument("--jobs", type=int, default=None, help="worker processes (default: all cores)")
    ap.add_argument("--ray", nargs="?", const=LOCAL_RAY, default=None, metavar="ADDRESS",
                    help="run the cells as Ray tasks: a local instance (with --jobs CPUs, default all), "
                         "or the cluster at ADDRESS (host:port, or 'auto')")
    ap.add_argument("--out", required=True, help="sweep folder (resumed if it exists)")
    ap.add_argument("--no-plot", action="store_true")
    a = ap.parse_args(argv)
    if not a.slopes or any(not -20.0 <= s <= 20.0 for s in a.slopes):
        ap.error("--slopes must be within -20..20 deg")
    if a.jobs is not None and a.jobs < 1:
        ap.error("--jobs must be >= 1")
    if a.pp is not None and not 0 <= a.pp <= 7:
        ap.error("--pp must be 0..7")
    if a.rounds is not None and a.rounds < 1:
        ap.error("--rounds must be >= 1")
    if a.scenario == "pseudo-dynamic" and (a.rounds or 1) < 3:
        ap.error("pseudo-dynamic needs --rounds >= 3")
    if course_blend_error(a.scenario, a.course_blend):
        ap.error(course_blend_error(a.scenario, a.course_blend))
    for f in (a.neurons_in, *(a.params or ())):
        if f and not os.path.exists(f):
            ap.error(f"{f} does not exist")
    return a


def main(argv=None) -> int:
    a = parse_args(argv)
    opts = {k: getattr(a, k) for k in ("steps", "pp", "rounds", "course_start", "course_blend")}
    opts["neurons_in"] = os.path.abspath(a.neurons_in) if a.neurons_in else None
    # a tuple: a cell's options are hashable; one file stays a string, so its cells are what they were
    opts["params"] = (None if not a.params else os.path.abspath(a.params[0]) if len(a.params) == 1
                      else tuple(os.path.abspath(f) for f in a.params))
    cells = make_cells(a.scenario, a.slopes, a.seeds, **opts)
    out = Path(a.out)
    t0 = time.monotonic()
    rows = run_sweep(cells, out, jobs=a.jobs, ray_address=a.ray)
    wall = time.monotonic() - t0
    if not a.no_plot:
        plot_sweep(rows, out / "sweep.png", f"{a.scenario}: {len(a.seeds)} seed(s) per slope")
    bad = [r for r in rows if r["status"] != "ok"]
    print(f"{len(rows)} cells in {wall:.1f} s ({'ray ' + a.ray if a.ray else f'jobs {a.jobs or os.cpu_count()}'}): "
          f"{out / 'results.csv'}")
    for r in bad:
        print(f"  {r['cell']}: status {r['status']}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
