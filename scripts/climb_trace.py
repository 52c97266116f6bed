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
"""
from __future__ import annotations

import argparse
import collections
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

from sd2_bringup.batch import run_episode
from sd2_bringup.scenarios import episodes, scenario_args


def line(k: int, sim, obs, gs) -> str:
    gt = sim.ground_truth()
    along, clear = sim.contact_along(), sim.contact_clearance()
    where = "" if gs is None else (f"s{gs.step_count} ph{gs.phase} i{gs.setpoint_index:3d}"
                                   f"{' H' if gs.holding else '  '}")
    f = gt.contact_forces
    mm = [f'{1000 * c:4.1f}' for c in clear]
    return (f"k{k:6d} t{obs.t:8.2f} {where:16s} g[{' '.join(f'{x:5.1f}' for x in obs.gauges)}] "
            f"F L[{f[0]:5.1f} {f[1]:5.1f} {f[2]:5.1f}] R[{f[3]:5.1f} {f[4]:5.1f} {f[5]:5.1f}] "
            f"h L[{' '.join(mm[:3])}] R[{' '.join(mm[3:])}] "
            f"m {1000 * gt.support_margin:6.1f} roll {math.degrees(gt.torso_roll):6.2f} "
            f"pitch {math.degrees(gt.torso_pitch):6.2f} cog({gt.cog_x_slope:.3f},{gt.cog_y:+.3f}) "
            f"Lx[{along[0, 0]:.3f} {along[1, 0]:.3f}] Rx[{along[3, 0]:.3f} {along[4, 0]:.3f}]")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--slope", type=float, required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--steps", type=int, default=8)
    ap.add_argument("--course-start", type=float, default=None)
    ap.add_argument("--params", default=None, help="parameter file with overrides, as run_stack.py")
    ap.add_argument("--every", type=int, default=10, help="ticks between lines before a fall")
    ap.add_argument("--last", type=float, default=4.0, help="s of lines kept before a fall")
    ap.add_argument("--from-step", type=int, default=0, help="print phase ends from this step on")
    a = ap.parse_args(argv)
    out = Path(tempfile.mkdtemp(prefix="sd2-trace-"))
    args = scenario_args("climb", slope=a.slope, seed=a.seed, steps=a.steps,
                         course_start=a.course_start, params=a.params)
    (ep,) = list(episodes(args, out))
    recent: collections.deque = collections.deque(maxlen=max(1, int(a.last / 0.028 / a.every)))
    state = {"gs": None}

    def observer(k, sim, obs, gs):
        if gs is not None and gs.step_count >= a.from_step and gs.setpoint_index == gs.setpoints_per_phase - 1:
            if state["gs"] is None or state["gs"].setpoint_index != gs.setpoint_index or state["gs"].phase != gs.phase:
                print(line(k, sim, obs, gs))
        if k % a.every == 0:
            recent.append(line(k, sim, obs, gs))
        if obs.fell:
            print(f"--- fell: {obs.fall_reason}; the last {a.last} s:")
            print("\n".join(recent))
        state["gs"] = gs

    r = run_episode(ep.params, max_ticks=int(ep.max_sim_time / 0.028) + 2, stop_steps=ep.stop_steps,
                    observer=observer)
    s = r.summary
    print(f"fell {s['fell']} ({s['fall_reason']}), steps {s['steps_completed']}, rounds "
          f"{[(x['pp'], x['training_steps'], x['converged']) for x in s.get('rounds', [])]}")
    su = getattr(r.driver, "sensor_unit", None)
    if su is not None:
        print("landings", su.landings)
        print("reflexes", su.reflexes)
        print("stops", su.stops)
    ratio = s.get("support_margin_ratio_by_pp")
    print("margin ratio", None if ratio is None else np.round(ratio, 2).tolist())
    return 0


if __name__ == "__main__":
    sys.exit(main())
