#!/usr/bin/env python3
"""Record the level gait's reference X/L, support margin and landing band, and measure their noise.

They are the climb's sensor-unit target, the margin ratio's denominator and where its landing-ankle rule acts.

    python scripts/record_level_reference.py              # seeds 0 1 2, 10 steps each (~1 min)
    python scripts/record_level_reference.py --check      # measure only, write nothing

Walks the level gait on level ground (batch runner, default sensor noise),
takes per step and PP the mean gauge X/L of the PP window (eqs. 1-3, the
last 5 setpoints of the phase, as the sensor unit reads it) and the largest
ground-truth support margin over the same window (monitor.py says why), drops step 0 (the start
from rest), and stores the mean X/L and the smallest margin over seeds and steps into the gait
file as `x_over_l_level` and `support_margin_level_m`. In the landing phases and the
phases after them it also takes the landing foot's toe - heel gauge at every setpoint and
stores its mean and standard deviation (pooled over --band-window setpoints on each side)
as `landing_df_level_n` and `landing_df_spread_n`: the level band outside of which the
landing-ankle rule acts (su_landing_band, docs/climb.md). The keys are appended; the rest of the
file, written by `python -m sd2_bringup.gait_design`, is left byte for byte. Re-run it
after the gait design. The spread printed (and written to
docs/figures/level_reference.yaml) is what su_tolerance_xl is set from
(docs/climb.md).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

from sd2_bringup.batch import run_episode
from sd2_bringup.gait_design import FOOT_VARIANTS, foot_file
from sd2_common.fileio import atomic_write_text
from sd2_control.config import load_gait
from sd2_control.gait import table_rows
from sd2_learning.sensor_unit import landing_df, landing_profile, landing_rule_foot

ROOT = Path(__file__).resolve().parents[1]
KEYS = ("x_over_l_level", "support_margin_level_m")
BAND_KEYS = ("landing_df_level_n", "landing_df_spread_n")


def _rel(path: str) -> str:
    p = Path(path).resolve()
    return str(p.relative_to(ROOT)) if p.is_relative_to(ROOT) else str(p)


def level_walk(gait_file: str, seed: int, steps: int,
               sim: dict | None = None) -> tuple[np.ndarray, np.ndarray, dict[int, list[np.ndarray]]]:
    """Walk the level gait.

    Return X/L and support margin (m) per step and PP, each (steps, 8), and
    per landing phase and the phase after it (1..8) one row per step from step
    1 on of the landing foot's toe - heel gauge (N) at every setpoint, as the
    sensor unit reads it (sensor_unit.landing_df).
    """
    params = {"sim_node": {"seed": seed, "terrain": "level", "slope_deg": 0.0, **(sim or {})},
              "gait_memory": {"gait_file": gait_file},
              "adaptive_unit": {"mode": "off", "gait_file": gait_file}}
    swing = load_gait(gait_file).swing_leg
    feet = {ph: landing_rule_foot(swing, ph % 8) for ph in range(1, 9)}
    rows: dict[tuple[int, int], np.ndarray] = {}

    def observer(k, sim, obs, gs):
        if gs is not None and gs.step_count >= 1 and feet[gs.phase] is not None:
            row = rows.setdefault((gs.step_count, gs.phase), np.full(gs.setpoints_per_phase, np.nan))
            row[gs.setpoint_index] = landing_df(obs.gauges, feet[gs.phase])

    r = run_episode(params, max_ticks=steps * 2000 + 10, stop_steps=steps, observer=observer)
    if r.summary["fell"] or r.summary["steps_completed"] < steps:
        raise RuntimeError(f"seed {seed}: the level walk did not complete {steps} steps: {r.summary['fall_reason']}")
    xl = np.array(r.summary["cog_x_over_l_by_step"][:steps], dtype=float)
    margin = np.array(r.summary["support_margin_by_step_m"][:steps], dtype=float)
    by_phase: dict[int, list[np.ndarray]] = {}
    for (step, phase), row in sorted(rows.items()):
        if step < steps:                      # the stop comes in the next step's first tick
            by_phase.setdefault(phase, []).append(row)
    return xl, margin, by_phase


def write_keys(path: Path, values: dict[str, list[float]], band: dict[str, list] | None = None) -> None:
    """Replace (or append) the reference keys at the end of the gait file.

    band: the landing band's tables (BAND_KEYS), written as YAML blocks.
    """
    ours = KEYS + BAND_KEYS
    keep, skipping = [], False
    for ln in path.read_text().splitlines():
        if any(ln.startswith(k + ":") for k in ours):
            skipping = True                   # the key's line and its block's lines
        elif skipping and ln[:1] in (" ", "-"):
            continue
        else:
            skipping = False
        if not skipping:
            keep.append(ln)
    for k in KEYS:
        keep.append(f"{k}: [{', '.join(f'{x:.4f}' if k == KEYS[0] else f'{x:.5f}' for x in values[k])}]")
    text = "\n".join(keep) + "\n"
    if band is not None:
        text += yaml.safe_dump(band, sort_keys=False, default_flow_style=None, width=120)
    yaml.safe_load(text)
    atomic_write_text(path, text)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--foot", choices=sorted(FOOT_VARIANTS), default="quarter-back",
                    help="foot variant (sd2_bringup.gait_design.FOOT_VARIANTS): its robot and default gait file")
    ap.add_argument("--gait-file", default=None, help="default: the foot variant's gait file")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--band-window", type=int, default=5,
                    help="setpoints on each side pooled into the landing band's statistics")
    ap.add_argument("--check", action="store_true", help="measure and print, write nothing")
    ap.add_argument("--numbers", type=Path, default=None,
                    help="default docs/figures/level_reference[_FOOT].yaml")
    a = ap.parse_args(argv)
    sim, _, _, gait_file = FOOT_VARIANTS[a.foot]
    a.gait_file = a.gait_file or str(gait_file)
    a.numbers = a.numbers or foot_file(ROOT / "docs/figures/level_reference.yaml", a.foot)
    xls, margins, landing = [], [], {}
    for seed in a.seeds:
        xl, m, rows = level_walk(a.gait_file, seed, a.steps, sim)
        xls.append(xl[1:])
        margins.append(m[1:])
        for phase, r in rows.items():
            landing.setdefault(phase, []).extend(r)
    xl = np.concatenate(xls)         # (seeds * (steps - 1), 8)
    m = np.concatenate(margins)
    ref_xl, ref_m = xl.mean(axis=0), m.mean(axis=0)
    dev = np.abs(xl - ref_xl)
    res = {
        "gait_file": _rel(a.gait_file), "seeds": a.seeds, "steps": a.steps, "steps_used": "1..steps-1",
        "x_over_l_level": ref_xl.round(4).tolist(),
        "x_over_l_std": xl.std(axis=0).round(4).tolist(),
        "x_over_l_max_abs_dev": dev.max(axis=0).round(4).tolist(),
        "support_margin_mean_m": ref_m.round(5).tolist(),
        "support_margin_level_m": m.min(axis=0).round(5).tolist(),   # = the minimum, stored as the reference
        "support_margin_max_m": m.max(axis=0).round(5).tolist(),
    }
    n = load_gait(a.gait_file).setpoints_per_phase
    mean, spread = landing_profile(landing, n, a.band_window)
    res["landing_band"] = {
        "window_setpoints": a.band_window, "steps_per_phase": {ph: len(r) for ph, r in sorted(landing.items())},
        "by_phase_mean_n": {ph: float(np.nanmean(mean[ph - 1]).round(2)) for ph in sorted(landing)},
        "by_phase_largest_spread_n": {ph: float(np.nanmax(spread[ph - 1]).round(2)) for ph in sorted(landing)}}
    print(yaml.safe_dump(res, sort_keys=False, default_flow_style=None, width=120))
    print(f"largest |X/L - reference| over {len(xl)} level steps: {dev.max():.4f} "
          f"(PP {int(dev.max(axis=0).argmax())}); largest std {xl.std(axis=0).max():.4f}")
    if a.check:
        return 0
    # The margin reference is the smallest level value, not the mean: at the landing
    # PPs (3, 7) the level margin is two-valued (25 mm when the landed foot touches
    # within the PP window, 15 mm when it does not, both seen on level ground), and a
    # ratio over the mean would call a level step 0.6 of level (docs/climb.md).
    band = {k: table_rows(table, 2) for k, table in zip(BAND_KEYS, (mean, spread))}
    write_keys(Path(a.gait_file), {KEYS[0]: ref_xl.tolist(), KEYS[1]: m.min(axis=0).tolist()}, band)
    g = load_gait(a.gait_file)
    assert g.x_over_l_level is not None and g.landing_df_level is not None
    a.numbers.write_text(yaml.safe_dump(res, sort_keys=False, default_flow_style=None, width=120))
    print(f"wrote {KEYS} into {a.gait_file}; numbers in {a.numbers}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
