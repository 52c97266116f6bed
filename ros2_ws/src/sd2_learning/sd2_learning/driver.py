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

from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

from sd2_control.cog import force_difference

from .adaptive_unit import AdaptiveUnit, Decision

MODES = ("off", "static", "pseudo_dynamic")
SWING_ANKLE_NEURON = {"left": 2, "right": 3}


@dataclass(frozen=True)
class GaitPosition:
    """The fields of a gait state the driver needs (sd2_msgs/GaitState or sd2_control.gait.GaitStateData both fit)."""

    pp: int
    phase: int
    setpoint_index: int
    setpoints_per_phase: int
    holding: bool

    @classmethod
    def of(cls, gs) -> "GaitPosition":
        return cls(int(gs.pp), int(gs.phase), int(gs.setpoint_index),
                   int(gs.setpoints_per_phase), bool(gs.holding))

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
    double_support_hips_only: bool = True  # pseudo-dynamic: only the hip pair at PPs with both feet down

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


@dataclass(frozen=True)
class TickResult:
    decision: Optional[Decision]       # None when no training step was made
    correction_pp: int = -1            # PP the delta belongs to (-1: none)
    correction_mode: str = ""          # 'static' or 'pseudo_dynamic'
    done: bool = False                 # static round over (converged or out of steps)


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

    def on_tick(self, gauges: Sequence[float], gs_prev) -> TickResult:
        """One setpoint: foot forces at t, gait state emitted at t - period (None before the first setpoint)."""
        if self.config.mode == "off" or self.done or gs_prev is None:
            return TickResult(None)
        g = GaitPosition.of(gs_prev)
        df = force_difference(gauges)
        if self.config.mode == "static":
            return self._static(df, g)
        return self._pseudo_dynamic(df, g)

    def _static(self, df: float, g: GaitPosition) -> TickResult:
        pp = self.config.pp
        if not (g.holding and g.pp == pp):
            self._held_ticks = 0
            return TickResult(None)
        self._held_ticks += 1
        c = self.config
        if self._held_ticks <= c.settle_setpoints:
            return TickResult(None)
        self._dfs.append(df)
        if (self._held_ticks - c.settle_setpoints) % c.train_every:
            return TickResult(None)
        df_used = float(np.mean(self._dfs[-c.df_window:]))
        self._dfs.clear()
        phase = pp if pp else 8
        swing = self.swing_leg[phase - 1]
        disabled = (SWING_ANKLE_NEURON[swing],) if c.disable_swing_ankle and swing in SWING_ANKLE_NEURON else ()
        dec = self.au.step(df_used, float(self.df_bal[pp]), pp, disabled)
        self.steps += 1
        if dec.converged or self.steps >= self.config.max_training_steps:
            self.done = True
            self.converged = dec.converged
        return TickResult(dec, pp if dec.joint else -1, "static", self.done)

    def _pseudo_dynamic(self, df: float, g: GaitPosition) -> TickResult:
        if g.holding:
            return TickResult(None)
        c = self.config
        phase, index = g.next()
        pp = phase % 8
        if c.df_bal_source == "trace":
            ref = float(self.df_bal_trace[g.phase - 1, g.setpoint_index])
        else:
            ref = float(self.df_bal[pp])
        self._dfs.append((df, ref))
        if index >= g.setpoints_per_phase // 2:     # learning in the first half only
            return TickResult(None)
        if index % c.train_every:
            return TickResult(None)
        window = self._dfs[-c.df_window:]
        self._dfs.clear()
        df_used = float(np.mean([w[0] for w in window]))
        df_bal = float(np.mean([w[1] for w in window]))
        swing = self.swing_leg[phase - 1]
        disabled = (SWING_ANKLE_NEURON[swing],) if swing in SWING_ANKLE_NEURON else ()
        if c.double_support_hips_only and not self.single_support_pp(pp):
            # Both feet are down at this PP: one ankle alone would fight the closed
            # chain of the two legs; the hip pair (torso) does not.
            disabled = (2, 3)
        dec = self.au.step(df_used, df_bal, pp, disabled)
        self.steps += 1
        return TickResult(dec, pp if dec.joint else -1, "pseudo_dynamic", False)

    def single_support_pp(self, pp: int) -> bool:
        """PP pp (end of phase pp, PP0 = end of phase 8) has one foot in the air.

        A leg swings in that phase and in the next.
        """
        phase = pp if pp else 8
        return self.swing_leg[phase - 1] != "none" and self.swing_leg[phase % 8] != "none"
