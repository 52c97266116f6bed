"""The robot's geometry as simple shapes in the world frame, and GIF writing.

The shapes are for 3D views (the sim node turns them into
visualization_msgs/MarkerArray); the GIF holds rendered frames. No ROS here.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Sequence

import mujoco
import numpy as np

SHAPES = {int(mujoco.mjtGeom.mjGEOM_BOX): "box", int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
          int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder", int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule"}


@dataclass(frozen=True)
class Shape:
    id: int
    kind: str                 # box | sphere | cylinder | capsule
    size: np.ndarray          # full extents x, y, z (m)
    pos: np.ndarray           # (3,) world
    quat: np.ndarray          # (4,) world, x y z w
    rgba: np.ndarray          # (4,)


def robot_shapes(model: mujoco.MjModel, data: mujoco.MjData) -> list[Shape]:
    """Every visible geom of the robot's bodies (not the ground)."""
    out = []
    q = np.zeros(4)
    # one view of each array (every model/data attribute access builds a new array object)
    body, rgba, types, sizes = model.geom_bodyid, model.geom_rgba, model.geom_type, model.geom_size
    xmat, xpos = data.geom_xmat, data.geom_xpos
    for g in range(model.ngeom):
        if body[g] == 0 or rgba[g][3] == 0:
            continue
        kind = SHAPES.get(int(types[g]))
        if kind is None:
            continue
        s = sizes[g]
        if kind == "box":
            size = 2 * s
        elif kind == "sphere":
            size = np.full(3, 2 * s[0])
        else:   # cylinder/capsule: radius, half-length along z
            size = np.array([2 * s[0], 2 * s[0], 2 * s[1] + (2 * s[0] if kind == "capsule" else 0)])
        mujoco.mju_mat2Quat(q, xmat[g])
        out.append(Shape(g, kind, size.copy(), xpos[g].copy(),
                         np.array([q[1], q[2], q[3], q[0]]), rgba[g].copy()))
    return out


def write_gif(frames: Sequence[np.ndarray], path: str, fps: float = 10.0) -> None:
    """Frames (H, W, 3) uint8 -> animated GIF, written atomically."""
    from PIL import Image
    if not frames:
        raise ValueError("no frames to write")
    imgs = [Image.fromarray(np.asarray(f, dtype=np.uint8)) for f in frames]
    tmp = f"{path}.tmp.gif"
    imgs[0].save(tmp, save_all=True, append_images=imgs[1:], duration=int(1000 / fps), loop=0)
    os.replace(tmp, path)


# The default video: from the robot's right side, the slope in profile, the feet big enough to see
# them land (the sim node's video_* parameter defaults, sd2_sim.config).
VIDEO_SIZE = (640, 360)
SIDE_VIEW = {"azimuth": 90.0, "elevation": -8.0, "distance": 1.7}


class FrameRecorder:
    """Rendered frames of a run, one every `every` ticks, written as a GIF by close().

    The one video path of the sim node and the batch runner (`video_path`,
    `video_every` of sd2_sim.config): the same frames for the same run. An
    empty path records nothing and costs nothing.
    """

    def __init__(self, path: str, every: int, control_period: float, width: int = VIDEO_SIZE[0],
                 height: int = VIDEO_SIZE[1], azimuth: float = SIDE_VIEW["azimuth"],
                 elevation: float = SIDE_VIEW["elevation"], distance: float = SIDE_VIEW["distance"]) -> None:
        if every < 1:
            raise ValueError(f"video_every must be >= 1, got {every}")
        self.path, self.every, self.period = path, int(every), float(control_period)
        self.width, self.height = int(width), int(height)
        self.view = {"azimuth": float(azimuth), "elevation": float(elevation), "distance": float(distance)}
        self.frames: list[np.ndarray] = []

    @classmethod
    def from_params(cls, p, control_period: float) -> "FrameRecorder":
        """Build it from the sim node's video_* parameters (sd2_sim.config)."""
        return cls(p["video_path"], p["video_every"], control_period, p["video_width"], p["video_height"],
                   p["video_azimuth"], p["video_elevation"], p["video_distance"])

    def on_tick(self, tick: int, sim) -> None:
        """Render `sim` (an sd2_sim Simulator) if this tick is a frame's."""
        if self.path and tick % self.every == 0:
            self.frames.append(sim.render(self.width, self.height, **self.view))

    def close(self) -> int:
        """Write the GIF (4x real time, at most 25 fps); return the number of frames written."""
        if not (self.path and self.frames):
            return 0
        fps = 1.0 / (self.period * self.every)
        write_gif(self.frames, self.path, fps=min(25.0, fps * 4))
        n, self.frames = len(self.frames), []
        return n
