"""The climb's cores on hand-made inputs.

The sensor unit (when to hold, train and release a PP), the gait memory's
hold/release on request and the prior for untrained PPs, the monitor's
climb keys; and the three together on a toy plant whose gauges follow the
PP corrections.
"""
import math

import numpy as np
import pytest

from sd2_bringup.monitor import RunMonitor
from sd2_control.cog import cog_x_over_l_pp, pp_to_phase
from sd2_control.gait import Gait, GaitMemory, GaitMemoryConfig, GaitStateData, prior_correction
from sd2_control.sequencer import REQUEST_HOLD, REQUEST_NONE, REQUEST_RELEASE, GaitSequencer
from sd2_learning.adaptive_unit import AdaptiveUnit, AUParams
from sd2_learning.driver import DriverConfig, GaitPosition
from sd2_learning.sensor_unit import SensorUnit, landing_df, landing_profile

N = 10          # setpoints per phase in these tests
F = 100.0       # N on the feet
SWING = ("none", "right", "right", "none", "none", "left", "left", "none")


def pos(phase, index, holding=False, step=0):
    return GaitPosition(phase % 8, phase, index, N, holding, step)


def left_foot(df):
    """Gauges with heel - toe = df, all on the left foot: eq. (1) gives X/L = 1 - df / (2 F)."""
    return [F / 2 - df / 2, F / 2 + df / 2, 0.0, 0.0]


def xl_of(df):
    return 1.0 - df / (2 * F)


def cfg(**kw):
    d = dict(mode="climb", settle_setpoints=2, train_every=1, df_window=1, su_tolerance_xl=0.08,
             su_xl_window=3, su_converge_window=3, su_max_training_steps=500,
             su_touchdown_reflex=False, su_landing_stop=False, su_landing_band=False)
    d.update(kw)
    return DriverConfig(**d)


DF_BAL = np.array([0.0, -4.0, -20.0, -20.0, 0.0, -4.0, -20.0, -20.0])
# What the sensor unit reads from these gauges at each PP (at PP3/PP7 the landed
# foot's positions, sd2_control.cog.cog_x_over_l_pp): the level reference.
REF = np.array([cog_x_over_l_pp(left_foot(DF_BAL[pp]), pp_to_phase(pp)) for pp in range(8)])


class Recorder(AdaptiveUnit):
    def __init__(self, **kw):
        super().__init__(AUParams(**kw), seed=3)
        self.calls = []

    def step(self, df, df_bal, pp, disabled=()):
        self.calls.append((pp, tuple(sorted(disabled))))
        return super().step(df, df_bal, pp, disabled)


def test_sensor_unit_asks_for_a_hold_only_beyond_the_tolerance_at_the_end_of_the_phase():
    su = SensorUnit(Recorder(), cfg(), REF, DF_BAL, SWING)
    # phase 2 -> PP2: X/L off by 0.05 (inside 0.08): no request
    for i in range(N):
        r = su.on_tick(left_foot(DF_BAL[2] + 10.0), pos(2, i))
        assert r.request == REQUEST_NONE and r.decision is None
    assert su.checks[-1].pp == 2 and su.checks[-1].x_over_l == pytest.approx(REF[2] - 0.05)
    # phase 3 -> PP3: early setpoints far off (not in the 3-setpoint window), the window off by 0.1
    results = [su.on_tick(left_foot(DF_BAL[3] + (100.0 if i < N - 3 else 20.0)), pos(3, i)) for i in range(N)]
    assert [r.request for r in results[:-1]] == [REQUEST_NONE] * (N - 1)
    assert results[-1].request == REQUEST_HOLD and results[-1].request_pp == 3
    assert su.checks[-1].x_over_l == pytest.approx(REF[3] - 0.1) and su.checks[-1].off


def test_sensor_unit_trains_the_held_pp_with_the_right_neurons_then_releases():
    au = Recorder(dq_deg=0.1)
    su = SensorUnit(au, cfg(), REF, DF_BAL, SWING)
    for i in range(N):
        su.on_tick(left_foot(DF_BAL[1] + 30.0), pos(1, i))            # PP1 off: hold asked
    # the memory holds PP1: 2 settling setpoints, then a training step every setpoint
    results = [su.on_tick(left_foot(DF_BAL[1] + 30.0), pos(1, N - 1, holding=True)) for _ in range(6)]
    assert [r.decision is not None for r in results] == [False, False, True, True, True, True]
    assert all(c == (1, (2, 3)) for c in au.calls)                     # double support: hip pair only
    # df back at df_bal: the window rule needs 3 steps within eps on average
    results = [su.on_tick(left_foot(DF_BAL[1] + 0.3), pos(1, N - 1, holding=True)) for _ in range(3)]
    assert [r.request for r in results] == [REQUEST_NONE, REQUEST_NONE, REQUEST_RELEASE]
    assert results[-1].round_over and results[-1].round_converged and results[-1].request_pp == 1
    assert su.rounds == [{"round": 1, "pp": 1, "training_steps": 7, "converged": True, "recalled": False}]
    assert au.round == 2                                               # the next PP trains a new round
    # released: the walk goes on, single-support PP2 trains with the swing (right) ankle off
    assert su.on_tick(left_foot(0.0), pos(2, 0)).decision is None
    for i in range(N):
        su.on_tick(left_foot(DF_BAL[2] + 30.0), pos(2, i))
    for _ in range(4):
        su.on_tick(left_foot(DF_BAL[2] + 30.0), pos(2, N - 1, holding=True))
    assert au.calls[-1] == (2, (3,))


def test_paper_rule_converges_on_one_reading_window_rule_does_not():
    for rule, want in (("paper", 1), ("window", 3)):
        su = SensorUnit(Recorder(), cfg(su_converge_rule=rule), REF, DF_BAL, SWING)
        for i in range(N):
            su.on_tick(left_foot(DF_BAL[1] + 30.0), pos(1, i))
        for _ in range(2):
            su.on_tick(left_foot(DF_BAL[1]), pos(1, N - 1, holding=True))
        steps = 0
        while not su.rounds:
            su.on_tick(left_foot(DF_BAL[1] + 0.5), pos(1, N - 1, holding=True))
            steps += 1
        assert su.rounds[0]["training_steps"] == want and steps == want


