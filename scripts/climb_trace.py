#!/usr/bin/env python3
"""Trace a climb tick by tick: contact forces, clearances, margin, roll, at every phase end and before a fall.

    python scripts/climb_trace.py --slope -5 --seed 2                 # default course start 0.7 m
    python scripts/climb_trace.py --slope 10 --seed 3 --every 25 --last 6

The climb runs through the batch runner (the same episode as
`run_stack.py climb --backend batch`); an observer reads the simulator's
ground truth. Printed at every phase end, and every --every ticks in the last
--last seconds before a fall: time, step, phase/setpoint, holding, gauges
(N, lt lh rt rh), true contact forces (N, toe heel third of each foot),
each contact's height above the ground (mm), the ground-truth support
margin (mm), torso roll and pitch (deg), and the feet's along-ground place
of toe and heel (m). This is the tool behind docs/climb.md "The transition".

--effort adds the ankle actuators' efforts (N m, `Observation.effort`, what the
amplifier current gives: pitch and roll of each foot) and, from the true
contact forces and places, each foot's lateral centre of pressure and the
COG's place, both as the distance from that foot's toe-heel line (mm, medial
> 0: towards the third point). --record FILE.npz keeps these and the rest of
the line for every tick (scripts/effort_study.py reads it; docs/climb.md
"The ankle-roll effort as a lateral sensor").
"""
from __future__ import annotations

import argparse
import collections
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

from sd2_bringup.batch import run_planned_episode
from sd2_bringup.scenarios import course_blend_error, episodes, scenario_args
from sd2_common.robot import JOINT_NAMES

ANKLES = [JOINT_NAMES.index(n) for n in ("left_ankle_pitch", "left_ankle_roll",
                                         "right_ankle_pitch", "right_ankle_roll")]
"""Effort indices, in the order printed: L pitch, L roll, R pitch, R roll."""


def medial_distance(along: np.ndarray, foot: int, p: np.ndarray) -> float:
    """Return the distance (m) of ground point p (along, y) from a foot's toe-heel line, > 0 towards its third point.

    along: `Simulator.contact_along()` (6, 2); foot 0 left, 1 right.
    """
    toe, heel, third = along[3 * foot], along[3 * foot + 1], along[3 * foot + 2]
    u = (toe - heel) / np.linalg.norm(toe - heel)
    n = np.array([-u[1], u[0]])
    if np.dot(third - heel, n) < 0:
        n = -n
    return float(np.dot(p - heel, n))


