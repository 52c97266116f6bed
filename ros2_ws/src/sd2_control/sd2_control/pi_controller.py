"""Per-joint PI position controller (paper: PI control of the 8 joints).

Modelled on ros-controls/control_toolbox ``Pid::compute_command``: output
clamp, back-calculation or conditional-integration anti-windup, and a clamp on
the integral term's contribution. No ROS here: the batch runner and the ROS
node call this same class, so their commands are bit-identical.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Optional, Sequence, Union

import numpy as np

ArrayLike = Union[float, Sequence[float], np.ndarray]

ANTIWINDUP_STRATEGIES = ("back_calculation", "conditional_integration", "none")


def _per_joint(value: ArrayLike, n: int, name: str) -> np.ndarray:
    """Broadcast a scalar or an n-vector to a float (n,) array; reject NaN/inf."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"{name} must be a scalar or have shape ({n},), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr.tolist()}")
    return arr.copy()


class PIController:
    """Independent discrete PI loops, one per joint.

    Exact discrete law, per joint, for a call ``compute(r, y, dt)`` at step k
    (``I`` is the integral term, in command units, starting at 0)::

        e_k = r_k - y_k
        v_k = p * e_k + I_k                          # unsaturated command
        u_k = clip(v_k, u_min, u_max)                # returned command
        back_calculation:        I' = I_k + dt * (i * e_k + (u_k - v_k) / T_t)
        conditional_integration: I' = I_k            if u_k != v_k and e_k * v_k > 0
                                 I' = I_k + dt * i * e_k   otherwise
        none:                    I' = I_k + dt * i * e_k
        I_{k+1} = clip(I', i_clamp_min, i_clamp_max)

    In-position deadband (``deadband`` d > 0, rad per joint): where the
    setpoint has moved by less than d over the last ``settle_periods`` calls
    (the joint is holding a posture), e_k above is replaced by the dead-zone
    error ``sign(e_k) * max(|e_k| - d, 0)`` in both the command and the
    integral: a reading within d of the setpoint changes neither the torque
    nor the integral, so the loop stops hunting between potentiometer counts
    and stops feeding their noise into the motor. While the setpoint moves
    (a walk) the law is the plain PI above. With d = 0 (default) the law is
    exactly control_toolbox's.

    As in control_toolbox, the integral is updated after the command, so e_k
    enters the command from step k+1 on. Joints with ``i == 0`` never
    integrate. The default tracking time constant is ``T_t = p / i`` (the
    control_toolbox rule for d = 0); keep ``dt / T_t <= 1`` or the tracking
    loop overshoots.

    The gains have no defaults on purpose: they belong to the motor/gear model
    and are tuned there (YAML), not guessed here.
    """

    def __init__(
        self,
        n_joints: int = 8,
        *,
        p: ArrayLike,
        i: ArrayLike,
        u_min: float = -12.0,
        u_max: float = 12.0,
        i_clamp_min: ArrayLike = -math.inf,
        i_clamp_max: ArrayLike = math.inf,
        antiwindup_strategy: str = "back_calculation",
        tracking_time_constant: Optional[ArrayLike] = None,
        deadband: ArrayLike = 0.0,
        settle_periods: int = 8,
    ) -> None:
        if not isinstance(n_joints, (int, np.integer)) or isinstance(n_joints, bool) or n_joints < 1:
            raise ValueError(f"n_joints must be a positive int, got {n_joints!r}")
        n = int(n_joints)
        self.n_joints = n
        self.p = _per_joint(p, n, "p")
        self.i = _per_joint(i, n, "i")
        if np.any(self.p < 0.0) or np.any(self.i < 0.0):
            raise ValueError(f"gains must be >= 0, got p={self.p.tolist()} i={self.i.tolist()}")
        if not (math.isfinite(u_min) and math.isfinite(u_max)) or not u_min < u_max:
            raise ValueError(f"need finite u_min < u_max, got u_min={u_min} u_max={u_max}")
        self.u_min = float(u_min)
        self.u_max = float(u_max)
        # The integral clamps may be infinite (no clamp) but not NaN.
        self.i_clamp_min = np.broadcast_to(np.asarray(i_clamp_min, dtype=float), (n,)).copy()
        self.i_clamp_max = np.broadcast_to(np.asarray(i_clamp_max, dtype=float), (n,)).copy()
        if np.any(np.isnan(self.i_clamp_min)) or np.any(np.isnan(self.i_clamp_max)):
            raise ValueError("i_clamp_min/i_clamp_max must not be NaN")
        if np.any(self.i_clamp_min > self.i_clamp_max):
            raise ValueError("i_clamp_min must be <= i_clamp_max")
        if antiwindup_strategy not in ANTIWINDUP_STRATEGIES:
            raise ValueError(
                f"antiwindup_strategy must be one of {ANTIWINDUP_STRATEGIES}, got {antiwindup_strategy!r}"
            )
        self.antiwindup_strategy = antiwindup_strategy
        # 1/T_t per joint; 0 where the joint has no integral action.
        self._inv_tt = np.zeros(n)
        integrating = self.i > 0.0
        if tracking_time_constant is None:
            if antiwindup_strategy == "back_calculation" and np.any(integrating & (self.p == 0.0)):
                raise ValueError("p == 0 with i > 0: give tracking_time_constant explicitly (default p/i is 0)")
            tt = np.divide(self.p, self.i, out=np.full(n, math.inf), where=integrating)
        else:
            tt = _per_joint(tracking_time_constant, n, "tracking_time_constant")
            if np.any(tt <= 0.0):
                raise ValueError(f"tracking_time_constant must be > 0, got {tt.tolist()}")
        self.tracking_time_constant = tt
        self._inv_tt[integrating] = 1.0 / tt[integrating]
        self.deadband = _per_joint(deadband, n, "deadband")
        if np.any(self.deadband < 0.0):
            raise ValueError(f"deadband must be >= 0, got {self.deadband.tolist()}")
        if not isinstance(settle_periods, (int, np.integer)) or isinstance(settle_periods, bool) or settle_periods < 1:
            raise ValueError(f"settle_periods must be an int >= 1, got {settle_periods!r}")
        self.settle_periods = int(settle_periods)
        self._has_deadband = bool((self.deadband > 0.0).any())
        self._setpoints: deque[np.ndarray] = deque(maxlen=self.settle_periods + 1)   # the last setpoints
        self._i_term = [0.0] * n     # Python floats (compute() runs on them; i_term gives an array)
        # The per-joint constants as Python floats for compute().
        self._p_l, self._inv_tt_l = self.p.tolist(), self._inv_tt.tolist()
        self._cmin_l, self._cmax_l = self.i_clamp_min.tolist(), self.i_clamp_max.tolist()
        self._deadband_l = self.deadband.tolist()
        self._zeros = [0.0] * n
        self._dt_cached, self._i_dt_cached = math.nan, []

    @property
    def i_term(self) -> np.ndarray:
        """Integral contribution to the command (copy), command units."""
        return np.array(self._i_term, dtype=float)

    def reset(self) -> None:
        """Clear the integral, the last command and the setpoint history."""
        self._i_term = [0.0] * self.n_joints
        self._setpoints.clear()

    def compute(self, setpoint: ArrayLike, measured: ArrayLike, dt: float) -> np.ndarray:
        """One control step; returns the clamped (n,) command. See the class docstring."""
        if not math.isfinite(dt) or dt <= 0.0:
            raise ValueError(f"dt must be finite and > 0, got {dt}")
        r = np.asarray(setpoint, dtype=float)
        y = np.asarray(measured, dtype=float)
        if r.shape != (self.n_joints,) or y.shape != (self.n_joints,):
            raise ValueError(
                f"setpoint and measured must have shape ({self.n_joints},), got {r.shape} and {y.shape}"
            )
        # Per joint in Python floats: the same IEEE operations, in the same order, as the
        # array law (kept as _compute_arrays: test_pi_controller.py compares them bit for bit),
        # at a third of its cost for 8 joints (this runs every tick of every run).
        rl, yl = r.tolist(), y.tolist()
        e = [a - b for a, b in zip(rl, yl)]
        if not all(map(math.isfinite, e)):
            # State untouched: a bad sample must not poison the integral.
            raise ValueError(f"non-finite error: setpoint={rl} measured={yl}")
        if self._has_deadband:
            self._setpoints.append(rl)       # the setpoints as lists of Python floats
            # holding (the setpoint moved by less than the deadband over settle_periods calls): d = deadband
            if len(self._setpoints) > self.settle_periods:
                old = self._setpoints[0]
                ds = [db if abs(a - b) < db else 0.0 for a, b, db in zip(rl, old, self._deadband_l)]
            else:
                ds = self._zeros
            e = [(1.0 if ek > 0.0 else -1.0 if ek < 0.0 else 0.0)      # np.sign(e) * np.maximum(|e| - d, 0)
                 * (m if (m := abs(ek) - d) > 0.0 else 0.0) for ek, d in zip(e, ds)]
        lo, hi = self.u_min, self.u_max
        back, cond = self.antiwindup_strategy == "back_calculation", \
            self.antiwindup_strategy == "conditional_integration"
        u: list[float] = []
        i_new: list[float] = []
        for ek, itk, (pk, ik, inv_tt, cmin, cmax) in zip(e, self._i_term, self._joint_consts(dt)):
            v = pk * ek + itk
            # np.maximum / np.minimum give their second operand when both are equal (the sign
            # of a zero), Python's max / min their first: written out so.
            uk = v if v > lo else lo
            uk = uk if uk < hi else hi
            integ = itk + ik * ek             # ik = dt * i (the array law's dt * self.i)
            if back:
                integ = integ + dt * (uk - v) * inv_tt
            elif cond and uk != v and ek * v > 0.0:
                integ = itk
            integ = integ if integ > cmin else cmin
            u.append(uk)
            i_new.append(integ if integ < cmax else cmax)
        self._i_term = i_new
        return np.array(u)

    def _joint_consts(self, dt: float) -> list[tuple[float, float, float, float, float]]:
        """Return (p, dt * i, 1/T_t, i_clamp_min, i_clamp_max) per joint as Python floats (cached for the last dt)."""
        if dt != self._dt_cached:
            self._dt_cached = dt
            self._i_dt_cached = list(zip(self._p_l, (dt * self.i).tolist(), self._inv_tt_l,
                                         self._cmin_l, self._cmax_l))
        return self._i_dt_cached

    def _compute_arrays(self, setpoint: ArrayLike, measured: ArrayLike, dt: float) -> np.ndarray:
        """Run the same law on arrays (what compute() did before it ran per joint in floats); for the tests."""
        r = np.asarray(setpoint, dtype=float)
        y = np.asarray(measured, dtype=float)
        e = r - y
        if not np.isfinite(e).all():
            raise ValueError(f"non-finite error: setpoint={r.tolist()} measured={y.tolist()}")
        if self._has_deadband:
            self._setpoints.append(r.tolist())
            holding = (len(self._setpoints) > self.settle_periods) & \
                (np.abs(r - np.array(self._setpoints[0])) < self.deadband)
            d = np.where(holding, self.deadband, 0.0)
            e = np.sign(e) * np.maximum(np.abs(e) - d, 0.0)
        i_term = np.array(self._i_term, dtype=float)
        v = self.p * e + i_term
        u = np.minimum(np.maximum(v, self.u_min), self.u_max)   # np.clip, without its Python wrapper
        integ = i_term + dt * self.i * e
        if self.antiwindup_strategy == "back_calculation":
            integ = integ + dt * (u - v) * self._inv_tt
        elif self.antiwindup_strategy == "conditional_integration":
            frozen = (u != v) & (e * v > 0.0)
            integ = np.where(frozen, i_term, integ)
        self._i_term = np.minimum(np.maximum(integ, self.i_clamp_min), self.i_clamp_max).tolist()
        return u.copy()


