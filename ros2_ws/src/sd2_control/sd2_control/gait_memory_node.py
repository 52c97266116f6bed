"""gait_memory: the paper's memory of programmed and learned gaits (a thin shell on GaitLibrary / GaitWalker).

One setpoint per /joint_states stamp: /joint_setpoints (positions) and
/gait_state. /pp_corrections from the adaptive unit are applied first; in
lockstep with wait_for_corrections the setpoint for t waits for the
correction stamped t. Learned gaits are stored by slope in
learned_gaits_file (on ~/store_learned and at shutdown).
"""
from __future__ import annotations

import numpy as np
from rclpy.node import Node
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger

from sd2_common import topics
from sd2_common import checks
from sd2_common.fileio import FAILED_SUFFIX
from sd2_common.ros_utils import LOCKSTEP_QOS, Rejections, declare_specs, spin_node, stamp_ns
from sd2_msgs.msg import GaitState, PPCorrection

from .config import GAIT_SPECS, gait_from_params
from .gait import store_learned_gait
from .messages import gait_state_msg, setpoint_msg

_MODES = {PPCorrection.MODE_STATIC: "static", PPCorrection.MODE_PSEUDO_DYNAMIC: "pseudo_dynamic"}


def correction_delta(msg: PPCorrection) -> tuple[int, np.ndarray, str, int]:
    """Return (pp, delta in the conventions order, mode name, hold/release request) of a correction.

    Raises checks.Rejected saying what is wrong.
    """
    d = checks.correction(msg.name, msg.delta, msg.pp, msg.mode, tuple(_MODES))
    if msg.request > PPCorrection.REQUEST_RELEASE:
        raise checks.Rejected("bad_field", f"correction request {msg.request}, want 0..{PPCorrection.REQUEST_RELEASE}")
    return int(msg.pp), d, _MODES[msg.mode], int(msg.request)


