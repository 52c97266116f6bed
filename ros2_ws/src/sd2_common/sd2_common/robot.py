"""The robot's joint order (docs/conventions.md): every 8-vector in the project uses it.

No ROS here.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

JOINT_NAMES: tuple[str, ...] = (
    "left_hip_pitch", "left_hip_roll", "left_ankle_pitch", "left_ankle_roll",
    "right_hip_pitch", "right_hip_roll", "right_ankle_pitch", "right_ankle_roll",
)
"""Conventions order of the 8 joints."""

N_JOINTS = len(JOINT_NAMES)
"""Length of every joint vector."""


def by_joint_name(names: Sequence[str], values: Sequence[float], what: str = "values",
                  unnamed_ok: bool = False) -> np.ndarray:
    """Return the 8 values of a message that names its joints, in the conventions order.

    `names` must be the robot's 8 joints, each once, in any order (with
    `unnamed_ok`, an empty `names` means the values are in the conventions
    order already). Raises ValueError saying what is wrong: other names, a
    wrong length, a non-finite value."""
    from .checks import joint_vector     # the one implementation (raises checks.Rejected, a ValueError)
    return joint_vector(names, values, what, unnamed_ok=unnamed_ok)
