"""COG projection from the foot gauges (paper eqs. 1-3) and df (eq. 4).

Forces are always ``[left_toe, left_heel, right_toe, right_heel]`` in N.
Coordinates are along the walking direction in foot lengths L, origin at the
right heel: the left foot spans 0.5L-1.5L; the right foot spans 0-L during
phases 8, 1, 2, 3 (equation A) and L-2L during phases 4-7 (equation B, the
right foot has stepped forward). Each gauge stands for a point load at its
foot end, which is what the paper assumes for a static gait.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence, Union

import numpy as np

from sd2_common.arrays import checked_array

ForceLike = Union[Sequence[float], np.ndarray]

# Position (in L) of each gauge, order [lt, lh, rt, rh].
_POSITIONS = {
    "A": np.array([1.5, 0.5, 1.0, 0.0]),  # eq. (1): phases 8, 1, 2, 3
    "B": np.array([1.5, 0.5, 2.0, 1.0]),  # eq. (2): phases 4, 5, 6, 7
}

DEFAULT_MIN_TOTAL_FORCE = 1.0  # N; below this the feet carry nothing: robot in the air


def _check_phase(phase: int) -> int:
    if isinstance(phase, bool) or not isinstance(phase, (int, np.integer)) or not 1 <= phase <= 8:
        raise ValueError(f"phase must be an int in 1..8, got {phase!r}")
    return int(phase)


def _check_forces(forces: ForceLike) -> np.ndarray:
    return checked_array(forces, (4,), "forces [left_toe, left_heel, right_toe, right_heel]")


def pp_to_phase(pp: int) -> int:
    """Phase that ends at PP ``pp``: PP k ends phase k, PP0 ends phase 8."""
    if isinstance(pp, bool) or not isinstance(pp, (int, np.integer)) or not 0 <= pp <= 7:
        raise ValueError(f"pp must be an int in 0..7, got {pp!r}")
    return 8 if pp == 0 else int(pp)


def phase_to_pp(phase: int) -> int:
    """PP that phase ``phase`` moves towards (phase mod 8)."""
    return _check_phase(phase) % 8


def equation_for_phase(phase: int) -> str:
    """Return 'A' (eq. 1) for phases 8, 1, 2, 3; 'B' (eq. 2) for phases 4-7."""
    return "B" if 4 <= _check_phase(phase) <= 7 else "A"


@dataclass(frozen=True)
class CogEstimate:
    x_over_l: float  # NaN when airborne
    f_total: float  # N, eq. (3)
    equation: str  # 'A' or 'B'
    airborne: bool  # f_total < min_total_force: no support, X/L undefined


def cog_projection(
    forces: ForceLike, phase: int, min_total_force: float = DEFAULT_MIN_TOTAL_FORCE
) -> CogEstimate:
    """Eqs. (1)-(3) with the diagnosis; X/L is NaN when the feet carry < min_total_force."""
    f = _check_forces(forces)
    if not math.isfinite(min_total_force) or min_total_force <= 0.0:
        raise ValueError(f"min_total_force must be finite and > 0, got {min_total_force}")
    eq = equation_for_phase(phase)
    total = float(f.sum())
    if total < min_total_force:
        return CogEstimate(math.nan, total, eq, True)
    return CogEstimate(float(_POSITIONS[eq] @ f) / total, total, eq, False)


def cog_x_over_l(
    forces: ForceLike, phase: int, min_total_force: float = DEFAULT_MIN_TOTAL_FORCE
) -> float:
    """COG projection X/L (foot lengths from the right heel); NaN if the robot is in the air."""
    return cog_projection(forces, phase, min_total_force).x_over_l


# At the end of the landing phases the swing foot has landed one step ahead of where
# eqs. (1)/(2) put it (phase 3: the right foot at L-2L, which is eq. (2); phase 7:
# the left foot at 1.5L-2.5L, eq. (1) moved on by one L in eq. (2)'s frame).
_LANDED = {3: np.array([1.5, 0.5, 2.0, 1.0]), 7: np.array([2.5, 1.5, 2.0, 1.0])}


def cog_x_over_l_pp(
    forces: ForceLike, phase: int, min_total_force: float = DEFAULT_MIN_TOTAL_FORCE
) -> float:
    """X/L at the end of phase `phase` (its PP window), with each foot where it stands then.

    Eqs. (1)-(3) as cog_x_over_l, except at the landing PPs (PP3, PP7): there
    the landed foot's load is placed at its new position (PP3: eq. (2); PP7:
    eq. (1) plus one L, in eq. (2)'s frame). The paper's eq. (1) for phase 3
    puts the right foot's load a foot length behind the foot, which the level
    gait hides (the landed foot carries almost nothing at PP3) and a foot that
    lands on a rising surface does not (docs/climb.md).
    """
    ph = _check_phase(phase)
    if ph not in _LANDED:
        return cog_x_over_l(forces, ph, min_total_force)
    f = _check_forces(forces)
    total = float(f.sum())
    if total < min_total_force:
        return math.nan
    return float(_LANDED[ph] @ f) / total


def x_over_l_array(forces: np.ndarray, phases: np.ndarray,
                   min_total_force: float = DEFAULT_MIN_TOTAL_FORCE) -> np.ndarray:
    """Apply eqs. (1)-(3) to N samples at once (bag analysis).

    forces: (N, 4) in the order above, N; phases: (N,) 1..8. X/L is NaN where
    the feet carry < min_total_force or the phase is not 1..8.
    """
    f = np.asarray(forces, dtype=float)
    ph = np.asarray(phases)
    if f.ndim != 2 or f.shape[1] != 4 or ph.shape != (f.shape[0],):
        raise ValueError(f"forces must be (N, 4) and phase (N,), got {f.shape} and {ph.shape}")
    use_b = (ph >= 4) & (ph <= 7)
    pos = np.where(use_b[:, None], _POSITIONS["B"], _POSITIONS["A"])
    tot = f.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        xl = (pos * f).sum(axis=1) / tot
    bad = ~(tot >= min_total_force) | (ph < 1) | (ph > 8) | ~np.isfinite(xl)
    return np.where(bad, np.nan, xl)


def force_difference(forces: ForceLike) -> float:
    """Return df = (F_lh + F_rh) - (F_lt + F_rt), eq. (4): heels minus toes over both feet, N."""
    if type(forces) is np.ndarray and forces.dtype == np.float64 and forces.shape == (4,):
        lt, lh, rt, rh = v = forces.tolist()     # a sensor reading: no copy needed to check it
        if not all(map(math.isfinite, v)):
            _check_forces(forces)                # raises, with its message
    else:
        lt, lh, rt, rh = _check_forces(forces).tolist()   # Python floats: the same IEEE sums, faster
    return (lh + rh) - (lt + rt)
