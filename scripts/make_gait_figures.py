#!/usr/bin/env python3
"""Fig. 5 of the project: X/L over one step of the level gait, level vs +5 deg.

Usage (project env):  python scripts/make_gait_figures.py [--out PNG] [--slope 5]

X/L per setpoint comes from the gauges with eqs. (1)-(3)
(sd2_control.cog.cog_x_over_l) in run_episode(record=True) traces, default
sensor noise, seed 0. The shaded band is the support area along the walking
direction in the same frame: both feet (0-1.5 L, eq. A; 0.5-2 L, eq. B) in
phases 1, 4, 5, 8 and the stance foot alone in phases 2-3 and 6-7.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from sd2_bringup import gait_design as dg

# Support range (X/L) per phase 1..8 in the frame of eqs. (1)/(2).
SUPPORT = {1: (0.0, 1.5), 2: (0.5, 1.5), 3: (0.5, 1.5), 4: (0.5, 2.0),
           5: (0.5, 2.0), 6: (1.0, 2.0), 7: (1.0, 2.0), 8: (0.0, 1.5)}


def step_trace(slope_deg: float, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(setpoint 0..1999, X/L) of the first complete step on this slope."""
    from sd2_bringup.batch import run_episode
    from sd2_control.cog import cog_x_over_l
    r = run_episode(dg.episode_params(str(dg.GAIT_FILE), slope_deg, seed=seed),
                    max_ticks=2010, stop_steps=1, record=True)
    if r.summary["fell"]:
        raise RuntimeError(f"fell on {slope_deg} deg: {r.summary['fall_reason']}")
    tr = r.trace
    # The gauges at tick k+1 answer the setpoint emitted at tick k.
    ph, idx, g = tr["phase"][:-1], tr["index"][:-1], tr["gauges"][1:]
    xl = np.array([cog_x_over_l(f, int(p)) for f, p in zip(g, ph)])
    return (ph - 1) * 250 + idx, xl


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=dg.ROOT / "docs/figures/fig5_xl_level_vs_slope.png")
    ap.add_argument("--slope", type=float, default=5.0)
    a = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    s0, x0 = step_trace(0.0)
    s5, x5 = step_trace(a.slope)
    fig, ax = plt.subplots(figsize=(9, 4.2), dpi=120)
    sp = np.arange(2000)
    lo = np.array([SUPPORT[k // 250 + 1][0] for k in sp])
    hi = np.array([SUPPORT[k // 250 + 1][1] for k in sp])
    ax.fill_between(sp, lo, hi, color="0.88", label="support area")
    ax.plot(s0, x0, color="0.35", lw=1.0, ls="--", label="level")
    ax.plot(s5, x5, color="C3", lw=1.0, label=f"{a.slope:+g} deg")
    pp_sp = [249 + 250 * k for k in range(8)]
    design = [dg.X_OVER_L_DESIGN[(k + 1) % 8] for k in range(8)]
    ax.plot(pp_sp, design, "ko", ms=4, label="design X/L at the PPs")
    for k in range(1, 8):
        ax.axvline(250 * k, color="0.7", lw=0.5)
    ax.set_xlim(0, 1999)
    ax.set_ylim(-0.1, 2.1)
    ax.set_xlabel("setpoint in the step (250 per phase, 28 ms each)")
    ax.set_ylabel("COG projection X/L (eqs. 1-3)")
    ax.set_title("Level gait on level ground and on a slope, one step (seed 0, sensor noise on)")
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    a.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.out)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
