"""AdaptiveUnit (paper section 3.3) on a synthetic linear plant.

The plant: df = df0 + G . (accumulated change of joint neurons 1..3) + noise,
G in N per radian. The unit never sees G; it only sees df.
"""

from __future__ import annotations

import json
import math
import os
from statistics import median

import numpy as np
import pytest

from sd2_learning import JOINT_NEURON_TO_JOINTS, AdaptiveUnit, AUParams

from sd2_learning.synthetic import DF_BAL, PP, Plant, run_round  # noqa: F401 (the shared plant)

DQ = math.radians(0.015)


EFFECTIVE = (400.0, 100.0, 0.0)  # hip pair strong, left ankle weak, right ankle none
OFFSET = 20.0  # N: needed correction; 19 N beyond eps over 400 N/rad * dq per step


def min_steps(gain: float, offset: float = OFFSET, eps_n: float = 1.0) -> int:
    return math.ceil((offset - eps_n) / (gain * DQ))


# ------------------------------------------------------------------ learning
def test_converges_in_a_sensible_number_of_steps():
    unit = AdaptiveUnit(seed=1)
    steps, decs = run_round(unit, Plant(EFFECTIVE, OFFSET, seed=11))
    assert steps is not None
    # At least the correction over the best joint's per-step effect, and no
    # absurd count (noise-free bound is ~180 steps; learning costs extra).
    lower = min_steps(EFFECTIVE[0])
    assert lower - 5 <= steps <= 5 * lower
    assert abs(decs[-1].df_error) < 1.0
    assert all(not d.converged for d in decs[:-1])
    last = decs[-1]
    assert last.joint == 0 and last.direction == 0 and not np.any(last.delta)


def test_picks_the_effective_joint():
    for seed in range(3):
        unit = AdaptiveUnit(seed=seed)
        steps, decs = run_round(unit, Plant(EFFECTIVE, OFFSET, seed=20 + seed))
        assert steps is not None
        w = unit.w[PP]
        assert w[0] > w[1] and w[0] > w[2], w
        counts = np.bincount([d.joint for d in decs], minlength=4)
        assert counts[1] > counts[2] + counts[3]
        # The ineffective right ankle cannot earn a reward beyond noise.
        assert abs(w[2]) < 0.5 * w[0]
        # Hip pair: same change on both hips; net change reduces df (G > 0).
        ch = unit.joint_change(PP)
        assert ch[0] == ch[4] and ch[0] < 0
        assert np.all(ch[[1, 3, 5, 7]] == 0.0)


def test_carried_neurons_converge_faster_than_fresh():
    first, carried = [], []
    for seed in range(5):
        unit = AdaptiveUnit(seed=seed)
        plant = Plant(EFFECTIVE, OFFSET, sigma=0.3, seed=40 + seed)
        s1, _ = run_round(unit, plant)
        unit.new_round()
        assert unit.training_step == 0 and not np.any(unit.accumulated_change)
        s2, decs2 = run_round(unit, plant)  # plant restarts from df0 (robot reset)
        first.append(s1)
        carried.append(s2)
        assert decs2[0].round == 2 and decs2[0].training_step == 1
        assert not decs2[0].updated  # no z on the first step of a round
    assert None not in first and None not in carried
    assert median(carried) < 0.75 * median(first)
    # Carried rounds approach the needed-correction bound.
    assert median(carried) <= 1.3 * min_steps(EFFECTIVE[0])


# -------------------------------------------------------------- eq. 12 / 13
def _primed(noise: float = 0.0) -> AdaptiveUnit:
    """Return a unit whose choice is certain: joint 2, positive direction, both ud pairs."""
    unit = AdaptiveUnit(AUParams(noise_amplitude=noise), seed=0)
    s = unit.state_dict()
    w = np.zeros((8, 3))
    w[PP] = [0.0, 5.0, 0.0]
    v = np.zeros((8, 2, 3, 2))
    v[PP, :, 1, 1] = 3.0
    s["w"], s["v"] = w.tolist(), v.tolist()
    unit.load_state_dict(s)
    return unit


@pytest.mark.parametrize("err1, err2", [(3.0, 2.0), (2.0, 3.0), (-3.0, -2.0), (-2.0, -3.0),
                                        (3.0, -2.0)])
