"""Every physical parameter of the simulated SD-2, in one place, with reasons.

SD-2's real dimensions, masses, motors and gear ratios are not public. The
paper (Salatian, Yi & Zheng 1997, section 2) gives only the topology (9 links,
8 hinge joints, no knees, front/back symmetric, three contact points per foot
with strain gauges at toe and heel), the amplifier limits (12 V, 2 A per
joint) and potentiometers for the joint angles. Everything else below is
chosen; the reason is next to each value. `mjcf(params)` renders the
parameters as the MuJoCo model, so the XML can never disagree with them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from sd2_common.robot import JOINT_NAMES

from .terrain import MAX_BLEND_PIECES

# Contact spheres, in the order of GroundTruth.contact_forces.
CONTACT_NAMES: tuple[str, ...] = (
    "left_toe", "left_heel", "left_third", "right_toe", "right_heel", "right_third",
)
ACTUATOR_MODES = ("voltage", "torque")


@dataclass(frozen=True)
class RobotParams:
    # ---- geometry (m). Sole = bottom of the contact spheres, home posture.
    foot_length: float = 0.20
    """L, toe-to-heel contact distance. With the COG 0.658 m up, h/L = 3.29.
    Was 0.16 (h/L 4.07), then 0.19: the level gait's PP0 staggers the feet by
    0.5 L, so the rear edge of its support area is the diagonal heel-heel line,
    and the 7 deg shift h tan 7 must stay inside it (L = 0.16: exactly on it,
    fell in the first second). The taller torso of the torso-authority change
    (leg_length, torso_com_height) raised h; with L = 0.19 and 0.36 m legs
    (h 0.695) PP0 fell on 7 deg at 2.1 s; with 0.20 and 0.32 m legs the level
    gait holds PP2 on 7 deg (measured in docs/gait.md)."""
    contact_radius: float = 0.004
    """Small spheres approximate the paper's point contacts (Fig. 3)."""
    third_point_medial: float = 0.07
    """Lateral offset of the unsensed third point toward the other foot.
    Wide, because the single-support triangle narrows to nothing at the heel."""
    third_point_back: float = 0.25
    """Third point this fraction of L behind the foot centre. The support
    triangle toe-heel-third is widest at the third point; uphill the COG
    projection moves toward the heel (X/L 0.64 at PP2 on 7 deg), where a
    mid-length third point leaves a 2 cm wide triangle and single support on
    7 deg fell in some seeds; a quarter back keeps >= 3.7 cm there (and 2 cm at
    X/L 1.3, -3 deg downhill). f_heel - f_toe stays monotonic in the COG
    position; the unsensed third point takes ~10 % of the load in single
    support (double support: none, see third_point_raise). 0 (mid-length, as
    the paper's toe-heel symmetric foot) is the model variant of
    sd2_sim/config/foot_midlength.yaml (docs/climb.md "The mid-length foot"):
    with its own gait it climbs downhill (-3 deg 8/10 seeds, -5 deg 6/10;
    this default 0/10), but its level gait alone falls back on 7 deg before
    PP2 and pseudo-dynamic learning on 5 deg (E6) falls in 9 of 10 seeds."""
    third_point_sensed: bool = True
    """The gauges see the third point's load: the toe and heel gauges carry the
    foot plate, so a load on the third point reaches them by the lever rule
    (a quarter L from the heel: 1/4 to the toe gauge, 3/4 to the heel gauge),
    and eqs. (1)-(3) read the centre of pressure of the whole foot. Was False
    (the third point outside the gauges' load path): then a foot that stands
    on its third point reads as unloaded, which is what happens on the crease
    of a level-to-slope edge (a foot across it stands on toe, heel and third
    point at different heights): on +5 deg the gauges read the COG 0.2 L
    ahead of where it was, and the sensor unit trained the robot backwards
    into a fall (docs/climb.md, "The transition"). On level ground the third
    point carries ~10 % in single support, so the level gait's PP2 now reads
    X/L 1.065 (the true COG, 1.067) instead of 1.12."""
    third_point_toe_share: float = -1.0
    """With third_point_sensed: the share of the third point's load that the toe
    gauge reads (the rest: the heel gauge). Negative (default): the lever rule,
    0.5 - third_point_back (a quarter back: 1/4 to the toe). 0: the third point
    sits on the heel gauge's load path (mounted on the heel's bar), so a foot
    standing on heel and third point with its toe hanging (across a convex
    edge) reads an unloaded toe, which the sensor unit's touch-down reflex
    answers by turning the toe down (docs/climb.md, "The third point on the
    heel gauge")."""
    toe_outward: float = 0.01
    """m, the toe contact point this far outward (away from the other foot) of
    the ankle's sagittal plane. 10 mm with heel_outward (the default robot since
    session 21, docs/climb.md "Session 21: the wide foot is the default"): the
    level gait's joint angles are designed relative to the ankle plane, so the
    toe-heel line 10 mm outward puts the COG 10 mm further inside each stance
    triangle on the lateral side. 0 (the sessions 1-20 robot, the overlay
    config/foot_narrow.yaml): the line under the ankle, the COG 10.6-15.3 mm
    medial of it in single support (PP2, PP1 of the level walk), all the lateral
    margin there was (docs/climb.md, "The convex edge, traced"). The plate
    widens outward with the points."""
    heel_outward: float = 0.01
    """m, the heel contact point this far outward of the ankle's sagittal plane (see toe_outward)."""
    third_point_raise: float = 0.0001
    """The third sphere sits 0.1 mm above the toe-heel sole plane. Under load
    the stiff contacts sink 0.025 mm at 30 N, 0.07 mm at 87 N, so while the toe-heel lines carry the
    robot (double support) it is unloaded and F_tot of the four gauges is the
    whole weight, as the paper's eqs. (1)-(3) assume; in single support it
    catches the foot after 0.13 deg of inward roll and gives lateral support."""
    foot_width: float = 0.085
    foot_thickness: float = 0.02
    ankle_pitch_height: float = 0.05
    """Ankle pitch axis above the sole (foot body origin)."""
    ankle_link_length: float = 0.03
    """Ankle roll axis above the ankle pitch axis (chain leg-roll-link-pitch-foot)."""
    leg_length: float = 0.32
    """Ankle roll axis to hip roll axis (hip pitch axis 0.43 m above the sole).
    Was 0.52: knee-less double support is a closed chain that keeps the hips
    midway between the feet, so the COG moves only by bending the torso, and
    on a slope theta the bend must satisfy r sin(beta - theta) = sin(theta) (H
    + mu_l'/mu_t) (docs/slope-feasibility.md). With H = 0.63 the torso
    authority K = (H + mu_l'/mu_t)/r was 3.86: K sin 20 > 1, no bend could
    restore PP0-1, PP3 on 20 deg and PP1/PP3 failed on +-10. Shorter legs
    (with the taller torso below) give K = 1.27 (K sin 20 = 0.43); 0.36 gave
    1.39 but raised the COG so far that PP0 fell on 7 deg (see foot_length)."""
    hip_link_length: float = 0.03
    """Hip roll axis to the (collinear) hip pitch axis."""
    hip_half_width: float = 0.085
    """Lateral distance of each leg from the midline; the COG moves this far
    to reach single support; leaves 2 cm between the sole plates."""
    torso_size: tuple[float, float, float] = (0.16, 0.26, 0.64)
    """Torso box (x, y, z); its bottom sits 0.02 m above the hip pitch axis.
    Was 0.36 tall; 0.64 makes room for the higher COM below (1.13 m total)."""
    torso_com_height: float = 0.40
    """Torso COM above the hip pitch axis (computer and batteries high in the
    box, so above the box centre 0.34). Was 0.22. The torso's lever r sets the
    authority of the hip-pitch pair, the only joint that moves the COG in double
    support: 0.29 m of COG per rad (was 0.13); with the shorter legs K = 1.27, so
    20 deg needs a 45.5 deg bend at PP0 (measured, docs/slope-feasibility.md) and
    the level gait's PP1 needs 10.0 deg of torso instead of 20.8. The whole COG
    is 0.658 m up (h/L 3.29)."""
    leg_com_from_top: float = 0.15
    """Leg COM below the hip roll axis (motor masses near the top)."""

    # ---- masses (kg). Total 12.4 kg, inside the 10-15 kg brief.
    torso_mass: float = 9.0
    """Torso carries the 4 hip motors, the frame, computer and batteries: 73 %
    of the mass (was 7.5 kg, 61 %). A heavier torso and lighter legs lower K
    (mu_l'/mu_t 0.22 -> 0.077 m), so bending the torso moves the COG more."""
    hip_link_mass: float = 0.3
    """Was 0.4; lighter legs, see torso_mass."""
    leg_mass: float = 0.8
    """Includes the two ankle motors and gearboxes (shorter leg: was 1.3)."""
    ankle_link_mass: float = 0.2
    """Was 0.3; lighter legs, see torso_mass."""
    foot_mass: float = 0.4

    # ---- joints
    hip_pitch_range_deg: float = 70.0
    """Was 45: the torso route on 20 deg needs a 45.5 deg bend on top of the
    level gait's PP1 (left hip pitch -17.8 deg): -63.3 deg (measured)."""
    hip_roll_range_deg: float = 40.0
    """Was 30: the shorter leg lifts the swing foot less per degree; the swing
    hip roll is 34.1 deg at PP2 for 4 cm of clearance."""
    ankle_pitch_range_deg: float = 45.0
    """Symmetric; the stance ankle leans the robot 21.5 deg on 20 deg."""
    ankle_roll_range_deg: float = 40.0
    """Was 30; follows hip_roll_range_deg (the ankle roll mirrors the hip roll)."""
    joint_damping: float = 0.5
    """N m s/rad, gearbox viscous loss (back-EMF damping is in the actuator)."""
    joint_frictionloss: float = 0.2
    """N m, gearbox dry friction; small against the ~5-10 N m holding torques."""

    # ---- DC motor + gearbox, command = amplifier voltage (paper: 12 V, 2 A)
    actuator_mode: str = "voltage"
    """'voltage' (command in V) or 'torque' (command in N m, same clamp)."""
    gear_ratio: float = 700.0
    """N: max torque 35 N m, no-load speed 0.69 rad/s (the gait needs < 0.05),
    back-EMF damping N^2 kt ke / R = 153 N m s/rad. Was 350: with the whole
    robot (~5 kg m^2) on the stance ankle, the 28 ms PI loop was underdamped
    and rocked the foot heel-toe; doubling N quadruples the damping, so the
    stance ankle can be stiff enough for 7 deg (docs/gait.md)."""
    motor_kt: float = 0.025
    """N m/A torque constant (small 12 V DC motor)."""
    motor_ke: float = 0.025
    """V s/rad back-EMF constant (= kt in SI)."""
    motor_resistance: float = 2.0
    """Ohm armature resistance: stall current 6 A at 12 V, clamped to 2 A."""
    max_voltage: float = 12.0
    max_current: float = 2.0
    rotor_inertia: float = 1.0e-6
    """kg m^2; reflected through the gearbox as armature = J N^2 = 0.09."""

    # ---- sensors
    pot_range_deg: float = 300.0
    pot_bits: int = 12
    """12-bit ADC over a 300 deg pot: 0.073 deg (1.28 mrad) per count."""
    pot_noise_std: float = 0.0006
    """rad, about half a count of electrical noise."""
    gauge_noise_std: float = 0.3
    """N per gauge; the paper set eps = 1 N from the noise level."""
    gauge_resolution: float = 0.1
    """N, the paper's force unit."""
    gauge_bias: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    """N per gauge [l_toe, l_heel, r_toe, r_heel], added to every reading."""
    tilt_noise_std: float = 0.00087
    """rad (0.05 deg) per axis: an inclinometer on the torso reads its roll and
    pitch to gravity (`Observation.tilt`, /imu). Not one of the paper's SD-2
    sensors (force sensors and pots only): the climb's roll reflex reads it
    (docs/climb.md "The roll reflex"). Its noise has its own generator, so the
    pots' and gauges' readings are the same with or without it."""

    # ---- contact (soft-contact parameters of MuJoCo)
    friction: float = 1.0
    """Sliding friction; > tan(20 deg) = 0.36 with margin (brief asks >= 0.8)."""
    solref: tuple[float, float] = (0.005, 1.0)
    """Time constant 5 ms (>= 2 timesteps, stable) and critical damping: stiff
    enough that the feet sink < 1 mm under the robot's weight."""
    solimp: tuple[float, float, float] = (0.95, 0.99, 0.001)
    """High impedance reached within 1 mm penetration."""
    friction_cone: str = "elliptic"
    """MuJoCo friction cone. With the default pyramidal cone and impratio 1 the
    soft contacts let a foot creep downhill on 7 deg at ~0.7 mm/s (measured:
    150 mm in 220 s of single support, then a fall); elliptic + impratio 10
    cut that 20-fold (0.03 mm/s), as MuJoCo's docs advise against slip."""
    impratio: float = 10.0
    """Ratio of frictional to normal constraint impedance (see friction_cone)."""
    contact_condim: int = 3
    """MuJoCo condim of the contact spheres: 3 sliding friction only (a point), 4 adds torsional
    friction (a pad of finite size resists spinning about its normal)."""
    torsional_friction: float = 0.005
    """m: torsional friction per N of normal force with contact_condim >= 4 (MuJoCo's default)."""
    sole_plate_contact: bool = True
    """The foot plate touches the ground, as a real sole does, not only the other foot. Before
    session 18 (False) it was drawn and met the other foot only: across a slope's edge the ground
    passed through it where no contact point held it off, and the foot stood on one or two of its
    points (docs/climb.md, "The convex edge, traced"). Now a plate corner rests on a convex edge
    and the plate's medial front meets an upslope beside a hanging third point. Its load reaches
    the toe and heel gauges by the lever rule, as the third point's does (the plate carries the
    gauges), and its contact points count in the ground-truth support polygon. On a plane the
    points hold it sole_plate_gap off: it touches nothing on level ground or a uniform slope (a walk
    and static rounds are bit-identical to False), and an outward roll of 8.6 deg about the
    toe-heel line would be needed. One-edge climbs, 10 seeds (docs/climb.md "Session 18"): +7 deg
    9 of 10 (1 before), +10 6 of 10 (0)."""
    sole_plate_gap: float = 0.0015
    """m, the plate's bottom above the sole plane (the contact points' bottoms): the pads' height.
    1.5 mm climbed 33 of 60 one-edge cells (-6..+7 deg), 3 mm 32 (docs/climb.md "Session 18").
    It was 15 mm while the plate met nothing but the other foot."""
    contact_load_threshold: float = 0.5
    """N; a contact carrying more counts as loaded (contact flags, polygon)."""

    # ---- simulation
    timestep: float = 0.001
    control_period: float = 0.028
    """One Simulator.step = one setpoint period of the paper (28 ms)."""
    fall_tilt_deg: float = 75.0
    """Torso tilt from the ground normal that counts as a fall. The adaptive
    unit bends the torso on purpose: restoring PP1 on 20 deg tilts it 55.7 deg
    from the slope normal (measured, docs/slope-feasibility.md), so 60 (before:
    30, then 60) would flag a stable posture; a real fall also shows as a
    non-foot contact."""
    gravity: float = 9.81

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            vals = v if isinstance(v, tuple) else (v,)
            for x in vals:
                if isinstance(x, (int, float)) and not math.isfinite(x):
                    raise ValueError(f"RobotParams.{f.name} must be finite, got {v!r}")
        positive = ("foot_length", "contact_radius", "foot_width", "foot_thickness",
                    "ankle_pitch_height", "ankle_link_length", "leg_length",
                    "hip_link_length", "hip_half_width", "torso_mass", "hip_link_mass",
                    "leg_mass", "ankle_link_mass", "foot_mass", "gear_ratio", "motor_kt",
                    "motor_ke", "motor_resistance", "max_voltage", "max_current",
                    "rotor_inertia", "pot_range_deg", "timestep", "control_period",
                    "fall_tilt_deg", "friction", "gravity", "impratio")
        for name in positive:
            if getattr(self, name) <= 0:
                raise ValueError(f"RobotParams.{name} must be > 0, got {getattr(self, name)}")
        for name in ("pot_noise_std", "gauge_noise_std", "gauge_resolution", "tilt_noise_std",
                     "joint_damping", "joint_frictionloss", "third_point_medial", "third_point_raise",
                     "toe_outward", "heel_outward", "contact_load_threshold"):
            if getattr(self, name) < 0:
                raise ValueError(f"RobotParams.{name} must be >= 0, got {getattr(self, name)}")
        if not -1.0 <= self.third_point_toe_share <= 1.0:
            raise ValueError("RobotParams.third_point_toe_share must be in [0, 1], or negative down to -1 "
                             f"(the lever rule), got {self.third_point_toe_share}")
        if not -0.5 <= self.third_point_back <= 0.5:
            raise ValueError("RobotParams.third_point_back must be in [-0.5, 0.5] (toe .. heel), "
                             f"got {self.third_point_back}")
        if self.contact_condim not in (3, 4, 6) or not self.torsional_friction >= 0.0:
            raise ValueError(f"RobotParams.contact_condim must be 3, 4 or 6 and torsional_friction >= 0, got "
                             f"{self.contact_condim}, {self.torsional_friction}")
        if self.friction_cone not in ("elliptic", "pyramidal"):
            raise ValueError(f"friction_cone must be 'elliptic' or 'pyramidal', got {self.friction_cone!r}")
        if self.actuator_mode not in ACTUATOR_MODES:
            raise ValueError(f"actuator_mode must be one of {ACTUATOR_MODES}, got {self.actuator_mode!r}")
        if self.pot_bits < 0:
            raise ValueError(f"pot_bits must be >= 0 (0 = no quantisation), got {self.pot_bits}")
        if len(self.gauge_bias) != 4:
            raise ValueError(f"gauge_bias needs 4 values, got {len(self.gauge_bias)}")
        if len(self.torso_size) != 3 or min(self.torso_size) <= 0:
            raise ValueError(f"torso_size needs 3 positive values, got {self.torso_size}")
        ratio = self.control_period / self.timestep
        if round(ratio) < 1 or abs(ratio - round(ratio)) > 1e-6:
            raise ValueError(f"control_period ({self.control_period}) must be a whole "
                             f"multiple of timestep ({self.timestep})")
        if self.ankle_pitch_height <= self.contact_radius + self.foot_thickness / 2:
            raise ValueError("ankle_pitch_height must clear the foot plate and spheres")
        if not self.third_point_raise + 0.0005 <= self.sole_plate_gap <= self.ankle_pitch_height - self.foot_thickness:
            raise ValueError("RobotParams.sole_plate_gap must leave the plate above the third point (by 0.5 mm) and "
                             f"below the ankle axis, got {self.sole_plate_gap}")

    # ---- derived quantities
    @property
    def substeps(self) -> int:
        return int(round(self.control_period / self.timestep))

    @property
    def max_torque(self) -> float:
        """N m at the joint: the 2 A current limit through kt and the gearbox."""
        return self.gear_ratio * self.motor_kt * self.max_current

    @property
    def volt_gain(self) -> float:
        """N m per V at zero speed: N kt / R."""
        return self.gear_ratio * self.motor_kt / self.motor_resistance

    @property
    def emf_damping(self) -> float:
        """N m s/rad of back-EMF damping: N^2 kt ke / R."""
        return self.gear_ratio ** 2 * self.motor_kt * self.motor_ke / self.motor_resistance

    @property
    def armature(self) -> float:
        return self.rotor_inertia * self.gear_ratio ** 2

    @property
    def pot_resolution(self) -> float:
        """Return rad per ADC count (0 = no quantisation)."""
        return 0.0 if self.pot_bits == 0 else math.radians(self.pot_range_deg) / 2 ** self.pot_bits

    @property
    def hip_pitch_height(self) -> float:
        return (self.ankle_pitch_height + self.ankle_link_length + self.leg_length
                + self.hip_link_length)

    @property
    def total_mass(self) -> float:
        """Return the robot's mass (kg): torso and both legs."""
        return self.torso_mass + 2 * (self.hip_link_mass + self.leg_mass
                                      + self.ankle_link_mass + self.foot_mass)

    def noise_free(self) -> "RobotParams":
        """Return the same robot with ideal sensors (no noise, no bias, no quantisation)."""
        return replace(self, pot_noise_std=0.0, pot_bits=0, gauge_noise_std=0.0,
                       gauge_resolution=0.0, gauge_bias=(0.0, 0.0, 0.0, 0.0), tilt_noise_std=0.0)


