"""Posture corrections a uniform slope needs, with the adaptive unit's joints only.

Ground truth for the climb work: for each PP of a gait, how far the allowed
joints (paper section 3.2: the hip pitch pair together, the left ankle pitch,
the right ankle pitch; never a roll joint) must move so that the true COG
projection on a slope is back at the PP's level-ground X/L (eqs. 1-2 frame:
left heel at 0.5 L), whether that is inside the joint ranges, and (optional)
whether the corrected posture stands when the PI controller holds it.

Kinematics only (`Simulator.com_and_feet`, no physics) unless `hold` is asked.
No ROS. Deterministic (sensor noise seeded). Tables: `python -m
sd2_bringup.slope_feasibility` (or scripts/slope_corrections.py), see main().

Double support (both feet flat, feet staggered): knee-less legs of equal
length with collinear hip pitch axes close a chain that puts the hip axis on
the slope normal through the midpoint of the ankles, whatever the ankles do,
so only the hip pitch pair (torso bend) can move the COG there. In single
support the stance ankle leans the whole robot; the swing ankle then turns
the other way so that the swing sole stays parallel to the stance sole (a
kinematic rule of the walk, not a learned joint), and the swing foot's
clearance above the slope is reported.
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np
import yaml

from sd2_sim.robot_params import RobotParams
from sd2_sim.simulator import Simulator, _convex_hull, support_margin
from sd2_sim.terrain import Terrain

HIP_PAIR = (0, 4)
LEFT_ANKLE, RIGHT_ANKLE = 2, 6
DOUBLE_SUPPORT_PPS = (0, 1, 3, 4, 5, 7)
STANCE_BY_PP = ("left", "left", "left", "left", "right", "right", "right", "right")
SWING_BY_PP = (None, None, "right", None, None, None, "left", None)
METHODS = ("torso", "ankle")


@dataclass(frozen=True)
class Correction:
    pp: int
    slope_deg: float
    method: str                    # 'torso' (hip pair) or 'ankle' (stance ankle + swing sole rule)
    reference_x_over_l: float      # true COG X/L of the PP on level ground
    uncorrected_x_over_l: float    # true COG X/L on the slope, level posture
    x_over_l: float                # after the correction
    d_hip_pair_deg: float
    d_left_ankle_deg: float
    d_right_ankle_deg: float
    d_needed_deg: float            # exact solution for the learned joint (nan: none at any angle)
    within_range: bool             # the exact solution and every joint inside its range
    reached: bool                  # |x_over_l - reference| <= tol
    swing_clearance_m: float       # lowest swing sphere above the slope (nan in double support)
    torso_tilt_deg: float          # from the slope normal, corrected posture
    kinematic_margin_m: float      # support margin of the corrected posture (kinematic)
    level_kinematic_margin_m: float
    fall_tilt_deg: float
    q: np.ndarray = field(repr=False)

    @property
    def feasible(self) -> bool:
        """Within tol of the reference with the joints inside their ranges.

        (The learned joint clamped there if the exact correction is outside),
        the torso below the fall tilt, the swing foot > 5 mm above the slope.
        """
        return self.reached and self.torso_tilt_deg < self.fall_tilt_deg and (
            math.isnan(self.swing_clearance_m) or self.swing_clearance_m > 0.005)


def true_x_over_l(cog_along: float, left_heel: float, right_heel: float, pp: int, L: float) -> float:
    """COG position along the ground in the eqs.' frame, from the stance foot's heel."""
    if STANCE_BY_PP[pp] == "left":
        return (cog_along - left_heel) / L + 0.5
    return (cog_along - right_heel) / L + 1.0


def _limits(p: RobotParams) -> np.ndarray:
    r = [p.hip_pitch_range_deg, p.hip_roll_range_deg, p.ankle_pitch_range_deg, p.ankle_roll_range_deg]
    return np.radians(np.array(r * 2))


class SlopeFeasibility:
    """Kinematic ground truth on the model `params` (noise-free)."""

    def __init__(self, params: Optional[RobotParams] = None) -> None:
        self.params = (params or RobotParams()).noise_free()
        self.sim = Simulator(self.params)
        self.L = self.params.foot_length
        self.limits = _limits(self.params)

    # -- measurements of one posture
    def x_over_l(self, q: np.ndarray, pp: int, slope_deg: float) -> float:
        """Return the true COG projection (vertical) in the eqs.' frame.

        From the stance heel, left at 0.5 L (PP0-3, eq. 1), right at 1.0 L
        (PP4-7, eq. 2).
        """
        k = self.sim.com_and_feet(q, STANCE_BY_PP[pp], self._terrain(slope_deg))
        return true_x_over_l(k.cog_x_slope, k.left_heel_x_slope, k.right_heel_x_slope, pp, self.L)

    def _terrain(self, slope_deg: float) -> Terrain:
        return Terrain.level() if slope_deg == 0.0 else Terrain.slope(slope_deg)

    def torso_tilt_deg(self, q: np.ndarray, pp: int, slope_deg: float) -> float:
        """Torso tilt from the slope normal, deg (what fall_tilt_deg is compared with)."""
        z = self.sim.com_and_feet(q, STANCE_BY_PP[pp], self._terrain(slope_deg)).torso_up
        th = math.radians(slope_deg)
        normal = np.array([-math.sin(th), 0.0, math.cos(th)])
        return math.degrees(math.acos(float(np.clip(z @ normal, -1.0, 1.0))))

    def swing_sole_pitch(self, q: np.ndarray, pp: int) -> float:
        """Pitch (rad) of the swing sole relative to the stance sole."""
        k = self.sim.com_and_feet(q, STANCE_BY_PP[pp], Terrain.level())
        pts = k.contact_points
        sw = slice(3, 6) if SWING_BY_PP[pp] == "right" else slice(0, 3)
        toe, heel = pts[sw][0], pts[sw][1]
        return math.atan2(toe[2] - heel[2], toe[0] - heel[0])

    def swing_clearance(self, q: np.ndarray, pp: int, slope_deg: float) -> float:
        k = self.sim.com_and_feet(q, STANCE_BY_PP[pp], self._terrain(slope_deg))
        sw = slice(3, 6) if SWING_BY_PP[pp] == "right" else slice(0, 3)
        return float(k.clearance[sw].min())

    def kinematic_margin(self, q: np.ndarray, pp: int, slope_deg: float) -> float:
        return float(self.sim.com_and_feet(q, STANCE_BY_PP[pp], self._terrain(slope_deg)).support_margin)

    # -- corrections
    def _apply(self, q: np.ndarray, pp: int, method: str, d: float) -> np.ndarray:
        out = np.array(q, float)
        if method == "torso":
            out[list(HIP_PAIR)] += d
            return out
        stance_ankle = LEFT_ANKLE if STANCE_BY_PP[pp] == "left" else RIGHT_ANKLE
        out[stance_ankle] += d
        if SWING_BY_PP[pp] is not None:   # keep the swing sole parallel to the stance sole
            swing_ankle = RIGHT_ANKLE if stance_ankle == LEFT_ANKLE else LEFT_ANKLE
            want = self.swing_sole_pitch(q, pp)
            out[swing_ankle] = _secant(lambda a: self._with(out, swing_ankle, a, pp) - want,
                                       out[swing_ankle] - d)
        return out

    def _with(self, q: np.ndarray, j: int, a: float, pp: int) -> float:
        t = np.array(q, float)
        t[j] = a
        return self.swing_sole_pitch(t, pp)

    def correction(self, q_level: np.ndarray, pp: int, slope_deg: float, method: str = "torso",
                   tol: float = 0.0) -> Correction:
        """Correction of one PP on a uniform slope.

        Solves true X/L = level X/L
        (scan of the joint delta over +-89 deg, then bisection; the root nearest
        0); if the needed delta leaves the joint
        range, the delta is clamped to the range and `reached` says whether
        the result is within `tol` (foot lengths) of the reference.
        """
        if method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {method!r}")
        if method == "ankle" and pp in DOUBLE_SUPPORT_PPS:
            raise ValueError(f"PP{pp} is double support: only the hip pair (method 'torso') moves the COG")
        q_level = np.array(q_level, float)
        ref = self.x_over_l(q_level, pp, 0.0)
        unc = self.x_over_l(q_level, pp, slope_deg)

        def err(d: float) -> float:
            return self.x_over_l(self._apply(q_level, pp, method, d), pp, slope_deg) - ref

        joints = list(HIP_PAIR) if method == "torso" else [LEFT_ANKLE if STANCE_BY_PP[pp] == "left" else RIGHT_ANKLE]
        d_needed = _root(err, math.radians(SCAN_DEG))
        lo, hi = -self.limits, self.limits
        room_hi = min(hi[j] - q_level[j] for j in joints)
        room_lo = max(lo[j] - q_level[j] for j in joints)
        if math.isfinite(d_needed):
            d = min(max(d_needed, room_lo), room_hi)
        else:   # no solution at any bend: go as far as the range allows toward the reference
            d = min((room_lo, room_hi), key=lambda v: abs(err(v)))
        q = self._apply(q_level, pp, method, d)
        within = bool(np.all(q >= lo - 1e-9) and np.all(q <= hi + 1e-9)) and math.isfinite(d_needed) \
            and room_lo - 1e-9 <= d_needed <= room_hi + 1e-9
        x = self.x_over_l(q, pp, slope_deg)
        dq = np.degrees(q - q_level)
        swing = SWING_BY_PP[pp]
        return Correction(
            pp=pp, slope_deg=float(slope_deg), method=method, reference_x_over_l=ref,
            uncorrected_x_over_l=unc, x_over_l=x, d_hip_pair_deg=float(dq[0]),
            d_left_ankle_deg=float(dq[LEFT_ANKLE]), d_right_ankle_deg=float(dq[RIGHT_ANKLE]),
            d_needed_deg=math.degrees(d_needed),
            within_range=within, reached=abs(x - ref) <= max(tol, 1e-4),
            swing_clearance_m=math.nan if swing is None else self.swing_clearance(q, pp, slope_deg),
            torso_tilt_deg=self.torso_tilt_deg(q, pp, slope_deg),
            kinematic_margin_m=self.kinematic_margin(q, pp, slope_deg),
            level_kinematic_margin_m=self.kinematic_margin(q_level, pp, 0.0),
            fall_tilt_deg=self.params.fall_tilt_deg, q=q)


SCAN_DEG = 89.0


def _root(f, span: float, n: int = 37) -> float:
    """Root of f in [-span, span] nearest to 0 (scan + bisection); nan if none."""
    xs = np.linspace(-span, span, n)
    fs = np.array([f(x) for x in xs])
    best = math.nan
    for i in range(n - 1):
        if fs[i] == 0.0 or fs[i] * fs[i + 1] < 0.0:
            a, b, fa = xs[i], xs[i + 1], fs[i]
            for _ in range(50):
                m = 0.5 * (a + b)
                fm = f(m)
                if fa * fm <= 0.0:
                    b = m
                else:
                    a, fa = m, fm
            r = 0.5 * (a + b)
            if not math.isfinite(best) or abs(r) < abs(best):
                best = r
    return best


def _secant(f, x0: float, x1: Optional[float] = None, iters: int = 30, tol: float = 1e-10) -> float:
    x1 = x0 + 0.01 if x1 is None else x1
    f0, f1 = f(x0), f(x1)
    for _ in range(iters):
        if abs(f1) < tol or f1 == f0:
            break
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
        if abs(x1) > 3.0:          # beyond any joint: no solution on this branch
            return math.nan
        f1 = f(x1)
    return x1


def posture_corrections(pps: np.ndarray, slope_deg: float, params: Optional[RobotParams] = None,
                        single_support_method: str = "ankle", tol: float = 0.15,
                        feas: Optional[SlopeFeasibility] = None) -> list[Correction]:
    """Per PP (8), the correction that brings the true COG back to its level X/L on a uniform slope.

    The hip pair in double support, the stance ankle
    (swing sole kept parallel) or the torso in single support.
    """
    f = feas or SlopeFeasibility(params)
    out = []
    for pp in range(8):
        method = "torso" if pp in DOUBLE_SUPPORT_PPS else single_support_method
        out.append(f.correction(np.asarray(pps)[pp], pp, slope_deg, method, tol))
    return out


# ---------------------------------------------------------------- dynamic holds
@dataclass(frozen=True)
class HoldResult:
    fell: bool
    fall_reason: str
    true_x_over_l: float           # mean over the last second
    gauge_x_over_l: float          # eqs. (1)-(3) on the gauges, mean over the last second
    # ground-truth support margin, min over the last second (hull of the
    # contacts loaded within the last 5 ticks)
    margin_min_m: float
    margin_mean_m: float


def hold(q: np.ndarray, pp: int, slope_deg: float, seconds: float = 3.0, seed: int = 0,
         params: Optional[RobotParams] = None, pi: Optional[dict] = None) -> HoldResult:
    """Reset the robot on the slope in posture q (stance foot flat) and let the PI controller hold it.

    The project's PI controller: sd2_control defaults, or `pi`.
    """
    from sd2_control.cog import cog_x_over_l
    from sd2_control.config import pi_from_params
    p = params or RobotParams()
    sim = Simulator(p, seed=seed)
    terrain = Terrain.level() if slope_deg == 0.0 else Terrain.slope(slope_deg)
    obs = sim.reset(terrain, q, stance=STANCE_BY_PP[pp], seed=seed)
    pp_p, ctl, _ = pi_from_params(pi)
    dt = float(pp_p["control_period"])
    n = int(round(seconds / p.control_period))
    last = max(1, int(round(1.0 / p.control_period)))
    phase = 8 if pp == 0 else pp
    xs, gs, ms = [], [], []
    recent: list[np.ndarray] = []
    for k in range(n):
        obs = sim.step(ctl.compute(np.asarray(q, float), obs.q, dt))
        if obs.fell:
            break
        gt = sim.ground_truth()
        recent = (recent + [gt.contact_forces > p.contact_load_threshold])[-5:]
        if k >= n - last:
            used = np.any(recent, axis=0)
            along = sim.contact_along()
            ms.append(support_margin(_convex_hull(along[used]), np.array([gt.cog_x_slope, gt.cog_y]))
                      if used.any() else -math.inf)
            xs.append(true_x_over_l(gt.cog_x_slope, gt.left_heel_x_slope, gt.right_heel_x_slope, pp,
                                    p.foot_length))
            gs.append(cog_x_over_l(obs.gauges, phase))
    nan = math.nan
    return HoldResult(fell=obs.fell, fall_reason=obs.fall_reason,
                      true_x_over_l=float(np.mean(xs)) if xs else nan,
                      gauge_x_over_l=float(np.nanmean(gs)) if gs else nan,
                      margin_min_m=float(np.min(ms)) if ms else nan,
                      margin_mean_m=float(np.mean(ms)) if ms else nan)


# ---------------------------------------------------------------- tables
MAIN_DOC = """Tables of the posture corrections per slope and PP, and dynamic holds.

