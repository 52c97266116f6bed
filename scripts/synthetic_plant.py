#!/usr/bin/env python3
"""The adaptive unit on a synthetic linear plant: steps per round against gain and noise.

Writes the table of docs/adaptive_unit.md, "Measured on a synthetic plant"
(between its markers; --no-write prints it):

    python scripts/synthetic_plant.py

Plant (sd2_learning.synthetic, the same as tests/test_adaptive_unit.py's):
df = df0 + G . q + N(0, sigma), G = (G_hip, G_hip / 4, 0) N/rad, needed
correction 20 N, eps 1 N, the paper's parameters (dq 0.015 deg), PP 2. Five
rounds per seed with the neurons kept, the plant reset to df0 each round
with a fresh noise seed; 9 seeds; a round is capped at 20,000 steps.
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from sd2_common.fileio import replace_section
from sd2_learning import AdaptiveUnit
from sd2_learning.synthetic import Plant, run_round

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "adaptive_unit.md"
BEGIN, END = "<!-- synthetic_plant:begin -->", "<!-- synthetic_plant:end -->"
OFFSET, EPS, CAP, ROUNDS, SEEDS = 20.0, 1.0, 20000, 5, 9
DQ = math.radians(0.015)


def cell(g_hip: float, sigma: float):
    """Return the steps per round (None: capped) per seed, and how many seeds ended round 5 on the hip."""
    steps, hip = [], 0
    for s in range(SEEDS):
        unit = AdaptiveUnit(seed=s)
        per = []
        for r in range(ROUNDS):
            if r:
                unit.new_round()
            n, dec = run_round(unit, Plant((g_hip, g_hip / 4, 0.0), OFFSET, sigma, seed=1000 * s + r),
                               max_steps=CAP)
            per.append(n)
        jc = np.abs(unit.joint_change(2))
        hip += int(jc[0] >= max(jc[2], jc[6]))
        steps.append(per)
    return steps, hip


def table() -> str:
    t0 = time.monotonic()
    rows = []
    for g in (100.0, 400.0, 1000.0):
        for sigma in (0.05, 0.3, 1.0):
            steps, hip = cell(g, sigma)
            r1 = [x if x is not None else CAP for x in (p[0] for p in steps)]
            capped = sum(1 for p in steps for x in p if x is None)

            def med(i):
                return statistics.median(p[i] if p[i] is not None else CAP for p in steps)
            rows.append(f"| {g:g} | {g * DQ / 0.1:.2f} | {sigma:g} | {sigma / (g * DQ):.3g} | "
                        f"{math.ceil((OFFSET - EPS) / (g * DQ))} | {statistics.median(r1):g} [{min(r1)}-{max(r1)}] | "
                        f"{med(1):g} | {med(4):g} | {capped} | {hip}/{SEEDS} |")
    return "\n".join([
        BEGIN, "",
        f"Written by `scripts/synthetic_plant.py` ({time.monotonic() - t0:.0f} s). {SEEDS} seeds, {ROUNDS} rounds "
        f"each; a capped round counts as {CAP} steps.", "",
        "| G_hip N/rad | z per step (0.1 N) | sigma N | sigma / (G_hip dq) | min steps | round 1 median [min-max] "
        "| round 2 median | round 5 median | rounds capped | hip won after 5 rounds |",
        "|---|---|---|---|---|---|---|---|---|---|", *rows, "", END])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args(argv)
    text = table()
    if a.no_write:
        print(text)
    else:
        replace_section(DOC, BEGIN, END, text, default="# The adaptive unit\n")
        print(f"wrote {DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
