"""The adaptive unit's messages, built from its cores' values (message types only, no rclpy).

One place for /pp_corrections and /adaptive_unit/state: the node publishes
them, the batch runner writes them into its bag.
"""
from __future__ import annotations

import numpy as np

from sd2_common.robot import JOINT_NAMES
from sd2_common.stamps import to_stamp
from sd2_msgs.msg import AdaptiveUnitState, PPCorrection

MODES = {"static": PPCorrection.MODE_STATIC, "pseudo_dynamic": PPCorrection.MODE_PSEUDO_DYNAMIC}


def correction_msg(ns: int, res, default_mode: str) -> PPCorrection:
    """Return the /pp_corrections of a LearningDriver tick result (all-zero delta when no joint changes)."""
    c = PPCorrection()
    c.header.stamp = to_stamp(ns)
    c.mode = MODES.get(res.correction_mode or default_mode, PPCorrection.MODE_STATIC)
    c.pp = res.request_pp if res.request else max(res.correction_pp, 0)
    c.request = res.request
    dec = res.decision
    c.training_step = dec.training_step if dec is not None else 0
    c.name = list(JOINT_NAMES)
    d = res.correction_delta
    c.delta = [float(x) for x in (d if d is not None else np.zeros(8))]
    return c


def state_msg(ns: int, res) -> AdaptiveUnitState:
    """Return the /adaptive_unit/state of a tick result with a training decision (res.decision not None)."""
    dec = res.decision
    s = AdaptiveUnitState()
    s.header.stamp = to_stamp(ns)
    s.training_step, s.round, s.pp = dec.training_step, dec.round, dec.pp
    s.df, s.df_bal, s.df_error, s.z = dec.df, dec.df_bal, dec.df_error, dec.z
    s.ud, s.joint, s.direction, s.dq = dec.ud, dec.joint, dec.direction, dec.dq
    s.w = [float(x) for x in dec.w]
    s.v = [float(x) for x in dec.v]
    s.joint_change = [float(x) for x in dec.joint_change]
    s.converged = res.round_converged if (res.round_over or res.done) else dec.converged
    s.active = not (res.done or res.round_over)
    return s


def publishes_correction(res, lockstep: bool) -> bool:
    """Tell whether this tick's result is sent on /pp_corrections (every tick in lockstep: the gait memory waits)."""
    return res.decision is not None or bool(res.request) or res.correction_pp >= 0 or lockstep
