"""The static gait of 8 primitive points (paper section 2.2), the gait library and the walker.

A step has 8 phases; phase k (1..8) moves linearly in joint space from
PP(k-1) to PP(k mod 8); ``pps[k]`` is PP k, PP0 ends phase 8. Joint order and
signs are those of docs/conventions.md. ``GaitLibrary`` stores gaits by name
and reads and writes their file; ``GaitWalker`` walks one of them (phase,
setpoints, holds, corrections). No ROS here: the batch runner and the
gait-memory node share this code.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence, Union

import numpy as np
import yaml

from sd2_common.arrays import checked_array as _vector
from sd2_common.fileio import atomic_write_text, nan_to_none, none_to_nan
from sd2_common.robot import JOINT_NAMES, N_JOINTS

from .cog import pp_to_phase

# libyaml's parser when PyYAML has it (the same Python objects, ~10x faster:
# a gait file with its df_bal trace took 0.3 s to parse in pure Python, twice
# per episode and once per node start).
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(text_or_stream) -> Any:
    """yaml.safe_load, with libyaml when available."""
    return yaml.load(text_or_stream, Loader=_YAML_LOADER)  # noqa: S506 - a safe loader


N_PPS = 8
ROLL_JOINTS = (1, 3, 5, 7)
SWING_LEGS = ("none", "left", "right")
# Phases 1..8: the right leg swings in phases 2-3, the left in 6-7 (Fig. 4).
DEFAULT_SWING_LEG: tuple[str, ...] = ("none", "right", "right", "none", "none", "left", "left", "none")
CORRECTION_MODES = ("static", "pseudo_dynamic")
PD_STORES = ("pp", "hold_blend")
# hold_blend holds the hip pitch pair only: a stance-ankle correction held in from the preceding
# phase would act during double support and fight the closed chain of the two legs (measured: the
# robot fell in E6's second learning round); ankle corrections go into the PP as under 'pp'.
HOLD_BLEND_JOINTS = (0, 4)

ArrayLike = Union[Sequence[float], np.ndarray]


def _check_int(value: Any, lo: int, hi: int, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not lo <= value <= hi:
        raise ValueError(f"{name} must be an int in {lo}..{hi}, got {value!r}")
    return int(value)


def mirror_pp(q: ArrayLike) -> np.ndarray:
    """Mirror a posture left<->right: swap the leg 4-vectors, keep pitch, negate roll."""
    q = _vector(q, (N_JOINTS,), "q")
    m = np.concatenate([q[4:], q[:4]])
    m[list(ROLL_JOINTS)] *= -1.0
    return m


STANCE_ANKLE = {"left": 6, "right": 2}   # swing leg -> ankle pitch of the other (stance) leg


def stance_ankle(swing_leg: Sequence[str], pp: int) -> Optional[int]:
    """Joint index of the stance ankle pitch at a single-support PP, None in double support.

    Single support: a leg swings in the phase that ends at pp and in the next.
    """
    phase = pp if pp else 8
    a, b = swing_leg[phase - 1], swing_leg[phase % 8]
    return STANCE_ANKLE[a] if a != "none" and a == b else None


ANKLE_PITCH = {"left": 2, "right": 6}


def foot_down_until(swing_leg: Sequence[str], foot: str, src_pp: int, dst_pp: int) -> bool:
    """Tell whether the foot is on the ground at PP src_pp and does not swing until PP dst_pp.

    I.e. in no phase from there on to PP dst_pp (walking order).
    """
    phase = src_pp if src_pp else 8
    if swing_leg[phase - 1] == foot and swing_leg[phase % 8] == foot:
        return False                       # in the air at src_pp
    for m in range(1, (dst_pp - src_pp) % 8 + 1):
        pp = (src_pp + m) % 8
        if swing_leg[(pp if pp else 8) - 1] == foot:
            return False
    return True


def prior_correction(correction: ArrayLike, src_pp: int, dst_pp: int,
                     swing_leg: Sequence[str] = DEFAULT_SWING_LEG,
                     parallel_swing_sole: bool = False, parallel_min: float = 0.0) -> np.ndarray:
    """Return the correction an untrained PP ``dst_pp`` starts from.

    Given the one learned at ``src_pp`` (rad, (8,)):

    - the hip pitch pair as is (the torso lean a slope needs is about the same
      at every PP);
    - a foot's ankle pitch change as is while that foot stays on the ground
      from src_pp to dst_pp (its sole keeps its attitude on the surface: the
      touch-down reflex's and the stance ankle's changes);
    - at a mirrored single-support PP (PP2 <-> PP6) the stance ankle's change
      onto the other stance ankle;
    - with parallel_swing_sole (off by default: measured worse, docs/climb.md
      "The swing sole"), a foot that swung in between: the ankle pitch of the
      foot that stayed down (both hips share the hip pair's change, so the
      swing sole stays parallel to the stance sole, as on level ground, and
      lands flat on the surface the stance foot stands on; at its level angle
      the toe of a swing foot over a rising slope hangs lower by L tan(slope):
      +7 deg, step 3, the toe dragged on the slope in phase 6 and the robot
      fell, docs/climb.md);
      With ``parallel_min`` (rad) > 0 only where that change is at least
      parallel_min in size: a stance foot turned by the slope it stands on,
      not by a level landing's small turns (docs/climb.md "The swing sole on
      a slope only");
    - nothing else (without parallel_swing_sole a foot that swung in between
      starts from its level angle).
    """
    c = _vector(correction, (N_JOINTS,), "correction")
    out = np.zeros(N_JOINTS)
    out[0], out[4] = c[0], c[4]
    down = {foot: foot_down_until(swing_leg, foot, src_pp, dst_pp) for foot in ANKLE_PITCH}
    for foot, j in ANKLE_PITCH.items():
        if down[foot]:
            out[j] = c[j]
    a, b = stance_ankle(swing_leg, src_pp), stance_ankle(swing_leg, dst_pp)
    if a is not None and b is not None and a != b:
        out[b] = c[a]
    if parallel_swing_sole:
        for foot, other in (("left", "right"), ("right", "left")):
            if not down[foot] and down[other] and abs(out[ANKLE_PITCH[other]]) >= parallel_min:
                out[ANKLE_PITCH[foot]] = out[ANKLE_PITCH[other]]
    return out


def interpolate(start: np.ndarray, target: np.ndarray, index: int, n: int) -> np.ndarray:
    """Setpoint ``index`` (0..n-1) of a phase: start + (index+1)/n * (target - start).

    Written as (1-w)*start + w*target so that index n-1 (w = 1) lands exactly
    on ``target``, bit for bit.
    """
    w = (index + 1) / n
    return (1.0 - w) * start + w * target


def table_rows(a: Optional[np.ndarray], digits: Optional[int] = None) -> Optional[list]:
    """Return a per-setpoint table (8, n) as lists, NaN as None and an all-NaN row as None (YAML/JSON).

    digits: round every value to that many decimals (the gait files' precision).
    """
    if a is None:
        return None
    rows = [None if np.all(np.isnan(row)) else nan_to_none(row) for row in a]
    if digits is None:
        return rows
    return [None if row is None else [None if v is None else round(v, digits) for v in row] for row in rows]


def _unrows(rows: Optional[list], n: int) -> Optional[np.ndarray]:
    """Return the table table_rows wrote (n setpoints per row), or None."""
    if rows is None:
        return None
    return np.array([np.full(n, np.nan) if row is None else none_to_nan(row) for row in rows], dtype=float)


@dataclass(eq=False)
class Gait:
    """One gait: 8 PPs plus what is known about it.

    ``df_bal`` (N, per PP) and ``x_over_l_design`` may hold NaN for PPs not
    recorded yet. ``df_bal_trace`` (N, shape (8, setpoints_per_phase), row k =
    phase k+1) is the optional level-ground df at every setpoint, for
    learning that compares against the level walk along a phase. ``slope_deg``
    is NaN when unknown (the designed level gait uses 0.0 or NaN as its
    designer sees fit).
    """

    name: str
    pps: np.ndarray
    setpoints_per_phase: int = 250
    slope_deg: float = math.nan
    learned: bool = False
    df_bal: Optional[np.ndarray] = None
    x_over_l_design: Optional[np.ndarray] = None
    swing_leg: tuple[str, ...] = DEFAULT_SWING_LEG
    notes: str = ""
    df_bal_trace: Optional[np.ndarray] = None
    x_over_l_level: Optional[np.ndarray] = None   # X/L (eqs. 1-3) per PP measured on level ground: the SU's reference
    support_margin_level_m: Optional[np.ndarray] = None  # m, ground-truth support margin per PP on level ground
    # N, shape (8, setpoints_per_phase), row k = phase k+1: the landing foot's toe minus heel gauge on level
    # ground at every setpoint of a landing phase and the phase after it (mean, and its standard deviation
    # over steps and neighbouring setpoints); NaN in the other phases. The climb's landing-ankle rule
    # acts only outside this level band (scripts/record_level_reference.py, docs/climb.md).
    landing_df_level: Optional[np.ndarray] = None
    landing_df_spread: Optional[np.ndarray] = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"gait name must be a non-empty string, got {self.name!r}")
        self.pps = _vector(self.pps, (N_PPS, N_JOINTS), f"gait {self.name!r} pps")
        # Two halves are needed for the pseudo-dynamic fade.
        self.setpoints_per_phase = _check_int(self.setpoints_per_phase, 2, 65535, "setpoints_per_phase")
        self.slope_deg = float(self.slope_deg)
        if math.isinf(self.slope_deg):
            raise ValueError(f"slope_deg must be finite or NaN, got {self.slope_deg}")
        if not isinstance(self.learned, (bool, np.bool_)):
            raise ValueError(f"learned must be a bool, got {self.learned!r}")
        self.learned = bool(self.learned)
        if self.df_bal is not None:
            self.df_bal = _vector(self.df_bal, (N_PPS,), "df_bal", allow_nan=True)
        if self.x_over_l_design is not None:
            self.x_over_l_design = _vector(self.x_over_l_design, (N_PPS,), "x_over_l_design", allow_nan=True)
        for name in ("x_over_l_level", "support_margin_level_m"):
            if getattr(self, name) is not None:
                setattr(self, name, _vector(getattr(self, name), (N_PPS,), name, allow_nan=True))
        for name in ("df_bal_trace", "landing_df_level", "landing_df_spread"):
            if getattr(self, name) is not None:
                setattr(self, name, _vector(getattr(self, name), (N_PPS, self.setpoints_per_phase),
                                            name, allow_nan=True))
        if (self.landing_df_level is None) != (self.landing_df_spread is None):
            raise ValueError("landing_df_level and landing_df_spread go together (scripts/record_level_reference.py)")
        legs = tuple(self.swing_leg)
        if len(legs) != 8 or any(leg not in SWING_LEGS for leg in legs):
            raise ValueError(f"swing_leg must be 8 entries from {SWING_LEGS}, got {self.swing_leg!r}")
        self.swing_leg = legs
        if not isinstance(self.notes, str):
            raise ValueError("notes must be a string")

    @classmethod
    def from_half(cls, name: str, first_half: ArrayLike, **kwargs: Any) -> "Gait":
        """Build PP4-7 as the mirror images of PP0-3 (the second half-step)."""
        half = _vector(first_half, (4, N_JOINTS), "first_half")
        pps = np.vstack([half, np.array([mirror_pp(q) for q in half])])
        return cls(name=name, pps=pps, **kwargs)

    def setpoint(self, phase: int, index: int) -> np.ndarray:
        """Setpoint ``index`` (0..n-1) of ``phase`` (1..8), linear from PP(phase-1) to PP(phase)."""
        phase = _check_int(phase, 1, 8, "phase")
        index = _check_int(index, 0, self.setpoints_per_phase - 1, "index")
        return interpolate(self.pps[phase - 1], self.pps[phase % 8], index, self.setpoints_per_phase)

    def copy(self) -> "Gait":
        # replace() runs __post_init__, whose checks copy every array: the same values as the
        # to_dict/from_dict round trip, without its 2000-value trace through lists (8 ms a copy).
        return replace(self)

    def equals(self, other: "Gait") -> bool:
        """Exact equality, NaN == NaN."""
        return self.to_dict() == other.to_dict()

    def to_dict(self) -> dict[str, Any]:
        """YAML/JSON-friendly dict; radians are authoritative, ``pps_deg`` is a view."""
        d = self._to_dict()
        for k in ("x_over_l_level", "support_margin_level_m", "landing_df_level_n", "landing_df_spread_n"):
            if d[k] is None:
                del d[k]      # recorded separately (scripts/record_level_reference.py)
        return d

    def _to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "joint_names": list(JOINT_NAMES),
            "pps_rad": self.pps.tolist(),
            "pps_deg": np.degrees(self.pps).tolist(),
            "setpoints_per_phase": self.setpoints_per_phase,
            "slope_deg": None if math.isnan(self.slope_deg) else self.slope_deg,
            "learned": self.learned,
            "df_bal_n": nan_to_none(self.df_bal),
            "x_over_l_design": nan_to_none(self.x_over_l_design),
            "swing_leg": list(self.swing_leg),
            "notes": self.notes,
            "df_bal_trace_n": table_rows(self.df_bal_trace),
            "x_over_l_level": nan_to_none(self.x_over_l_level),
            "support_margin_level_m": nan_to_none(self.support_margin_level_m),
            "landing_df_level_n": table_rows(self.landing_df_level),
            "landing_df_spread_n": table_rows(self.landing_df_spread),
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "Gait":
        """Inverse of to_dict.

        Accepts ``pps_deg`` alone (hand-written files); if both are given they must
        agree, so an edit to one is never silently lost.
        """
        names = d.get("joint_names")
        if names is not None and tuple(names) != JOINT_NAMES:
            raise ValueError(f"joint_names {names} differ from the project order {JOINT_NAMES}")
        if "pps_rad" in d:
            pps = _vector(d["pps_rad"], (N_PPS, N_JOINTS), "pps_rad")
            if d.get("pps_deg") is not None:
                deg = _vector(d["pps_deg"], (N_PPS, N_JOINTS), "pps_deg")
                if not np.allclose(np.radians(deg), pps, rtol=0.0, atol=1e-9):
                    raise ValueError("pps_rad and pps_deg disagree: edit one and delete the other")
        elif "pps_deg" in d:
            pps = np.radians(_vector(d["pps_deg"], (N_PPS, N_JOINTS), "pps_deg"))
        else:
            raise ValueError("gait dict needs pps_rad or pps_deg")
        slope = d.get("slope_deg")
        n = d.get("setpoints_per_phase", 250)
        return cls(
            name=d["name"],
            pps=pps,
            setpoints_per_phase=n,
            slope_deg=math.nan if slope is None else slope,
            learned=d.get("learned", False),
            df_bal=none_to_nan(d.get("df_bal_n")),
            x_over_l_design=none_to_nan(d.get("x_over_l_design")),
            swing_leg=tuple(d.get("swing_leg", DEFAULT_SWING_LEG)),
            notes=d.get("notes", ""),
            df_bal_trace=_unrows(d.get("df_bal_trace_n"), n),
            x_over_l_level=none_to_nan(d.get("x_over_l_level")),
            support_margin_level_m=none_to_nan(d.get("support_margin_level_m")),
            landing_df_level=_unrows(d.get("landing_df_level_n"), n),
            landing_df_spread=_unrows(d.get("landing_df_spread_n"), n),
        )


@dataclass(frozen=True)
class GaitStateData:
    """Where the emitted setpoint sits in the gait (fields of sd2_msgs/GaitState)."""

    pp: int  # 0..7, the PP the phase moves towards (= phase mod 8); the held PP when holding
    phase: int  # 1..8
    setpoint_index: int  # 0..setpoints_per_phase-1
    setpoints_per_phase: int
    step_count: int  # complete steps including this setpoint (increments at the last setpoint of phase 8)
    gait_id: str
    learned: bool
    gait_slope_deg: float
    holding: bool


# Hold/release requests of the sensor unit (= sd2_msgs/PPCorrection REQUEST_*).
REQUEST_NONE, REQUEST_HOLD, REQUEST_RELEASE = 0, 1, 2


@dataclass
class WalkerConfig:
    """How a GaitWalker walks: where it stops and holds (static learning), and the climb's prior."""

    hold_pp: int = -1            # -1: walk; 0..7: stop at this PP and hold it (static learning)
    hold_after_steps: int = 0    # complete steps walked before the PP is held
    hold_from_start: bool = False  # hold hold_pp from the first setpoint (robot placed in that posture)
    untrained_prior: bool = True  # climb: an untrained PP starts from the last trained PP's correction
    # pseudo-dynamic: where a phase's accumulated offset goes (advance() has the formulas).
    # 'pp' (paper literal): into PP k, which the next round reaches by linear interpolation, so
    # during the first half of phase k (the learning window) it acts with weight < 50 %.
    # 'hold_blend': the hip pair's part into a correction C_k held in full over the first half of
    # phase k next round and blended linearly into C_{k+1} over the second half (ankles as 'pp').
    pd_store: str = "pp"
    parallel_swing_sole: bool = False  # climb's prior: the swing ankle takes the stance ankle's change (measured
    #                                    worse over 10 seeds: docs/climb.md "The swing sole")
    parallel_swing_min_deg: float = 0.0  # with parallel_swing_sole: only where the stance ankle's change is at
    #                                      least this (deg): a foot on a slope, not a level landing's small turns

    def __post_init__(self) -> None:
        if self.pd_store not in PD_STORES:
            raise ValueError(f"pd_store must be one of {PD_STORES}, got {self.pd_store!r}")
        if not -1 <= int(self.hold_pp) <= 7:
            raise ValueError(f"hold_pp must be -1 (walk) or 0..7, got {self.hold_pp}")
        if int(self.hold_after_steps) < 0:
            raise ValueError("hold_after_steps must be >= 0")


@dataclass
class GaitMemoryConfig:
    """Settings of the GaitMemory compatibility wrapper (library tolerance and the walker's prior)."""

    slope_tol_deg: float = 0.5  # GaitLibrary.nearest: a learned gait within this of the slope is used
    untrained_prior: bool = True  # climb: an untrained PP starts from the last trained PP's correction
    pd_store: str = "pp"          # WalkerConfig.pd_store


@dataclass
class _CorrectionCounts:
    accepted: int = 0
    rejected: dict[str, int] = field(default_factory=dict)

    def reject(self, reason: str) -> bool:
        self.rejected[reason] = self.rejected.get(reason, 0) + 1
        return False


class GaitLibrary:
    """The paper's gait memory as storage: gaits by name, and their file.

    One designed level gait and learned gaits keyed by the slope they were
    learned on (paper, end of section 3.3); every gait has the same number of
    setpoints per phase. ``get`` hands out copies, ``store`` keeps a copy: a
    walk never changes a stored gait behind the library's back.
    """

    def __init__(self, level_gait: Gait, learned_gaits: Iterable[Gait] = (), slope_tol_deg: float = 0.5) -> None:
        if not math.isfinite(slope_tol_deg) or slope_tol_deg < 0.0:
            raise ValueError(f"slope_tol_deg must be finite and >= 0, got {slope_tol_deg}")
        if level_gait.learned:
            raise ValueError(f"level gait {level_gait.name!r} is marked learned; it must be the designed gait")
        self.slope_tol_deg = float(slope_tol_deg)
        self._n = level_gait.setpoints_per_phase
        self._gaits: dict[str, Gait] = {}
        self.level_name = level_gait.name
        self._put(level_gait)
        for g in learned_gaits:
            if g.name in self._gaits:
                raise ValueError(f"duplicate gait name {g.name!r}")
            self.store(g)

    def _put(self, gait: Gait) -> None:
        if gait.setpoints_per_phase != self._n:
            raise ValueError(
                f"gait {gait.name!r} has {gait.setpoints_per_phase} setpoints per phase, memory uses {self._n}"
            )
        self._gaits[gait.name] = gait.copy()

    def store(self, gait: Gait) -> None:
        """Keep a copy of a learned gait, replacing a stored one of the same name."""
        if not gait.learned or math.isnan(gait.slope_deg):
            raise ValueError(f"gait {gait.name!r}: learned gaits need learned=True and a slope_deg")
        if gait.name == self.level_name:
            raise ValueError("a learned gait cannot replace the level gait")
        self._put(gait)

    def store_learned_from(self, other: "GaitLibrary") -> None:
        """Store every learned gait of ``other`` (e.g. a learned_gaits_file) here."""
        for name in other.gait_names:
            g = other.get(name)
            if g.learned:
                self.store(g)

    @property
    def setpoints_per_phase(self) -> int:
        return self._n

    @property
    def gait_names(self) -> list[str]:
        return list(self._gaits)

    def get(self, name: str) -> Gait:
        """Return a copy of a stored gait."""
        if name not in self._gaits:
            raise ValueError(f"no gait named {name!r}; have {self.gait_names}")
        return self._gaits[name].copy()

    @property
    def level_gait(self) -> Gait:
        return self.get(self.level_name)

    @property
    def df_bal(self) -> Optional[np.ndarray]:
        """Level-ground df per PP (N), NaN where not recorded; None if never recorded."""
        d = self._gaits[self.level_name].df_bal
        return None if d is None else d.copy()

    def nearest(self, slope_deg: float, tol_deg: Optional[float] = None) -> str:
        """Name the learned gait nearest to ``slope_deg`` if within tol, else the level gait.

        Paper, end of section 3.3; tol defaults to ``slope_tol_deg``.
        """
        if not math.isfinite(slope_deg):
            raise ValueError(f"slope_deg must be finite, got {slope_deg}")
        tol = self.slope_tol_deg if tol_deg is None else tol_deg
        if not math.isfinite(tol) or tol < 0.0:
            raise ValueError(f"tol_deg must be finite and >= 0, got {tol}")
        best, best_err = self.level_name, math.inf
        for g in self._gaits.values():
            if g.learned and abs(g.slope_deg - slope_deg) <= tol and abs(g.slope_deg - slope_deg) < best_err:
                best, best_err = g.name, abs(g.slope_deg - slope_deg)
        return best

    def record_df_bal(self, pp: int, df: Union[float, ArrayLike]) -> float:
        """Store the mean of the level-ground df samples for ``pp`` into the level gait; return it."""
        pp = _check_int(pp, 0, 7, "pp")
        samples = np.atleast_1d(np.asarray(df, dtype=float))
        if samples.ndim != 1 or samples.size == 0 or not np.all(np.isfinite(samples)):
            raise ValueError(f"df must be a finite number or a non-empty 1-D list of them, got {df!r}")
        mean = float(samples.mean())
        g = self._gaits[self.level_name]
        if g.df_bal is None:
            g.df_bal = np.full(N_PPS, math.nan)
        g.df_bal[pp] = mean
        return mean

    # -- persistence ----------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        return {
            "format": "sd2_gait_memory",
            "version": 1,
            "level_gait": self.level_name,
            "slope_tol_deg": self.slope_tol_deg,
            "gaits": [g.to_dict() for g in self._gaits.values()],
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "GaitLibrary":
        if d.get("format") != "sd2_gait_memory" or d.get("version") != 1:
            raise ValueError(f"not an sd2_gait_memory version 1 document: {d.get('format')!r} {d.get('version')!r}")
        gaits = [Gait.from_dict(g) for g in d["gaits"]]
        level = [g for g in gaits if g.name == d["level_gait"]]
        if len(level) != 1:
            raise ValueError(f"level gait {d['level_gait']!r} not found exactly once")
        others = [g for g in gaits if g.name != d["level_gait"]]
        return cls(level[0], others, float(d.get("slope_tol_deg", 0.5)))

    def save(self, path: Union[str, Path]) -> None:
        """Write YAML (.yaml/.yml) or JSON (.json) atomically (temp file + os.replace)."""
        path = Path(path)
        atomic_write_text(path, _dump(self.to_dict(), path))

    @classmethod
    def load(cls, path: Union[str, Path]) -> "GaitLibrary":
        path = Path(path)
        text = path.read_text(encoding="utf-8")
        data = json.loads(text) if _fmt(path) == "json" else load_yaml(text)
        return cls.from_dict(data)


class GaitWalker:
    """The walk through one gait of a GaitLibrary: phase, setpoints, holds and corrections.

    A working copy of the selected gait is walked and corrected; the
    library's copy changes only through ``store_learned``. One ``tick`` per
    setpoint: apply the adaptive unit's correction for t (if any), then
    emit the setpoint for t and its gait state, and hold ``config.hold_pp``
    once it has been reached (static learning).

    Position semantics: ``advance()`` emits the setpoint at the current
    position and then moves on. A correction applies from the next emitted
    setpoint (lockstep order: force reading at t -> correction for t ->
    setpoint for t).

    Each phase starts from the posture actually reached at the end of the
    previous phase. Without corrections that is PP(k-1) exactly; with a
    pseudo-dynamic correction stored into PP k at the end of phase k, phase
    k+1 still starts from the old PP k (reached because the offset faded to
    zero), so the joint trajectory never jumps; the stored PP takes effect
    from the next round on.
    """

    def __init__(self, library: GaitLibrary, config: Optional[WalkerConfig] = None,
                 gait: Optional[str] = None) -> None:
        """Walk stored gait ``gait`` (default: the level gait) from its PP0."""
        self.library = library
        self.config = config or WalkerConfig()
        self._n = library.setpoints_per_phase
        self._current_source = library.level_name if gait is None else gait
        self._current = library.get(self._current_source)
        self._base = self._current.pps.copy()
        self._pd_corr = np.zeros((N_PPS, N_JOINTS))   # pd_store 'hold_blend': C_k, rad
        self.counts = _CorrectionCounts()
        self.rejected = 0            # corrections and requests refused by tick/apply
        self.reset_walk()
        if self.config.hold_from_start and self.config.hold_pp >= 0:
            self.hold(self.config.hold_pp)

    # -- the gait walked --------------------------------------------------------
    @property
    def current_gait(self) -> Gait:
        """Return a copy of the working gait (with the corrections stored so far)."""
        return self._current.copy()

    def select(self, name: str, reset_walk: bool = False) -> None:
        """Walk with a copy of stored gait ``name``.

        The current phase continues from the posture reached; a pending
        pseudo-dynamic offset is dropped.
        """
        self._current = self.library.get(name)
        self._current_source = name
        self._base = self._current.pps.copy()
        self._offset[:] = 0.0
        self._pd_corr = np.zeros((N_PPS, N_JOINTS))
        if reset_walk:
            self.reset_walk()

    def select_for_slope(self, slope_deg: float, tol_deg: Optional[float] = None) -> str:
        """Walk with the library's gait for ``slope_deg`` (GaitLibrary.nearest); return its name."""
        best = self.library.nearest(slope_deg, tol_deg)
        self.select(best)
        return best

    def store_learned(self, slope_deg: float, name: Optional[str] = None) -> str:
        """Store the working gait in the library as a learned gait for ``slope_deg``; return its name.

        The stored corrections, not a pending offset; the walk goes on with it.
        """
        if not math.isfinite(slope_deg):
            raise ValueError(f"slope_deg must be finite, got {slope_deg}")
        name = name or f"slope_{slope_deg:+.1f}deg"
        if name == self.library.level_name:
            raise ValueError("a learned gait cannot replace the level gait")
        if np.any(self._pd_corr != 0.0):
            # hold_blend: PP k is reached with C_{k+1} added (the end of phase k's blend);
            # the stored gait interpolates between those PPs (the holds become ramps).
            self._current.pps += np.roll(self._pd_corr, -1, axis=0)
            self._pd_corr[:] = 0.0
        self._current.name = name
        self._current.learned = True
        self._current.slope_deg = float(slope_deg)
        self.library.store(self._current)
        self._current_source = name
        return name

    def record_df_bal(self, pp: int, df: Union[float, ArrayLike]) -> float:
        """Record level-ground df samples for ``pp`` in the library (GaitLibrary.record_df_bal); return the mean.

        The working copy gets it too if it is the level gait.
        """
        mean = self.library.record_df_bal(pp, df)
        if self._current_source == self.library.level_name:
            if self._current.df_bal is None:
                self._current.df_bal = np.full(N_PPS, math.nan)
            self._current.df_bal[pp] = mean
        return mean

    # -- the walk -----------------------------------------------------------
    @property
    def setpoints_per_phase(self) -> int:
        return self._n

    @property
    def phase(self) -> int:
        return self._phase

    @property
    def setpoint_index(self) -> int:
        return self._index

    @property
    def step_count(self) -> int:
        return self._step_count

    @property
    def holding(self) -> Optional[int]:
        """Return the held PP, or None while walking."""
        return self._hold_pp

    @property
    def offset(self) -> np.ndarray:
        """Return the pseudo-dynamic offset D of the current phase (rad)."""
        return self._offset.copy()

    @property
    def pd_corrections(self) -> np.ndarray:
        """Return the hold_blend corrections C_k (rad, (8 PPs, 8 joints)); zero under pd_store 'pp'."""
        return self._pd_corr.copy()

    def reset_walk(self) -> None:
        """Back to the home posture PP0: phase 1, index 0, no steps, walking."""
        self._phase = 1
        self._index = 0
        self._step_count = 0
        self._hold_pp: Optional[int] = None
        self._phase_start = self._current.pps[0].copy()
        self._offset = np.zeros(N_JOINTS)
        self._trained: set[int] = set()       # PPs released after a requested hold (climb)
        self._last_trained: Optional[int] = None

    def hold(self, pp: int) -> None:
        """Hold PP ``pp`` for static learning: every advance() emits it (with its static corrections).

        The setpoint jumps if the robot is not at PP pp; call it when PP pp
        has just been reached. A pending offset is dropped.
        """
        self._hold_pp = _check_int(pp, 0, 7, "pp")
        self._offset[:] = 0.0

    def release(self) -> None:
        """Resume walking with the phase after the held PP, from the held posture."""
        if self._hold_pp is None:
            return
        pp = self._hold_pp
        self._phase_start = self._current.pps[pp].copy()
        self._phase = pp_to_phase(pp) % 8 + 1
        self._index = 0
        self._hold_pp = None

    # -- hold/release on request (the sensor unit, climb) ---------------------
    @property
    def trained(self) -> list[int]:
        """Return the PPs trained in this walk (held and released on request), in PP order."""
        return sorted(self._trained)

    def correction(self, pp: int) -> np.ndarray:
        """Return PP pp of the working gait minus the gait the walk selected (rad, (8,))."""
        pp = _check_int(pp, 0, 7, "pp")
        return self._current.pps[pp] - self._base[pp]

    def request_hold(self, pp: int) -> bool:
        """Hold PP pp if it has just been emitted.

        (The next setpoint would be the first of the following phase.)
        Otherwise rejected and counted.
        """
        pp = _check_int(pp, 0, 7, "pp")
        if self._hold_pp is not None:
            return self.counts.reject("hold_while_holding")
        if self._index != 0 or self._phase != pp_to_phase(pp) % 8 + 1:
            return self.counts.reject("hold_pp_not_just_reached")
        self.hold(pp)
        return True

    def request_release(self, pp: int) -> bool:
        """PP pp is learned: walk on with it (and remember it as trained)."""
        pp = _check_int(pp, 0, 7, "pp")
        if self._hold_pp != pp:
            return self.counts.reject("release_not_holding_this_pp")
        self._trained.add(pp)
        self._last_trained = pp
        self.release()
        return True

    def _apply_prior(self, pp: int) -> None:
        """Before a phase moves towards an untrained PP: start it from the last trained PP's correction.

        (gait.prior_correction), else the linear motion
        from a corrected PP undoes the correction before anyone can look.
        """
        if not self.config.untrained_prior or self._last_trained is None or pp in self._trained:
            return
        src = self._last_trained
        self._current.pps[pp] = self._base[pp] + prior_correction(
            self.correction(src), src, pp, self._current.swing_leg, self.config.parallel_swing_sole,
            math.radians(self.config.parallel_swing_min_deg))

    def apply_correction(self, pp: int, delta: ArrayLike, mode: str = "static") -> bool:
        """Add an adaptive-unit joint change ``delta`` (8,) rad to PP ``pp``.

        static: accepted while holding PP pp (the PP, and so the held
        setpoint, moves by delta at once), or while walking in the phase that
        moves towards PP pp (the landing reflex of the climb's sensor unit: the
        rest of the phase heads for the changed PP; the PP becomes the source
        of the prior for the PPs after it, so the next phase does not undo the
        change).
        pseudo_dynamic: accepted only while walking, for the PP the current
        phase moves towards, during the first half of the phase (next setpoint
        index < n//2); accumulated into the offset D (see advance()).
        Returns False for a rejected correction and counts it in ``counts``.
        """
        pp = _check_int(pp, 0, 7, "pp")
        d = _vector(delta, (N_JOINTS,), "delta")
        if mode not in CORRECTION_MODES:
            raise ValueError(f"mode must be one of {CORRECTION_MODES}, got {mode!r}")
        if mode == "static":
            walking_to_pp = self._hold_pp is None and pp == self._phase % 8 and self._index > 0
            if self._hold_pp != pp and not walking_to_pp:
                return self.counts.reject("static_not_holding_this_pp")
            self._current.pps[pp] += d
            if walking_to_pp:
                self._last_trained = pp
        else:
            if self._hold_pp is not None:
                return self.counts.reject("pseudo_dynamic_while_holding")
            if pp != self._phase % 8:
                return self.counts.reject("pseudo_dynamic_wrong_pp")
            if self._index >= self._n // 2:
                return self.counts.reject("pseudo_dynamic_second_half")
            self._offset += d
        self.counts.accepted += 1
        return True

    def _state(self, pp: int, phase: int, index: int, holding: bool) -> GaitStateData:
        # Filled in without the frozen dataclass's __init__ (its object.__setattr__ per field):
        # the same fields, once per tick.
        s = object.__new__(GaitStateData)
        g = self._current
        s.__dict__.update(pp=pp, phase=phase, setpoint_index=index, setpoints_per_phase=self._n,
                          step_count=self._step_count, gait_id=g.name, learned=g.learned,
                          gait_slope_deg=g.slope_deg, holding=holding)
        return s

    def advance(self) -> tuple[np.ndarray, GaitStateData]:
        """Emit the next setpoint (8,) rad and its state, then move on.

        Walking, phase k, index i, n setpoints, h = n // 2::

            base = interpolate(start_k, PP_k, i, n)
            q    = base + D                                  i <  h
            q    = base + D * (1 - (i - h + 1) / (n - h))    i >= h  (exactly base at i = n-1)

        After index n-1, D is added to PP k of the working gait and cleared;
        after phase 8 the step count goes up by one.

        With ``pd_store: hold_blend`` the hip pitch pair's part of D goes into a
        correction C_k instead of PP k (HOLD_BLEND_JOINTS; b = (i - h + 1) / (n - h))::

            q    = base + C_k + D                            i <  h
            q    = base + (1 - b) (C_k + D) + b C_{k+1}      i >= h  (base + C_{k+1} at i = n-1)

        so next round the learning window of phase k sees all of C_k.
        """
        n = self._n
        if self._hold_pp is not None:
            pp = self._hold_pp
            return self._current.pps[pp].copy(), self._state(pp, pp_to_phase(pp), n - 1, True)
        phase, i = self._phase, self._index
        target_pp = phase % 8
        if i == 0:
            self._apply_prior(target_pp)
        base = interpolate(self._phase_start, self._current.pps[target_pp], i, n)
        h = n // 2
        if self.config.pd_store == "hold_blend":
            held = self._pd_corr[target_pp] + self._offset
            if i < h:
                q = base + held
            else:
                b = (i - h + 1) / (n - h)
                q = base + (1.0 - b) * held + b * self._pd_corr[(target_pp + 1) % 8]
        elif i < h:
            q = base + self._offset
        elif i < n - 1:
            q = base + self._offset * (1.0 - (i - h + 1) / (n - h))
        else:
            q = base.copy()
        if i == n - 1:
            if np.any(self._offset != 0.0):
                if self.config.pd_store == "hold_blend":
                    held = np.zeros(N_JOINTS)
                    held[list(HOLD_BLEND_JOINTS)] = self._offset[list(HOLD_BLEND_JOINTS)]
                    self._pd_corr[target_pp] += held
                    self._current.pps[target_pp] += self._offset - held
                else:
                    self._current.pps[target_pp] += self._offset
                self._offset[:] = 0.0
            self._phase_start = base
            self._index = 0
            self._phase = phase % 8 + 1
            if phase == 8:
                self._step_count += 1
        else:
            self._index = i + 1
        return q, self._state(target_pp, phase, i, False)

    # -- one tick: corrections, setpoint, scheduled hold ------------------------
    def apply(self, correction_pp: int = -1, delta: Optional[np.ndarray] = None,
              mode: str = "static", request: int = REQUEST_NONE, request_pp: int = -1) -> None:
        """Apply one correction of the adaptive unit for this tick.

        The joint change first (an all-zero delta means no change), then a
        hold/release request of the sensor unit (climb), both about the same
        held PP; a refusal is counted in ``rejected``.
        """
        if correction_pp >= 0 and delta is not None and np.any(np.asarray(delta) != 0.0):
            if not self.apply_correction(correction_pp, delta, mode):
                self.rejected += 1
        if request == REQUEST_HOLD:
            ok = self.request_hold(request_pp)
        elif request == REQUEST_RELEASE:
            ok = self.request_release(request_pp)
        elif request == REQUEST_NONE:
            ok = True
        else:
            ok = self.counts.reject("unknown_request")
        if not ok:
            self.rejected += 1

    def tick(self, correction_pp: int = -1, delta: Optional[np.ndarray] = None,
             mode: str = "static", request: int = REQUEST_NONE,
             request_pp: int = -1) -> tuple[np.ndarray, GaitStateData]:
        """Apply this tick's correction, emit its setpoint and gait state, hold ``config.hold_pp`` once reached."""
        self.apply(correction_pp, delta, mode, request, request_pp)
        q, gs = self.advance()
        c = self.config
        if (c.hold_pp >= 0 and self._hold_pp is None and not gs.holding
                and gs.phase == pp_to_phase(c.hold_pp)
                and gs.setpoint_index == gs.setpoints_per_phase - 1
                and gs.step_count >= c.hold_after_steps):
            # PP hold_pp has just been emitted: keep emitting it from now on.
            self.hold(c.hold_pp)
        return q, gs


def store_learned_gait(walker: GaitWalker, slope_deg: float, path: str) -> str:
    """Store the corrected gait under the slope it was learned on, in ``path``; say what was done.

    Paper, end of section 3.3: only when the slope is known and corrections
    were applied.
    """
    if not path or math.isnan(slope_deg) or walker.counts.accepted == 0:
        return "nothing to store (needs learned_gaits_file, a known slope_deg and applied corrections)"
    name = walker.store_learned(slope_deg)
    walker.library.save(path)
    return f"stored gait '{name}' in {path}"


class GaitMemory(GaitWalker):
    """A walker over its own library, built as the former GaitMemory was.

    Kept so that code written against the combined class (the climb work)
    keeps working; new code builds a GaitLibrary and a GaitWalker.
    """

    def __init__(self, level_gait: Gait, learned_gaits: Iterable[Gait] = (),
                 config: Optional[GaitMemoryConfig] = None) -> None:
        """Store ``level_gait`` and ``learned_gaits`` in a new library and walk the level gait."""
        config = config or GaitMemoryConfig()
        super().__init__(GaitLibrary(level_gait, learned_gaits, config.slope_tol_deg),
                         WalkerConfig(untrained_prior=config.untrained_prior, pd_store=config.pd_store))


def _fmt(path: Path) -> str:
    suffix = path.suffix.lower()
    if suffix == ".json":
        return "json"
    if suffix in (".yaml", ".yml"):
        return "yaml"
    raise ValueError(f"gait memory file must end in .yaml, .yml or .json, got {path.name!r}")


def _dump(data: dict[str, Any], path: Path) -> str:
    if _fmt(path) == "json":
        return json.dumps(data, indent=1, allow_nan=False) + "\n"
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=120)
