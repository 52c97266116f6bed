"""Simulator core: physics numbers that the gait and the learning rely on."""
from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from sd2_common.robot import JOINT_NAMES
from sd2_sim import RobotParams, Simulator, Terrain, mjcf

G = 9.81
L = RobotParams().foot_length
MODEL_XML = Path(__file__).resolve().parents[1] / "sd2_sim/model/sd2.xml"


def hold(sim: Simulator, q: np.ndarray, steps: int, kp: float = 300.0, ki: float = 50.0):
    """Voltage-mode PI on the true joint angles (a test stand-in for the PI controller)."""
    integ = np.zeros(8)
    obs = None
    for _ in range(steps):
        e = q - sim.joint_positions()
        integ += e * sim.control_period
        obs = sim.step(np.clip(kp * e + ki * integ, -12.0, 12.0))
    return obs


@pytest.fixture(scope="module")
def sim() -> Simulator:
    return Simulator(RobotParams().noise_free())


def terrain(deg: float) -> Terrain:
    return Terrain.level() if deg == 0 else Terrain.slope(deg)


def foot_centre_offset(gt) -> float:
    """COG along-slope offset from the mean of the two foot centres."""
    centres = 0.5 * (gt.left_heel_x_slope + gt.right_heel_x_slope) + L / 2
    return gt.cog_x_slope - centres


def test_joint_names_and_model_file(sim):
    assert sim.joint_names == JOINT_NAMES and len(JOINT_NAMES) == 8
    assert MODEL_XML.read_text() == mjcf(RobotParams()), "regenerate model/sd2.xml"
    assert math.isclose(sim.model.body_mass.sum(), 12.4, rel_tol=1e-9)


def test_home_posture_geometry(sim):
    k = sim.com_and_feet(np.zeros(8), terrain=Terrain.level())
    # h/L 3.29 (h 0.658 m, L = 0.20): below paper-targets' 4.0-4.3 band so that the
    # staggered PP0 of the level gait stands on 7 deg (robot_params.foot_length).
    assert 3.2 <= k.com[2] / L <= 3.4
    assert np.allclose(k.clearance[[0, 1, 3, 4]], 0.0, atol=1e-9)
    assert np.allclose(k.clearance[[2, 5]], sim.params.third_point_raise, atol=1e-9)
    assert abs(k.contact_along[0, 0] - k.contact_along[1, 0] - L) < 1e-9  # toe-heel = L
    assert abs(k.cog_x_slope) < 1e-9 and abs(k.cog_y) < 1e-9


def test_level_stand_weight_and_gauges(sim):
    sim.reset(Terrain.level())
    obs = hold(sim, np.zeros(8), 60)
    gt = sim.ground_truth()
    mg = sim.model.body_mass.sum() * G
    assert not obs.fell
    assert abs(gt.contact_forces.sum() - mg) < 0.02 * mg
    np.testing.assert_allclose(obs.gauges, gt.contact_forces[[0, 1, 3, 4]], atol=1e-9)
    # Double support: the raised third points carry nothing, so F_tot of the
    # four gauges is the whole weight, as eqs. (1)-(3) assume.
    assert gt.contact_forces[[2, 5]].max() < 0.01 * mg
    assert abs(obs.gauges.sum() - mg) < 0.02 * mg
    assert gt.left_contact and gt.right_contact and gt.support_margin > 0.07


def test_toe_heel_split_follows_cog(sim):
    dfs, offsets = [], []
    for lean in (0.03, 0.015, 0.0, -0.015, -0.03):   # negative ankle pitch leans forward
        q = np.zeros(8)
        q[[2, 6]] = lean
        sim.reset(Terrain.level(), q=q)
        obs = hold(sim, q, 60)
        assert not obs.fell
        g = obs.gauges
        f_toe, f_heel = g[0] + g[2], g[1] + g[3]
        est = (f_toe - f_heel) / (f_toe + f_heel) * L / 2
        true = foot_centre_offset(sim.ground_truth())
        assert abs(est - true) < 0.002, (lean, est, true)
        dfs.append(f_heel - f_toe)
        offsets.append(true)
    assert np.all(np.diff(offsets) > 0.005)    # the COG really moved toward the toes
    assert np.all(np.diff(dfs) < -5.0)          # and df fell monotonically with it