def _box_inertia(mass: float, sx: float, sy: float, sz: float) -> str:
    """Diagonal inertia of a solid box with full sizes sx, sy, sz."""
    ix = mass * (sy ** 2 + sz ** 2) / 12
    iy = mass * (sx ** 2 + sz ** 2) / 12
    iz = mass * (sx ** 2 + sy ** 2) / 12
    return f"{ix:.6g} {iy:.6g} {iz:.6g}"


def _leg_xml(p: RobotParams, side: str) -> str:
    s = 1.0 if side == "left" else -1.0
    r = p.contact_radius
    hp, hr = math.radians(p.hip_pitch_range_deg), math.radians(p.hip_roll_range_deg)
    ap, ar = math.radians(p.ankle_pitch_range_deg), math.radians(p.ankle_roll_range_deg)
    sole = -p.ankle_pitch_height                      # sole z in the foot frame
    cz = sole + r                                     # sphere centres
    plate_z = cz + p.foot_thickness / 2 + 0.001       # the foot's centre of mass: 11 mm above the sphere centres
    plate_c = sole + p.sole_plate_gap + p.foot_thickness / 2   # the plate's centre: its bottom sole_plate_gap up
    medial = -s * p.third_point_medial                # toward the other foot
    toe_y, heel_y = s * p.toe_outward + 0.0, s * p.heel_outward + 0.0    # away from the other foot (+ 0.0: no "-0")
    plate_w = p.foot_width + max(p.toe_outward, p.heel_outward)
    plate_y = -s * (p.third_point_medial - plate_w / 2 + 0.005)
    plate_len = p.foot_length + 2 * r
    return f"""
      <body name="{side}_hip_link" pos="0 {s * p.hip_half_width:.6g} 0">
        <joint name="{side}_hip_pitch" class="pitch" range="{-hp:.6g} {hp:.6g}"/>
        <inertial pos="0 0 {-p.hip_link_length / 2:.6g}" mass="{p.hip_link_mass:.6g}"
                  diaginertia="{_box_inertia(p.hip_link_mass, 0.06, 0.06, 0.06)}"/>
        <geom class="link" type="cylinder" size="0.03 0.03" euler="0 90 0" rgba="0.3 0.3 0.35 1"/>
        <body name="{side}_leg" pos="0 0 {-p.hip_link_length:.6g}">
          <joint name="{side}_hip_roll" class="roll" range="{-hr:.6g} {hr:.6g}"/>
          <inertial pos="0 0 {-p.leg_com_from_top:.6g}" mass="{p.leg_mass:.6g}"
                    diaginertia="{_box_inertia(p.leg_mass, 0.05, 0.05, p.leg_length)}"/>
          <geom class="link" type="capsule" size="0.022" fromto="0 0 -0.03 0 0 {-p.leg_length + 0.03:.6g}"/>
          <geom class="link" type="cylinder" size="0.03 0.03" euler="90 0 0" rgba="0.3 0.3 0.35 1"/>
          <body name="{side}_ankle_link" pos="0 0 {-p.leg_length:.6g}">
            <joint name="{side}_ankle_roll" class="roll" range="{-ar:.6g} {ar:.6g}"/>
            <inertial pos="0 0 {-p.ankle_link_length / 2:.6g}" mass="{p.ankle_link_mass:.6g}"
                      diaginertia="{_box_inertia(p.ankle_link_mass, 0.05, 0.05, 0.05)}"/>
            <geom class="link" type="cylinder" size="0.025 0.025" euler="0 90 0" rgba="0.3 0.3 0.35 1"/>
            <body name="{side}_foot" pos="0 0 {-p.ankle_link_length:.6g}">
              <joint name="{side}_ankle_pitch" class="pitch" range="{-ap:.6g} {ap:.6g}"/>
              <inertial pos="0 0 {plate_z + p.foot_thickness / 2:.6g}" mass="{p.foot_mass:.6g}"
                        diaginertia="{_box_inertia(p.foot_mass, plate_len, p.foot_width, p.foot_thickness)}"/>
              <geom class="link" type="cylinder" size="0.025 0.025" euler="90 0 0" rgba="0.3 0.3 0.35 1"/>
              <geom name="{side}_sole_plate" class="plate" type="box"
                    size="{plate_len / 2:.6g} {plate_w / 2:.6g} {p.foot_thickness / 2:.6g}"
                    pos="0 {plate_y:.6g} {plate_c:.6g}"/>
              <geom name="{side}_toe" class="contact" pos="{p.foot_length / 2:.6g} {toe_y:.6g} {cz:.6g}" rgba="0.9 0.2 0.2 1"/>
              <geom name="{side}_heel" class="contact" pos="{-p.foot_length / 2:.6g} {heel_y:.6g} {cz:.6g}" rgba="0.2 0.2 0.9 1"/>
              <geom name="{side}_third" class="contact" pos="{-p.third_point_back * p.foot_length:.6g} {medial:.6g} {cz + p.third_point_raise:.6g}" rgba="0.2 0.8 0.2 1"/>
            </body>
          </body>
        </body>
      </body>"""  # noqa: E501 (MJCF text)


