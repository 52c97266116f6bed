#!/usr/bin/env python3
"""The project's speed figures, measured in one run on this machine.

    python scripts/benchmark.py --quick --json bench.json    # about three minutes on a quiet machine
    python scripts/benchmark.py                              # full: more repeats; docs/benchmarks.md + figure

Figures (keys of --json):
  raw_physics_steps_per_s      mj_step(nstep=28) replaying the batch walk's own commands from its first
                               state (the same motion, bit for bit: checked), per CPU second: the
                               physics the batch runner runs, without the runner
  batch_ticks_per_s            sd2_bringup.batch.run_episode of a level walk (sensors, PI, gait, monitor),
                               28 ms ticks per CPU second, after one warm-up episode (caches, imports)
  batch_to_raw_physics_ratio   batch ticks per CPU second * 28 / raw physics steps per CPU second (the
                               issue's figure), per walk, median over the walks. Raw physics runs in
                               chunks of CHUNK ticks between the walk's ticks (Interleaved), so both
                               rates of one walk are taken within the same fraction of a second
  standing_physics_steps_per_s mj_step(nstep=28) of the robot standing on 3 deg, its P-law commands
                               replayed (bench_sim.standing_commands), interleaved the same way
  batch_to_standing_physics_ratio  the batch runner against that, for reference. (Until session 13 the
                               "raw" figure stepped the robot with no command at all: it collapsed in
                               0.3 s and lay on its torso, a cheaper and other motion.)
  graph_lockstep_rtf_running   run_stack.py level-walk --compose events (lockstep, no bag): sim time /
                               wall time of the running graph, first tick to stop (summary.json
                               episodes[0]). The graph in its fast layout (graph_layout): the four nodes
                               in one stack_container process on rclpy's EventsExecutor, the option the
                               speed issue asks to keep beside a process per node
  graph_lockstep_rtf_recording the same with the MCAP recorder on
  graph_lockstep_rtf_walk_recording  a whole one-step walk with recording, start-up and stop included
                               (summary.json real_time_factor)
  graph_startup_s              node processes started -> graph connected and first tick (recording run)
  per_node_*                   the same four figures in run_stack's default layout, a process per node
                               (what `ros2 run` of each node gives)
  sweep_speedup_jobs2          wall time of a 12-cell sweep (slope-walk, 1 step) with --jobs 1 / --jobs 2, the
                               fastest of three runs of each (order 1, 2, 2, 1, 1, 2)

The composed recorded walk runs three times in both modes (median); the other graph walks once with
--quick, three times without.

Raw physics and the batch runner are timed in CPU seconds of this process
(time.process_time), interleaved every CHUNK ticks, so that other jobs on a
shared machine slow neither more than the other; the graph and the sweep are timed on the
wall clock (several processes). All figures come from the same run.
"""
from __future__ import annotations

import argparse
import copy
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from sd2_sim import RobotParams  # noqa: E402
from sd2_common.fileio import atomic_write_text, replace_section  # noqa: E402

BEGIN, END = "<!-- benchmark:begin -->", "<!-- benchmark:end -->"
WALK = {"sim_node": {"slope_deg": 0.0, "seed": 0}, "adaptive_unit": {"mode": "off"}}
STEP_TICKS = 2000
COMPOSED = ("--compose", "events")


CHUNK = 100        # ticks of each kind between switches (about 60 ms each)


def walk_commands(steps: int) -> tuple:
    """Return the batch walk's model, first MjData, actuator ids and the command of every tick."""
    from sd2_bringup.batch import run_episode
    seen: dict = {}

    def observer(k, sim, obs, gs) -> None:
        if k == 0:
            seen["model"], seen["data"], seen["act"] = sim.model, copy.copy(sim.data), sim._act
        else:           # the ctrl written at tick k - 1, held over its 28 substeps
            seen.setdefault("ctrl", []).append(sim.data.ctrl[sim._act].copy())
        seen["qpos"] = sim.data.qpos.copy()
    run_episode(WALK, max_ticks=steps * STEP_TICKS + 10, stop_steps=steps, observer=observer)
    m, d, act, ctrls = seen["model"], seen["data"], seen["act"], seen["ctrl"]
    # Replayed by mj_step alone, the commands must give the batch walk itself, bit for bit (the
    # runner's first-substep reuse and its closing mj_forward compute the same values): else the
    # "raw physics" below would time some other motion.
    r = copy.copy(d)
    for c in ctrls:
        r.ctrl[act] = c
        mujoco.mj_step(m, r, nstep=RobotParams().substeps)
    if not np.array_equal(r.qpos, seen["qpos"]):
        raise SystemExit("benchmark: mj_step replaying the batch walk's commands does not give the walk")
    return m, d, act, ctrls


