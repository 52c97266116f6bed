"""The Sensor Unit (SU) of the paper's section 3.2, for climbing. No ROS here.

"At the end of each phase the Sensor Unit (SU) reads the signal from the
force sensors, and calculates the projection of the COG using (1), (2), and
(3). If the result indicates that the robot is not so stable in comparison
with the desired projection of the COG", the adaptive unit trains that PP
"until no excitatory signal is sent from the SU ... the joint trajectories for
the next phase are obtained from the memory of the learned trajectory."

One `on_tick(gauges(t), gait position of t - period)` per setpoint, called by
the adaptive_unit node (mode `climb`) and by the batch runner alike:

walking  X/L (eqs. 1-3) of the last `su_xl_window` setpoints of every phase
         is averaged; at the phase's last setpoint it is compared with the
         level gait's reference X/L at that PP. Off by more than
         `su_tolerance_xl`: ask the gait memory to hold that PP (REQUEST_HOLD
         travels in the correction of this tick, so the memory holds before it
         emits the next setpoint).
holding  the static-learning schedule (STEPS 0-11 once every `train_every`
         setpoints on the mean df of the last `df_window`, after
         `settle_setpoints`); the swing ankle is disabled, and at double-
         support PPs both ankles (hip pair only). The round ends when the
         convergence rule holds (`window`: the mean df error of the last
         `su_converge_window` training steps within eps; `paper`: one reading
         within eps, STEP 2 literally) or after `su_max_training_steps`; the
         SU then sends REQUEST_RELEASE and the walk goes on with the learned
         PP, which stays in the gait memory's working gait.

The robot is never told the slope: the SU sees only the gauges and the gait
position. Units: forces N, X/L in foot lengths.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Mapping, Optional, Sequence

import numpy as np

from sd2_control.cog import cog_x_over_l_pp, force_difference, pp_to_phase
from sd2_control.gait import ANKLE_PITCH, ROLL_JOINTS

from .adaptive_unit import AdaptiveUnit
from .driver import (NOTHING, REQUEST_HOLD, REQUEST_RELEASE, ConvergenceRule, DriverConfig, GaitPosition,
                     TickResult, disabled_neurons)

WALK, HOLD_ASKED, TRAIN, RELEASE_ASKED = "walk", "hold_asked", "train", "release_asked"
REFLEX_ASKED, REFLEX = "reflex_asked", "reflex"
GAUGES = {"left": (0, 1), "right": (2, 3)}       # (toe, heel) in [lt, lh, rt, rh]
ROLLS = list(ROLL_JOINTS)                         # hip roll, ankle roll of each leg (a list: fancy indexing)
OTHER = {"left": "right", "right": "left"}
LATERAL = {"ankle": {"left": 3, "right": 7}, "hip": {"left": 1, "right": 5}}  # the lateral reflex's joint
ROLL_PATTERN = np.array([0.0, 1.0, 0.0, -1.0, 0.0, 1.0, 0.0, -1.0])
"""The roll reflex's change per rad: hip rolls +1, ankle rolls -1 on both legs. The weight shift's own
pattern (PP0 -> PP1: hip rolls -15 deg, ankle rolls +15 deg puts the COG over the left foot): the legs
tilt together and carry the torso sideways, upright; +1 moves the COG to -y (right), the way a positive
torso roll tips it, so the reflex applies it with the roll's opposite sign."""
MEDIAL_SIGN = {"left": 1.0, "right": -1.0}
"""Sign that turns a foot's ankle-roll effort into 'a medial load is positive' (scripts/effort_study.py),
and a roll setpoint change (ankle or hip of that leg) into 'the body leans laterally over that foot'
(PP1's weight shift onto the left foot: hip roll -15 deg, ankle roll +15 deg; mirrored for the right)."""


def lateral_cop_mm(effort_roll: float, toe: float, heel: float, foot: str, a: float, b: float,
                   min_load_n: float) -> float:
    """Return a stance foot's lateral centre of pressure, mm from its toe-heel line (medial > 0), or NaN.

    From its ankle-roll effort (N m) and its gauges (N): COP = (medial effort - b) / (a load),
    the single-support fit of scripts/effort_study.py; NaN below min_load_n.
    """
    load = float(toe) + float(heel)
    if not load >= min_load_n:
        return math.nan
    return 1000.0 * (MEDIAL_SIGN[foot] * float(effort_roll) - b) / (a * load)


def landing_foot(swing_leg: Sequence[str], pp: int) -> Optional[str]:
    """Return the foot that touches down at PP pp, else None.

    Its leg swings in the phase that ends there and not in the next: PP3
    right, PP7 left.
    """
    phase = pp if pp else 8
    a, b = swing_leg[phase - 1], swing_leg[phase % 8]
    return a if a != "none" and b == "none" else None


def liftoff_phase(swing_leg: Sequence[str], phase: int) -> bool:
    """Return whether phase (1..8) shifts the weight onto one foot before the other lifts.

    No leg swings in it and one swings in the next: phases 1 and 5.
    """
    return swing_leg[phase - 1] == "none" and swing_leg[phase % 8] != "none"


def landing_rule_foot(swing_leg: Sequence[str], pp: int) -> Optional[str]:
    """Return the foot the landing-ankle rule watches in the phase towards PP pp, else None.

    The foot that lands at pp, or in the phase after a landing the foot that
    landed at the PP before (it takes the weight there).
    """
    return landing_foot(swing_leg, pp) or landing_foot(swing_leg, (pp - 1) % 8)


