"""The SD-2 simulator core: MuJoCo physics, sensors, terrain, ground truth.

No ROS.

One `step` advances one control period (28 ms by default) holding the
command, as `control_period / timestep` MuJoCo steps done inside C.
"""
from __future__ import annotations

import copy
import math
import os
from dataclasses import dataclass

os.environ.setdefault("MUJOCO_GL", "egl")   # headless rendering; read when mujoco loads
import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from sd2_common.arrays import checked_array  # noqa: E402
from sd2_common.robot import JOINT_NAMES, N_JOINTS  # noqa: E402

from .robot_params import CONTACT_NAMES, RobotParams, mjcf  # noqa: E402
from .sensors import Inclinometer, Potentiometers, SensorPair, StrainGauges, substream, tilt_of  # noqa: E402
from .terrain import Terrain  # noqa: E402

STANCES = ("auto", "left", "right")
TILT_STREAM = 1
"""The inclinometer's noise generator: substream(seed, TILT_STREAM), apart from the pots' and gauges'."""


@dataclass(frozen=True)
class Observation:
    """What the robot's own sensors and drivers report after a step."""

    t: float
    q: np.ndarray          # rad (8), potentiometer readings
    qd: np.ndarray         # rad/s (8)
    effort: np.ndarray     # N m (8), actuator torque at the joint
    gauges: np.ndarray     # N (4): [left_toe, left_heel, right_toe, right_heel]
    fell: bool
    fall_reason: str
    tilt: np.ndarray       # rad (2): the torso inclinometer's [roll, pitch] to gravity


@dataclass(frozen=True)
class GroundTruth:
    """Simulator-only truth for analysis (mirrors sd2_msgs/GroundTruth.msg)."""

    t: float
    slope_deg: float
    com: np.ndarray                 # (3,) world
    cog_x_slope: float              # m along the ground, COG projected along gravity
    cog_y: float
    left_heel_x_slope: float
    right_heel_x_slope: float
    foot_length: float
    torso_roll: float
    torso_pitch: float
    torso_yaw: float                # rad, heading about the world vertical (0: facing +x, up the slope)
    left_contact: bool
    right_contact: bool
    contact_forces: np.ndarray      # (6,) N [l_toe, l_heel, l_third, r_toe, r_heel, r_third]
    support_polygon: np.ndarray     # (N, 3) world points, convex hull of loaded contacts
    support_margin: float           # m, > 0 inside; -inf without loaded contacts
    fell: bool
    fall_reason: str


@dataclass(frozen=True)
class PostureKinematics:
    """Result of `Simulator.com_and_feet` (kinematics only, no physics)."""

    stance: str                     # foot placed flat: 'left' or 'right'
    com: np.ndarray                 # (3,) world
    cog_x_slope: float
    cog_y: float
    contact_points: np.ndarray      # (6, 3) world sphere bottoms, CONTACT_NAMES order
    contact_along: np.ndarray       # (6, 2) (along, y) of the sphere bottoms
    clearance: np.ndarray           # (6,) m, height of each sphere bottom above the ground
    left_heel_x_slope: float
    right_heel_x_slope: float
    support_polygon: np.ndarray     # (N, 3) hull of the touching spheres
    #                                 (clearance < self.params.third_point_raise + 1e-5)
    support_margin: float
    torso_up: "np.ndarray | None" = None   # (3,) world, the torso's z axis


