"""Ground shapes: level, a uniform slope, or a level-to-slope course.

A course turns into its slope at one edge (a fold of the full angle), or with
`blend` > 0 over that much ground in pieces of at most BLEND_STEP_DEG each
(a staged course: the inclination grows piece by piece, like a road's vertical curve).

The slope is a rotation of the ground about the world y axis, uphill positive
(walking +x climbs). Positions on the ground are given as `along`: the
distance measured on the surface from the world origin in the walking
direction (for the course: x on the level part, then course_start plus the
distance up/down the slope).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MAX_SLOPE_DEG = 20.0
BLEND_STEP_DEG = 1.0
MAX_BLEND_PIECES = int(math.ceil(MAX_SLOPE_DEG / BLEND_STEP_DEG)) - 1
"""Pieces between the level ground and the slope of a blended course (the model has a box for each)."""
KINDS = ("level", "slope", "course")


@dataclass(frozen=True)
class Terrain:
    kind: str = "level"
    slope_deg: float = 0.0
    course_start: float = 0.0
    """x (m) where the course turns from level into the slope (course only)."""
    blend: float = 0.0
    """m of ground (along it) over which a course's inclination grows from 0 to slope_deg, in
    ceil(|slope| / BLEND_STEP_DEG) - 1 pieces of equal length; 0: one edge (course only)."""

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"terrain kind must be one of {KINDS}, got {self.kind!r}")
        for name in ("slope_deg", "course_start", "blend"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"Terrain.{name} must be finite, got {getattr(self, name)}")
        if abs(self.slope_deg) > MAX_SLOPE_DEG:
            raise ValueError(f"slope_deg must be within +-{MAX_SLOPE_DEG}, got {self.slope_deg}")
        if self.kind == "level" and self.slope_deg != 0.0:
            raise ValueError("a level terrain has slope_deg 0; use Terrain.slope()")
        if not 0.0 <= self.blend <= 10.0 or (self.blend > 0.0 and self.kind != "course"):
            raise ValueError(f"blend must be within [0, 10] m, and > 0 only for a course, got {self.blend}")

    @staticmethod
    def level() -> "Terrain":
        return Terrain("level")

    @staticmethod
    def slope(slope_deg: float) -> "Terrain":
        return Terrain("slope", float(slope_deg))

    @staticmethod
    def course(slope_deg: float, course_start: float, blend: float = 0.0) -> "Terrain":
        return Terrain("course", float(slope_deg), float(course_start), float(blend))

    # ---- the plane pieces
    @property
    def theta(self) -> float:
        return math.radians(self.slope_deg)

    def pieces(self) -> tuple[tuple[float, float, float, float], ...]:
        """Return the plane pieces in walking order: (x, z, along, theta) of each one's start (rad for theta).

        The first piece's start is the world origin (it reaches back without end), the last
        reaches forward without end. Level: one piece; slope: one; course: the level piece, the
        blend's pieces (none for one edge), the slope.
        """
        ps = self.__dict__.get("_pieces")
        if ps is None:
            if self.kind == "level":
                ps = ((0.0, 0.0, 0.0, 0.0),)
            elif self.kind == "slope":
                ps = ((0.0, 0.0, 0.0, self.theta),)
            else:
                ps = [(0.0, 0.0, 0.0, 0.0)]
                n = self.blend_pieces()
                x, z, s = self.course_start, 0.0, self.course_start
                seg = self.blend / n if n else 0.0
                for k in range(n):
                    th = self.theta * (k + 1) / (n + 1)
                    ps.append((x, z, s, th))
                    x, z, s = x + seg * math.cos(th), z + seg * math.sin(th), s + seg
                ps.append((x, z, s, self.theta))
                ps = tuple(ps)
            object.__setattr__(self, "_pieces", ps)     # a cache, not a field (frozen dataclass)
        return ps

    def blend_pieces(self) -> int:
        """Return the number of pieces between level ground and the slope (0: one edge)."""
        if self.kind != "course" or self.blend <= 0.0:
            return 0
        return max(0, int(math.ceil(abs(self.slope_deg) / BLEND_STEP_DEG - 1e-9)) - 1)

    def _piece_at(self, v: float, col: int) -> int:
        """Index of the last piece whose start (column col of pieces(): 0 world x, 2 along) is <= v."""
        ps = self.pieces()
        i = len(ps) - 1
        while i > 0 and v < ps[i][col]:
            i -= 1
        return i

    def _piece(self, x: float) -> int:
        """Index of the piece under world x."""
        return self._piece_at(x, 0)

    def _piece_along(self, s: float) -> int:
        """Index of the piece at ground distance s."""
        return self._piece_at(s, 2)

    def slope_at_x(self, x: float) -> float:
        """Slope (rad) of the piece under world x."""
        return self.pieces()[self._piece(x)][3]

    def span_at_x(self, x: float) -> tuple[float, float, float]:
        """(x from, x to, slope rad) of the piece under world x: the world x it covers, [from, to)."""
        ps = self.pieces()
        i = self._piece(x)
        return (ps[i][0] if i > 0 else -math.inf, ps[i + 1][0] if i + 1 < len(ps) else math.inf, ps[i][3])

    def _frame(self, x: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """frame_at_x(x), made once per piece (the same values): the arrays are shared, read them only."""
        frames = self.__dict__.get("_frames")
        if frames is None:
            frames = {}
            object.__setattr__(self, "_frames", frames)     # a cache, not a field (frozen dataclass)
        i = self._piece(x)
        f = frames.get(i)
        if f is None:
            x0, z0, s0, th = self.pieces()[i]
            f = frames[i] = (np.array([x0, 0.0, z0]), np.array([math.cos(th), 0.0, math.sin(th)]),
                             self._normal(th), s0)
        return f

    def frame_floats(self, x: float) -> tuple[float, ...]:
        """_frame(x) as Python floats (ox, oy, oz, ax, ay, az, nx, ny, nz, s0), made once per piece."""
        ff = self.__dict__.get("_frames_f")
        if ff is None:
            ff = {}
            object.__setattr__(self, "_frames_f", ff)     # a cache, as _frames
        i = self._piece(x)
        f = ff.get(i)
        if f is None:
            origin, along, normal, s0 = self._frame(x)
            f = ff[i] = (*origin.tolist(), *along.tolist(), *normal.tolist(), float(s0))
        return f

    def frame_at_x(self, x: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """(origin, along unit vector, normal, along of origin) of the piece under world x."""
        origin, along, normal, x0 = self._frame(x)
        return origin.copy(), along.copy(), normal.copy(), x0

    def normal_at_x(self, x: float) -> np.ndarray:
        """Return the unit surface normal of the piece under world x (frame_at_x()[2])."""
        return self._frame(x)[2].copy()

    @staticmethod
    def _normal(th: float) -> np.ndarray:
        return np.array([-math.sin(th), 0.0, math.cos(th)])

    def x_of_along(self, s: float) -> float:
        """World x of the surface point at ground distance s."""
        if self.kind == "level":
            return s
        x0, _, s0, th = self.pieces()[self._piece_along(s)]
        if th == 0.0:
            return s
        return x0 + (s - s0) * math.cos(th)

    # The three below run for every contact sphere at every tick (Simulator.ground_truth): in Python
    # floats, the operations of their array forms in numpy's order (its dot of 3-vectors sums left to
    # right), the same float64 values without a dozen numpy calls each.
    def surface_point(self, s: float, y: float = 0.0) -> np.ndarray:
        """World point of ground distance s, lateral y: origin + (s - s0) along + (0, y, 0)."""
        ox, oy, oz, ax, ay, az, _, _, _, s0 = self.frame_floats(self.x_of_along(s))
        k = s - s0
        return np.array([ox + k * ax + 0.0, oy + k * ay + y, oz + k * az + 0.0])

    def normal_at_along(self, s: float) -> np.ndarray:
        return self.frame_at_x(self.x_of_along(s))[2]

    def height_above(self, p) -> float:
        """Signed distance of point p (3 values) from the plane of the piece under it."""
        px, py, pz = (float(v) for v in p)
        ox, oy, oz, _, _, _, nx, ny, nz, _ = self.frame_floats(px)
        return (px - ox) * nx + (py - oy) * ny + (pz - oz) * nz

    def project_vertical(self, p: np.ndarray) -> tuple[float, float]:
        """(along, y) of the point where the vertical through p meets the ground."""
        origin, along, _, s0 = self._frame(float(p[0]))
        th = self.slope_at_x(float(p[0]))
        return s0 + (float(p[0]) - origin[0]) / math.cos(th), float(p[1])

    def project_normal(self, p) -> tuple[float, float]:
        """(along, y) of the foot of the perpendicular from p (3 values) to the ground."""
        px, py, pz = (float(v) for v in p)
        ox, oy, oz, ax, ay, az, _, _, _, s0 = self.frame_floats(px)
        return s0 + ((px - ox) * ax + (py - oy) * ay + (pz - oz) * az), py

    def geoms(self, half_length: float = 100.0, half_thickness: float = 0.5) -> dict[str, tuple]:
        """Pose of the two ground boxes: name -> (pos, quat, enabled).

        Each box's top face is the surface; the unused box is disabled.
        """
        def box(theta: float, start: tuple[float, float] | None, half: float = half_length
                ) -> tuple[np.ndarray, np.ndarray]:
            """Pose of a box whose top face starts at world (x, z) = start (None: centred on the origin)."""
            along = np.array([math.cos(theta), 0.0, math.sin(theta)])
            normal = np.array([-math.sin(theta), 0.0, math.cos(theta)])
            top_centre = np.zeros(3) if start is None else np.array([start[0], 0.0, start[1]]) + half * along
            pos = top_centre - half_thickness * normal
            # Rotation about +y by -theta maps z onto the normal.
            quat = np.array([math.cos(-theta / 2), 0.0, math.sin(-theta / 2), 0.0])
            return pos, quat

        off = (np.array([0.0, 0.0, -100.0]), np.array([1.0, 0, 0, 0]), False)
        blend = {f"ground_blend_{k}": off for k in range(MAX_BLEND_PIECES)}
        if self.kind == "level":
            return {"ground_level": (*box(0.0, None), True), "ground_slope": off, **blend}
        if self.kind == "slope":
            return {"ground_level": off, "ground_slope": (*box(self.theta, None), True), **blend}
        lvl_pos = np.array([self.course_start - half_length, 0.0, -half_thickness])
        ps = self.pieces()
        if len(ps) > 2:
            half_piece = 0.5 * (self.blend / (len(ps) - 2))
            for k, (x0, z0, _, t) in enumerate(ps[1:-1]):
                blend[f"ground_blend_{k}"] = (*box(t, (x0, z0), half_piece), True)
        x, z, _, th = ps[-1]
        return {"ground_level": (lvl_pos, np.array([1.0, 0, 0, 0]), True),
                "ground_slope": (*box(th, (x, z)), True), **blend}

    def blend_half_length(self) -> float:
        """m, half the length of each blend piece (its box's half size along it; 0 without a blend)."""
        n = self.blend_pieces()
        return 0.5 * self.blend / n if n else 0.0
