"""Read an sd2 run's bag and turn it into the paper's traces (numbers only).

Figures: `sd2_bag.plots`; the whole report: `sd2_bag.report`.

Reads any rosbag2 MCAP bag folder (or one .mcap file) with the schemas stored
in it (mcap_ros2's dynamic decoder), so it needs neither ROS nor the project's
built messages. A damaged tail (recorder killed) is tolerated: every readable
message is used.

X/L is computed from the strain gauges with the paper's eqs. (1)-(3), the
right heel being the origin and the feet laid out as the equations assume:
    A (phases 8, 1, 2, 3): X/L = (1.5 F_lt + 0.5 F_lh + F_rt) / F_tot
    B (phases 4..7):       X/L = (1.5 F_lt + 0.5 F_lh + 2 F_rt + F_rh) / F_tot
The phase of a force sample is the one of the latest /gait_state stamped at
or before it (header stamps, i.e. sim time).
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np
from mcap_ros2.decoder import DecoderFactory

from sd2_bag.mcap_bag import find_bag, find_mcap_files, iter_bag_messages
from sd2_common import topics
from sd2_common.ticks import judging_state
from sd2_common.topics import resolved
from sd2_control.cog import DEFAULT_MIN_TOTAL_FORCE, x_over_l_array

N_PP = 8
MIN_TOTAL_FORCE = DEFAULT_MIN_TOTAL_FORCE   # N; below it the feet are unloaded and X/L is undefined


# ---------------------------------------------------------------- reading
@dataclass
class BagData:
    path: Path
    types: Dict[str, str]                                  # topic -> 'pkg/msg/Type'
    messages: Dict[str, List[Tuple[int, Any]]]             # topic -> [(log_time_ns, msg)]
    complete: bool = True                                  # False if a damaged tail was skipped

    def count(self, topic: str) -> int:
        return len(self.messages.get(topic, []))

    @property
    def start_ns(self) -> int:
        times = [m[0][0] for m in self.messages.values() if m]
        return min(times) if times else 0

    @property
    def end_ns(self) -> int:
        times = [m[-1][0] for m in self.messages.values() if m]
        return max(times) if times else 0


def read_bag(path: str | os.PathLike, topics: Optional[Sequence[str]] = None) -> BagData:
    """Decode the messages of a bag (folder or .mcap file), sorted by log time per topic."""
    bag = find_bag(path)
    files = [bag] if bag.is_file() else find_mcap_files(bag)
    factory = DecoderFactory()
    types: Dict[str, str] = {}
    messages: Dict[str, List[Tuple[int, Any]]] = {}
    decoders: Dict[tuple, Any] = {}
    errors: List[str] = []
    for schema, ch, rec in iter_bag_messages(files, topics, errors):
        key = (str(ch.topic), ch.id, schema.id)
        dec = decoders.get(key)
        if dec is None:
            dec = factory.decoder_for(ch.message_encoding, schema)
            if dec is None:
                continue
            decoders[key] = dec
            types[ch.topic] = schema.name
        messages.setdefault(ch.topic, []).append((rec.log_time, dec(rec.data)))
    complete = not errors
    for lst in messages.values():
        lst.sort(key=lambda m: m[0])
    return BagData(bag, types, messages, complete)


def stamp_ns(msg: Any) -> int:
    s = msg.header.stamp
    return int(s.sec) * 1_000_000_000 + int(s.nanosec)


def _times(entries: List[Tuple[int, Any]]) -> np.ndarray:
    """Header stamps in seconds, or log times if the stamps were never set."""
    stamps = np.array([stamp_ns(m) for _, m in entries], dtype=np.int64)
    if len(stamps) and not stamps.any():
        stamps = np.array([t for t, _ in entries], dtype=np.int64)
    return stamps.astype(np.float64) * 1e-9


def latest_at(ref_t: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Return the index of the latest `ref_t` at or before each `t` (1 ns tolerance), -1 if none.

    Both in seconds, `ref_t` sorted: how a sample is placed by the state in force when it was taken.
    """
    return np.searchsorted(ref_t, np.asarray(t) + 1e-9, side="right") - 1


