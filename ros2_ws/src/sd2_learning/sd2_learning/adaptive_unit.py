"""The adaptive unit (AU): the paper's neural reinforcement mechanism.

Salatian, Yi & Zheng 1997, section 3.3, STEPS 0-11, eqs. (4)-(13). No ROS here:
the learning node and the batch runner both drive it with one `step()` call per
training step (one setpoint period). See docs/adaptive_unit.md for every choice
made where the paper is ambiguous.

Units: forces enter and leave in newtons; the paper's learning rates, eps and
z are in units of 0.1 N (`AUParams.force_unit_n`), so forces are converted to
those units once, on entry to `step()`. Angles are radians inside; `dq_deg`
is given in degrees (the paper's parameter) and converted once.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import asdict, dataclass, fields
from numbers import Real
from typing import Any, Collection, Mapping

import numpy as np

from sd2_common.fileio import atomic_write_text
from sd2_common.robot import N_JOINTS

N_JOINT_NEURONS = 3
"""Joint neurons per PP: j = 1 hip pitch pair, 2 left ankle pitch, 3 right ankle pitch."""

JOINT_NEURON_TO_JOINTS: dict[int, tuple[int, ...]] = {
    1: (0, 4),  # left and right hip pitch: one neuron, the same delta to both
    2: (2,),  # left ankle pitch
    3: (6,),  # right ankle pitch
}
"""Joint neuron number j (1..3) -> indices into the 8-joint vector."""

UD_DOWN = 0
UD_UP = 1
UD_SIGNALS = ("error", "df")
STATE_FORMAT = "sd2_adaptive_unit/1"

# Uniform selection noise, drawn every call in this order: yw(1..3), yv(h=0, 1).
_N_DRAWS = N_JOINT_NEURONS + 2


def _finite(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ValueError(f"{name} must be a real number, got {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {x}")
    return x


def _positive(name: str, value: Any) -> float:
    x = _finite(name, value)
    if x <= 0.0:
        raise ValueError(f"{name} must be > 0, got {x}")
    return x


@dataclass
class AUParams:
    """Adaptive-unit parameters; defaults are the paper's static-learning values."""

    c1: float = 0.025  # direction-neuron learning rate (per 0.1 N of z), eq. 12
    c2: float = 0.008  # joint-neuron learning rate (per 0.1 N of z), eq. 13
    dq_deg: float = 0.015  # deg, joint change per training step (pseudo-dynamic: 0.02)
    eps_units: float = 10.0  # STEP 2 tolerance in force units (10 x 0.1 N = 1 N)
    force_unit_n: float = 0.1  # N per paper force unit
    s1_threshold: float = 10.0  # S1: direction neurons stop learning at this value
    s2_threshold: float = 10.0  # S2: joint neurons stop learning at this value
    noise_amplitude: float = 1.0  # selection noise uniform on [-a, a], eqs. 7-8
    ud_signal: str = "error"  # 'error': sign of df_bal - df; 'df': sign of df (literal)
    # False (paper STEP 0 as read): a new PP drops df_old and the pending change. True: df_old
    # and the pending change are kept per PP, so a PP trained once per round (pseudo-dynamic,
    # driver pd_reward 'round') is rewarded by the next round's reading at the same PP.
    memory_per_pp: bool = False
    n_pp: int = 8  # primitive points per step

    def __post_init__(self) -> None:
        self.validate()

    def validate(self) -> None:
        for name in ("c1", "c2", "dq_deg", "eps_units", "force_unit_n",
                     "s1_threshold", "s2_threshold"):
            setattr(self, name, _positive(name, getattr(self, name)))
        a = _finite("noise_amplitude", self.noise_amplitude)
        if a < 0.0:
            raise ValueError(f"noise_amplitude must be >= 0, got {a}")
        self.noise_amplitude = a
        if not isinstance(self.memory_per_pp, (bool, np.bool_)):
            raise ValueError(f"memory_per_pp must be a bool, got {self.memory_per_pp!r}")
        self.memory_per_pp = bool(self.memory_per_pp)
        if self.ud_signal not in UD_SIGNALS:
            raise ValueError(f"ud_signal must be one of {UD_SIGNALS}, got {self.ud_signal!r}")
        if isinstance(self.n_pp, bool) or not isinstance(self.n_pp, (int, np.integer)):
            raise ValueError(f"n_pp must be an integer, got {self.n_pp!r}")
        if self.n_pp < 1:
            raise ValueError(f"n_pp must be >= 1, got {self.n_pp}")
        self.n_pp = int(self.n_pp)

    @property
    def dq_rad(self) -> float:
        return math.radians(self.dq_deg)

    @property
    def eps_n(self) -> float:
        return self.eps_units * self.force_unit_n

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "AUParams":
        if not isinstance(d, Mapping):
            raise ValueError(f"AUParams.from_dict needs a mapping, got {type(d).__name__}")
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"unknown AUParams field(s): {sorted(unknown)}")
        return cls(**dict(d))

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True, eq=False)
class Decision:
    """What one training step did. Forces in N, angles in rad."""

    training_step: int  # calls in this round, this one included (1-based)
    round: int  # training round, 1 = first
    pp: int
    df: float  # N, f_heel - f_toe as measured now (eq. 4)
    df_bal: float  # N, the level-ground value for this PP
    df_error: float  # N, df_bal - df (eq. 10, the paper's df_new)
    z: float  # N, reinforcement signal (eq. 11); 0 if no update this call
    z_units: float  # z in the paper's force unit (0.1 N by default)
    updated: bool  # STEP 10 was applied to the previous change's neurons
    ud: int  # 1 climbing up, 0 climbing down (eqs. 5-6)
    joint: int  # chosen joint neuron 1..3, 0 if no change
    direction: int  # +1, -1, or 0 if no change
    dq: float  # rad, size of the change made now (0 if none)
    delta: np.ndarray  # rad, shape (8,), this step's joint change
    converged: bool  # |df - df_bal| < eps (STEP 2)
    w: np.ndarray  # w(j, pp), j = 1..3, after this call
    v: np.ndarray  # v(ud, j, h, pp) for this pp, flat index (ud*3 + j-1)*2 + h
    joint_change: np.ndarray  # rad, shape (8,), accumulated at this PP this round

    def as_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for f in fields(self):
            val = getattr(self, f.name)
            out[f.name] = val.tolist() if isinstance(val, np.ndarray) else val
        return out