def test_slope_shifts_load_to_heels_uphill_and_toes_downhill(sim):
    h = sim.com_and_feet(np.zeros(8), terrain=Terrain.level()).com[2]
    heel_share = {}
    for deg in (-5, -3, 0, 1, 2, 3, 4, 5):
        sim.reset(terrain(deg))
        obs = hold(sim, np.zeros(8), 60)
        gt = sim.ground_truth()
        assert not obs.fell, deg
        g = obs.gauges
        heel_share[deg] = (g[1] + g[3]) / g.sum()
        mg_n = sim.model.body_mass.sum() * G * math.cos(math.radians(deg))
        assert abs(gt.contact_forces.sum() - mg_n) < 0.02 * mg_n
        # Body perpendicular to the surface: the COG projection moves h tan(theta) heel-ward
        assert abs(foot_centre_offset(gt) + h * math.tan(math.radians(deg))) < 0.004, deg
    ups = [heel_share[d] for d in (0, 1, 2, 3, 4, 5)]
    assert np.all(np.diff(ups) > 0.02)
    assert heel_share[-3] < heel_share[0] - 0.1 and heel_share[-5] < heel_share[-3]


def test_home_posture_tips_over_on_steep_slope(sim):
    # Feet side by side: static limit atan((L/2) / h) = atan(0.1 / 0.658) = 8.6 deg.
    sim.reset(Terrain.slope(9.0))
    obs = hold(sim, np.zeros(8), 80)
    assert obs.fell and "tilt" in obs.fall_reason
    assert sim.ground_truth().fell


def test_same_seed_bit_identical_and_seed_matters():
    def run(seed: int) -> np.ndarray:
        s = Simulator(RobotParams(), seed=seed)   # default sensor noise on
        s.reset(Terrain.slope(3.0))
        rows = []
        for _ in range(25):
            e = -s.joint_positions()
            o = s.step(np.clip(300 * e, -12, 12))
            rows.append(np.concatenate([[o.t], o.q, o.qd, o.effort, o.gauges, s.data.qpos]))
        return np.array(rows)

    a, b, c = run(7), run(7), run(8)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)


def test_sensor_noise_and_quantisation():
    p = RobotParams()
    s = Simulator(p, seed=1)
    s.reset(Terrain.level())
    gauges = np.array([hold(s, np.zeros(8), 1).gauges for _ in range(200)])
    q = s.step(np.zeros(8)).q
    assert np.allclose(np.round(q / p.pot_resolution) * p.pot_resolution, q)
    assert np.allclose(np.round(gauges / p.gauge_resolution) * p.gauge_resolution, gauges)
    sd = gauges[100:].std(axis=0)       # robot is still: spread is the noise
    assert np.all((sd > 0.2) & (sd < 0.45)), sd


def test_bad_commands_rejected_and_sim_continues(sim):
    sim.reset(Terrain.level())
    t0 = sim.time
    for bad in (np.zeros(7), np.zeros(9), [0, 0, 0, np.nan, 0, 0, 0, 0], [np.inf] + [0] * 7):
        with pytest.raises(ValueError):
            sim.step(bad)
    assert sim.time == t0
    obs = sim.step(np.zeros(8))
    assert math.isclose(obs.t - t0, sim.control_period, abs_tol=1e-12)
    assert np.all(np.isfinite(obs.q)) and not obs.fell


def test_push_over_is_detected_and_latched(sim):
    sim.reset(Terrain.level())
    hold(sim, np.zeros(8), 10)
    sim.data.xfrc_applied[sim._torso, 1] = 150.0     # sideways shove on the torso
    obs = hold(sim, np.zeros(8), 8)
    sim.data.xfrc_applied[:] = 0.0
    obs = hold(sim, np.zeros(8), 60)
    assert obs.fell and obs.fall_reason
    assert sim.ground_truth().fell
    sim.reset(Terrain.level())
    assert not sim.ground_truth().fell


