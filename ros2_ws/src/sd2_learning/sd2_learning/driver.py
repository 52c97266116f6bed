"""When and on what the adaptive unit trains (paper section 4).

No ROS here.

The `AdaptiveUnit` knows STEPS 0-11; this driver knows the experiment: in
static learning it waits until the gait memory holds the chosen PP and the
robot has settled, then trains every setpoint until converged; in
pseudo-dynamic learning it trains during the first half of every phase, with
the swing leg's ankle neuron disabled. The ROS node and the batch runner call
the same `on_tick`, once per setpoint, with the foot forces of time t and the
gait state emitted at t - period (the phase the robot is executing), so both
make the same decisions.
"""

from __future__ import annotations

import json
import math
from collections import deque
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from sd2_common.fileio import atomic_write_text
from sd2_control.cog import force_difference
from sd2_control.sequencer import REQUEST_HOLD, REQUEST_NONE, REQUEST_RELEASE  # noqa: F401 (re-exported)

from .adaptive_unit import AdaptiveUnit, Decision

MODES = ("off", "static", "pseudo_dynamic", "climb")
CONVERGE_RULES = ("window", "paper")
SWING_ANKLE_NEURON = {"left": 2, "right": 3}
SUPPORT_FROM = ("pp", "window")
PD_REWARDS = ("step", "round")
LATERAL_JOINTS = ("ankle", "hip")


def single_support_pp(swing_leg: Sequence[str], pp: int) -> bool:
    """Tell whether PP pp (end of phase pp, PP0 = end of phase 8) has one foot in the air.

    That is, a leg swings in that phase and in the next.
    """
    phase = pp if pp else 8
    return swing_leg[phase - 1] != "none" and swing_leg[phase % 8] != "none"


def disabled_neurons(swing_leg: Sequence[str], pp: int, swing_ankle: bool = True,
                     hips_only_in_double_support: bool = False, support_from: str = "pp") -> tuple[int, ...]:
    """Return the joint neurons that may not train at PP pp.

    The swing leg's ankle (its foot is in the air, paper section 4.2) and,
    with both feet down, both ankles (one ankle alone fights the closed
    chain of the two knee-less legs; the hip pair bends the torso and does
    not).

    support_from: 'pp' judges "both feet down" at PP pp itself (a held PP);
    'window' over phase pp, where pseudo-dynamic learning trains PP pp: PP3
    and PP7 have both feet down, but during phases 3 and 7 one foot swings
    and the stance ankle can act.
    """
    if support_from not in SUPPORT_FROM:
        raise ValueError(f"support_from must be one of {SUPPORT_FROM}, got {support_from!r}")
    double = (swing_leg[(pp if pp else 8) - 1] == "none" if support_from == "window"
              else not single_support_pp(swing_leg, pp))
    if hips_only_in_double_support and double:
        return (2, 3)
    swing = swing_leg[(pp if pp else 8) - 1]
    return (SWING_ANKLE_NEURON[swing],) if swing_ankle and swing in SWING_ANKLE_NEURON else ()


class ConvergenceRule:
    """When a round of STEPS 0-11 is over, judged on its training steps' df errors.

    'paper': the first reading within eps (STEP 2 as written: one reading
    |df_bal - df| < eps ends the round). With df's noise near eps at a held
    posture (sigma ~1.3-1.5 N against eps = 1 N, docs/servo.md) a lucky reading
    ends a round that is still off. 'window': the mean df error of the last
    `window` training steps is within eps (the noise of the mean is
    sigma / sqrt(window)). The AU's own STEP 2 is unchanged either way: it
    makes no change on a reading within eps; under 'window' the round goes on
    and the next reading decides again.
    """

    def __init__(self, rule: str, window: int, eps_n: float) -> None:
        if rule not in CONVERGE_RULES:
            raise ValueError(f"converge rule must be one of {CONVERGE_RULES}, got {rule!r}")
        if int(window) < 1 or not eps_n > 0.0:
            raise ValueError("converge window must be >= 1 and eps > 0")
        self.rule = rule
        self.eps_n = float(eps_n)
        self._errors: deque[float] = deque(maxlen=int(window))

    def reset(self) -> None:
        self._errors.clear()

    def update(self, df_error: float, step_converged: bool) -> bool:
        """Take one training step (its df_bal - df in N and its STEP 2 verdict); tell whether the round is over."""
        if self.rule == "paper":
            return bool(step_converged)
        self._errors.append(float(df_error))
        return (len(self._errors) == self._errors.maxlen
                and abs(float(np.mean(self._errors))) < self.eps_n)