def test_a_round_that_does_not_converge_is_released_after_max_training_steps():
    su = SensorUnit(Recorder(), cfg(su_max_training_steps=5), REF, DF_BAL, SWING)
    for i in range(N):
        su.on_tick(left_foot(DF_BAL[1] + 30.0), pos(1, i))
    res = [su.on_tick(left_foot(DF_BAL[1] + 30.0), pos(1, N - 1, holding=True)) for _ in range(7)]
    assert res[-1].request == REQUEST_RELEASE and not res[-1].round_converged
    assert su.rounds[0] == {"round": 1, "pp": 1, "training_steps": 5, "converged": False, "recalled": False}


def test_a_refused_hold_sends_the_sensor_unit_back_to_walking():
    su = SensorUnit(Recorder(), cfg(), REF, DF_BAL, SWING)
    for i in range(N):
        su.on_tick(left_foot(DF_BAL[1] + 30.0), pos(1, i))
    r = su.on_tick(left_foot(0.0), pos(2, 0))                       # the memory walked on
    assert r.decision is None and su.rejected_requests == 1 and su.state == "walk"


def test_touch_down_reflex_turns_the_landing_ankle_until_toe_and_heel_carry_load():
    c = cfg(su_touchdown_reflex=True, su_touchdown_dq_deg=0.5, su_touchdown_min_load_n=5.0,
            su_touchdown_settle=2, su_touchdown_max_deg=3.0)
    su = SensorUnit(Recorder(), c, REF, DF_BAL, SWING)
    # PP2 is no landing PP: a right foot without load there is the swing foot
    for i in range(N):
        su.on_tick(left_foot(DF_BAL[2]), pos(2, i))
    assert su.state == "walk"
    # end of phase 3: the right (landing) foot stands on its toe only -> hold PP3
    for i in range(N):
        r = su.on_tick([40.0, 40.0, 20.0, 0.0], pos(3, i))
    assert r.request == REQUEST_HOLD and r.request_pp == 3
    held = pos(3, N - 1, holding=True)
    deltas = [su.on_tick([40.0, 40.0, 20.0, 0.0], held) for _ in range(3)]
    assert all(d.correction_pp == 3 and d.delta[6] == pytest.approx(-math.radians(0.5)) for d in deltas)
    assert all(np.count_nonzero(d.delta) == 1 for d in deltas)                 # the right ankle only
    # heel loaded now: two setpoints in a row, then release with the turn kept in PP3
    assert su.on_tick([40.0, 40.0, 15.0, 6.0], held).correction_pp == -1
    r = su.on_tick([40.0, 40.0, 15.0, 6.0], held)
    assert r.request == REQUEST_RELEASE and r.request_pp == 3
    assert su.reflexes == [{"step": 0, "pp": 3, "foot": "right", "toe_n": 20.0, "heel_n": 0.0,
                            "turn_deg": pytest.approx(-1.5), "loaded": True}]
    # the left foot landing on its heel only (toe hanging over a descent): toe down, up to the cap
    for i in range(N):
        su.on_tick([0.0, 30.0, 30.0, 30.0], pos(7, i))
    held = pos(7, N - 1, holding=True)
    su.on_tick([0.0, 30.0, 30.0, 30.0], held)
    out = [su.on_tick([0.0, 30.0, 30.0, 30.0], held) for _ in range(8)]
    turned = [o.delta[2] for o in out if o.delta is not None]
    assert turned == [pytest.approx(math.radians(0.5))] * 5       # 6 x 0.5 would pass the 3 deg cap
    # the reflex is over (cap); its X/L reads off the reference: PP7 is trained on the spot, still held
    assert out[5].request == REQUEST_NONE and su.state == "train" and su.reflexes[-1]["loaded"] is False
    assert su.checks[-1].pp == 7 and su.checks[-1].off


def test_sensor_unit_rejects_a_missing_reference():
    with pytest.raises(ValueError, match="reference X/L"):
        SensorUnit(Recorder(), cfg(), [math.nan] * 8, DF_BAL, SWING)


# ---------------------------------------------------------------- gait memory
def ramp_gait():
    pps = np.zeros((8, 8))
    pps[:, 1] = 0.01 * np.arange(8)          # a roll joint that tells the PPs apart
    return Gait(name="level", pps=pps, setpoints_per_phase=N)


def test_hold_on_request_only_right_after_the_pp_and_release_walks_on():
    m = GaitMemory(ramp_gait())
    for _ in range(5):
        m.advance()
    assert not m.request_hold(1)                                    # mid-phase: refused
    assert m.counts.rejected == {"hold_pp_not_just_reached": 1}
    for _ in range(N - 5):
        m.advance()                                                 # PP1 has just been emitted
    assert not m.request_hold(2) and m.request_hold(1)
    q, s = m.advance()
    assert s.holding and s.pp == 1 and q[1] == pytest.approx(0.01)
    assert m.apply_correction(1, np.r_[0.1, np.zeros(3), 0.1, np.zeros(3)], "static")
    assert not m.request_release(2) and m.request_release(1)
    q, s = m.advance()
    assert not s.holding and s.phase == 2 and s.setpoint_index == 0 and m.trained == [1]


def test_prior_correction_hips_as_is_ankles_while_their_foot_stays_down():
    c = np.array([0.1, 0.0, 0.2, 0.0, 0.1, 0.0, 0.3, 0.0])    # hips 0.1, left ankle 0.2, right 0.3
    # PP2 (left stance, right foot in the air) -> PP2: the left ankle kept, the swing ankle at its level angle;
    # with parallel_swing_sole the swing ankle takes the stance ankle's change (sole parallel to the stance sole)
    assert prior_correction(c, 2, 2).tolist() == [0.1, 0, 0.2, 0, 0.1, 0, 0, 0]
    assert prior_correction(c, 2, 2, parallel_swing_sole=True).tolist() == [0.1, 0, 0.2, 0, 0.1, 0, 0.2, 0]
    # PP2 -> PP3, PP4, PP5: the left foot stays down until it swings in phase 6
    for dst in (3, 4, 5):
        assert prior_correction(c, 2, dst).tolist() == [0.1, 0, 0.2, 0, 0.1, 0, 0, 0]
        assert prior_correction(c, 2, dst, parallel_swing_sole=True)[6] == 0.2     # the right lands parallel
    # PP2 -> PP6 (right stance, the mirrored PP): the left ankle's change goes to the right ankle
    assert prior_correction(c, 2, 6).tolist() == [0.1, 0, 0, 0, 0.1, 0, 0.2, 0]
    # PP3 (the right foot has just landed) -> PP4 .. PP1: the right foot stays down until phase 2
    for dst in (4, 5, 6, 7, 0, 1):
        assert prior_correction(c, 3, dst)[6] == 0.3
    assert prior_correction(c, 3, 2)[6] == 0.0        # neither foot stays down from PP3 to PP2
    # PP7 (the left foot has landed) -> PP0: both feet down in phase 8
    assert prior_correction(c, 7, 0).tolist() == c.tolist()