def test_torque_mode_clamps_to_current_limit():
    p = RobotParams(actuator_mode="torque").noise_free()
    s = Simulator(p)
    s.reset(Terrain.level())
    cmd = np.zeros(8)
    cmd[1] = 100.0
    obs = s.step(cmd)
    assert math.isclose(obs.effort[1], p.max_torque, rel_tol=1e-9)
    assert math.isclose(p.max_torque, p.gear_ratio * p.motor_kt * p.max_current)


def test_voltage_mode_motor_law(sim):
    sim.reset(Terrain.level())
    cmd = np.zeros(8)
    cmd[0] = 2.0
    obs = sim.step(cmd)
    p = sim.params
    expect = p.volt_gain * 2.0 - p.emf_damping * sim.data.qvel[sim._dadr[0]]
    assert math.isclose(obs.effort[0], expect, rel_tol=1e-9)


def test_course_terrain_and_set_terrain(sim):
    course = Terrain.course(5.0, course_start=0.5)
    sim.reset(course, x=-0.5)
    hold(sim, np.zeros(8), 30)
    gt = sim.ground_truth()
    assert gt.slope_deg == 0.0 and abs(gt.torso_pitch) < 0.01
    sim.reset(course, x=1.5)
    obs = hold(sim, np.zeros(8), 30)
    gt = sim.ground_truth()
    assert not obs.fell and gt.slope_deg == 5.0
    assert abs(gt.cog_x_slope - 1.5 + 0.658 * math.tan(math.radians(5))) < 0.01
    assert abs(gt.torso_pitch + math.radians(5)) < 0.01   # body perpendicular to the slope
    # Switching terrain under the robot keeps its state; it then stands on the new ground.
    sim.reset(Terrain.level())
    hold(sim, np.zeros(8), 10)
    qpos = sim.data.qpos.copy()
    sim.set_terrain(Terrain.slope(-2.0))
    assert np.array_equal(sim.data.qpos, qpos) and sim.terrain.slope_deg == -2.0
    with pytest.raises(ValueError):
        Terrain.slope(25.0)


def test_render_returns_image(sim):
    sim.reset(Terrain.level())
    img = sim.render(64, 48)
    assert img.shape == (48, 64, 3) and img.dtype == np.uint8 and img.std() > 5


@pytest.mark.parametrize("pot_std,gauge_std,gauge_res", [
    (0.0005, 0.4, 0.05), (0.0, 0.4, 0.05), (0.0005, 0.4, 0.0),
    (1e-300, 1e-300, 0.05)])    # noise below the halves
def test_sensor_pair_reads_as_the_two_sensors_do_bit_for_bit(pot_std, gauge_std, gauge_res):
    """Read with SensorPair (one draw, per value in floats) as Potentiometers.measure then StrainGauges.measure do."""
    from sd2_sim.sensors import Potentiometers, SensorPair, StrainGauges
    pots, gauges = Potentiometers(pot_std, 0.0012783), StrainGauges((0.3, -0.2, 0.1, 0.0), gauge_std, gauge_res)
    pair = SensorPair(pots, gauges)
    r1, r2 = np.random.Generator(np.random.PCG64(11)), np.random.Generator(np.random.PCG64(11))
    src = np.random.default_rng(2)
    for k in range(2000):
        q = src.normal(0.0, 0.3, 8) * (k % 7 != 0)          # some all-zero postures
        f = (src.normal(5.0, 8.0, 4) * (src.random(4) < 0.8)).tolist()
        a = pair.measure(q, f, r1)
        b = (pots.measure(q, r2), gauges.measure(np.array(f), r2))
        assert a[0].tobytes() == b[0].tobytes() and a[1].tobytes() == b[1].tobytes(), k
    # halves (round half to even), signed zeros, huge and non-finite truths: as the arrays round them
    for k in range(400):
        q = (src.integers(-4, 5, 8) + 0.5 * (k % 2)) * 0.0012783 * (1 - 2 * (k % 3 == 0))
        f = (src.integers(-3, 4, 4) * 0.5 * max(gauge_res, 1.0)).tolist()
        if k % 50 == 7:
            q[k % 8] = [np.inf, -np.inf, np.nan, 1e300][k % 4]
            f[k % 4] = [-0.0, np.nan, 1e300, -np.inf][k % 4]
        a = pair.measure(q, f, r1)
        b = (pots.measure(q, r2), gauges.measure(np.array(f), r2))
        assert a[0].tobytes() == b[0].tobytes() and a[1].tobytes() == b[1].tobytes(), (k, a, b)


