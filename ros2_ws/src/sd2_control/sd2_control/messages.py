"""The control side's messages, built from its cores' values (message types only, no rclpy).

One place for gait_memory's and pi_controller's messages: the nodes publish
them, the batch runner writes them into its bag.
"""
from __future__ import annotations

from sensor_msgs.msg import JointState

from sd2_common.robot import JOINT_NAMES
from sd2_common.stamps import to_stamp
from sd2_msgs.msg import GaitState, JointCommand


def setpoint_msg(ns: int, q) -> JointState:
    """Return /joint_setpoints: the 8 joint positions the PI loops track, rad."""
    sp = JointState()
    sp.header.stamp = to_stamp(ns)
    sp.name = list(JOINT_NAMES)
    sp.position = [float(x) for x in q]
    return sp


def gait_state_msg(ns: int, gs, setpoint_period: float) -> GaitState:
    """Return the /gait_state of a GaitWalker tick."""
    m = GaitState()
    m.header.stamp = to_stamp(ns)
    m.pp, m.phase, m.setpoint_index = gs.pp, gs.phase, gs.setpoint_index
    m.setpoints_per_phase, m.step_count = gs.setpoints_per_phase, gs.step_count
    m.setpoint_period = setpoint_period
    m.gait_id, m.learned, m.gait_slope_deg = gs.gait_id, gs.learned, float(gs.gait_slope_deg)
    m.holding = gs.holding
    return m


def joint_command_msg(ns: int, u, mode: int = JointCommand.MODE_VOLTAGE) -> JointCommand:
    """Return /joint_commands: the PI loops' output (V in voltage mode)."""
    m = JointCommand()
    m.header.stamp = to_stamp(ns)
    m.mode = mode
    m.name = list(JOINT_NAMES)
    m.command = [float(x) for x in u]
    return m
