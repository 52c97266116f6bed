#!/usr/bin/env python3
"""Is the stance ankle-roll effort a lateral centre-of-pressure sensor? Reads climb_trace.py --record files.

    python scripts/climb_trace.py --slope 0 --seed 0 --steps 10 --record level0.npz   # and seeds 1, 2
    python scripts/climb_trace.py --slope -3 --seed 0 --course-start -1 --record m3.npz
    python scripts/effort_study.py --level level0.npz level1.npz level2.npz --case m3.npz

Printed (docs/climb.md "The ankle-roll effort as a lateral sensor"):

1. the level reference at every PP (the last `WINDOW` setpoints of each phase,
   step 0 dropped): the ankle-roll effort of each foot with the sign that
   makes a medial load positive (`MEDIAL_SIGN`), the ankle-pitch effort, the
   foot's true lateral centre of pressure and the COG's place (mm from its
   toe-heel line, medial > 0), the foot's load and its third point's load;
2. the fit, over the level single-support ticks, of the medial roll effort
   on load x lateral COP (N m): what the effort measures and its noise;
3. the band's false alarms on level ground: each level run against the band
   (the level mean +- `K_SIGMA` level std of the `WINDOW`-tick mean at the
   same phase and setpoint) of the others, share of ticks out, longest run;
4. for every --case: the same numbers at every phase end, each against the
   level reference (z: deviation / level std at that PP), with what the
   robot's own sensors say about the three points (`three_points`: the
   effort gives the third point's load, the gauges less its lever-rule
   shares give toe and heel); a summary of the PP windows (|z| > 4, outside
   the level range, the largest); the single-support lateral COP from the
   effort and gauges against the truth; the gauges of the foot the weight
   leaves at PP1 / PP5; the share of loaded ticks out of the band; and, if
   the case fell, both feet over the last --last seconds and when the
   effort left the band before the fall.
"""
from __future__ import annotations

import argparse
import sys
import warnings

import numpy as np

WINDOW = 5
"""Setpoints at the end of a phase, as the sensor unit's X/L window (su_xl_window)."""
MEDIAL_SIGN = np.array([1.0, -1.0])
"""Sign that turns each ankle-roll effort (left, right) into 'a medial load is positive' (measured:
level single support, the third point loaded, left effort > 0, right < 0)."""
ROLL, PITCH = (3, 7), (2, 6)
"""Effort columns of the ankle roll / pitch of each foot (sd2_common.robot.JOINT_NAMES)."""
STANCE = {1: 0, 2: 0, 3: 0, 5: 1, 6: 1, 7: 1}
"""The foot that carries the robot in each phase (gait_level.yaml swing_leg: the right leg swings in
phases 2-3, the left in 6-7; phases 1 and 5 shift the weight onto the stance foot)."""
WEIGHT_SHIFT = (1, 5)
"""Phases that end where the weight has shifted onto the next stance foot (PP1: left, PP5: right)."""
K_SIGMA = 4.0
"""Width of the level band, in level standard deviations at the same phase and setpoint."""
MIN_LOAD_N = 10.0
"""N on a foot's two gauges: a foot below it is not judged (a swing foot's effort is its own weight)."""
SIGMA_FLOOR = 0.05
"""N m: the smallest level std used for the band (where 27 steps happen to agree closely)."""


def load(path: str) -> dict:
    d = dict(np.load(path))
    d["path"] = path
    d["eroll"] = d["effort"][:, ROLL] * MEDIAL_SIGN
    d["epitch"] = d["effort"][:, PITCH]
    d["load"] = np.stack([d["forces"][:, :3].sum(1), d["forces"][:, 3:].sum(1)], 1)
    d["gload"] = np.stack([d["gauges"][:, :2].sum(1), d["gauges"][:, 2:].sum(1)], 1)
    return d


def phase_ends(d: dict) -> list[tuple[int, int, np.ndarray]]:
    """Return (step, phase, tick indices) of every phase end's window: the first WINDOW ticks from index n - WINDOW."""
    n = int(d["index"].max()) + 1
    out, seen = [], set()
    for i in np.flatnonzero(d["index"] == n - WINDOW):
        key = (int(d["step"][i]), int(d["phase"][i]))
        if key in seen or i + WINDOW > len(d["k"]):
            continue
        seen.add(key)
        out.append((*key, np.arange(i, i + WINDOW)))
    return out


