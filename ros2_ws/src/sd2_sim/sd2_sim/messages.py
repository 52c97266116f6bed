"""The simulator's messages, built from its core's values (message types only, no rclpy).

The one place where an Observation, a GroundTruth or the robot's shapes become
ROS messages: sim_node publishes them, the batch runner writes them into its
bag, so both backends' bags hold the same messages for the same run.
"""
from __future__ import annotations

import math

from geometry_msgs.msg import Point, Vector3
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from sd2_common.robot import JOINT_NAMES
from sd2_common.stamps import to_stamp
from sd2_common.tilt import quaternion_of_tilt
from sd2_msgs.msg import FootForces, GroundTruth

from .visual import robot_shapes

_MARKER = {"box": Marker.CUBE, "sphere": Marker.SPHERE, "cylinder": Marker.CYLINDER,
           "capsule": Marker.CYLINDER}


def clock_msg(ns: int) -> Clock:
    return Clock(clock=to_stamp(ns))


def joint_state_msg(ns: int, obs) -> JointState:
    """Return the measured joints of an Observation: position (pots), velocity, effort."""
    js = JointState()
    js.header.stamp = to_stamp(ns)
    js.name = list(JOINT_NAMES)
    js.position = obs.q.tolist()
    js.velocity = obs.qd.tolist()
    js.effort = obs.effort.tolist()
    return js


def foot_forces_msg(ns: int, obs) -> FootForces:
    """Return the four gauges of an Observation, N."""
    ff = FootForces()
    ff.header.stamp = to_stamp(ns)
    ff.header.frame_id = "sole"
    ff.left_toe, ff.left_heel, ff.right_toe, ff.right_heel = (float(x) for x in obs.gauges)
    return ff


UNKNOWN_YAW_VARIANCE = 1e6
"""rad^2: an inclinometer knows no heading (REP 145: a large variance for an axis without a reading)."""


def imu_msg(ns: int, obs, noise_std: float) -> Imu:
    """Return the torso inclinometer of an Observation (obs.tilt [roll, pitch], rad) as an Imu orientation.

    No angular velocity or acceleration (covariance[0] = -1: not provided, REP 145).
    """
    m = Imu()
    m.header.stamp = to_stamp(ns)
    m.header.frame_id = "torso"
    x, y, z, w = quaternion_of_tilt(float(obs.tilt[0]), float(obs.tilt[1]))
    m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = x, y, z, w
    var = float(noise_std) ** 2
    m.orientation_covariance = [var, 0.0, 0.0, 0.0, var, 0.0, 0.0, 0.0, UNKNOWN_YAW_VARIANCE]
    m.angular_velocity_covariance[0] = -1.0
    m.linear_acceleration_covariance[0] = -1.0
    return m


def ground_truth_msg(ns: int, g) -> GroundTruth:
    """Return a Simulator.ground_truth() as the message (margin -1 when there is no support polygon)."""
    m = GroundTruth()
    m.header.stamp = to_stamp(ns)
    m.header.frame_id = "world"
    m.slope_deg = float(g.slope_deg)
    m.com = Point(x=float(g.com[0]), y=float(g.com[1]), z=float(g.com[2]))
    m.cog_x_slope = float(g.cog_x_slope)
    m.cog_y = float(g.cog_y)
    m.left_heel_x_slope = float(g.left_heel_x_slope)
    m.right_heel_x_slope = float(g.right_heel_x_slope)
    m.foot_length = float(g.foot_length)
    m.torso_roll = float(g.torso_roll)
    m.torso_pitch = float(g.torso_pitch)
    m.torso_yaw = float(g.torso_yaw)
    m.left_contact = bool(g.left_contact)
    m.right_contact = bool(g.right_contact)
    m.contact_forces = [float(x) for x in g.contact_forces]
    m.support_polygon = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in g.support_polygon]
    m.support_margin = float(g.support_margin) if math.isfinite(g.support_margin) else -1.0
    m.fell = bool(g.fell)
    m.fall_reason = g.fall_reason
    return m


class RobotMarkers:
    """The links as shapes in the world frame (Foxglove / RViz 3D view), for one model.

    The Marker messages are built once (type, size, colour, ids: they do not change) and
    only their stamp and pose are written for each call: building 20 Markers from scratch
    cost 1.4 ms, every 10th tick of the sim node. msg() returns the same MarkerArray every
    time (publish it, or serialise it, before the next call); markers_msg() makes a new one.
    """

    def __init__(self, model) -> None:
        self._arr: MarkerArray | None = None
        self.model = model

    def msg(self, ns: int, data) -> MarkerArray:
        shapes = robot_shapes(self.model, data)
        if self._arr is None or len(self._arr.markers) != len(shapes):
            self._arr = MarkerArray()
            for sh in shapes:
                m = Marker()
                m.header.frame_id = "world"
                m.ns, m.id, m.type, m.action = "sd2", sh.id, _MARKER[sh.kind], Marker.ADD
                m.scale = Vector3(x=float(sh.size[0]), y=float(sh.size[1]), z=float(sh.size[2]))
                m.color = ColorRGBA(r=float(sh.rgba[0]), g=float(sh.rgba[1]), b=float(sh.rgba[2]),
                                    a=float(sh.rgba[3]))
                self._arr.markers.append(m)
        stamp = to_stamp(ns)
        for m, sh in zip(self._arr.markers, shapes):
            m.header.stamp = stamp
            p, q = m.pose.position, m.pose.orientation
            p.x, p.y, p.z = sh.pos.tolist()
            q.x, q.y, q.z, q.w = sh.quat.tolist()
        return self._arr


def markers_msg(ns: int, model, data) -> MarkerArray:
    """Return the links as shapes in the world frame, a new message (RobotMarkers.msg)."""
    return RobotMarkers(model).msg(ns, data)
