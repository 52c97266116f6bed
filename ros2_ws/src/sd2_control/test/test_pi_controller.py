"""PIController and InputWatchdog on a toy integrator plant qdot = K*(u - u_load)."""
import math

import numpy as np
import pytest

from sd2_control.pi_controller import InputWatchdog, PIController

DT = 0.028  # the paper's setpoint period


def simulate(ctrl: PIController, r: np.ndarray, steps: int, K: float = 1.0, load: float = 3.0):
    """Integrator plant with a constant load bias (volts needed just to hold still)."""
    q = np.zeros(ctrl.n_joints)
    qs, us, its = [], [], []
    for _ in range(steps):
        u = ctrl.compute(r, q, DT)
        q = q + DT * K * (u - load)
        qs.append(q.copy())
        us.append(u)
        its.append(ctrl.i_term)
    return np.array(qs), np.array(us), np.array(its)


def test_step_response_zero_steady_state_error_thanks_to_integral():
    r = np.linspace(0.2, 1.0, 8)
    pi = PIController(p=20.0, i=10.0)
    qs, us, _ = simulate(pi, r, 2000)
    np.testing.assert_allclose(qs[-1], r, atol=1e-9)
    # The integral carries the whole load: 3 V.
    np.testing.assert_allclose(pi.i_term, 3.0, atol=1e-9)
    # Without the integral the load leaves error load/p = 0.15 rad.
    p_only = PIController(p=20.0, i=0.0)
    qs_p, _, _ = simulate(p_only, r, 2000)
    np.testing.assert_allclose(r - qs_p[-1], 3.0 / 20.0, atol=1e-9)


def test_output_never_exceeds_clamp():
    pi = PIController(p=200.0, i=50.0, u_min=-5.0, u_max=7.0, antiwindup_strategy="none")
    rng = np.random.Generator(np.random.PCG64(3))
    for _ in range(500):
        u = pi.compute(rng.uniform(-10, 10, 8), rng.uniform(-10, 10, 8), DT)
        assert u.max() <= 7.0 and u.min() >= -5.0
    # and it does reach both limits
    assert pi.compute(np.full(8, 10.0), np.zeros(8), DT).max() == 7.0


def _big_step(strategy: str):
    pi = PIController(n_joints=1, p=20.0, i=10.0, u_min=-4.0, u_max=4.0, antiwindup_strategy=strategy)
    qs, us, its = simulate(pi, np.array([10.0]), 4000)
    return qs[:, 0], us[:, 0], its[:, 0]


def test_back_calculation_limits_overshoot_after_long_saturation():
    q_bc, u_bc, _ = _big_step("back_calculation")
    q_none, u_none, _ = _big_step("none")
    # Both saturate for a long time (>= 350 steps = 9.8 s).
    assert np.sum(u_bc == 4.0) > 350 and np.sum(u_none == 4.0) > 350
    over_bc = q_bc.max() - 10.0
    over_none = q_none.max() - 10.0
    # Measured: 0.047 rad vs 8.2 rad.
    assert over_none > 8.0
    assert over_bc < 0.06
    assert over_bc < over_none / 100.0
    assert abs(q_bc[-1] - 10.0) < 1e-9 and abs(q_none[-1] - 10.0) < 1e-6


def test_conditional_integration_freezes_integral_while_saturated():
    q, u, its = _big_step("conditional_integration")
    sat = np.flatnonzero(u == 4.0)
    assert len(sat) > 300
    # While saturated with e*v > 0 the integral must not move at all.
    first = sat[0]
    assert np.all(its[first:sat[-1]] == its[first])
    assert np.all(its[sat] == 0.0)
    assert q.max() - 10.0 < 1e-9  # no overshoot on this plant
    assert abs(q[-1] - 10.0) < 1e-9


def test_exact_law_one_step_back_calculation():
    pi = PIController(n_joints=2, p=[10.0, 2.0], i=[5.0, 1.0], u_min=-12, u_max=12, tracking_time_constant=0.5)
    u = pi.compute([2.0, 0.5], [0.0, 0.0], 0.01)
    v = np.array([20.0, 1.0])
    np.testing.assert_array_equal(u, [12.0, 1.0])
    e = np.array([2.0, 0.5])
    expected_i = 0.01 * (np.array([5.0, 1.0]) * e + (u - v) / 0.5)
    np.testing.assert_allclose(pi.i_term, expected_i, rtol=0, atol=1e-15)