@dataclass(frozen=True)
class GaitPosition:
    """The fields of a gait state the driver needs (sd2_msgs/GaitState or sd2_control.gait.GaitStateData both fit)."""

    pp: int
    phase: int
    setpoint_index: int
    setpoints_per_phase: int
    holding: bool
    step_count: int = 0

    @classmethod
    def of(cls, gs) -> "GaitPosition":
        return cls(int(gs.pp), int(gs.phase), int(gs.setpoint_index),
                   int(gs.setpoints_per_phase), bool(gs.holding), int(gs.step_count))

    def next(self) -> tuple[int, int]:
        """(phase, index) of the setpoint the gait memory emits next."""
        if self.holding:
            return self.phase, self.setpoint_index
        if self.setpoint_index + 1 < self.setpoints_per_phase:
            return self.phase, self.setpoint_index + 1
        return self.phase % 8 + 1, 0


@dataclass
class DriverConfig:
    mode: str = "static"
    pp: int = 2                     # static: the PP trained (paper: PP2)
    settle_setpoints: int = 36      # static: setpoints held before training (1 s at 28 ms)
    max_training_steps: int = 20000  # static: a round that has not converged by then ends
    df_bal_source: str = "pp"       # pseudo-dynamic: 'pp' (df_bal of the PP) or 'trace' (level df per setpoint)
    # Static learning on the simulated SD-2 (docs/adaptive_unit.md, "Training period"):
    # one training step every 4 setpoints (112 ms) on the mean df of the last 2,
    # so that z sees the settled effect of the change, not the PI's lag and the
    # reaction transient (paper literal: train_every=1, df_window=1).
    train_every: int = 4            # setpoints per training step
    df_window: int = 2              # setpoints of df averaged for each training step
    disable_swing_ankle: bool = True  # static: exclude the swing leg's ankle neuron (always in pseudo-dynamic)
    # static, the approach (docs/climb.md "The approach"): on the way from home to the held PP the sensor
    # unit of the climb judges each PP it reaches and trains one whose X/L is off the level reference by
    # more than static_approach_tolerance_xl, then walks on to the held PP with it (the walker's prior).
    # Off by default: the default foot's level gait reaches PP2 on 3-7 deg (the paper's protocol). On in
    # the mid-length foot's parameter file (sd2_sim/config/foot_midlength.yaml), whose level gait alone
    # falls before PP2 on 7 deg, and on 5 deg in 4 of 10 seeds. 0.25: on 3 deg PP1 reads 0.16 off, on 5 deg 0.29
    static_approach: bool = False
    static_approach_tolerance_xl: float = 0.25
    # static: when a round is over (ConvergenceRule). 'window': |mean df error of the last converge_window
    # training steps| < eps, robust to df's noise; 'paper': the first reading within eps (STEP 2 literally)
    converge_rule: str = "window"
    converge_window: int = 10       # static: training steps in the window rule
    double_support_hips_only: bool = True  # pseudo-dynamic and climb: only the hip pair at PPs with both feet down
    # pseudo-dynamic: "both feet down" judged at the PP ('pp') or over the phase that trains it ('window')
    pd_support_from: str = "pp"
    # pseudo-dynamic: 'step' a training step every train_every setpoints of the window, z between
    # consecutive steps (paper); 'round' one training step per PP per round on the window's mean df
    # against the level trace's mean over the same setpoints, z against the same PP's window in the
    # previous round (needs the unit's memory_per_pp; docs/adaptive_unit.md)
    pd_reward: str = "step"
    pd_ankles: bool = True          # pseudo-dynamic: the stance ankle may train where one foot is down
    # climb (the sensor unit, sd2_learning.sensor_unit, docs/climb.md):
    su_tolerance_xl: float = 0.10   # X/L off the level reference by more than this -> hold and train the PP
    su_xl_window: int = 5           # setpoints at the end of a phase whose X/L (eqs. 1-3) are averaged
    # 'window': |mean df error of the last su_converge_window steps| < eps; 'paper': one step within eps
    su_converge_rule: str = "window"
    su_converge_window: int = 10    # training steps in the window rule
    su_max_training_steps: int = 3000  # a round that has not converged by then releases the PP anyway
    # climb: a held PP first takes the joint change the same PP's round learned in the climb the
    # neurons_in file came from (its climb_learned list, in round order), then trains the rest
    su_recall: bool = True
    su_recall_dq_deg: float = 0.1   # deg per setpoint per joint at which a recalled change is applied
    # climb, touch-down reflex at the landing PPs (PP3, PP7; docs/climb.md "The transition"):
    su_touchdown_reflex: bool = True    # hold the landing PP until the landing foot's toe and heel both carry load
    su_touchdown_min_load_n: float = 5.0  # N on each of toe and heel that counts as "carries load"
    su_touchdown_dq_deg: float = 0.05   # deg of landing-ankle pitch per setpoint while it does not
    su_touchdown_max_deg: float = 8.0   # deg, the most the reflex turns the ankle at one landing
    su_touchdown_settle: int = 5        # setpoints both must carry load in a row before the walk goes on
    # climb, landing-ankle rule while the landing foot comes down (phases 3 and 7, docs/climb.md):
    su_landing_follow: bool = True      # turn the landing ankle towards the end that has not touched yet
    su_landing_load_n: float = 4.0      # N on a gauge that counts as "this end has touched" (noise sigma 0.6 N)
    su_landing_dq_deg: float = 0.15     # deg of landing-ankle pitch per setpoint while only one end has touched
    su_landing_max_deg: float = 25.0    # deg, the most the rule turns the ankle in one landing phase
    su_landing_from: float = 0.5        # part of the landing phase after which the rule acts
    su_landing_weight_phase: bool = True  # also in the phase after the landing (the landed foot takes the weight)
    # only where the landing foot's toe - heel lies outside the level walk's band at that setpoint, mean +-
    # (sigma x its deviation + floor) (the gait file's landing_df_level/_spread): a level landing rocks the
    # three-point foot from toe to heel, and following that made a level climb fall in 3 of 10 seeds
    # (docs/climb.md, session 15)
    su_landing_band: bool = True
    su_landing_band_sigma: float = 3.0
    su_landing_band_floor_n: float = 2.0
    # take-back (docs/climb.md "Session 22"): where the rule's own turn in this landing has brought the other end
    # down and lifted the end that touched first (a foot turned toe-down across a convex edge pivots on the
    # edge and lifts its heel off the level ground), it turns back at su_landing_dq_deg per setpoint, the band
    # aside, at most as far as its own turn
    su_landing_takeback: bool = False
    # climb, landing stop (docs/climb.md "The landing stop"): from su_landing_from of a landing phase on, the
    # first setpoint at which a gauge of the landing foot carries su_landing_load_n freezes the four roll
    # joints (the swing foot's descent, by hip roll) at that setpoint for the rest of the phase. On by default
    # since session 4 (10 seeds: +3 8/10 as before, +5 6/10 (was 3), +15/+20 pass step 2 in 10/10; docs/climb.md)
    su_landing_stop: bool = True
    su_landing_stop_until: float = 0.9  # only a touch before this part of the phase (a level landing touches in its
    #                                     last setpoints, within 4 mm of the sole's designed height)
    # re-seek (docs/climb.md "Session 19"; on by default since session 21, "Session 21: the wide foot is the
    # default": with the 10 mm foot, as many climbs and more of them keep the 0.8 margin ratio at every PP): at a
    # landing PP the gait memory keeps (held and released) and whose foot ended the last landing in the air (toe
    # and heel below su_landing_load_n), the landing phase starts by taking back the roll travel earlier stops
    # removed, so the foot comes down again until it touches and stops there
    su_landing_restop: bool = True
    su_landing_restop_max_deg: float = 90.0  # deg per joint and landing taken back at most (90: all; 1 measured)
    # climb, lateral reflex (docs/climb.md "The lateral reflex", session 6; off by default, batch backend only):
    # in single support (a leg swings and its gauges read < su_lateral_swing_max_n) the stance foot's lateral
    # centre of pressure (mm from its toe-heel line, medial > 0) is estimated from its ankle-roll effort and its
    # gauges' load, COP = (medial effort - b) / (a load) (scripts/effort_study.py's fit); while the mean of the
    # last su_lateral_window estimates lies outside [su_lateral_lo_mm, su_lateral_hi_mm] the stance ankle roll
    # (or hip roll) setpoint moves by su_lateral_dq_deg per setpoint towards putting it back, as a static
    # correction of the PP the phase heads for (as the landing rule), at most su_lateral_max_deg per phase
    su_lateral_reflex: bool = False
    su_lateral_joint: str = "ankle"     # 'ankle': the stance ankle roll; 'hip': the stance hip roll
    # the band: the per-setpoint estimate on level ground (3 seeds x 6 steps): 5th percentile 4.4-4.9 mm, median
    # 15.5-15.6, 95th 26.2-26.5; its 5-setpoint mean dips to -4..3 mm in nearly every such phase (docs/climb.md).
    # These values walk 3 level steps in 3 of 3 seeds; faster sets (window 5, 0.1 deg; window 10, 0.05 deg) fell
    su_lateral_lo_mm: float = 5.0
    su_lateral_hi_mm: float = 35.0
    su_lateral_dq_deg: float = 0.02     # deg per setpoint while the COP is out of the band
    su_lateral_max_deg: float = 2.0     # deg, the most the reflex turns the joint in one phase
    su_lateral_window: int = 20         # setpoints of COP estimates averaged (0.56 s)
    su_lateral_a: float = 0.804         # effort = a x load x COP + b (N m, N, m), default robot's fit
    su_lateral_b: float = 0.344
    su_lateral_min_load_n: float = 10.0  # N on the stance foot's two gauges, else no estimate
    su_lateral_swing_max_n: float = 4.0  # N on the swing foot's two gauges above which it is down (closed chain)
    # climb, roll reflex (docs/climb.md "The roll reflex", session 7): the torso inclinometer's roll (/imu,
    # Observation.tilt; a level walk keeps it within 0.31 deg of 0) beyond su_roll_deadband_deg moves the
    # frontal-plane posture of the PP ahead (hip rolls +a, ankle rolls -a on both legs: the weight shift's own
    # pattern, the COG sideways, opposite to the roll) by su_roll_gain x (roll - deadband) per setpoint, as a
    # static correction of that PP (the landing rule's path), at most su_roll_max_deg per PP and step
    su_roll_reflex: bool = True
    su_roll_gain: float = 0.01          # rad of pattern change per setpoint per rad of roll beyond the deadband
    su_roll_deadband_deg: float = 0.3   # deg: the level walk's largest roll (0.31; 99 % of it within 0.2)
    su_roll_max_deg: float = 3.0
    su_roll_in_holds: bool = True       # also while a PP is held (trained, or the touch-down reflex)
    # only against a roll that takes the COG out over the foot the weight is on (phases 1-3: the left foot's
    # outer side, 5-7: the right's), never in the phases that centre the COG between the feet (4, 8)
    su_roll_outward_only: bool = False
    # lift-off (docs/climb.md "Session 16"): in a phase that shifts the weight onto one foot before the other
    # lifts (phases 1 and 5: the next phase swings a leg), from su_roll_liftoff_from of the phase on, the gain is
    # su_roll_liftoff_gain x su_roll_gain. The lift-off leaves the COG 8 mm inside the stance foot's toe-heel
    # line, and a roll there left uncorrected rolls the robot out over it as the other foot lifts (1.0: off;
    # 2 walks level seeds 6 and 7 38 steps, as 3 and 5 do; 3 and 5 climbed fewer -3..+5 deg one-edge cells)
    su_roll_liftoff_gain: float = 2.0
    su_roll_liftoff_from: float = 0.5
    # climb, seat reflex (docs/climb.md "Session 23"): in the phases that end in double support (4, 8), from
    # su_seat_from of the phase on, each foot's three point loads are estimated from its two gauges and its
    # ankle-roll effort (medial effort = c0 + co (toe + heel) + c3 third, the wide foot's fit; the lever rule
    # passes su_seat_toe_share of the third point's load to the toe gauge, the rest to the heel gauge: the
    # robot's third_point_back). Where the foot's gauges carry su_seat_min_load_n and the mean over
    # su_seat_window setpoints shows the third point carrying su_seat_third_n and the toe or the heel less than
    # su_seat_min_n, that ankle's roll turns outward by su_seat_dq_deg per setpoint (at most su_seat_max_deg per
    # phase) as a static correction of the PP the phase heads for: the foot back on its toe-heel line
    su_seat_reflex: bool = True
    su_seat_from: float = 0.7
    su_seat_window: int = 10
    su_seat_third_n: float = 10.0
    su_seat_min_n: float = 5.0
    su_seat_dq_deg: float = 0.01
    su_seat_max_deg: float = 0.2
    su_seat_c0: float = -0.143
    su_seat_co: float = -0.0046
    su_seat_c3: float = 0.0615
    su_seat_toe_share: float = 0.25
    su_seat_min_load_n: float = 15.0

    @property
    def reads_tilt(self) -> bool:
        """Return whether this unit reads the torso inclinometer (/imu): the climb's roll reflex.

        The one rule for it: the node subscribes to /imu, the batch runner passes the tilt, the
        launcher waits for the subscription and the climb scenario has the simulator publish it.
        """
        return self.su_roll_reflex and self.mode == "climb"

    @property
    def reads_effort(self) -> bool:
        """Return whether this unit reads the joint efforts (/joint_states): the seat and lateral reflexes."""
        return (self.su_seat_reflex or self.su_lateral_reflex) and self.mode == "climb"

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {self.mode!r}")
        if not 0 <= int(self.pp) <= 7:
            raise ValueError(f"pp must be 0..7, got {self.pp}")
        if int(self.settle_setpoints) < 0 or int(self.max_training_steps) < 1:
            raise ValueError("settle_setpoints must be >= 0 and max_training_steps >= 1")
        if self.df_bal_source not in ("pp", "trace"):
            raise ValueError(f"df_bal_source must be 'pp' or 'trace', got {self.df_bal_source!r}")
        if int(self.train_every) < 1 or not 1 <= int(self.df_window) <= int(self.train_every):
            raise ValueError("train_every must be >= 1 and df_window within 1..train_every")
        for name in ("su_tolerance_xl", "static_approach_tolerance_xl"):
            v = getattr(self, name)
            if not (v > 0.0 and v == v):
                raise ValueError(f"{name} must be > 0, got {v}")
        if int(self.su_xl_window) < 1 or int(self.su_converge_window) < 1 or int(self.su_max_training_steps) < 1:
            raise ValueError("su_xl_window, su_converge_window and su_max_training_steps must be >= 1")
        if not (self.su_touchdown_min_load_n > 0.0 and self.su_touchdown_dq_deg > 0.0
                and self.su_touchdown_max_deg > 0.0 and int(self.su_touchdown_settle) >= 1):
            raise ValueError("su_touchdown_min_load_n, _dq_deg, _max_deg must be > 0 and _settle >= 1")
        if not self.su_recall_dq_deg > 0.0:
            raise ValueError(f"su_recall_dq_deg must be > 0, got {self.su_recall_dq_deg}")
        if not (self.su_landing_load_n > 0.0 and self.su_landing_dq_deg > 0.0 and self.su_landing_max_deg > 0.0
                and 0.0 <= self.su_landing_from < 1.0 and 0.0 < self.su_landing_stop_until <= 1.0):
            raise ValueError("su_landing_load_n, _dq_deg, _max_deg must be > 0, su_landing_from in [0, 1) and "
                             "su_landing_stop_until in (0, 1]")
        if not self.su_landing_restop_max_deg > 0.0:
            raise ValueError(f"su_landing_restop_max_deg must be > 0, got {self.su_landing_restop_max_deg}")
        if not (int(self.su_seat_window) >= 1 and 0.0 <= self.su_seat_from < 1.0 and self.su_seat_dq_deg > 0.0
                and self.su_seat_max_deg >= 0.0 and self.su_seat_third_n >= 0.0 and self.su_seat_min_load_n > 0.0
                and 0.0 <= self.su_seat_toe_share <= 1.0 and self.su_seat_c3 > self.su_seat_co
                and all(map(math.isfinite, (self.su_seat_c0, self.su_seat_co, self.su_seat_c3, self.su_seat_min_n)))):
            raise ValueError("su_seat_window >= 1; su_seat_from in [0, 1); su_seat_dq_deg, _min_load_n > 0; "
                             "su_seat_max_deg, _third_n >= 0; su_seat_toe_share in [0, 1]; su_seat_c3 > su_seat_co; "
                             "the fit finite")
        if self.su_lateral_joint not in LATERAL_JOINTS:
            raise ValueError(f"su_lateral_joint must be one of {LATERAL_JOINTS}, got {self.su_lateral_joint!r}")
        if not (self.su_lateral_lo_mm < self.su_lateral_hi_mm and self.su_lateral_dq_deg > 0.0
                and self.su_lateral_max_deg > 0.0 and int(self.su_lateral_window) >= 1 and self.su_lateral_a > 0.0
                and math.isfinite(self.su_lateral_b) and self.su_lateral_min_load_n > 0.0
                and self.su_lateral_swing_max_n > 0.0):
            raise ValueError("su_lateral_lo_mm must be < su_lateral_hi_mm; su_lateral_dq_deg, _max_deg, _a, "
                             "_min_load_n, _swing_max_n > 0; su_lateral_window >= 1; su_lateral_b finite")
        if not (self.su_roll_gain > 0.0 and self.su_roll_deadband_deg >= 0.0 and self.su_roll_max_deg > 0.0):
            raise ValueError("su_roll_gain and su_roll_max_deg must be > 0, su_roll_deadband_deg >= 0")
        if not (self.su_roll_liftoff_gain >= 1.0 and 0.0 <= self.su_roll_liftoff_from < 1.0):
            raise ValueError("su_roll_liftoff_gain must be >= 1 and su_roll_liftoff_from in [0, 1)")
        if self.pd_support_from not in SUPPORT_FROM:
            raise ValueError(f"pd_support_from must be one of {SUPPORT_FROM}, got {self.pd_support_from!r}")
        if self.pd_reward not in PD_REWARDS:
            raise ValueError(f"pd_reward must be one of {PD_REWARDS}, got {self.pd_reward!r}")
        if self.converge_rule not in CONVERGE_RULES:
            raise ValueError(f"converge_rule must be one of {CONVERGE_RULES}, got {self.converge_rule!r}")
        if int(self.converge_window) < 1:
            raise ValueError("converge_window must be >= 1")
        if self.su_converge_rule not in CONVERGE_RULES:
            raise ValueError(f"su_converge_rule must be one of {CONVERGE_RULES}, got {self.su_converge_rule!r}")


