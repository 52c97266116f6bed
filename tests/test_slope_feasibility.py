"""The model lets the adaptive unit's joints restore every PP of the level gait on slopes.

Uniform slopes of -10..+20 deg (docs/slope-feasibility.md).
"""
import math

import numpy as np
import pytest

from sd2_control.config import load_gait
from sd2_bringup.slope_feasibility import (DOUBLE_SUPPORT_PPS, SlopeFeasibility, hold,
                                           posture_corrections)


@pytest.fixture(scope="module")
def feas():
    return SlopeFeasibility()


@pytest.fixture(scope="module")
def gait():
    return load_gait()


@pytest.mark.parametrize("slope", [-10.0, 10.0, 20.0])
def test_every_pp_is_restorable_within_the_joint_ranges(feas, gait, slope):
    cs = posture_corrections(gait.pps, slope, feas=feas)
    for c in cs:
        assert c.feasible and c.within_range, c
        assert abs(c.x_over_l - c.reference_x_over_l) < 1e-3
        moved = np.flatnonzero(np.abs(c.q - gait.pps[c.pp]) > 1e-9)
        if c.pp in DOUBLE_SUPPORT_PPS:      # the closed chain: only the hip pair moves the COG
            assert set(moved) == {0, 4} and math.isclose(c.d_hip_pair_deg, math.degrees(
                c.q[4] - gait.pps[c.pp][4]), abs_tol=1e-9)
        else:                               # stance ankle, swing ankle keeps the sole parallel
            assert set(moved) <= {2, 6} and c.swing_clearance_m > 0.03
    # Uphill bends the torso forward (negative hip pitch), downhill back.
    assert cs[0].d_hip_pair_deg * slope < 0


def test_double_support_ankle_is_refused(feas, gait):
    with pytest.raises(ValueError):
        feas.correction(gait.pps[1], 1, 5.0, method="ankle")


@pytest.mark.slow
def test_corrected_pp1_stands_on_20_degrees(feas, gait):
    c = feas.correction(gait.pps[1], 1, 20.0, "torso")
    level = hold(gait.pps[1], 1, 0.0, seconds=2.0, seed=0)
    h = hold(c.q, 1, 20.0, seconds=2.0, seed=0)
    assert not h.fell and not level.fell
    assert abs(h.true_x_over_l - level.true_x_over_l) < 0.05
    assert h.margin_min_m >= 0.8 * level.margin_min_m