def test_integral_clamp_limits_contribution():
    pi = PIController(n_joints=1, p=1.0, i=100.0, i_clamp_min=-0.5, i_clamp_max=0.5, antiwindup_strategy="none")
    for _ in range(100):
        pi.compute([1.0], [0.0], DT)
    assert pi.i_term[0] == 0.5


def test_per_joint_gains():
    p = np.arange(1.0, 9.0)
    pi = PIController(p=p, i=0.0)
    u = pi.compute(np.full(8, 0.5), np.zeros(8), DT)
    np.testing.assert_array_equal(u, 0.5 * p)
    assert pi.tracking_time_constant.shape == (8,)


def test_nan_error_and_bad_dt_raise_and_leave_state_untouched():
    pi = PIController(p=20.0, i=10.0)
    pi.compute(np.ones(8), np.zeros(8), DT)
    before = pi.i_term
    bad = np.zeros(8)
    bad[3] = math.nan
    with pytest.raises(ValueError, match="non-finite"):
        pi.compute(np.ones(8), bad, DT)
    with pytest.raises(ValueError, match="dt"):
        pi.compute(np.ones(8), np.zeros(8), 0.0)
    with pytest.raises(ValueError, match="dt"):
        pi.compute(np.ones(8), np.zeros(8), -DT)
    np.testing.assert_array_equal(pi.i_term, before)
    pi.reset()
    np.testing.assert_array_equal(pi.i_term, np.zeros(8))


@pytest.mark.parametrize(
    "kwargs",
    [
        {"p": -1.0},
        {"i": -0.1},
        {"p": math.nan},
        {"p": [1.0, 2.0]},
        {"u_min": 5.0, "u_max": 5.0},
        {"u_max": math.inf},
        {"antiwindup_strategy": "clamp"},
        {"p": 0.0, "i": 1.0},
        {"i": 1.0, "p": 1.0, "n_joints": 0},
        {"tracking_time_constant": 0.0},
        {"i_clamp_min": 1.0, "i_clamp_max": 0.0},
    ],
)
def test_constructor_validation(kwargs):
    args = {"p": 20.0, "i": 10.0}
    args.update(kwargs)
    with pytest.raises(ValueError):
        PIController(**args)


def test_watchdog_decisions():
    wd = InputWatchdog(timeout=0.1)
    d = wd.check(1.0, None, None)
    assert d.action == "zero" and "joint state" in d.reason and d.changed
    assert wd.check(1.0, None, 0.99).action == "zero"  # no setpoint yet
    d = wd.check(1.0, 0.98, 0.99)
    assert d.action == "run" and d.changed
    assert not wd.check(1.01, 0.99, 1.0).changed
    d = wd.check(2.0, 1.0, 1.99)
    assert d.action == "hold_setpoint" and "holding" in d.reason and d.changed
    d = wd.check(2.0, 1.99, 1.5)
    assert d.action == "zero" and "stale" in d.reason
    assert wd.check(0.5, 1.99, 1.5).action == "zero"  # clock went backwards (sim reset)
    with pytest.raises(ValueError):
        InputWatchdog(timeout=0.0)
    with pytest.raises(ValueError):
        wd.check(math.nan, 0.0, 0.0)


# ---- in-position deadband (docs/servo.md) ----------------------------------

COUNT = 0.01   # rad per count of the toy plant's quantised sensor


def simulate_quantised(ctrl: PIController, setpoints, K: float = 1.0, load: float = 3.0,
                       friction: float = 0.01, substeps: int = 28):
    """Simulate a geared drive qdot = K (u - load) read by a quantised sensor.

    The drive sticks while |u - load| <= friction (the gearbox's dry
    friction, in volts); the sensor rounds to COUNT: the PI only ever sees
    whole counts.
    """
    q = 0.0
    qs, ys, us = [], [], []
    for r in setpoints:
        y = round(q / COUNT) * COUNT
        u = ctrl.compute(np.array([r]), np.array([y]), DT)[0]
        drive = u - load
        drive = 0.0 if abs(drive) <= friction else drive - math.copysign(friction, drive)
        for _ in range(substeps):
            q += DT / substeps * K * drive
        qs.append(q)
        ys.append(y)
        us.append(u)
    return np.array(qs), np.array(ys), np.array(us)