def test_reward_sign_and_size_follow_eq_12_13(err1, err2):
    unit = _primed()
    d1 = unit.step(DF_BAL - err1, DF_BAL, PP)
    assert (d1.joint, d1.direction, d1.ud) == (2, 1, 0 if err1 > 0 else 1)
    assert d1.delta[JOINT_NEURON_TO_JOINTS[2][0]] == pytest.approx(DQ)
    w0, v0 = unit.w, unit.v
    d2 = unit.step(DF_BAL - err2, DF_BAL, PP)
    z_units = (err1 - err2) / 0.1  # eq. 11 in 0.1 N units
    assert d2.updated and d2.z_units == pytest.approx(z_units)
    assert d2.z == pytest.approx(err1 - err2)
    sign = np.sign(err2)
    dv = unit.v - v0
    dw = unit.w - w0
    assert dv[PP, d1.ud, 1, 1] == pytest.approx(0.025 * sign * z_units)
    assert dw[PP, 1] == pytest.approx(0.008 * sign * z_units)
    # Reward iff df_new is positive and decreasing, or negative and rising.
    assert (dw[PP, 1] > 0) == ((err2 > 0 and z_units > 0) or (err2 < 0 and z_units < 0))
    dv[PP, d1.ud, 1, 1] = 0.0
    dw[PP, 1] = 0.0
    assert not np.any(dv) and not np.any(dw)  # only the chosen pair of neurons


def test_no_update_after_converged_or_pp_change_or_new_round():
    unit = _primed()
    unit.step(DF_BAL - 3.0, DF_BAL, PP)
    w0, v0 = unit.w, unit.v
    d = unit.step(DF_BAL - 3.0, DF_BAL, PP + 1)  # other PP: the pending change is dropped
    assert not d.updated and d.z == 0.0
    unit.step(DF_BAL - 3.0, DF_BAL, PP)
    unit.new_round()
    d = unit.step(DF_BAL - 1.0, DF_BAL, PP)
    assert not d.updated
    np.testing.assert_array_equal(unit.w[PP], w0[PP])
    np.testing.assert_array_equal(unit.v[PP], v0[PP])
    # A converged call makes no change, so the next call rewards nothing.
    d = unit.step(DF_BAL - 0.5, DF_BAL, PP)
    assert d.converged and d.joint == 0
    d = unit.step(DF_BAL - 5.0, DF_BAL, PP)
    assert not d.updated and d.joint == 2


# ----------------------------------------------------------------- saturation
def test_saturated_neuron_is_never_updated_again():
    unit = AdaptiveUnit(AUParams(noise_amplitude=20.0), seed=3)
    s = unit.state_dict()
    w = np.zeros((8, 3))
    w[PP, 0] = 10.0  # exactly at S2: s2 = 0
    v = np.zeros((8, 2, 3, 2))
    v[PP, 1, 0, 0] = 10.0  # exactly at S1
    s["w"], s["v"] = w.tolist(), v.tolist()
    unit.load_state_dict(s)
    plant = Plant(EFFECTIVE, OFFSET, sigma=0.3, seed=5)
    _, decs = run_round(unit, plant, max_steps=600)
    updates = [d for d in decs if d.updated]
    assert sum(d.joint == 1 for d in decs) > 50  # it was chosen and its z was nonzero
    assert unit.w[PP, 0] == 10.0 and unit.v[PP, 1, 0, 0] == 10.0
    assert unit.w[PP, 1] != 0.0 and unit.w[PP, 2] != 0.0  # the others kept learning
    assert unit.v[PP, 1, 0, 1] != 0.0
    assert any(abs(d.z_units) > 0.5 for d in updates)


def test_neuron_crossing_threshold_freezes_after_the_crossing_update():
    unit = _primed()
    s = unit.state_dict()
    w = np.asarray(s["w"])
    w[PP, 1] = 9.99
    s["w"] = w.tolist()
    unit.load_state_dict(s)
    unit.step(DF_BAL - 5.0, DF_BAL, PP)
    unit.step(DF_BAL - 3.0, DF_BAL, PP)  # reward 0.008 * 20 = 0.16 -> 10.15
    assert unit.w[PP, 1] == pytest.approx(9.99 + 0.16)
    unit.step(DF_BAL - 5.0, DF_BAL, PP)  # would be a penalty, but s2 = 0 now
    unit.step(DF_BAL - 5.0, DF_BAL, PP)
    assert unit.w[PP, 1] == pytest.approx(10.15)