def test_sensor_pair_with_a_noise_block_reads_as_without_it():
    """Noise drawn 5 readings ahead gives the readings of one draw per reading, through a new generator too."""
    from sd2_sim.sensors import Potentiometers, SensorPair, StrainGauges
    pots, gauges = Potentiometers(0.0005, 0.0012783), StrainGauges((0.3, -0.2, 0.1, 0.0), 0.4, 0.05)
    ahead, one = SensorPair(pots, gauges, block=5), SensorPair(pots, gauges)
    src = np.random.default_rng(3)
    for seed in (11, 12):           # a reset with a seed: a new generator, the old one's noise dropped
        r1, r2 = np.random.Generator(np.random.PCG64(seed)), np.random.Generator(np.random.PCG64(seed))
        for k in range(23):          # not a multiple of the block
            q, f = src.normal(0.0, 0.3, 8), src.normal(5.0, 8.0, 4).tolist()
            a, b = ahead.measure(q, f, r1), one.measure(q, f, r2)
            assert a[0].tobytes() == b[0].tobytes() and a[1].tobytes() == b[1].tobytes(), (seed, k)
    with pytest.raises(ValueError, match="block"):
        SensorPair(pots, gauges, block=-1)


def test_torso_tilt_is_the_angle_to_the_normal_of_the_piece_under_the_cog():
    """Simulator._torso_tilt (floats, the piece looked up again when x leaves it) against the array formula."""
    terrain = Terrain.course(10.0, 0.3, 0.6)       # level, nine 1-deg folds over 0.6 m, then 10 deg
    sim = Simulator(blend_boxes=terrain.blend_pieces())
    sim.reset(terrain)
    src = np.random.default_rng(4)
    rots = [np.linalg.qr(src.normal(size=(3, 3)))[0] for _ in range(6)]
    xs = [-1.0, 0.0, 0.29, 0.31, 0.5, 0.45, 0.62, 0.9, 2.0, 0.1, 0.95, 0.35]     # forward, back, across pieces
    for k, x in enumerate(xs):
        rot = rots[k % len(rots)]
        sim.data.subtree_com[sim._torso][0] = x
        z_axis = rot[:, 2]           # a strided view, as the old code's column of d.xmat
        normal = terrain.normal_at_x(x)
        want = math.acos(min(max(float(np.dot(z_axis, normal)), -1.0), 1.0))    # the old code
        got = sim._torso_tilt(rot.reshape(9).tolist())
        assert got == want, (x, got, want)          # the same float64 value
    sim.data.subtree_com[sim._torso][0] = 0.0
    level_up = np.eye(3)
    assert sim._torso_tilt(level_up.reshape(9).tolist()) == 0.0
    sim.data.subtree_com[sim._torso][0] = 5.0                    # on the slope: 10 deg from its normal
    assert math.degrees(sim._torso_tilt(level_up.reshape(9).tolist())) == pytest.approx(10.0, abs=1e-9)


