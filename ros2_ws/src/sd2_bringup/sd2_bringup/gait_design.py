#!/usr/bin/env python3
"""Design the level-ground static gait of SD-2 (8 PPs) and measure it.

Usage (project env):  python -m sd2_bringup.gait_design [--out PATH] [--no-measure]

1. Numerical IK on the model's kinematics (MuJoCo mj_kinematics, the
   Simulator's own model) for PP0-PP3 from targets: COG X/L per PP (eqs. 1-2
   frame: right heel at the origin), COG lateral position over the stance
   foot, swing-foot clearance, feet flat, torso upright where the closed
   chain allows it. PP4-PP7 are the mirror images (Gait.from_half).
2. Walk it in the batch runner on level ground (default sensor noise,
   seed 0) and store df_bal per PP and the per-setpoint df trace.
Deterministic: the IK is a fixed-iteration damped Gauss-Newton from fixed
starts; the walk uses seeded noise.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Optional, Sequence

import mujoco
import numpy as np
import yaml

from sd2_bringup.batch import run_episode
from sd2_control.gait import Gait, table_rows
from sd2_sim.robot_params import CONTACT_NAMES, RobotParams, mjcf

# The design writes the project's committed files (source tree, not install/):
# the checkout scripts/env.sh was sourced from.
ROOT = Path(os.environ.get("SD2_ROOT") or Path.cwd())

GAIT_FILE = ROOT / "ros2_ws/src/sd2_control/config/gait_level.yaml"


@dataclass(frozen=True)
class Pose:
    """A posture seen from the left (stance) foot lying flat on level ground.

    Design frame: x forward, y left, z up; the left heel contact at
    (0.5 L, 0, 0), so the right heel of eq. (1) is at x = 0.
    """

    com: np.ndarray            # (3,)
    spheres: np.ndarray        # (6, 3) sphere bottoms, CONTACT_NAMES order
    right_foot_rot: np.ndarray  # (3, 3) right foot orientation
    torso_rot: np.ndarray      # (3, 3)

    def x_over_l(self, L: float) -> float:
        return float(self.com[0] / L)


class DesignKinematics:
    """Forward kinematics of the SD-2 model with the left foot flat at a fixed place."""

    def __init__(self, params: Optional[RobotParams] = None) -> None:
        self.params = params or RobotParams()
        self.model = mujoco.MjModel.from_xml_string(mjcf(self.params))
        self.data = mujoco.MjData(self.model)
        m = self.model
        from sd2_common.robot import JOINT_NAMES
        self._qadr = np.array([m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)]
                               for n in JOINT_NAMES])
        self._sph = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n) for n in CONTACT_NAMES])
        self._body = {n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n)
                      for n in ("torso", "left_foot", "right_foot")}
        self.L = self.params.foot_length

    def pose(self, q: np.ndarray) -> Pose:
        d, m = self.data, self.model
        d.qpos[:] = m.qpos0
        d.qpos[3:7] = (1, 0, 0, 0)
        d.qpos[self._qadr] = q
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        rf = d.xmat[self._body["left_foot"]].reshape(3, 3)
        r = self.params.contact_radius
        heel = d.geom_xpos[self._sph[1]] - r * rf[:, 2]      # left heel bottom
        # the design frame's y = 0 is the left ankle's sagittal plane (the toe-heel line unless *_outward)
        origin = heel - rf @ np.array([0.5 * self.L, self.params.heel_outward, 0.0])

        def to_design(p: np.ndarray) -> np.ndarray:
            return rf.T @ (p - origin)

        spheres = np.array([to_design(d.geom_xpos[g]) for g in self._sph])
        spheres[:3, 2] -= r          # bottoms: left foot is flat (its z axis is the design z)
        rr = rf.T @ d.xmat[self._body["right_foot"]].reshape(3, 3)
        spheres[3:] -= r * rr[:, 2]
        return Pose(com=to_design(d.subtree_com[self._body["torso"]].copy()), spheres=spheres,
                    right_foot_rot=rr, torso_rot=rf.T @ d.xmat[self._body["torso"]].reshape(3, 3))


def solve(residual: Callable[[np.ndarray], np.ndarray], q0: np.ndarray, free: Sequence[int],
          iters: int = 60, tol: float = 1e-10) -> np.ndarray:
    """Damped Gauss-Newton (Levenberg-Marquardt) on the joints `free`, finite-difference Jacobian."""
    q = np.array(q0, float)
    free = list(free)
    lam, h = 1e-4, 1e-7
    r = residual(q)
    for _ in range(iters):
        if r @ r < tol:
            break
        J = np.empty((len(r), len(free)))
        for c, j in enumerate(free):
            dq = q.copy()
            dq[j] += h
            J[:, c] = (residual(dq) - r) / h
        step = np.linalg.solve(J.T @ J + lam * np.eye(len(free)), -J.T @ r)
        trial = q.copy()
        trial[free] += step
        rt = residual(trial)
        if rt @ rt < r @ r:
            q, r, lam = trial, rt, max(lam / 3, 1e-9)
        else:
            lam *= 10
    return q


@dataclass(frozen=True)
class GaitTargets:
    """Design targets, eq. (1) frame (right heel at 0 in phases 8, 1, 2, 3)."""

    x_over_l: tuple[float, float, float, float] = (0.75, 1.0033, 1.0666, 1.0479)
    """True-COG IK targets. The design values (X_OVER_L_DESIGN: PP0 centre of the
    two-foot area 0.75; PP1 over the left foot centre 1.0; PP2 the paper's best
    stability for phase 2, 1.1; PP3 the COG still over the left foot, 1.1) are
    what the gauges should read with eqs. (1)-(3); the unsensed third point,
    a quarter foot behind the centre, carries part of the single-support load,
    so the gauges read the COG ahead of where it is, and at PP3 eq. (1) puts
    the landed right foot's load a foot length behind it. These targets were
    found by `gait_design --calibrate 1` (one pass: target += design - reading)."""
    medial_offset: tuple[float, float, float] = (0.015, 0.010, 0.025)
    """m, COG this far medial of the left toe-heel line at PP1, PP2, PP3. Was
    8 mm at all three: in the double-support PPs 1 and 3 the right foot then
    carried almost nothing and the raised third point nothing, so the robot
    balanced on the left toe-heel line; holding the slope-corrected PP3 on
    +5 deg it rolled outward and fell in 3 of 3 seeds (PP1 on +10: 2 of 3).
    PP3: 25 mm. PP1: 15 mm, not 25: phase 2 lifts the swing foot from its
    first setpoint, and on 7 deg (COG near the heel, where the toe-heel-third
    triangle is narrow) 25 mm left the COG outside the triangle when the right
    foot unloaded (fell in phase 2 at 11.3 s, PP2 hold on 7 deg). PP2 (single
    support on the toe-heel-third triangle): 10 mm (was 8). Measured holds in
    docs/slope-feasibility.md."""
    swing_clearance: float = 0.04
    """m, lowest swing-foot sphere above the ground at PP2."""
    swing_heel_x_over_l: float = 0.5
    """Right heel x / L at PP2: beside the stance heel (0.5 L). Was 1.0 (above its
    landing spot L-2L): then the swing ankle sat 0.5 L ahead of the stance
    ankle, and leaning the robot forward on the stance ankle (the single-support
    correction uphill) lowered the swing foot: 40 -> 2.4 mm above a 20 deg slope
    with the sole kept parallel (docs/slope-feasibility.md). Beside the stance
    foot the lean hardly lowers it; phase 3 moves it forward while lowering."""


def design_first_half(kin: DesignKinematics, t: GaitTargets = GaitTargets()) -> np.ndarray:
    """PP0..PP3 (4, 8) rad by IK."""
    L = kin.L
    half_w = 2 * kin.params.hip_half_width + kin.params.heel_outward   # left ankle plane to right heel

    def right_foot_at(p: Pose, heel_x: float) -> np.ndarray:
        rr = p.right_foot_rot
        return np.concatenate([p.spheres[4] - [heel_x, -half_w, 0.0],
                               [rr[2, 0], rr[2, 1], rr[1, 0]]])

    def torso(p: Pose, pitch: bool = True) -> np.ndarray:
        tr = p.torso_rot
        return np.array([tr[2, 0], tr[2, 1]] if pitch else [tr[2, 1]])

    def cog(p: Pose, xl: float, y: Optional[float]) -> np.ndarray:
        out = [p.com[0] / L - xl]
        if y is not None:
            out.append((p.com[1] - y) / L)
        return np.array(out)

    # PP0: double support, left foot 0.5 L ahead, rolls zero, torso upright; the
    # COG then sits midway between the feet (X/L 0.75) by symmetry.
    def r0(q):
        p = kin.pose(q)
        return np.concatenate([right_foot_at(p, 0.0)[[0, 2, 3]], torso(p)[:1]])
    pp0 = solve(r0, np.zeros(8), [0, 2, 4, 6])

    # PP1: COG over the left foot (medial offset), still double support with the
    # right foot where it was. The closed chain fixes the hips midway between
    # the feet, so the COG goes forward by bending the torso (hip pitch pair
    # against ankle pitch); torso roll stays zero.
    y1, y2, y3 = (-m for m in t.medial_offset)

    def r1(q):
        p = kin.pose(q)
        return np.concatenate([right_foot_at(p, 0.0), cog(p, t.x_over_l[1], y1), torso(p)[1:]])
    pp1 = solve(r1, pp0 + np.array([0, -0.2, 0, 0.2, 0, -0.2, 0, 0.2]), range(8))

    # PP2: single support, torso upright, right foot flat, lifted by
    # swing_clearance above its landing spot.
    def r2(q):
        p = kin.pose(q)
        rr = p.right_foot_rot
        return np.concatenate([
            cog(p, t.x_over_l[2], y2), torso(p),
            [rr[2, 0], rr[2, 1], p.spheres[3:, 2].min() - t.swing_clearance,
             p.spheres[4, 0] - t.swing_heel_x_over_l * L]])
    pp2 = solve(r2, pp1, range(8))

    # PP3: right foot down at L-2L (flat), COG still over the left foot.
    def r3(q):
        p = kin.pose(q)
        return np.concatenate([right_foot_at(p, L), cog(p, t.x_over_l[3], y3), torso(p)[1:]])
    pp3 = solve(r3, pp2, range(8))
    return np.array([pp0, pp1, pp2, pp3])


def describe(kin: DesignKinematics, q: np.ndarray) -> dict:
    p = kin.pose(q)
    tr = p.torso_rot
    return {"x_over_l": p.com[0] / kin.L, "cog_y": p.com[1],
            "torso_pitch_deg": math.degrees(math.asin(-tr[2, 0])),
            "torso_roll_deg": math.degrees(math.atan2(tr[2, 1], tr[2, 2])),
            "right_min_z": p.spheres[3:, 2].min(), "right_heel": p.spheres[4].tolist()}


# ---------------------------------------------------------------- measuring
def episode_params(gait_file: str, slope_deg: float = 0.0, hold_pp: int = -1, seed: int = 0,
                   pi: Optional[dict] = None, sim: Optional[dict] = None) -> dict:
    """run_episode parameters: default robot and sensor noise, this gait, AU off."""
    sim_p = {"slope_deg": float(slope_deg), "seed": int(seed), **(sim or {})}
    out = {"sim_node": sim_p, "gait_memory": {"gait_file": gait_file, "hold_pp": hold_pp},
           "adaptive_unit": {"gait_file": gait_file, "mode": "off"}}
    if pi is not None:
        out["pi_controller"] = dict(pi)
    return out


def support_margins(params: dict, max_ticks: int, stop_steps: Optional[int] = None,
                    window: int = 5) -> dict:
    """Measure the ground-truth support margins (m) over a run.

    From a replica of run_episode's loop (same cores, same order, same seeds:
    the same run).

    'raw' is GroundTruth.support_margin: the hull of the contacts loaded at
    that instant. The 0.1 mm raised third point chatters (loaded one tick,
    not the next) while the COG sits 8 mm medial of the toe-heel line, which
    makes the raw hull collapse to the toe-heel segment for single ticks;
    'window' uses the hull of the contacts loaded in any of the last `window`
    ticks (0.14 s), the area the robot is actually standing on.
    """
    from sd2_control.config import gait_from_params, pi_from_params
    from sd2_sim.config import sim_setup
    from sd2_sim.simulator import _convex_hull, support_margin
    _, walker = gait_from_params(params["gait_memory"])
    setup = sim_setup(params["sim_node"], q0_default=walker.current_gait.pps[0])
    s = setup.simulator()
    obs = s.reset(setup.terrain, setup.q0, setup.x0, seed=setup.seed)
    pp, pi, _ = pi_from_params(params.get("pi_controller"))
    raw, win, n_neg, n = math.inf, math.inf, 0, 0
    recent: list[np.ndarray] = []
    for _ in range(max_ticks):
        q_sp, gs = walker.tick()
        obs = s.step(pi.compute(q_sp, obs.q, float(pp["control_period"])))
        gt = s.ground_truth()
        n += 1
        raw = min(raw, gt.support_margin)
        n_neg += gt.support_margin <= 0.0
        recent = (recent + [gt.contact_forces > s.params.contact_load_threshold])[-window:]
        used = np.any(recent, axis=0)
        along = s.contact_along()
        if used.any():
            win = min(win, support_margin(_convex_hull(along[used]), np.array([gt.cog_x_slope, gt.cog_y])))
        if obs.fell or (stop_steps is not None and gs.step_count >= stop_steps):
            break
    return {"raw_min_m": raw, "window_min_m": win, "raw_nonpositive_fraction": n_neg / max(n, 1)}


def measure(gait_file: str, pi: Optional[dict] = None, sim: Optional[dict] = None,
            level_steps: int = 10, hold_s: float = 60.0, seed: int = 0) -> dict:
    """Measure the robustness numbers of docs/gait.md (run_episode, default sensor noise)."""
    from sd2_bringup.batch import run_episode
    n_step = 2000
    res: dict = {}
    r = run_episode(episode_params(gait_file, 0.0, seed=seed, pi=pi, sim=sim),
                    max_ticks=n_step * level_steps + 10, stop_steps=level_steps)
    s = r.summary
    res["level"] = {"fell": s["fell"], "steps": s["steps_completed"],
                    "x_over_l_by_pp": s["cog_x_over_l_by_pp"], "df_by_pp": s["df_by_pp"],
                    "support_margin": support_margins(
                        episode_params(gait_file, 0.0, seed=seed, pi=pi, sim=sim),
                        n_step * level_steps + 10, level_steps)}
    res["_level_result"] = r
    hold_ticks = 500 + math.ceil(hold_s / 0.028) + 1
    for slope in (3.0, 5.0, 7.0, -3.0):
        s = run_episode(episode_params(gait_file, slope, hold_pp=2, seed=seed, pi=pi, sim=sim),
                        max_ticks=hold_ticks).summary
        entry = {"hold_fell": s["fell"], "hold_s": s["sim_time_s"] - 500 * 0.028,
                 "x_over_l_by_pp": s["cog_x_over_l_by_pp"], "fall_reason": s["fall_reason"]}
        if slope in (3.0, 5.0):
            w = run_episode(episode_params(gait_file, slope, seed=seed, pi=pi, sim=sim),
                            max_ticks=n_step + 10, stop_steps=1).summary
            entry.update(walk_fell=w["fell"], walk_steps=w["steps_completed"],
                         walk_x_over_l_by_pp=w["cog_x_over_l_by_pp"])
        res[f"{slope:+.0f}"] = entry
    return res


def report(res: dict) -> str:
    def f(v):
        return "  -  " if v is None else f"{v:5.3f}"
    sm = res["level"]["support_margin"]
    lines = [f"level: fell={res['level']['fell']} steps={res['level']['steps']} support margin: "
             f"min {1000 * sm['window_min_m']:.1f} mm (0.14 s contact window), raw min "
             f"{1000 * sm['raw_min_m']:.1f} mm, raw <= 0 on {100 * sm['raw_nonpositive_fraction']:.2f} % of ticks",
             "  X/L " + " ".join(f(v) for v in res["level"]["x_over_l_by_pp"]),
             "  df  " + " ".join(f"{v:5.1f}" for v in res["level"]["df_by_pp"])]
    for k, e in res.items():
        if k.startswith(("+", "-")):
            lines.append(f"{k} deg: hold fell={e['hold_fell']} held {e['hold_s']:.1f} s, "
                         f"X/L PP2={f(e['x_over_l_by_pp'][2])}"
                         + (f"; 1-step walk fell={e['walk_fell']} steps={e['walk_steps']} X/L "
                            + " ".join(f(v) for v in e["walk_x_over_l_by_pp"]) if "walk_fell" in e else "")
                         + (f" ({e['fall_reason']})" if e["hold_fell"] else ""))
    return "\n".join(lines)


X_OVER_L_DESIGN = (0.75, 1.0, 1.1, 1.1, 1.25, 1.5, 1.6, 1.6)
"""Per PP, eqs. (1)/(2) frame; PP4-7 mirror PP0-3 (stance foot centre 1.5 in eq. B)."""

NOTES = """Designed by sd2_bringup/gait_design.py: numerical IK (damped Gauss-Newton,
finite differences) on the MuJoCo model's kinematics with the left foot flat.
PP0: double support, left foot 0.5 L ahead of the right, rolls 0, torso
upright (X/L 0.75 by symmetry). PP1: COG 15 mm medial of the left toe-heel
line (the right foot carries real load), right foot still flat in place; the
closed chain keeps the hips midway between the feet, so X/L 1.0 comes from
bending the torso forward (10 deg). PP2: single support on the left foot, COG
10 mm medial, gauges read X/L 1.1, torso upright, right foot flat, 4 cm up,
beside the left foot (right heel at x = 0.5 L). PP3: right foot flat at L-2L,
COG 25 mm medial over the left foot (gauges 1.1, torso 8 deg back).
IK targets of the true COG (GaitTargets.x_over_l) are calibrated so that the
gauges read the design X/L (the unsensed third point and, at PP3, the landed
right foot carry load eq. (1) misplaces). PP4-7: mirror images
(Gait.from_half). df_bal_n and df_bal_trace_n: mean df per PP (last 5
setpoints of the phase) and per setpoint over a 10-step level walk in the
batch runner, default sensor noise, seed 0, default PI gains."""


NOTES_MIDLENGTH = NOTES.replace("PP1: COG 15 mm", "PP1: COG 25 mm").replace(
    "COG\n10 mm medial", "COG\n25 mm medial").replace(
    "COG 25 mm medial over the left foot (gauges 1.1, torso 8 deg back)",
    "COG 30 mm medial over the left foot (gauges 1.1, torso 6 deg back)").replace(
    "the unsensed third point and", "the third point, at mid-length, and") + (
    "\nFoot variant 'midlength' (RobotParams.third_point_back 0): run it with the\n"
    "sim_node parameter third_point_back 0.0 (ros2_ws/src/sd2_sim/config/foot_midlength.yaml).")


def foot_file(path: Path, foot: str) -> Path:
    """Return a foot variant's copy of a default file: path itself, or path_<foot> beside it."""
    return path if foot == "quarter-back" else path.with_name(f"{path.stem}_{foot}{path.suffix}")