# -------------------------------------------------------------- ud pairs
@pytest.mark.parametrize("offset, trained, untouched", [(OFFSET, 1, 0), (-OFFSET, 0, 1)])
def test_up_and_down_pairs_separate(offset, trained, untouched):
    unit = AdaptiveUnit(seed=7)
    steps, decs = run_round(unit, Plant(EFFECTIVE, offset, seed=8))
    assert steps is not None
    assert {d.ud for d in decs} == {trained}
    v = unit.v[PP]
    assert np.any(v[trained] != 0.0)
    assert np.all(v[untouched] == 0.0)
    # Downhill needs the hip the other way.
    assert np.sign(unit.joint_change(PP)[0]) == -np.sign(offset)


def test_literal_df_reading_does_not_separate_up_from_down():
    # df_bal < 0 and a small slope either way keeps df < 0: literal eq. 5-6 says ud = 1.
    for offset in (5.0, -5.0):
        unit = AdaptiveUnit(AUParams(ud_signal="df"), seed=0)
        d = unit.step(DF_BAL + offset, DF_BAL, PP)
        assert d.ud == 1
    unit = AdaptiveUnit(seed=0)
    assert unit.step(DF_BAL + 5.0, DF_BAL, PP).ud == 1
    assert unit.step(DF_BAL - 5.0, DF_BAL, PP).ud == 0


def test_zero_signal_keeps_previous_ud():
    unit = AdaptiveUnit(AUParams(ud_signal="df"), seed=0)
    assert unit.step(5.0, 0.0 - 5.0, PP).ud == 0  # df > 0
    d = unit.step(0.0, 5.0, PP)  # df == 0, not converged
    assert not d.converged and d.ud == 0


# ------------------------------------------------------------- determinism
def _sequence(seed: int, plant_seed: int = 1, n: int = 300):
    unit = AdaptiveUnit(seed=seed)
    plant = Plant(EFFECTIVE, OFFSET, sigma=0.3, seed=plant_seed)
    out = []
    for _ in range(n):
        d = unit.step(plant.df(unit.joint_change(PP)), DF_BAL, PP)
        out.append((d.joint, d.direction, d.ud, d.z, tuple(d.w), tuple(d.v)))
    return out


def test_same_seed_same_decisions_different_seed_differs():
    a, b, c = _sequence(4), _sequence(4), _sequence(5)
    assert a == b
    assert [x[:2] for x in a] != [x[:2] for x in c]


def test_converged_calls_consume_the_same_random_numbers():
    # The stream position depends only on the call count, so a converged call
    # in between does not shift later choices.
    # Compared over 40 later steps (one choice of 6 matching by chance is
    # likely; 40 in a row with a shifted stream is not), on the same plant.
    u1, u2 = AdaptiveUnit(seed=9), AdaptiveUnit(seed=9)
    assert u1.step(DF_BAL + 0.1, DF_BAL, PP).converged
    assert u2.step(DF_BAL + 5.0, DF_BAL, PP + 1).joint != 0   # a change, at another PP
    choices = []
    for u in (u1, u2):
        plant = Plant(EFFECTIVE, OFFSET, seed=4)
        seq = []
        for _ in range(40):
            d = u.step(plant.df(u.joint_change(PP)), DF_BAL, PP)
            seq.append((d.joint, d.direction, d.ud))
        choices.append(seq)
    assert choices[0] == choices[1]
    assert len(set(choices[0])) > 2      # the choices do vary: the noise decides them


# ----------------------------------------------------------------- disabled
def test_disabled_joint_is_never_chosen():
    gains = (100.0, 0.0, 800.0)  # the right ankle would be the best, but it is disabled
    unit = AdaptiveUnit(seed=2)
    steps, decs = run_round(unit, Plant(gains, OFFSET, seed=3), disabled=(3,))
    assert steps is not None
    assert all(d.joint != 3 for d in decs)
    assert unit.joint_change(PP)[6] == 0.0 and unit.w[PP, 2] == 0.0
    assert np.all(unit.v[PP, :, 2, :] == 0.0)


# -------------------------------------------------------------- persistence
def test_save_load_round_trip_is_exact(tmp_path):
    unit = AdaptiveUnit(AUParams(dq_deg=0.02), seed=6)
    run_round(unit, Plant(EFFECTIVE, OFFSET, sigma=0.3, seed=6), max_steps=400)
    unit.new_round()
    path = tmp_path / "au.json"
    unit.save(path)
    back = AdaptiveUnit.load(path)
    np.testing.assert_array_equal(back.w, unit.w)
    np.testing.assert_array_equal(back.v, unit.v)
    assert back.params == unit.params and back.seed == 6 and back.round == 2
    assert back.state_dict() == unit.state_dict()
    other = AdaptiveUnit(seed=1)  # keeps its own params and RNG, takes the neurons
    other.load_neurons(path)
    np.testing.assert_array_equal(other.w, unit.w)
    assert other.params.dq_deg == 0.015
    assert [p.name for p in tmp_path.iterdir()] == ["au.json"]


