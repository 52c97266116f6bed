#!/usr/bin/env python3
"""E1's training schedule as a 2x2 on the quieter servo loop.

    python scripts/schedule_2x2.py                 # 10 seeds; rewrites its section of docs/servo.md
    python scripts/schedule_2x2.py --seeds 3 --no-write
    python scripts/schedule_2x2.py --cells 0,1 & python scripts/schedule_2x2.py --cells 2,3   # in parallel

Each round's result is kept in docs/figures/schedule_2x2.json as soon as it
is measured (delete the file to measure again); the section is written once
every cell has every seed.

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
    ("every 4 setpoints (mean of 2), swing ankle enabled",
     {"train_every": 4, "df_window": 2, "disable_swing_ankle": False}),
    ("every 4 setpoints (mean of 2), swing ankle disabled",
     {"train_every": 4, "df_window": 2, "disable_swing_ankle": True}),
)


def med_range(xs) -> str:
    return f"{statistics.median(xs):g} [{min(xs)}-{max(xs)}]" if xs else "-"


CACHE = ROOT / "docs" / "figures" / "schedule_2x2.json"


def _load() -> dict:
    return json.loads(CACHE.read_text()) if CACHE.exists() else {}


def run(seeds, cells) -> None:
    """Run the missing (cell, seed) rounds.

    Each result goes into CACHE at once, so an interrupted sweep resumes
    where it stopped and cells can run in parallel processes.
    """
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        for label, au in (CELLS[i] for i in cells):
            for s in seeds:
                if str(s) in _load().get(label, {}):
                    continue
                # one folder per (cell, seed): a round stores its learned gait there, and a later
                # round in the same folder would start from it (the labels share 20 characters)
                r, _, _, _ = static_round(tmp, 3.0, s, f"cell{CELLS.index((label, au))}_{s}",
                                          extra={"adaptive_unit": {**au, "max_training_steps": MAX_STEPS}})
                r = r[0]
                res = {"seed": s, "steps": int(r["training_steps"]), "fell": bool(r["fell"]),
                       "converged": bool(r["converged"]) and not r["fell"], "xl_end": r["cog_x_over_l_end"]}
                store = _load()          # re-read: another process may have added its runs
                store.setdefault(label, {})[str(s)] = res
                atomic_write_text(CACHE, json.dumps(store, indent=1, sort_keys=True))
                print(f"  {label}: seed {s} {res}", flush=True)


def section(cells, seeds, wall=0.0) -> str:
    n = len(seeds)
    lines = [BEGIN, "",
             f"Written by `scripts/schedule_2x2.py` ({n} seeds: {seeds[0]}-{seeds[-1]}). "
             f"E1: PP2, +3 deg, first round, fresh neurons; cap {MAX_STEPS} training steps. Steps: median [range] over "
             "all seeds (a fallen round counts with the steps it reached, and as a failure).", "",
             "| schedule | converged | fell "
             "| not converged by the cap | training steps, all seeds | steps, converged rounds |",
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
    run(seeds, which)
    store = _load()
    cells = [{"label": label, "runs": [store.get(label, {}).get(str(s)) for s in seeds]} for label, _ in CELLS]
    if any(r is None for c in cells for r in c["runs"]):
        print(f"cells {which} done ({time.monotonic() - t0:.0f} s)"
              f"; the section is written when every cell has all seeds")
        return 0
    text = section(cells, seeds, time.monotonic() - t0)
    if a.no_write:
        print(text)
    else:
        replace_section(DOC, BEGIN, END, text, default="# The servo loop\n")
        print(f"wrote {DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
