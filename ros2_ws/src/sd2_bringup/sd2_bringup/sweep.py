"""Many independent runs on many cores.

The engine behind scripts/sweep.py
and scripts/reproduce_paper.py --jobs. No ROS here.

`parallel_map(fn, items, jobs, ray_address)` calls a module-level function on
every item, in worker processes (concurrent.futures, fork) or as Ray tasks
(a local Ray instance, or a cluster at `ray_address`), and returns the
results in the order of the items, so nothing a caller writes depends on how
many workers ran or in which order they finished. Every run is seeded by its
own item (a cell's seed), never by a worker.

A sweep cell is one scenario run through the batch backend
(backends.run_batch_to_folder) into OUT/runs/<cell>/; its row in
results.csv comes from its summary.json alone, so a resumed sweep (cells
whose summary.json exists are skipped) writes the same table.
"""
from __future__ import annotations

import csv
import io
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any, Callable, Iterable, Optional, Sequence

LOCAL_RAY = "local"      # ray_address for a local instance with this machine's CPUs

COLUMNS = ("cell", "scenario", "slope_deg", "seed", "status", "fell", "fall_reason", "steps_completed",
           "rounds", "training_steps", "converged", "cog_x_over_l_end", "cog_x_over_l_after", "sim_time_s", "ticks",
           "max_abs_torso_yaw_deg", "wall_time_s")


# ---------------------------------------------------------------- the engine
class Progress:
    """done/total, elapsed and ETA: a bar redrawn on a TTY, one line per item otherwise."""

    def __init__(self, total: int, label: str = "", stream=None) -> None:
        self.total, self.label = total, label
        self.stream = stream if stream is not None else sys.stderr
        self.tty = self.stream.isatty()
        self.t0 = time.monotonic()
        self.done = 0

    def step(self, what: str = "") -> None:
        self.done += 1
        el = time.monotonic() - self.t0
        eta = el / self.done * (self.total - self.done) if self.done else math.nan
        if self.tty:
            w = 30
            n = int(w * self.done / max(self.total, 1))
            self.stream.write(f"\r\033[K{self.label}[{'#' * n}{'.' * (w - n)}] {self.done}/{self.total}  "
                              f"{el:6.0f} s, ETA {eta:5.0f} s  {what}")
            if self.done == self.total:
                self.stream.write("\n")
        else:
            self.stream.write(f"{self.label}{self.done}/{self.total} {what} ({el:.0f} s, ETA {eta:.0f} s)\n")
        self.stream.flush()


def _ray_init(address: str, jobs: Optional[int]):
    """(ray, True if this call started it). A local instance binds loopback only."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    import ray
    if ray.is_initialized():
        return ray, False
    if address == LOCAL_RAY:
        ray.init(num_cpus=jobs or os.cpu_count(), include_dashboard=False, log_to_driver=False,
                 configure_logging=False, _node_ip_address="127.0.0.1")
    else:
        ray.init(address=address, log_to_driver=False)
    return ray, True


def parallel_map(fn: Callable[[Any], Any], items: Sequence[Any], jobs: Optional[int] = None,
                 ray_address: Optional[str] = None, progress: Optional[Progress] = None,
                 describe: Callable[[Any], str] = str) -> list:
    """Compute [fn(x) for x in items], on `jobs` worker processes or as Ray tasks.

    Worker processes: default all cores; 1: in this process. Results in item order.
    """
    items = list(items)
    out: list = [None] * len(items)
    if not items:
        return out
    if ray_address:
        ray, started = _ray_init(ray_address, jobs)
        try:
            task = ray.remote(num_cpus=1)(fn)
            pending = {task.remote(x): i for i, x in enumerate(items)}
            while pending:
                ready, _ = ray.wait(list(pending), num_returns=1)
                i = pending.pop(ready[0])
                out[i] = ray.get(ready[0])
                if progress:
                    progress.step(describe(items[i]))
        finally:
            if started:
                ray.shutdown()
        return out
    jobs = jobs or os.cpu_count() or 1
    if jobs == 1 or len(items) == 1:
        for i, x in enumerate(items):
            out[i] = fn(x)
            if progress:
                progress.step(describe(x))
        return out
    with ProcessPoolExecutor(max_workers=min(jobs, len(items)), mp_context=get_context("fork")) as ex:
        futs = {ex.submit(fn, x): i for i, x in enumerate(items)}
        for f in as_completed(futs):
            i = futs[f]
            out[i] = f.result()
            if progress:
                progress.step(describe(items[i]))
    return out


# ---------------------------------------------------------------- sweep cells
@dataclass(frozen=True)
class Cell:
    """One run of a sweep: a scenario at one slope and seed with the sweep's other options.

    Options by run_stack's names: steps, pp, rounds, neurons_in, ...
    """

    scenario: str
    slope: float
    seed: int
    options: tuple = field(default_factory=tuple)     # sorted (name, value) pairs

    @property
    def name(self) -> str:
        return f"slope{self.slope:+g}_seed{self.seed}"

    def args(self):
        from .scenarios import scenario_args
        return scenario_args(self.scenario, slope=self.slope, seed=self.seed, **dict(self.options))


def make_cells(scenario: str, slopes: Iterable[float], seeds: Iterable[int], **options) -> list[Cell]:
    opts = tuple(sorted((k, v) for k, v in options.items() if v is not None))
    return sorted((Cell(scenario, float(s), int(k), opts) for s in slopes for k in seeds),
                  key=lambda c: (c.slope, c.seed))


def run_cell(job: tuple[Cell, str]) -> dict:
    """Worker side: one cell through the batch backend into its folder.

    Returns the folder's text files (a Ray cluster's worker may have no
    shared file system with the driver, which writes them again).
    """
    cell, folder = job
    from .backends import run_batch_to_folder
    out = Path(folder)
    run_batch_to_folder(cell.args(), out)
    return {p.name: p.read_text() for p in sorted(out.iterdir()) if p.is_file()}


def row_of(cell: Cell, summary: dict) -> dict:
    """Return a cell's row of results.csv, from its summary.json only."""
    rounds = summary.get("rounds") or []
    last = rounds[-1] if rounds else {}
    return {
        "cell": cell.name, "scenario": cell.scenario, "slope_deg": repr(float(cell.slope)), "seed": cell.seed,
        "status": summary.get("status", ""), "fell": summary.get("fell"),
        "fall_reason": summary.get("fall_reason", ""),
        "steps_completed": summary.get("steps_completed"),
        "rounds": len(rounds),
        "training_steps": sum(int(r.get("training_steps", 0)) for r in rounds),
        "converged": bool(last.get("converged")) if rounds else "",
        "cog_x_over_l_end": "" if last.get("cog_x_over_l_end") is None else repr(last["cog_x_over_l_end"]),
        "cog_x_over_l_after": "" if last.get("cog_x_over_l_after") is None else repr(last["cog_x_over_l_after"]),
        "sim_time_s": repr(summary.get("sim_time_s")), "ticks": summary.get("ticks"),
        "max_abs_torso_yaw_deg": ("" if summary.get("max_abs_torso_yaw_deg") is None
                                  else f"{summary['max_abs_torso_yaw_deg']:.3f}"),
        "wall_time_s": f"{summary.get('wall_time_s', math.nan):.3f}",
    }