# The midlength and heelgauge variants were measured on the sessions 1-20 robot: the toe-heel lines under
# the ankles (NARROW; the default robot has them 10 mm outward since session 21) and before the sole plate met
# the ground (RobotParams.sole_plate_contact, session 18). Their overlays keep both, so that their numbers in
# docs/climb.md stay what they say. The wide feet were measured with the plate (session 20); on a plane it
# touches nothing, so their gait files are the same either way.
NARROW = {"toe_outward": 0.0, "heel_outward": 0.0}
AS_MEASURED = {**NARROW, "sole_plate_contact": False}
FOOT_VARIANTS = {
    # the default robot: the third point a quarter foot behind the centre, the toe-heel lines 10 mm outward
    # of the ankles (docs/climb.md "The wide foot"; the default since session 21)
    "quarter-back": ({}, GaitTargets(), NOTES, GAIT_FILE),
    # the sessions 1-20 robot: the toe-heel lines under the ankles; the same design targets (relative to the
    # ankle plane), so the same joint angles, the COG 10 mm nearer the lateral edge of each stance triangle
    "narrow": (dict(NARROW), GaitTargets(), NOTES, foot_file(GAIT_FILE, "narrow")),
    # docs/climb.md "The mid-length foot": the third point at mid-length, the COG 25/25/30 mm medial,
    # the IK targets calibrated for it (gait_design --foot midlength --calibrate 1, session 5)
    "midlength": ({"third_point_back": 0.0, **AS_MEASURED},
                  GaitTargets(x_over_l=(0.75, 0.995, 1.098, 1.108), medial_offset=(0.025, 0.025, 0.030)),
                  NOTES_MIDLENGTH, foot_file(GAIT_FILE, "midlength")),
    # docs/climb.md "The third point on the heel gauge": the sessions 1-20 robot and gait, the third point's
    # load read by the heel gauge alone (third_point_toe_share 0); df_bal and the level reference re-measured
    "heelgauge": ({"third_point_toe_share": 0.0, **AS_MEASURED}, GaitTargets(), NOTES,
                  foot_file(GAIT_FILE, "heelgauge")),
    # docs/climb.md "Session 22": the default robot, the third point's load read by the heel gauge alone
    # (third_point_toe_share 0), so a foot on heel and third point with its toe hanging reads an unloaded toe
    "wide_heelgauge": ({"third_point_toe_share": 0.0}, GaitTargets(), NOTES,
                       foot_file(GAIT_FILE, "wide_heelgauge")),
    # docs/climb.md "The wide foot": the toe-heel lines 20 mm outward (without the plate its level gait
    # alone fell on +7 deg before PP2; with it, it holds)
    "wide20": ({"toe_outward": 0.02, "heel_outward": 0.02}, GaitTargets(), NOTES,
               foot_file(GAIT_FILE, "wide20")),
}
"""foot -> (sim_node overrides, design targets, notes, gait file)."""


