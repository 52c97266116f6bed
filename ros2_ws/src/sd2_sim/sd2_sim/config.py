"""sim_node parameters -> Simulator, terrain, initial posture. No ROS here."""
from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Mapping

import numpy as np

from sd2_common.params import ParamSpec, dataclass_specs, resolve, round_seed

from .robot_params import RobotParams
from .terrain import KINDS, MAX_SLOPE_DEG, Terrain
from .visual import SIDE_VIEW, VIDEO_SIZE

SIM_SPECS: dict[str, ParamSpec] = {
    **dataclass_specs(RobotParams, ranges={
        "control_period": (0.001, 1.0), "timestep": (1e-4, 0.01),
        "gauge_noise_std": (0.0, 50.0), "pot_noise_std": (0.0, 0.1),
        "friction": (0.01, 5.0), "fall_tilt_deg": (1.0, 90.0)}),
    "terrain": ("level", f"ground: one of {KINDS}", None),
    "slope_deg": (0.0, "slope, deg, uphill positive (slope and course)", (-MAX_SLOPE_DEG, MAX_SLOPE_DEG)),
    "course_start": (0.3, "m along x where the course turns into the slope", (-10.0, 100.0)),
    "course_blend": (0.0, "m of ground over which a course's inclination grows to slope_deg in pieces of at most "
                     "1 deg (a staged course); 0: one edge", (0.0, 10.0)),
    "start_x": (0.0, "m, where along the ground the robot stands at reset", (-100.0, 100.0)),
    "initial_positions": ([], "rad, 8 joint angles at reset (empty: zeros; the launcher passes the gait's PP0)", None),
    "seed": (0, "run seed; the sensor noise of round r uses round_seed(seed, r)", (0, 2**31 - 1)),
    "round": (1, "round number of the run (a fresh sensor-noise stream per round)", (1, 100000)),
    "lockstep": (True, "advance only when the command for the current time arrived", None),
    "real_time_factor": (1.0, "paced mode: sim seconds per wall second", (0.01, 100.0)),
    "time_offset": (0.0, "s added to sim time in every stamp (continues /clock across rounds)", (0.0, 1e7)),
    "publish_ground_truth": (True, "publish /ground_truth (simulation only)", None),
    "publish_imu": (False, "publish the torso inclinometer on /imu (sensor_msgs/Imu: roll and pitch to gravity; "
                    "the climb's roll reflex reads it)", None),
    "marker_every": (10, "publish /robot_markers every N ticks (0: never)", (0, 100000)),
    "video_path": ("", "write a rendered GIF of the run here at shutdown (empty: no rendering)", None),
    "video_every": (25, "ticks between video frames", (1, 100000)),
    "video_width": (VIDEO_SIZE[0], "px, video frame width", (16, 1280)),
    "video_height": (VIDEO_SIZE[1], "px, video frame height", (16, 960)),
    "video_azimuth": (SIDE_VIEW["azimuth"], "deg, camera azimuth (90: from the robot's right side, the slope "
                      "in profile)", (-360.0, 360.0)),
    "video_elevation": (SIDE_VIEW["elevation"], "deg, camera elevation (negative: from above)", (-90.0, 90.0)),
    "video_distance": (SIDE_VIEW["distance"], "m, camera distance from the robot's COG", (0.2, 20.0)),
    "command_timeout": (0.5, "paced mode: s of wall time without commands before commanding zero", (0.001, 60.0)),
}


def robot_params_from(p: Mapping[str, Any]) -> RobotParams:
    kw = {}
    for f in fields(RobotParams):
        v = p[f.name]
        kw[f.name] = tuple(v) if isinstance(v, list) else v
    return RobotParams(**kw)


def terrain_from(p: Mapping[str, Any]) -> Terrain:
    kind = p["terrain"]
    if kind == "level":
        if p["slope_deg"] != 0.0:
            kind = "slope"   # a slope given with the default terrain means a plane of that slope
        else:
            return Terrain.level()
    if kind == "slope":
        return Terrain.slope(p["slope_deg"])
    if kind == "course":
        return Terrain.course(p["slope_deg"], p["course_start"], p["course_blend"])
    raise ValueError(f"terrain must be one of {KINDS}, got {kind!r}")


@dataclass(frozen=True)
class SimSetup:
    params: dict
    robot: RobotParams
    terrain: Terrain
    q0: np.ndarray
    x0: float
    seed: int

    def simulator(self):
        """Return the Simulator of these parameters, with the ground boxes its terrain needs."""
        from .simulator import Simulator
        return Simulator(self.robot, seed=self.seed, blend_boxes=self.terrain.blend_pieces())


def sim_setup(values: Mapping[str, Any] | None, q0_default: np.ndarray | None = None) -> SimSetup:
    p = resolve(SIM_SPECS, values, "sim_node")
    if p["initial_positions"]:
        q0 = np.asarray(p["initial_positions"], float)
        if q0.shape != (8,):
            raise ValueError("sim_node: initial_positions needs 8 values (rad)")
    elif q0_default is not None:
        q0 = np.asarray(q0_default, float)
    else:
        q0 = np.zeros(8)
    seed = round_seed(p["seed"], p["round"], "sim_node")
    return SimSetup(p, robot_params_from(p), terrain_from(p), q0, float(p["start_x"]), seed)