def landing_df(gauges: Sequence[float], foot: str) -> float:
    """Return the foot's toe gauge minus its heel gauge, N (> 0: the toe carries more)."""
    toe, heel = GAUGES[foot]
    return float(gauges[toe]) - float(gauges[heel])


def landing_profile(samples: Mapping[int, Sequence[Sequence[float]]], n: int,
                    window: int) -> tuple[np.ndarray, np.ndarray]:
    """Return the level band of the landing foot: mean and standard deviation (8, n), N.

    samples: phase (1..8) -> one row of n landing_df values per level step
    (NaN where not read). The statistics at setpoint i pool the setpoints
    i - window .. i + window of every step: a few tens of level steps give
    too few samples per setpoint alone. Rows of phases not given are NaN.
    """
    if window < 0:
        raise ValueError(f"window must be >= 0, got {window}")
    mean, spread = np.full((8, n), np.nan), np.full((8, n), np.nan)
    for phase, rows in samples.items():
        d = np.asarray(rows, dtype=float).reshape(-1, n)
        for i in range(n):
            v = d[:, max(0, i - window):i + window + 1].ravel()
            v = v[np.isfinite(v)]
            if v.size:
                mean[phase - 1, i], spread[phase - 1, i] = v.mean(), v.std()
    return mean, spread


@dataclass(frozen=True)
class PPCheck:
    """One end-of-phase comparison of the SU."""

    step: int                  # complete steps walked before this phase ended
    pp: int
    x_over_l: float            # mean X/L over the window (eqs. 1-3)
    reference: float           # level gait's X/L at this PP
    off: bool                  # |x_over_l - reference| > tolerance -> the PP is trained