def lateral(along: np.ndarray, forces: np.ndarray, cog: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return each foot's lateral centre of pressure and the COG's place, both as medial_distance (m), (2,) each.

    The centre of pressure is the normal-force-weighted mean of the foot's
    three contacts (NaN below 1 N on the foot).
    """
    cop, cogm = np.full(2, np.nan), np.zeros(2)
    for foot in (0, 1):
        f = forces[3 * foot:3 * foot + 3]
        if f.sum() >= 1.0:
            d = [medial_distance(along, foot, along[3 * foot + i]) for i in range(3)]
            cop[foot] = float(np.dot(f, d) / f.sum())
        cogm[foot] = medial_distance(along, foot, cog)
    return cop, cogm


def effort_text(obs, cop: np.ndarray, cogm: np.ndarray) -> str:
    """Return the --effort part of a line: ankle efforts (N m), lateral COP and COG (mm, medial > 0)."""
    e = obs.effort[ANKLES]
    c = ["  nan" if math.isnan(x) else f"{1000 * x:5.1f}" for x in cop]
    return (f" eff L[p{e[0]:+6.2f} r{e[1]:+6.2f}] R[p{e[2]:+6.2f} r{e[3]:+6.2f}]"
            f" cop L{c[0]} R{c[1]} cogm L{1000 * cogm[0]:6.1f} R{1000 * cogm[1]:6.1f}")


def line(k: int, sim, obs, gs, effort: bool = False) -> str:
    gt = sim.ground_truth()
    along, clear = sim.contact_along(), sim.contact_clearance()
    where = "" if gs is None else (f"s{gs.step_count} ph{gs.phase} i{gs.setpoint_index:3d}"
                                   f"{' H' if gs.holding else '  '}")
    f = gt.contact_forces
    mm = [f'{1000 * c:4.1f}' for c in clear]
    extra = effort_text(obs, *lateral(along, f, np.array([gt.cog_x_slope, gt.cog_y]))) if effort else ""
    return (f"k{k:6d} t{obs.t:8.2f} {where:16s} g[{' '.join(f'{x:5.1f}' for x in obs.gauges)}] "
            f"F L[{f[0]:5.1f} {f[1]:5.1f} {f[2]:5.1f}] R[{f[3]:5.1f} {f[4]:5.1f} {f[5]:5.1f}] "
            f"h L[{' '.join(mm[:3])}] R[{' '.join(mm[3:])}] "
            f"m {1000 * gt.support_margin:6.1f} roll {math.degrees(gt.torso_roll):6.2f} "
            f"pitch {math.degrees(gt.torso_pitch):6.2f} yaw {math.degrees(gt.torso_yaw):6.2f} "
            f"cog({gt.cog_x_slope:.3f},{gt.cog_y:+.3f}) "
            f"Lx[{along[0, 0]:.3f} {along[1, 0]:.3f}] Rx[{along[3, 0]:.3f} {along[4, 0]:.3f}]{extra}")


class Recorder:
    """Every tick's numbers of a line with --effort, kept for --record (arrays in an .npz)."""

    KEYS = ("k", "t", "step", "phase", "index", "holding", "effort", "gauges", "forces", "clearance",
            "cop", "cogm", "margin", "roll", "pitch")

    def __init__(self) -> None:
        self.rows: dict[str, list] = {key: [] for key in self.KEYS}
        self.foot: dict[str, float] = {}    # the foot's layout, for the three-point estimate of effort_study.py

    def add(self, k: int, sim, obs, gs) -> None:
        self.foot = {name: float(getattr(sim.params, name)) for name in ("third_point_back", "third_point_medial")}
        gt = sim.ground_truth()
        along = sim.contact_along()
        cop, cogm = lateral(along, gt.contact_forces, np.array([gt.cog_x_slope, gt.cog_y]))
        g = (-1, -1, -1, False) if gs is None else (gs.step_count, gs.phase, gs.setpoint_index, gs.holding)
        for key, v in zip(self.KEYS, (k, obs.t, *g, obs.effort.copy(), obs.gauges.copy(),
                                      gt.contact_forces, sim.contact_clearance(), cop, cogm,
                                      gt.support_margin, gt.torso_roll, gt.torso_pitch)):
            self.rows[key].append(v)

    def save(self, path: str, **meta) -> None:
        np.savez_compressed(path, **{key: np.asarray(v) for key, v in self.rows.items()}, **self.foot, **meta)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--slope", type=float, required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--steps", type=int, default=8)
    ap.add_argument("--course-start", type=float, default=None)
    ap.add_argument("--course-blend", type=float, default=None, help="a staged course, as run_stack.py")
    ap.add_argument("--params", action="append", default=None, metavar="FILE",
                    help="parameter file with overrides, as run_stack.py (repeatable, later files win)")
    ap.add_argument("--every", type=int, default=10, help="ticks between lines before a fall")
    ap.add_argument("--last", type=float, default=4.0, help="s of lines kept before a fall")
    ap.add_argument("--from-step", type=int, default=0, help="print phase ends from this step on")
    ap.add_argument("--effort", action="store_true",
                    help="also print ankle efforts (N m) and each foot's lateral COP and COG (mm, medial > 0)")
    ap.add_argument("--record", default=None, metavar="FILE.npz", help="keep every tick's numbers in FILE.npz")
    a = ap.parse_args(argv)
    if course_blend_error("climb", a.course_blend):
        ap.error(course_blend_error("climb", a.course_blend))
    out = Path(tempfile.mkdtemp(prefix="sd2-trace-"))
    args = scenario_args("climb", slope=a.slope, seed=a.seed, steps=a.steps,
                         course_start=a.course_start, course_blend=a.course_blend, params=a.params)
    (ep,) = list(episodes(args, out))
    recent: collections.deque = collections.deque(maxlen=max(1, int(a.last / 0.028 / a.every)))
    state = {"gs": None}
    rec = Recorder() if a.record else None

    def observer(k, sim, obs, gs):
        if gs is not None and gs.step_count >= a.from_step and gs.setpoint_index == gs.setpoints_per_phase - 1:
            if state["gs"] is None or state["gs"].setpoint_index != gs.setpoint_index or state["gs"].phase != gs.phase:
                print(line(k, sim, obs, gs, a.effort))
        if k % a.every == 0:
            recent.append(line(k, sim, obs, gs, a.effort))
        if rec is not None:
            rec.add(k, sim, obs, gs)
        if obs.fell:
            print(f"--- fell: {obs.fall_reason}; the last {a.last} s:")
            print("\n".join(recent))
        state["gs"] = gs

    r = run_planned_episode(ep, observer=observer)
    s = r.summary
    if rec is not None:
        rec.save(a.record, slope=a.slope, seed=a.seed, fell=s["fell"], fall_reason=s["fall_reason"] or "")
    print(f"fell {s['fell']} ({s['fall_reason']}), steps {s['steps_completed']}, rounds "
          f"{[(x['pp'], x['training_steps'], x['converged']) for x in s.get('rounds', [])]}")
    su = getattr(r.driver, "sensor_unit", None)
    if su is not None:
        print("landings", su.landings)
        print("reflexes", su.reflexes)
        print("stops", su.stops)
        print("seats", [(s["step"], s["phase"], s["foot"], s["index"], round(s["third_n"], 1), round(s["turn_deg"], 2))
                        for s in su.seats])
    ratio = s.get("support_margin_ratio_by_pp")
    print("margin ratio", None if ratio is None else np.round(ratio, 2).tolist())
    return 0


if __name__ == "__main__":
    sys.exit(main())