@dataclass(frozen=True)
class WatchdogDecision:
    """What the controller node should do this cycle, and why (for the log)."""

    action: str  # 'run' | 'hold_setpoint' | 'zero'
    reason: str
    changed: bool  # action differs from the previous decision: log it


class InputWatchdog:
    """Decides how the PI node reacts to stale inputs.

    - Joint states older than ``joint_state_timeout`` (or none yet, or the
      clock went backwards): command zero; the loop cannot be closed. The node
      should also ``reset()`` the PI so the integral does not jump on resume.
    - Setpoints older than ``setpoint_timeout``: keep tracking the last
      setpoint (a stopped gait memory must not make the robot go limp).
    - No setpoint received yet: command zero.
    Times are in seconds on one clock (sim time in simulation).
    """

    def __init__(self, timeout: float = 0.1, setpoint_timeout: Optional[float] = None) -> None:
        self.joint_state_timeout = self._check_timeout(timeout, "timeout")
        self.setpoint_timeout = self._check_timeout(
            timeout if setpoint_timeout is None else setpoint_timeout, "setpoint_timeout"
        )
        self._last_action: Optional[str] = None

    @staticmethod
    def _check_timeout(value: float, name: str) -> float:
        if not math.isfinite(value) or value <= 0.0:
            raise ValueError(f"{name} must be finite and > 0, got {value}")
        return float(value)

    def check(
        self,
        now: float,
        last_setpoint_time: Optional[float],
        last_joint_state_time: Optional[float],
    ) -> WatchdogDecision:
        if not math.isfinite(now):
            raise ValueError(f"now must be finite, got {now}")
        for name, t in (("last_setpoint_time", last_setpoint_time), ("last_joint_state_time", last_joint_state_time)):
            if t is not None and not math.isfinite(t):
                raise ValueError(f"{name} must be finite or None, got {t}")
        action, reason = self._decide(now, last_setpoint_time, last_joint_state_time)
        changed = action != self._last_action
        self._last_action = action
        return WatchdogDecision(action, reason, changed)

    def _decide(
        self, now: float, t_sp: Optional[float], t_js: Optional[float]
    ) -> tuple[str, str]:
        if t_js is None:
            return "zero", "no joint state received yet"
        if t_js > now or (t_sp is not None and t_sp > now):
            return "zero", f"clock went backwards (now={now:.6f} s, last input later)"
        age_js = now - t_js
        if age_js > self.joint_state_timeout:
            return "zero", f"joint states stale: {age_js:.3f} s > {self.joint_state_timeout:.3f} s"
        if t_sp is None:
            return "zero", "no setpoint received yet"
        age_sp = now - t_sp
        if age_sp > self.setpoint_timeout:
            return "hold_setpoint", f"setpoints stopped {age_sp:.3f} s ago: holding the last one"
        return "run", "inputs fresh"