def test_an_untrained_pp_starts_from_the_last_trained_correction_a_trained_one_keeps_its_own():
    m = GaitMemory(ramp_gait())
    for _ in range(N):
        m.advance()
    m.request_hold(1)
    m.advance()
    hip = np.r_[0.1, np.zeros(3), 0.1, np.zeros(3)]
    m.apply_correction(1, hip, "static")
    m.request_release(1)
    q, s = m.advance()                                              # phase 2 starts towards PP2
    assert m.correction(2) == pytest.approx(hip) and q[0] == pytest.approx(0.1)   # no undoing on the way
    assert m.correction(1) == pytest.approx(hip)
    # with the prior off the phase would undo the correction: PP2 stays the level PP2
    m2 = GaitMemory(ramp_gait(), config=GaitMemoryConfig(untrained_prior=False))
    for _ in range(N):
        m2.advance()
    m2.request_hold(1)
    m2.advance()
    m2.apply_correction(1, hip, "static")
    m2.request_release(1)
    for _ in range(N):
        q, s = m2.advance()
    assert np.all(m2.correction(2) == 0.0) and q[0] == 0.0


# ------------------------------------------------------------------- monitor
def gs(pp, phase, index, holding=False, step=0):
    return GaitStateData(pp=pp, phase=phase, setpoint_index=index, setpoints_per_phase=N,
                         step_count=step, gait_id="level", learned=False, gait_slope_deg=0.0,
                         holding=holding)


class Dec:
    def __init__(self, rnd, pp, converged=False):
        self.round, self.pp, self.joint, self.direction = rnd, pp, 1, 1
        self.df = self.df_bal = self.z = 0.0
        self.converged = converged
        self.joint_change = [0.0] * 8
        self.w = [0.0] * 3


def walk_step(m, step, t0, margin=0.01):
    t = t0
    for phase in range(1, 9):
        for i in range(N):
            end = phase == 8 and i == N - 1
            g = gs(phase % 8, phase, i, step=step + 1 if end else step)
            m.on_tick(t, left_foot(0.0), g)
            if m.wants_ground_truth(g):
                m.on_support_margin(t, margin * (1 + phase) if i != N - 2 else -0.05)  # one chattering tick
            t += 1.0
    return t


def test_monitor_climb_keys():
    m = RunMonitor(setpoints_per_phase=N)
    m.set_reference([1.0] * 8, [0.02 * (1 + k) for k in range(8)])
    t = walk_step(m, 0, 0.0)
    m.on_training_step(t, left_foot(0.0), 1, Dec(1, 1))            # training in step 1
    m.on_training_step(t, left_foot(0.0), 1, Dec(1, 1), converged=True, round_over=True)
    m.on_training_step(t, left_foot(0.0), 3, Dec(2, 3), converged=False, round_over=True)
    for s in range(3):
        t = walk_step(m, s + 1, t, margin=0.01 if s < 2 else 0.005)
    out = m.summary()
    assert out["steps_completed"] == 4
    assert [(r["round"], r["pp"], r["training_steps"], r["converged"]) for r in out["rounds"]] == \
        [(1, 1, 2, True), (2, 3, 1, False)]
    assert out["steps_without_training_at_end"] == 2              # steps 2 and 3
    assert out["reference_x_over_l_by_pp"] == [1.0] * 8
    # last step: margin 0.005 * (1 + phase) at PP phase % 8 (the -0.05 tick ignored), over the reference
    want = [0.005 * (1 + (pp if pp else 8)) / (0.02 * (1 + pp)) for pp in range(8)]
    assert out["support_margin_ratio_by_pp"] == pytest.approx(want)
    assert len(out["cog_x_over_l_by_step"]) == 4


# ------------------------------------------------------- the cores together
def toy_climb(prior: bool, steps: int = 4, need: float = 0.05, seed: int = 5, memory=None, **kw):
    """Run gait memory + sensor unit + adaptive unit on a toy plant.

    Its gauges read df = df_bal(pp) + G (need - c), c the hip-pair plus
    stance-ankle correction of the emitted setpoint against the level gait:
    a slope that needs `need` rad of lean at every PP.
    """
    level = Gait(name="level", pps=np.zeros((8, 8)), setpoints_per_phase=N)
    mem = GaitMemory(level, config=GaitMemoryConfig(untrained_prior=prior))
    seq = GaitSequencer(mem)
    au = AdaptiveUnit(AUParams(dq_deg=0.05), seed=seed)
    su = SensorUnit(au, cfg(su_converge_window=3, **kw), REF, DF_BAL, SWING)
    if memory is not None:
        su.load_memory(memory)
    G = 2000.0          # N/rad: X/L off by 0.5 at the start
    gs_prev, trained_in_step = None, []
    q = np.zeros(8)
    while mem.step_count < steps:
        if gs_prev is None:
            res = None
        else:
            stance = {2: 2, 6: 6}.get(gs_prev.pp)       # single-support PPs: the stance ankle
            c = q[0] + (q[stance] if stance is not None else 0.0)
            df = DF_BAL[gs_prev.pp] + G * (need - c)
            res = su.on_tick(left_foot(df), GaitPosition.of(gs_prev))
            if res.decision is not None:
                trained_in_step.append(mem.step_count)
        if res is None:
            q, gs_prev = seq.tick()
        else:
            q, gs_prev = seq.tick(res.correction_pp, res.correction_delta, "static", res.request, res.request_pp)
    return su, mem, trained_in_step


