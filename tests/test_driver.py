"""The learning driver, the gait sequencer and the run monitor, on hand-made inputs.

The driver decides when the adaptive unit trains; the sequencer walks and
holds a PP.
"""
import numpy as np
import pytest

from sd2_bringup.monitor import RunMonitor
from sd2_control.gait import Gait, GaitLibrary, GaitStateData, GaitWalker, WalkerConfig
from sd2_learning.adaptive_unit import AdaptiveUnit, AUParams
from sd2_learning.driver import DriverConfig, LearningDriver

N = 10   # setpoints per phase in these tests


def gs(pp, phase, index, holding=False, step=0):
    return GaitStateData(pp=pp, phase=phase, setpoint_index=index, setpoints_per_phase=N,
                         step_count=step, gait_id="level", learned=False, gait_slope_deg=0.0,
                         holding=holding)


def forces(df):
    """Gauges [lt, lh, rt, rh] with heel - toe = df on the left foot."""
    return [50.0 - df / 2, 50.0 + df / 2, 0.0, 0.0]


class Recorder(AdaptiveUnit):
    def __init__(self):
        super().__init__(AUParams(), seed=1)
        self.calls = []

    def step(self, df, df_bal, pp, disabled=()):
        self.calls.append((df, df_bal, pp, tuple(sorted(disabled))))
        return super().step(df, df_bal, pp, disabled)


def test_static_waits_for_the_hold_and_the_settling_then_trains_every_k():
    au = Recorder()
    d = LearningDriver(au, DriverConfig(mode="static", pp=2, settle_setpoints=3, train_every=4,
                                        df_window=2), df_bal=[0.0] * 8)
    assert d.on_tick(forces(30), gs(2, 2, 5)).decision is None           # walking: no training
    results = [d.on_tick(forces(float(k)), gs(2, 2, N - 1, holding=True)) for k in range(1, 16)]
    trained = [i for i, r in enumerate(results) if r.decision is not None]
    assert trained == [6, 10, 14]                         # after 3 settling ticks, every 4th
    assert [c[0] for c in au.calls] == [6.5, 10.5, 14.5]  # mean df of the last 2 setpoints
    assert all(c[3] == (3,) for c in au.calls)            # swing (right) ankle disabled at PP2


def test_static_round_ends_on_convergence_paper_rule():
    au = AdaptiveUnit(AUParams(), seed=0)
    d = LearningDriver(au, DriverConfig(mode="static", pp=2, settle_setpoints=0, train_every=1,
                                        df_window=1, converge_rule="paper"), df_bal=[0.0] * 8)
    r = d.on_tick(forces(0.2), gs(2, 2, N - 1, holding=True))   # |df - df_bal| < eps = 1 N
    assert r.done and d.converged and r.decision.converged and r.correction_pp == -1
    assert r.round_converged and d.first_within_eps_step == 1
    assert d.on_tick(forces(20.0), gs(2, 2, N - 1, holding=True)).decision is None


def test_static_window_rule_is_not_ended_by_one_lucky_reading():
    # default rule 'window' (10 steps): a reading within eps between readings 3 N off makes no change
    # (the AU's STEP 2) but does not end the round; ten readings whose mean error is within eps do.
    au = AdaptiveUnit(AUParams(), seed=0)
    d = LearningDriver(au, DriverConfig(mode="static", pp=2, settle_setpoints=0, train_every=1,
                                        df_window=1), df_bal=[0.0] * 8)
    assert d.config.converge_rule == "window" and d.config.converge_window == 10
    held = gs(2, 2, N - 1, holding=True)
    r = d.on_tick(forces(3.0), held)
    r = d.on_tick(forces(0.2), held)                        # lucky: STEP 2 holds, the paper's rule would stop
    assert r.decision.converged and r.decision.joint == 0 and not r.done and d.first_within_eps_step == 2
    for df in (3.0, 2.5, 1.5, 0.5, -0.5, 0.4, -0.3, 0.2):    # 10 steps: mean df error -1.05 N, still off
        r = d.on_tick(forces(df), held)
        assert not r.done
    r = d.on_tick(forces(-0.5), held)                       # last 10 from 0.2 on: mean error -0.70 N
    assert r.done and d.converged and r.round_converged and d.steps == 11
    assert not r.decision.converged or abs(r.decision.df_error) < 1.0


def test_static_window_rule_caps_at_max_training_steps_not_converged():
    au = AdaptiveUnit(AUParams(), seed=0)
    d = LearningDriver(au, DriverConfig(mode="static", pp=2, settle_setpoints=0, train_every=1, df_window=1,
                                        max_training_steps=5), df_bal=[0.0] * 8)
    held = gs(2, 2, N - 1, holding=True)
    res = [d.on_tick(forces(df), held) for df in (0.1, 0.2, 0.1, 0.3, 0.2)]   # all within eps, window of 10 unfilled
    assert [r.done for r in res] == [False] * 4 + [True]
    assert not d.converged and not res[-1].round_converged and d.first_within_eps_step == 1