def test_quantised_plant_limit_cycles_with_the_plain_pi_and_settles_with_the_deadband():
    r = np.full(3000, 0.3 * COUNT)       # a setpoint between two counts: the reading can never equal it
    plain = PIController(n_joints=1, p=20.0, i=10.0)
    inpos = PIController(n_joints=1, p=20.0, i=10.0, deadband=COUNT, settle_periods=8)
    _, y0, u0 = simulate_quantised(plain, r)
    q1, y1, u1 = simulate_quantised(inpos, r)
    tail = slice(2000, None)             # after 56 s
    # Plain PI: the integral hunts between counts forever; the reading flips and
    # the command jumps by p * count = 0.2 V at every flip (a limit cycle).
    assert np.count_nonzero(np.diff(y0[tail])) > 20
    assert np.ptp(u0[tail]) > 0.2
    # Deadband: the joint comes to rest within one count and nothing moves any more.
    assert np.count_nonzero(np.diff(y1[tail])) == 0
    assert np.ptp(u1[tail]) == 0.0 and np.ptp(q1[tail]) == 0.0
    assert abs(y1[-1] - r[-1]) <= COUNT
    assert abs(u1[-1] - 3.0) <= 0.01     # the integral holds the load (within the friction)


def test_deadband_leaves_a_moving_setpoint_to_the_plain_pi():
    ramp = np.linspace(0.0, 0.5, 400)    # 1.25 counts per period: always moving
    plain = PIController(n_joints=1, p=20.0, i=10.0)
    inpos = PIController(n_joints=1, p=20.0, i=10.0, deadband=COUNT, settle_periods=8)
    _, _, u0 = simulate_quantised(plain, ramp)
    _, _, u1 = simulate_quantised(inpos, ramp)
    assert np.array_equal(u0[8:], u1[8:])   # identical once the history is 8 periods long
    # ... and 0 deadband is exactly the control_toolbox law.
    zero = PIController(n_joints=1, p=20.0, i=10.0, deadband=0.0)
    _, _, u2 = simulate_quantised(zero, ramp)
    assert np.array_equal(u0, u2)


def test_sub_count_setpoint_steps_move_the_joint_in_whole_counts():
    """Step the setpoint by a fifth of a count every 4 periods (the adaptive unit's static schedule).

    The joint stands still until the setpoint has left the band, then moves
    by one count at a time.
    """
    steps = np.repeat(np.arange(60) * 0.2 * COUNT, 4)
    r = np.concatenate([np.zeros(400), steps + 0.0])
    inpos = PIController(n_joints=1, p=20.0, i=10.0, deadband=COUNT, settle_periods=8)
    _, y, _ = simulate_quantised(inpos, r)
    moves = np.diff(y[400:]) / COUNT
    assert set(np.round(moves[moves != 0]).astype(int)) <= {1}   # only whole counts, forward
    at = np.flatnonzero(moves)
    # 60 fifths = 12 counts of setpoint: 12 one-count moves (measured: every 19-21
    # periods, i.e. one per 5 dq steps), the reading within one count of the setpoint.
    assert len(at) == 12
    assert np.all((np.diff(at) >= 16) & (np.diff(at) <= 24))
    assert abs(y[-1] - r[-1]) <= COUNT + 1e-12


def test_deadband_validation():
    with pytest.raises(ValueError):
        PIController(p=1.0, i=1.0, deadband=-0.1)
    with pytest.raises(ValueError):
        PIController(p=1.0, i=1.0, deadband=0.01, settle_periods=0)


@pytest.mark.parametrize("strategy", ["back_calculation", "conditional_integration", "none"])
@pytest.mark.parametrize("deadband", [0.0, 0.0012783])
def test_per_joint_float_law_is_bit_identical_to_the_array_law(strategy, deadband):
    """compute() (Python floats per joint) against _compute_arrays() (numpy): every bit, zeros' signs too."""
    rng = np.random.default_rng(5)
    kw = dict(p=[200.0, 200, 100, 100, 200, 200, 100, 100], i=[1000.0, 1000, 300, 300, 1000, 1000, 0, 300],
              antiwindup_strategy=strategy, deadband=deadband, i_clamp_min=-3.0, i_clamp_max=3.0)
    fast, ref = PIController(**kw), PIController(**kw)
    r = np.zeros(8)
    for k in range(3000):
        if k % 40 == 0:    # hold a setpoint for a while (the deadband engages), then move it
            r = rng.normal(0.0, 0.05, 8) * (k % 80 == 0)
        y = r + rng.normal(0.0, 0.002, 8) * (rng.random(8) < 0.7)    # some joints exactly on the setpoint
        y[rng.random(8) < 0.1] *= -0.0 if k % 3 else 1.0
        dt = 0.028 if k % 500 else 0.014
        a, b = fast.compute(r, y, dt), ref._compute_arrays(r, y, dt)
        assert a.tobytes() == b.tobytes(), k
        assert fast.i_term.tobytes() == ref.i_term.tobytes(), k
