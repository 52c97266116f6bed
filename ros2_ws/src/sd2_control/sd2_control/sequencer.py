"""Former home of GaitSequencer, now folded into ``gait.GaitWalker``.

The names stay importable from here (the learning driver and the climb
work import them): the request constants, ``SequencerConfig`` and
``store_learned_gait``. No ROS here.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Optional

from .gait import (REQUEST_HOLD, REQUEST_NONE, REQUEST_RELEASE, GaitWalker, WalkerConfig,  # noqa: F401
                   store_learned_gait)

SequencerConfig = WalkerConfig


class GaitSequencer:
    """``GaitSequencer(walker, config)`` returns ``walker`` itself, set to hold as ``config`` says.

    Kept for code written against the former two-object API; new code
    passes a WalkerConfig to GaitWalker.
    """

    def __new__(cls, memory: GaitWalker, config: Optional[WalkerConfig] = None) -> GaitWalker:  # type: ignore[misc]
        """Give ``memory`` the hold schedule of ``config`` (its untrained_prior is kept)."""
        if config is not None:
            memory.config = replace(config, untrained_prior=memory.config.untrained_prior)
            if config.hold_from_start and config.hold_pp >= 0:
                memory.hold(config.hold_pp)
        return memory
