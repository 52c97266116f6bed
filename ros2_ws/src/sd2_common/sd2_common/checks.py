"""One validation layer for every message a node takes in.

Shape, joint
names, finiteness, physical plausibility bands taken from the robot's
parameters, and stamps neither older than a timeout nor ahead of the clock.
A check either returns the clean values or raises `Rejected` with a reason
from REASONS; `RejectionCounter` counts them per reason for the node's
`~/rejections` service and the launcher's summary.json. No ROS here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from .robot import JOINT_NAMES, N_JOINTS

REASONS = ("wrong_length", "unknown_names", "non_finite", "out_of_band", "bad_field",
           "stale_stamp", "future_stamp", "wrong_mode")


class Rejected(ValueError):
    """A message that must not be used: `reason` (one of REASONS) and what."""

    def __init__(self, reason: str, detail: str) -> None:
        assert reason in REASONS, reason
        super().__init__(f"{reason}: {detail}")
        self.reason, self.detail = reason, detail


# ---- bands
@dataclass(frozen=True)
class Bands:
    """What a message can plausibly hold on this robot.

    The defaults are those of sd2_sim.robot_params.RobotParams()
    (tests/test_checks.py holds them equal); sim_node builds its bands from its own
    RobotParams.

    joint_limit_rad: per joint, |q| above which no state or setpoint can be (the
    joint ranges); joint_margin_rad: how far a measured position may pass its limit
    (contact overshoot, pot noise). command_limit: |u| the amplifier can give (V, or
    N m in torque mode). gauge_max_n: one gauge reading, N: 4 x the robot's weight
    (121.6 N) leaves room for impacts; gauge_min_n: below zero only by noise and
    bias. correction_max_rad: one /pp_corrections message's change of a PP angle. A
    training step is at most 5 deg (dq's parameter range), but the sensor unit's
    landing rules send more in one message: the landing stop moves a PP's rolls to
    where the foot touched, up to the whole roll change from the PP before (21 deg
    from PP6 to PP7), and the re-seek takes such a change back at once. At 5 deg
    the graph's gait memory rejected those, and in lockstep the walk stalled
    (session 20; the batch runner applies them unchecked). 45 deg, about the roll
    and ankle joints' ranges (40 and 45 deg), still refuses garbage. effort_max_nm: one
    joint's measured torque (/joint_states effort, N m): twice the actuator's limit
    (gear x kt x the amplifier's 2 A = 35 N m), as an impact can pass it.
    """

    joint_limit_rad: tuple = tuple(math.radians(d) for d in (70.0, 40.0, 45.0, 40.0) * 2)
    joint_margin_rad: float = math.radians(5.0)
    command_limit: float = 12.0
    gauge_max_n: float = 4 * 12.4 * 9.81
    gauge_min_n: float = -5.0
    correction_max_rad: float = math.radians(45.0)
    effort_max_nm: float = 2 * 700.0 * 0.025 * 2.0

    @classmethod
    def from_robot(cls, robot) -> "Bands":
        """From an object with RobotParams' fields (duck-typed: sd2_common does not import the simulator)."""
        per_side = (robot.hip_pitch_range_deg, robot.hip_roll_range_deg,
                    robot.ankle_pitch_range_deg, robot.ankle_roll_range_deg)
        cmd = robot.max_voltage if robot.actuator_mode == "voltage" else robot.max_torque
        return cls(joint_limit_rad=tuple(math.radians(d) for d in per_side * 2),
                   command_limit=float(cmd), gauge_max_n=4 * robot.total_mass * robot.gravity,
                   effort_max_nm=2 * float(robot.max_torque))


DEFAULT_BANDS = Bands()

# Stamps against the node's clock (sim time). Ahead: in lockstep a message
# can be taken before the /clock message of its tick (separate topics), so
# one tick or a few; 1 s is 36 ticks and refuses what no clock explains.
# Old: only in paced mode, where a late message is acted on at the wrong
# time (the PI controller's joint_state_timeout, 0.5 s, is the same idea);
# in lockstep a stamp is the tick's identity and re-sends are legitimate.
STAMP_AHEAD_S = 1.0
STAMP_MAX_AGE_S = 0.5


def check_stamp(ns: int, now_ns: Optional[int], max_age_s: Optional[float] = STAMP_MAX_AGE_S,
                ahead_s: float = STAMP_AHEAD_S, last_ns: Optional[int] = None) -> None:
    """`now_ns` None (or 0: a sim clock not started yet): nothing to compare.

    `last_ns`: in lockstep, the last tick this node answered. The next tick is
    one period after it however late /clock is: under load a node's /clock
    was seen 3.5 s (125 ticks) behind the joint states, and a 1 s bound on
    the clock alone refused a good tick and stalled the walk.
    """
    if last_ns is not None and now_ns is not None and last_ns > now_ns:
        now_ns = last_ns
    if not now_ns:
        return
    if ns > now_ns + int(ahead_s * 1e9):
        raise Rejected("future_stamp", f"stamp {ns * 1e-9:.3f} s is {(ns - now_ns) * 1e-9:.3f} s "
                                       f"ahead of the clock ({now_ns * 1e-9:.3f} s)")
    if max_age_s is not None and ns < now_ns - int(max_age_s * 1e9):
        raise Rejected("stale_stamp", f"stamp {ns * 1e-9:.3f} s is {(now_ns - ns) * 1e-9:.3f} s "
                                      f"older than the clock ({now_ns * 1e-9:.3f} s)")


_JOINT_LIST = list(JOINT_NAMES)


def check_node_stamp(ns: int, now_ns, lockstep: bool, done_ns: int) -> None:
    """Check a message stamp as a lockstep or paced node does (its clock's now, its last tick answered).

    Lockstep: no age limit (a re-send is legitimate) and "ahead" judged from the
    later of the clock and the last tick answered; paced: STAMP_MAX_AGE_S
    against the clock. `now_ns`: the clock's now (int or None), or a function
    that returns it, called only where the answer depends on it: in lockstep a
    stamp at most STAMP_AHEAD_S past the last tick answered passes whatever the
    clock says (the later of the two is at least that tick), so the node's
    clock is not read for every message of every tick.
    """
    if lockstep and done_ns is not None and ns <= done_ns + int(STAMP_AHEAD_S * 1e9):
        return
    if callable(now_ns):
        now_ns = now_ns()
    check_stamp(ns, now_ns, None if lockstep else STAMP_MAX_AGE_S, last_ns=done_ns if lockstep else None)


def joint_vector(names: Sequence[str], values: Sequence[float], what: str,
                 limit: Optional[Sequence[float] | float] = None, unnamed_ok: bool = False) -> np.ndarray:
    """Return the 8 values of a named-joint message in the conventions order."""
    names = list(names)
    v = np.asarray(list(values), dtype=float)
    if v.shape != (N_JOINTS,):
        raise Rejected("wrong_length", f"{what}: {v.size} values, want {N_JOINTS}")
    if (names or not unnamed_ok) and names != _JOINT_LIST:     # in the conventions order already: as it is
        if len(names) != N_JOINTS or set(names) != set(JOINT_NAMES):
            raise Rejected("unknown_names", f"{what}: joint names {names} are not the robot's 8 joints")
        order = {n: i for i, n in enumerate(names)}
        v = v[[order[n] for n in JOINT_NAMES]]
    # The checks on Python floats (the same IEEE tests as np.isfinite, np.abs(v) > lim), several times a tick.
    vl = v.tolist()
    if not all(map(math.isfinite, vl)):
        raise Rejected("non_finite", f"{what}: non-finite value in {vl}")
    if limit is not None:
        lim = _limits(limit)
        for j, (x, m) in enumerate(zip(vl, lim)):
            if abs(x) > m:
                raise Rejected("out_of_band", f"{what}: {JOINT_NAMES[j]} = {v[j]:.4g}, "
                                              f"outside +-{m:.4g}")
    return v


def _limits(limit) -> list[float]:
    """Return a joint limit (one value or one per joint) as N_JOINTS Python floats."""
    if type(limit) is list and len(limit) == N_JOINTS and all(type(x) is float for x in limit):
        return limit        # joint_positions' cached limits: already that (np.broadcast_to cost 3 % of a tick)
    if type(limit) is float:
        return [limit] * N_JOINTS
    return np.broadcast_to(np.asarray(limit, dtype=float), (N_JOINTS,)).tolist()


_POSITION_LIMITS: dict = {}     # (bands, measured) -> the limits joint_positions checks against


def joint_positions(names, values, what: str, bands: Bands = DEFAULT_BANDS, measured: bool = True) -> np.ndarray:
    """Check a joint state (measured: may pass a limit by the margin) or a setpoint."""
    key = (bands, measured)
    try:
        lim = _POSITION_LIMITS.get(key)
    except TypeError:          # Bands given a list (unhashable): no cache
        key, lim = None, None
    if lim is None:
        lim = (np.asarray(bands.joint_limit_rad) + (bands.joint_margin_rad if measured else 0.0)).tolist()
        if key is not None:
            if len(_POSITION_LIMITS) > 64:
                _POSITION_LIMITS.clear()
            _POSITION_LIMITS[key] = lim
    return joint_vector(names, values, what, lim)


def joint_command(names, values, bands: Bands = DEFAULT_BANDS) -> np.ndarray:
    """Check an actuator command (a small tolerance over the clamp for rounding)."""
    return joint_vector(names, values, "command", bands.command_limit * (1 + 1e-9), unnamed_ok=True)


def correction(names, values, pp: int, mode: int, modes: Sequence[int],
               bands: Bands = DEFAULT_BANDS) -> np.ndarray:
    if mode not in modes:
        raise Rejected("bad_field", f"correction mode {mode}, want one of {list(modes)}")
    if not 0 <= int(pp) <= 7:
        raise Rejected("bad_field", f"correction pp {pp}, want 0..7")
    return joint_vector(names, values, "delta", bands.correction_max_rad)


def joint_efforts(names: Sequence[str], values: Sequence[float], bands: Bands = DEFAULT_BANDS) -> np.ndarray:
    """Check the efforts of a /joint_states message (N m) -> the 8 values in the conventions order."""
    return joint_vector(names, values, "effort", bands.effort_max_nm)


def gauges(values: Sequence[float], bands: Bands = DEFAULT_BANDS) -> np.ndarray:
    """Foot gauges [l_toe, l_heel, r_toe, r_heel], N."""
    f = np.asarray(list(values), dtype=float)
    if f.shape != (4,):
        raise Rejected("wrong_length", f"{f.size} gauge values, want 4")
    if not np.all(np.isfinite(f)):
        raise Rejected("non_finite", f"non-finite gauge reading {f.tolist()}")
    if np.any(f > bands.gauge_max_n) or np.any(f < bands.gauge_min_n):
        raise Rejected("out_of_band", f"gauge reading {f.tolist()} N outside "
                                      f"[{bands.gauge_min_n:.1f}, {bands.gauge_max_n:.1f}] N")
    return f


def tilt_quaternion(x: float, y: float, z: float, w: float, tol: float = 1e-6) -> tuple[float, float]:
    """Check an inclinometer's orientation (sensor_msgs/Imu): a finite unit quaternion -> (roll, pitch) rad."""
    v = [float(x), float(y), float(z), float(w)]
    if not all(map(math.isfinite, v)):
        raise Rejected("non_finite", f"non-finite orientation {v}")
    norm = math.sqrt(sum(c * c for c in v))
    if abs(norm - 1.0) > tol:
        raise Rejected("bad_field", f"orientation {v} is not a unit quaternion (norm {norm:.9f})")
    from .tilt import tilt_of_quaternion
    return tilt_of_quaternion(*v)


def gait_position(pp: int, phase: int, setpoint_index: int, setpoints_per_phase: int,
                  setpoint_period: float) -> None:
    """Check the fields of a gait state that the adaptive unit and the monitor use."""
    if not 1 <= int(phase) <= 8 or int(pp) != int(phase) % 8:
        raise Rejected("bad_field", f"gait state phase {phase}, pp {pp} (want phase 1..8, pp = phase mod 8)")
    if int(setpoints_per_phase) < 1 or not 0 <= int(setpoint_index) < int(setpoints_per_phase):
        raise Rejected("bad_field", f"gait state setpoint {setpoint_index} of {setpoints_per_phase}")
    if not (math.isfinite(setpoint_period) and 1e-4 <= setpoint_period <= 1.0):
        raise Rejected("bad_field" if math.isfinite(setpoint_period) else "non_finite",
                       f"gait state setpoint_period {setpoint_period}")


class RejectionCounter:
    """Rejections of one node, per reason (and per topic, for the log)."""

    def __init__(self) -> None:
        self.by_reason: dict[str, int] = {}
        self.by_topic: dict[str, int] = {}

    def add(self, topic: str, err: Rejected) -> int:
        self.by_reason[err.reason] = self.by_reason.get(err.reason, 0) + 1
        self.by_topic[topic] = self.by_topic.get(topic, 0) + 1
        return self.total

    @property
    def total(self) -> int:
        return sum(self.by_reason.values())
