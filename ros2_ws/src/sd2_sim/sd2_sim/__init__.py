"""SD-2 simulator core (MuJoCo, no ROS)."""
import os

# Headless always: offscreen EGL rendering, chosen before mujoco is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

# E402: the environment must be set before mujoco loads.
from .robot_params import CONTACT_NAMES, RobotParams, mjcf  # noqa: E402
from .simulator import GroundTruth, Observation, PostureKinematics, Simulator  # noqa: E402
from .terrain import Terrain  # noqa: E402

__all__ = ["CONTACT_NAMES", "RobotParams", "mjcf", "GroundTruth",
           "Observation", "PostureKinematics", "Simulator", "Terrain"]