def test_toy_climb_learns_once_and_walks_on_with_the_learned_pps():
    su, mem, trained = toy_climb(prior=True)
    # PP1 (the first PP checked) is trained; with the prior every later PP
    # starts from its lean and passes the sensor unit's check
    assert [r["pp"] for r in su.rounds] == [1] and su.rounds[0]["converged"]
    assert set(trained) == {0}                                   # all training in step 0
    last = [c for c in su.checks if c.step == 3]
    assert len(last) == 8 and not any(c.off for c in last)
    assert all(abs(c.x_over_l - c.reference) < 0.08 for c in last)
    assert mem.correction(5)[0] == pytest.approx(mem.correction(1)[0])


def test_a_re_climb_recalls_the_learned_pp_and_trains_only_to_confirm_it():
    first, mem1, _ = toy_climb(prior=True)
    assert [m["pp"] for m in first.learned] == [1]
    lean = first.learned[0]["delta"][0]
    assert lean == pytest.approx(mem1.correction(1)[0]) and lean > 0.04      # the lean the toy slope needs
    # the same slope again, the first climb's learned gait recalled at the held PP
    again, mem2, _ = toy_climb(prior=True, memory=first.learned)
    assert [(r["pp"], r["recalled"], r["converged"]) for r in again.rounds] == [(1, True, True)]
    assert again.rounds[0]["training_steps"] <= 3 + 2 < first.rounds[0]["training_steps"] / 10
    assert mem2.correction(1)[0] == pytest.approx(lean, abs=3 * math.radians(0.05))
    assert not any(c.off for c in again.checks if c.step == 3)
    assert again.memory == [] and again.learned[0]["pp"] == 1
    # without su_recall the memory is ignored: the first climb's rounds again
    plain, _, _ = toy_climb(prior=True, memory=first.learned, su_recall=False)
    assert [r["training_steps"] for r in plain.rounds] == [r["training_steps"] for r in first.rounds]


def test_recall_memory_rejects_malformed_entries():
    su = SensorUnit(Recorder(), cfg(), REF, DF_BAL, SWING)
    for bad in ({"pp": 8, "delta": [0.0] * 8}, {"pp": 1, "delta": [0.0] * 7}, {"pp": 1, "delta": [math.nan] * 8}):
        with pytest.raises(ValueError, match="climb_learned"):
            su.load_memory([bad])


def test_driver_save_carries_the_climb_learned_gait_to_neurons_in(tmp_path):
    from sd2_learning.config import au_from_params
    _, d = au_from_params({"mode": "climb"})
    d.sensor_unit.learned = [{"pp": 3, "delta": [0.1, 0, 0, 0, 0.1, 0, 0, 0]}]
    d.save(str(tmp_path / "n.json"))
    _, d2 = au_from_params({"mode": "climb", "neurons_in": str(tmp_path / "n.json")})
    assert d2.sensor_unit.memory == d.sensor_unit.learned
    np.testing.assert_array_equal(d2.au.state_dict()["w"], d.au.state_dict()["w"])


def test_toy_climb_without_the_prior_trains_every_pp():
    su, mem, trained = toy_climb(prior=False)
    assert sorted(r["pp"] for r in su.rounds) == list(range(8))
    assert all(r["converged"] for r in su.rounds)
    assert max(trained) <= 1 and not any(c.off for c in su.checks if c.step >= 2)


def test_landed_foot_equation_at_the_landing_pps():
    """PP3: the landed right foot at L-2L (eq. 2); PP7: the left at 1.5L-2.5L; elsewhere eqs. (1)/(2)."""
    f = [30.0, 30.0, 20.0, 20.0]
    assert cog_x_over_l_pp(f, 3) == pytest.approx((45 + 15 + 40 + 20) / 100)
    assert cog_x_over_l_pp(f, 7) == pytest.approx((75 + 45 + 40 + 20) / 100)
    assert cog_x_over_l_pp(f, 2) == pytest.approx((45 + 15 + 20 + 0) / 100)
    assert math.isnan(cog_x_over_l_pp([0.0] * 4, 3))


def test_landing_rule_turns_the_landing_ankle_towards_the_end_that_has_not_touched():
    c = cfg(su_landing_dq_deg=0.5, su_landing_load_n=4.0, su_landing_max_deg=1.2, su_landing_from=0.5)
    su = SensorUnit(Recorder(), c, REF, DF_BAL, SWING)
    # first half of the landing phase 3: nothing, even with the toe down
    assert su.on_tick([50.0, 50.0, 10.0, 0.0], pos(3, 2)).correction_pp == -1
    # second half: toe down, heel up -> toe up (negative right ankle pitch) into PP3, capped at 1.2 deg
    out = [su.on_tick([50.0, 50.0, 10.0, 0.0], pos(3, i)) for i in range(5, 8)]
    assert [o.correction_pp for o in out] == [3, 3, -1]
    assert out[0].correction_mode == "static" and out[0].delta[6] == pytest.approx(-math.radians(0.5))
    # both ends down, or neither: nothing to follow
    assert su.on_tick([50.0, 50.0, 10.0, 10.0], pos(4, 0)).correction_pp == -1    # (the cap is per phase)
    # the weight-taking phase 4: heel only -> toe down into PP4
    r = su.on_tick([50.0, 50.0, 0.0, 10.0], pos(4, 4))
    assert r.correction_pp == 4 and r.delta[6] == pytest.approx(math.radians(0.5))
    assert su.landings[-1] == {"step": 0, "pp": 4, "foot": "right", "turn_deg": pytest.approx(0.5)}


