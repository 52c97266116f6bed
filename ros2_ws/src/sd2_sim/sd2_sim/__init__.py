"""SD-2 simulator core (MuJoCo, no ROS)."""
from .robot_params import CONTACT_NAMES, JOINT_NAMES, RobotParams, mjcf
from .simulator import GroundTruth, Observation, PostureKinematics, Simulator
from .terrain import Terrain

__all__ = ["CONTACT_NAMES", "JOINT_NAMES", "RobotParams", "mjcf", "GroundTruth",
           "Observation", "PostureKinematics", "Simulator", "Terrain"]
