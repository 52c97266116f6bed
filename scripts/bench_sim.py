#!/usr/bin/env python3
"""Benchmark the SD-2 simulator core: raw MuJoCo steps/s and Simulator.step ticks/s.

Prints the figures and rewrites only its own section of docs/benchmarks.md
(between the bench_sim markers). Usage: scripts/bench_sim.py [--seconds 3] [--no-write]
"""
from __future__ import annotations

import argparse
import copy
import platform
import sys
import time
from pathlib import Path

import mujoco
import numpy as np

from sd2_common.fileio import replace_section
from sd2_sim import RobotParams, Simulator, Terrain

ROOT = Path(__file__).resolve().parents[1]

BEGIN, END = "<!-- bench_sim:begin -->", "<!-- bench_sim:end -->"


def hold_command(sim: Simulator) -> np.ndarray:
    return np.clip(300.0 * (0.0 - sim.joint_positions()), -12.0, 12.0)


def standing_commands(ticks: int) -> tuple:
    """Return (model, first MjData, actuator ids, commands): `ticks` ticks of the robot standing on 3 deg.

    The commands of hold_command under Simulator.step, recorded to be replayed by mj_step alone.
    Raw physics needs a command: with none (ctrl 0) the robot collapses within 0.3 s and lies on
    its torso, which is not the motion the simulator steps (this benchmark timed that until session 13).
    """
    sim = Simulator(RobotParams(), seed=0)
    sim.reset(Terrain.slope(3.0))
    first = copy.copy(sim.data)
    cmds = []
    for _ in range(ticks):
        c = hold_command(sim)
        cmds.append(c)
        if sim.step(c).fell:
            raise SystemExit("bench_sim: the held robot fell")
    return sim.model, first, sim._act, cmds


def bench_raw(standing: tuple, seconds: float, batch: int) -> float:
    """mj_step steps/s replaying the standing robot's commands (contacts active), `batch` steps per call."""
    m, first, act, cmds = standing
    n_sub = RobotParams().substeps
    if n_sub % batch:
        raise ValueError(f"batch {batch} must divide the {n_sub} substeps of a tick")
    d = copy.copy(first)
    n, k, t0 = 0, 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        if k == len(cmds):
            d, k = copy.copy(first), 0
        d.ctrl[act] = cmds[k]
        k += 1
        for _ in range(n_sub // batch):
            mujoco.mj_step(m, d, nstep=batch)
        n += n_sub
    return n / (time.perf_counter() - t0)


def bench_ticks(sim: Simulator, seconds: float) -> float:
    """Simulator.step calls/s including sensors, contact forces and a P law."""
    sim.reset(Terrain.slope(3.0))
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        sim.step(hold_command(sim))
        n += 1
    return n / (time.perf_counter() - t0)


def bench_ground_truth(sim: Simulator, seconds: float) -> float:
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        sim.ground_truth()
        n += 1
    return n / (time.perf_counter() - t0)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--seconds", type=float, default=3.0, help="time per measurement")
    ap.add_argument("--no-write", action="store_true", help="do not touch docs/benchmarks.md")
    args = ap.parse_args()
    if not args.seconds > 0:
        raise SystemExit("--seconds must be > 0")
    p = RobotParams()
    sim = Simulator(p, seed=0)
    standing = standing_commands(500)
    raw1 = bench_raw(standing, args.seconds, 1)
    raw28 = bench_raw(standing, args.seconds, p.substeps)
    ticks = bench_ticks(sim, args.seconds)
    gt = bench_ground_truth(sim, args.seconds / 3)
    rtf_raw = raw28 * p.timestep
    rtf = ticks * p.control_period
    overhead = 1.0 - ticks * p.substeps / raw28
    rows = [
        ("raw mj_step, 1 step per call", f"{raw1:,.0f} steps/s", f"RTF {raw1 * p.timestep:.1f}"),
        (f"raw mj_step, nstep={p.substeps} per call", f"{raw28:,.0f} steps/s", f"RTF {rtf_raw:.1f}"),
        (f"Simulator.step ({p.control_period * 1e3:.0f} ms period, sensors + P law)",
         f"{ticks:,.0f} ticks/s", f"RTF {rtf:.1f}"),
        ("Simulator.ground_truth()", f"{gt:,.0f} calls/s", ""),
    ]
    for r in rows:
        print(f"{r[0]:<60} {r[1]:>18} {r[2]:>10}")
    print(f"Python overhead of Simulator.step over raw physics: {overhead * 100:.0f} %")
    section = "\n".join([
        BEGIN,
        "## Simulator",
        "",
        f"`scripts/bench_sim.py --seconds {args.seconds:g}`: MuJoCo {mujoco.__version__}, "
        f"Python {platform.python_version()}, {platform.machine()}, timestep "
        f"{p.timestep * 1e3:g} ms, implicitfast, robot standing on a 3 deg slope, "
        "held by a P law (4 active contacts; raw: its commands replayed by mj_step). "
        "Shared 2-core machine: figures vary with load.",
        "",
        "| what | rate | real-time factor |",
        "|---|---|---|",
        *[f"| {a} | {b} | {c} |" for a, b, c in rows],
        "",
        f"Simulator.step spends {overhead * 100:.0f} % of its time outside the physics "
        f"(observation, contact forces, noise, one mj_forward per tick).",
        END,
    ])
    if not args.no_write:
        path = ROOT / "docs/benchmarks.md"
        replace_section(path, BEGIN, END, section)
        print(f"wrote {path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
