"""pi_controller: per-joint PI position control (a thin shell on PIController).

/joint_states + /joint_setpoints -> /joint_commands (volts by default).
Lockstep: the command for stamp t is computed from the joint state and the
setpoint both stamped t. Paced: every joint state is answered with the latest
setpoint; if setpoints stop the last one is held, if joint states stop for
longer than joint_state_timeout the command is zero, and the node says so.
"""
from __future__ import annotations

import time

import numpy as np
from rclpy.node import Node
from sensor_msgs.msg import JointState

from sd2_common import topics
from sd2_common import checks
from sd2_common.ros_utils import (LOCKSTEP_QOS, Rejections, declare_specs, on_live_parameters,
                                  spin_node, stamp_ns)
from sd2_msgs.msg import JointCommand

from .config import PI_SPECS, pi_from_params
from .messages import joint_command_msg


LIVE = {"p": "the proportional gains from the next command on",
        "i": "the integral gains from the next command on (the integral so far is kept)"}


class PIControllerNode(Node):
    def __init__(self) -> None:
        super().__init__("pi_controller")
        self.p, self.pi, self.watchdog = pi_from_params(declare_specs(self, PI_SPECS, live=LIVE))
        on_live_parameters(self, PI_SPECS, self.p, self.set_gains)
        self.dt = float(self.p["control_period"])
        self.lockstep = self.p["lockstep"]
        self.states: dict[int, np.ndarray] = {}
        self.setpoints: dict[int, np.ndarray] = {}
        self.last_setpoint: np.ndarray | None = None
        self.last_setpoint_t = None
        self.last_state_t = None
        self.done_ns = -1
        self.last_command: JointCommand | None = None     # the answer to done_ns, for a re-sent state
        self.resent = 0
        self.rejections = Rejections(self)
        self.pub = self.create_publisher(JointCommand, topics.JOINT_COMMANDS, LOCKSTEP_QOS)
        self.create_subscription(JointState, topics.JOINT_STATES, self.on_state, LOCKSTEP_QOS)
        self.create_subscription(JointState, topics.JOINT_SETPOINTS, self.on_setpoint, LOCKSTEP_QOS)
        if not self.lockstep:
            self.create_timer(0.05, self.on_watchdog)
        self.get_logger().info(f"PI p={self.p['p']} i={self.p['i']} clamp "
                               f"[{self.p['u_min']}, {self.p['u_max']}] V, {'lockstep' if self.lockstep else 'paced'}")

    def set_gains(self, values: dict) -> None:
        """Set new PI gains at run time.

        A controller built from the new values (its checks refuse a bad set),
        carrying on the integral.
        """
        p, pi, _ = pi_from_params(values)
        for k in ("_i_term", "_setpoints"):      # the loop's state, not derived from the gains
            if hasattr(self.pi, k):
                v = getattr(self.pi, k)
                setattr(pi, k, v.copy() if hasattr(v, "copy") else list(v))
        self.p, self.pi = p, pi

    def _checked(self, topic: str, msg: JointState, measured: bool):
        """(stamp, positions) of a valid message, else None (counted, logged)."""
        ns = stamp_ns(msg.header.stamp)
        try:
            q = checks.joint_positions(msg.name, msg.position, topic, measured=measured)
            checks.check_node_stamp(ns, self.rejections.now_ns, self.lockstep, self.done_ns)
        except checks.Rejected as e:
            self.rejections.reject(topic, e)
            return None
        return ns, q

    def on_state(self, msg: JointState) -> None:
        got = self._checked(topics.JOINT_STATES, msg, measured=True)
        if got is None:
            return
        ns, q = got
        self.last_state_t = time.monotonic()   # wall clock: sim time stops with the sim
        if self.lockstep:
            if ns > self.done_ns:
                self.states[ns] = q
                self.try_compute(ns)
            elif ns == self.done_ns and self.last_command is not None:
                self.resent += 1      # the sim re-sent the state: our command may be lost
                self.pub.publish(self.last_command)
        elif self.last_setpoint is not None:
            self.publish(ns, self.pi.compute(self.last_setpoint, q, self.dt))

    def on_setpoint(self, msg: JointState) -> None:
        got = self._checked(topics.JOINT_SETPOINTS, msg, measured=False)
        if got is None:
            return
        ns, q = got
        self.last_setpoint = q
        self.last_setpoint_t = time.monotonic()
        if self.lockstep and ns > self.done_ns:
            self.setpoints[ns] = q
            self.try_compute(ns)

    def try_compute(self, ns: int) -> None:
        if ns in self.states and ns in self.setpoints:
            u = self.pi.compute(self.setpoints.pop(ns), self.states.pop(ns), self.dt)
            self.done_ns = ns
            for d in (self.states, self.setpoints):   # anything older is a re-send
                for k in [k for k in d if k <= ns]:
                    del d[k]
            self.publish(ns, u)

    def publish(self, ns: int, u: np.ndarray) -> None:
        m = joint_command_msg(ns, u)
        self.pub.publish(m)
        self.last_command = m

    def on_watchdog(self) -> None:
        now = time.monotonic()
        dec = self.watchdog.check(now, self.last_setpoint_t, self.last_state_t)
        if dec.changed:
            self.get_logger().warn(f"watchdog: {dec.action}: {dec.reason}")
        if dec.action == "zero" and self.last_state_t is not None:
            self.pi.reset()
            self.publish(self.get_clock().now().nanoseconds, np.zeros(8))

    def close(self) -> None:
        self.rejections.log_summary()


def main(args=None) -> int:
    return spin_node(PIControllerNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
