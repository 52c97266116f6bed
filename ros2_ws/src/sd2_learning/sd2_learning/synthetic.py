"""A synthetic linear plant for the adaptive unit, and one static round on it. No ROS here.

df = df0 + G . q + N(0, sigma), q the accumulated change of joint neurons 1..3
(G in N per radian). The unit never sees G; it only sees df. Used by
tests/test_adaptive_unit.py and scripts/synthetic_plant.py (the table in
docs/adaptive_unit.md), so both drive the same plant.
"""
from __future__ import annotations

import numpy as np

from .adaptive_unit import AdaptiveUnit

PP = 2
DF_BAL = -10.0  # N; toe-loaded at PP2 on level ground, as the paper's gait


class Plant:
    """df responds linearly to the hip pair and the two ankles, with gauge noise."""

    def __init__(self, gains, offset: float, sigma: float = 0.05, seed: int = 0,
                 df_bal: float = DF_BAL) -> None:
        self.gains = np.asarray(gains, dtype=float)  # N/rad for j = 1, 2, 3
        self.df0 = df_bal + offset  # offset > 0: heel loaded, uphill
        self.sigma = sigma
        self.rng = np.random.Generator(np.random.PCG64(seed))

    def df(self, change: np.ndarray) -> float:
        q = np.array([change[0], change[2], change[6]])
        return float(self.df0 + self.gains @ q + self.rng.normal(0.0, self.sigma))


def run_round(unit: AdaptiveUnit, plant: Plant, pp: int = PP, max_steps: int = 20000,
              disabled=(), df_bal: float = DF_BAL):
    """Drive one static-learning round; return (steps to converge or None, decisions)."""
    decisions = []
    for _ in range(max_steps):
        d = unit.step(plant.df(unit.joint_change(pp)), df_bal, pp, disabled)
        decisions.append(d)
        if d.converged:
            return d.training_step, decisions
    return None, decisions