# ---------------------------------------------------------------- X/L (eqs. 1-3)
def xl_from_forces(forces: np.ndarray, phase: np.ndarray) -> np.ndarray:
    """Return X/L per sample: forces (N, 4) [l_toe, l_heel, r_toe, r_heel] N; phase (N,) 1..8.

    sd2_control.cog's eqs. (1)-(3); NaN where the total force is below
    MIN_TOTAL_FORCE or the phase is unknown.
    """
    return x_over_l_array(forces, phase, MIN_TOTAL_FORCE)


@dataclass
class XLTrace:
    t: np.ndarray               # s, force stamps
    forces: np.ndarray          # (N, 4) N
    xl: np.ndarray              # X/L (NaN where undefined or no gait state yet)
    phase: np.ndarray           # 1..8, 0 before the first gait state
    pp: np.ndarray              # 0..7
    setpoint_index: np.ndarray  # within the phase
    setpoints_per_phase: np.ndarray
    step: np.ndarray            # complete steps walked before this sample
    holding: np.ndarray         # gait held at a PP (static learning)
    learned: np.ndarray
    gait_id: List[str]

    @property
    def setpoint_in_step(self) -> np.ndarray:
        """0 .. 8*setpoints_per_phase-1 (0..1999 by default)."""
        return (self.phase - 1) * self.setpoints_per_phase + self.setpoint_index

    @property
    def xl_cumulative(self) -> np.ndarray:
        """X/L plus the step count.

        Each step moves the right heel (the origin of eqs. 1-2) forward by one
        foot length in the equations' foot layout.
        """
        return self.xl + self.step


def xl_trace(data: BagData) -> Optional[XLTrace]:
    """Give X/L and the gait position of every force reading.

    Each reading is each paired with its gait state by the rule the adaptive unit
    and the launcher's monitor use (sd2_common.ticks.judging_state): the forces of t
    with the state emitted at t - period; no state (phase 0) for the first tick of a
    simulation or when that state is missing. A re-sent force stamp counts once.
    """
    ff_all = data.messages.get(resolved(topics.FOOT_FORCES), [])
    if not ff_all:
        return None
    seen: set = set()
    ff = []
    for entry in ff_all:
        ns = stamp_ns(entry[1])
        if ns not in seen:
            seen.add(ns)
            ff.append(entry)
    t = _times(ff)
    forces = np.array([[m.left_toe, m.left_heel, m.right_toe, m.right_heel] for _, m in ff],
                      dtype=float)
    gs = data.messages.get(resolved(topics.GAIT_STATE), [])
    n = len(ff)
    phase = np.zeros(n, dtype=int)
    pp = np.zeros(n, dtype=int)
    spi = np.zeros(n, dtype=int)
    spp = np.ones(n, dtype=int)
    step = np.zeros(n, dtype=int)
    holding = np.zeros(n, dtype=bool)
    learned = np.zeros(n, dtype=bool)
    gait_id = [""] * n
    if gs:
        by_ns = {}
        for _, g in gs:
            by_ns.setdefault(stamp_ns(g), g)
        g_ns = sorted(by_ns)
        gmsgs = [by_ns[k] for k in g_ns]
        periods = [int(round(g.setpoint_period * 1e9)) for g in gmsgs]
        for k, (_, m) in enumerate(ff):
            i, current = judging_state(g_ns, periods, stamp_ns(m))
            if not current:
                continue
            g = gmsgs[i]
            phase[k], pp[k], spi[k] = g.phase, g.pp, g.setpoint_index
            spp[k], step[k] = max(int(g.setpoints_per_phase), 1), g.step_count
            holding[k], learned[k], gait_id[k] = bool(g.holding), bool(g.learned), g.gait_id
    xl = xl_from_forces(forces, phase)
    return XLTrace(t, forces, xl, phase, pp, spi, spp, step, holding, learned, gait_id)