SLOPE_TINT = np.array([1.0, 0.78, 0.5, 1.0])   # rgba of the slope's ground box (the level one: the grid's)


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise 2D hull (monotone chain); collinear points dropped."""
    pts = sorted(set(map(tuple, np.round(points, 12).tolist())))   # Python floats: the same values
    if len(pts) <= 2:
        return np.array(pts, float).reshape(-1, 2)

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 1e-15:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 1e-15:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1], float)


def _segment_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    """Distance of point p from segment ab, 2D, in Python floats.

    The operations of norm(p - (a + clip(dot(p - a, ab) / dot(ab, ab), 0, 1) * ab)) in numpy's order
    (its dot and norm of 2-vectors sum left to right), the same float64 results without a dozen
    numpy calls: ground_truth() runs every tick in the sim node.
    """
    abx, aby = bx - ax, by - ay
    if abx == 0.0 and aby == 0.0:     # not ab.any() (NaN counts as non-zero there too)
        t = 0.0
    else:
        # clip(v, 0, 1) as max(v, 0) then min(., 1), NaN kept
        v = ((px - ax) * abx + (py - ay) * aby) / (abx * abx + aby * aby)
        t = v if v != v else (v if v > 0.0 else 0.0)
        t = t if t != t or t < 1.0 else 1.0
    dx, dy = px - (ax + t * abx), py - (ay + t * aby)
    return math.sqrt(dx * dx + dy * dy)


def support_margin(hull: np.ndarray, p: np.ndarray) -> float:
    """Signed distance of 2D point p inside the CCW hull (negative outside)."""
    h = np.asarray(hull, float).reshape(-1, 2).tolist()
    px, py = float(p[0]), float(p[1])
    n = len(h)
    if n == 0:
        return -math.inf
    if n == 1:
        dx, dy = px - h[0][0], py - h[0][1]
        return -math.sqrt(dx * dx + dy * dy)
    if n == 2:
        return -_segment_distance(px, py, *h[0], *h[1])
    edges = [(h[i], h[(i + 1) % n]) for i in range(n)]
    dists = [_segment_distance(px, py, a[0], a[1], b[0], b[1]) for a, b in edges]
    inside = all((b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]) >= 0 for a, b in edges)
    return min(dists) if inside else -min(dists)


def _rot_y(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


_COMPILED: dict[str, mujoco.MjModel] = {}    # MJCF text -> its compiled model, per process


def _compiled_model(xml: str) -> mujoco.MjModel:
    """Return a new copy (mj_copyModel) of the model compiled from `xml`, compiling it once per process.

    A batch sweep builds a Simulator per episode: compiling took 10 ms, a copy 1 ms. The copy is
    the compiler's output value for value; each Simulator changes its own (the ground geoms).
    """
    base = _COMPILED.get(xml)
    if base is None:
        if len(_COMPILED) >= 8:     # a sweep over robot parameters: keep the last few
            _COMPILED.pop(next(iter(_COMPILED)))
        base = _COMPILED[xml] = mujoco.MjModel.from_xml_string(xml)
    return copy.copy(base)


def _integrator(m: mujoco.MjModel):
    """Return the function mj_step integrates with after its forward pass (engine_forward.c), or None.

    None where mj_step does more than checks, forward, checkAcc and this one call
    (RK4, the forward/inverse comparison).
    """
    if m.opt.enableflags & mujoco.mjtEnableBit.mjENBL_FWDINV:
        return None
    i = mujoco.mjtIntegrator
    return {i.mjINT_EULER: mujoco.mj_Euler, i.mjINT_IMPLICIT: mujoco.mj_implicit,
            i.mjINT_IMPLICITFAST: mujoco.mj_implicit}.get(m.opt.integrator)


class Simulator:
    """SD-2 in MuJoCo. Commands are volts (default) or N m (torque mode)."""

    def __init__(self, params: RobotParams | None = None, seed: int = 0, blend_boxes: int = 0) -> None:
        """blend_boxes: ground boxes for a staged course (at least its Terrain.blend_pieces(); none by default)."""
        self.params = params or RobotParams()
        p = self.params
        self.model = _compiled_model(mjcf(p, blend_boxes))
        self.blend_boxes = blend_boxes
        self.data = mujoco.MjData(self.model)
        self._kin = mujoco.MjData(self.model)   # scratch data for com_and_feet
        m = self.model
        jid = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n) for n in JOINT_NAMES]
        self._qadr = np.array([m.jnt_qposadr[j] for j in jid])
        self._dadr = np.array([m.jnt_dofadr[j] for j in jid])
        self._act = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in JOINT_NAMES])
        # the same elements as a slice where the actuators are in joint order (a quarter of the cost)
        a0 = int(self._act[0])
        self._act_ix = slice(a0, a0 + len(self._act)) if (self._act == np.arange(a0, a0 + len(self._act))).all() \
            else self._act
        self._sphere = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n) for n in CONTACT_NAMES])
        self._slot = {int(g): i for i, g in enumerate(self._sphere)}
        # The sole plates (slots 6 and 7: left, right); a plate-ground contact is a foot's, not a fall, and
        # only with sole_plate_contact can it happen.
        self._plate = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"{s}_sole_plate") for s in ("left", "right")]
        self._slot.update({g: 6 + k for k, g in enumerate(self._plate)})
        self._ground = {mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n): n
                        for n in ("ground_level", "ground_slope",
                                  *(f"ground_blend_{k}" for k in range(blend_boxes)))}
        self._torso = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "torso")
        self._foot = {s: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"{s}_foot") for s in ("left", "right")}
        self._ground_rgba = m.geom_rgba[min(self._ground)].copy()
        for gid in self._ground:   # the compiler marks static geoms "same frame as the
            m.geom_sameframe[gid] = 0  # body" and would ignore the new geom_quat
        self._pots = Potentiometers(p.pot_noise_std, p.pot_resolution)
        self._gauges = StrainGauges(p.gauge_bias, p.gauge_noise_std, p.gauge_resolution)
        # self._rng is the pots' and gauges' alone: their noise is drawn 256 ticks at a time
        self._sensors = SensorPair(self._pots, self._gauges, block=256)
        self._rng = np.random.Generator(np.random.PCG64(seed))
        self._tilt = Inclinometer(p.tilt_noise_std)
        self._tilt_rng = substream(seed, TILT_STREAM)
        self._renderer: mujoco.Renderer | None = None
        self._fell, self._fall_reason = False, ""
        self._forces_l = [0.0] * 6                     # true normal force per contact sphere, N (Python floats)
        # sole_plate_contact: this tick's plate contacts [(side 0/1, normal force N, world point)]
        self._plate_contacts: list = []
        self._f6 = np.zeros(6)                         # mj_contactForce's output
        self._pairs: dict[tuple[int, int], tuple] = {}  # _update_contacts: geom pair -> _pair_action
        self._elliptic = m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
        self._substeps_of, self._substeps = None, 0    # step(): params.substeps, for this params
        # _torso_tilt: the terrain piece under the torso's COG, (terrain, x from, x to, its normal)
        self._tilt_piece: tuple = (None, 0.0, 0.0, ())
        # step(): the state (time, qpos, qvel) the last full mj_forward was computed at, and
        # mj_step's integrator for this model (None: step() always calls mj_step alone)
        self._forwarded: tuple | None = None
        self._integrate = _integrator(m)
        # Views of self.data's fixed-size arrays, made once (each MjData attribute access builds a
        # new array object; these buffers stay where they are for the life of the MjData).
        d = self.data
        self._qpos, self._qvel, self._ctrl, self._actuator_force = d.qpos, d.qvel, d.ctrl, d.actuator_force
        self._torso_rot = d.xmat[self._torso]     # the torso's world rotation, row-major (9,)
        self._torso_com = d.subtree_com[self._torso]
        self.terrain = Terrain.level()
        self.reset(Terrain.level())

    # ---- basic properties
    @property
    def joint_names(self) -> tuple[str, ...]:
        return JOINT_NAMES

    @property
    def time(self) -> float:
        return float(self.data.time)

    @property
    def control_period(self) -> float:
        return self.params.control_period

    def joint_positions(self) -> np.ndarray:
        """Return the true joint angles (rad, conventions order); ground truth, not a sensor."""
        return self.data.qpos[self._qadr].copy()

    # ---- terrain
    def set_terrain(self, terrain: Terrain) -> None:
        """Move the ground boxes to `terrain` now.

        The robot's state (pose, velocities, time, commands) is left
        untouched: if the new ground cuts through the feet, the contact solver
        pushes them out on the next step; call reset() to place the robot on
        the new ground instead.
        """
        if not isinstance(terrain, Terrain):
            raise ValueError(f"terrain must be a Terrain, got {type(terrain).__name__}")
        if terrain.blend_pieces() > self.blend_boxes:
            raise ValueError(f"a staged course of {terrain.blend_pieces()} pieces needs a Simulator with "
                             f"blend_boxes >= {terrain.blend_pieces()} (this one has {self.blend_boxes})")
        m = self.model
        geoms, half = terrain.geoms(), terrain.blend_half_length()
        for gid, name in self._ground.items():
            pos, quat, enabled = geoms[name]
            m.geom_pos[gid], m.geom_quat[gid] = pos, quat
            if name.startswith("ground_blend_") and enabled:
                # no longer than compiled (5 m, a 10 m blend in one piece): the compile-time
                # bounding sphere, which the collision and ray tests use, still holds the box
                m.geom_size[gid, 0] = half
            m.geom_contype[gid], m.geom_conaffinity[gid] = (2, 1) if enabled else (0, 0)
            # the slope tinted warm so that an edge and a few degrees show in a video
            rgba = self._ground_rgba if name == "ground_level" else SLOPE_TINT
            m.geom_rgba[gid] = rgba if enabled else (0, 0, 0, 0)
        self.terrain = terrain
        mujoco.mj_forward(m, self.data)
        self._forwarded = None

    # ---- placement
    def _place(self, d: mujoco.MjData, q: np.ndarray, terrain: Terrain, x: float, stance: str) -> str:
        """Pose d with joints q, the stance foot flat on the ground at `x`."""
        m = self.model
        d.qpos[:] = m.qpos0
        d.qpos[0:7] = (0, 0, 0, 1, 0, 0, 0)
        d.qpos[self._qadr] = q
        mujoco.mj_kinematics(m, d)
        theta = terrain.slope_at_x(terrain.x_of_along(x))
        feet_rot = {s: d.xmat[self._foot[s]].reshape(3, 3).copy() for s in ("left", "right")}

        def pose(side: str) -> float:
            """Flat-foot placement for `side`; returns the other foot's lowest height above it."""
            rot = _rot_y(-theta) @ feet_rot[side].T   # root rotation making this foot flat
            quat = np.zeros(4)
            mujoco.mju_mat2Quat(quat, rot.flatten())
            d.qpos[0:3], d.qpos[3:7] = 0.0, quat
            mujoco.mj_kinematics(m, d)
            c = d.geom_xpos[self._sphere]
            mid = c[[0, 1, 3, 4]].mean(axis=0)
            target = terrain.surface_point(x, 0.0)
            d.qpos[0:3] += target - mid
            mujoco.mj_kinematics(m, d)
            c = d.geom_xpos[self._sphere]
            idx = slice(0, 3) if side == "left" else slice(3, 6)
            h = np.array([terrain.height_above(ci) for ci in c]) - self.params.contact_radius
            normal = terrain.normal_at_along(x)
            d.qpos[0:3] -= h[idx].min() * normal
            mujoco.mj_kinematics(m, d)
            other = slice(3, 6) if side == "left" else slice(0, 3)
            return float((h[other] - h[idx].min()).min())

        if stance == "auto":
            stance = "left" if pose("left") >= -1e-6 else "right"
        pose(stance)
        d.qvel[:] = 0.0
        mujoco.mj_comPos(m, d)
        return stance

    def reset(self, terrain: Terrain, q: np.ndarray | None = None, x: float = 0.0,
              seed: int | None = None, stance: str = "auto") -> Observation:
        """Place the robot at rest on `terrain` with joint angles q (None = home, all zeros: straight legs, feet flat).

        The whole body is rotated with the slope so the stance foot lies flat on
        the surface (body perpendicular to it); the lowest sphere touches it;
        the midpoint of the two feet is at ground distance x, y = 0. stance
        'auto' flattens the left foot unless the right foot would then sink into
        the ground. Commands are zeroed (holding the posture is the controller's
        job). seed restarts the sensor-noise generator; None continues the
        current stream.
        """
        q = np.zeros(8) if q is None else self._check_vec(q, "q")
        if not isinstance(terrain, Terrain):
            raise ValueError(f"terrain must be a Terrain, got {type(terrain).__name__}")
        if not math.isfinite(x):
            raise ValueError(f"x must be finite, got {x}")
        if stance not in STANCES:
            raise ValueError(f"stance must be one of {STANCES}, got {stance!r}")
        if seed is not None:
            self._rng = np.random.Generator(np.random.PCG64(seed))
            self._tilt_rng = substream(seed, TILT_STREAM)
        mujoco.mj_resetData(self.model, self.data)
        self.set_terrain(terrain)
        self._place(self.data, q, terrain, float(x), stance)
        self.data.ctrl[:] = 0.0
        mujoco.mj_forward(self.model, self.data)
        self._forwarded = None
        self._fell, self._fall_reason = False, ""
        return self._observe()

    # ---- stepping
    @staticmethod
    def _check_vec(v: np.ndarray, name: str) -> np.ndarray:
        return checked_array(v, (N_JOINTS,), f"{name} (conventions joint order)")

    def step(self, command: np.ndarray) -> Observation:
        """Hold `command` (V, or N m in torque mode) for one control period.

        Out-of-range commands are clipped to the actuator range by MuJoCo.
        """
        cmd = self._check_vec(command, "command")
        self._ctrl[self._act_ix] = cmd
        p = self.params
        if p is not self._substeps_of:      # RobotParams is frozen: its substeps once per params
            self._substeps_of, self._substeps = p, p.substeps
        m, d = self.model, self.data
        n = self._substeps
        if self._integrate is not None and self._forwarded == (d.time, self._qpos.tobytes(), self._qvel.tobytes()):
            # The first substep as mj_step runs it (checks, forward, integrator), without
            # recomputing what the full mj_forward below left in d for this very state:
            # only the command changed since, and the position and velocity stages do not
            # read it (mj_forwardSkip from mjSTAGE_VEL: actuation, acceleration, constraint
            # solve and the sensors are computed anew). The same values, about half a
            # forward less per tick.
            mujoco.mj_checkPos(m, d)
            mujoco.mj_checkVel(m, d)
            mujoco.mj_forwardSkip(m, d, mujoco.mjtStage.mjSTAGE_VEL, 0)
            mujoco.mj_checkAcc(m, d)
            self._integrate(m, d)
            n -= 1
        if n > 0:
            mujoco.mj_step(m, d, nstep=n)
        # mj_step leaves derived quantities (contacts, forces, poses) one substep
        # behind qpos; recompute them so the observation is consistent.
        mujoco.mj_forward(m, d)
        self._forwarded = (d.time, self._qpos.tobytes(), self._qvel.tobytes())
        return self._observe()

    def _update_contacts(self, rot: list) -> None:
        """Update the true normal force per contact sphere and the non-foot ground-contact check.

        rot: the torso's rotation as 9 Python floats.
        """
        m, d = self.model, self.data
        forces = [0.0] * 6    # Python floats: the same float64 sums, in the same order, as an array's
        bad = ""
        con = d.contact       # one view of the contact arrays, not one per access
        pairs = self._pairs
        plates = []
        if self._elliptic:
            # mj_contactForce with elliptic cones copies the contact's efc_force rows (zeros for an
            # excluded contact, efc_address -1): its normal force is efc_force[efc_address].
            efc = d.efc_force
            for i, (gg, a) in enumerate(zip(con.geom.tolist(), con.efc_address.tolist())):
                act = pairs.get((gg[0], gg[1]))
                if act is None:
                    act = self._pair_action(gg[0], gg[1])
                slots, name = act
                if slots:
                    f = float(efc[a]) if a >= 0 else 0.0
                    for j in slots:
                        if j < 6:
                            forces[j] += f
                        else:           # a plate: its place on the foot sets its gauges' shares
                            plates.append((j - 6, f, con.pos[i].tolist()))
                if name and not bad:
                    bad = name
        else:
            f6 = self._f6
            for i, (g1, g2) in enumerate(con.geom.tolist()):     # (ncon, 2): geom1, geom2 of each contact
                mujoco.mj_contactForce(m, d, i, f6)
                slots, name = pairs.get((g1, g2)) or self._pair_action(g1, g2)
                for j in slots:
                    if j < 6:
                        forces[j] += float(f6[0])
                    else:
                        plates.append((j - 6, float(f6[0]), con.pos[i].tolist()))
                if name and not bad:
                    bad = name
        self._forces_l = forces
        self._plate_contacts = plates
        if not self._fell:
            tilt = self._torso_tilt(rot)
            if bad:
                self._fell, self._fall_reason = True, bad
            elif tilt > math.radians(self.params.fall_tilt_deg):
                self._fell = True
                self._fall_reason = f"torso tilt {math.degrees(tilt):.1f} deg from the ground normal"

    def _pair_action(self, g1: int, g2: int) -> tuple[tuple[int, ...], str]:
        """Return what a contact of geoms (g1, g2) adds to the tick's contacts (cached per pair).

        The contact-sphere slots its normal force goes to, in the order g1, g2; the fall reason of
        a non-foot geom touching the ground ('' if none, else the first in that order).
        """
        slots, name = [], ""
        for g, other in ((g1, g2), (g2, g1)):
            if g in self._slot:
                if self._slot[g] < 6 or other in self._ground:    # a plate counts where it meets the ground
                    slots.append(self._slot[g])
            elif other in self._ground and g not in self._ground and not name:
                name = f"ground contact with {mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, g) or g}"
        act = self._pairs[(g1, g2)] = (tuple(slots), name)
        return act

    def _torso_tilt(self, rot: list) -> float:
        """Return the angle (rad) between the torso's z axis (rot: its rotation, 9 floats) and the ground normal.

        The ground under the torso's COG: terrain.normal_at_x(x), looked up again only when x leaves
        the piece it was found on. The dot product in Python floats, left to right from 0.0, as
        np.dot sums a strided column (the same float64 value: test_simulator.py).
        """
        x = float(self._torso_com[0])
        terrain, lo, hi, normal = self._tilt_piece
        if terrain is not self.terrain or not lo <= x < hi:
            terrain = self.terrain
            lo, hi, th = terrain.span_at_x(x)
            normal = tuple(Terrain._normal(th).tolist())
            self._tilt_piece = (terrain, lo, hi, normal)
        c = 0.0 + rot[2] * normal[0] + rot[5] * normal[1] + rot[8] * normal[2]
        return math.acos(min(max(c, -1.0), 1.0))

    def _observe(self) -> Observation:
        rot = self._torso_rot.tolist()      # one read of the torso's rotation: fall check and inclinometer
        self._update_contacts(rot)
        d = self.data
        q, gauges = self._sensors.measure(self._qpos.take(self._qadr), self._gauge_loads(), self._rng)
        # take(): copies, as [] with an index array gives, at 2/3 of its cost for 8 values. Filled in
        # without the frozen dataclass's __init__ (its object.__setattr__ per field cost 3 of this
        # tick's few microseconds); the same fields.
        o = object.__new__(Observation)
        o.__dict__.update(t=float(d.time), q=q, qd=self._qvel.take(self._dadr),
                          effort=self._actuator_force[self._act_ix].copy(),
                          gauges=gauges, fell=self._fell, fall_reason=self._fall_reason,
                          tilt=self._tilt.measure(rot, self._tilt_rng))
        return o

    def _gauge_loads(self) -> list[float]:
        """Return the loads the toe and heel gauges carry, N [lt, lh, rt, rh] (Python floats).

        The third point's load reaches the gauges through the foot plate by the
        lever rule (third_point_sensed) or not at all.
        """
        # In Python floats, the operations of f = forces[[0, 1, 3, 4]]; f[[0, 2]] += a * forces[[2, 5]];
        # f[[1, 3]] += (1 - a) * forces[[2, 5]] one by one (the same float64 results).
        lt, lh, lthird, rt, rh, rthird = self._forces_l
        if self.params.third_point_sensed:
            a = self.params.third_point_toe_share
            if a < 0:
                a = 0.5 - self.params.third_point_back   # the lever rule: the third point's place from the heel, in L
            b = 1.0 - a
            loads = [lt + a * lthird, lh + b * lthird, rt + a * rthird, rh + b * rthird]
        else:
            loads = [lt, lh, rt, rh]
        if self._plate_contacts:
            # The plate carries the gauges: a load on it splits between toe and heel by the lever rule,
            # its place along the heel-toe line of that foot.
            xpos = self.data.geom_xpos
            for side, f, pt in self._plate_contacts:
                toe, heel = xpos[self._sphere[3 * side]].tolist(), xpos[self._sphere[3 * side + 1]].tolist()
                ax = [toe[k] - heel[k] for k in range(3)]
                u = sum((pt[k] - heel[k]) * ax[k] for k in range(3)) / sum(v * v for v in ax)
                u = min(max(u, 0.0), 1.0)
                loads[2 * side] += u * f
                loads[2 * side + 1] += (1.0 - u) * f
        return loads

    # ---- ground truth
    def _polygon(self, along: np.ndarray, cog2: np.ndarray, use: np.ndarray) -> tuple[np.ndarray, float]:
        hull = _convex_hull(along[use]) if use.any() else np.zeros((0, 2))
        world = [self.terrain.surface_point(s, y) for s, y in hull.tolist()]
        return np.array(world, float).reshape(-1, 3), support_margin(hull, cog2)

    def _sphere_bottoms(self, d: mujoco.MjData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(bottoms (6, 3) world, along (6, 2), clearance (6,)) of the contact spheres.

        Each sphere's centre c: its height above the plane of the piece under it, the bottom
        c - r n on that piece's normal, and the bottom's (along, y) on the piece under the bottom.
        """
        t, r = self.terrain, self.params.contact_radius
        bottoms, along, clear = [], [], []
        for c in d.geom_xpos[self._sphere].tolist():
            nx, ny, nz = t.frame_floats(c[0])[6:9]
            b = (c[0] - r * nx, c[1] - r * ny, c[2] - r * nz)
            bottoms.append(b)
            along.append(t.project_normal(b))
            clear.append(t.height_above(c) - r)
        return np.array(bottoms), np.array(along), np.array(clear)

    def contact_along(self) -> np.ndarray:
        """Return (along, y) ground coordinates of the contact spheres' bottoms now, (6, 2), CONTACT_NAMES order."""
        return self._sphere_bottoms(self.data)[1]

    def contact_clearance(self) -> np.ndarray:
        """Return each contact sphere's bottom's height above the ground now, m, (6,), CONTACT_NAMES order."""
        return self._sphere_bottoms(self.data)[2]

    def ground_truth(self) -> GroundTruth:
        d = self.data
        com = d.subtree_com[self._torso].copy()
        cog_s, cog_y = self.terrain.project_vertical(com)
        _, along, _ = self._sphere_bottoms(d)
        forces = np.array(self._forces_l)
        loaded = forces > self.params.contact_load_threshold
        plate_on = [False, False]
        if self._plate_contacts:
            # sole_plate_contact: the plate's loaded contact points are support points too
            pts = [(side, self.terrain.project_normal(tuple(pt))) for side, f, pt in self._plate_contacts
                   if f > self.params.contact_load_threshold]
            if pts:
                for side, _ in pts:
                    plate_on[side] = True
                along = np.vstack([along, np.array([a for _, a in pts], float).reshape(-1, 2)])
                loaded = np.concatenate([loaded, np.ones(len(pts), bool)])
        poly, margin = self._polygon(along, np.array([cog_s, cog_y]), loaded)
        x = d.xmat[self._torso]
        roll, pitch = tilt_of(x)
        return GroundTruth(
            t=float(d.time), slope_deg=math.degrees(self.terrain.slope_at_x(float(com[0]))),
            com=com, cog_x_slope=cog_s, cog_y=cog_y,
            left_heel_x_slope=float(along[1, 0]), right_heel_x_slope=float(along[4, 0]),
            foot_length=self.params.foot_length,
            torso_roll=roll, torso_pitch=pitch, torso_yaw=math.atan2(float(x[3]), float(x[0])),
            left_contact=bool(loaded[:3].any() or plate_on[0]), right_contact=bool(loaded[3:6].any() or plate_on[1]),
            contact_forces=forces, support_polygon=poly, support_margin=margin,
            fell=self._fell, fall_reason=self._fall_reason)

    # ---- kinematics helper for gait design
    def com_and_feet(self, q: np.ndarray, stance: str = "auto", terrain: Terrain | None = None,
                     x: float = 0.0) -> PostureKinematics:
        """Return the COG and foot contact points of posture q with the stance foot flat.

        On `terrain` (default: the current one) at ground distance x, placed as
        reset() would. Kinematics only; the simulation state is not touched. For X/L per the paper's eqs.
        (1)-(2): (cog_x_slope - right_heel_x_slope) / L.
        """
        q = self._check_vec(q, "q")
        if stance not in STANCES:
            raise ValueError(f"stance must be one of {STANCES}, got {stance!r}")
        terrain = self.terrain if terrain is None else terrain
        saved, self.terrain = self.terrain, terrain   # _sphere_bottoms reads self.terrain
        try:
            used = self._place(self._kin, q, terrain, float(x), stance)
            com = self._kin.subtree_com[self._torso].copy()
            cog_s, cog_y = terrain.project_vertical(com)
            bottoms, along, clearance = self._sphere_bottoms(self._kin)
            touching = clearance < self.params.third_point_raise + 1e-5
            poly, margin = self._polygon(along, np.array([cog_s, cog_y]), touching)
            torso_up = self._kin.xmat[self._torso].reshape(3, 3)[:, 2].copy()
        finally:
            self.terrain = saved
        return PostureKinematics(stance=used, com=com, cog_x_slope=cog_s, cog_y=cog_y,
                                 contact_points=bottoms, contact_along=along, clearance=clearance,
                                 left_heel_x_slope=float(along[1, 0]),
                                 right_heel_x_slope=float(along[4, 0]),
                                 support_polygon=poly, support_margin=margin, torso_up=torso_up)

    # ---- rendering
    def render(self, width: int = 640, height: int = 480, camera: str | None = None,
               azimuth: float = 145.0, elevation: float = -12.0, distance: float = 2.4) -> np.ndarray:
        """RGB image (height, width, 3).

        camera: a model camera name, or None for a free camera looking at the
        COG from azimuth/elevation/distance.
        """
        if self._renderer is None or (self._renderer.width, self._renderer.height) != (width, height):
            if self._renderer is not None:
                self._renderer.close()
            self._renderer = mujoco.Renderer(self.model, height, width)
        if camera is None:
            cam = mujoco.MjvCamera()
            cam.lookat[:] = self.data.subtree_com[self._torso] - np.array([0, 0, 0.15])
            cam.azimuth, cam.elevation, cam.distance = azimuth, elevation, distance
            self._renderer.update_scene(self.data, camera=cam)
        else:
            self._renderer.update_scene(self.data, camera=camera)
        return self._renderer.render().copy()
