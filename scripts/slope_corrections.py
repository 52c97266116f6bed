#!/usr/bin/env python3
"""Posture corrections each PP of the level gait needs on uniform slopes, and
whether the corrected postures stand (docs/slope-feasibility.md).

Usage (project env):
    python scripts/slope_corrections.py [--gait FILE] [--slopes -10 -5 5 10 20]
        [--seeds 0 1 2] [--hold-s 3] [--no-hold] [--yaml OUT]

Kinematics: sd2_sim.slope_feasibility.posture_corrections (noise-free). Holds:
the corrected posture reset on the slope (stance foot flat) and held by the
project's PI controller for --hold-s seconds with default sensor noise, per
seed; the margin ratio is the ground-truth support margin (min over the last
second, hull of the contacts loaded within the last 5 ticks) divided by the
same for the level posture on level ground with the same seed.
Deterministic (seeded).
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
for _pkg in ("sd2_sim", "sd2_control"):
    _p = str(ROOT / "ros2_ws" / "src" / _pkg)
    if _p not in sys.path:
        sys.path.insert(0, _p)

from sd2_control.config import load_gait  # noqa: E402
from sd2_sim.slope_feasibility import (DOUBLE_SUPPORT_PPS, SlopeFeasibility, hold,  # noqa: E402
                                       posture_corrections)


def _plain(v):
    """numpy scalars -> Python (yaml.safe_dump)."""
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.generic):
        return v.item()
    return v


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--gait", default="", help="gait YAML (default: the package's gait_level.yaml)")
    ap.add_argument("--slopes", type=float, nargs="+", default=[-10.0, -5.0, 5.0, 10.0, 20.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--hold-s", type=float, default=3.0)
    ap.add_argument("--no-hold", action="store_true")
    ap.add_argument("--methods", nargs="+", default=["ankle", "torso"],
                    help="single-support methods to tabulate")
    ap.add_argument("--yaml", type=Path, default=None, help="write the numbers here")
    a = ap.parse_args(argv)
    gait = load_gait(a.gait)
    feas = SlopeFeasibility()
    level_hold = {}
    if not a.no_hold:
        for pp in range(8):
            for seed in a.seeds:
                level_hold[(pp, seed)] = hold(gait.pps[pp], pp, 0.0, a.hold_s, seed)
    rows = []
    print("| slope | PP | method | ref X/L | level posture | corrected | d hip pair | d left ankle | d right ankle "
          "| in range | torso tilt | swing clearance | hold: fell | true X/L | gauge X/L | margin ratio |")
    print("|" + "---|" * 16)
    for slope in a.slopes:
        for method in a.methods:
            for c in posture_corrections(gait.pps, slope, single_support_method=method, feas=feas):
                if method != a.methods[0] and c.pp in DOUBLE_SUPPORT_PPS:
                    continue
                row = {"slope_deg": slope, "pp": c.pp, "method": c.method,
                       "reference_x_over_l": c.reference_x_over_l,
                       "uncorrected_x_over_l": c.uncorrected_x_over_l, "x_over_l": c.x_over_l,
                       "d_hip_pair_deg": c.d_hip_pair_deg, "d_left_ankle_deg": c.d_left_ankle_deg,
                       "d_right_ankle_deg": c.d_right_ankle_deg, "within_range": c.within_range,
                       "feasible": c.feasible, "torso_tilt_deg": c.torso_tilt_deg,
                       "swing_clearance_m": None if math.isnan(c.swing_clearance_m) else c.swing_clearance_m}
                hold_txt = ["-"] * 4
                if not a.no_hold:
                    hs = [hold(c.q, c.pp, slope, a.hold_s, seed) for seed in a.seeds]
                    ratios = [h.margin_min_m / level_hold[(c.pp, s)].margin_min_m for h, s in zip(hs, a.seeds)]
                    row["hold"] = [{"seed": s, "fell": h.fell, "fall_reason": h.fall_reason,
                                    "true_x_over_l": h.true_x_over_l, "gauge_x_over_l": h.gauge_x_over_l,
                                    "margin_min_m": h.margin_min_m, "margin_ratio": r,
                                    "level_margin_min_m": level_hold[(c.pp, s)].margin_min_m}
                                   for h, s, r in zip(hs, a.seeds, ratios)]
                    fell = sum(h.fell for h in hs)
                    hold_txt = [f"{fell}/{len(hs)}",
                                " ".join(f"{h.true_x_over_l:.3f}" for h in hs),
                                " ".join(f"{h.gauge_x_over_l:.3f}" for h in hs),
                                f"{min(ratios):.2f}" if not fell else "-"]
                rows.append(row)
                clr = "-" if row["swing_clearance_m"] is None else f"{1000 * c.swing_clearance_m:.1f} mm"
                print(f"| {slope:+.0f} | {c.pp} | {c.method} | {c.reference_x_over_l:.3f} | "
                      f"{c.uncorrected_x_over_l:.3f} | {c.x_over_l:.3f} | {c.d_hip_pair_deg:+.1f} | "
                      f"{c.d_left_ankle_deg:+.1f} | {c.d_right_ankle_deg:+.1f} | "
                      f"{'yes' if c.within_range else 'no'} | {c.torso_tilt_deg:.1f} | {clr} | "
                      + " | ".join(hold_txt) + " |", flush=True)
    if not a.no_hold:
        lv = [{"pp": pp, "seed": s, "fell": h.fell, "true_x_over_l": h.true_x_over_l,
               "gauge_x_over_l": h.gauge_x_over_l, "margin_min_m": h.margin_min_m}
              for (pp, s), h in sorted(level_hold.items())]
    else:
        lv = []
    if a.yaml:
        a.yaml.parent.mkdir(parents=True, exist_ok=True)
        a.yaml.write_text(yaml.safe_dump(_plain({"seeds": a.seeds, "hold_s": a.hold_s, "level_holds": lv,
                                          "corrections": rows}), sort_keys=False, width=120))
    return 0


if __name__ == "__main__":
    sys.exit(main())