def design_gait(params: Optional[RobotParams] = None, targets: GaitTargets = GaitTargets(),
                notes: str = NOTES) -> Gait:
    kin = DesignKinematics(params)
    return Gait.from_half("level", design_first_half(kin, targets), slope_deg=0.0,
                          x_over_l_design=np.array(X_OVER_L_DESIGN), notes=notes)


def foot_gait(foot: str) -> Gait:
    """Design the level gait of a foot variant (FOOT_VARIANTS) with its default targets."""
    sim, targets, notes, _ = FOOT_VARIANTS[foot]
    return design_gait(RobotParams(**sim), targets, notes)


def measure_level_pp(gait_file: str, steps: int = 2, sim: Optional[dict] = None) -> list:
    """Gauge X/L at each PP over a short level walk."""
    r = run_episode(episode_params(gait_file, sim=sim), max_ticks=steps * 2000 + 10, stop_steps=steps)
    return r.summary["cog_x_over_l_by_pp"]


def write_gait(gait: Gait, path: Path) -> None:
    d = gait.to_dict()
    d["df_bal_trace_n"] = table_rows(gait.df_bal_trace, 3)
    text = yaml.safe_dump(d, sort_keys=False, default_flow_style=None, width=120)
    Gait.from_dict(yaml.safe_load(text))          # validate what is written
    path.write_text("# Level-ground static gait of SD-2; generated by sd2_bringup/gait_design.py.\n" + text)


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--foot", choices=sorted(FOOT_VARIANTS), default="quarter-back",
                    help="foot variant: the third point a quarter foot back (default) or at mid-length "
                         "(docs/climb.md); sets the robot, the design targets and the default --out")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--no-measure", action="store_true", help="IK only, no batch-runner walk")
    ap.add_argument("--numbers", type=Path, default=None,
                    help="where to write the measured numbers")
    ap.add_argument("--medial", type=float, nargs=3, default=None,
                    help="m, COG medial of the stance toe-heel line at PP1, PP2, PP3")
    ap.add_argument("--clearance", type=float, default=GaitTargets.swing_clearance,
                    help="m, swing foot above its landing spot at PP2")
    ap.add_argument("--calibrate", type=int, default=0,
                    help="passes that shift the IK targets of PP1-PP3 so the gauges read the design X/L")
    a = ap.parse_args(argv)
    sim, targets, notes, out = FOOT_VARIANTS[a.foot]
    a.out = a.out or out
    a.numbers = a.numbers or foot_file(ROOT / "docs/figures/gait_measured.yaml", a.foot)
    robot = RobotParams(**sim)
    targets = GaitTargets(x_over_l=targets.x_over_l,
                          medial_offset=targets.medial_offset if a.medial is None else tuple(a.medial),
                          swing_clearance=a.clearance)
    gait = design_gait(robot, targets, notes)
    for _ in range(a.calibrate):
        # The unsensed third point (behind the foot centre) carries part of the
        # load in single support, so eqs. (1)-(3) read the COG a little ahead of
        # where it is. The design values are what the gauges should read (the
        # paper's measured X/L); shift the true-COG targets by the reading error.
        write_gait(gait, a.out)
        got = measure_level_pp(str(a.out), sim=sim)
        xt = list(targets.x_over_l)
        for k in (1, 2, 3):
            xt[k] = round(xt[k] + X_OVER_L_DESIGN[k] - got[k], 4)   # 4 decimals: GaitTargets defaults
        targets = GaitTargets(x_over_l=tuple(xt), medial_offset=targets.medial_offset,
                              swing_clearance=targets.swing_clearance,
                              swing_heel_x_over_l=targets.swing_heel_x_over_l)
        print(f"calibration: gauges read {np.round(got[:4], 3).tolist()}, true-COG targets now "
              f"{np.round(xt, 3).tolist()}")
        gait = design_gait(robot, targets, notes)
    kin = DesignKinematics(robot)
    for k, q in enumerate(gait.pps[:4]):
        dsc = describe(kin, q)
        print(f"PP{k}: deg {np.round(np.degrees(q), 2).tolist()} X/L {dsc['x_over_l']:.3f} "
              f"torso pitch {dsc['torso_pitch_deg']:.1f} deg, right foot min z {dsc['right_min_z'] * 1000:.1f} mm")
    write_gait(gait, a.out)
    if a.no_measure:
        return 0
    res = measure(str(a.out), sim=sim)
    mon = res.pop("_level_result").monitor
    gait.df_bal = np.array(mon.summary()["df_by_pp"], float)
    gait.df_bal_trace = mon.df_trace()
    write_gait(gait, a.out)
    print(report(res))
    a.numbers.parent.mkdir(parents=True, exist_ok=True)
    a.numbers.write_text(yaml.safe_dump({"seed": 0, **res}, sort_keys=False, default_flow_style=None, width=120))
    print(f"wrote {a.out} and {a.numbers}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
