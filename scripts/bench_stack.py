#!/usr/bin/env python3
"""Benchmark the whole stack: batch runner vs the lockstep ROS 2 graph.

Measures on this machine, for a level walk of --steps steps (default 1):
  (a) sd2_bringup.batch.run_episode: ticks/s (the cores in one process);
  (b) scripts/run_stack.py level-walk in lockstep mode, without and with the
      MCAP recorder: ticks/s from summary.json (ticks / wall_time_s; the wall
      time includes starting and stopping the node processes);
  (c) graph/batch ratios and real-time factors (one tick = 28 ms of sim time).
Prints the figures and rewrites only its own section of docs/benchmarks.md
(between the bench_stack markers; appended if absent).

Usage (project env: source scripts/env.sh):
    python scripts/bench_stack.py [--steps 1] [--marginal] [--no-write]
--marginal also runs a 2-step unrecorded walk and reports the per-tick rate
of the running graph, (ticks2 - ticks1) / (wall2 - wall1), without start-up.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from sd2_common.fileio import replace_section

ROOT = Path(__file__).resolve().parents[1]

BEGIN, END = "<!-- bench_stack:begin -->", "<!-- bench_stack:end -->"
STEP_TICKS = 2000          # 8 phases x 250 setpoints (docs/conventions.md)


@dataclass(frozen=True)
class Run:
    """One timed walk: ticks simulated, sim seconds, wall seconds."""

    name: str
    ticks: int
    sim_s: float
    wall_s: float
    fell: bool
    steps: int

    @property
    def ticks_per_s(self) -> float:
        return self.ticks / self.wall_s

    @property
    def rtf(self) -> float:
        return self.sim_s / self.wall_s


def bench_batch(steps: int) -> Run:
    """run_episode of a level walk: default robot, gait, PI and sensor noise, AU off."""
    from sd2_bringup.batch import run_episode
    params = {"sim_node": {"slope_deg": 0.0, "seed": 0}, "adaptive_unit": {"mode": "off"}}
    t0 = time.perf_counter()
    r = run_episode(params, max_ticks=steps * STEP_TICKS + 10, stop_steps=steps)
    wall = time.perf_counter() - t0
    s = r.summary
    return Run("batch run_episode", int(s["ticks"]), float(s["sim_time_s"]), wall,
               bool(s["fell"]), int(s["steps_completed"]))


def bench_graph(steps: int, record: bool, workdir: Path) -> Run:
    """scripts/run_stack.py level-walk (lockstep), numbers from its summary.json."""
    out = workdir / f"graph_{steps}_{'rec' if record else 'norec'}"
    cmd = [sys.executable, str(ROOT / "scripts/run_stack.py"), "level-walk",
           "--steps", str(steps), "--domain-id", "auto", "--out", str(out)] + ([] if record else ["--no-record"])
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}:\n{p.stderr[-2000:]}")
    s = json.loads((out / "summary.json").read_text())
    if s.get("status") != "ok":
        raise RuntimeError(f"run_stack status {s.get('status')!r}: {s.get('error')}")
    return Run(f"ROS graph, lockstep, {'recording MCAP' if record else 'no recording'}",
               int(s["ticks"]), float(s["sim_time_s"]), float(s["wall_time_s"]),
               bool(s["fell"]), int(s["steps_completed"]))


def load_average() -> str:
    try:
        return ", ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def section(steps: int, runs: list[Run], batch: Run, marginal: float | None, load_before: str,
            load_after: str) -> str:
    rows = [f"| {r.name} | {r.ticks} | {r.sim_s:.1f} | {r.wall_s:.1f} | {r.ticks_per_s:,.0f} | "
            f"{r.rtf:.2f} | {r.ticks_per_s / batch.ticks_per_s:.3f} |" for r in runs]
    lines = [
        BEGIN,
        "## Whole stack: batch runner vs ROS 2 graph",
        "",
        f"`scripts/bench_stack.py --steps {steps}{' --marginal' if marginal is not None else ''}`: "
        f"level walk of {steps} step(s) ({steps * STEP_TICKS} setpoints of 28 ms), default robot, "
        f"gait, PI and sensor noise, adaptive unit off. Python {platform.python_version()}, "
        f"{platform.machine()}, {os.cpu_count()} cores shared with other jobs (load average "
        f"{load_before} before, {load_after} after): figures vary with load. Graph wall time = "
        "`wall_time_s` of run_stack's summary.json (includes starting and stopping the 4 node "
        "processes, and the recorder when recording); tick = one setpoint = 28 ms of sim time.",
        "",
        "| what | ticks | sim s | wall s | ticks/s | real-time factor | vs batch |",
        "|---|---|---|---|---|---|---|",
        *rows,
    ]
    if marginal is not None:
        lines += ["", f"Running graph without start-up (2-step minus 1-step walk, unrecorded): "
                      f"{marginal:,.0f} ticks/s, RTF {marginal * 0.028:.2f}, "
                      f"{marginal / batch.ticks_per_s:.3f} of the batch runner."]
    lines.append(END)
    return "\n".join(lines)


def write_section(text: str) -> Path:
    path = ROOT / "docs/benchmarks.md"
    replace_section(path, BEGIN, END, text)
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=1, help="steps of the level walk (>= 1)")
    ap.add_argument("--marginal", action="store_true",
                    help="also run a (steps + 1)-step unrecorded graph walk for the start-up-free rate")
    ap.add_argument("--no-write", action="store_true", help="do not touch docs/benchmarks.md")
    a = ap.parse_args(argv)
    if a.steps < 1:
        ap.error("--steps must be >= 1")
    if not os.environ.get("AMENT_PREFIX_PATH"):
        ap.error("the ROS environment is not set: run `source scripts/env.sh` first")
    load_before = load_average()
    batch = bench_batch(a.steps)
    with tempfile.TemporaryDirectory(prefix="bench_stack_") as tmp:
        graph = bench_graph(a.steps, record=False, workdir=Path(tmp))
        graph_rec = bench_graph(a.steps, record=True, workdir=Path(tmp))
        marginal = None
        if a.marginal:
            longer = bench_graph(a.steps + 1, record=False, workdir=Path(tmp))
            dw = longer.wall_s - graph.wall_s
            marginal = (longer.ticks - graph.ticks) / dw if dw > 0 else None
    load_after = load_average()
    runs = [batch, graph, graph_rec]
    for r in runs:
        if r.fell or r.steps < a.steps:
            raise SystemExit(f"{r.name}: the walk did not complete (fell={r.fell}, steps={r.steps})")
        print(f"{r.name:<42} {r.ticks:6d} ticks {r.sim_s:7.1f} s sim {r.wall_s:7.1f} s wall "
              f"{r.ticks_per_s:8,.0f} ticks/s  RTF {r.rtf:6.2f}  x{r.ticks_per_s / batch.ticks_per_s:.3f} of batch")
    if marginal is not None:
        print(f"running graph without start-up: {marginal:,.0f} ticks/s (RTF {marginal * 0.028:.2f})")
    text = section(a.steps, runs, batch, marginal, load_before, load_after)
    if not a.no_write:
        print(f"wrote {write_section(text).relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