class Replay:
    """mj_step alone over recorded commands (28 substeps each), CHUNK ticks at a time.

    At the end of the recording it starts again from its first state.
    """

    def __init__(self, recorded: tuple) -> None:
        self.m, self.first, self.act, self.ctrls = recorded
        self.d, self.i = copy.copy(self.first), 0
        self.n = RobotParams().substeps
        self.cpu, self.ticks = 0.0, 0

    def chunk(self) -> None:
        cs = self.ctrls[self.i:self.i + CHUNK]
        m, d, act, n = self.m, self.d, self.act, self.n
        t0 = time.process_time()
        for c in cs:
            d.ctrl[act] = c
            mujoco.mj_step(m, d, nstep=n)
        self.cpu += time.process_time() - t0
        self.ticks += len(cs)
        self.i += len(cs)
        if self.i >= len(self.ctrls):
            self.d, self.i = copy.copy(self.first), 0

    def steps_per_s(self) -> float:
        return self.ticks * self.n / self.cpu


class Interleaved:
    """Physics alone, run in chunks between the batch runner's ticks and timed on its own.

    Called as run_episode's observer: every CHUNK ticks it replays the next CHUNK of each
    recording by mj_step alone and books the CPU time of the whole call apart from the batch
    runner's. The rates are so measured within the same fraction of a second, again and again: a
    shared machine's speed drifts by tens of % within a minute (docs/benchmarks.md, session 10),
    and samples taken seconds apart carry that drift into their ratio (session 12: 0.71-0.83).
    """

    def __init__(self, recordings: dict) -> None:
        self.replays = {k: Replay(v) for k, v in recordings.items()}
        self.cpu = 0.0           # all of the observer's calls that ran physics

    def __call__(self, k, sim, obs, gs) -> None:
        if k % CHUNK:
            return
        t0 = time.process_time()
        for r in self.replays.values():
            r.chunk()
        self.cpu += time.process_time() - t0


