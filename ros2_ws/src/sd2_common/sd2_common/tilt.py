"""The torso inclinometer's reading as a quaternion and back. No ROS here.

The simulator's inclinometer gives [roll, pitch] to gravity (rad); /imu
(sensor_msgs/Imu) carries it as the orientation quaternion of
Rz(0) Ry(pitch) Rx(roll) (yaw unknown: 0, its covariance large). The sim
node encodes with `quaternion_of_tilt`, the adaptive unit decodes with
`tilt_of_quaternion`, and the batch runner does both, so both backends hand
the sensor unit the same float64 roll.
"""
from __future__ import annotations

import math
from typing import Sequence


def quaternion_of_tilt(roll: float, pitch: float) -> tuple[float, float, float, float]:
    """Return (x, y, z, w) of the rotation Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    return sr * cp, cr * sp, -sr * sp, cr * cp


def tilt_of_quaternion(x: float, y: float, z: float, w: float) -> tuple[float, float]:
    """Return (roll, pitch) rad of a unit quaternion (x, y, z, w), ZYX Euler angles (the yaw dropped)."""
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    s = 2.0 * (w * y - z * x)
    return roll, math.asin(1.0 if s > 1.0 else -1.0 if s < -1.0 else s)


def through_quaternion(tilt: Sequence[float]) -> tuple[float, float]:
    """Return a [roll, pitch] as the adaptive unit reads it from /imu (encoded, then decoded)."""
    return tilt_of_quaternion(*quaternion_of_tilt(float(tilt[0]), float(tilt[1])))