def test_the_sensor_unit_judges_a_climb_round_with_the_convergence_rule():
    # one piece of code: SensorUnit._converged is driver.ConvergenceRule's verdict on the same steps
    from types import SimpleNamespace
    from sd2_learning.driver import ConvergenceRule
    from sd2_learning.sensor_unit import SensorUnit
    rng = np.random.default_rng(3)
    errors = list(rng.normal(0.0, 1.5, 200) + np.linspace(6.0, 0.0, 200))
    first = {}
    for rule in ("window", "paper"):
        cr = ConvergenceRule(rule, 10, 1.0)
        su = SensorUnit(SimpleNamespace(params=SimpleNamespace(eps_n=1.0)),
                        DriverConfig(mode="climb", su_converge_rule=rule, su_converge_window=10, su_landing_stop=False,
                                     su_landing_band=False),
                        [1.0] * 8, [0.0] * 8, ["none"] * 8)
        a = [cr.update(e, abs(e) < 1.0) for e in errors]
        b = [su._converged(SimpleNamespace(df_error=e, converged=abs(e) < 1.0)) for e in errors]
        assert a == b and any(a)
        first[rule] = a.index(True)
    assert first["paper"] < first["window"]      # one lucky reading ends the paper's round early


def test_pseudo_dynamic_first_half_only_and_which_neurons():
    au = Recorder()
    trace = np.arange(8 * N, dtype=float).reshape(8, N)
    d = LearningDriver(au, DriverConfig(mode="pseudo_dynamic", train_every=2, df_window=2,
                                        df_bal_source="trace"), df_bal=[0.0] * 8, df_bal_trace=trace)
    for phase in (1, 2):
        for i in range(N):
            prev = gs(phase % 8, phase, i)
            d.on_tick(forces(5.0), prev)
    # training only where the next setpoint index is < N // 2 and a multiple of train_every
    pps = [c[2] for c in au.calls]
    disabled = {c[2]: c[3] for c in au.calls}
    assert set(pps) <= {1, 2, 3}
    assert disabled[1] == (2, 3)          # PP1: both feet down -> hip pair only
    assert disabled[2] == (3,)            # PP2: single support on the left, right ankle off
    # the reference is the level trace at the setpoints averaged
    first = au.calls[0]
    assert first[1] == pytest.approx(np.mean(trace[0, 0:2]))


def test_pseudo_dynamic_round_reward_one_step_per_phase_on_the_window_mean():
    # pd_reward 'round': per phase one training step, as setpoint h-1 is next, on the mean df of
    # the readings of setpoints 0..h-2 against the level trace's mean over the same setpoints;
    # the unit keeps df_old per PP, so round 2's step at PP2 rewards round 1's change there.
    au = Recorder()
    au.params.memory_per_pp = True
    au.params.dq_deg = 1.0
    trace = np.arange(8 * N, dtype=float).reshape(8, N)
    d = LearningDriver(au, DriverConfig(mode="pseudo_dynamic", pd_reward="round", pd_ankles=False,
                                        df_bal_source="trace"), df_bal=[0.0] * 8, df_bal_trace=trace)
    h = N // 2
    decisions = []
    for rnd, df in ((0, 300.0), (1, 290.0)):
        for phase in range(1, 9):
            for i in range(-1, N - 1):      # gs_prev: the setpoint before; i = -1 is the previous phase's last
                prev = gs(phase % 8, phase, i) if i >= 0 else gs((phase - 1) % 8, (phase - 2) % 8 + 1, N - 1)
                r = d.on_tick(forces(df + i), prev)
                if r.decision is not None:
                    decisions.append((rnd, phase, i, r.decision))
    assert [(rnd, ph, i) for rnd, ph, i, _ in decisions] == [(r, ph, h - 2) for r in (0, 1) for ph in range(1, 9)]
    first = au.calls[0]
    assert first[0] == pytest.approx(300.0 + np.mean(np.arange(0, h - 1)))    # readings of setpoints 0..h-2
    assert first[1] == pytest.approx(np.mean(trace[0, 0:h - 1]))
    assert all(c[3] == (2, 3) for c in au.calls)                               # pd_ankles False: hip pair only
    r1 = [dec for rnd, _, _, dec in decisions if rnd == 0]
    r2 = [dec for rnd, _, _, dec in decisions if rnd == 1]
    assert not any(dec.updated for dec in r1)
    assert all(dec.updated for dec in r2)
    # z = the same PP's error one round earlier minus now: df fell by 10 N, error = df_bal - df rose by 10 N
    assert all(dec.z == pytest.approx(-10.0) for dec in r2)