def test_landing_rule_with_the_level_band_follows_only_what_a_level_landing_does_not_do():
    # phase 4 (row 3), setpoint 4: on level ground toe - heel is 15 N +- 2 N, so the band is 15 +- (3 x 2 + 2) N
    mean, spread = np.full((8, N), np.nan), np.full((8, N), np.nan)
    mean[3], spread[3] = 15.0, 2.0
    c = cfg(su_landing_dq_deg=0.5, su_landing_band=True, su_landing_band_sigma=3.0, su_landing_band_floor_n=2.0)
    su = SensorUnit(Recorder(), c, REF, DF_BAL, SWING, landing_band=(mean, spread))
    assert su.on_tick([50.0, 50.0, 20.0, 0.0], pos(4, 4)).correction_pp == -1   # toe only, 5 N off: level rocking
    r = su.on_tick([50.0, 50.0, 24.0, 0.0], pos(4, 5))                            # toe only, 9 N off: toe up
    assert r.correction_pp == 4 and r.delta[6] == pytest.approx(-math.radians(0.5))
    r = su.on_tick([50.0, 50.0, 0.0, 10.0], pos(4, 6))                            # heel only, 25 N off: toe down
    assert r.correction_pp == 4 and r.delta[6] == pytest.approx(math.radians(0.5))
    assert su.landings[-1]["turn_deg"] == pytest.approx(0.0)
    # the landing phase 3 has no level record here (NaN): the rule follows a one-ended touch as without the band
    r = su.on_tick([50.0, 50.0, 10.0, 0.0], pos(3, 6))
    assert r.correction_pp == 3 and r.delta[6] == pytest.approx(-math.radians(0.5))
    with pytest.raises(ValueError, match="su_landing_band"):
        SensorUnit(Recorder(), c, REF, DF_BAL, SWING)


@pytest.mark.parametrize("takeback", [False, True])
def test_landing_takeback_undoes_the_rules_own_turn_band_aside_never_past_zero(takeback):
    # a foot turned toe-down across a convex edge pivots on the edge: the toe gauge reads load, the heel none,
    # and toe - heel lies inside the level band (15 +- 8 N here), so the band alone would leave the turn in
    mean, spread = np.full((8, N), np.nan), np.full((8, N), np.nan)
    mean[3], spread[3] = 15.0, 2.0
    c = cfg(su_landing_dq_deg=0.5, su_landing_band=True, su_landing_band_sigma=3.0, su_landing_band_floor_n=2.0,
            su_landing_takeback=takeback)
    su = SensorUnit(Recorder(), c, REF, DF_BAL, SWING, landing_band=(mean, spread))
    for i in (1, 2):                                               # heel only, 25 N off the band: toe down
        assert su.on_tick([50.0, 50.0, 0.0, 10.0], pos(4, i)).delta[6] == pytest.approx(math.radians(0.5))
    out = [su.on_tick([50.0, 50.0, 20.0, 0.0], pos(4, i)) for i in (3, 4, 5)]   # toe only, inside the band
    if takeback:
        assert [o.correction_pp for o in out] == [4, 4, -1]        # back to zero, then the band decides
        assert [o.delta[6] for o in out[:2]] == pytest.approx([-math.radians(0.5)] * 2)
        assert su.landings[-1]["turn_deg"] == pytest.approx(0.0)
    else:
        assert [o.correction_pp for o in out] == [-1, -1, -1]
        assert su.landings[-1]["turn_deg"] == pytest.approx(1.0)


def test_landing_profile_pools_neighbouring_setpoints_of_every_step():
    rows = np.array([[0.0, 2.0, 4.0, 6.0], [2.0, 4.0, np.nan, 8.0]])     # two level steps of phase 4
    mean, spread = landing_profile({4: rows}, 4, window=1)
    assert mean.shape == (8, 4) and np.all(np.isnan(mean[[0, 1, 2, 4, 5, 6, 7]]))
    assert mean[3, 0] == pytest.approx(np.mean([0, 2, 2, 4])) and spread[3, 0] == pytest.approx(np.std([0, 2, 2, 4]))
    assert mean[3, 2] == pytest.approx(np.mean([2, 4, 6, 4, 8]))                # the NaN left out
    assert landing_df([1.0, 2.0, 30.0, 5.0], "right") == 25.0 and landing_df([1.0, 2.0, 3.0, 5.0], "left") == -1.0
    with pytest.raises(ValueError, match="window"):
        landing_profile({4: rows}, 4, window=-1)


def test_gait_memory_takes_a_static_change_of_the_pp_the_phase_heads_for():
    g = Gait.from_half("t", np.zeros((4, 8)))
    mem = GaitMemory(g)
    for _ in range(2 * g.setpoints_per_phase + 10):     # into phase 3
        mem.advance()
    d = np.zeros(8)
    d[6] = 0.01
    assert not mem.apply_correction(2, d, "static")       # not the PP of this phase, not held
    assert mem.apply_correction(3, d, "static")
    assert mem.correction(3)[6] == pytest.approx(0.01)
    for _ in range(g.setpoints_per_phase):                 # phase 4 starts from PP3's change (the prior)
        q, gs = mem.advance()
    assert gs.phase == 4 and mem.correction(4)[6] == pytest.approx(0.01)


def _walk_with_su(su, walker, gauges_of, ticks):
    """Return the (setpoint, gait state) of every tick of a lockstep walk.

    As the batch runner: the SU sees the gait state of t - period, its
    correction acts before setpoint t.
    """
    out = []
    q, gs = walker.tick()
    out.append((q, gs))
    for _ in range(ticks - 1):
        res = su.on_tick(gauges_of(gs), GaitPosition.of(gs))
        q, gs = walker.tick(res.correction_pp, res.correction_delta, res.correction_mode, res.request,
                            res.request_pp)
        out.append((q, gs))
    return out


def _level_walker_and_su(**kw):
    from sd2_control.config import load_gait
    from sd2_control.gait import GaitLibrary, GaitWalker, WalkerConfig
    gait = load_gait("")
    c = cfg(su_tolerance_xl=10.0, su_landing_follow=False, **kw)   # no holds, no ankle turns: the rolls alone
    su = SensorUnit(Recorder(), c, REF, DF_BAL, gait.swing_leg, pps=gait.pps)
    return gait, GaitWalker(GaitLibrary(gait), WalkerConfig()), su


