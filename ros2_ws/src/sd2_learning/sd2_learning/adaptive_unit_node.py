"""adaptive_unit: the paper's adaptive unit as a node (a thin shell on AdaptiveUnit + LearningDriver).

/foot_forces + /gait_state -> /pp_corrections and /adaptive_unit/state.
The forces of time t are judged against the gait state emitted at t - period
(the phase the robot is executing). In lockstep every force stamp is answered
with a correction (all-zero delta when no joint changes), so the gait memory
can wait for it. Neuron values are written to neurons_out at the end of a
static round and at shutdown.
"""
from __future__ import annotations

import dataclasses

import numpy as np
from rclpy.node import Node

from sd2_common import topics
from sd2_common import checks
from sd2_common.ros_utils import (LOCKSTEP_QOS, Rejections, declare_specs, on_live_parameters,
                                  spin_node, stamp_ns)
from sd2_common.fileio import FAILED_SUFFIX
from sd2_common.ticks import TickPairer
from sd2_msgs.msg import AdaptiveUnitState, FootForces, GaitState, PPCorrection

from .config import AU_SPECS, au_from_params
from .messages import correction_msg, publishes_correction, state_msg

LIVE = {k: "the learning constant from the next training step on"
        for k in ("c1", "c2", "dq_deg", "eps_units")}


class AdaptiveUnitNode(Node):
    def __init__(self) -> None:
        super().__init__("adaptive_unit")
        self.p, self.driver = au_from_params(declare_specs(self, AU_SPECS, live=LIVE))
        if self.driver.config.su_lateral_reflex:
            # the reflex reads the joint efforts, which only the batch runner passes today (docs/climb.md)
            raise ValueError("adaptive_unit: su_lateral_reflex runs in the batch backend only (no /joint_states "
                             "effort input in the node yet)")
        on_live_parameters(self, AU_SPECS, self.p, self.set_learning_constants)
        self.lockstep = self.p["lockstep"]
        self.pairer = TickPairer()
        self.latest_state: GaitState | None = None
        self.done_ns = -1
        self.last_correction: PPCorrection | None = None   # the answer to done_ns, for a re-sent reading
        self.resent = 0
        self.rejections = Rejections(self)
        self.saved = False
        self.pub_c = self.create_publisher(PPCorrection, topics.PP_CORRECTIONS, LOCKSTEP_QOS)
        self.pub_s = self.create_publisher(AdaptiveUnitState, topics.ADAPTIVE_UNIT_STATE, LOCKSTEP_QOS)
        self.create_subscription(FootForces, topics.FOOT_FORCES, self.on_forces, LOCKSTEP_QOS)
        self.create_subscription(GaitState, topics.GAIT_STATE, self.on_gait_state, LOCKSTEP_QOS)
        c = self.driver.config
        a = self.driver.au.params
        self.get_logger().info(
            f"mode {c.mode}, pp {c.pp}, c1={a.c1} c2={a.c2} dq={a.dq_deg} deg eps={a.eps_units} x{a.force_unit_n} N, "
            f"round {self.p['round']}, neurons from {self.p['neurons_in'] or 'zero'}")

    def set_learning_constants(self, values: dict) -> None:
        """Set c1, c2, dq and eps at run time (between rounds, or during one).

        Validated as a whole by AUParams before the unit uses them.
        """
        au = self.driver.au
        new = dataclasses.replace(au.params, **{k: values[k] for k in LIVE})
        new.validate()
        au.params = new
        self.p = values

    def _stamp_ok(self, topic: str, ns: int) -> bool:
        try:
            checks.check_node_stamp(ns, self.rejections.now_ns(), self.lockstep, self.done_ns)
            return True
        except checks.Rejected as e:
            self.rejections.reject(topic, e)
            return False

    def on_gait_state(self, msg: GaitState) -> None:
        ns = stamp_ns(msg.header.stamp)
        try:
            checks.gait_position(msg.pp, msg.phase, msg.setpoint_index, msg.setpoints_per_phase,
                                 msg.setpoint_period)
        except checks.Rejected as e:
            return self.rejections.reject(topics.GAIT_STATE, e)
        if not self._stamp_ok(topics.GAIT_STATE, ns):
            return
        self.latest_state = msg
        if self.lockstep:
            self.pairer.add_state(ns, msg, int(round(msg.setpoint_period * 1e9)))
            self.try_step()

    def on_forces(self, msg: FootForces) -> None:
        ns = stamp_ns(msg.header.stamp)
        try:
            f = checks.gauges([msg.left_toe, msg.left_heel, msg.right_toe, msg.right_heel])
        except checks.Rejected as e:
            return self.rejections.reject(topics.FOOT_FORCES, e)
        if not self._stamp_ok(topics.FOOT_FORCES, ns):
            return
        if not self.lockstep:
            if ns > self.done_ns:
                self.process(ns, f, self.latest_state)
            return
        if self.pairer.add_forces(ns, f):
            self.try_step()
        elif ns == self.done_ns and self.last_correction is not None:
            self.resent += 1      # a re-sent reading: answer it again, the same correction
            self.pub_c.publish(self.last_correction)

    def try_step(self) -> None:
        for ns, f, gs in self.pairer.ready():
            self.process(ns, f, gs)

    def process(self, ns: int, f: np.ndarray, gs: GaitState | None) -> None:
        res = self.driver.on_tick(f, gs)
        self.done_ns = max(self.done_ns, ns)
        if publishes_correction(res, self.lockstep):
            c = correction_msg(ns, res, self.driver.config.mode)
            self.pub_c.publish(c)
            self.last_correction = c
        if res.decision is not None:
            self.pub_s.publish(state_msg(ns, res))
        if res.done and not self.saved:
            self.save()
            self.get_logger().info(f"round over after {self.driver.steps} training steps: "
                                   f"{'converged' if self.driver.converged else 'NOT converged'}")

    def save(self, failed: bool = False) -> None:
        """Write the neuron values to neurons_out.

        with `failed` (the round was cut short because the launcher died) to
        neurons_out + '.failed'.
        """
        if self.p["neurons_out"]:
            path = self.p["neurons_out"] + (FAILED_SUFFIX if failed else "")
            self.driver.save(path)
            self.get_logger().info(f"neuron values written to {path}")
        self.saved = True

    def close(self) -> None:
        self.rejections.log_summary()
        if not self.saved and self.driver.config.mode != "off":
            self.save(failed=getattr(self, "orphaned", False))


def main(args=None) -> int:
    return spin_node(AdaptiveUnitNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
