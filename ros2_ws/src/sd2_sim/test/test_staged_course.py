"""The staged course (Terrain.course(..., blend=M), sim_node course_blend): geometry and the model's boxes."""
import math

import mujoco
import numpy as np
import pytest

from sd2_sim import RobotParams, Simulator, Terrain
from sd2_sim.robot_params import mjcf
from sd2_sim.terrain import BLEND_STEP_DEG, MAX_BLEND_PIECES


def surface_z(t: Terrain, x: float) -> float:
    """Return the ground's z at world x, from the piece under x (its frame)."""
    origin, along, _, _ = t.frame_at_x(x)
    return float(origin[2] + (x - origin[0]) * along[2] / along[0])


@pytest.mark.parametrize("slope,blend", [(10.0, 4.0), (-10.0, 4.0), (20.0, 8.0), (3.5, 0.6), (-1.0, 2.0)])
def test_blend_pieces_grow_by_at_most_one_degree_and_join_without_a_step(slope, blend):
    t = Terrain.course(slope, 0.7, blend)
    ps = t.pieces()
    n = t.blend_pieces()
    assert n == max(0, math.ceil(abs(slope) / BLEND_STEP_DEG) - 1) and n <= MAX_BLEND_PIECES
    assert len(ps) == n + 2
    angles = [math.degrees(p[3]) for p in ps]
    assert angles[0] == 0.0 and angles[-1] == pytest.approx(slope, abs=1e-12)
    assert all(abs(b - a) <= BLEND_STEP_DEG + 1e-9 for a, b in zip(angles, angles[1:]))
    assert all(abs(b) > abs(a) for a, b in zip(angles, angles[1:]))          # monotone toward the slope
    # The blend starts at the course start and spans `blend` m of ground (along the surface).
    # (a slope of 1 deg or less has no piece between: one edge of at most 1 deg)
    assert ps[1][0] == 0.7 and ps[-1][2] == pytest.approx(0.7 + (blend if n else 0.0), abs=1e-12)
    for (x0, z0, s0, th), (x1, z1, s1, _) in zip(ps[1:], ps[2:]):
        seg = s1 - s0
        assert seg == pytest.approx(blend / n, abs=1e-12)
        assert (x1, z1) == pytest.approx((x0 + seg * math.cos(th), z0 + seg * math.sin(th)), abs=1e-12)
    # No step in the ground at a joint: the pieces on either side give the same height there.
    for x0, _, _, _ in ps[1:]:
        assert surface_z(t, x0 - 1e-9) == pytest.approx(surface_z(t, x0), abs=1e-8)
    # along <-> x round trip through every piece
    for s in np.linspace(0.0, 0.7 + blend + 1.0, 57):
        p = t.surface_point(float(s))
        assert t.project_normal(p)[0] == pytest.approx(s, abs=1e-9)


def test_one_edge_without_a_blend():
    t = Terrain.course(7.0, 0.7)
    assert t.blend_pieces() == 0 and len(t.pieces()) == 2
    assert Terrain.course(0.8, 0.7, 3.0).blend_pieces() == 0      # under 1 deg: one edge already
    for bad in (-0.1, 10.5, math.nan):
        with pytest.raises(ValueError):
            Terrain.course(5.0, 0.7, bad)
    with pytest.raises(ValueError):
        Terrain("slope", 5.0, 0.0, 1.0)                             # a blend only for a course


@pytest.mark.parametrize("slope,blend", [(10.0, 4.0), (-10.0, 4.0), (20.0, 8.0), (2.0, 10.0), (-20.0, 10.0)])
def test_the_model_ground_is_the_terrain(slope, blend):
    # A ray straight down, well beside the robot, meets the model's ground boxes where the
    # Terrain says the ground is: on the level part, on every blend piece and on the slope.
    t = Terrain.course(slope, 0.7, blend)
    sim = Simulator(RobotParams().noise_free(), blend_boxes=t.blend_pieces())
    sim.reset(t)
    m, d = sim.model, sim.data
    geomid = np.zeros(1, np.int32)
    for x in np.linspace(-0.5, 0.7 + blend + 1.5, 97):
        top = surface_z(t, float(x)) + 1.0
        dist = mujoco.mj_ray(m, d, np.array([x, 2.0, top]), np.array([0.0, 0.0, -1.0]), None, 1, -1, geomid)
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, int(geomid[0]))
        assert name.startswith("ground_"), (x, name)
        assert top - dist == pytest.approx(surface_z(t, float(x)), abs=1e-9), (x, name)
    # Without a blend, the blend boxes are out of the way and collide with nothing.
    sim.reset(Terrain.course(slope, 0.7))
    off = [g for g in range(m.ngeom) if (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "").startswith(
        "ground_blend_")]
    assert len(off) == t.blend_pieces()
    assert all(m.geom_contype[g] == 0 and m.geom_conaffinity[g] == 0 and m.geom_pos[g][2] < -50 for g in off)


def test_blend_boxes_only_where_asked_and_a_course_needs_them():
    default, staged = Simulator(), Simulator(blend_boxes=MAX_BLEND_PIECES)
    assert staged.model.ngeom == default.model.ngeom + MAX_BLEND_PIECES
    assert "ground_blend" not in mjcf(RobotParams())         # the default model is the model of before
    with pytest.raises(ValueError, match="blend_boxes >= 9"):
        default.reset(Terrain.course(10.0, 0.7, 4.0))
    with pytest.raises(ValueError):
        Simulator(blend_boxes=MAX_BLEND_PIECES + 1)
    staged.reset(Terrain.course(10.0, 0.7, 4.0))          # more boxes than pieces: the rest stay off


def test_the_robot_stands_on_a_blend_piece_and_ground_truth_reads_its_angle():
    t = Terrain.course(10.0, 0.7, 4.0)
    sim = Simulator(RobotParams().noise_free(), blend_boxes=t.blend_pieces())
    sim.reset(t, x=0.7 + 2.0)        # the middle of the blend: about 5 deg
    for _ in range(30):
        obs = sim.step(np.zeros(8))
    gt = sim.ground_truth()
    assert not obs.fell and gt.support_margin > 0.0
    assert gt.slope_deg == math.degrees(t.slope_at_x(float(gt.com[0])))
    assert 4.0 <= gt.slope_deg <= 6.0
    # the loaded contact spheres touch the piece under them (clearance under a millimetre)
    _, _, clear = sim._sphere_bottoms(sim.data)
    loaded = gt.contact_forces > 1.0
    assert loaded.sum() >= 3
    assert np.all(np.abs(np.asarray(clear)[loaded]) < 1e-3), (clear, gt.contact_forces)
