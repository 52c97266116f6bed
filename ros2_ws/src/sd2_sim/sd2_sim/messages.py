"""The simulator's messages, built from its core's values (message types only, no rclpy).

The one place where an Observation, a GroundTruth or the robot's shapes become
ROS messages: sim_node publishes them, the batch runner writes them into its
bag, so both backends' bags hold the same messages for the same run.
"""
from __future__ import annotations

import math

from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from sd2_common.robot import JOINT_NAMES
from sd2_common.stamps import to_stamp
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
    m.left_contact = bool(g.left_contact)
    m.right_contact = bool(g.right_contact)
    m.contact_forces = [float(x) for x in g.contact_forces]
    m.support_polygon = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in g.support_polygon]
    m.support_margin = float(g.support_margin) if math.isfinite(g.support_margin) else -1.0
    m.fell = bool(g.fell)
    m.fall_reason = g.fall_reason
    return m


def markers_msg(ns: int, model, data) -> MarkerArray:
    """Return the links as shapes in the world frame (Foxglove / RViz 3D view)."""
    stamp = to_stamp(ns)
    arr = MarkerArray()
    for sh in robot_shapes(model, data):
        m = Marker()
        m.header.stamp = stamp
        m.header.frame_id = "world"
        m.ns, m.id, m.type, m.action = "sd2", sh.id, _MARKER[sh.kind], Marker.ADD
        m.pose = Pose(position=Point(x=float(sh.pos[0]), y=float(sh.pos[1]), z=float(sh.pos[2])),
                      orientation=Quaternion(x=float(sh.quat[0]), y=float(sh.quat[1]),
                                             z=float(sh.quat[2]), w=float(sh.quat[3])))
        m.scale = Vector3(x=float(sh.size[0]), y=float(sh.size[1]), z=float(sh.size[2]))
        m.color = ColorRGBA(r=float(sh.rgba[0]), g=float(sh.rgba[1]), b=float(sh.rgba[2]), a=float(sh.rgba[3]))
        arr.markers.append(m)
    return arr
