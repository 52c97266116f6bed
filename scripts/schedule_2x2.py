#!/usr/bin/env python3
"""E1's training schedule as a 2x2 on the quieter servo loop.

    python scripts/schedule_2x2.py                 # 10 seeds; rewrites its section of docs/servo.md
    python scripts/schedule_2x2.py --seeds 3 --no-write
    python scripts/schedule_2x2.py --cells 0,1 & python scripts/schedule_2x2.py --cells 2,3   # in parallel

Each cell's runs are kept in docs/figures/schedule_2x2.json (per cell, with
the seeds it ran); the section is written once all four cells are there for
the same seeds.

E1 = static learning at PP2 on +3 deg, first round, fresh neurons. Factors:
a training step every setpoint (train_every 1, df_window 1: the paper's
schedule) vs every 4 setpoints on the mean df of the last 2 (the driver's
default), and the swing ankle's joint neuron enabled vs disabled. A round is
capped at 6000 training steps. A fall counts as a failure; training steps are
reported over all seeds (median and range), falls included with the steps they
had reached, so no statistic is taken over survivors only.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from sd2_common.fileio import atomic_write_text, replace_section

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reproduce_paper import static_round  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "servo.md"
BEGIN, END = "<!-- schedule_2x2:begin -->", "<!-- schedule_2x2:end -->"
MAX_STEPS = 6000
CELLS = (   # label, adaptive_unit overrides
    ("every setpoint, swing ankle enabled", {"train_every": 1, "df_window": 1, "disable_swing_ankle": False}),
    ("every setpoint, swing ankle disabled", {"train_every": 1, "df_window": 1, "disable_swing_ankle": True}),
    ("every 4 setpoints (mean of 2), swing ankle enabled", {"train_every": 4, "df_window": 2, "disable_swing_ankle": False}),
    ("every 4 setpoints (mean of 2), swing ankle disabled", {"train_every": 4, "df_window": 2, "disable_swing_ankle": True}),
)


def med_range(xs) -> str:
    return f"{statistics.median(xs):g} [{min(xs)}-{max(xs)}]" if xs else "-"


CACHE = ROOT / "docs" / "figures" / "schedule_2x2.json"


def run(seeds, cells) -> list[dict]:
    out = []
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        for label, au in (CELLS[i] for i in cells):
            res = []
            for s in seeds:
                r, _, _, _ = static_round(tmp, 3.0, s, f"{label[:20]}_{s}".replace(" ", "_"),
                                          extra={"adaptive_unit": {**au, "max_training_steps": MAX_STEPS}})
                r = r[0]
                res.append({"seed": s, "steps": int(r["training_steps"]), "fell": bool(r["fell"]),
                            "converged": bool(r["converged"]) and not r["fell"],
                            "xl_end": r["cog_x_over_l_end"]})
                print(f"  {label}: seed {s} {res[-1]}", flush=True)
            out.append({"label": label, "au": au, "runs": res})
    return out


def section(cells, seeds, wall) -> str:
    n = len(seeds)
    lines = [BEGIN, "",
             f"Written by `scripts/schedule_2x2.py` ({n} seeds: {seeds[0]}-{seeds[-1]}; the slowest cell took {wall:.0f} s on a shared machine). "
             f"E1: PP2, +3 deg, first round, fresh neurons; cap {MAX_STEPS} training steps. Steps: median [range] over "
             "all seeds (a fallen round counts with the steps it reached, and as a failure).", "",
             "| schedule | converged | fell | not converged by the cap | training steps, all seeds | steps, converged rounds |",
             "|---|---|---|---|---|---|"]
    for c in cells:
        rs = c["runs"]
        conv = [r for r in rs if r["converged"]]
        fell = sum(r["fell"] for r in rs)
        capped = sum(1 for r in rs if not r["converged"] and not r["fell"])
        lines.append(f"| {c['label']} | {len(conv)}/{n} | {fell}/{n} | {capped}/{n} | "
                     f"{med_range([r['steps'] for r in rs])} | {med_range([r['steps'] for r in conv])} |")
    lines += ["", "Per seed (steps, C converged / F fell / - capped):", "",
              "| schedule | " + " | ".join(str(s) for s in seeds) + " |", "|---|" + "---|" * n]
    for c in cells:
        lines.append(f"| {c['label']} | " + " | ".join(
            f"{r['steps']} {'C' if r['converged'] else 'F' if r['fell'] else '-'}" for r in c["runs"]) + " |")
    lines += ["", END]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--cells", default="0,1,2,3", help="which cells (0-3, order of CELLS) to run")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args(argv)
    seeds = list(range(a.seeds))
    which = [int(x) for x in a.cells.split(",")]
    t0 = time.monotonic()
    cells = run(seeds, which)
    wall = time.monotonic() - t0
    if a.no_write:
        print(section(cells, seeds, wall) if len(cells) == len(CELLS) else cells)
        return 0
    store = json.loads(CACHE.read_text()) if CACHE.exists() else {}
    for c in cells:
        store[c["label"]] = {**c, "seeds": seeds, "wall_s": wall}
    atomic_write_text(CACHE, json.dumps(store, indent=1))
    have = [store.get(label) for label, _ in CELLS]
    if all(h is not None and h["seeds"] == seeds for h in have):
        text = section(have, seeds, max(h["wall_s"] for h in have))
        replace_section(DOC, BEGIN, END, text, default="# The servo loop\n")
        print(f"wrote {DOC}")
    else:
        print(f"kept cells {which} in {CACHE}; the section is written when all cells have run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