class SensorUnit:
    """Decides where the adaptive unit trains during a climb."""

    def __init__(self, au: AdaptiveUnit, config: DriverConfig, reference_xl: Sequence[float],
                 df_bal: Sequence[float], swing_leg: Sequence[str],
                 pps: Optional[np.ndarray] = None, approach_until_pp: Optional[int] = None,
                 landing_band: Optional[tuple[np.ndarray, np.ndarray]] = None) -> None:
        self.au = au
        # static learning's approach (docs/climb.md "The approach"): the climb's unit with its own
        # tolerance and no landing rule, judging only the PPs of step 0 before approach_until_pp
        self.approach_until_pp = None if approach_until_pp is None else int(approach_until_pp)
        if self.approach_until_pp is not None:
            config = replace(config, su_tolerance_xl=config.static_approach_tolerance_xl, su_landing_stop=False,
                             su_landing_follow=False, su_touchdown_reflex=False, su_lateral_reflex=False)
        self.config = config
        self.reference = np.asarray(reference_xl, dtype=float).reshape(8)
        self.df_bal = np.asarray(df_bal, dtype=float).reshape(8)
        if not (np.all(np.isfinite(self.reference)) and np.all(np.isfinite(self.df_bal))):
            raise ValueError("the sensor unit needs 8 finite reference X/L and df_bal values "
                             "(recorded on level ground with the level gait)")
        self.swing_leg = tuple(swing_leg)
        # the level gait's PPs (rad, (8, 8)): the landing stop needs the roll joints' travel in a phase
        self.pps = None if pps is None else np.asarray(pps, dtype=float).reshape(8, 8)
        if config.su_landing_stop and self.pps is None:
            raise ValueError("su_landing_stop needs the level gait's PPs (pps=)")
        # the level band of the landing foot's toe - heel (landing_profile): mean, and the half width
        # su_landing_band_sigma x its deviation + su_landing_band_floor_n, per phase row and setpoint
        self._band: Optional[tuple[np.ndarray, np.ndarray]] = None
        if config.su_landing_follow and config.su_landing_band:
            if landing_band is None:
                raise ValueError("su_landing_band needs the level gait's landing band (landing_df_level and "
                                 "landing_df_spread in the gait file: scripts/record_level_reference.py), "
                                 "or su_landing_band false")
            mean, spread = (np.asarray(a, dtype=float) for a in landing_band)
            self._band = (mean, config.su_landing_band_sigma * spread + config.su_landing_band_floor_n)
        self._roll_corr = np.zeros((8, 8))   # roll changes the landing stop put into each PP (nobody else
        #                                      changes rolls; the prior drops them at untrained PPs)
        self._released: set[int] = set()     # PPs held and released: the gait memory keeps their changes
        self._stop_corr = np.zeros((8, 8))   # the landing stop's own part of _roll_corr (su_landing_restop)
        self._hovered: dict[int, bool] = {}  # landing PP -> its foot carried nothing at the last landing's end
        self._stop: Optional[np.ndarray] = None  # roll setpoint the landing foot stopped at, this phase
        self.stops: list[dict] = []          # landings the stop acted on (step, pp, foot, index)
        self.state = WALK
        self.pp = -1                      # PP held / being trained
        self._xl: list[float] = []
        self._held = 0
        self._dfs: list[float] = []
        self._rule = ConvergenceRule(config.su_converge_rule, config.su_converge_window, au.params.eps_n)
        self.round_steps = 0
        self.checks: list[PPCheck] = []
        self.rounds: list[dict] = []      # {round, pp, training_steps, converged}
        self.rejected_requests = 0        # a hold or release the gait memory did not act on
        self.reflexes: list[dict] = []    # touch-downs the reflex worked on
        self._gauges: list[np.ndarray] = []
        self._foot = ""
        self._turn = 0.0
        self._loaded = 0
        self._land_turn = 0.0
        self._reflex_n = 0
        self.landings: list[dict] = []    # landing phases the landing-ankle rule turned the ankle in
        # The climb's learned gait: per round, the PP and the joint change (rad, 8) its training made
        # (recalled part included); `memory` is a previous climb's list, recalled at the same PP's
        # holds in the same order (su_recall).
        self.learned: list[dict] = []
        self.memory: list[dict] = []
        self._round_delta = np.zeros(8)
        self._recalled = False
        self._recall_left = np.zeros(8)
        # the lateral reflex (su_lateral_reflex): the estimates, the reflex's change of the PP this phase
        # heads for (rad, its joint of LATERAL; a carried offset included) and the offset the phase started from
        self._lat_cops: list[float] = []
        self._lat_c = 0.0
        self._lat_start = 0.0
        self._lat_phase = (-1, -1)          # (step, phase) the two above belong to
        self.lateral: list[dict] = []       # phases the reflex turned in (step, phase, foot, turn_deg, first_cop_mm)
        self.lateral_cops: list[tuple] = []  # every single-support estimate: (step, phase, index, foot, mm)
        # the roll reflex (su_roll_reflex): its change of each PP per step (rad of ROLL_PATTERN), and counts
        self._roll_acc: dict[tuple[int, int], float] = {}
        self.roll_setpoints = 0             # setpoints at which the reflex moved a PP
        self.roll_capped = 0                # ... and how many of them it wanted more than su_roll_max_deg
        # the seat reflex (su_seat_reflex): per foot, the last window's (toe, heel, medial effort), its turn this
        # phase (rad of ankle roll in the PP ahead), and the phases it turned in
        self._seat_buf: dict[str, list] = {"left": [], "right": []}
        self._seat_acc: dict[str, float] = {"left": 0.0, "right": 0.0}
        self._seat_phase = (-1, -1)
        self._seat_log: dict[tuple, dict] = {}   # (step, phase, foot) -> what the reflex did there

    # ------------------------------------------------------------------ tick
    def on_tick(self, gauges: Sequence[float], g: GaitPosition,
                effort: Optional[Sequence[float]] = None, tilt: Optional[Sequence[float]] = None) -> TickResult:
        res = self._on_tick(gauges, g, effort)
        if self.config.su_roll_reflex and tilt is not None and self.approach_until_pp is None:
            res = self._roll(float(tilt[0]), g, res)
        return res

    def _on_tick(self, gauges: Sequence[float], g: GaitPosition,
                 effort: Optional[Sequence[float]] = None) -> TickResult:
        if self.state == WALK:
            res = self._walk(gauges, g)
            if self.config.su_lateral_reflex and self.state == WALK:
                res = self._lateral(gauges, effort, g, res)
            if self.config.su_seat_reflex and self.state == WALK and effort is not None:
                res = self._seat(gauges, effort, g, res)
            return res
        if self.state == HOLD_ASKED:
            if g.holding and g.pp == self.pp:
                self._start_round()
                return self._train(gauges, g)
            self.rejected_requests += 1      # the memory walked on: check again next time
            self.state = WALK
            return self._walk(gauges, g)
        if self.state == REFLEX_ASKED:
            if g.holding and g.pp == self.pp:
                self.state = REFLEX
                return self._reflex(gauges)
            self.rejected_requests += 1
            self.state = WALK
            return self._walk(gauges, g)
        if self.state == REFLEX:
            if not (g.holding and g.pp == self.pp):
                self.rejected_requests += 1
                self.state = WALK
                return self._walk(gauges, g)
            return self._reflex(gauges)
        if self.state == TRAIN:
            if not (g.holding and g.pp == self.pp):
                self.rejected_requests += 1  # released by someone else: the round is lost
                self.state = WALK
                return self._walk(gauges, g)
            return self._train(gauges, g)
        # RELEASE_ASKED
        if g.holding:
            return NOTHING
        self.state = WALK
        return self._walk(gauges, g)

    def _walk(self, gauges: Sequence[float], g: GaitPosition) -> TickResult:
        if g.holding:
            return NOTHING
        c = self.config
        n = g.setpoints_per_phase
        if self.approach_until_pp is not None and (g.step_count > 0 or g.phase >= self.approach_until_pp):
            return NOTHING                  # past the approach (phase k ends at PP k): the held PP is the driver's
        stop = self._landing_stop(gauges, g) if c.su_landing_stop else None
        if g.setpoint_index < n - c.su_xl_window:
            self._xl.clear()
            self._gauges.clear()
            return self._landing(gauges, g, stop)
        xl = cog_x_over_l_pp(gauges, g.phase)
        if math.isfinite(xl):
            self._xl.append(xl)
        self._gauges.append(np.asarray(gauges, dtype=float))
        if g.setpoint_index != n - 1:
            return NOTHING if stop is None else TickResult(None, g.phase % 8, "static", delta=stop)
        pp = g.phase % 8
        samples, self._xl = self._xl, []
        window, self._gauges = np.mean(self._gauges, axis=0), []
        foot = landing_foot(self.swing_leg, pp)
        if c.su_touchdown_reflex and foot is not None:
            toe, heel = window[list(GAUGES[foot])]
            if min(toe, heel) < c.su_touchdown_min_load_n <= max(toe, heel):
                # the landing foot stands on one end only (on level ground at PP3 it carries ~0 at both: no reflex)
                self.state, self.pp, self._foot = REFLEX_ASKED, pp, foot
                self._turn, self._loaded, self._xl, self._reflex_n = 0.0, 0, [], 0
                self.reflexes.append({"step": g.step_count, "pp": pp, "foot": foot, "toe_n": float(toe),
                                      "heel_n": float(heel), "turn_deg": 0.0, "loaded": False})
                return TickResult(None, request=REQUEST_HOLD, request_pp=pp)
        if not samples:
            return NOTHING                  # airborne over the whole window: nothing to judge
        mean = float(np.mean(samples))
        off = abs(mean - self.reference[pp]) > c.su_tolerance_xl
        self.checks.append(PPCheck(g.step_count, pp, mean,
                                   float(self.reference[pp]), off))
        if not off:
            return NOTHING
        self.state, self.pp = HOLD_ASKED, pp
        return TickResult(None, request=REQUEST_HOLD, request_pp=pp)

    def _lateral(self, gauges: Sequence[float], effort: Optional[Sequence[float]], g: GaitPosition,
                 res: TickResult) -> TickResult:
        """Lateral reflex (su_lateral_reflex) in single support: res with its roll change added.

        In a phase in which one leg swings, while that foot's gauges read
        less than su_lateral_swing_max_n (it has not touched down: with both
        feet down the legs close a chain and the effort is no COP sensor), the
        stance foot's lateral COP is estimated every setpoint
        (`lateral_cop_mm`). While the mean of the last su_lateral_window
        estimates is below su_lateral_lo_mm (towards the toe-heel line, over
        which the robot rolls out) the stance joint (su_lateral_joint: ankle
        or hip roll) moves the next setpoint by su_lateral_dq_deg so that the
        body leans medially, above su_lateral_hi_mm laterally, at most
        su_lateral_max_deg from where the phase started. As the landing stop,
        the change goes into the PP the phase heads for, sized so that the
        next setpoint (interpolated by the gait memory from the phase start
        s to that PP) moves by dq; the change a phase ends with is carried
        into the next phase with the same stance foot (phase 2 -> 3, 6 -> 7),
        and the gait memory's prior drops it at the next step (an untrained
        PP starts from the level rolls).
        """
        if g.holding or res.decision is not None or res.correction_pp not in (-1, g.phase % 8):
            return res
        c = self.config
        n, i = g.setpoints_per_phase, g.setpoint_index
        pp = g.phase % 8
        swing = self.swing_leg[g.phase - 1]
        if (g.step_count, g.phase) != self._lat_phase:
            prev_step, prev_phase = self._lat_phase
            carried = (prev_phase > 0 and swing != "none" and self.swing_leg[prev_phase - 1] == swing
                       and prev_phase % 8 + 1 == g.phase and prev_step == g.step_count)
            self._lat_start = self._lat_c if carried else 0.0
            self._lat_c = 0.0
            self._lat_phase = (g.step_count, g.phase)
            self._lat_cops.clear()
            if swing != "none" and pp not in self._released and c.su_landing_stop and landing_foot(
                    self.swing_leg, pp) is None:
                self._roll_corr[pp] = 0.0   # the prior restarted this untrained PP from the level rolls
            if self._lat_start != 0.0 and i < n - 2:
                stance = OTHER[swing]
                return self._lateral_delta(res, pp, stance, self._lat_start)   # keep the carried offset
        if swing == "none" or effort is None or i >= n - 2 or self._stop is not None:
            return res                      # (after a landing stop the stop holds the four rolls)
        stance = OTHER[swing]
        sw_toe, sw_heel = (float(gauges[j]) for j in GAUGES[swing])
        if sw_toe + sw_heel >= c.su_lateral_swing_max_n:
            self._lat_cops.clear()
            return self._lateral_step(res, g, stance, math.nan)
        toe, heel = (float(gauges[j]) for j in GAUGES[stance])
        cop = lateral_cop_mm(effort[LATERAL["ankle"][stance]], toe, heel, stance, c.su_lateral_a, c.su_lateral_b,
                             c.su_lateral_min_load_n)
        if not math.isfinite(cop):
            self._lat_cops.clear()
            return self._lateral_step(res, g, stance, math.nan)
        self.lateral_cops.append((g.step_count, g.phase, i, stance, cop))
        self._lat_cops = (self._lat_cops + [cop])[-int(c.su_lateral_window):]
        mean = float(np.mean(self._lat_cops)) if len(self._lat_cops) == int(c.su_lateral_window) else math.nan
        return self._lateral_step(res, g, stance, mean)

    def _lateral_step(self, res: TickResult, g: GaitPosition, stance: str, mean: float) -> TickResult:
        """Move the next setpoint's offset by dq if mean (mm) is out of the band, else hold it; res plus the change.

        The offset of setpoint k (w = (k+1)/n) is (1 - w) start + w C, C the
        reflex's change of the PP: to keep (or move) it, C changes every
        setpoint, as in the landing stop (without that an early change would
        grow to C by the PP).
        """
        c = self.config
        n, i = g.setpoints_per_phase, g.setpoint_index
        w, w1 = (i + 1) / n, (i + 2) / n
        now = (1.0 - w) * self._lat_start + w * self._lat_c
        want = now
        if math.isfinite(mean) and not c.su_lateral_lo_mm <= mean <= c.su_lateral_hi_mm:
            dq = math.radians(c.su_lateral_dq_deg)
            medial = 1.0 if mean < c.su_lateral_lo_mm else -1.0   # the COG must go medial (COP lateral) or back
            cap = math.radians(c.su_lateral_max_deg)
            want = float(np.clip(now - MEDIAL_SIGN[stance] * medial * dq,  # a lean over the foot: +MEDIAL_SIGN
                                 self._lat_start - cap, self._lat_start + cap))
            if want != now:
                last = self.lateral[-1] if self.lateral else None
                if last is None or last["step"] != g.step_count or last["phase"] != g.phase:
                    self.lateral.append({"step": g.step_count, "phase": g.phase, "foot": stance,
                                         "first_cop_mm": mean, "turn_deg": 0.0, "setpoints": 0})
                self.lateral[-1]["turn_deg"] = math.degrees(want - self._lat_start)
                self.lateral[-1]["setpoints"] += 1
        d = (want - (1.0 - w1) * self._lat_start) / w1 - self._lat_c
        if abs(d) < 1e-12:
            return res
        return self._lateral_delta(res, g.phase % 8, stance, d)

    def _lateral_delta(self, res: TickResult, pp: int, stance: str, d: float) -> TickResult:
        """Add d (rad) on the stance leg's lateral-reflex joint to res's change of PP pp."""
        self._lat_c += d
        delta = np.zeros(8) if res.correction_pp < 0 or res.delta is None else np.array(res.delta, dtype=float)
        j = LATERAL[self.config.su_lateral_joint][stance]
        delta[j] += d
        self._roll_corr[pp, j] += d          # the landing stop's account of the rolls in each PP
        return replace(res, correction_pp=pp, correction_mode="static", delta=delta)

    def _roll(self, roll: float, g: GaitPosition, res: TickResult) -> TickResult:
        """Roll reflex (su_roll_reflex): res with the frontal-plane change of the PP ahead added.

        The PP ahead is the one the next setpoint heads for: while walking
        the phase's PP (not at the phase's last setpoint: the next one
        starts the next phase, from this PP as it is), while holding the
        held PP. Its change is -gain (roll - deadband) ROLL_PATTERN per
        setpoint (gain x su_roll_liftoff_gain late in a lift-off phase),
        summed per PP and step within +-su_roll_max_deg. As the
        landing rule's turns it goes into the PP as a static correction (the
        gait memory makes that PP the source of its prior) and into the
        landing stop's account of the rolls.
        """
        c = self.config
        if g.holding and not c.su_roll_in_holds:
            return res
        if not g.holding and g.setpoint_index >= g.setpoints_per_phase - 1:
            return res
        pp = g.pp if g.holding else g.phase % 8
        if res.correction_pp >= 0 and res.correction_pp != pp:
            return res
        db = math.radians(c.su_roll_deadband_deg)
        if not abs(roll) > db:
            return res
        if c.su_roll_outward_only:
            foot = self._weight_foot(pp)
            # a positive roll takes the COG to -y: out over the right foot, in over the left
            if foot is None or (roll > 0.0) != (foot == "right"):
                return res
        key = (g.step_count, pp)
        a = self._roll_acc.get(key, 0.0)
        cap = math.radians(c.su_roll_max_deg)
        gain = c.su_roll_gain
        if (not g.holding and liftoff_phase(self.swing_leg, g.phase)
                and g.setpoint_index >= c.su_roll_liftoff_from * g.setpoints_per_phase):
            gain *= c.su_roll_liftoff_gain
        want = -gain * (roll - math.copysign(db, roll))
        da = max(-cap - a, min(cap - a, want))
        if da != want:
            self.roll_capped += 1
        if da == 0.0:
            return res
        self._roll_acc[key] = a + da
        self.roll_setpoints += 1
        own = res.correction_delta
        delta = da * ROLL_PATTERN if own is None else np.asarray(own, dtype=float) + da * ROLL_PATTERN
        self._roll_corr[pp] += da * ROLL_PATTERN
        return replace(res, correction_pp=pp, correction_mode=res.correction_mode or "static", delta=delta)

    @property
    def seats(self) -> list[dict]:
        """Return the phases the seat reflex turned an ankle in, in order: step, phase, foot, first estimate, turn."""
        return list(self._seat_log.values())

    def point_loads(self, toe: float, heel: float, effort_roll: float, foot: str) -> tuple[float, float, float]:
        """Return a foot's (toe, heel, third point) loads, N, from its gauges and its ankle-roll effort (N m)."""
        c = self.config
        w = toe + heel
        third = (MEDIAL_SIGN[foot] * effort_roll - c.su_seat_c0 - c.su_seat_co * w) / (c.su_seat_c3 - c.su_seat_co)
        s = c.su_seat_toe_share
        return toe - s * third, heel - (1.0 - s) * third, third

    def _seat(self, gauges: Sequence[float], effort: Sequence[float], g: GaitPosition,
              res: TickResult) -> TickResult:
        """Seat reflex (su_seat_reflex) at the end of a phase into double support: res plus the ankle-roll change."""
        c = self.config
        n, i = g.setpoints_per_phase, g.setpoint_index
        pp = g.phase % 8
        if g.holding or self._weight_foot(pp) is not None:     # only into PP0/PP4, the COG between the feet
            return res
        if res.correction_pp not in (-1, pp):
            return res
        if (g.step_count, g.phase) != self._seat_phase:
            self._seat_phase = (g.step_count, g.phase)
            self._seat_buf = {"left": [], "right": []}
            self._seat_acc = {"left": 0.0, "right": 0.0}
        if i < c.su_seat_from * n or i >= n - 2:
            return res
        delta = None
        for foot, (jt, jh) in GAUGES.items():
            j = LATERAL["ankle"][foot]
            buf = self._seat_buf[foot]
            buf.append((float(gauges[jt]), float(gauges[jh]), float(effort[j])))
            del buf[:-int(c.su_seat_window)]
            if len(buf) < int(c.su_seat_window):
                continue
            toe, heel, e = np.mean(buf, axis=0)
            if toe + heel < c.su_seat_min_load_n:
                continue
            et, eh, e3 = self.point_loads(toe, heel, e, foot)
            if not (e3 >= c.su_seat_third_n and min(et, eh) < c.su_seat_min_n):
                continue
            dq = math.radians(c.su_seat_dq_deg)
            if self._seat_acc[foot] + dq > math.radians(c.su_seat_max_deg):
                continue
            w1 = (i + 2) / n
            d = -MEDIAL_SIGN[foot] * dq / w1          # outward: against the medial effort
            self._seat_acc[foot] += dq
            if delta is None:
                delta = (np.zeros(8) if res.correction_pp < 0 or res.delta is None
                         else np.array(res.delta, dtype=float))
            delta[j] += d
            self._roll_corr[pp, j] += d
            key = (g.step_count, g.phase, foot)
            if key not in self._seat_log:       # the first setpoint of this phase the foot turned at
                self._seat_log[key] = {"step": g.step_count, "phase": g.phase, "foot": foot, "index": i,
                                       "toe_n": float(et), "heel_n": float(eh), "third_n": float(e3),
                                       "turn_deg": 0.0, "setpoints": 0}
            self._seat_log[key]["turn_deg"] = math.degrees(self._seat_acc[foot])
            self._seat_log[key]["setpoints"] += 1
        if delta is None:
            return res
        return replace(res, correction_pp=pp, correction_mode="static", delta=delta)

    def _weight_foot(self, pp: int) -> Optional[str]:
        """Return the foot the weight is on in the phase heading for pp (None: the COG is centred, PP0/PP4)."""
        for k in (pp, (pp - 1) % 8):
            if self.swing_leg[k] != "none":
                return OTHER[self.swing_leg[k]]
        return None

    def roll_summary(self) -> dict:
        """Return what the roll reflex did: setpoints it moved a PP at, capped ones, the largest change per PP."""
        most = {}
        for (step, pp), a in self._roll_acc.items():
            if abs(a) > abs(most.get(pp, 0.0)):
                most[pp] = a
        return {"setpoints": self.roll_setpoints, "capped": self.roll_capped,
                "max_deg_by_pp": {str(pp): round(math.degrees(a), 4) for pp, a in sorted(most.items())}}

    def lateral_summary(self) -> dict:
        """Return what the lateral reflex did: phases it turned in, setpoints, largest turn; the estimates' range."""
        cops = np.array([x[-1] for x in self.lateral_cops]) if self.lateral_cops else np.zeros(0)
        phases = np.array([x[1] for x in self.lateral_cops], dtype=int)
        by_phase = {str(p): np.percentile(cops[phases == p], [1, 5, 50, 95, 99]).tolist()
                    for p in sorted(set(phases.tolist()))}
        return {"cop_mm_percentiles_by_phase": by_phase, "phases": len(self.lateral),
                "setpoints": int(sum(x["setpoints"] for x in self.lateral)),
                "max_turn_deg": float(max((abs(x["turn_deg"]) for x in self.lateral), default=0.0)),
                "estimates": int(cops.size),
                "cop_mm_percentiles_1_5_50_95_99": (np.percentile(cops, [1, 5, 50, 95, 99]).tolist()
                                                    if cops.size else []),
                "turns": self.lateral}

    def _landing_stop(self, gauges: Sequence[float], g: GaitPosition) -> Optional[np.ndarray]:
        """Landing stop: the roll-joint change (8,) for the next setpoint, or None.

        In a landing phase (3, 7) the swing foot comes down by its hip roll
        (and the ankle roll that keeps the sole level). On a surface higher than
        the level one it was designed for, the foot touches before the PP and
        the leg goes on pressing it down: the press rolls the robot over the
        stance foot's toe-heel line (+15 deg, docs/climb.md). From
        su_landing_from of the phase on, the first setpoint at which the
        landing foot's toe or heel carries su_landing_load_n, before
        su_landing_stop_until of the phase, freezes the four roll joints at
        that setpoint: each later setpoint of the phase, which
        the gait memory interpolates from the phase's start s to the PP T
        (s + (k+1)/n (T - s)), gets the T that puts it on the frozen value c,
        T = s + n/(k+1) (c - s), so the PP itself ends at c. A level landing
        touches in the last setpoints (seed 8: setpoints 239 and 245 of 250)
        and is left alone: stopping it there changed that seed's level walk
        (+20 deg, seed 8 fell on level ground in step 1, without the stop
        in step 2).

        A trained landing PP keeps its stop (the gait memory keeps its
        changes), and the foot can then end later landings in the air.
        With su_landing_restop, a landing phase after one whose foot ended
        with toe and heel below su_landing_load_n starts by taking back up
        to su_landing_restop_max_deg per joint of the stops' roll change.
        """
        pp = g.phase % 8
        n, i = g.setpoints_per_phase, g.setpoint_index
        foot = landing_foot(self.swing_leg, pp)
        undo = None
        if i == 0:
            self._stop = None
            if foot is not None and pp not in self._released:
                self._roll_corr[pp] = 0.0     # the prior restarted this untrained PP from the level rolls
                self._stop_corr[pp] = 0.0
            elif (foot is not None and self.config.su_landing_restop and self._hovered.get(pp)
                    and np.any(self._stop_corr[pp] != 0.0)):
                # a kept PP whose foot ended the last landing in the air: take back the earlier stops'
                # roll change, so that the foot comes down again until it touches
                cap = math.radians(self.config.su_landing_restop_max_deg)
                undo = -np.clip(self._stop_corr[pp], -cap, cap)
                self._roll_corr[pp] += undo
                self._stop_corr[pp] += undo
        if foot is None:
            return None
        if i >= n - 1:
            self._hovered[pp] = not self._touched(gauges, foot)
            return None
        s = self.pps[(pp - 1) % 8, ROLLS] + self._roll_corr[(pp - 1) % 8, ROLLS]
        t = self.pps[pp, ROLLS] + self._roll_corr[pp, ROLLS]
        if self._stop is None:
            if (i < self.config.su_landing_from * n or i >= self.config.su_landing_stop_until * n
                    or not self._touched(gauges, foot)):
                return undo
            self._stop = s + (i + 1) / n * (t - s)   # setpoint i, the one emitted when the foot touched
            self.stops.append({"step": g.step_count, "pp": pp, "foot": foot, "index": i,
                               "left_deg": float(np.degrees(np.max(np.abs(t - self._stop))))})
        k = i + 1                                    # the setpoint emitted next
        need = s + n / (k + 1) * (self._stop - s)
        delta = np.zeros(8)
        delta[ROLLS] = need - t
        self._roll_corr[pp, ROLLS] += delta[ROLLS]
        self._stop_corr[pp, ROLLS] += delta[ROLLS]
        if undo is not None:
            delta += undo
        return delta if np.any(delta != 0.0) else None

    def _touched(self, gauges: Sequence[float], foot: str) -> bool:
        """Return whether the landing foot's toe or heel carries su_landing_load_n: what the stop acts on."""
        return max(float(gauges[j]) for j in GAUGES[foot]) >= self.config.su_landing_load_n

    def _landing(self, gauges: Sequence[float], g: GaitPosition,
                 stop: Optional[np.ndarray] = None) -> TickResult:
        """Landing-ankle rule while the landing foot comes down (phases 3 and 7).

        From su_landing_from of the phase on, when one end of the landing foot
        carries su_landing_load_n and the other does not (the toe has struck a
        surface that rises ahead, or the heel one that falls away), turn the
        landing ankle's pitch by su_landing_dq_deg per setpoint towards the end
        that has not touched, at most su_landing_max_deg per landing. The turn
        goes into the landing PP (the rest of the phase heads for it) and the
        gait memory carries it to the next PPs while the foot stays down.
        Without it the landing leg goes on pushing its toe into a rising
        surface and rolls the robot over the stance foot's outer edge (measured
        at the level-to-slope edge, docs/climb.md).
        """
        c = self.config
        pp = g.phase % 8
        out = NOTHING if stop is None else TickResult(None, pp, "static", delta=stop)
        foot = (landing_rule_foot if c.su_landing_weight_phase else landing_foot)(self.swing_leg, pp)
        n = g.setpoints_per_phase
        if g.setpoint_index == 0:
            self._land_turn = 0.0
        start = c.su_landing_from * n if landing_foot(self.swing_leg, pp) else 0
        if (not c.su_landing_follow or foot is None or g.setpoint_index < start
                or g.setpoint_index >= n - 2):
            return out
        toe, heel = (float(gauges[i]) for i in GAUGES[foot])
        f = c.su_landing_load_n
        if (toe >= f) == (heel >= f):
            return out                         # both ends down, or neither: nothing to follow
        step = -1.0 if toe >= f else 1.0       # toe down only: toe up; heel down only: toe down
        dq = math.radians(c.su_landing_dq_deg)
        if c.su_landing_takeback and step * self._land_turn < 0.0:
            # the rule's own turn overshot: the end that touched first is up again; undo, never past zero
            dq = min(dq, abs(self._land_turn))
        else:
            if self._band is not None:
                # a level landing rocks the three-point foot from toe to heel too: follow only what the
                # level walk does not do at this setpoint (NaN: no level record there, follow as before)
                mean, half = (a[g.phase - 1, g.setpoint_index] for a in self._band)
                dev = toe - heel - mean
                if dev <= half if toe >= f else dev >= -half:
                    return out
            if abs(self._land_turn) + dq > math.radians(c.su_landing_max_deg):
                return out
        step *= dq
        self._land_turn += step
        if not self.landings or self.landings[-1]["step"] != g.step_count or self.landings[-1]["pp"] != pp:
            self.landings.append({"step": g.step_count, "pp": pp, "foot": foot, "turn_deg": 0.0})
        self.landings[-1]["turn_deg"] = math.degrees(self._land_turn)
        delta = np.zeros(8) if stop is None else stop.copy()
        delta[ANKLE_PITCH[foot]] += step
        return TickResult(None, pp, "static", delta=delta)

    def _reflex(self, gauges: Sequence[float]) -> TickResult:
        """Run the touch-down reflex at a held landing PP.

        Turn the landing ankle's pitch by su_touchdown_dq_deg per setpoint
        towards the unloaded end (a positive ankle pitch turns the toe down)
        until toe and heel both carry su_touchdown_min_load_n for
        su_touchdown_settle setpoints, or su_touchdown_max_deg is reached;
        then walk on. The turn stays in the landing PP, and the gait
        memory's prior carries it while the foot stays down.
        """
        c = self.config
        toe, heel = (float(gauges[i]) for i in GAUGES[self._foot])
        loaded = min(toe, heel) >= c.su_touchdown_min_load_n
        self._loaded = self._loaded + 1 if loaded else 0
        xl = cog_x_over_l_pp(gauges, pp_to_phase(self.pp))
        if math.isfinite(xl):
            self._xl = (self._xl + [xl])[-int(c.su_xl_window):]
        dq = math.radians(c.su_touchdown_dq_deg)
        self._reflex_n += 1
        # ends when settled, at the largest turn, or after as many setpoints as
        # that turn takes (toe and heel taking turns at being unloaded make the
        # turn go back and forth: measured on -5 deg, a hold that never ended)
        if (self._loaded >= c.su_touchdown_settle or abs(self._turn) + dq > math.radians(c.su_touchdown_max_deg)
                or self._reflex_n * c.su_touchdown_dq_deg > c.su_touchdown_max_deg):
            self.reflexes[-1].update(turn_deg=math.degrees(self._turn), loaded=loaded)
            # The end-of-phase check the reflex came before, on the settled foot:
            # a landing PP off its level X/L is trained on the spot (still held).
            if self._xl:
                mean = float(np.mean(self._xl))
                off = abs(mean - self.reference[self.pp]) > c.su_tolerance_xl
                self.checks.append(PPCheck(self.reflexes[-1]["step"], self.pp, mean,
                                           float(self.reference[self.pp]), off))
                self._xl = []
                if off:
                    self._start_round()
                    return NOTHING
            self.state = RELEASE_ASKED
            self._released.add(self.pp)
            return TickResult(None, request=REQUEST_RELEASE, request_pp=self.pp)
        if loaded:
            return NOTHING
        step = -dq if heel < toe else dq       # heel off: toe up (heel down); toe off: toe down
        self._turn += step
        delta = np.zeros(8)
        delta[ANKLE_PITCH[self._foot]] = step
        return TickResult(None, self.pp, "static", delta=delta)

    def _start_round(self) -> None:
        """Enter TRAIN at the held PP; with a remembered change for it, recall that first.

        The recalled change goes into the held PP at su_recall_dq_deg per
        setpoint and joint (all at once it jerks the torso: measured, +3 deg
        seed 0 fell), then the round settles and trains as any other, so a
        recall that fits converges within the window rule's su_converge_window
        steps, and one that does not is trained on from there.
        """
        self.state, self._held = TRAIN, 0
        self._dfs.clear()
        self._rule.reset()
        self.round_steps = 0
        self._round_delta = np.zeros(8)
        self._recalled = False
        self._recall_left = np.zeros(8)
        if not self.config.su_recall:
            return
        for i, m in enumerate(self.memory):
            if m["pp"] == self.pp:
                self._recall_left = np.asarray(self.memory.pop(i)["delta"], dtype=float)
                self._round_delta = self._recall_left.copy()
                self._recalled = True
                return

    def load_memory(self, learned) -> None:
        """Take a previous climb's learned list ({pp, delta} per round) to recall from."""
        mem = []
        for m in learned:
            pp, delta = int(m["pp"]), np.asarray(m["delta"], dtype=float)
            if not 0 <= pp <= 7 or delta.shape != (8,) or not np.all(np.isfinite(delta)):
                raise ValueError(f"climb_learned entry needs pp 0..7 and 8 finite joint changes, got {m!r}")
            mem.append({"pp": pp, "delta": delta.tolist()})
        self.memory = mem

    def _converged(self, dec) -> bool:
        return self._rule.update(dec.df_error, dec.converged)

    def _train(self, gauges: Sequence[float], g: GaitPosition) -> TickResult:
        c = self.config
        if self._recall_left.any():
            lim = math.radians(c.su_recall_dq_deg)
            step = np.clip(self._recall_left, -lim, lim)
            self._recall_left = self._recall_left - step   # exactly 0 once a joint's rest fits in one step
            return TickResult(None, self.pp, "static", delta=step)
        self._held += 1
        if self._held <= c.settle_setpoints:
            return NOTHING
        self._dfs.append(force_difference(gauges))
        if (self._held - c.settle_setpoints) % c.train_every:
            return NOTHING
        df_used = float(np.mean(self._dfs[-c.df_window:]))
        self._dfs.clear()
        pp = self.pp
        off = disabled_neurons(self.swing_leg, pp, c.disable_swing_ankle, c.double_support_hips_only)
        dec = self.au.step(df_used, float(self.df_bal[pp]), pp, off)
        self.round_steps += 1
        if dec.joint:
            self._round_delta = self._round_delta + np.asarray(dec.delta, dtype=float)
        converged = self._converged(dec)
        cpp = pp if dec.joint else -1
        if not (converged or self.round_steps >= c.su_max_training_steps):
            return TickResult(dec, cpp, "static")
        self.rounds.append({"round": dec.round, "pp": pp, "training_steps": self.round_steps,
                            "converged": converged, "recalled": self._recalled})
        self.learned.append({"pp": pp, "delta": self._round_delta.tolist()})
        self.au.new_round()
        self.state = RELEASE_ASKED
        self._released.add(pp)
        return TickResult(dec, cpp, "static", request=REQUEST_RELEASE, request_pp=pp,
                          round_over=True, round_converged=converged)
