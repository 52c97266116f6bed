#!/usr/bin/env python3
"""Summarise a climb sweep (scripts/sweep.py climb ...) as the robustness table and figures of docs/climb.md.

    python scripts/climb_report.py runs/sweep_climb                       # table to stdout
    python scripts/climb_report.py runs/sweep_climb --figures docs/figures
    python scripts/climb_report.py runs/sweep_climb --reclimb runs/reclimb   # second climbs, neurons carried

Reads OUT/runs/<cell>/summary.json only. Per slope: climbed (no fall and the
asked steps done; with the Wilson 95 % interval of that fraction), falls
(with the step they happened in), training steps and PPs trained (over all
seeds, falls included), the smallest support-margin ratio of the last
complete step (climbed runs), the largest |X/L - level reference| of the
last complete step (climbed runs), how many climbs meet every target of
the issue (meets_targets), the wall time, and a line over all slopes. Then
the climbs by the largest heading the robot turned to
(`max_abs_torso_yaw_deg`): a robot without yaw joints cannot turn back, and
on a slope a heading tilts the ground sideways under it. With --figures: per
slope class (downhill, uphill) the X/L at each PP of every complete step of
one seed's climb against the level reference, and the largest heading of
every climb over its slope (climb_yaw.png).
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np


def load(sweep: Path) -> list[dict]:
    out = []
    for f in sorted((sweep / "runs").glob("*/summary.json")):
        s = json.loads(f.read_text())
        s["_cell"] = f.parent.name
        out.append(s)
    return out


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Return the Wilson score interval (95 % for z = 1.96) of a fraction k/n.

    A row of the table is one draw of the sensor noise per seed: one extra draw at the start moved
    the default robot's +5 deg row from 6 to 2 of 10 (docs/climb.md, session 11), so a row's count
    comes with its interval. Wilson, not k/n +- z sqrt(p(1-p)/n): it stays inside [0, 1] and is not
    empty at 0/n or n/n.
    """
    if n <= 0 or not 0 <= k <= n:
        raise ValueError(f"need 0 <= k <= n and n > 0, got k={k}, n={n}")
    p = k / n
    den = 1.0 + z * z / n
    mid = (p + z * z / (2 * n)) / den
    half = z * ((p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5) / den
    return max(0.0, mid - half), min(1.0, mid + half)


def climbed(s: dict, steps: int) -> bool:
    return s.get("status") == "ok" and not s.get("fell") and (s.get("steps_completed") or 0) >= steps


def last_dev(s: dict) -> float:
    ref, last = s.get("reference_x_over_l_by_pp"), (s.get("cog_x_over_l_by_step") or [None])[-1]
    if not ref or not last:
        return float("nan")
    d = [abs(a - b) for a, b in zip(last, ref) if a is not None and b is not None]
    return max(d) if len(d) == 8 else float("nan")


def meets_targets(s: dict, steps: int, tol: float = 0.15, margin: float = 0.8, quiet_steps: int = 2) -> bool:
    """Return whether a climb meets the issue's targets at its last complete step.

    Climbed, X/L within tol of the level reference at every PP, the support-margin ratio at least margin
    at every PP, and at least quiet_steps complete steps at the end without a training step (the
    acceptance check's reading, without its "at least one round": level ground trains nothing).
    """
    if not climbed(s, steps) or not (last_dev(s) <= tol):
        return False
    ratio = s.get("support_margin_ratio_by_pp") or []
    return (len(ratio) == 8 and all(r is not None and r >= margin for r in ratio)
            and (s.get("steps_without_training_at_end") or 0) >= quiet_steps)


def table(rows: list[dict], steps: int) -> str:
    by: dict[float, list[dict]] = {}
    for s in rows:
        by.setdefault(float(s["slope_deg"]), []).append(s)
    lines = ["| slope, deg | climbed (95 % interval) | falls (after N complete steps) | training steps, mean (max) | "
             "PPs trained | "
             "min margin ratio (climbed) | max abs X/L - ref, last step (climbed) | meets every target | "
             "wall s, mean |",
             "|---|---|---|---|---|---|---|---|---|"]
    for slope in sorted(by):
        ss = by[slope]
        ok = [s for s in ss if climbed(s, steps)]
        falls = [s for s in ss if s.get("fell")]
        ts = [sum(r["training_steps"] for r in s.get("rounds") or []) for s in ss]
        pps = sorted({r["pp"] for s in ss for r in s.get("rounds") or []})
        ratios = [min(r for r in s["support_margin_ratio_by_pp"] if r is not None)
                  for s in ok if s.get("support_margin_ratio_by_pp")]
        devs = [last_dev(s) for s in ok]
        walls = [s.get("wall_time_s", float("nan")) for s in ss]
        fall_steps = ", ".join(str(s.get("steps_completed")) for s in falls)
        lines.append(
            f"| {slope:+.0f} | {len(ok)}/{len(ss)} ({'%.2f-%.2f' % wilson(len(ok), len(ss))}) | {len(falls)}"
            + (f" ({fall_steps})" if falls else "")
            + f" | {np.mean(ts):.0f} ({max(ts)}) | {','.join(map(str, pps)) or '-'} | "
            + (f"{min(ratios):.2f}" if ratios else "-") + " | "
            + (f"{np.nanmax(devs):.3f}" if devs else "-")
            + f" | {sum(meets_targets(s, steps) for s in ss)} | {np.nanmean(walls):.0f} |")
    ok = sum(climbed(s, steps) for s in rows)
    lines.append(f"| all | {ok}/{len(rows)} | {sum(bool(s.get('fell')) for s in rows)} | | | | | "
                 f"{sum(meets_targets(s, steps) for s in rows)} | |")
    return "\n".join(lines)


def yaw_table(rows: list[dict], steps: int, limit_deg: float = 4.0) -> str:
    """Climbs and falls by the largest heading the robot turned to: above limit_deg, and not."""
    lines = ["| largest heading (max_abs_torso_yaw_deg) | runs | climbed | fell | median heading of the falls, "
             "of the climbs (deg) |", "|---|---|---|---|---|"]
    for name, keep in ((f"more than {limit_deg:g} deg", lambda y: y > limit_deg),
                       (f"{limit_deg:g} deg or less", lambda y: y <= limit_deg)):
        ss = [s for s in rows if s.get("max_abs_torso_yaw_deg") is not None and keep(s["max_abs_torso_yaw_deg"])]
        ok = [s for s in ss if climbed(s, steps)]
        fell = [s for s in ss if s.get("fell")]
        med = [f"{np.median([s['max_abs_torso_yaw_deg'] for s in g]):.1f}" if g else "-" for g in (fell, ok)]
        lines.append(f"| {name} | {len(ss)} | {len(ok)} | {len(fell)} | {med[0]}, {med[1]} |")
    return "\n".join(lines)


def figures(rows: list[dict], out: Path, steps: int) -> list[Path]:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    made = []
    for name, sign in (("downhill", -1), ("uphill", 1)):
        ss = sorted((s for s in rows if np.sign(float(s["slope_deg"])) == sign),
                    key=lambda s: (-climbed(s, steps), abs(float(s["slope_deg"])), s["_cell"]))
        slopes = sorted({float(s["slope_deg"]) for s in ss}, key=abs)
        if not slopes:
            continue
        fig, axes = plt.subplots(1, len(slopes), figsize=(3.2 * len(slopes), 3.2), sharey=True, squeeze=False)
        for ax, slope in zip(axes[0], slopes):
            s = next(x for x in ss if float(x["slope_deg"]) == slope)
            ref = s.get("reference_x_over_l_by_pp")
            if ref:
                ax.plot(range(8), ref, "k-", lw=2, label="level reference")
            for k, xl in enumerate(s.get("cog_x_over_l_by_step") or []):
                ax.plot(range(8), [np.nan if v is None else v for v in xl], ".-", lw=0.8,
                        color=plt.cm.viridis(k / max(1, steps)), label=f"step {k}" if slope == slopes[0] else None)
            state = "climbed" if climbed(s, steps) else f"fell after {s.get('steps_completed')} steps"
            ax.set_title(f"{slope:+.0f} deg, {s['_cell']}: {state}", fontsize=8)
            ax.set_xlabel("PP")
        axes[0][0].set_ylabel("X/L (gauges)")
        axes[0][0].legend(fontsize=6)
        fig.tight_layout()
        p = out / f"climb_xl_{name}.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        made.append(p)
    yawed = [s for s in rows if s.get("max_abs_torso_yaw_deg") is not None]
    if yawed:
        fig, ax = plt.subplots(figsize=(6.4, 3.4))
        for ok, style, label in ((True, dict(marker="o", color="tab:green"), "climbed"),
                                 (False, dict(marker="x", color="tab:red"), "fell / not done")):
            ss = [s for s in yawed if climbed(s, steps) == ok]
            # a little spread on x so that the seeds of one slope do not hide each other
            xs = [float(s["slope_deg"]) + 0.25 * ((i % 5) - 2) / 2 for i, s in enumerate(ss)]
            ax.scatter(xs, [s["max_abs_torso_yaw_deg"] for s in ss], s=18, label=label, **style)
        ax.set_xlabel("slope, deg")
        ax.set_ylabel("largest |heading|, deg")
        ax.set_title("How far the robot turned on its feet in each climb", fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        p = out / "climb_yaw.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        made.append(p)
    return made


def reclimb_table(first: list[dict], second: list[dict], steps: int) -> str:
    """Re-climbing: per cell, the first climb's training steps against the second's (its neurons carried)."""
    by_cell = {s["_cell"]: s for s in first}
    lines = ["| cell | first climb: climbed, training steps | re-climb: climbed, training steps |",
             "|---|---|---|"]
    tot1 = tot2 = 0
    for s2 in sorted(second, key=lambda s: s["_cell"]):
        s1 = by_cell.get(s2["_cell"])
        if s1 is None:
            continue
        n1, n2 = (sum(r["training_steps"] for r in s.get("rounds", [])) for s in (s1, s2))
        lines.append(f"| {s2['_cell']} | {'yes' if climbed(s1, steps) else 'no'}, {n1} | "
                     f"{'yes' if climbed(s2, steps) else 'no'}, {n2} |")
        tot1, tot2 = tot1 + n1, tot2 + n2
    ratio = f"{tot2 / tot1:.2f}" if tot1 else "-"
    lines.append(f"\ntotal training steps: first {tot1}, re-climb {tot2} (ratio {ratio}; every cell counted, "
                 "falls included)")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", type=Path)
    ap.add_argument("--steps", type=int, default=8)
    ap.add_argument("--figures", type=Path, default=None)
    ap.add_argument("--reclimb", type=Path, default=None,
                    help="a folder of second climbs (runs/<cell>/summary.json, started from the first's neurons)")
    a = ap.parse_args(argv)
    rows = load(a.sweep)
    if not rows:
        print(f"no summary.json under {a.sweep}/runs", file=sys.stderr)
        return 1
    print(table(rows, a.steps))
    if any(s.get("max_abs_torso_yaw_deg") is not None for s in rows):
        print()
        print(yaw_table(rows, a.steps))
    if a.reclimb:
        print()
        print(reclimb_table(rows, load(a.reclimb), a.steps))
    if a.figures:
        a.figures.mkdir(parents=True, exist_ok=True)
        for p in figures(rows, a.figures, a.steps):
            print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
