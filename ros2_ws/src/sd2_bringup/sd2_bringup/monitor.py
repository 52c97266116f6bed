"""What a run measured, from the stream every tick produces.

No ROS here.

The batch runner feeds it directly; the stack launcher feeds it from the
topics (/foot_forces, /gait_state, /ground_truth, /adaptive_unit/state), so
both write the same summary.json fields.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Optional, Sequence

import numpy as np

from sd2_control.cog import cog_x_over_l_pp, force_difference

PP_WINDOW = 5   # setpoints at the end of a phase that count as "at the PP" (5 x 28 ms = 0.14 s)
# A round's end X/L: the mean over this many setpoints (1 s at 28 ms) with the PP still held after
# the round's last training step, not that step's single reading (which a noisy reading within eps
# may have ended). The batch runner and the launcher run a static round's episode on until it is taken.
POST_ROUND_SETPOINTS = 36


def _max(xs: Sequence[float]) -> Optional[float]:
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    return float(max(xs)) if xs else None


def _mean(xs: Sequence[float]) -> Optional[float]:
    xs = [x for x in xs if x is not None and math.isfinite(x)]
    return float(np.mean(xs)) if xs else None


@dataclass
class RoundRecord:
    round: int
    pp: int
    training_steps: int = 0
    converged: bool = False
    cog_x_over_l_start: Optional[float] = None
    cog_x_over_l_end: Optional[float] = None
    df_start: Optional[float] = None
    df_end: Optional[float] = None
    df_bal: Optional[float] = None
    joint_changes_rad: list = field(default_factory=lambda: [0.0] * 8)
    joints_chosen: dict = field(default_factory=dict)   # joint neuron -> times chosen
    w_end: Optional[list] = None
    sim_time_start_s: Optional[float] = None
    sim_time_end_s: Optional[float] = None
    # mean and sigma of X/L over the POST_ROUND_SETPOINTS held after the round ended (None: not held that long)
    cog_x_over_l_after: Optional[float] = None
    cog_x_over_l_after_sd: Optional[float] = None

    def as_dict(self) -> dict[str, Any]:
        d = dict(self.__dict__)
        d["joint_changes_deg"] = [math.degrees(x) for x in self.joint_changes_rad]
        return d


class RunMonitor:
    """Accumulates per-tick data into the run summary."""

    def __init__(self, setpoints_per_phase: int = 250) -> None:
        self.n = setpoints_per_phase
        self._xl_by_pp: list[list[float]] = [[] for _ in range(8)]
        self._df_by_pp: list[list[float]] = [[] for _ in range(8)]
        self._xl_by_step: dict[int, list[list[float]]] = {}   # step -> PP -> samples
        # df summed and counted per (phase, setpoint): lists of Python floats (the same float64 sums
        # as the arrays df_trace() makes of them; a list element costs less per tick than an array's)
        self._df_trace = [[0.0] * setpoints_per_phase for _ in range(8)]
        self._df_trace_n = [[0.0] * setpoints_per_phase for _ in range(8)]
        self.ticks = 0
        self.sim_time = 0.0
        self.fell = False
        self.fall_reason = ""
        self.steps_completed = 0
        self.rounds: list[RoundRecord] = []
        self.decisions: list[tuple[int, int, float]] = []   # (joint, direction, df) per training step
        self.training_trace: list[dict] = []   # per training step: the numbers the paper's Figs. 8-12 plot
        self.min_support_margin = math.inf
        self._step_now = 0
        self.extra: dict[str, Any] = {}   # more summary keys from the batch runner (the lateral reflex's record)
        self._trained_steps: set[int] = set()     # steps in which a training step was made
        self._round_closed = False
        self._pp_tick: dict[float, tuple[int, int]] = {}   # t of a PP-window tick -> (step, pp)
        self._margin_at: dict[float, float] = {}           # t -> ground-truth support margin, m
        self._yaw_at: dict[float, float] = {}              # t -> ground-truth torso heading, rad
        self.reference_x_over_l: Optional[list] = None
        self.reference_support_margin: Optional[list] = None
        # (t, X/L or None if not holding) of recent ticks, and the round waiting for its end X/L
        self._held_xl: deque = deque(maxlen=4 * POST_ROUND_SETPOINTS)
        self._after: Optional[tuple[RoundRecord, float]] = None

    def set_reference(self, x_over_l_level, support_margin_level_m) -> None:
        """Set the level gait's X/L and support margin per PP.

        Recorded on level ground with the gait, for the climb's summary keys.
        """
        def clean(v):
            return None if v is None else [None if x is None or not math.isfinite(float(x)) else float(x)
                                           for x in v]
        self.reference_x_over_l = clean(x_over_l_level)
        self.reference_support_margin = clean(support_margin_level_m)

    def wants_ground_truth(self, gs_prev) -> bool:
        """Tell whether the support margin is kept here: for the PP windows of the walk only.

        The batch runner calls Simulator.ground_truth() there and nowhere else.
        """
        return (gs_prev is not None and not gs_prev.holding
                and int(gs_prev.setpoint_index) >= self.n - PP_WINDOW)

    def on_support_margin(self, t: float, margin: float, yaw: Optional[float] = None) -> None:
        """Take the ground-truth support margin (m) and torso heading (rad) at time t.

        It may come before or after the forces of t (the graph's /ground_truth
        is its own topic).
        """
        if math.isfinite(margin):
            self._margin_at[t] = float(margin)
        if yaw is not None and math.isfinite(yaw):
            self._yaw_at[t] = float(yaw)

    def on_tick(self, t: float, gauges: Sequence[float], gs_prev, fell: bool = False,
                fall_reason: str = "", support_margin: Optional[float] = None) -> None:
        """Take one tick: the gauges at time t.

        `gs_prev` is the gait state of the setpoint the robot was executing
        (emitted at t - period), None before the first.
        """
        self.ticks += 1
        self.sim_time = t
        if fell and not self.fell:
            self.fell, self.fall_reason = True, fall_reason
        if support_margin is not None and math.isfinite(support_margin):
            self.min_support_margin = min(self.min_support_margin, support_margin)
        if gs_prev is None:
            return
        self.steps_completed = max(self.steps_completed, int(gs_prev.step_count))
        self._step_now = int(gs_prev.step_count)
        self._held_xl.append((t, cog_x_over_l_pp(gauges, int(gs_prev.phase)) if gs_prev.holding else None))
        self._take_after()
        if gs_prev.holding:
            return
        phase, i = int(gs_prev.phase), int(gs_prev.setpoint_index)
        df = force_difference(gauges)
        self._df_trace[phase - 1][i] += df
        self._df_trace_n[phase - 1][i] += 1.0
        if i >= self.n - PP_WINDOW:
            pp = phase % 8
            xl = cog_x_over_l_pp(gauges, phase)
            self._xl_by_pp[pp].append(xl)
            step = int(gs_prev.step_count) - (1 if phase == 8 and i == self.n - 1 else 0)
            self._xl_by_step.setdefault(step, [[] for _ in range(8)])[pp].append(xl)
            self._pp_tick[t] = (step, pp)
            self._df_by_pp[pp].append(df)

    def start_round(self, rnd: int, pp: int, t: float) -> RoundRecord:
        r = RoundRecord(round=rnd, pp=pp, sim_time_start_s=t)
        self.rounds.append(r)
        self._round_closed = False
        return r

    def on_training_step(self, t: float, gauges: Sequence[float], phase: int, decision,
                         converged: Optional[bool] = None, round_over: bool = False) -> None:
        """Take one adaptive-unit decision made on the forces `gauges` at time t.

        `decision` is an sd2_learning Decision or an AdaptiveUnitState message.
        round_over: this decision ended its round (the next decision opens a
        new one: a climb trains one round per PP); converged: the round's
        verdict when it is not the decision's own STEP 2.
        """
        if not self.rounds or self._round_closed:
            self.start_round(int(decision.round), int(decision.pp), t)
        self._trained_steps.add(self._step_now)
        r = self.rounds[-1]
        if r.training_steps == 0 and r.pp >= 0:
            r.pp = int(decision.pp)     # a static round opened at the held PP: its approach trains another first
        self.decisions.append((int(decision.joint), int(decision.direction), float(decision.df)))
        xl = cog_x_over_l_pp(gauges, phase)
        if r.cog_x_over_l_start is None:
            r.cog_x_over_l_start, r.df_start = xl, float(decision.df)
        r.training_steps += 1
        r.cog_x_over_l_end, r.df_end, r.df_bal = xl, float(decision.df), float(decision.df_bal)
        r.converged = bool(decision.converged)
        r.joint_changes_rad = [float(x) for x in decision.joint_change]
        self.training_trace.append({"round": r.round, "t": t, "x_over_l": xl, "df": float(decision.df),
                                    "df_bal": float(decision.df_bal), "z": float(decision.z),
                                    "joint": j0 if (j0 := int(decision.joint)) else 0,
                                    "direction": int(decision.direction),
                                    "joint_change": r.joint_changes_rad, "w": [float(x) for x in decision.w],
                                    # the round's verdict on its last step (as the graph's message carries it)
                                    "converged": bool(decision.converged if converged is None else converged)})
        r.w_end = [float(x) for x in decision.w]
        r.sim_time_end_s = t
        j = int(decision.joint)
        if j:
            r.joints_chosen[str(j)] = r.joints_chosen.get(str(j), 0) + 1
        if converged is not None:
            r.converged = bool(converged)
        if round_over:
            self._round_closed = True
            self._after = (r, t)
            self._take_after()

    def _take_after(self) -> None:
        """Fill the closed round's end X/L from the held ticks after its last training step, once there are enough.

        By stamp, so the order in which the graph hands over forces and AU states does not matter;
        a tick that does not hold the PP (a climb releases it) before enough were seen: no value.
        """
        if self._after is None:
            return
        r, t_end = self._after
        xs = []
        for t, xl in self._held_xl:
            if t <= t_end + 1e-9:
                continue
            if xl is None:
                self._after = None
                return
            xs.append(xl)
            if len(xs) == POST_ROUND_SETPOINTS:
                ok = [x for x in xs if math.isfinite(x)]
                r.cog_x_over_l_after = float(np.mean(ok)) if ok else None
                r.cog_x_over_l_after_sd = float(np.std(ok)) if ok else None
                self._after = None
                return

    def post_round_pending(self) -> bool:
        """Tell whether a closed round still waits for held ticks to give its end X/L."""
        return self._after is not None

    # ---- results
    def cog_x_over_l_by_pp(self) -> list[Optional[float]]:
        return [_mean(x) for x in self._xl_by_pp]

    def cog_x_over_l_by_step(self) -> list[list[Optional[float]]]:
        """Mean X/L at each PP for each step walked (index = step number)."""
        return [[_mean(x) for x in self._xl_by_step[s]] for s in sorted(self._xl_by_step)]

    def support_margin_by_step(self) -> dict[int, list[Optional[float]]]:
        """Return the largest ground-truth margin (m) over the PP window, per step walked and PP.

        PP window: 5 setpoints, 0.14 s; i.e. the support of the best contact set
        loaded within that window. Not the minimum: the raw margin chatters for
        single ticks (to -8 mm on level ground at PP1) when the 0.1 mm raised
        third point loses contact (docs/gait.md, docs/climb.md).
        """
        acc: dict[int, list[list[float]]] = {}
        for t, (step, pp) in self._pp_tick.items():
            if t in self._margin_at:
                acc.setdefault(step, [[] for _ in range(8)])[pp].append(self._margin_at[t])
        return {s: [_max(x) for x in acc[s]] for s in sorted(acc)}

    def torso_yaw_by_step(self) -> list[Optional[float]]:
        """Return the torso's heading (rad) at the last PP-window tick of each step walked.

        A static gait of a robot without yaw joints cannot turn back: a heading the feet
        slipped into stays, and on a slope it tilts the ground sideways under the robot by
        about slope x sin(heading) (docs/climb.md "Session 12").
        """
        last: dict[int, float] = {}
        for t, (step, _) in self._pp_tick.items():     # in tick order (on_tick's): a step's last one stays
            if t in self._yaw_at:
                last[step] = self._yaw_at[t]
        return [last.get(s) for s in range(max(last) + 1)] if last else []

    def max_abs_torso_yaw(self) -> Optional[float]:
        """Return the largest |torso heading| (rad) at the PP-window ticks, None without ground truth."""
        ys = [abs(self._yaw_at[t]) for t in self._pp_tick if t in self._yaw_at]
        return max(ys) if ys else None

    def support_margin_ratio_by_pp(self) -> Optional[list[Optional[float]]]:
        """In the last complete step, each PP's margin over the level gait's."""
        ref = self.reference_support_margin
        last = self.support_margin_by_step().get(self.steps_completed - 1)
        if ref is None or last is None:
            return None
        return [None if m is None or r is None or r <= 0.0 else m / r for m, r in zip(last, ref)]

    def steps_without_training_at_end(self) -> int:
        """Complete steps at the end of the walk in which no training step was made."""
        if not self._trained_steps:
            return self.steps_completed
        return max(0, self.steps_completed - 1 - max(self._trained_steps))

    def df_by_pp(self) -> list[Optional[float]]:
        return [_mean(x) for x in self._df_by_pp]

    def df_trace(self) -> Optional[np.ndarray]:
        """Mean df at every (phase, setpoint) of the walk, or None if a setpoint was never seen."""
        n = np.array(self._df_trace_n)
        if np.any(n == 0):
            return None
        return np.array(self._df_trace) / n

    def summary(self) -> dict[str, Any]:
        yaw = self.max_abs_torso_yaw()
        return {
            "sim_time_s": self.sim_time,
            "ticks": self.ticks,
            "fell": self.fell,
            "fall_reason": self.fall_reason,
            "steps_completed": self.steps_completed,
            "cog_x_over_l_by_pp": self.cog_x_over_l_by_pp(),
            "cog_x_over_l_by_step": self.cog_x_over_l_by_step(),
            "df_by_pp": self.df_by_pp(),
            "min_support_margin_m": (None if math.isinf(self.min_support_margin)
                                     else self.min_support_margin),
            "rounds": [r.as_dict() for r in self.rounds],
            "reference_x_over_l_by_pp": self.reference_x_over_l,
            "support_margin_by_step_m": [v for _, v in sorted(self.support_margin_by_step().items())],
            "support_margin_ratio_by_pp": self.support_margin_ratio_by_pp(),
            "steps_without_training_at_end": self.steps_without_training_at_end(),
            "torso_yaw_deg_by_step": [None if y is None else math.degrees(y) for y in self.torso_yaw_by_step()],
            "max_abs_torso_yaw_deg": None if yaw is None else math.degrees(yaw),
            **self.extra,
        }