@pytest.mark.parametrize("stop", [False, True])
def test_landing_stop_freezes_the_rolls_where_the_landing_foot_touches(stop):
    gait, walker, su = _level_walker_and_su(su_landing_stop=stop)
    n = gait.setpoints_per_phase
    touch = 150                  # the right toe touches at setpoint 150 of phase 3 (before 0.9 n = 225)

    def gauges(gs):
        down = gs.step_count == 0 and gs.phase == 3 and gs.setpoint_index >= touch
        left = 0.0 if gs.phase in (6, 7) else 50.0     # the left foot swings in phases 6-7 and lands at PP7
        return [left, left, 10.0 if down else 0.0, 0.0]

    run = _walk_with_su(su, walker, gauges, 8 * n + 3 * n)     # step 0 and phase 1-3 of step 1
    rolls = [1, 3, 5, 7]
    ph3 = [q[rolls] for q, gs in run if gs.step_count == 0 and gs.phase == 3]
    pp3 = gait.pps[3, rolls]
    if not stop:
        assert np.allclose(ph3[-1], pp3) and su.stops == []
    else:
        # the gauges of t go with the gait state of t - period: frozen at the setpoint of the touch
        frozen = ph3[touch]
        assert not np.allclose(ph3[touch - 1], frozen)
        # the right hip roll stops short of PP3 by the part of the PP2 -> PP3 way not yet gone (2/5 of it)
        pp2 = gait.pps[2, rolls]
        assert abs(np.degrees(pp2[2] - pp3[2])) > 15.0
        assert np.degrees(frozen[2] - pp3[2]) == pytest.approx(np.degrees(pp2[2] - pp3[2]) * (1 - (touch + 1) / n),
                                                               abs=0.01)
        for q in ph3[touch:]:
            assert np.allclose(q, frozen, atol=1e-12)            # and stays there for the rest of the phase
        assert su.stops == [{"step": 0, "pp": 3, "foot": "right", "index": touch,
                             "left_deg": pytest.approx(np.degrees(np.max(np.abs(pp3 - frozen))))}]
    # step 1: no touch before the PP, PP3 untrained (the prior restarts it from the level rolls): level again
    ph3_next = [q[rolls] for q, gs in run if gs.step_count == 1 and gs.phase == 3]
    assert len(ph3_next) == n and np.allclose(ph3_next[-1], pp3, atol=1e-12)


@pytest.mark.parametrize("restop,cap_deg", [(False, 1.0), (True, 90.0), (True, 1.0)])
def test_landing_restop_takes_back_a_kept_pps_stop_after_the_foot_ended_a_landing_in_the_air(restop, cap_deg):
    """At a trained (kept) landing PP an earlier step's stop stays in the PP; su_landing_restop undoes it."""
    gait, walker, su = _level_walker_and_su(su_landing_stop=True, su_landing_restop=restop,
                                            su_landing_restop_max_deg=cap_deg)
    n = gait.setpoints_per_phase
    touch, rolls = 150, [1, 3, 5, 7]
    # PP3 as after a round there (held, trained, released): the walker keeps its changes, the SU knows it
    walker._trained.add(3)
    walker._last_trained = 3
    su._released.add(3)

    def gauges(gs):
        # the right foot touches at setpoint 150 of phase 3 in steps 0 and 3, and ends step 1's landing in the air
        down = gs.phase == 3 and gs.setpoint_index >= touch and gs.step_count in (0, 3)
        left = 0.0 if gs.phase in (6, 7) else 50.0
        return [left, left, 10.0 if down else 0.0, 0.0]

    run = _walk_with_su(su, walker, gauges, 3 * 8 * n + 3 * n)     # steps 0-2, phases 1-3 of step 3
    ph3 = {k: [q[rolls] for q, gs in run if gs.step_count == k and gs.phase == 3] for k in range(4)}
    frozen, pp3 = ph3[0][touch], gait.pps[3, rolls]
    assert np.allclose(ph3[0][-1], frozen, atol=1e-12) and not np.allclose(frozen, pp3)
    # step 1 starts after a landing that ended on the ground: the kept PP3 ends where step 0's touch froze it
    assert np.allclose(ph3[1][-1], frozen, atol=1e-12)
    if not restop:
        # ... and so does every later step: the foot hovers where step 0's touch left it
        assert np.allclose(ph3[2][-1], frozen, atol=1e-12)
        assert [x["step"] for x in su.stops][:1] == [0]
    elif cap_deg < 10.0:
        # step 1's landing ended in the air: step 2 takes back at most cap_deg of the stop per joint
        moved = np.degrees(ph3[2][-1] - frozen)
        assert np.allclose(np.abs(moved), np.minimum(np.abs(np.degrees(pp3 - frozen)), cap_deg), atol=1e-9)
        assert np.all(moved * (pp3 - frozen) >= 0.0)          # towards the level PP3
    else:
        # step 1's landing ended in the air: step 2 takes the stop back, the foot comes down to the level PP3
        assert np.allclose(ph3[2][-1], pp3, atol=1e-12)
        # step 3 touches at the same setpoint as step 0: stopped again, at the same rolls
        assert np.allclose(ph3[3][touch], frozen, atol=1e-12) and np.allclose(ph3[3][-1], frozen, atol=1e-12)
        assert [x["step"] for x in su.stops] == [0, 3]


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan")])
def test_landing_restop_cap_must_be_positive(bad):
    with pytest.raises(ValueError, match="su_landing_restop_max_deg"):
        DriverConfig(mode="climb", su_landing_restop=True, su_landing_restop_max_deg=bad)


def test_landing_stop_leaves_a_late_touch_alone():
    gait, walker, su = _level_walker_and_su(su_landing_stop=True, su_landing_stop_until=0.9)
    n = gait.setpoints_per_phase

    def gauges(gs):
        down = gs.phase == 3 and gs.setpoint_index >= 230          # after 0.9 n: a level landing's touch
        left = 0.0 if gs.phase in (6, 7) else 50.0
        return [left, left, 10.0 if down else 0.0, 0.0]

    run = _walk_with_su(su, walker, gauges, 4 * n)
    ph3 = [q[[1, 3, 5, 7]] for q, gs in run if gs.phase == 3]
    assert su.stops == [] and np.allclose(ph3[-1], gait.pps[3, [1, 3, 5, 7]], atol=1e-12)