def window_values(d: dict, idx: np.ndarray) -> dict:
    f3 = d["forces"][idx][:, [2, 5]].mean(0)
    return {"eroll": d["eroll"][idx].mean(0), "epitch": d["epitch"][idx].mean(0),
            "cop": 1000 * np.nanmean(d["cop"][idx], 0) if np.isfinite(d["cop"][idx]).any() else np.full(2, np.nan),
            "cogm": 1000 * d["cogm"][idx].mean(0), "load": d["load"][idx].mean(0), "third": f3,
            "gload": d["gload"][idx].mean(0), "margin": 1000 * d["margin"][idx].max(),
            "roll": np.degrees(d["roll"][idx].mean())}


def level_reference(levels: list[dict]) -> dict:
    """Return {phase: {name: (mean, std, min, max) of (2,) arrays}} over the level phase ends of step >= 1."""
    by_phase: dict[int, list[dict]] = {}
    for d in levels:
        for step, phase, idx in phase_ends(d):
            if step >= 1:
                by_phase.setdefault(phase, []).append(window_values(d, idx))
    ref = {}
    stats = (np.nanmean, np.nanstd, np.nanmin, np.nanmax)
    for phase, rows in by_phase.items():
        ref[phase] = {key: tuple(f(np.array([r[key] for r in rows]), 0) for f in stats) for key in rows[0]}
        ref[phase]["n"] = len(rows)
    return ref


def level_band(levels: list[dict]) -> tuple[np.ndarray, np.ndarray]:
    """Return the level mean and std of the medial roll effort (phase 1..8, setpoint index, foot), step >= 1."""
    n = int(levels[0]["index"].max()) + 1
    acc = [[[] for _ in range(n)] for _ in range(9)]
    for d in levels:
        for i in np.flatnonzero((d["step"] >= 1) & ~d["holding"].astype(bool)):
            acc[int(d["phase"][i])][int(d["index"][i])].append(d["eroll"][i])
    mean, std = np.full((9, n, 2), np.nan), np.full((9, n, 2), np.nan)
    for p in range(1, 9):
        for j in range(n):
            if acc[p][j]:
                a = np.array(acc[p][j])
                mean[p, j], std[p, j] = a.mean(0), a.std(0)
    return mean, std


def fit(levels: list[dict]) -> tuple[float, float, float, float]:
    """Fit medial roll effort = a * load * lateral COP + b over the level single-support ticks (step >= 1).

    Returns a, b (N m), the residual std (N m) and the correlation.
    """
    xs, ys = [], []
    for d in levels:
        for phase, foot in STANCE.items():
            if phase in (1, 5):
                continue
            sel = (d["phase"] == phase) & (d["step"] >= 1)
            xs.append(d["load"][sel, foot] * np.nan_to_num(d["cop"][sel, foot]))
            ys.append(d["eroll"][sel, foot])
    x, y = np.concatenate(xs), np.concatenate(ys)
    a, b = np.polyfit(x, y, 1)
    return float(a), float(b), float(np.std(y - (a * x + b))), float(np.corrcoef(x, y)[0, 1])


def three_points(d: dict, idx: np.ndarray, a: float, b: float) -> dict:
    """Return what the robot's own sensors say about each foot's three points over window idx ((2,) arrays, N / mm).

    The medial roll effort gives the third point's load (its moment about the
    toe-heel line: (effort - b) / (a x medial offset), the level fit's a and b);
    the gauges carry the third point's load by the lever rule, so toe and heel
    are the gauges less their shares of it; the lateral COP is the third point's
    moment over the gauges' sum. NaN where a foot's gauges carry < MIN_LOAD_N.
    """
    back, medial = float(d.get("third_point_back", 0.25)), float(d.get("third_point_medial", 0.07))
    share = 0.5 - back                    # the third point's load share on the toe gauge (lever rule)
    g = d["gauges"][idx].mean(0)
    toe_g, heel_g = g[[0, 2]], g[[1, 3]]
    third = (d["eroll"][idx].mean(0) - b) / (a * medial)
    load = toe_g + heel_g
    out = {"third": third, "toe": toe_g - share * third, "heel": heel_g - (1 - share) * third,
           "cop": 1000 * medial * third / np.where(load > 0, load, np.nan)}
    for v in out.values():
        v[load < MIN_LOAD_N] = np.nan
    return out


def ref_shift(ref: dict) -> str:
    """Return the level range of the unloading foot's gauges at PP1 and PP5, as text."""
    return ", ".join(f"PP{p} {ref[p]['gload'][2][1 - STANCE[p]]:.1f}..{ref[p]['gload'][3][1 - STANCE[p]]:.1f}"
                     for p in WEIGHT_SHIFT if p in ref)


def fmt_pair(v, f="{:6.2f}") -> str:
    return " ".join("   nan" if not np.isfinite(x) else f.format(x) for x in v)