def write_csv(path: Path, rows: list[dict], columns: Sequence[str] = COLUMNS) -> None:
    from sd2_common.fileio import atomic_write_text
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(columns), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow(r)
    atomic_write_text(path, buf.getvalue())


def run_sweep(cells: Sequence[Cell], out: Path, jobs: Optional[int] = None,
              ray_address: Optional[str] = None, show_progress: bool = True) -> list[dict]:
    """Run every cell whose OUT/runs/<cell>/summary.json is missing, then write OUT/results.csv.

    Rows sorted by slope, seed. Returns the rows.
    """
    import json
    from sd2_common.fileio import atomic_write_text
    runs = out / "runs"
    runs.mkdir(parents=True, exist_ok=True)
    todo = [c for c in cells if not (runs / c.name / "summary.json").exists()]
    if len(todo) < len(cells):
        print(f"resuming: {len(cells) - len(todo)} of {len(cells)} cells already done", file=sys.stderr)
    for c in todo:      # a cell interrupted half-way starts again from nothing
        d = runs / c.name
        if d.exists():
            for p in d.iterdir():
                if p.is_file():
                    p.unlink()
    prog = Progress(len(todo), "sweep ") if show_progress else None
    if not ray_address:     # Ray's workers import it themselves: the driver needs none of it
        from . import backends  # noqa: F401 - imported before the workers fork: each inherits it (0.55 s of imports)
    files = parallel_map(run_cell, [(c, str(runs / c.name)) for c in todo], jobs, ray_address, prog,
                         describe=lambda j: j[0].name)
    for c, fs in zip(todo, files):
        d = runs / c.name
        d.mkdir(parents=True, exist_ok=True)
        for name, text in sorted(fs.items(), key=lambda kv: kv[0] == "summary.json"):  # summary.json last
            if not (d / name).exists() or (d / name).read_text() != text:
                atomic_write_text(d / name, text)
    rows = [row_of(c, json.loads((runs / c.name / "summary.json").read_text())) for c in cells]
    write_csv(out / "results.csv", rows)
    return rows


def plot_sweep(rows: list[dict], path: Path, title: str = "") -> None:
    """Plot success and training steps against the slope.

    Success: no fall, and converged where the scenario learns; training
    steps: median and range over seeds.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    slopes = sorted({float(r["slope_deg"]) for r in rows})
    ok, med, lo, hi = [], [], [], []
    for s in slopes:
        rs = [r for r in rows if float(r["slope_deg"]) == s]
        good = [r["status"] == "ok" and r["fell"] is not True and r["converged"] is not False for r in rs]
        ok.append(float(np.mean(good)))
        st = [int(r["training_steps"]) for r in rs]
        med.append(float(np.median(st)))
        lo.append(min(st))
        hi.append(max(st))
    fig, ax = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    ax[0].plot(slopes, ok, "o-")
    ax[0].set_ylim(-0.05, 1.05)
    ax[0].set_ylabel("success (fraction of seeds)")
    ax[1].errorbar(slopes, med, yerr=[np.subtract(med, lo), np.subtract(hi, med)], fmt="o-", capsize=3)
    ax[1].set_ylabel("training steps (median, range)")
    ax[1].set_xlabel("slope (deg)")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