def physics_vs_batch(repeats: int, steps: int) -> dict:
    """Time the batch runner against physics alone, interleaved within each of `repeats` walks.

    Raw physics: the batch walk's own commands replayed by mj_step (the same motion, bit for bit).
    Standing: the robot held standing on 3 deg (bench_sim.standing_commands), for reference.
    """
    from bench_sim import standing_commands
    from sd2_bringup.batch import run_episode
    run_episode(WALK, max_ticks=5)            # warm-up: imports, gait file parsed once per process
    rec = {"raw": walk_commands(steps), "standing": standing_commands(STEP_TICKS // 2)}
    rates: dict = {"raw": [], "standing": [], "batch": []}
    for _ in range(repeats):
        inter = Interleaved(rec)
        t0 = time.process_time()
        r = run_episode(WALK, max_ticks=steps * STEP_TICKS + 10, stop_steps=steps, observer=inter)
        cpu = time.process_time() - t0 - inter.cpu
        if r.summary["fell"] or r.summary["steps_completed"] < steps:
            raise SystemExit("benchmark: the batch walk did not complete")
        rates["batch"].append(r.summary["ticks"] / cpu)
        for k, rp in inter.replays.items():
            rates[k].append(rp.steps_per_s())
    n = RobotParams().substeps
    to_raw = [b * n / x for b, x in zip(rates["batch"], rates["raw"])]
    to_standing = [b * n / x for b, x in zip(rates["batch"], rates["standing"])]
    med = lambda xs: float(np.median(xs))   # noqa: E731
    return {"raw_physics_steps_per_s": med(rates["raw"]), "batch_ticks_per_s": med(rates["batch"]),
            "batch_to_raw_physics_ratio": med(to_raw),
            "standing_physics_steps_per_s": med(rates["standing"]),
            "batch_to_standing_physics_ratio": med(to_standing), "interleave_chunk_ticks": CHUNK,
            "raw_physics_samples": rates["raw"], "standing_physics_samples": rates["standing"],
            "batch_samples": rates["batch"], "batch_to_raw_physics_ratio_samples": to_raw,
            "batch_to_standing_physics_ratio_samples": to_standing}


def graph_walk(steps: int, record: bool, workdir: Path, extra: tuple = ()) -> dict:
    out = workdir / f"graph_{steps}_{'rec' if record else 'norec'}_{time.monotonic_ns()}"
    cmd = [sys.executable, str(ROOT / "scripts/run_stack.py"), "level-walk", "--steps", str(steps),
           "--out", str(out), *(() if record else ("--no-record",)), *extra]
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"benchmark: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr[-2000:]}")
    s = json.loads((out / "summary.json").read_text())
    if s["fell"] or s["steps_completed"] < steps:
        raise SystemExit("benchmark: the graph walk did not complete")
    ep = s["episodes"][0]
    return {"rtf_walk": s["real_time_factor"], "wall_s": s["wall_time_s"], "sim_s": s["sim_time_s"],
            "rtf_running": ep["running_sim_s"] / ep["running_wall_s"], "startup_s": ep["startup_wall_s"],
            "stop_s": ep["stop_wall_s"]}


def sweep_speedup(workdir: Path, seeds: int) -> dict:
    """Time the same small sweep with --jobs 1 and --jobs 2 (fresh folders), wall clock.

    In the order 1, 2, 2, 1, 1, 2, and the fastest of each three taken (as timeit takes the best of its
    repeats): a burst of other users' jobs on the shared 2 cores then slows a run, not the figure.
    One of each gave 1.52 to 1.83 within half an hour on the same code, the best of two 1.50 to 1.83
    (docs/benchmarks.md); with two workers each cell ran up to a quarter slower in some runs (other
    users' work on the host), so a third pair gives the quiet run more chances. 12 cells, not 8 (until
    session 18): the sweep's own start and table (about 0.7 s, serial) weigh less, and a slow last cell
    idles one worker for a smaller share of the run; alternating pairs, 03:00 UTC, quiet machine: 8 cells
    1.78, 1.86; 12 cells 1.84, 2.08.
    """
    walls: dict[int, list] = {1: [], 2: []}
    tables = []
    for k, jobs in enumerate((1, 2, 2, 1, 1, 2)):
        out = workdir / f"sweep_jobs{jobs}_{k}"
        cmd = [sys.executable, str(ROOT / "scripts/sweep.py"), "slope-walk", "--slopes", "0,3",
               "--seeds", str(seeds), "--steps", "1", "--jobs", str(jobs), "--no-plot", "--out", str(out)]
        t0 = time.monotonic()
        p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        walls[jobs].append(time.monotonic() - t0)
        if p.returncode != 0:
            raise SystemExit(f"benchmark: {' '.join(cmd)} exited {p.returncode}:\n{p.stderr[-2000:]}")
        lines = (out / "results.csv").read_text().splitlines()
        tables.append([ln.rsplit(",", 1)[0] for ln in lines])     # all but wall_time_s
    if any(t != tables[0] for t in tables):
        raise SystemExit("benchmark: --jobs 1 and --jobs 2 gave different tables")
    return {"sweep_cells": 2 * seeds, "sweep_wall_jobs1_s": min(walls[1]), "sweep_wall_jobs2_s": min(walls[2]),
            "sweep_speedup_jobs2": min(walls[1]) / min(walls[2]),
            "sweep_wall_jobs1_samples_s": walls[1], "sweep_wall_jobs2_samples_s": walls[2]}


def load() -> str:
    try:
        return ", ".join(f"{x:.1f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def section(r: dict, quick: bool) -> str:
    rows = [
        ("raw physics: the batch walk's commands replayed, mj_step alone (28 substeps per call)",
         f"{r['raw_physics_steps_per_s']:,.0f} steps/CPU-s", f"{r['raw_physics_steps_per_s'] * 1e-3:.1f}"),
        ("physics of the robot standing on 3 deg (P-law commands replayed)",
         f"{r['standing_physics_steps_per_s']:,.0f} steps/CPU-s", f"{r['standing_physics_steps_per_s'] * 1e-3:.1f}"),
        ("batch runner: run_episode, level walk", f"{r['batch_ticks_per_s']:,.0f} ticks/CPU-s",
         f"{r['batch_ticks_per_s'] * 0.028:.1f}"),
        ("graph, lockstep, composed (`--compose events`), running, no bag", "",
         f"{r['graph_lockstep_rtf_running']:.2f}"),
        ("graph, composed, running, recording MCAP", "", f"{r['graph_lockstep_rtf_recording']:.2f}"),
        ("graph, composed, one-step walk incl. start-up and stop, recording", "",
         f"{r['graph_lockstep_rtf_walk_recording']:.2f}"),
        ("graph, a process per node (default), running, no bag", "", f"{r['per_node_lockstep_rtf_running']:.2f}"),
        ("graph, a process per node, running, recording MCAP", "", f"{r['per_node_lockstep_rtf_recording']:.2f}"),
        ("graph, a process per node, one-step walk incl. start-up and stop, recording", "",
         f"{r['per_node_lockstep_rtf_walk_recording']:.2f}"),
    ]
    return "\n".join([
        BEGIN, "## All figures from one run: scripts/benchmark.py", "",
        f"`scripts/benchmark.py{' --quick' if quick else ''}` on {platform.machine()}, Python "
        f"{platform.python_version()}, MuJoCo {mujoco.__version__}, {os.cpu_count()} cores shared with other "
        f"jobs (load average {r['load_before']} before, {r['load_after']} after). Physics and batch runner in "
        "CPU seconds of one process, interleaved every "
        f"{r['interleave_chunk_ticks']} ticks within each walk (median of {len(r['batch_samples'])} walks); "
        "graph and sweep on the wall clock, so they vary with the load.", "",
        "| what | rate | real-time factor |", "|---|---|---|",
        *[f"| {a} | {b} | {c} |" for a, b, c in rows], "",
        f"- batch runner / raw physics: **{r['batch_to_raw_physics_ratio']:.3f}** "
        f"(samples: raw {', '.join(f'{x:,.0f}' for x in r['raw_physics_samples'])}; "
        f"batch {', '.join(f'{x:,.0f}' for x in r['batch_samples'])}); against the standing robot's physics "
        f"**{r['batch_to_standing_physics_ratio']:.3f}** (samples: "
        f"{', '.join(f'{x:,.0f}' for x in r['standing_physics_samples'])})",
        f"- graph start-up (node processes started to the first tick, recording): "
        f"**{r['graph_startup_s']:.2f} s** (composed), **{r['per_node_startup_s']:.2f} s** (a process per node); "
        f"stop {r['graph_stop_s']:.2f} s / {r['per_node_stop_s']:.2f} s",
        f"- sweep of {r['sweep_cells']} one-step walks: {r['sweep_wall_jobs1_s']:.1f} s with --jobs 1, "
        f"{r['sweep_wall_jobs2_s']:.1f} s with --jobs 2: speed-up **{r['sweep_speedup_jobs2']:.2f}**",
        "", "![benchmark](figures/benchmark.png)", END])


def figure(r: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = ["raw physics", "batch runner", "composed\nrunning", "composed\n+ MCAP", "composed 1-step\nwalk + MCAP",
             "per node\nrunning", "per node\n+ MCAP", "per node 1-step\nwalk + MCAP"]
    rtf = [r["raw_physics_steps_per_s"] * 1e-3, r["batch_ticks_per_s"] * 0.028,
           *(r[f"{k}_lockstep_rtf_{w}"] for k in ("graph", "per_node")
             for w in ("running", "recording", "walk_recording"))]
    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.bar(names, rtf, color=["0.5", "C0", "C1", "C1", "C2", "C3", "C3", "C4"])
    for i, v in enumerate(rtf):
        ax.text(i, v, f"{v:.1f}", ha="center", va="bottom", fontsize=8)
    ax.set_ylabel("real-time factor")
    ax.set_title(f"sd2 speed (batch/raw {r['batch_to_raw_physics_ratio']:.2f}, "
                 f"sweep x{r['sweep_speedup_jobs2']:.2f} on 2 jobs)", fontsize=9)
    ax.tick_params(axis="x", labelsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="fewer repeats (about three minutes)")
    ap.add_argument("--json", default=None, help="write the figures here")
    ap.add_argument("--no-write", action="store_true", help="do not touch docs/ (default without --quick: write)")
    a = ap.parse_args(argv)
    if not os.environ.get("AMENT_PREFIX_PATH"):
        ap.error("the ROS environment is not set: run `source scripts/env.sh` first")
    r: dict = {"quick": a.quick, "load_before": load()}
    r.update(physics_vs_batch(repeats=5 if a.quick else 9, steps=1))
    print(f"raw physics {r['raw_physics_steps_per_s']:,.0f} steps/CPU-s, batch {r['batch_ticks_per_s']:,.0f} "
          f"ticks/CPU-s: ratio {r['batch_to_raw_physics_ratio']:.3f}; the standing robot's physics "
          f"{r['standing_physics_steps_per_s']:,.0f} steps/CPU-s: ratio {r['batch_to_standing_physics_ratio']:.3f}",
          flush=True)
    with tempfile.TemporaryDirectory(prefix="sd2_bench_") as td:
        tmp = Path(td)
        runs = 1 if a.quick else 3
        rec, norec, crec, cnorec = [], [], [], []
        # The composed recorded walk (the recording target) three times in both modes, the median
        # taken: single --quick runs of it read 5.6 to 12.3 on the same code (docs/benchmarks.md)
        for k in range(3):     # alternating, so a change of load hits both layouts alike
            if k < runs:
                rec.append(graph_walk(1, True, tmp))
            crec.append(graph_walk(1, True, tmp, COMPOSED))
            if k < runs:
                norec.append(graph_walk(1, False, tmp))
                cnorec.append(graph_walk(1, False, tmp, COMPOSED))
        med = lambda xs: float(np.median(xs))   # noqa: E731
        for key, recs, norecs in (("graph", crec, cnorec), ("per_node", rec, norec)):
            r.update({f"{key}_lockstep_rtf_running": med([x["rtf_running"] for x in norecs]),
                      f"{key}_lockstep_rtf_recording": med([x["rtf_running"] for x in recs]),
                      f"{key}_lockstep_rtf_walk_recording": med([x["rtf_walk"] for x in recs]),
                      f"{key}_startup_s": med([x["startup_s"] for x in recs]),
                      f"{key}_stop_s": med([x["stop_s"] for x in recs]),
                      f"{key}_runs": {"recording": recs, "no_recording": norecs}})
        r["graph_layout"] = " ".join(("run_stack.py", *COMPOSED))
        for key, what in (("graph", f"graph ({r['graph_layout']})"), ("per_node", "graph (a process per node)")):
            print(f"{what}: running RTF {r[key + '_lockstep_rtf_running']:.2f} (no bag), "
                  f"{r[key + '_lockstep_rtf_recording']:.2f} (recording); one-step walk RTF "
                  f"{r[key + '_lockstep_rtf_walk_recording']:.2f}; start-up {r[key + '_startup_s']:.2f} s", flush=True)
        # 12 cells in both modes: one-step walks of the same 2,001 ticks took 1.1-2.6 s each on this shared
        # machine, so with 4 cells two slow ones on one worker set the figure (docs/benchmarks.md, session 14);
        # 8 until session 18 (sweep_speedup)
        r.update(sweep_speedup(tmp, seeds=6))
        print(f"sweep: {r['sweep_wall_jobs1_s']:.1f} s (jobs 1) / {r['sweep_wall_jobs2_s']:.1f} s (jobs 2) = "
              f"{r['sweep_speedup_jobs2']:.2f}", flush=True)
    r["load_after"] = load()
    if a.json:
        atomic_write_text(a.json, json.dumps(r, indent=1) + "\n")
        print(f"wrote {a.json}")
    if not a.quick and not a.no_write:
        figure(r, ROOT / "docs/figures/benchmark.png")
        replace_section(ROOT / "docs/benchmarks.md", BEGIN, END, section(r, a.quick))
        print("wrote docs/benchmarks.md and docs/figures/benchmark.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
