"""adaptive_unit: the paper's adaptive unit as a node (a thin shell on AdaptiveUnit + LearningDriver).

/foot_forces + /gait_state (+ /imu for the climb's roll reflex, + /joint_states' efforts for its seat reflex)
-> /pp_corrections and /adaptive_unit/state.
The forces of time t are judged against the gait state emitted at t - period
(the phase the robot is executing). In lockstep every force stamp is answered
with a correction (all-zero delta when no joint changes), so the gait memory
can wait for it. Neuron values are written to neurons_out at the end of a
static round and at shutdown.
"""
from __future__ import annotations

import dataclasses
import time

import numpy as np
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState

from sd2_common import topics
from sd2_common import checks
from sd2_common.ros_utils import (LOCKSTEP_QOS, Rejections, declare_specs, on_live_parameters,
                                  spin_node, stamp_ns)
from sd2_common.fileio import FAILED_SUFFIX
from sd2_common.ticks import TickPairer
from sd2_msgs.msg import AdaptiveUnitState, FootForces, GaitState, PPCorrection

from .config import AU_SPECS, au_from_params
from .messages import correction_msg, publishes_correction, state_msg

# wall seconds of foot forces with no /imu reading before the node says why nothing moves
NO_IMU_WARN_S = 3.0
LIVE = {k: "the learning constant from the next training step on"
        for k in ("c1", "c2", "dq_deg", "eps_units")}


class AdaptiveUnitNode(Node):
    def __init__(self) -> None:
        super().__init__("adaptive_unit")
        self.p, self.driver = au_from_params(declare_specs(self, AU_SPECS, live=LIVE))
        c0 = self.driver.config
        on_live_parameters(self, AU_SPECS, self.p, self.set_learning_constants)
        self.lockstep = self.p["lockstep"]
        self.pairer = TickPairer()
        # the roll reflex reads the torso inclinometer: the forces of a stamp wait for its /imu reading
        self.tilt_in = c0.reads_tilt
        # the seat (and lateral) reflex reads the joint efforts: the forces of a stamp wait for its joint state
        self.effort_in = c0.reads_effort
        self.first_forces_wall: float | None = None   # no /imu yet: when the first forces came (the warning)
        self.imu_seen = self.imu_warned = False
        self.effort_seen = self.effort_warned = False
        self.tilts: dict[int, tuple[float, float]] = {}      # stamp -> (roll, pitch), not yet paired
        self.efforts: dict[int, np.ndarray] = {}             # stamp -> joint efforts (N m), not yet paired
        self.waiting: dict[int, np.ndarray] = {}             # stamp -> forces that wait for their tilt / efforts
        self.latest_tilt: tuple[float, float] | None = None  # paced mode: the last reading
        self.latest_effort: np.ndarray | None = None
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
        if self.tilt_in:
            self.create_subscription(Imu, topics.IMU, self.on_imu, LOCKSTEP_QOS)
        if self.effort_in:
            self.create_subscription(JointState, topics.JOINT_STATES, self.on_joint_state, LOCKSTEP_QOS)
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
            checks.check_node_stamp(ns, self.rejections.now_ns, self.lockstep, self.done_ns)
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
        if (self.tilt_in and not self.imu_seen) or (self.effort_in and not self.effort_seen):
            self.warn_missing()
        if not self.lockstep:
            if ns > self.done_ns:
                self.process(ns, (f, self.latest_tilt, self.latest_effort), self.latest_state)
            return
        if ns <= self.pairer.last_ns:
            if ns == self.done_ns and self.last_correction is not None:
                self.resent += 1      # a re-sent reading: answer it again, the same correction
                self.pub_c.publish(self.last_correction)
            return
        self.waiting[ns] = f
        self.try_pair(ns)

    def warn_missing(self) -> None:
        """Say once per input why forces go unanswered (lockstep) or a reflex is silent (paced): no /imu, no efforts."""
        now = time.monotonic()
        if self.first_forces_wall is None:
            self.first_forces_wall = now
            return
        if now - self.first_forces_wall <= NO_IMU_WARN_S:
            return
        if self.effort_in and not self.effort_seen and not self.effort_warned:
            self.effort_warned = True
            self.get_logger().warn(
                f"no {topics.JOINT_STATES} reading with 8 joint efforts in {NO_IMU_WARN_S:.0f} s of foot forces: the "
                "seat reflex (su_seat_reflex, climb) reads the ankle-roll efforts; have the robot driver publish "
                "effort (N m), or set su_seat_reflex false" + (" (lockstep: the forces wait for it)" if self.lockstep
                                                               else ""))
        if self.tilt_in and not self.imu_seen and not self.imu_warned:
            self.imu_warned = True
            self.get_logger().warn(
                f"no {topics.IMU} reading in {NO_IMU_WARN_S:.0f} s of foot forces: the roll reflex "
                "(su_roll_reflex, climb) reads the torso inclinometer; start sim_node with publish_imu true, "
                "or set su_roll_reflex false" + (" (lockstep: the forces wait for it)" if self.lockstep else ""))

    def on_imu(self, msg: Imu) -> None:
        self.imu_seen = True
        ns = stamp_ns(msg.header.stamp)
        q = msg.orientation
        try:
            tilt = checks.tilt_quaternion(q.x, q.y, q.z, q.w)
        except checks.Rejected as e:
            return self.rejections.reject(topics.IMU, e)
        if not self._stamp_ok(topics.IMU, ns):
            return
        if not self.lockstep:
            self.latest_tilt = tilt
            return
        if ns <= self.pairer.last_ns:
            return                    # a re-sent reading of a tick already answered
        self.tilts[ns] = tilt
        self.try_pair(ns)

    def on_joint_state(self, msg: JointState) -> None:
        ns = stamp_ns(msg.header.stamp)
        try:
            effort = checks.joint_efforts(msg.name, msg.effort)
        except checks.Rejected as e:
            return self.rejections.reject(topics.JOINT_STATES, e)
        if not self._stamp_ok(topics.JOINT_STATES, ns):
            return
        self.effort_seen = True
        if not self.lockstep:
            self.latest_effort = effort
            return
        if ns <= self.pairer.last_ns:
            return
        self.efforts[ns] = effort
        self.try_pair(ns)

    def try_pair(self, ns: int) -> None:
        """Hand the forces of stamp ns to the pairer once the readings they wait for (tilt, efforts) are in."""
        if ns not in self.waiting or (self.tilt_in and ns not in self.tilts) or (
                self.effort_in and ns not in self.efforts):
            for d in (self.tilts, self.efforts):
                for k in [k for k in d if k < ns - self.pairer.keep_ns]:
                    del d[k]          # readings whose forces never came (lost at start-up)
            return
        f = self.waiting.pop(ns)
        tilt = self.tilts.pop(ns) if self.tilt_in else None
        effort = self.efforts.pop(ns) if self.effort_in else None
        if self.pairer.add_forces(ns, (f, tilt, effort)):
            self.try_step()

    def try_step(self) -> None:
        for ns, ft, gs in self.pairer.ready():
            self.process(ns, ft, gs)

    def process(self, ns: int, ft: tuple, gs: GaitState | None) -> None:
        f, tilt, effort = ft
        res = self.driver.on_tick(f, gs, effort, tilt)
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