def mean_xl_per_pp(trace: XLTrace, window: int = 1, skip_holding: bool = False) -> List[float]:
    """Mean X/L at each PP (index 0..7).

    Over the samples in the last `window` setpoints of the phase ending at
    that PP. NaN for a PP without samples.
    """
    if not isinstance(window, int) or window < 1:
        raise ValueError(f"window must be an int >= 1, got {window!r}")
    at_end = (trace.phase > 0) & (trace.setpoint_index >= trace.setpoints_per_phase - window)
    if skip_holding:
        at_end &= ~trace.holding
    out = []
    for k in range(N_PP):
        v = trace.xl[at_end & (trace.pp == k)]
        v = v[np.isfinite(v)]
        out.append(float(v.mean()) if len(v) else math.nan)
    return out


def xl_per_step(trace: XLTrace) -> Dict[int, Tuple[np.ndarray, np.ndarray]]:
    """Map step number -> (setpoint index within the step, X/L), samples held at a PP excluded."""
    out = {}
    valid = (trace.phase > 0) & ~trace.holding
    for s in np.unique(trace.step[valid]):
        m = valid & (trace.step == s)
        out[int(s)] = (trace.setpoint_in_step[m], trace.xl[m])
    return out


# ---------------------------------------------------------------- training (adaptive unit)
@dataclass
class TrainingTrace:
    t: np.ndarray
    training_step: np.ndarray
    round: np.ndarray
    pp: np.ndarray
    df: np.ndarray
    df_bal: np.ndarray
    df_error: np.ndarray
    z: np.ndarray
    joint: np.ndarray
    direction: np.ndarray
    dq: np.ndarray
    w: np.ndarray               # (N, 3)
    v: np.ndarray               # (N, 12)
    joint_change: np.ndarray    # (N, 8) rad
    converged: np.ndarray
    active: np.ndarray
    xl: np.ndarray              # X/L of the force reading each step used (NaN if unknown)


def _fixed(rows: List[Sequence[float]], width: int) -> np.ndarray:
    out = np.full((len(rows), width), np.nan)
    for i, r in enumerate(rows):
        r = list(r)[:width]
        out[i, :len(r)] = r
    return out


def training_trace(data: BagData, xl: Optional[XLTrace] = None) -> Optional[TrainingTrace]:
    # Every state, the converging step too: the adaptive unit publishes the
    # step that ends a round with active = False.
    au = [(t, m) for t, m in data.messages.get(resolved(topics.ADAPTIVE_UNIT_STATE), [])]
    if not au:
        return None
    ms = [m for _, m in au]
    t = _times(au)
    xl_at = np.full(len(ms), np.nan)
    if xl is not None and len(xl.t):
        idx = latest_at(xl.t, t)
        ok = idx >= 0
        xl_at[ok] = xl.xl[idx[ok]]
    arr = lambda name, dt=float: np.array([getattr(m, name) for m in ms], dtype=dt)  # noqa: E731
    return TrainingTrace(
        t=t, training_step=arr("training_step", np.int64), round=arr("round", np.int64),
        pp=arr("pp", np.int64), df=arr("df"), df_bal=arr("df_bal"), df_error=arr("df_error"),
        z=arr("z"), joint=arr("joint", np.int64), direction=arr("direction", np.int64),
        dq=arr("dq"), w=_fixed([m.w for m in ms], 3), v=_fixed([m.v for m in ms], 12),
        joint_change=_fixed([m.joint_change for m in ms], 8),
        converged=arr("converged", bool), active=arr("active", bool), xl=xl_at)