def print_reference(ref: dict) -> None:
    print("level reference at each PP (mean / std over the phase ends of steps >= 1; feet L R)")
    print("PP  n | roll effort N m (med>0) | std       | pitch effort N m | lat COP mm   | COG mm from line "
          "| load N       | third N")
    for phase in sorted(ref):
        r = ref[phase]
        print(f"{phase % 8}  {r['n']:2d} | {fmt_pair(r['eroll'][0])}           | {fmt_pair(r['eroll'][1])} "
              f"| {fmt_pair(r['epitch'][0])}    | {fmt_pair(r['cop'][0], '{:6.1f}')} "
              f"| {fmt_pair(r['cogm'][0], '{:6.1f}')}    | {fmt_pair(r['load'][0], '{:6.1f}')} "
              f"| {fmt_pair(r['third'][0], '{:5.1f}')}")
        print(f"      roll effort range {fmt_pair(r['eroll'][2])} .. {fmt_pair(r['eroll'][3])}; "
              f"lat COP range {fmt_pair(r['cop'][2], '{:5.1f}')} .. {fmt_pair(r['cop'][3], '{:5.1f}')} mm")


def print_case(d: dict, ref: dict, band: tuple[np.ndarray, np.ndarray], fitted: tuple[float, float],
               last: float, from_step: int, brief: bool = False) -> None:
    a, b = fitted
    fell = bool(d["fell"])
    where = ""
    if fell:
        where = f" in step {int(d['step'][-1])} phase {int(d['phase'][-1])}{' (holding)' if d['holding'][-1] else ''}"
    print(f"\n=== {d['path']}: slope {float(d['slope'])} seed {int(d['seed'])}; fell {fell}{where} {d['fall_reason']}")
    if brief:
        from_step = 1 << 30               # no phase-end table
    else:
        print("step ph | roll eff L R (z vs level)      | pitch eff L R | lat COP L R mm | est COP L R mm "
              "| COG L R mm   | load L R    | third L R   | est third L R | toe L R     | est toe L R | margin "
              "| roll")
    for step, phase, idx in phase_ends(d):
        if step < from_step:
            continue
        v, r = window_values(d, idx), ref.get(phase)
        z = (v["eroll"] - r["eroll"][0]) / np.maximum(r["eroll"][1], SIGMA_FLOOR) if r else np.full(2, np.nan)
        e = three_points(d, idx, a, b)
        print(f"{step:3d} {phase}  | {fmt_pair(v['eroll'])} ({fmt_pair(z, '{:+6.1f}')}) "
              f"| {fmt_pair(v['epitch'])} | {fmt_pair(v['cop'], '{:6.1f}')} | {fmt_pair(e['cop'], '{:6.1f}')} "
              f"| {fmt_pair(v['cogm'], '{:6.1f}')} | {fmt_pair(v['load'], '{:5.1f}')} "
              f"| {fmt_pair(v['third'], '{:5.1f}')} | {fmt_pair(e['third'], '{:6.1f}')} "
              f"| {fmt_pair(d['forces'][idx][:, [0, 3]].mean(0), '{:5.1f}')} | {fmt_pair(e['toe'], '{:5.1f}')} "
              f"| {v['margin']:6.1f} | {v['roll']:+5.2f}")
    zs, cops = [], []
    for step, phase, idx in phase_ends(d):
        v, r = window_values(d, idx), ref[phase]
        for foot in (0, 1):
            if v["gload"][foot] >= MIN_LOAD_N:
                z = (v["eroll"][foot] - r["eroll"][0][foot]) / max(r["eroll"][1][foot], SIGMA_FLOOR)
                outside = not r["eroll"][2][foot] <= v["eroll"][foot] <= r["eroll"][3][foot]
                zs.append((abs(z), z, step, phase % 8, foot, v["eroll"][foot], outside,
                           v["eroll"][foot] - r["eroll"][0][foot]))
        if phase in (2, 3, 6, 7):
            foot = STANCE[phase]
            e = three_points(d, idx, a, b)
            f = d["forces"][idx].mean(0)
            cops.append((e["cop"][foot], v["cop"][foot], step, phase, min(e["toe"][foot], e["heel"][foot]),
                         min(f[3 * foot], f[3 * foot + 1])))
    zs.sort(reverse=True)
    print(f"PP windows with a loaded foot: {len(zs)}; |z| > 4: {sum(z[0] > 4 for z in zs)}; outside the level "
          f"range: {sum(z[6] for z in zs)}; largest: " + "; ".join(
              f"s{z[2]} PP{z[3]} {'LR'[z[4]]} {z[5]:+.2f} N m (z {z[1]:+.1f}, {z[7]:+.2f} off)" for z in zs[:3]))
    c = np.array(cops)
    if len(c):
        err = c[:, 0] - c[:, 1]
        i, j = np.nanargmin(c[:, 0]), np.nanargmax(c[:, 0])
        print(f"single-support PP windows {len(c)}: lateral COP from effort and gauges {c[i, 0]:.1f} .. {c[j, 0]:.1f} "
              f"mm (true {c[i, 1]:.1f} .. {c[j, 1]:.1f}); estimate - truth {np.nanmean(err):+.1f} +- "
              f"{np.nanstd(err):.1f} mm")
        k = int(np.nanargmin(c[:, 4]))
        print(f"  the least loaded end (toe or heel) from effort and gauges: {c[k, 4]:.1f} N (true {c[k, 5]:.1f} N, "
              f"s{int(c[k, 2])} PP{int(c[k, 3])}); the truth's least: {np.nanmin(c[:, 5]):.1f} N")
    shift = []
    for step, phase, idx in phase_ends(d):
        if phase in WEIGHT_SHIFT:
            shift.append(f"s{step} PP{phase} {'RL'[STANCE[phase]]} {d['gload'][idx, 1 - STANCE[phase]].mean():.1f}")
    print(f"gauges of the foot the weight leaves at PP1 / PP5 (N; level {ref_shift(ref)}): " + ", ".join(shift))
    if fell:
        last_pp = [(step, phase, idx) for step, phase, idx in phase_ends(d) if phase in WEIGHT_SHIFT][-1]
        print(f"  the last of these ended {d['t'][-1] - d['t'][last_pp[2][-1]]:.2f} s before the fall")
    out, sm = out_of_band(d, band)
    loaded = (d["gload"] >= MIN_LOAD_N) & (d["phase"] >= 1)[:, None]
    print("loaded ticks out of the level band: " + ", ".join(
        f"{'LR'[f]} {100 * out[:, f].sum() / max(1, loaded[:, f].sum()):.1f} % of {loaded[:, f].sum()}, longest run "
        f"{longest_run(out[:, f])} ticks ({0.028 * longest_run(out[:, f]):.1f} s)" for f in (0, 1))
        + f"; level ground's longest run {band_runs_max(band)} ticks")
    if not fell:
        return
    mean, std = band
    t, tf = d["t"], d["t"][-1]
    if not brief:
        print(f"last {last} s before the fall (t = {tf:.2f} s), every 10th tick: each foot's medial roll effort "
              f"(mean of {WINDOW} ticks) against the level band (mean +- {K_SIGMA} std at the same phase and "
              "setpoint)")
    for i in np.flatnonzero(t >= tf - last)[::10] if not brief else []:
        p, j = int(d["phase"][i]), int(d["index"][i])
        cells = []
        for foot in (0, 1):
            cells.append(f"{'LR'[foot]} {sm[i, foot]:+6.2f} ({mean[p, j, foot]:+5.2f}+-"
                         f"{K_SIGMA * max(std[p, j, foot], SIGMA_FLOOR):4.2f}){'*' if out[i, foot] else ' '} "
                         f"COP {1000 * d['cop'][i, foot]:5.1f} COG {1000 * d['cogm'][i, foot]:6.1f} "
                         f"third {d['forces'][i, 3 * foot + 2]:5.1f}")
        print(f"  -{tf - t[i]:5.2f} s s{int(d['step'][i])} ph{p} i{j:3d}{'H' if d['holding'][i] else ' '} "
              f"{' | '.join(cells)} | margin {1000 * d['margin'][i]:6.1f} roll {np.degrees(d['roll'][i]):+5.2f}")
    for foot in (0, 1):
        o = out[:, foot]
        runs = run_starts(o, band_runs_max(band))
        recent = np.flatnonzero(o & (t >= tf - last))
        print(f"foot {'LR'[foot]}: {len(recent)} ticks out of the band in the last {last} s"
              + (f", the first {tf - t[recent[0]]:.2f} s before the fall" if len(recent) else ""))
        if o[-2]:
            i = len(o) - 2
            while i > 0 and o[i - 1]:
                i -= 1
            print(f"foot {'LR'[foot]}: out of the level band without a break for the last {tf - t[i]:.2f} s "
                  f"({len(o) - 1 - i} ticks, from s{int(d['step'][i])} ph{int(d['phase'][i])} i{int(d['index'][i])})")
        if runs:
            i = runs[0]
            print(f"foot {'LR'[foot]}: first out-of-band run longer than any on level ground: from "
                  f"{tf - t[i]:.2f} s before the fall (s{int(d['step'][i])} ph{int(d['phase'][i])} "
                  f"i{int(d['index'][i])}), {len(runs)} such runs")
    mg = np.flatnonzero(d["margin"] < 0.002)
    if len(mg):
        # the last stretch of margin < 2 mm that lasts to the fall (the margin chatters: see docs/climb.md)
        i = len(d["margin"]) - 1
        while i > 0 and d["margin"][i - 1] < 0.002:
            i -= 1
        print(f"true support margin < 2 mm without a break for the last {tf - t[i]:.2f} s")


