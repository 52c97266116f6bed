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

# Hold/release requests of the sensor unit (= sd2_msgs/PPCorrection REQUEST_*).
REQUEST_NONE, REQUEST_HOLD, REQUEST_RELEASE = 0, 1, 2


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

    def apply(self, correction_pp: int = -1, delta: Optional[np.ndarray] = None,
              mode: str = "static", request: int = REQUEST_NONE, request_pp: int = -1) -> None:
        """One correction of the adaptive unit for this tick: the joint change
        first (an all-zero delta means no change), then a hold/release request
        of the sensor unit (climb), both about the same held PP.
        """
        if correction_pp >= 0 and delta is not None and np.any(np.asarray(delta) != 0.0):
            if not self.memory.apply_correction(correction_pp, delta, mode):
                self.rejected += 1
        if request == REQUEST_HOLD:
            ok = self.memory.request_hold(request_pp)
        elif request == REQUEST_RELEASE:
            ok = self.memory.request_release(request_pp)
        elif request == REQUEST_NONE:
            ok = True
        else:
            ok = self.memory.counts.reject("unknown_request")
        if not ok:
            self.rejected += 1

    def tick(self, correction_pp: int = -1, delta: Optional[np.ndarray] = None,
             mode: str = "static", request: int = REQUEST_NONE,
             request_pp: int = -1) -> tuple[np.ndarray, GaitStateData]:
        self.apply(correction_pp, delta, mode, request, request_pp)
        q, gs = self.memory.advance()
        c = self.config
        if (c.hold_pp >= 0 and self.memory.holding is None and not gs.holding
                and gs.phase == pp_to_phase(c.hold_pp)
                and gs.setpoint_index == gs.setpoints_per_phase - 1
                and gs.step_count >= c.hold_after_steps):
            # PP hold_pp has just been emitted: keep emitting it from now on.
            self.memory.hold(c.hold_pp)
        return q, gs
