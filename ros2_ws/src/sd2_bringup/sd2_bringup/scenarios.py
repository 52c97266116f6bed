"""The scenarios of scripts/run_stack.py as episodes: which parameters each start of the robot's nodes gets.

The stack launcher runs them as processes, the batch runner
(reproduce_paper.py) in one loop. No ROS here.
"""
from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Optional

from sd2_learning.config import reads_tilt

from .stack_params import load_stack_params

SCENARIOS = ("level-walk", "slope-walk", "static", "pseudo-dynamic", "course", "climb")


@dataclass
class Episode:
    """One start-to-stop of the robot's nodes (the recorder keeps running)."""

    params: dict
    stop_steps: Optional[int] = None     # complete steps
    stop_on_au_done: bool = False
    max_sim_time: float = 3600.0
    label: str = ""
    round_number: int = 0
    learning: bool = False
    pp: int = -1

    def __post_init__(self) -> None:
        # The gait memory ends a walk of stop_steps itself, on the tick that completes the last
        # step: in lockstep the graph then stops on the batch runner's tick, not some ticks later
        # when the launcher's stop reaches the nodes (22 seen under load). In the parameter file
        # of both backends.
        if self.stop_steps:
            self.params.setdefault("gait_memory", {})["stop_after_steps"] = int(self.stop_steps)


def scenario_args(scenario: str, **kw) -> argparse.Namespace:
    """Return the options of run_stack.py with their defaults, for callers in Python."""
    d = dict(steps=None, slope=None, pp=2, rounds=1, neurons_in=None, neurons_out=None,
             course_start=None, course_blend=None, seed=0, mode="lockstep", rtf=1.0, params=None)
    d.update(kw)
    return argparse.Namespace(scenario=scenario, **d)


# Pseudo-dynamic learning (paper section 4.2; docs/adaptive_unit.md "Pseudo-dynamic
# learning"). While walking the PI never reaches its in-position deadband: df
# carries ~5 N of noise per setpoint and z between training steps 4 setpoints
# apart ~6 N against ~0.2 N per dq, and z also carries the change of the slope
# walk's df along the phase that the level trace does not remove. So one training
# step per PP per round on the mean df of the first half of the phase (the paper's
# window) against the level walk's mean over the same setpoints, rewarded by the
# same PP's window one round later (memory_per_pp), of dq = 1 deg (the paper's
# window allows 125 setpoints x 0.02 deg = 2.5 deg per round); the hip pair only,
# held over the whole window next round (gait memory pd_store: hold_blend).
PSEUDO_DYNAMIC = {"mode": "pseudo_dynamic", "dq_deg": 1.0, "pd_reward": "round", "memory_per_pp": True,
                  "pd_ankles": False, "df_bal_source": "trace"}
PSEUDO_DYNAMIC_GAIT = {"pd_store": "hold_blend"}

STEP_TIME = 8 * 250 * 0.028   # s of sim time per step at the default gait

COURSE_START = 0.3            # course: m of level ground before the slope (the first step lands on it)
# climb: m of level ground before the slope. The robot starts with its right
# heel at x = 0 and its left toe at 1.5 L = 0.285 m and a step moves each foot
# by L = 0.19 m: with 0.7 m the feet touch the slope first in step 3 (index 2),
# so steps 0-1 walk on level ground with no training (docs/climb.md).
CLIMB_COURSE_START = 0.7
CLIMB_STEPS = 8
# Time a climb may spend in training, on top of its steps: 8 rounds of the
# sensor unit's largest round (su_max_training_steps x train_every setpoints).
CLIMB_TRAINING_BUDGET = 8 * 3000 * 4 * 0.028


def base_overrides(a: argparse.Namespace) -> dict:
    lock = a.mode == "lockstep"
    return {
        "sim_node": {"seed": a.seed, "lockstep": lock, "real_time_factor": a.rtf},
        "pi_controller": {"lockstep": lock},
        "gait_memory": {"lockstep": lock, "wait_for_corrections": False},
        "adaptive_unit": {"lockstep": lock, "seed": a.seed, "mode": "off"},
    }


def course_blend_error(scenario: str, blend: float | None) -> str:
    """Return why a --course-blend does not fit the scenario ('' if it does; None: not given)."""
    if blend is None:
        return ""
    if scenario not in ("course", "climb"):
        return f"--course-blend needs a course (scenario course or climb), not {scenario}"
    if not 0.0 < blend <= 10.0:
        return f"--course-blend must be within (0, 10] m, got {blend:g}"
    return ""


def terrain(slope: float, course_start: float | None = None, blend: float | None = None) -> dict:
    if course_start is not None:
        t = {"terrain": "course", "slope_deg": slope, "course_start": course_start}
        if blend:       # a staged course (sim_node course_blend); none: one edge, the parameter's default
            t["course_blend"] = blend
        return t
    return {"terrain": "level" if slope == 0.0 else "slope", "slope_deg": slope}


