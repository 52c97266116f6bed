"""sd2_control cores (no ROS): PI joint control, COG projection, gait, gait library and walker."""
from .cog import (
    CogEstimate,
    cog_projection,
    cog_x_over_l,
    equation_for_phase,
    force_difference,
    phase_to_pp,
    pp_to_phase,
)
from .gait import (
    Gait,
    GaitLibrary,
    GaitMemory,
    GaitMemoryConfig,
    GaitStateData,
    GaitWalker,
    WalkerConfig,
    interpolate,
    mirror_pp,
)
from .pi_controller import InputWatchdog, PIController, WatchdogDecision

__all__ = [
    "CogEstimate", "cog_projection", "cog_x_over_l", "equation_for_phase", "force_difference",
    "phase_to_pp", "pp_to_phase", "Gait", "GaitLibrary", "GaitMemory", "GaitMemoryConfig",
    "GaitStateData", "GaitWalker", "WalkerConfig", "interpolate", "mirror_pp", "InputWatchdog", "PIController",
    "WatchdogDecision",
]