def test_sequencer_holds_the_pp_once_reached_and_from_start():
    pps = np.zeros((8, 8))
    for k in range(8):
        pps[k, 0] = 0.01 * k
    g = Gait(name="level", pps=pps, setpoints_per_phase=N)
    seq = GaitWalker(GaitLibrary(g), WalkerConfig(hold_pp=2))
    out = [seq.tick() for _ in range(4 * N)]
    held = [s for _, s in out if s.holding]
    assert held and all(s.pp == 2 for s in held)
    assert out[2 * N - 1][1].phase == 2 and not out[2 * N - 1][1].holding     # PP2 emitted walking
    assert all(q[0] == pytest.approx(0.02) for q, s in out[2 * N:])
    seq2 = GaitWalker(GaitLibrary(g), WalkerConfig(hold_pp=5, hold_from_start=True))
    q, s = seq2.tick()
    assert s.holding and s.pp == 5 and q[0] == pytest.approx(0.05)


def test_monitor_x_over_l_by_pp_and_steps():
    m = RunMonitor(setpoints_per_phase=N)
    # all load on the left toe in phase 2 -> eq. (1) gives 1.5; equal left toe/heel in phase 1 -> 1.0
    for i in range(N):
        m.on_tick(0.0, [10.0, 10.0, 0.0, 0.0], gs(1, 1, i))
        m.on_tick(0.0, [20.0, 0.0, 0.0, 0.0], gs(2, 2, i))
    xl = m.cog_x_over_l_by_pp()
    assert xl[1] == pytest.approx(1.0) and xl[2] == pytest.approx(1.5) and xl[0] is None
    m.on_tick(1.0, [10, 10, 10, 10], gs(0, 8, N - 1, step=1), fell=True, fall_reason="test")
    s = m.summary()
    assert s["steps_completed"] == 1 and s["fell"] and s["fall_reason"] == "test"


def test_tick_pairer_waits_for_the_gait_state_of_t_minus_period():
    from sd2_common.ticks import TickPairer
    P = 28
    tp = TickPairer()
    assert tp.add_forces(0, "f0")
    assert [x for x in tp.ready()] == [(0, "f0", None)]        # the first tick: no gait state
    assert not tp.add_forces(0, "again")                       # a re-sent stamp is ignored
    assert tp.add_forces(28, "f1") and list(tp.ready()) == []   # waits for the state of t=0
    tp.add_state(0, "g0", P)
    tp.add_state(28, "g1", P)                                   # arrives early: not used for t=28
    assert list(tp.ready()) == [(28, "f1", "g0")]
    tp.add_forces(84, "f3")
    tp.add_forces(56, "f2")
    assert list(tp.ready()) == [(56, "f2", "g1")]               # 84 waits for the state of 56
    tp.add_state(56, "g2", P)
    assert list(tp.ready()) == [(84, "f3", "g2")]
    tp.reset()                                                  # a new sim continues the clock
    tp.add_forces(1000, "h0")
    assert list(tp.ready()) == [(1000, "h0", None)]


def test_tick_pairer_hands_out_a_tick_whose_gait_state_was_lost():
    """A state published before the subscriber matched never comes: a later one proves it; do not wait forever."""
    from sd2_common.ticks import TickPairer
    P = 28
    tp = TickPairer()
    tp.add_forces(0, "f0")
    assert list(tp.ready()) == [(0, "f0", None)]
    tp.add_forces(28, "f1")
    assert list(tp.ready()) == []                 # the state of t=0 may still come
    tp.add_state(28, "g1", P)                     # ... but the state of t=28 came first: t=0's was lost
    assert list(tp.ready()) == [(28, "f1", None)]
    tp.add_forces(56, "f2")
    assert list(tp.ready()) == [(56, "f2", "g1")]  # paired again from here on


def _fake_decision(step, converged=False):
    from types import SimpleNamespace
    return SimpleNamespace(round=1, pp=2, joint=0 if converged else 1, direction=0 if converged else -1,
                           df=0.0, df_bal=0.0, z=0.0, converged=converged, joint_change=np.zeros(8),
                           w=np.zeros(3), training_step=step)