def _frozen(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass
class _Pending:
    """The change made by the previous call, waiting for its reward (STEP 9)."""

    pp: int
    ud: int
    jn: int  # 0-based joint-neuron index
    h: int  # 0 negative, 1 positive


class AdaptiveUnit:
    """Joint and direction neurons for every PP, trained by eqs. (9)-(13).

    w has shape (n_pp, 3), index [pp, j-1]; v has shape (n_pp, 2, 3, 2),
    index [pp, ud, j-1, h] with h = 0 the negative direction.
    """

    def __init__(self, params: AUParams | None = None, seed: int = 0) -> None:
        self.params = AUParams() if params is None else params
        if not isinstance(self.params, AUParams):
            raise ValueError(f"params must be AUParams, got {type(self.params).__name__}")
        self.params.validate()
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
        self.seed = int(seed)
        self._rng = np.random.Generator(np.random.PCG64(self.seed))
        n = self.params.n_pp
        # STEP 1: no previous learning -> all neuron values zero.
        self._w = np.zeros((n, N_JOINT_NEURONS))
        self._v = np.zeros((n, 2, N_JOINT_NEURONS, 2))
        self._round = 1
        self._ud = UD_UP  # used only until the signal is first non-zero
        self._reset_round_state()

    # ----------------------------------------------------------------- rounds
    def _reset_round_state(self) -> None:
        self._pending: _Pending | None = None
        self._old_error_u: float | None = None  # df_old (eq. 9), paper units
        self._last_pp: int | None = None
        self._kept: dict[int, tuple[_Pending | None, float | None]] = {}  # memory_per_pp: pp -> state
        self._steps = 0
        self._change = np.zeros((self.params.n_pp, N_JOINTS))

    def new_round(self) -> None:
        """Start a new round.

        Forget the pending change, df_old and the step counter and the
        round's accumulated changes; keep all neuron values.
        """
        self._round += 1
        self._reset_round_state()

    # ------------------------------------------------------------- accessors
    @property
    def w(self) -> np.ndarray:
        return self._w.copy()

    @property
    def v(self) -> np.ndarray:
        return self._v.copy()

    @property
    def round(self) -> int:
        return self._round

    @property
    def training_step(self) -> int:
        return self._steps

    @property
    def accumulated_change(self) -> np.ndarray:
        """rad, shape (n_pp, 8): joint changes made at each PP in this round."""
        return self._change.copy()

    def joint_change(self, pp: int) -> np.ndarray:
        """rad, shape (8,): joint changes made at `pp` in this round."""
        return self._change[self._check_pp(pp)].copy()

    # ------------------------------------------------------------------ step
    def _check_pp(self, pp: Any) -> int:
        if isinstance(pp, bool) or not isinstance(pp, (int, np.integer)):
            raise ValueError(f"pp must be an integer, got {pp!r}")
        if not 0 <= pp < self.params.n_pp:
            raise ValueError(f"pp must be in 0..{self.params.n_pp - 1}, got {pp}")
        return int(pp)

    @staticmethod
    def _check_disabled(disabled: Collection[int]) -> frozenset[int]:
        try:
            out = frozenset(int(j) for j in disabled)
        except (TypeError, ValueError):
            raise ValueError(f"disabled must be a collection of joint neurons 1..3, got {disabled!r}")
        bad = out - set(JOINT_NEURON_TO_JOINTS)
        if bad:
            raise ValueError(f"disabled joint neurons must be in 1..3, got {sorted(bad)}")
        if len(out) == N_JOINT_NEURONS:
            raise ValueError("disabled leaves no joint neuron to choose")
        return out

    def _ud_from(self, df_u: float, error_u: float) -> int:
        # eqs. 5-6: ud = 0 if signal > 0, 1 if signal < 0; keep the last ud at 0.
        signal = error_u if self.params.ud_signal == "error" else df_u
        if signal > 0.0:
            self._ud = UD_DOWN
        elif signal < 0.0:
            self._ud = UD_UP
        return self._ud

    def _reward(self, p: _Pending, error_u: float, z_u: float) -> None:
        """STEP 10, eqs. 12-13.

        s = 1 below the threshold, 0 from it on, so a saturated neuron is
        neither rewarded nor penalised again.
        """
        c = self.params
        s1 = 1.0 if self._v[p.pp, p.ud, p.jn, p.h] < c.s1_threshold else 0.0
        s2 = 1.0 if self._w[p.pp, p.jn] < c.s2_threshold else 0.0
        self._v[p.pp, p.ud, p.jn, p.h] += c.c1 * np.sign(s1 * error_u) * z_u
        self._w[p.pp, p.jn] += c.c2 * np.sign(s2 * error_u) * z_u

    def step(self, df: float, df_bal: float, pp: int,
             disabled: Collection[int] = ()) -> Decision:
        """Make one training step at `pp`; return what was done.

        `df` (N, eq. 4) is the force difference measured after the previous
        step's change.
        """
        df = _finite("df", df)
        df_bal = _finite("df_bal", df_bal)
        pp = self._check_pp(pp)
        off = self._check_disabled(disabled)
        c = self.params
        unit = c.force_unit_n

        if pp != self._last_pp:
            if c.memory_per_pp:     # STEP 0, per PP: this PP's own df_old and pending change
                if self._last_pp is not None:
                    self._kept[self._last_pp] = (self._pending, self._old_error_u)
                self._pending, self._old_error_u = self._kept.pop(pp, (None, None))
            else:                   # STEP 0: a new PP has no df_old and no pending change
                self._pending = None
                self._old_error_u = None
        self._last_pp = pp
        self._steps += 1

        # STEP 9: the reward for the previous change, now that its effect is seen.
        df_u, error_u = df / unit, (df_bal - df) / unit  # eq. 10: df_new
        z_u = 0.0
        updated = False
        if self._pending is not None and self._old_error_u is not None:
            z_u = self._old_error_u - error_u  # eq. 11 with df_old = previous df_new (eq. 9)
            self._reward(self._pending, error_u, z_u)
            updated = True
        self._old_error_u = error_u
        self._pending = None

        ud = self._ud_from(df_u, error_u)
        # Fixed draw order every call, so the stream depends only on the call count.
        noise = self._rng.uniform(-c.noise_amplitude, c.noise_amplitude, _N_DRAWS)

        delta = np.zeros(N_JOINTS)
        converged = abs(error_u) < c.eps_units  # STEP 2
        joint = direction = 0
        dq = 0.0
        if not converged:
            yw = self._w[pp] + noise[:N_JOINT_NEURONS]  # eq. 7
            for j in off:
                yw[j - 1] = -np.inf
            jn = int(np.argmax(yw))  # STEP 5
            yv = self._v[pp, ud, jn] + noise[N_JOINT_NEURONS:]  # eq. 8
            h = int(np.argmax(yv))  # STEP 7
            joint, direction, dq = jn + 1, (1 if h == 1 else -1), c.dq_rad
            delta[list(JOINT_NEURON_TO_JOINTS[joint])] = direction * dq  # STEP 8
            self._change[pp] += delta
            self._pending = _Pending(pp=pp, ud=ud, jn=jn, h=h)

        return Decision(
            training_step=self._steps, round=self._round, pp=pp, df=df, df_bal=df_bal,
            df_error=df_bal - df, z=z_u * unit, z_units=z_u, updated=updated, ud=ud,
            joint=joint, direction=direction, dq=dq, delta=_frozen(delta),
            converged=converged, w=_frozen(self._w[pp]), v=_frozen(self._v[pp].reshape(-1)),
            joint_change=_frozen(self._change[pp]))

    # ------------------------------------------------------------ persistence
    def state_dict(self) -> dict[str, Any]:
        """Return neuron values, params, seed and round as a dict.

        Not the RNG state or the within-round state: a loaded unit starts a
        fresh round.
        """
        return {
            "format": STATE_FORMAT,
            "params": self.params.to_dict(),
            "seed": self.seed,
            "round": self._round,
            "w": self._w.tolist(),
            "v": self._v.tolist(),
        }

    def load_state_dict(self, d: Mapping[str, Any]) -> None:
        """Restore neuron values and round into this unit.

        Its params, seed and RNG stay (so trained neurons can be reused with,
        e.g., another dq). Starts a fresh round state.
        """
        if not isinstance(d, Mapping) or d.get("format") != STATE_FORMAT:
            raise ValueError(f"not an adaptive-unit state (format {STATE_FORMAT!r} expected)")
        n = self.params.n_pp
        w = np.asarray(d["w"], dtype=float)
        v = np.asarray(d["v"], dtype=float)
        if w.shape != (n, N_JOINT_NEURONS) or v.shape != (n, 2, N_JOINT_NEURONS, 2):
            raise ValueError(
                f"state has w {w.shape}, v {v.shape}; this unit needs n_pp={n}: "
                f"w {(n, N_JOINT_NEURONS)}, v {(n, 2, N_JOINT_NEURONS, 2)}")
        if not (np.all(np.isfinite(w)) and np.all(np.isfinite(v))):
            raise ValueError("state has non-finite neuron values")
        rnd = d.get("round", 1)
        if isinstance(rnd, bool) or not isinstance(rnd, int) or rnd < 1:
            raise ValueError(f"state round must be an integer >= 1, got {rnd!r}")
        self._w, self._v, self._round = w.copy(), v.copy(), rnd
        self._reset_round_state()

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the state as JSON atomically.

        Temp file in the same folder, fsync, os.replace: a reader never sees a
        half-written file.
        """
        atomic_write_text(path, json.dumps(self.state_dict(), indent=1))

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> "AdaptiveUnit":
        """Create a unit with the file's params, seed, round and neuron values."""
        d = cls.read_state(path)
        unit = cls(AUParams.from_dict(d["params"]), seed=d["seed"])
        unit.load_state_dict(d)
        return unit

    def load_neurons(self, path: str | os.PathLike[str]) -> None:
        """Load the file's neuron values into this unit (same n_pp required)."""
        self.load_state_dict(self.read_state(path))

    @staticmethod
    def read_state(path: str | os.PathLike[str]) -> dict[str, Any]:
        """Return a state file's dict (checked to be an adaptive-unit state), extra keys included."""
        with open(path, encoding="utf-8") as f:
            try:
                d = json.load(f)
            except json.JSONDecodeError as e:
                raise ValueError(f"{os.fspath(path)}: not valid JSON ({e})") from e
        if not isinstance(d, dict) or d.get("format") != STATE_FORMAT:
            raise ValueError(f"{os.fspath(path)}: not an adaptive-unit state file")
        return d