@dataclass(frozen=True)
class TickResult:
    decision: Optional[Decision]       # None when no training step was made
    correction_pp: int = -1            # PP the delta belongs to (-1: none)
    correction_mode: str = ""          # 'static' or 'pseudo_dynamic'
    done: bool = False                 # static round over (converged or out of steps)
    request: int = 0                   # climb: REQUEST_NONE / REQUEST_HOLD / REQUEST_RELEASE (PPCorrection)
    request_pp: int = -1               # climb: the PP the request is about
    round_over: bool = False           # climb: this step ended a round (the PP is released)
    round_converged: bool = False      # climb: ... and the sensor unit's convergence rule held; static (done):
    #                                    the round's verdict under converge_rule (not the last reading's STEP 2)
    delta: Optional[np.ndarray] = None  # rad (8,): a change that is not an AU decision's (the touch-down reflex)

    @property
    def correction_delta(self) -> Optional[np.ndarray]:
        """Return the change for correction_pp, rad (8,) (None: no change)."""
        if self.correction_pp < 0:
            return None
        return self.delta if self.delta is not None else (
            None if self.decision is None else self.decision.delta)


NOTHING = TickResult(None)       # the result of a tick without a decision (frozen: one for all)


class LearningDriver:
    """Feeds the adaptive unit once per setpoint according to the experiment."""

    def __init__(self, au: AdaptiveUnit, config: DriverConfig, df_bal: Sequence[float],
                 swing_leg: Sequence[str] = ("none", "right", "right", "none",
                                             "none", "left", "left", "none"),
                 df_bal_trace: Optional[np.ndarray] = None) -> None:
        self.au = au
        self.config = config
        self.df_bal = np.asarray(df_bal, dtype=float).reshape(8)
        if not np.all(np.isfinite(self.df_bal)):
            raise ValueError("df_bal must hold 8 finite values (record it on level ground)")
        self.swing_leg = tuple(swing_leg)
        if len(self.swing_leg) != 8:
            raise ValueError("swing_leg needs one entry per phase 1..8")
        if config.df_bal_source == "trace" and df_bal_trace is None:
            raise ValueError("df_bal_source 'trace' needs a recorded df_bal_trace")
        self.df_bal_trace = None if df_bal_trace is None else np.asarray(df_bal_trace, float)
        self._held_ticks = 0
        self._dfs: list[float] = []
        self.done = False
        self.converged = False
        self.steps = 0
        self.first_within_eps_step: Optional[int] = None  # static: where the paper's rule would have ended the round
        self.converge_rule = ConvergenceRule(config.converge_rule, config.converge_window, au.params.eps_n)
        self.sensor_unit = None         # climb: set by attach_sensor_unit (sd2_learning.config)

    def save(self, path: str) -> None:
        """Write the neurons (AdaptiveUnit.state_dict) and, in a climb, the learned gait, atomically.

        ``climb_learned``: the sensor unit's rounds in order ({pp, delta: rad x 8}),
        then what was recalled from and not used; read back by
        ``sd2_learning.config.au_from_params`` from neurons_in (a re-climb).
        """
        d = self.au.state_dict()
        if self.sensor_unit is not None and self.config.mode == "climb":
            d["climb_learned"] = self.sensor_unit.learned + self.sensor_unit.memory
        atomic_write_text(path, json.dumps(d, indent=1))

    def attach_sensor_unit(self, su) -> None:
        """Climb mode: every tick goes to the sensor unit (sd2_learning.sensor_unit).

        Static mode: the ticks before the held PP do (the approach).
        """
        self.sensor_unit = su

    def on_tick(self, gauges: Sequence[float], gs_prev, effort: Optional[Sequence[float]] = None,
                tilt: Optional[Sequence[float]] = None) -> TickResult:
        """One setpoint: foot forces at t, gait state emitted at t - period (None before the first setpoint).

        effort: the joint efforts at t (N m, JOINT_NAMES order; /joint_states effort), read only by the
        climb's seat and lateral reflexes (su_seat_reflex, su_lateral_reflex). tilt: the torso's [roll,
        pitch] to gravity at t (rad, /imu), read only by the climb's roll reflex (su_roll_reflex).
        """
        if self.config.mode == "off" or self.done or gs_prev is None:
            return NOTHING
        g = GaitPosition.of(gs_prev)
        if self.config.mode == "climb":
            if self.sensor_unit is None:
                raise ValueError("climb mode needs a sensor unit (attach_sensor_unit)")
            res = self.sensor_unit.on_tick(gauges, g, effort, tilt)
            if res.decision is not None:
                self.steps += 1
            return res
        if self.config.mode == "static":
            if self.sensor_unit is not None and not (g.holding and g.pp == self.config.pp):
                return self.sensor_unit.on_tick(gauges, g)     # the approach to the held PP
            return self._static(force_difference(gauges), g)
        df = force_difference(gauges)
        return self._pseudo_dynamic(df, g)

    def _static(self, df: float, g: GaitPosition) -> TickResult:
        pp = self.config.pp
        if not (g.holding and g.pp == pp):
            self._held_ticks = 0
            return NOTHING
        self._held_ticks += 1
        c = self.config
        if self._held_ticks <= c.settle_setpoints:
            return NOTHING
        self._dfs.append(df)
        if (self._held_ticks - c.settle_setpoints) % c.train_every:
            return NOTHING
        df_used = float(np.mean(self._dfs[-c.df_window:]))
        self._dfs.clear()
        disabled = disabled_neurons(self.swing_leg, pp, c.disable_swing_ankle)
        dec = self.au.step(df_used, float(self.df_bal[pp]), pp, disabled)
        self.steps += 1
        if dec.converged and self.first_within_eps_step is None:
            self.first_within_eps_step = self.steps
        over = self.converge_rule.update(dec.df_error, dec.converged)
        if over or self.steps >= self.config.max_training_steps:
            self.done = True
            self.converged = over
        return TickResult(dec, pp if dec.joint else -1, "static", self.done,
                          round_converged=self.converged if self.done else False)

    def _pseudo_dynamic(self, df: float, g: GaitPosition) -> TickResult:
        if g.holding:
            return NOTHING
        c = self.config
        phase, index = g.next()
        pp = phase % 8
        if c.df_bal_source == "trace":
            ref = float(self.df_bal_trace[g.phase - 1, g.setpoint_index])
        else:
            ref = float(self.df_bal[pp])
        if c.pd_reward == "round":
            return self._pd_round(df, ref, pp, index, g.setpoints_per_phase // 2)
        self._dfs.append((df, ref))
        if index >= g.setpoints_per_phase // 2:     # learning in the first half only
            return NOTHING
        if index % c.train_every:
            return NOTHING
        window = self._dfs[-c.df_window:]
        self._dfs.clear()
        df_used = float(np.mean([w[0] for w in window]))
        df_bal = float(np.mean([w[1] for w in window]))
        dec = self.au.step(df_used, df_bal, pp, self._pd_disabled(pp))
        self.steps += 1
        return TickResult(dec, pp if dec.joint else -1, "pseudo_dynamic", False)

    def _pd_disabled(self, pp: int) -> tuple[int, ...]:
        c = self.config
        if not c.pd_ankles:
            return (2, 3)
        return disabled_neurons(self.swing_leg, pp, True, c.double_support_hips_only, c.pd_support_from)

    def _pd_round(self, df: float, ref: float, pp: int, index: int, h: int) -> TickResult:
        """pd_reward 'round': the readings of setpoints 0..h-2 of the phase, one step as setpoint h-1 is next."""
        if index == 0:
            self._dfs.clear()                   # this reading is the previous phase's last setpoint
        elif index < h:
            self._dfs.append((df, ref))
        if index != h - 1 or not self._dfs:
            return NOTHING
        df_used = float(np.mean([w[0] for w in self._dfs]))
        df_bal = float(np.mean([w[1] for w in self._dfs]))
        self._dfs.clear()
        dec = self.au.step(df_used, df_bal, pp, self._pd_disabled(pp))
        self.steps += 1
        return TickResult(dec, pp if dec.joint else -1, "pseudo_dynamic", False)

    def single_support_pp(self, pp: int) -> bool:
        """PP pp (end of phase pp, PP0 = end of phase 8) has one foot in the air."""
        return single_support_pp(self.swing_leg, pp)