@pytest.mark.parametrize("au_state_late", [False, True])
def test_monitor_round_end_x_over_l_is_the_mean_over_1s_held_after_the_round(au_state_late):
    # X/L of the converging reading is 1.2; the 36 held setpoints after it read 1.0 and 1.1 in turn:
    # the round's end X/L is their mean (1.05), whether the AU's last state comes before the ticks after
    # it or (the graph under load) 5 ticks late.
    from sd2_bringup.monitor import POST_ROUND_SETPOINTS
    from sd2_control.cog import cog_x_over_l_pp
    assert POST_ROUND_SETPOINTS == 36
    m = RunMonitor(setpoints_per_phase=N)
    m.start_round(1, 2, 0.0)
    held = gs(2, 2, N - 1, holding=True)

    def gauges_for(xl):      # left foot alone at PP2 (phase 2): toe at 1.5 L, heel at 0.5 L (eq. 1)
        g = [100.0 * (xl - 0.5), 100.0 * (1.5 - xl), 0.0, 0.0]
        assert cog_x_over_l_pp(g, 2) == pytest.approx(xl)
        return g
    g12, g10, g11 = gauges_for(1.2), gauges_for(1.0), gauges_for(1.1)
    m.on_tick(0.0, g12, held)
    m.on_training_step(0.0, g12, 2, _fake_decision(1))
    m.on_tick(0.028, g12, held)
    after = [g10 if k % 2 == 0 else g11 for k in range(POST_ROUND_SETPOINTS + 10)]
    t_end = 0.028
    if not au_state_late:
        m.on_training_step(t_end, g12, 2, _fake_decision(2, True), converged=True, round_over=True)
        assert m.post_round_pending()
    for k, g in enumerate(after):
        m.on_tick(t_end + 0.028 * (k + 1), g, held)
        if au_state_late and k == 4:
            m.on_training_step(t_end, g12, 2, _fake_decision(2, True), converged=True, round_over=True)
        if k == POST_ROUND_SETPOINTS - 2:
            assert m.post_round_pending()
    assert not m.post_round_pending()
    r = m.summary()["rounds"][0]
    assert r["cog_x_over_l_end"] == pytest.approx(1.2)          # the single converging reading
    assert r["cog_x_over_l_after"] == pytest.approx(1.05)       # mean over the 36 setpoints after
    assert r["cog_x_over_l_after_sd"] == pytest.approx(0.05)
    assert r["converged"] and r["training_steps"] == 2


def test_monitor_round_end_x_over_l_is_none_when_the_pp_is_released():
    m = RunMonitor(setpoints_per_phase=N)
    m.start_round(1, 2, 0.0)
    g = [40.0, 60.0, 0.0, 0.0]
    m.on_tick(0.0, g, gs(2, 2, N - 1, holding=True))
    m.on_training_step(0.0, g, 2, _fake_decision(1, True), converged=True, round_over=True)
    for k in range(5):
        m.on_tick(0.028 * (k + 1), g, gs(2, 2, N - 1, holding=True))
    m.on_tick(0.2, g, gs(3, 3, 0))                      # released (a climb walks on)
    assert not m.post_round_pending()
    assert m.summary()["rounds"][0]["cog_x_over_l_after"] is None


def test_batch_static_round_runs_1s_on_and_the_paper_rule_stops_at_the_first_reading_within_eps(tmp_path):
    # A static round on level ground (df near df_bal from the start): under the window rule the round
    # ends when 10 steps average within eps, then the PP is held 36 setpoints more for the end X/L;
    # under the paper's rule the same run stops at its first reading within eps.
    from sd2_bringup.batch import run_scenario
    from sd2_bringup.monitor import POST_ROUND_SETPOINTS
    from sd2_bringup.scenarios import episodes, scenario_args

    def run(rule):
        a = scenario_args("static", slope=0.0, pp=2, rounds=1, seed=3)
        (tmp_path / rule).mkdir()
        eps = list(episodes(a, tmp_path / rule))
        eps[0].params["adaptive_unit"]["converge_rule"] = rule
        res = run_scenario(eps)[0]
        return res.summary, res.monitor.training_trace, res.stop_reason
    s, tr, why = run("window")
    r = s["rounds"][0]
    assert why == "converged" and r["converged"] and not s["fell"]
    assert r["training_steps"] >= 10 and len(tr) == r["training_steps"]
    assert s["sim_time_s"] - r["sim_time_end_s"] == pytest.approx(POST_ROUND_SETPOINTS * 0.028, abs=1e-6)
    assert abs(r["cog_x_over_l_after"] - r["cog_x_over_l_end"]) < 0.05 and 0 < r["cog_x_over_l_after_sd"] < 0.05
    errs = [t["df_bal"] - t["df"] for t in tr]
    assert abs(np.mean(errs[-10:])) < 1.0
    first = next(i + 1 for i, e in enumerate(errs) if abs(e) < 1.0)
    sp, trp, _ = run("paper")
    assert sp["rounds"][0]["training_steps"] == first <= r["training_steps"]
    assert [t["df"] for t in trp] == [t["df"] for t in tr[:first]]     # the same run up to there