def training_trace_from_rows(rows: Sequence[Mapping[str, Any]]) -> TrainingTrace:
    """Build a TrainingTrace from per-step rows, as the batch runner's RunMonitor.training_trace keeps them.

    The rows carry round, t, x_over_l, df, df_bal, z, joint, direction,
    joint_change and w; the fields a row lacks (pp, df_error, dq, v) are
    -1 or NaN; training_step counts from 1 in each round.
    """
    def col(key: str, dtype=float, default: Any = math.nan) -> np.ndarray:
        return np.array([r.get(key, default) for r in rows], dtype=dtype)

    rnd = col("round", np.int64, 1)
    step = np.zeros(len(rows), np.int64)
    for i in range(len(rows)):
        step[i] = step[i - 1] + 1 if i and rnd[i] == rnd[i - 1] else 1
    return TrainingTrace(
        t=col("t"), training_step=step, round=rnd, pp=col("pp", np.int64, -1), df=col("df"),
        df_bal=col("df_bal"), df_error=col("df_error"), z=col("z"), joint=col("joint", np.int64, 0),
        direction=col("direction", np.int64, 0), dq=col("dq"), w=_fixed([r.get("w", ()) for r in rows], 3),
        v=_fixed([r.get("v", ()) for r in rows], 12), joint_change=_fixed([r.get("joint_change", ()) for r in rows], 8),
        converged=col("converged", bool, False), active=col("active", bool, True), xl=col("x_over_l"))


def rounds_summary(tr: TrainingTrace) -> List[dict]:
    """Per round, as summary.json has it (sd2_bringup.monitor.RunMonitor).

    Training steps: the round's last step, where it ended. Converged: that step's flag, which the
    adaptive unit sets to the round's verdict. A step's own flag is its STEP 2 (|df - df_bal| < eps):
    under the 'window' converge rule it can be set steps before the round ends (static +3 deg seed 5:
    first at 1817, the round over at 1844), so the first set flag is not the end; it is kept as
    first_within_eps_step (None if never). PPs trained and the final total joint change.
    """
    out = []
    for r in np.unique(tr.round):
        m = tr.round == r
        steps = tr.training_step[m]
        conv = tr.converged[m]
        last = int(np.argmax(steps))
        jc = tr.joint_change[m][-1]
        out.append({"round": int(r), "training_steps": int(steps[last]), "converged": bool(conv[last]),
                    "first_within_eps_step": int(steps[np.argmax(conv)]) if conv.any() else None,
                    "pps": sorted(int(p) for p in np.unique(tr.pp[m])),
                    "total_joint_change_rad": float(np.nansum(np.abs(jc))),
                    "final_xl": float(tr.xl[m][-1])})
    return out


# ---------------------------------------------------------------- setpoints per step
def setpoint_steps(data: BagData) -> Dict[int, Tuple[np.ndarray, np.ndarray, str]]:
    """Map step -> (setpoint index in step, (N, 8) joint setpoints rad, gait_id).

    Each /joint_setpoints message is placed by the latest /gait_state at or before it.
    """
    sp = data.messages.get(resolved(topics.JOINT_SETPOINTS), [])
    gs = data.messages.get(resolved(topics.GAIT_STATE), [])
    if not sp or not gs:
        return {}
    st, gt = _times(sp), _times(gs)
    order = np.argsort(gt, kind="stable")
    gt = gt[order]
    g = [gs[i][1] for i in order]
    idx = latest_at(gt, st)
    out: Dict[int, List] = {}
    for k, i in enumerate(idx):
        if i < 0 or g[i].holding or len(sp[k][1].position) != 8:
            continue
        s = g[i]
        out.setdefault(int(s.step_count), []).append(
            ((s.phase - 1) * s.setpoints_per_phase + s.setpoint_index,
             list(sp[k][1].position), s.gait_id))
    return {s: (np.array([r[0] for r in rows]), np.array([r[1] for r in rows]), rows[-1][2])
            for s, rows in out.items()}
