"""sd2_learning: the adaptive unit (paper section 3.3) and its persistence."""

from .adaptive_unit import (
    JOINT_NEURON_TO_JOINTS,
    N_JOINT_NEURONS,
    UD_DOWN,
    UD_UP,
    AdaptiveUnit,
    AUParams,
    Decision,
)

__all__ = [
    "AUParams",
    "AdaptiveUnit",
    "Decision",
    "JOINT_NEURON_TO_JOINTS",
    "N_JOINT_NEURONS",
    "UD_DOWN",
    "UD_UP",
]
