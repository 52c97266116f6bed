#!/usr/bin/env python3
"""Where df's noise at a held posture comes from, and how a sub-count dq acts.

    python scripts/measure_noise.py            # ~2 min; rewrites its section of docs/servo.md
    python scripts/measure_noise.py --no-write

Part 1 (noise budget): the robot is placed in a posture and the PI holds it
(gait memory holding that posture from the first setpoint, as in static
learning); df = sum(heel) - sum(toe) (eq. 4) is read for 300 setpoints after
136 setpoints of settling, seeds 1-2. Each sensor imperfection is switched off
in turn (RobotParams fields), with the plain PI (deadband 0) and with the
project's default in-position deadband. Reported: sigma of df per setpoint
(median over the seeds).

Part 2 (sub-count dq): PP2 held on 3 deg, then the stance (left) ankle pitch
setpoint steps by +dq or by -dq (dq = 0.015 deg) every 4 setpoints (the static learning
schedule) for 200 steps. Reported from the true joint angle (simulator
ground truth): how often and by how much the joint moves, and what the
adaptive unit's reinforcement z (change of the 2-setpoint mean df between
training steps) looks like on steps where the joint moved and where it did not.

Also reported: sigma of z at the held posture (consecutive 2-setpoint means,
4 setpoints apart: the driver's default schedule).

Deterministic: seeded sensor noise, fixed schedule.
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
from pathlib import Path

import numpy as np

from sd2_common.fileio import replace_section
from sd2_control.config import load_gait, pi_from_params
from sd2_control.cog import force_difference
from sd2_sim import RobotParams, Simulator, Terrain

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "servo.md"
BEGIN, END = "<!-- measure_noise:begin -->", "<!-- measure_noise:end -->"
SETTLE, N = 136, 300
SEEDS = (1, 2)
DQ = math.radians(0.015)
COUNT = RobotParams().pot_resolution

SOURCES = (   # name, RobotParams overrides
    ("all on (default robot)", {}),
    ("gauge noise off", {"gauge_noise_std": 0.0}),
    ("pot noise off (quantisation only)", {"pot_noise_std": 0.0}),
    ("pot quantisation off (noise only)", {"pot_bits": 0}),
    ("pots ideal (gauges only)", {"pot_noise_std": 0.0, "pot_bits": 0}),
    ("all sensors ideal (body only)", {"pot_noise_std": 0.0, "pot_bits": 0, "gauge_noise_std": 0.0,
                                       "gauge_resolution": 0.0}),
)
PIS = (("plain PI", {"deadband": [0.0]}), ("deadband", {}))


def postures():
    g = load_gait("")
    return (("PP2 on +3 deg", g.pps[2], 3.0), ("PP2 on level", g.pps[2], 0.0), ("home on level", np.zeros(8), 0.0))


def hold(q0, slope, robot: dict, pi: dict, seed: int, ticks: int, ramp_joint: int = -1, sign: float = 1.0):
    """Hold q0 (setpoint q0 from the first tick).

    ramp_joint >= 0: after SETTLE ticks that joint's setpoint steps by DQ
    every 4 ticks. Returns per tick (df, true angle of ramp_joint or nan,
    setpoint of ramp_joint), fell.
    """
    sim = Simulator(RobotParams(**robot) if robot else RobotParams(), seed=seed)
    obs = sim.reset(Terrain.slope(slope) if slope else Terrain.level(), q0, seed=seed)
    _, ctrl, _ = pi_from_params(pi)
    dt = sim.control_period
    sp = np.array(q0, float)
    df, qj, spj = [], [], []
    for k in range(ticks):
        if ramp_joint >= 0 and k >= SETTLE and (k - SETTLE) % 4 == 0:
            sp[ramp_joint] += sign * DQ
        obs = sim.step(ctrl.compute(sp, obs.q, dt))
        df.append(force_difference(obs.gauges))
        qj.append(sim.joint_positions()[ramp_joint] if ramp_joint >= 0 else math.nan)
        spj.append(sp[ramp_joint] if ramp_joint >= 0 else math.nan)
        if obs.fell:
            break
    return np.array(df), np.array(qj), np.array(spj), obs.fell


def z_sigma(df: np.ndarray) -> float:
    """Return the sigma of z at a held posture with the driver's default schedule.

    z is the change between consecutive training steps (every 4 setpoints)
    of the mean df of the last 2 setpoints. Slow drift hardly enters it,
    white noise does.
    """
    w = np.array([df[k + 2:k + 4].mean() for k in range(0, len(df) - 3, 4)])
    return float(np.std(np.diff(w)))


def budget():
    rows = []
    for pname, q0, slope in postures():
        for sname, robot in SOURCES:
            cells, zcells = [], []
            for _, pi in PIS:
                sig, zsig = [], []
                for seed in SEEDS:
                    df, _, _, fell = hold(q0, slope, robot, pi, seed, SETTLE + N)
                    sig.append(math.nan if fell else float(np.std(df[SETTLE:])))
                    zsig.append(math.nan if fell else z_sigma(df[SETTLE:]))
                cells.append(statistics.median(sig))
                zcells.append(statistics.median(zsig))
            rows.append((pname, sname, *cells, *zcells))
            print(f"  {pname:14s} {sname:36s} plain {cells[0]:5.2f} N   deadband {cells[1]:5.2f} N   "
                  f"z: {zcells[0]:5.2f} / {zcells[1]:5.2f} N", flush=True)
    return rows


def sub_count():
    """Ramp the stance ankle by +-dq per training step, plain PI vs deadband, seed 1."""
    g = load_gait("")
    out = {}
    for (pname, pi), sign in ((p, sg) for p in PIS for sg in (1.0, -1.0)):
        name = f"{pname}, {'+' if sign > 0 else '-'}dq"
        n_steps = 200
        df, q, sp, fell = hold(g.pps[2], 3.0, {}, pi, 1, SETTLE + 4 * n_steps, ramp_joint=2, sign=sign)
        q, sp, df = q[SETTLE:], sp[SETTLE:], df[SETTLE:]
        # per training step k: the true angle at its end and the 2-setpoint mean df (the driver's window)
        qk = q[3::4]
        dfk = np.array([df[4 * k + 2:4 * k + 4].mean() for k in range(n_steps)])
        dqk = np.diff(qk)
        moved = np.abs(dqk) > 0.5 * COUNT
        z = np.diff(dfk)                  # z = df_old' - df_new' = df_new - df_old, with df' = df_bal - df
        lag = (sp[3::4] - qk) / COUNT
        slope_df = float(np.polyfit(qk - qk[0], dfk, 1)[0]) * DQ   # N per +dq of true joint motion
        out[name] = {
            "fell": fell,
            "true_move_deg": math.degrees(qk[-1] - qk[0]), "setpoint_move_deg": math.degrees(sp[-1] - sp[0]),
            "n_moves": int(moved.sum()),
            "move_size_counts": float(np.median(np.abs(dqk[moved])) / COUNT) if moved.any() else 0.0,
            "steps_between_moves": float(np.median(np.diff(np.flatnonzero(moved)))) if moved.sum() > 1 else math.nan,
            "per_step_true_sigma_counts": float(np.std(dqk) / COUNT),
            "lag_counts": (float(np.min(lag[20:])), float(np.max(lag[20:]))),
            "df_per_dq": slope_df,
            "z_moved": (float(np.mean(z[moved])), float(np.std(z[moved]))) if moved.any() else (math.nan, math.nan),
            "z_still": (float(np.mean(z[~moved])),
                        float(np.std(z[~moved]))) if (~moved).any() else (math.nan, math.nan),
            "z_all": (float(np.mean(z)), float(np.std(z))),
        }
        print(f"  {name}: {out[name]}", flush=True)
    return out


def section(rows, sub) -> str:
    lines = [BEGIN, "",
             f"Written by `scripts/measure_noise.py` (seeds {', '.join(map(str, SEEDS))}, {N} setpoints after "
             f"{SETTLE} of settling; median over the seeds of sigma(df) per setpoint, N).", "",
             "sigma(z): z of a held posture under the default schedule (change of the 2-setpoint mean df "
             "between training steps 4 setpoints apart), what the adaptive unit sees when nothing changes.", "",
             "| posture | sensors | sigma df, plain PI | sigma df, deadband (default) | sigma z, plain PI | "
             "sigma z, deadband |", "|---|---|---|---|---|---|"]
    lines += [f"| {p} | {s} | {a:.2f} | {b:.2f} | {c:.2f} | {d:.2f} |" for p, s, a, b, c, d in rows]
    lines += ["", f"Sub-count dq: PP2 held on +3 deg, stance ankle pitch setpoint +- {math.degrees(DQ):.3f} deg "
              f"(= {DQ / COUNT:.2f} count) every 4 setpoints, 200 steps, seed 1; true angle from the simulator; "
              "z = change of the 2-setpoint mean df between training steps (the driver's window).", "",
              "| PI, ramp | joint moved (deg, setpoint moved) "
              "| steps with a move > 0.5 count | move size (counts) | steps between moves | "
              "setpoint - joint (counts) | df per +dq of joint motion (N) | z on steps with a move, mean +- sd (N) | "
              "z on other steps (N) | z all steps (N) |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for name, d in sub.items():
        lines.append(
            f"| {name} | {d['true_move_deg']:.3f} ({d['setpoint_move_deg']:.3f}) | {d['n_moves']}/199 | "
            f"{d['move_size_counts']:.2f} | {d['steps_between_moves']:.1f} | {d['lag_counts'][0]:+.2f} .. "
            f"{d['lag_counts'][1]:+.2f} | {d['df_per_dq']:+.3f} | "
            f"{d['z_moved'][0]:+.2f} +- {d['z_moved'][1]:.2f} | "
            f"{d['z_still'][0]:+.2f} +- {d['z_still'][1]:.2f} | {d['z_all'][0]:+.3f} +- {d['z_all'][1]:.2f} |"
            + (" fell" if d["fell"] else ""))
    lines += ["", END]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args(argv)
    print("noise budget ...", flush=True)
    rows = budget()
    print("sub-count dq ...", flush=True)
    sub = sub_count()
    text = section(rows, sub)
    if not a.no_write:
        replace_section(DOC, BEGIN, END, text, default="# The servo loop\n")
        print(f"wrote {DOC}")
    else:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
