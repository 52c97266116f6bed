"""The gait memory as the gait_memory node and the batch runner drive it.

Walk, optionally stop and hold a PP for static learning, take corrections.
No ROS here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from .cog import pp_to_phase
from .gait import GaitMemory, GaitStateData


@dataclass
class SequencerConfig:
    hold_pp: int = -1            # -1: walk; 0..7: stop at this PP and hold it (static learning)
    hold_after_steps: int = 0    # complete steps walked before the PP is held
    hold_from_start: bool = False  # hold hold_pp from the first setpoint (robot placed in that posture)

    def __post_init__(self) -> None:
        if not -1 <= int(self.hold_pp) <= 7:
            raise ValueError(f"hold_pp must be -1 (walk) or 0..7, got {self.hold_pp}")
        if int(self.hold_after_steps) < 0:
            raise ValueError("hold_after_steps must be >= 0")


def store_learned_gait(memory: GaitMemory, slope_deg: float, path: str) -> str:
    """Paper, end of section 3.3.

    Store the corrected gait with the slope it was learned on (when the
    slope is known) in `path`; say what was done.
    """
    import math
    if not path or math.isnan(slope_deg) or memory.counts.accepted == 0:
        return "nothing to store (needs learned_gaits_file, a known slope_deg and applied corrections)"
    name = memory.store_learned(slope_deg)
    memory.save(path)
    return f"stored gait '{name}' in {path}"


class GaitSequencer:
    """One `tick` per setpoint.

    Apply the adaptive unit's correction for t (if any), then emit the
    setpoint for t and its gait state.
    """

    def __init__(self, memory: GaitMemory, config: Optional[SequencerConfig] = None) -> None:
        self.memory = memory
        self.config = config or SequencerConfig()
        self.rejected = 0
        if self.config.hold_from_start and self.config.hold_pp >= 0:
            memory.hold(self.config.hold_pp)

    def tick(self, correction_pp: int = -1, delta: Optional[np.ndarray] = None,
             mode: str = "static") -> tuple[np.ndarray, GaitStateData]:
        if correction_pp >= 0 and delta is not None:
            if not self.memory.apply_correction(correction_pp, delta, mode):
                self.rejected += 1
        q, gs = self.memory.advance()
        c = self.config
        if (c.hold_pp >= 0 and self.memory.holding is None and not gs.holding
                and gs.phase == pp_to_phase(c.hold_pp)
                and gs.setpoint_index == gs.setpoints_per_phase - 1
                and gs.step_count >= c.hold_after_steps):
            # PP hold_pp has just been emitted: keep emitting it from now on.
            self.memory.hold(c.hold_pp)
        return q, gs