def test_landing_stop_needs_the_level_pps():
    with pytest.raises(ValueError, match="su_landing_stop"):
        SensorUnit(Recorder(), cfg(su_landing_stop=True), REF, DF_BAL, SWING)


def test_parallel_swing_sole_only_where_the_stance_ankle_turned_by_more_than_the_minimum():
    small = np.array([0.1, 0.0, math.radians(0.5), 0.0, 0.1, 0.0, 0.0, 0.0])   # a level landing's turn
    big = np.array([0.1, 0.0, math.radians(5.0), 0.0, 0.1, 0.0, 0.0, 0.0])     # a foot on a slope
    m = math.radians(2.0)
    # PP2 -> PP3: the left foot stays down, the right swings in between
    assert prior_correction(small, 2, 3, parallel_swing_sole=True)[6] == pytest.approx(math.radians(0.5))
    assert prior_correction(small, 2, 3, parallel_swing_sole=True, parallel_min=m)[6] == 0.0
    assert prior_correction(big, 2, 3, parallel_swing_sole=True, parallel_min=m)[6] == pytest.approx(
        math.radians(5.0))
    assert prior_correction(big, 2, 3, parallel_swing_sole=False, parallel_min=m)[6] == 0.0


def test_static_approach_judges_only_the_pps_before_the_held_one_in_step_0():
    """Static learning's approach: PP1 far off -> hold and train it; PP2 (the driver's) and step 1 never."""
    from sd2_learning.driver import LearningDriver
    c = cfg(mode="static", pp=2, static_approach_tolerance_xl=0.3)
    au = Recorder(dq_deg=0.1)
    su = SensorUnit(au, c, REF, DF_BAL, SWING, approach_until_pp=2)
    drv = LearningDriver(au, c, DF_BAL, SWING)
    drv.attach_sensor_unit(su)
    # phase 1 -> PP1 off by 0.25 (inside the approach tolerance 0.3, beyond the climb's 0.08): walk on
    for i in range(N):
        assert drv.on_tick(left_foot(DF_BAL[1] + 50.0), pos(1, i)).request == REQUEST_NONE
    assert su.checks[-1].pp == 1 and not su.checks[-1].off
    # PP1 off by 0.4: hold it
    res = [drv.on_tick(left_foot(DF_BAL[1] + 80.0), pos(1, i)) for i in range(N)]
    assert res[-1].request == REQUEST_HOLD and res[-1].request_pp == 1
    # held at PP1: the sensor unit trains it (PP1 is double support: the hip pair only), not the driver
    out = [drv.on_tick(left_foot(DF_BAL[1] + 80.0), pos(1, N - 1, holding=True)) for _ in range(6)]
    assert any(r.decision is not None for r in out) and au.calls[0][0] == 1 and drv.steps == 0
    su.state = "walk"
    # PP2 and PP3 far off: the approach ends before the held PP, and step 1 is never judged
    n_checks = len(su.checks)
    for ph, step in ((2, 0), (3, 0), (1, 1)):
        for i in range(N):
            assert drv.on_tick(left_foot(DF_BAL[ph % 8] + 80.0), pos(ph, i, step=step)).request == REQUEST_NONE
    assert len(su.checks) == n_checks
    # held at PP2: the driver's static round
    before = len(au.calls)
    for _ in range(c.settle_setpoints + 2):
        drv.on_tick(left_foot(DF_BAL[2] + 10.0), pos(2, N - 1, holding=True))
    assert len(au.calls) > before and au.calls[-1][0] == 2 and drv.steps >= 1


def effort_for(cop_mm, foot, load=F, a=0.804, b=0.344):
    """Return the 8 joint efforts with the stance foot's ankle roll reading lateral COP cop_mm (medial > 0)."""
    e = np.zeros(8)
    e[3 if foot == "left" else 7] = (a * load * cop_mm / 1000.0 + b) * (1.0 if foot == "left" else -1.0)
    return e


def test_lateral_reflex_turns_the_stance_roll_medially_out_of_the_band_and_is_silent_inside():
    c = cfg(su_lateral_reflex=True, su_lateral_lo_mm=5.0, su_lateral_hi_mm=30.0, su_lateral_window=2,
            su_lateral_dq_deg=0.1, su_lateral_max_deg=0.5)
    su = SensorUnit(Recorder(), c, REF, DF_BAL, SWING)
    g = left_foot(DF_BAL[2])               # the left foot carries F, the right (swing) foot nothing
    # inside the band (12 mm): silent
    assert all(su.on_tick(g, pos(2, i), effort_for(12.0, "left")).correction_pp == -1 for i in range(N))
    # the left stance foot's COP at 1 mm (towards its toe-heel line): the left ankle roll turns negative
    # (the body leans medially, PP1's weight shift onto the left foot is ankle roll +15 deg), up to the cap
    out = [su.on_tick(g, pos(2, i, step=1), effort_for(1.0, "left")) for i in range(N)]
    moved = [o for o in out if o.correction_pp == 2]
    assert all(np.count_nonzero(o.delta) == 1 and o.delta[3] != 0.0 for o in moved)
    assert su.lateral[-1]["turn_deg"] == pytest.approx(-0.5) and su.lateral[-1]["setpoints"] == 5
    # the setpoint the gait memory interpolates (start + (k+1)/n (PP - start)) moved by -0.1 deg per setpoint
    total = sum(o.delta[3] for o in moved)
    assert total * (N - 1) / N == pytest.approx(math.radians(-0.5))    # setpoint N-2, the last one it moves
    # phase 3, the same stance foot, back in the band: the phase-2 change is carried into PP3, nothing more
    first = su.on_tick(g, pos(3, 0, step=1), effort_for(12.0, "left"))
    assert first.correction_pp == 3 and first.delta[3] == pytest.approx(total)
    assert all(su.on_tick(g, pos(3, i, step=1), effort_for(12.0, "left")).correction_pp == -1 for i in range(1, N))
    # the right stance foot (phase 6), its COP medial beyond the band: the right ankle roll turns negative too
    # (mirrored: a lateral lean over the right foot is a negative right roll)
    r = [su.on_tick([0.0, 0.0, F / 2, F / 2], pos(6, i, step=1), effort_for(40.0, "right")) for i in range(N)]
    assert all(o.delta[7] != 0.0 and np.count_nonzero(o.delta) == 1 for o in r if o.correction_pp == 6)
    assert su.lateral[-1]["foot"] == "right" and su.lateral[-1]["turn_deg"] == pytest.approx(-0.5)
    # and laterally out of the band on the right foot (COP 0 mm): the right ankle roll turns positive
    r = [su.on_tick([0.0, 0.0, F / 2, F / 2], pos(6, i, step=2), effort_for(0.0, "right")) for i in range(N)]
    assert su.lateral[-1]["step"] == 2 and su.lateral[-1]["turn_deg"] == pytest.approx(0.5)