def test_third_point_back_spans_heel_to_toe_and_the_lever_rule_follows_it():
    from sd2_sim.robot_params import RobotParams
    for bad in (-0.51, 0.6):
        with pytest.raises(ValueError, match="third_point_back"):
            RobotParams(third_point_back=bad)
    # at the toe's place (-0.5) the third point's load goes to the toe gauge alone, at the heel's (0.5) to the heel's
    for back, share_toe in ((-0.5, 1.0), (0.25, 0.25), (0.5, 0.0)):
        s = Simulator(RobotParams(third_point_back=back).noise_free(), seed=0)
        s._forces_l = [0.0, 0.0, 40.0, 0.0, 0.0, 0.0]
        assert s._gauge_loads() == pytest.approx([40.0 * share_toe, 40.0 * (1 - share_toe), 0.0, 0.0])
    # third_point_toe_share overrides the lever rule (0: the heel gauge reads all of it)
    for share in (0.0, 0.6):
        s = Simulator(RobotParams(third_point_toe_share=share).noise_free(), seed=0)
        s._forces_l = [10.0, 20.0, 40.0, 0.0, 0.0, 30.0]
        assert s._gauge_loads() == pytest.approx([10.0 + 40.0 * share, 20.0 + 40.0 * (1 - share),
                                                  30.0 * share, 30.0 * (1 - share)])
    for bad in (1.01, -1.5):
        with pytest.raises(ValueError, match="third_point_toe_share"):
            RobotParams(third_point_toe_share=bad)


def test_toe_and_heel_outward_move_the_toe_heel_lines_apart_and_widen_the_stance_margin():
    """The wide foot (docs/climb.md): toe and heel points outward of each ankle, the plate with them."""
    import mujoco
    for bad in ("toe_outward", "heel_outward"):
        with pytest.raises(ValueError, match=bad):
            RobotParams(**{bad: -0.001})
    wide = RobotParams(toe_outward=0.02, heel_outward=0.03)
    m = mujoco.MjModel.from_xml_string(mjcf(wide))
    for side, s in (("left", 1.0), ("right", -1.0)):
        pos = {n: m.geom_pos[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"{side}_{n}")] for n in
               ("toe", "heel", "third", "sole_plate")}
        assert pos["toe"][1] == pytest.approx(0.02 * s) and pos["heel"][1] == pytest.approx(0.03 * s)
        assert pos["third"][1] == pytest.approx(-0.07 * s)              # the third point stays put
        half_w = m.geom_size[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"{side}_sole_plate")][1]
        outer = pos["sole_plate"][1] + s * half_w
        assert s * outer >= 0.03 + wide.contact_radius            # the plate covers the outward points
    # Standing on level ground in the home posture, feet side by side, COG centred: the support polygon
    # is the two feet's. Its lateral edges, the toe-heel lines, are 85 mm from the COG (the hip half
    # width) under the ankles, and move out with them: 95 mm for the default robot (10 mm outward); at
    # 20 mm the toe and heel lines, 100 mm (L/2) fore and aft, bound it.
    margins = []
    for p in (RobotParams(toe_outward=0.0, heel_outward=0.0), RobotParams(),
              RobotParams(toe_outward=0.02, heel_outward=0.02)):
        s = Simulator(p.noise_free(), seed=0)
        hold(s, np.zeros(8), 30)
        margins.append(s.ground_truth().support_margin)
    assert margins == pytest.approx([0.085, 0.095, 0.100], abs=0.001)


# numpy's dot and norm of short vectors take SIMD paths that depend on the CPU (with AVX-512 they differ
# from a Python float sum in the last bit), so the numpy forms are the references to this many metres;
# what the code computes two ways in Python floats is compared bit for bit.
NUMPY_ULPS_M = 1e-15


def _numpy_segment_distance(p, a, b):
    """Return the numpy form of what sd2_sim.simulator._segment_distance computes in Python floats."""
    ab = b - a
    t = 0.0 if not ab.any() else float(np.clip(np.dot(p - a, ab) / np.dot(ab, ab), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))