def mjcf(p: RobotParams | None = None, blend_boxes: int = 0) -> str:
    """MJCF text of SD-2 for these parameters (ground geoms included, level).

    blend_boxes: ground boxes for the pieces of a staged course (Terrain.blend_pieces()), out of the
    way and colliding with nothing until Simulator.set_terrain places them. None by default: each
    costs every substep its broadphase checks (19 cost 5 % of the physics, measured in session 13).
    """
    p = p or RobotParams()
    if not 0 <= blend_boxes <= MAX_BLEND_PIECES:
        raise ValueError(f"blend_boxes must be within 0..{MAX_BLEND_PIECES}, got {blend_boxes}")
    if p.actuator_mode == "voltage":
        # force = (N kt / R) V - (N^2 kt ke / R) qvel, clamped to N kt 2 A.
        act_default = (f'<general ctrllimited="true" ctrlrange="{-p.max_voltage:.6g} {p.max_voltage:.6g}" '
                       f'forcelimited="true" forcerange="{-p.max_torque:.6g} {p.max_torque:.6g}" '
                       f'gainprm="{p.volt_gain:.9g}" biastype="affine" '
                       f'biasprm="0 0 {-p.emf_damping:.9g}"/>')
    else:
        act_default = (f'<general ctrllimited="true" ctrlrange="{-p.max_torque:.6g} {p.max_torque:.6g}" '
                       f'forcelimited="true" forcerange="{-p.max_torque:.6g} {p.max_torque:.6g}" '
                       f'gainprm="1" biastype="none"/>')
    tx, ty, tz = p.torso_size
    torso_bottom = 0.02
    actuators = "\n    ".join(f'<general name="{n}" joint="{n}"/>' for n in JOINT_NAMES)
    sol = f'solref="{p.solref[0]:.6g} {p.solref[1]:.6g}" solimp="{p.solimp[0]:.6g} {p.solimp[1]:.6g} {p.solimp[2]:.6g}"'
    # With sole_plate_contact the plates meet the ground as the contact spheres do (their bits, friction, stiffness).
    plate_default = ('<default class="plate"><geom contype="5" conaffinity="6" density="0" rgba="0.55 0.55 0.6 1" '
                     f'condim="3" friction="{p.friction:.6g} 0.005 0.0001" {sol}/></default>'
                     if p.sole_plate_contact else
                     '<default class="plate"><geom contype="4" conaffinity="4" density="0" rgba="0.55 0.55 0.6 1"/>'
                     '</default>')
    blend_xml = "".join(
        ["\n    <!-- The pieces of a staged course (Terrain.blend): set_terrain shortens each to its piece. -->"]
        * (blend_boxes > 0)
        + [f'\n    <geom name="ground_blend_{k}" class="ground" size="5 10 0.5" pos="0 0 -100" rgba="0 0 0 0"/>'
           for k in range(blend_boxes)])
    return f"""<mujoco model="sd2">
  <!-- Generated by sd2_sim.robot_params.mjcf(); edit RobotParams, not this file. -->
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{p.timestep:.6g}" integrator="implicitfast" gravity="0 0 {-p.gravity:.6g}"
          cone="{p.friction_cone}" impratio="{p.impratio:.6g}">
    <!-- The ground boxes move at run time; the midphase BVH of the world body
         would keep their compile-time boxes, so it is off (few geoms anyway). -->
    <flag midphase="disable"/>
  </option>
  <!-- Fixed extent: the 200 m ground boxes would otherwise push the near clip plane out. -->
  <statistic extent="1.5" center="0 0 0.5"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="4096"/></visual>
  <default>
    <joint type="hinge" damping="{p.joint_damping:.6g}" frictionloss="{p.joint_frictionloss:.6g}"
           armature="{p.armature:.6g}" limited="true"/>
    <default class="pitch"><joint axis="0 1 0"/></default>
    <default class="roll"><joint axis="1 0 0"/></default>
    <!-- Bit 1: robot, bit 2: ground, bit 4: foot-vs-foot. Links touch only the
         ground (fall detection); the sole plates the other foot, and the ground
         with sole_plate_contact. -->
    <default class="link"><geom contype="1" conaffinity="2" density="0" rgba="0.75 0.75 0.8 1"
                                friction="{p.friction:.6g} 0.005 0.0001" {sol}/></default>
    {plate_default}
    <default class="contact"><geom type="sphere" size="{p.contact_radius:.6g}" contype="5" conaffinity="6"
                                   density="0" condim="{p.contact_condim:d}" friction="{p.friction:.6g} {p.torsional_friction:.6g} 0.0001" {sol}/></default>
    <default class="ground"><geom type="box" contype="2" conaffinity="1" condim="3"
                                  friction="{p.friction:.6g} 0.005 0.0001" {sol} material="grid"/></default>
    {act_default}
  </default>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.35 0.4 0.45" width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true" reflectance="0.1"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.6 0.75 0.9" rgb2="0.1 0.15 0.2" width="256" height="256"/>
  </asset>
  <worldbody>
    <light name="sun" pos="1 -1 3" dir="-0.3 0.3 -1" directional="true" diffuse="0.8 0.8 0.8"/>
    <!-- Ground pieces; Simulator.set_terrain moves/enables them at run time. Both
         must collide at compile time, or MuJoCo leaves them out of the BVH. -->
    <geom name="ground_level" class="ground" size="100 10 0.5" pos="0 0 -0.5"/>
    <geom name="ground_slope" class="ground" size="100 10 0.5" pos="0 0 -100" rgba="0 0 0 0"/>{blend_xml}
    <body name="torso" pos="0 0 {p.hip_pitch_height:.6g}">
      <freejoint name="root"/>
      <inertial pos="0 0 {p.torso_com_height:.6g}" mass="{p.torso_mass:.6g}"
                diaginertia="{_box_inertia(p.torso_mass, tx, ty, tz)}"/>
      <geom name="torso" class="link" type="box" size="{tx / 2:.6g} {ty / 2:.6g} {tz / 2:.6g}"
            pos="0 0 {torso_bottom + tz / 2:.6g}" rgba="0.8 0.55 0.2 1"/>
      <geom name="hip_bar" class="link" type="capsule" size="0.02"
            fromto="0 {-p.hip_half_width:.6g} 0 0 {p.hip_half_width:.6g} 0"/>
      <site name="front_mark" pos="{tx / 2:.6g} 0 {torso_bottom + 0.7 * tz:.6g}" size="0.02" rgba="1 1 1 1"/>
      <camera name="three_quarter" pos="1.6 -1.3 0.55" xyaxes="0.63 0.78 0 -0.2 0.16 0.97" mode="trackcom"/>
{_leg_xml(p, "left")}
{_leg_xml(p, "right")}
    </body>
  </worldbody>
  <actuator>
    {actuators}
  </actuator>
</mujoco>
"""  # noqa: E501 (MJCF text)


if __name__ == "__main__":  # python -m sd2_sim.robot_params > model/sd2.xml
    print(mjcf(), end="")