def test_lateral_reflex_hip_option_and_silence_with_the_swing_foot_down_or_the_reflex_off():
    c = dict(su_lateral_lo_mm=5.0, su_lateral_hi_mm=30.0, su_lateral_window=2, su_lateral_dq_deg=0.1)
    su = SensorUnit(Recorder(), cfg(su_lateral_reflex=True, su_lateral_joint="hip", **c), REF, DF_BAL, SWING)
    g = left_foot(DF_BAL[2])
    out = [su.on_tick(g, pos(2, i), effort_for(1.0, "left")) for i in range(N)]
    assert all(o.delta[1] != 0.0 and np.count_nonzero(o.delta) == 1 for o in out if o.correction_pp == 2)
    assert su.lateral[-1]["turn_deg"] < 0.0 and any(o.correction_pp == 2 for o in out)
    # the swing (right) foot carries 5 N: both feet down, the effort is no COP sensor -> silent
    down = [g[0], g[1], 2.5, 2.5]
    assert all(su.on_tick(down, pos(2, i, step=1), effort_for(1.0, "left")).correction_pp == -1 for i in range(N))
    # the reflex off (the default): silent, and no efforts needed
    off = SensorUnit(Recorder(), cfg(**c), REF, DF_BAL, SWING)
    assert all(off.on_tick(g, pos(2, i), effort_for(1.0, "left")).correction_pp == -1 for i in range(N))
    with pytest.raises(ValueError):
        DriverConfig(mode="climb", su_lateral_joint="knee")
    with pytest.raises(ValueError):
        DriverConfig(mode="climb", su_lateral_lo_mm=10.0, su_lateral_hi_mm=5.0)


def seat_inputs(toe, heel, third, foot, c):
    """Return (gauges of that foot, its ankle-roll effort) for true point loads, by the lever rule and the fit."""
    medial = c.su_seat_c0 + c.su_seat_co * (toe + heel) + c.su_seat_c3 * third
    s = c.su_seat_toe_share
    return (toe + s * third, heel + (1.0 - s) * third), (1.0 if foot == "left" else -1.0) * medial


def test_point_loads_invert_the_lever_rule_and_the_effort_fit():
    c = cfg(su_seat_reflex=True)
    su = SensorUnit(Recorder(), c, REF, DF_BAL, SWING)
    for foot in ("left", "right"):
        (toe_g, heel_g), e = seat_inputs(30.0, 0.0, 50.0, foot, c)
        assert su.point_loads(toe_g, heel_g, e, foot) == pytest.approx((30.0, 0.0, 50.0), abs=1e-9)
    # a seated foot (no third-point load) reads its gauges back
    (toe_g, heel_g), e = seat_inputs(30.0, 20.0, 0.0, "left", c)
    assert su.point_loads(toe_g, heel_g, e, "left") == pytest.approx((30.0, 20.0, 0.0), abs=1e-9)


def test_seat_reflex_rolls_the_foot_off_its_third_point_at_the_end_of_a_phase_into_double_support():
    c = cfg(su_seat_reflex=True, su_seat_from=0.5, su_seat_window=2, su_seat_dq_deg=0.1, su_seat_max_deg=0.15)
    su = SensorUnit(Recorder(), c, REF, DF_BAL, SWING)
    (lt, lh), el = seat_inputs(40.0, 40.0, 0.0, "left", c)      # the front foot on toe and heel
    (rt, rh), er = seat_inputs(30.0, 0.0, 50.0, "right", c)     # the rear foot on toe and third point
    g, e = [lt, lh, rt, rh], np.zeros(8)
    e[3], e[7] = el, er
    out = [su.on_tick(g, pos(8, i), e) for i in range(N - 2)]
    moved = [(i, o) for i, o in enumerate(out) if o.correction_pp == 0]
    # from half the phase on, once the window is full (setpoint 6): the right ankle roll only, against its
    # effort (outward), 0.1 deg at the next setpoint (the gait memory interpolates (k+1)/n of the PP's change)
    assert [i for i, _ in moved] == [6]                         # the second 0.1 deg would pass the 0.15 cap
    i, o = moved[0]
    assert np.count_nonzero(o.delta) == 1 and o.delta[7] == pytest.approx(math.radians(0.1) * N / (i + 2))
    assert su.seats == [{"step": 0, "phase": 8, "foot": "right", "index": 6, "toe_n": pytest.approx(30.0),
                         "heel_n": pytest.approx(0.0), "third_n": pytest.approx(50.0), "turn_deg": pytest.approx(0.1),
                         "setpoints": 1}]
    # a phase that shifts the weight onto one foot (1), or both feet seated: silent
    assert all(su.on_tick(g, pos(1, i, step=1), e).correction_pp == -1 for i in range(N - 2))
    (rt, rh), e[7] = seat_inputs(30.0, 20.0, 0.0, "right", c)
    assert all(su.on_tick([lt, lh, rt, rh], pos(4, i, step=1), e).correction_pp == -1 for i in range(N - 2))
    # off: silent
    off = SensorUnit(Recorder(), cfg(su_seat_reflex=False), REF, DF_BAL, SWING)
    e[7] = er
    assert all(off.on_tick(g, pos(8, i), e).correction_pp == -1 for i in range(N - 2))
    for bad in (dict(su_seat_window=0), dict(su_seat_from=1.0), dict(su_seat_dq_deg=0.0),
                dict(su_seat_toe_share=1.5), dict(su_seat_c3=-0.01), dict(su_seat_c0=math.nan)):
        with pytest.raises(ValueError):
            cfg(**bad)