def layer(params: dict, **nodes) -> dict:
    out = {k: dict(v) for k, v in params.items()}
    for node, kv in nodes.items():
        out.setdefault(node, {}).update(kv)
    return out


def episodes(a: argparse.Namespace, out: Path) -> Iterator[Episode]:
    """List the scenario's episodes, each one start of the robot's nodes.

    `time_offset` is filled in as the run goes so /clock only moves forward.
    """
    base = load_stack_params(a.params, base_overrides(a))
    lock = a.mode == "lockstep"
    if a.scenario in ("level-walk", "slope-walk"):
        slope = 0.0 if a.scenario == "level-walk" else (a.slope if a.slope is not None else 5.0)
        steps = a.steps or (10 if a.scenario == "level-walk" else 1)
        p = layer(base, sim_node=terrain(slope))
        yield Episode(p, stop_steps=steps, max_sim_time=steps * STEP_TIME + 60, label="walk")
    elif a.scenario == "static":
        slope = a.slope if a.slope is not None else 3.0
        prev = a.neurons_in or ""
        for r in range(1, a.rounds + 1):
            nout = str(out / f"neurons_round{r}.json")
            p = layer(base, sim_node={**terrain(slope), "round": r},
                      gait_memory={"hold_pp": a.pp, "wait_for_corrections": lock, "slope_deg": slope,
                                   "learned_gaits_file": str(out / f"learned_gaits_round{r}.yaml")},
                      adaptive_unit={"mode": "static", "pp": a.pp, "round": r,
                                     "neurons_in": prev, "neurons_out": nout})
            maxsteps = p["adaptive_unit"].get("max_training_steps", 20000)
            yield Episode(p, stop_on_au_done=True, label=f"round{r}", round_number=r, learning=True,
                          pp=a.pp, max_sim_time=(maxsteps + 3000) * 0.028)
            prev = nout
    elif a.scenario == "pseudo-dynamic":
        slope = a.slope if a.slope is not None else 5.0
        yield Episode(layer(base, sim_node={**terrain(0.0), "round": 1}), stop_steps=1, label="round1_level",
                      max_sim_time=STEP_TIME + 60)
        yield Episode(layer(base, sim_node={**terrain(slope), "round": 2}), stop_steps=1, label="round2_slope",
                      max_sim_time=STEP_TIME + 60)
        steps = a.rounds - 2
        p = layer(base, sim_node={**terrain(slope), "round": 3},
                  gait_memory={**PSEUDO_DYNAMIC_GAIT, "wait_for_corrections": lock, "slope_deg": slope,
                               "learned_gaits_file": str(out / "learned_gaits.yaml")},
                  adaptive_unit={**PSEUDO_DYNAMIC, "round": 3,
                                 "neurons_in": a.neurons_in or "",
                                 "neurons_out": str(out / "neurons_pseudo_dynamic.json")})
        yield Episode(p, stop_steps=steps, label="learning", round_number=3, learning=True,
                      max_sim_time=steps * STEP_TIME + 60)
    elif a.scenario == "course":
        slope = a.slope if a.slope is not None else 5.0
        steps = a.steps or 6
        p = layer(base, sim_node=terrain(slope, COURSE_START if a.course_start is None else a.course_start,
                                         a.course_blend),
                  gait_memory={**PSEUDO_DYNAMIC_GAIT, "wait_for_corrections": lock, "slope_deg": slope,
                               "learned_gaits_file": str(out / "learned_gaits.yaml")},
                  adaptive_unit={**PSEUDO_DYNAMIC,
                                 "neurons_in": a.neurons_in or "",
                                 "neurons_out": str(out / "neurons_course.json")})
        yield Episode(p, stop_steps=steps, label="course", learning=True, round_number=1,
                      max_sim_time=steps * STEP_TIME + 60)
    elif a.scenario == "climb":
        # Level ground, then the slope; only the simulator knows the slope: the
        # gait memory walks the level gait (no slope_deg) and the sensor unit
        # (adaptive_unit mode climb) finds the PPs that need training from the
        # gauges alone (docs/climb.md).
        slope = a.slope if a.slope is not None else 5.0
        steps = a.steps or CLIMB_STEPS
        start = CLIMB_COURSE_START if a.course_start is None else a.course_start
        # the roll reflex reads the torso inclinometer: the simulator publishes /imu for it
        imu = {"publish_imu": True} if reads_tilt({**base.get("adaptive_unit", {}), "mode": "climb"}) else {}
        p = layer(base, sim_node={**terrain(slope, start, a.course_blend), **imu},
                  # slope_deg 0: start with the gait for level ground (the default NaN,
                  # "unknown", also walks it, but reads as a non-zero value)
                  gait_memory={"wait_for_corrections": lock, "slope_deg": 0.0},
                  adaptive_unit={"mode": "climb", "round": 1,
                                 "neurons_in": a.neurons_in or "",
                                 "neurons_out": str(out / "neurons_climb.json")})
        yield Episode(p, stop_steps=steps, label="climb", round_number=1,
                      max_sim_time=steps * STEP_TIME + CLIMB_TRAINING_BUDGET)
