"""SD-2 simulator core (MuJoCo, no ROS)."""
import os

# Headless always: offscreen EGL rendering, chosen before mujoco is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

# noqa: E402 below: the environment must be set before mujoco loads.
from .robot_params import CONTACT_NAMES, RobotParams, mjcf
from .simulator import GroundTruth, Observation, PostureKinematics, Simulator
from .terrain import Terrain

__all__ = ["CONTACT_NAMES", "RobotParams", "mjcf", "GroundTruth",
           "Observation", "PostureKinematics", "Simulator", "Terrain"]
