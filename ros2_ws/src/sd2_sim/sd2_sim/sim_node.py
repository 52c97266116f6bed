"""sim_node: the SD-2 simulator as a ROS 2 node (a thin shell on Simulator).

Publishes /clock, /joint_states, /foot_forces, /ground_truth and (publish_imu) /imu; takes
/joint_commands. Lockstep (default): after ~/start it publishes the state of
t_k and advances one control period only when the command stamped t_k has
arrived: deterministic, as fast as the graph allows. Paced: a wall timer
steps at real_time_factor with the latest command, as a robot driver would.
"""
from __future__ import annotations

import time

import numpy as np
from rosgraph_msgs.msg import Clock
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from sd2_msgs.msg import FootForces, GroundTruth, JointCommand
from sd2_msgs.srv import ResetRobot, SetTerrain

from sd2_common import checks, topics
from sd2_common.robot import by_joint_name
from sd2_common.ros_utils import LOCKSTEP_QOS, Rejections, declare_specs, spin_node, stamp_ns

from .config import SIM_SPECS, sim_setup
from .terrain import Terrain
from .messages import RobotMarkers, clock_msg, foot_forces_msg, ground_truth_msg, imu_msg, joint_state_msg
from .visual import FrameRecorder

_KINDS = {SetTerrain.Request.LEVEL: "level", SetTerrain.Request.SLOPE: "slope",
          SetTerrain.Request.COURSE: "course"}
_MODES = {"voltage": JointCommand.MODE_VOLTAGE, "torque": JointCommand.MODE_TORQUE}


def _terrain(kind: int, slope_deg: float, course_start: float) -> Terrain:
    name = _KINDS.get(int(kind))
    if name is None:
        raise ValueError(f"unknown terrain kind {kind}")
    if name == "level":
        return Terrain.level()
    if name == "slope":
        return Terrain.slope(slope_deg)
    return Terrain.course(slope_deg, course_start)