Usage (project env):
    python -m sd2_bringup.slope_feasibility [--gait FILE] [--slopes -10 -5 5 10 20]
        [--seeds 0 1 2] [--hold-s 3] [--no-hold] [--yaml OUT]

Kinematics: posture_corrections (noise-free). Holds: the corrected posture
reset on the slope (stance foot flat) and held by the project's PI
controller for --hold-s seconds with default sensor noise, per seed; the
margin ratio is the ground-truth support margin (min over the last second,
hull of the contacts loaded within the last 5 ticks) divided by the same for
the level posture on level ground with the same seed. Deterministic (seeded).
"""


def _plain(v):
    """Convert numpy scalars -> Python (yaml.safe_dump)."""
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.generic):
        return v.item()
    return v


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=MAIN_DOC.splitlines()[0], epilog=MAIN_DOC,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gait", default="", help="gait YAML (default: the package's gait_level.yaml)")
    ap.add_argument("--slopes", type=float, nargs="+", default=[-10.0, -5.0, 5.0, 10.0, 20.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--hold-s", type=float, default=3.0)
    ap.add_argument("--no-hold", action="store_true")
    ap.add_argument("--methods", nargs="+", default=["ankle", "torso"],
                    help="single-support methods to tabulate")
    ap.add_argument("--yaml", type=Path, default=None, help="write the numbers here")
    a = ap.parse_args(argv)
    from sd2_control.config import load_gait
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
        doc = _plain({"seeds": a.seeds, "hold_s": a.hold_s, "level_holds": lv, "corrections": rows})
        a.yaml.write_text(yaml.safe_dump(doc, sort_keys=False, width=120))
    return 0


if __name__ == "__main__":
    import sys
    sys.exit(main())