LEVEL_RUN_MAX = {}


def smoothed(d: dict) -> np.ndarray:
    """Return each foot's medial roll effort, the trailing mean of WINDOW ticks, (n, 2)."""
    c = np.cumsum(np.vstack([np.zeros((1, 2)), d["eroll"]]), 0)
    n = len(d["eroll"])
    lo = np.maximum(np.arange(n) + 1 - WINDOW, 0)
    return (c[np.arange(n) + 1] - c[lo]) / (np.arange(n) + 1 - lo)[:, None]


def out_of_band(d: dict, band: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Return (out, smoothed): per tick and foot, is the smoothed medial roll effort outside the level band."""
    mean, std = band
    sm = smoothed(d)
    p, j = d["phase"].astype(int), np.minimum(d["index"].astype(int), mean.shape[1] - 1)
    ok = p >= 1
    m, s = mean[np.maximum(p, 0), j], np.maximum(std[np.maximum(p, 0), j], SIGMA_FLOOR)
    out = (np.abs(sm - m) > K_SIGMA * s) & ok[:, None] & np.isfinite(m) & (d["gload"] >= MIN_LOAD_N)
    return out, sm


def longest_run(o: np.ndarray) -> int:
    best = cur = 0
    for x in o:
        cur = cur + 1 if x else 0
        best = max(best, cur)
    return best


def run_starts(o: np.ndarray, longer_than: int) -> list[int]:
    """Return the first tick of every run of True longer than longer_than ticks."""
    starts, cur = [], 0
    for i, x in enumerate(o):
        cur = cur + 1 if x else 0
        if cur == longer_than + 1:
            starts.append(i - longer_than)
    return starts


def band_runs_max(band) -> int:
    return LEVEL_RUN_MAX.get(id(band), 0)


def false_alarms(levels: list[dict]) -> int:
    """Leave one level run out: its ticks against the band of the others; print the share out and the longest run.

    Returns the longest out-of-band run (ticks) seen on level ground (both feet, steps >= 1).
    """
    worst = 0
    for i, d in enumerate(levels):
        others = [x for k, x in enumerate(levels) if k != i]
        out, _ = out_of_band(d, level_band(others))
        out &= (d["step"] >= 1)[:, None]
        runs = [longest_run(out[:, f]) for f in (0, 1)]
        worst = max(worst, *runs)
        n = int((d["step"] >= 1).sum())
        print(f"  level {d['path']} against the band of the other level runs: {100 * out[:, 0].sum() / n:.2f} % (L), "
              f"{100 * out[:, 1].sum() / n:.2f} % (R) of {n} ticks out; longest run L {runs[0]}, R {runs[1]} ticks")
    return worst


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--level", nargs="+", required=True, help="climb_trace.py --record files on level ground")
    ap.add_argument("--case", nargs="*", default=[], help="climb_trace.py --record files to judge")
    ap.add_argument("--last", type=float, default=10.0, help="s before a fall to print")
    ap.add_argument("--from-step", type=int, default=0, help="phase ends of the cases from this step on")
    ap.add_argument("--brief", action="store_true", help="the cases' summaries only (no tables, no time series)")
    a = ap.parse_args(argv)
    warnings.simplefilter("ignore", RuntimeWarning)   # nan means of feet in the air
    levels = [load(p) for p in a.level]
    ref = level_reference(levels)
    print_reference(ref)
    fa, fb, res, corr = fit(levels)
    print(f"\nlevel single support (phases 2-3, 6-7): medial roll effort = {fa:.3f} x load x lateral COP "
          f"+ {fb:.3f} N m; residual std {res:.3f} N m, correlation {corr:.3f}")
    band = level_band(levels)
    print(f"\nfalse alarms of the band (mean +- {K_SIGMA} std of the {WINDOW}-tick mean, floor {SIGMA_FLOOR} N m):")
    LEVEL_RUN_MAX[id(band)] = false_alarms(levels) if len(levels) > 1 else 0
    for p in a.case:
        print_case(load(p), ref, band, (fa, fb), a.last, a.from_step, a.brief)
    return 0


if __name__ == "__main__":
    sys.exit(main())