class GaitMemoryNode(Node):
    def __init__(self) -> None:
        super().__init__("gait_memory")
        self.p, self.walker = gait_from_params(declare_specs(self, GAIT_SPECS))
        self.lockstep = self.p["lockstep"]
        self.wait = self.p["lockstep"] and self.p["wait_for_corrections"]
        self.period_ns = int(round(self.p["setpoint_period"] * 1e9))
        self.ticks: set[int] = set()        # joint-state stamps waiting for a setpoint
        self.corrections: dict[int, tuple] = {}   # stamp -> checked (pp, delta, mode)
        self.pending: list[tuple] = []    # paced mode: checked corrections: applied at the next tick
        self.done_ns = -1
        self.last_out: tuple | None = None    # (ns, gait state, setpoint): the answer to done_ns
        self.steps_done = 0                   # complete steps of the last setpoint emitted
        self.resent = 0
        self.applied = 0
        self.rejected = 0                     # corrections the gait memory refused (limits)
        self.rejections = Rejections(self)
        self.pub_sp = self.create_publisher(JointState, topics.JOINT_SETPOINTS, LOCKSTEP_QOS)
        self.pub_gs = self.create_publisher(GaitState, topics.GAIT_STATE, LOCKSTEP_QOS)
        self.create_subscription(JointState, topics.JOINT_STATES, self.on_state, LOCKSTEP_QOS)
        self.create_subscription(PPCorrection, topics.PP_CORRECTIONS, self.on_correction, LOCKSTEP_QOS)
        self.create_service(Trigger, "~/store_learned", self.on_store)
        g = self.walker.current_gait
        self.get_logger().info(
            f"gait '{g.name}' ({'learned' if g.learned else 'designed'}), "
            f"{g.setpoints_per_phase} setpoints/phase, hold_pp={self.p['hold_pp']}, "
            f"{'waiting for corrections' if self.wait else 'not waiting for corrections'}")

    def on_state(self, msg: JointState) -> None:
        ns = stamp_ns(msg.header.stamp)
        try:
            checks.joint_positions(msg.name, msg.position, topics.JOINT_STATES)
            checks.check_node_stamp(ns, self.rejections.now_ns, self.lockstep, self.done_ns)
        except checks.Rejected as e:
            return self.rejections.reject(topics.JOINT_STATES, e)
        if ns <= self.done_ns:
            # A re-sent state (the sim saw no command): answer it again, the
            # same setpoint, in case ours was lost; an older one is history.
            if self.lockstep and self.last_out is not None and ns == self.last_out[0]:
                self.resent += 1
                self.pub_gs.publish(self.last_out[1])
                self.pub_sp.publish(self.last_out[2])
            return
        if self.stopped():
            return
        if not self.lockstep:
            self.emit(ns, self.pending)
            self.pending = []
            return
        self.ticks.add(ns)
        self.try_emit()

    def stopped(self) -> bool:
        """Whether the walk is over (stop_after_steps): the graph's end of an episode.

        In lockstep no setpoint means no command and no next tick, so the
        graph stops on the tick the batch runner stops on, not some ticks later
        when the launcher's stop arrives (22 ticks seen under load).
        """
        n = self.p["stop_after_steps"]
        return n > 0 and self.steps_done >= n

    def on_correction(self, msg: PPCorrection) -> None:
        ns = stamp_ns(msg.header.stamp)
        try:
            c = correction_delta(msg)
            checks.check_node_stamp(ns, self.rejections.now_ns, self.lockstep, self.done_ns)
        except checks.Rejected as e:
            return self.rejections.reject(topics.PP_CORRECTIONS, e)
        if not self.lockstep:
            self.pending.append(c)
        elif ns > self.done_ns:
            self.corrections[ns] = c
            self.try_emit()

    def try_emit(self) -> None:
        for ns in sorted(self.ticks):
            if (self.wait and ns not in self.corrections) or self.stopped():
                return
            c = self.corrections.pop(ns, None)
            self.ticks.discard(ns)
            self.emit(ns, [c] if c is not None else [])
            for k in [k for k in self.corrections if k <= ns]:
                del self.corrections[k]

    def emit(self, ns: int, corrections: list) -> None:
        # Corrections first, then the setpoint: the order of GaitWalker.tick.
        for pp, d, mode, request in corrections:
            before = self.walker.rejected
            # an all-zero delta means "no change this step"; a request (climb) comes after the delta
            self.walker.apply(pp, d, mode, request, pp)
            if np.any(d != 0.0) or request != PPCorrection.REQUEST_NONE:
                self._count(self.walker.rejected == before)
        q, gs = self.walker.tick()
        self.steps_done = gs.step_count
        self.done_ns = max(self.done_ns, ns)
        sp = setpoint_msg(ns, q)
        m = gait_state_msg(ns, gs, self.p["setpoint_period"])
        # gait state first: the adaptive unit needs it before the next foot forces
        self.pub_gs.publish(m)
        self.pub_sp.publish(sp)
        self.last_out = (ns, m, sp)

    def _count(self, ok: bool) -> None:
        if ok:
            self.applied += 1
        else:
            self.rejected += 1
            if self.rejected <= 10 or self.rejected % 1000 == 0:
                self.get_logger().warn(f"correction rejected by the gait memory ({self.rejected} so far; "
                                       f"{self.walker.counts.rejected})")

    def store_learned(self, failed: bool = False) -> str:
        """With `failed` (the launcher died mid-run) into learned_gaits_file + '.failed'."""
        path = self.p["learned_gaits_file"]
        return store_learned_gait(self.walker, self.p["slope_deg"],
                                  path + FAILED_SUFFIX if failed and path else path)

    def on_store(self, req, res):
        try:
            res.message = self.store_learned()
            res.success = True
        except (OSError, ValueError) as e:
            res.success, res.message = False, str(e)
        return res

    def close(self) -> None:
        self.rejections.log_summary()
        try:
            msg = self.store_learned(failed=getattr(self, "orphaned", False))
            self.get_logger().info(f"{msg}; {self.applied} corrections applied, {self.rejected} rejected")
        except (OSError, ValueError) as e:
            self.get_logger().error(f"could not store the learned gait: {e}")


def main(args=None) -> int:
    return spin_node(GaitMemoryNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
