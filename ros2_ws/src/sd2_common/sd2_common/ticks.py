"""Pairing the foot forces of t with the gait state emitted at t - period, from messages that arrive in any order.

The adaptive unit judges a tick on that pair, and the launcher's monitor
must see the same pairs. No ROS here.
"""
from __future__ import annotations

from bisect import bisect_left
from typing import Optional, Sequence


def judging_state(stamps: Sequence[int], periods: Sequence[int], ns: int) -> tuple[int, bool]:
    """Apply the pairing rule, for the live pairer below and for a recorded bag (bag_analysis).

    The index of the latest gait state stamped before the forces of `ns` (-1: none),
    and whether it is the state of ns - period (its stamp + its period >= ns), i.e.
    the setpoint the robot was executing when the forces were read. `stamps` sorted
    ascending.
    """
    i = bisect_left(stamps, ns) - 1
    if i < 0:
        return -1, False
    return i, stamps[i] + periods[i] >= ns


class TickPairer:
    """Pair the foot forces of t with the gait state emitted at t - period.

    As on_tick wants them, from messages that arrive in any order (the
    adaptive-unit node and the stack launcher both listen to the graph).

    The first force stamp after start (or reset) has no gait state before it;
    every later one waits until the state of t - period has arrived, or comes
    out with None when a later state shows that one was lost. A stamp is
    handed out once: re-sent or older forces are ignored.
    """

    def __init__(self, keep_ns: int = 1_000_000_000) -> None:
        self.keep_ns = keep_ns
        self.reset()
        self.last_ns = -1

    def reset(self) -> None:
        """Start a new simulation: its first tick has no gait state before it."""
        self._forces: dict[int, object] = {}
        self._states: dict[int, tuple[object, int]] = {}
        self._first_ns: Optional[int] = None

    def add_state(self, ns: int, state, period_ns: int) -> None:
        self._states[ns] = (state, period_ns)

    def add_forces(self, ns: int, forces) -> bool:
        """Add the forces of a stamp; False for a stamp already handed out (or older)."""
        if ns <= self.last_ns:
            return False
        if self._first_ns is None:
            self._first_ns = ns
        self._forces[ns] = forces
        return True

    def ready(self):
        """(ns, forces, gait state or None) for every stamp that can be judged, in order."""
        for ns in sorted(self._forces):
            state = None
            if ns != self._first_ns:
                keys = sorted(self._states)
                i, current = judging_state(keys, [self._states[k][1] for k in keys], ns)
                if current:
                    state = self._states[keys[i]][0]
                elif keys and keys[-1] >= ns:
                    # A later state is here but not that one: the states come in order on one
                    # reliable topic, so it was lost (published before this subscriber matched,
                    # at start-up under load). Hand the tick out unjudged rather than wait forever.
                    state = None
                else:
                    return          # the gait state of t - period has not arrived yet
            forces = self._forces.pop(ns)
            self.last_ns = ns
            for k in [k for k in self._states if k < ns - self.keep_ns]:
                del self._states[k]
            yield ns, forces, state
