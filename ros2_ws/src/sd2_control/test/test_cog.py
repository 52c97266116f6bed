"""COG projection (paper eqs. 1-3) and df (eq. 4) against hand-computed cases."""
import math

import pytest

from sd2_control.cog import (
    cog_projection,
    cog_x_over_l,
    equation_for_phase,
    force_difference,
    phase_to_pp,
    pp_to_phase,
)


@pytest.mark.parametrize("phase", range(1, 9))
def test_left_foot_cases_same_in_both_equations(phase):
    assert cog_x_over_l([100.0, 0, 0, 0], phase) == 1.5  # all on the left toe
    assert cog_x_over_l([0, 100.0, 0, 0], phase) == 0.5  # all on the left heel
    assert cog_x_over_l([60.0, 60.0, 0, 0], phase) == 1.0  # centre of the left foot


def test_equation_a_split_across_feet():
    # Double support, evenly loaded, right foot behind (0..L): centre of the support area.
    f = [30.0, 30.0, 30.0, 30.0]
    assert cog_x_over_l(f, 8) == pytest.approx((1.5 + 0.5 + 1.0 + 0.0) / 4)  # 0.75
    # 40 N left toe, 10 N left heel, 30 N right toe, 20 N right heel
    f = [40.0, 10.0, 30.0, 20.0]
    assert cog_x_over_l(f, 2) == pytest.approx((60 + 5 + 30 + 0) / 100)  # 0.95
    assert cog_x_over_l([0, 0, 0, 50.0], 1) == 0.0  # right heel is the origin


def test_equation_b_split_across_feet():
    f = [40.0, 10.0, 30.0, 20.0]
    assert cog_x_over_l(f, 5) == pytest.approx((60 + 5 + 60 + 20) / 100)  # 1.45
    assert cog_x_over_l([0, 0, 80.0, 0], 6) == 2.0
    assert cog_x_over_l([0, 0, 0, 80.0], 6) == 1.0
    assert cog_x_over_l([30.0] * 4, 4) == pytest.approx(5.0 / 4)  # 1.25


def test_phase_boundaries():
    f = [0, 0, 10.0, 10.0]  # all on the right foot: 0.5 under A, 1.5 under B
    assert [equation_for_phase(k) for k in range(1, 9)] == list("AAABBBBA")
    assert cog_x_over_l(f, 3) == 0.5 and cog_x_over_l(f, 4) == 1.5
    assert cog_x_over_l(f, 7) == 1.5 and cog_x_over_l(f, 8) == 0.5


def test_pp_phase_mapping():
    assert [pp_to_phase(pp) for pp in range(8)] == [8, 1, 2, 3, 4, 5, 6, 7]
    assert [phase_to_pp(k) for k in range(1, 9)] == [1, 2, 3, 4, 5, 6, 7, 0]
    for bad in (-1, 8, 1.0, True):
        with pytest.raises(ValueError):
            pp_to_phase(bad)
    for bad in (0, 9):
        with pytest.raises(ValueError):
            equation_for_phase(bad)


def test_tiny_total_is_airborne_nan():
    est = cog_projection([0.1, 0.2, 0.0, 0.3], 2)
    assert est.airborne and math.isnan(est.x_over_l) and est.f_total == pytest.approx(0.6)
    assert math.isnan(cog_x_over_l([0.0, 0.0, 0.0, 0.0], 5))
    # Noise can make gauges read slightly negative; only the total decides.
    assert cog_x_over_l([-0.5, 0.0, 0.0, 0.9], 5, min_total_force=0.3) == pytest.approx(-0.75 / 0.4 + 0.9 / 0.4)
    est = cog_projection([50.0, 50.0, 0, 0], 2)
    assert not est.airborne and est.f_total == 100.0 and est.equation == "A"


def test_force_difference_heels_minus_toes():
    assert force_difference([10.0, 30.0, 5.0, 25.0]) == 40.0
    assert force_difference([30.0, 10.0, 0.0, 0.0]) == -20.0
    assert force_difference([20.0, 20.0, 20.0, 20.0]) == 0.0


def test_validation():
    with pytest.raises(ValueError):
        cog_x_over_l([1.0, 2.0, 3.0], 1)
    with pytest.raises(ValueError):
        cog_x_over_l([1.0, math.nan, 3.0, 4.0], 1)
    with pytest.raises(ValueError):
        force_difference([1.0, math.inf, 3.0, 4.0])
    with pytest.raises(ValueError):
        cog_x_over_l([1.0, 2.0, 3.0, 4.0], 1, min_total_force=0.0)