def test_save_is_atomic(tmp_path, monkeypatch):
    path = tmp_path / "au.json"
    unit = AdaptiveUnit(seed=0)
    unit.save(path)
    before = path.read_text()

    def boom(*_a, **_k):
        raise OSError("disk full")

    unit2 = _primed()
    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        unit2.save(path)
    assert path.read_text() == before  # old file intact
    assert [p.name for p in tmp_path.iterdir()] == ["au.json"]  # temp file removed
    monkeypatch.undo()
    unit2.save(path)
    assert json.loads(path.read_text())["w"][PP] == [0.0, 5.0, 0.0]


def test_load_with_different_n_pp_is_an_error(tmp_path):
    path = tmp_path / "au.json"
    AdaptiveUnit(AUParams(n_pp=4)).save(path)
    with pytest.raises(ValueError, match="n_pp"):
        AdaptiveUnit().load_neurons(path)
    (tmp_path / "bad.json").write_text("{not json")
    with pytest.raises(ValueError):
        AdaptiveUnit.load(tmp_path / "bad.json")


# ----------------------------------------------------------------- validation
@pytest.mark.parametrize("field, value", [
    ("c1", 0.0), ("c2", -1.0), ("dq_deg", float("nan")), ("eps_units", float("inf")),
    ("force_unit_n", 0.0), ("s1_threshold", -10.0), ("s2_threshold", "10"),
    ("noise_amplitude", -0.1), ("ud_signal", "heel"), ("n_pp", 0), ("n_pp", 2.5),
    ("c1", True),
])
def test_invalid_params_raise(field, value):
    with pytest.raises(ValueError, match=field):
        AUParams(**{field: value})


def test_params_dict_round_trip_and_unknown_key():
    p = AUParams(dq_deg=0.02, ud_signal="df")
    assert AUParams.from_dict(p.to_dict()) == p
    assert p.dq_rad == pytest.approx(math.radians(0.02)) and p.eps_n == pytest.approx(1.0)
    with pytest.raises(ValueError, match="unknown"):
        AUParams.from_dict({"c3": 1.0})


@pytest.mark.parametrize("kwargs", [
    dict(df=float("nan"), df_bal=0.0, pp=0), dict(df=0.0, df_bal=float("inf"), pp=0),
    dict(df=0.0, df_bal=0.0, pp=8), dict(df=0.0, df_bal=0.0, pp=-1),
    dict(df=0.0, df_bal=0.0, pp=1.0), dict(df=0.0, df_bal=0.0, pp=0, disabled=(4,)),
    dict(df=0.0, df_bal=0.0, pp=0, disabled=(1, 2, 3)),
])
def test_invalid_step_inputs_raise(kwargs):
    with pytest.raises(ValueError):
        AdaptiveUnit().step(**kwargs)


def test_decision_arrays_are_read_only_copies():
    unit = AdaptiveUnit(seed=0)
    d = unit.step(DF_BAL + 5.0, DF_BAL, PP)
    assert d.delta.shape == (8,) and d.w.shape == (3,) and d.v.shape == (12,)
    with pytest.raises(ValueError):
        d.delta[0] = 1.0
    assert np.count_nonzero(d.delta) == (2 if d.joint == 1 else 1)
    assert json.dumps(d.as_dict())


def test_memory_per_pp_keeps_df_old_and_the_pending_change_of_each_pp():
    # Paper STEP 0 as read: a new PP drops df_old (no reward across PPs). memory_per_pp keeps
    # them per PP, so a PP visited once per round is rewarded by its next visit.
    for keep in (False, True):
        au = AdaptiveUnit(AUParams(memory_per_pp=keep), seed=3)
        a = au.step(30.0, 0.0, 2)
        b = au.step(50.0, 0.0, 3)
        c = au.step(25.0, 0.0, 2)
        assert a.joint and b.joint and not a.updated and not b.updated
        assert c.updated is keep
        if keep:
            assert c.z == pytest.approx(-5.0)          # df_old - df_new = (0 - 30) - (0 - 25)
            w = np.zeros(3)
            w[a.joint - 1] = 0.008 * np.sign(-25.0 / 0.1) * (-5.0 / 0.1)
            np.testing.assert_allclose(c.w, w)          # the neuron of PP2's change, eq. 13
    with pytest.raises(ValueError, match="memory_per_pp"):
        AUParams(memory_per_pp=1)