def test_support_margin_in_floats_is_the_numpy_formula():
    from sd2_sim.simulator import _convex_hull, support_margin
    rng = np.random.default_rng(3)
    for k in range(3000):
        pts = rng.uniform(-0.15, 0.15, (int(rng.integers(1, 7)), 2))
        hull = _convex_hull(pts)
        p = rng.uniform(-0.2, 0.2, 2)
        n = len(hull)
        if n == 1:
            want = -float(np.linalg.norm(p - hull[0]))
        elif n == 2:
            want = -_numpy_segment_distance(p, hull[0], hull[1])
        else:
            d = [_numpy_segment_distance(p, hull[i], hull[(i + 1) % n]) for i in range(n)]
            e = [(hull[(i + 1) % n], hull[i]) for i in range(n)]
            inside = all((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]) >= 0 for b, a in e)
            want = min(d) if inside else -min(d)
        assert support_margin(hull, p) == pytest.approx(want, rel=0, abs=NUMPY_ULPS_M), k
    square = np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.0, 0.1]])
    assert support_margin(square, np.array([0.05, 0.02])) == pytest.approx(0.02)
    assert support_margin(square, np.array([0.15, 0.05])) == pytest.approx(-0.05)


@pytest.mark.parametrize("ground", [Terrain.level(), Terrain.slope(-7.0), Terrain.course(12.0, 0.3),
                                    Terrain.course(-10.0, 0.3)])
def test_contact_geometry_in_floats_is_the_terrain_methods(ground):
    # Terrain.height_above / project_normal / surface_point and Simulator._sphere_bottoms work in Python
    # floats for speed (ground truth every tick); they must give the numpy forms on the piece's frame
    # (to NUMPY_ULPS_M) and agree with each other exactly, also across an edge.
    s = Simulator(RobotParams().noise_free())
    s.reset(ground)
    rng = np.random.default_rng(5)
    r = s.params.contact_radius
    for _ in range(40):
        s.data.geom_xpos[s._sphere] = rng.uniform([0.1, -0.2, -0.05], [0.5, 0.2, 0.1], (6, 3))
        bottoms, along, clear = s._sphere_bottoms(s.data)
        for i, c in enumerate(s.data.geom_xpos[s._sphere]):
            origin, _, normal, _ = ground.frame_at_x(float(c[0]))
            b = c - r * normal
            np.testing.assert_allclose(bottoms[i], b, rtol=0, atol=NUMPY_ULPS_M)
            assert clear[i] == ground.height_above(c) - r
            assert clear[i] == pytest.approx(float(np.dot(c - origin, normal)) - r, rel=0, abs=NUMPY_ULPS_M)
            origin, along_v, _, s0 = ground.frame_at_x(float(b[0]))
            assert tuple(along[i]) == ground.project_normal(b)
            assert tuple(along[i]) == pytest.approx((s0 + float(np.dot(b - origin, along_v)), float(b[1])),
                                                    rel=0, abs=NUMPY_ULPS_M)
            sp, y = float(along[i][0]), float(along[i][1])
            origin, along_v, _, s0 = ground.frame_at_x(ground.x_of_along(sp))
            np.testing.assert_allclose(ground.surface_point(sp, y),
                                       origin + (sp - s0) * along_v + np.array([0.0, y, 0.0]),
                                       rtol=0, atol=NUMPY_ULPS_M)


def test_contact_pads_give_the_feet_torsional_friction_and_the_default_keeps_points():
    # The default robot's contact points: sliding friction only (condim 3), as before the option.
    sim = Simulator(seed=0)
    sim.reset(Terrain.level())
    sim.step(np.zeros(8))       # one control period: toe and heel of each foot touch (the third points are raised)
    assert sim.data.ncon >= 4 and set(sim.data.contact.dim[:sim.data.ncon].tolist()) == {3}
    pads = yaml.safe_load((Path(__file__).resolve().parents[1] / "config" / "contact_pads.yaml").read_text())
    over = pads["sim_node"]["ros__parameters"]
    p = replace(RobotParams(), **over)
    sim = Simulator(p, seed=0)
    sim.reset(Terrain.level())
    sim.step(np.zeros(8))
    n = sim.data.ncon
    # every foot-ground contact now has a torsional row, with the pad's coefficient (m per N)
    assert n >= 4 and set(sim.data.contact.dim[:n].tolist()) == {4}
    assert np.allclose(sim.data.contact.friction[:n, 2], over["torsional_friction"])
    with pytest.raises(ValueError, match="contact_condim"):
        replace(RobotParams(), contact_condim=5)


