"""Every sd2_msgs interface is built, imports, and survives a CDR round trip with its values intact."""
import math

import pytest
from geometry_msgs.msg import Point
from rclpy.serialization import deserialize_message, serialize_message

from sd2_msgs.msg import (AdaptiveUnitState, FootForces, GaitState, GroundTruth, JointCommand,
                          PPCorrection)
from sd2_msgs.srv import ResetRobot, SetTerrain

JOINTS = ["left_hip_pitch", "left_hip_roll", "left_ankle_pitch", "left_ankle_roll",
          "right_hip_pitch", "right_hip_roll", "right_ankle_pitch", "right_ankle_roll"]


def roundtrip(msg):
    data = serialize_message(msg)
    assert isinstance(data, bytes) and len(data) > 4
    return deserialize_message(data, type(msg))


def stamped(msg, sec=12, nanosec=28_000_000):
    msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
    return msg


def test_foot_forces():
    m = stamped(FootForces(left_toe=61.25, left_heel=0.5, right_toe=-0.1, right_heel=58.0))
    r = roundtrip(m)
    assert (r.left_toe, r.left_heel, r.right_toe, r.right_heel) == (61.25, 0.5, -0.1, 58.0)
    assert (r.header.stamp.sec, r.header.stamp.nanosec) == (12, 28_000_000)


def test_joint_command():
    m = stamped(JointCommand(mode=JointCommand.MODE_TORQUE, name=JOINTS,
                             command=[0.5 * i - 2 for i in range(8)]))
    r = roundtrip(m)
    assert r.mode == JointCommand.MODE_TORQUE == 1 and JointCommand.MODE_VOLTAGE == 0
    assert list(r.name) == JOINTS and list(r.command) == [0.5 * i - 2 for i in range(8)]


def test_gait_state():
    m = stamped(GaitState(pp=2, phase=2, setpoint_index=249, setpoints_per_phase=250, step_count=7,
                          setpoint_period=0.028, gait_id="slope_+5.0deg", learned=True,
                          gait_slope_deg=float("nan"), holding=True))
    r = roundtrip(m)
    assert (r.pp, r.phase, r.setpoint_index, r.setpoints_per_phase, r.step_count) == (2, 2, 249, 250, 7)
    assert r.setpoint_period == 0.028 and r.gait_id == "slope_+5.0deg" and r.learned and r.holding
    assert math.isnan(r.gait_slope_deg)


def test_pp_correction():
    delta = [0.0] * 8
    delta[0] = delta[4] = 0.015 * math.pi / 180
    m = stamped(PPCorrection(mode=PPCorrection.MODE_PSEUDO_DYNAMIC, pp=6, training_step=1850,
                             name=JOINTS, delta=delta))
    r = roundtrip(m)
    assert r.mode == 1 and r.pp == 6 and r.training_step == 1850 and list(r.delta) == delta


def test_adaptive_unit_state():
    m = stamped(AdaptiveUnitState(training_step=550, round=2, pp=2, df=-12.5, df_bal=-20.0,
                                  df_error=-7.5, z=0.3, ud=1, joint=1, direction=-1,
                                  dq=0.00026, w=[10.0, 0.2, -0.1], v=[0.1 * i for i in range(12)],
                                  joint_change=[0.01] * 8, converged=False, active=True))
    r = roundtrip(m)
    assert (r.training_step, r.round, r.pp, r.ud, r.joint, r.direction) == (550, 2, 2, 1, 1, -1)
    assert (r.df, r.df_bal, r.df_error, r.z, r.dq) == (-12.5, -20.0, -7.5, 0.3, 0.00026)
    assert list(r.w) == [10.0, 0.2, -0.1] and list(r.v) == [0.1 * i for i in range(12)]
    assert list(r.joint_change) == [0.01] * 8 and r.active and not r.converged


def test_ground_truth():
    poly = [Point(x=0.1, y=0.05, z=0.0), Point(x=-0.06, y=0.05, z=0.0), Point(x=0.0, y=0.11, z=0.0)]
    m = stamped(GroundTruth(slope_deg=5.0, com=Point(x=0.02, y=0.07, z=0.65), cog_x_slope=0.021,
                            cog_y=0.07, left_heel_x_slope=0.0, right_heel_x_slope=-0.08,
                            foot_length=0.16, torso_roll=0.01, torso_pitch=-0.02,
                            left_contact=True, right_contact=False,
                            contact_forces=[60.0, 50.0, 9.0, 0.0, 0.0, 0.0], support_polygon=poly,
                            support_margin=0.012, fell=False, fall_reason=""))
    r = roundtrip(m)
    assert (r.com.x, r.com.y, r.com.z) == (0.02, 0.07, 0.65)
    assert [(p.x, p.y) for p in r.support_polygon] == [(p.x, p.y) for p in poly]
    assert list(r.contact_forces) == [60.0, 50.0, 9.0, 0.0, 0.0, 0.0]
    assert r.left_contact and not r.right_contact and r.support_margin == 0.012


@pytest.mark.parametrize("srv", [SetTerrain, ResetRobot])
def test_services_roundtrip(srv):
    req = srv.Request(kind=1, slope_deg=-7.5, course_start=0.3)
    r = roundtrip(req)
    assert (r.kind, r.slope_deg, r.course_start) == (1, -7.5, 0.3)
    res = roundtrip(srv.Response(success=True, message="ok"))
    assert res.success and res.message == "ok"
    assert SetTerrain.Request.COURSE == 2


def test_robot_markers_reused_message_is_a_fresh_one_with_the_new_poses():
    import numpy as np
    from sd2_sim import RobotParams, Simulator, Terrain
    from sd2_sim.messages import RobotMarkers, markers_msg
    from sd2_sim.visual import robot_shapes
    sim = Simulator(RobotParams(), seed=0)
    sim.reset(Terrain.course(5.0, 0.3))
    rm = RobotMarkers(sim.model)
    first = roundtrip(rm.msg(0, sim.data))
    for k in range(1, 30):
        sim.step(np.full(8, 3.0 * math.sin(k / 5)))
    ns = 29 * 28_000_000
    again = rm.msg(ns, sim.data)
    assert roundtrip(again) == roundtrip(markers_msg(ns, sim.model, sim.data))
    shapes = robot_shapes(sim.model, sim.data)
    assert len(again.markers) == len(shapes) == len(first.markers) > 10
    for m, sh in zip(again.markers, shapes):
        assert (m.pose.position.x, m.pose.position.y, m.pose.position.z) == tuple(sh.pos.tolist())
        assert (m.header.stamp.sec, m.header.stamp.nanosec) == (0, ns)
    moved = [a.pose != b.pose for a, b in zip(first.markers, again.markers)]
    assert sum(moved) > 10        # the robot moved: the reused message carries the new poses