class SimNode(Node):
    def __init__(self) -> None:
        super().__init__("sim_node")
        p = declare_specs(self, SIM_SPECS)
        self.setup = sim_setup(p)
        self.sim = self.setup.simulator()
        self.markers = RobotMarkers(self.sim.model)    # the MarkerArray, built once, re-posed
        self.obs = self.sim.reset(self.setup.terrain, self.setup.q0, self.setup.x0, seed=self.setup.seed)
        self.lockstep = p["lockstep"]
        self.period_ns = int(round(self.setup.robot.control_period * 1e9))
        self.offset_ns = int(round(p["time_offset"] * 1e9))
        self.tick = 0
        self.mode = _MODES[self.setup.robot.actuator_mode]
        self.gt_enabled = p["publish_ground_truth"]
        self.imu_enabled = p["publish_imu"]
        self.tilt_std = self.setup.robot.tilt_noise_std
        self.command = np.zeros(8)
        self.last_command_wall = None
        self.command_timeout = p["command_timeout"]
        self.rejections = Rejections(self)
        self.bands = checks.Bands.from_robot(self.setup.robot)
        # paced: a command older than the command timeout (in sim time) is not applied
        self.command_max_age_s = p["command_timeout"] * p["real_time_factor"]
        self.stale = 0
        self.started = False
        self._fall_logged = False

        self.pub_clock = self.create_publisher(Clock, topics.CLOCK, LOCKSTEP_QOS)
        self.pub_js = self.create_publisher(JointState, topics.JOINT_STATES, LOCKSTEP_QOS)
        self.pub_ff = self.create_publisher(FootForces, topics.FOOT_FORCES, LOCKSTEP_QOS)
        self.pub_gt = self.create_publisher(GroundTruth, topics.GROUND_TRUTH, LOCKSTEP_QOS)
        self.pub_imu = self.create_publisher(Imu, topics.IMU, LOCKSTEP_QOS) if self.imu_enabled else None
        self.marker_every = p["marker_every"]
        self.pub_markers = self.create_publisher(MarkerArray, topics.ROBOT_MARKERS, LOCKSTEP_QOS)
        self.video = FrameRecorder.from_params(p, self.setup.robot.control_period)
        self.create_subscription(JointCommand, topics.JOINT_COMMANDS, self.on_command, LOCKSTEP_QOS)
        self.create_service(Trigger, "~/start", self.on_start)
        self.create_service(SetTerrain, "~/set_terrain", self.on_set_terrain)
        self.create_service(ResetRobot, "~/reset", self.on_reset)
        self._last_publish_wall = time.monotonic()
        if self.lockstep:
            # Re-send the current state if the graph stalls (a late joiner);
            # every consumer handles a stamp once, so repeats are harmless.
            self.create_timer(2.0, self.on_stall_check)
        else:
            self.create_timer(self.setup.robot.control_period / p["real_time_factor"], self.on_paced_tick)
            self.started = True
        self.get_logger().info(
            f"SD-2 on {self.setup.terrain.kind} {self.setup.terrain.slope_deg:+.1f} deg, "
            f"{'lockstep (waiting for ~/start)' if self.lockstep else 'paced'}, "
            f"period {self.setup.robot.control_period * 1e3:.1f} ms, actuators {self.setup.robot.actuator_mode}")

    # ---- time
    def now_ns(self) -> int:
        return self.offset_ns + self.tick * self.period_ns

    # ---- publishing
    def publish_state(self) -> None:
        ns = self.now_ns()
        o = self.obs
        self.pub_clock.publish(clock_msg(ns))
        self.pub_js.publish(joint_state_msg(ns, o))
        if self.pub_imu is not None:     # before the forces: the adaptive unit pairs the two by stamp
            self.pub_imu.publish(imu_msg(ns, o, self.tilt_std))
        self.pub_ff.publish(foot_forces_msg(ns, o))
        if self.gt_enabled:
            self.pub_gt.publish(ground_truth_msg(ns, self.sim.ground_truth()))
        if self.marker_every and self.tick % self.marker_every == 0:
            self.pub_markers.publish(self.markers.msg(ns, self.sim.data))
        self.video.on_tick(self.tick, self.sim)
        if o.fell and not self._fall_logged:
            self._fall_logged = True
            self.get_logger().error(f"robot fell at t={ns * 1e-9:.3f} s: {o.fall_reason}")
        self._last_publish_wall = time.monotonic()

    def close(self) -> None:
        self.rejections.log_summary()
        n = self.video.close()
        if n:
            self.get_logger().info(f"wrote {n} frames to {self.video.path}")

    # ---- commands
    def _parse(self, msg: JointCommand) -> np.ndarray | None:
        """Return the command as 8 values in the conventions order, or None (logged, counted).

        Mode, names, length, finiteness, the amplifier's band, and in paced mode
        a stamp neither older than the command timeout nor ahead of the sim's
        clock.
        """
        try:
            if msg.mode != self.mode:
                raise checks.Rejected("wrong_mode", f"mode {msg.mode} but the actuators are in "
                                                    f"{self.setup.robot.actuator_mode} mode")
            cmd = checks.joint_command(msg.name, msg.command, self.bands)
            if not self.lockstep:
                checks.check_stamp(stamp_ns(msg.header.stamp), self.now_ns(), self.command_max_age_s)
            return cmd
        except checks.Rejected as e:
            self.rejections.reject(topics.JOINT_COMMANDS, e)
            return None

    def on_command(self, msg: JointCommand) -> None:
        cmd = self._parse(msg)
        if cmd is None:
            return
        if not self.lockstep:
            self.command = cmd
            self.last_command_wall = time.monotonic()
            return
        if not self.started:
            return
        ns = stamp_ns(msg.header.stamp)
        if ns != self.now_ns():
            self.stale += 1      # an answer to an older (re-sent) state: already stepped
            return
        self.advance(cmd)

    def advance(self, cmd: np.ndarray) -> None:
        self.obs = self.sim.step(cmd)
        self.tick += 1
        self.publish_state()

    # ---- timers
    def on_paced_tick(self) -> None:
        cmd = self.command
        if self.last_command_wall is None or time.monotonic() - self.last_command_wall > self.command_timeout:
            cmd = np.zeros(8)
        self.advance(cmd)

    def on_stall_check(self) -> None:
        if self.started and time.monotonic() - self._last_publish_wall > 2.0:
            self.get_logger().warn(f"no command for t={self.now_ns() * 1e-9:.3f} s in 2 s; re-sending the state")
            self.publish_state()

    # ---- services
    def on_start(self, req, res):
        if not self.started:
            self.started = True
            self.publish_state()
        res.success, res.message = True, f"running at t={self.now_ns() * 1e-9:.3f} s"
        return res

    def on_set_terrain(self, req, res):
        try:
            self.sim.set_terrain(_terrain(req.kind, req.slope_deg, req.course_start))
            res.success, res.message = True, f"terrain {self.sim.terrain}"
        except ValueError as e:
            res.success, res.message = False, str(e)
            self.get_logger().error(f"set_terrain rejected: {e}")
        return res

    def on_reset(self, req, res):
        try:
            terrain = _terrain(req.kind, req.slope_deg, req.course_start)
            q = self.setup.q0
            if req.name:
                q = by_joint_name(req.name, req.position, "reset position")
            self.obs = self.sim.reset(terrain, q, float(req.x))
            self._fall_logged = False
            res.success, res.message = True, f"reset on {terrain}"
            if self.started:
                self.publish_state()
        except ValueError as e:
            res.success, res.message = False, str(e)
            self.get_logger().error(f"reset rejected: {e}")
        return res


def main(args=None) -> int:
    return spin_node(SimNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