def _stand(p: RobotParams, ground: Terrain, ticks: int, x: float = 0.0) -> Simulator:
    s = Simulator(p, seed=3)
    s.reset(ground, x=x)
    hold(s, np.zeros(8), ticks)
    return s


@pytest.mark.parametrize("ground", [Terrain.level(), Terrain.slope(7.0), Terrain.slope(-7.0)])
def test_the_sole_plate_touches_nothing_on_a_plane(ground):
    # The pads hold the plate sole_plate_gap off a plane: standing 2 s gives the same bits with the plate's
    # ground contact off (the model before session 18), so the paper's experiments on uniform slopes and the
    # level gait are unchanged by it.
    on, off = (_stand(replace(RobotParams(), sole_plate_contact=c), ground, 70) for c in (True, False))
    assert on.params.sole_plate_gap == 0.0015
    assert np.array_equal(on.data.qpos, off.data.qpos) and np.array_equal(on.data.qvel, off.data.qvel)
    assert on._plate_contacts == [] and np.array_equal(on.ground_truth().contact_forces,
                                                       off.ground_truth().contact_forces)
    with pytest.raises(ValueError, match="sole_plate_gap"):
        replace(RobotParams(), sole_plate_gap=0.0)


def test_the_sole_plate_rests_on_a_convex_edge_and_the_gauges_read_its_load_by_the_lever_rule():
    # Both feet side by side across the edge of a -10 deg course, 0.06 m ahead of the foot centres: heel and
    # third point on the level part, the toe 5 mm above the slope.
    edge, p = 0.06, RobotParams().noise_free()
    s = _stand(p, Terrain.course(-10.0, course_start=edge), 70)
    assert not s.data.warning[0].number
    gt = s.ground_truth()
    plate = [(side, f, pt) for side, f, pt in s._plate_contacts if f > p.contact_load_threshold]
    assert {side for side, _, _ in plate} == {0, 1}                  # each foot rests on its plate
    assert all(abs(pt[0] - edge) < 2e-3 for _, _, pt in plate)       # at the edge
    # The support polygon reaches the edge: the COG (over the foot centres, 60 mm behind it) is inside it.
    assert abs(gt.support_polygon[:, 0].max() - edge) < 2e-3 and gt.support_margin > 0.04
    # The plate carries the gauges: its load splits by its place on the heel-toe line, (0.1 + 0.06) / 0.2
    # to the toe gauge. What the gauges read beyond the points' own loads is the plate's, so split.
    obs = s.step(np.zeros(8))
    f = s.ground_truth().contact_forces
    a = 0.5 - p.third_point_back
    for side in (0, 1):
        on_plate = sum(fp for sd, fp, _ in s._plate_contacts if sd == side)
        toe = obs.gauges[2 * side] - f[3 * side] - a * f[3 * side + 2]
        heel = obs.gauges[2 * side + 1] - f[3 * side + 1] - (1 - a) * f[3 * side + 2]
        assert on_plate > 10.0
        assert toe == pytest.approx(0.8 * on_plate, rel=0.03) and heel == pytest.approx(0.2 * on_plate, rel=0.05)
    # All the weight is on the gauges (eqs. 1-3 read F_tot), and none of it on a plate without ground contact.
    assert sum(obs.gauges) == pytest.approx(p.gravity * s.model.body_mass.sum(), rel=0.03)
    # Without the plate's ground contact the feet tip toe-down about the heel-third lines until the toes meet
    # the slope: the robot leans 37 mm forward; on the plate it stays upright.
    off = _stand(replace(p, sole_plate_contact=False), Terrain.course(-10.0, course_start=edge), 70)
    assert off._plate_contacts == [] and off.ground_truth().com[0] > 0.03 and abs(gt.com[0]) < 0.01
