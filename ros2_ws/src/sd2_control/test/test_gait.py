"""Gait interpolation, the gait library (storage) and the walker (walk, hold, corrections)."""
import json
import math

import numpy as np
import pytest

from sd2_common.robot import JOINT_NAMES
from sd2_control.gait import Gait, GaitLibrary, GaitWalker, WalkerConfig, mirror_pp

N = 250


def made_up_pps(seed: int = 7) -> np.ndarray:
    # Made-up PPs (the real ones are designed on the MuJoCo model).
    rng = np.random.Generator(np.random.PCG64(seed))
    return rng.uniform(-0.3, 0.3, (8, 8))


def level_gait(**kw) -> Gait:
    return Gait(name="level", pps=made_up_pps(), slope_deg=0.0, **kw)


def walker(gait: Gait, **kw) -> GaitWalker:
    return GaitWalker(GaitLibrary(gait, **kw))


def walk_to(mem: GaitWalker, phase: int, index: int):
    """Advance until the next setpoint to be emitted is (phase, index)."""
    while not (mem.phase == phase and mem.setpoint_index == index):
        mem.advance()


# -- Gait ---------------------------------------------------------------------
def test_interpolation_exact_at_phase_ends_and_linear_between():
    g = level_gait()
    for phase in range(1, 9):
        start, end = g.pps[phase - 1], g.pps[phase % 8]
        np.testing.assert_array_equal(g.setpoint(phase, N - 1), end)  # bit exact
        qs = np.array([g.setpoint(phase, i) for i in range(N)])
        np.testing.assert_allclose(qs[0], start + (end - start) / N, rtol=0, atol=1e-15)
        steps = np.diff(qs, axis=0)
        np.testing.assert_allclose(steps, np.broadcast_to((end - start) / N, steps.shape), rtol=0, atol=1e-14)
    # Phase 1 starts from PP0, phase 8 ends on PP0.
    np.testing.assert_array_equal(g.setpoint(8, N - 1), g.pps[0])
    with pytest.raises(ValueError):
        g.setpoint(0, 0)
    with pytest.raises(ValueError):
        g.setpoint(1, N)


def test_mirror_pp_and_from_half():
    q = np.array([0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8])
    np.testing.assert_array_equal(mirror_pp(q), [0.5, -0.6, 0.7, -0.8, 0.1, -0.2, 0.3, -0.4])
    np.testing.assert_array_equal(mirror_pp(mirror_pp(q)), q)
    half = made_up_pps()[:4]
    g = Gait.from_half("level", half)
    np.testing.assert_array_equal(g.pps[:4], half)
    for k in range(4):
        np.testing.assert_array_equal(g.pps[4 + k], mirror_pp(half[k]))


@pytest.mark.parametrize(
    "kwargs",
    [
        {"pps": np.zeros((8, 7))},
        {"pps": np.full((8, 8), math.nan)},
        {"name": ""},
        {"setpoints_per_phase": 1},
        {"setpoints_per_phase": 2.5},
        {"slope_deg": math.inf},
        {"df_bal": np.zeros(7)},
        {"df_bal": np.full(8, math.inf)},
        {"swing_leg": ("none",) * 7},
        {"swing_leg": ("none",) * 7 + ("both",)},
        {"df_bal_trace": np.zeros((8, 249))},
        {"df_bal_trace": np.full((8, 250), math.inf)},
        {"landing_df_level": np.zeros((8, 250))},                                   # without its spread
        {"landing_df_level": np.zeros((8, 250)), "landing_df_spread": np.zeros((8, 249))},
    ],
)
def test_gait_validation(kwargs):
    args = {"name": "g", "pps": np.zeros((8, 8))}
    args.update(kwargs)
    with pytest.raises(ValueError):
        Gait(**args)


def test_gait_dict_round_trip_and_degrees_view():
    g = level_gait(df_bal=np.array([1.0, math.nan, 3, 4, 5, 6, 7, 8]), notes="made up")
    d = g.to_dict()
    assert d["joint_names"] == list(JOINT_NAMES)
    np.testing.assert_allclose(d["pps_deg"], np.degrees(g.pps))
    assert d["df_bal_n"][1] is None
    assert Gait.from_dict(json.loads(json.dumps(d))).equals(g)
    # A hand-written file in degrees only.
    only_deg = {"name": "x", "pps_deg": (np.ones((8, 8)) * 10.0).tolist()}
    np.testing.assert_allclose(Gait.from_dict(only_deg).pps, np.radians(10.0))
    d["pps_deg"][0][0] += 1.0
    with pytest.raises(ValueError, match="disagree"):
        Gait.from_dict(d)


def test_df_bal_trace_round_trip_yaml_and_memory(tmp_path):
    trace = np.random.Generator(np.random.PCG64(3)).normal(0.0, 20.0, (8, N))
    trace[2, 7] = math.nan                      # a setpoint not recorded
    g = level_gait(df_bal_trace=trace)
    assert level_gait().df_bal_trace is None and level_gait().to_dict()["df_bal_trace_n"] is None
    d = g.to_dict()
    assert d["df_bal_trace_n"][2][7] is None and len(d["df_bal_trace_n"]) == 8
    back = Gait.from_dict(json.loads(json.dumps(d)))
    assert back.equals(g)
    np.testing.assert_array_equal(back.df_bal_trace[0], trace[0])
    assert math.isnan(back.df_bal_trace[2, 7])
    path = tmp_path / "mem.yaml"
    GaitLibrary(g).save(path)
    loaded = GaitLibrary.load(path).level_gait.df_bal_trace
    np.testing.assert_array_equal(loaded[np.isfinite(trace)], trace[np.isfinite(trace)])
    bad = dict(d, df_bal_trace_n=d["df_bal_trace_n"][:7])
    with pytest.raises(ValueError, match="df_bal_trace"):
        Gait.from_dict(bad)


def test_landing_band_round_trip_with_unrecorded_phases(tmp_path):
    mean, spread = np.full((8, N), math.nan), np.full((8, N), math.nan)
    mean[[2, 3, 6, 7]] = np.arange(4 * N, dtype=float).reshape(4, N)       # phases 3, 4, 7, 8
    spread[[2, 3, 6, 7]] = 1.5
    g = level_gait(landing_df_level=mean, landing_df_spread=spread)
    d = g.to_dict()
    assert d["landing_df_level_n"][0] is None and len(d["landing_df_level_n"][2]) == N   # an all-NaN row: null
    assert "landing_df_level_n" not in level_gait().to_dict()
    path = tmp_path / "mem.yaml"
    GaitLibrary(g).save(path)
    back = GaitLibrary.load(path).level_gait
    assert back.equals(g)
    np.testing.assert_array_equal(back.landing_df_level[3], mean[3])
    assert np.all(np.isnan(back.landing_df_spread[[0, 1, 4, 5]]))


# -- walking ---------------------------------------------------------------------
def test_walk_2000_setpoints_per_step_and_step_count():
    mem = walker(level_gait())
    g = mem.library.level_gait
    seen_ends = []
    for k in range(2 * 8 * N):
        q, st = mem.advance()
        assert st.phase == (k // N) % 8 + 1 and st.setpoint_index == k % N
        assert st.pp == st.phase % 8 and not st.holding and st.gait_id == "level"
        np.testing.assert_array_equal(q, g.setpoint(st.phase, st.setpoint_index))
        if st.setpoint_index == N - 1:
            seen_ends.append((st.phase, st.step_count))
        if k == 1998:
            assert st.step_count == 0
        if k == 1999:
            assert st.step_count == 1 and st.phase == 8
    assert mem.step_count == 2 and mem.phase == 1 and mem.setpoint_index == 0
    assert [c for _, c in seen_ends] == [0] * 7 + [1] + [1] * 7 + [2]


def test_hold_and_release():
    mem = walker(level_gait())
    g = mem.library.level_gait
    walk_to(mem, 3, 0)  # PP2 just reached
    mem.hold(2)
    for _ in range(5):
        q, st = mem.advance()
        np.testing.assert_array_equal(q, g.pps[2])
        assert st.holding and st.pp == 2 and st.phase == 2 and st.setpoint_index == N - 1
    assert mem.phase == 3 and mem.setpoint_index == 0  # the walk did not move
    mem.release()
    q, st = mem.advance()
    assert (st.phase, st.setpoint_index, st.holding) == (3, 0, False)
    np.testing.assert_array_equal(q, g.setpoint(3, 0))


def test_static_correction_moves_held_setpoint_by_delta():
    mem = walker(level_gait())
    walk_to(mem, 3, 0)
    mem.hold(2)
    q0, _ = mem.advance()
    delta = np.array([0.015, 0, 0, 0, 0.015, 0, 0, 0])
    assert mem.apply_correction(2, delta, "static")
    q1, _ = mem.advance()
    np.testing.assert_array_equal(q1, q0 + delta)
    assert mem.apply_correction(2, -2 * delta, "static")
    np.testing.assert_allclose(mem.advance()[0], q0 - delta, rtol=0, atol=1e-15)
    # wrong PP, or not holding: rejected and counted
    assert not mem.apply_correction(3, delta, "static")
    mem.release()
    assert not mem.apply_correction(2, delta, "static")
    assert mem.counts.rejected["static_not_holding_this_pp"] == 2 and mem.counts.accepted == 2
    # the stored level gait is untouched (working copy)
    np.testing.assert_array_equal(mem.library.level_gait.pps[2], made_up_pps()[2])
    # after release the walk continues from the corrected, held posture
    q, st = mem.advance()
    np.testing.assert_allclose(q, (1 - 1 / N) * (q0 - delta) + (1 / N) * mem.current_gait.pps[3], atol=1e-15)


def test_pseudo_dynamic_offset_applied_faded_and_stored():
    mem = walker(level_gait())
    g = mem.library.level_gait
    walk_to(mem, 2, 0)  # phase 2 moves towards PP2
    d1 = np.array([0.02, 0, 0, 0, 0.02, 0, 0, 0])
    d2 = np.array([0, 0, -0.02, 0, 0, 0, 0, 0])
    assert mem.apply_correction(2, d1, "pseudo_dynamic")
    q, st = mem.advance()
    np.testing.assert_allclose(q, g.setpoint(2, 0) + d1, rtol=0, atol=1e-15)
    walk_to(mem, 2, 124)  # last index of the first half
    assert mem.apply_correction(2, d2, "pseudo_dynamic")
    D = d1 + d2
    q, _ = mem.advance()
    np.testing.assert_allclose(q, g.setpoint(2, 124) + D, rtol=0, atol=1e-15)
    # second half: rejected, and D fades linearly to exactly zero
    assert not mem.apply_correction(2, d1, "pseudo_dynamic")
    assert mem.counts.rejected["pseudo_dynamic_second_half"] == 1
    fades = []
    for i in range(125, N):
        q, st = mem.advance()
        assert st.setpoint_index == i
        fades.append((q - g.setpoint(2, i))[0] / D[0])
    np.testing.assert_allclose(fades, 1 - np.arange(1, 126) / 125, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(q, g.pps[2])  # end of phase 2: exactly the old PP2
    # stored into PP2 of the working copy; the walk continues smoothly from the old PP2
    np.testing.assert_allclose(mem.current_gait.pps[2], g.pps[2] + D, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(mem.offset, np.zeros(8))
    q, _ = mem.advance()
    np.testing.assert_allclose(q, g.setpoint(3, 0), rtol=0, atol=1e-15)
    # next round: phase 2 ends on the corrected PP2
    walk_to(mem, 2, N - 1)
    q, st = mem.advance()
    assert st.step_count == 1
    np.testing.assert_allclose(q, g.pps[2] + D, rtol=0, atol=1e-15)
    # a correction for another PP, or while holding: rejected
    walk_to(mem, 4, 0)
    assert not mem.apply_correction(2, d1, "pseudo_dynamic")
    mem.hold(3)
    assert not mem.apply_correction(3, d1, "pseudo_dynamic")
    assert mem.counts.rejected["pseudo_dynamic_wrong_pp"] == 1
    assert mem.counts.rejected["pseudo_dynamic_while_holding"] == 1


def test_trajectory_continuous_with_pseudo_dynamic_corrections():
    # Random first-half corrections on every setpoint for 3 rounds: the only jumps
    # between consecutive setpoints are one interpolation step plus one correction
    # (|delta| <= 1e-3) plus a fade step; storing D into the PP adds no jump.
    mem = walker(level_gait())
    rng = np.random.Generator(np.random.PCG64(11))
    pps = made_up_pps()
    plain = np.abs(np.diff(np.vstack([pps, pps[:1]]), axis=0)).max() / N
    prev = mem.advance()[0]
    worst, max_offset = 0.0, 0.0
    for _ in range(3 * 8 * N):
        if mem.setpoint_index < N // 2:
            assert mem.apply_correction(mem.phase % 8, rng.uniform(-1e-3, 1e-3, 8), "pseudo_dynamic")
        max_offset = max(max_offset, np.abs(mem.offset).max())
        q, _ = mem.advance()
        worst = max(worst, np.abs(q - prev).max())
        prev = q
    assert mem.counts.accepted == 3 * 8 * 125
    assert max_offset > 5e-3  # offsets much larger than the allowed jump did build up
    assert worst < plain + 1.2e-3


def test_hold_blend_holds_last_rounds_correction_over_the_learning_window():
    # pd_store hold_blend: D of phase 2 goes into C_2, which next round is added in full over
    # the whole first half of phase 2 (the learning window) and blended into C_3 over the
    # second half; under 'pp' the same D reaches the window with weight (i+1)/n < 1/2.
    mem = GaitWalker(GaitLibrary(level_gait()), WalkerConfig(pd_store="hold_blend"))
    g = mem.library.level_gait
    d2 = np.array([0.02, 0, 0, 0, 0.02, 0, 0, 0])
    d3 = np.array([-0.03, 0, 0, 0, -0.03, 0, 0, 0])
    da = np.array([0, 0, -0.01, 0, 0, 0, 0, 0])      # an ankle change: into PP2, as under 'pp'
    walk_to(mem, 2, 5)
    assert mem.apply_correction(2, da, "pseudo_dynamic")
    walk_to(mem, 2, 10)
    assert mem.apply_correction(2, d2, "pseudo_dynamic")
    walk_to(mem, 3, 0)
    np.testing.assert_allclose(mem.pd_corrections[2], d2, rtol=0, atol=0)
    np.testing.assert_allclose(mem.current_gait.pps[2], g.pps[2] + da, rtol=0, atol=1e-15)  # hips not in the PP
    np.testing.assert_array_equal(np.delete(mem.current_gait.pps, 2, 0), np.delete(g.pps, 2, 0))
    g = mem.current_gait
    assert mem.apply_correction(3, d3, "pseudo_dynamic")
    walk_to(mem, 1, 0)      # next round
    walk_to(mem, 2, 0)
    for i in range(N):
        q, st = mem.advance()
        assert (st.phase, st.setpoint_index) == (2, i)
        if i < N // 2:
            want = g.setpoint(2, i) + d2
        else:
            b = (i - N // 2 + 1) / (N - N // 2)
            want = g.setpoint(2, i) + (1 - b) * d2 + b * d3
        np.testing.assert_allclose(q, want, rtol=0, atol=1e-15)
    np.testing.assert_allclose(q, g.pps[2] + d3, rtol=0, atol=1e-15)   # PP2 reached with C_3
    q, _ = mem.advance()
    np.testing.assert_allclose(q, g.setpoint(3, 0) + d3, rtol=0, atol=1e-15)
    # store_learned bakes the corrections into the PPs reached: PP k + C_{k+1}
    mem.store_learned(5.0)
    np.testing.assert_allclose(mem.current_gait.pps[2], g.pps[2] + d3, rtol=0, atol=1e-15)
    np.testing.assert_allclose(mem.current_gait.pps[1], g.pps[1] + d2, rtol=0, atol=1e-15)
    assert not np.any(mem.pd_corrections)
    with pytest.raises(ValueError, match="pd_store"):
        WalkerConfig(pd_store="blend")


def test_hold_blend_trajectory_continuous():
    mem = GaitWalker(GaitLibrary(level_gait()), WalkerConfig(pd_store="hold_blend"))
    rng = np.random.Generator(np.random.PCG64(12))
    pps = made_up_pps()
    plain = np.abs(np.diff(np.vstack([pps, pps[:1]]), axis=0)).max() / N
    prev = mem.advance()[0]
    worst = 0.0
    for _ in range(3 * 8 * N):
        if mem.setpoint_index < N // 2:
            assert mem.apply_correction(mem.phase % 8, rng.uniform(-1e-3, 1e-3, 8), "pseudo_dynamic")
        q, _ = mem.advance()
        worst = max(worst, np.abs(q - prev).max())
        prev = q
    assert np.abs(mem.pd_corrections).max() > 5e-3
    # one interpolation step + one correction + one blend step of |C_k + D - C_k+1| / 125
    assert worst < plain + 1e-3 + 2 * np.abs(mem.pd_corrections).max() / 125 + 1e-12


def test_select_for_slope_and_store_learned():
    mem = walker(level_gait())
    assert mem.select_for_slope(3.0) == "level"
    walk_to(mem, 3, 0)
    mem.hold(2)
    mem.apply_correction(2, np.full(8, 0.01), "static")
    assert mem.store_learned(3.0) == "slope_+3.0deg"
    q, st = mem.advance()
    assert st.gait_id == "slope_+3.0deg" and st.learned and st.gait_slope_deg == 3.0
    mem.release()
    assert mem.select_for_slope(3.4) == "slope_+3.0deg"
    np.testing.assert_allclose(mem.current_gait.pps[2], made_up_pps()[2] + 0.01, atol=1e-15)
    assert mem.select_for_slope(3.6) == "level"
    assert mem.select_for_slope(3.6, tol_deg=1.0) == "slope_+3.0deg"
    _, st = mem.advance()
    assert st.gait_id == "slope_+3.0deg"
    mem.select_for_slope(-3.0)
    _, st = mem.advance()
    assert st.gait_id == "level" and not st.learned
    with pytest.raises(ValueError):
        mem.select_for_slope(math.nan)
    with pytest.raises(ValueError):
        mem.store_learned(1.0, name="level")


def test_record_df_bal_averages_samples():
    mem = walker(level_gait())
    assert mem.library.df_bal is None
    assert mem.record_df_bal(2, [10.0, 12.0, 14.0]) == 12.0
    mem.record_df_bal(0, -3.5)
    d = mem.library.df_bal
    assert d[2] == 12.0 and d[0] == -3.5 and math.isnan(d[5])
    assert mem.current_gait.df_bal[2] == 12.0
    with pytest.raises(ValueError):
        mem.record_df_bal(2, [])
    with pytest.raises(ValueError):
        mem.record_df_bal(8, 1.0)


@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_save_load_round_trip_exact(tmp_path, suffix):
    mem = walker(level_gait(x_over_l_design=np.linspace(0.5, 1.5, 8)), slope_tol_deg=0.7)
    mem.record_df_bal(1, [1.0 / 3.0, 2.0 / 7.0])
    walk_to(mem, 2, 0)
    mem.hold(1)
    mem.apply_correction(1, made_up_pps(5)[0] * 1e-3, "static")
    mem.store_learned(5.0)
    path = tmp_path / f"memory{suffix}"
    mem.library.save(path)
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temp file left
    back = GaitLibrary.load(path)
    assert back.gait_names == mem.library.gait_names and back.slope_tol_deg == 0.7
    for name in mem.library.gait_names:
        assert back.get(name).equals(mem.library.get(name))
        np.testing.assert_array_equal(back.get(name).pps, mem.library.get(name).pps)
    assert math.isnan(back.df_bal[0]) and back.df_bal[1] == (1.0 / 3.0 + 2.0 / 7.0) / 2
    with pytest.raises(ValueError):
        mem.library.save(tmp_path / "memory.txt")


def test_memory_validation():
    with pytest.raises(ValueError):
        GaitLibrary(Gait(name="x", pps=np.zeros((8, 8)), learned=True, slope_deg=3.0))
    with pytest.raises(ValueError):  # learned gait without a slope
        GaitLibrary(level_gait(), [Gait(name="s", pps=np.zeros((8, 8)), learned=True)])
    with pytest.raises(ValueError):  # different setpoints per phase
        GaitLibrary(level_gait(), [Gait(name="s", pps=np.zeros((8, 8)), learned=True, slope_deg=1.0,
                                        setpoints_per_phase=100)])
    mem = walker(level_gait())
    with pytest.raises(ValueError):
        mem.apply_correction(2, np.zeros(7), "static")
    with pytest.raises(ValueError):
        mem.apply_correction(2, np.full(8, math.nan), "static")
    with pytest.raises(ValueError):
        mem.apply_correction(2, np.zeros(8), "dynamic")
    with pytest.raises(ValueError):
        mem.hold(8)


def test_the_former_gait_memory_and_sequencer_names_walk_as_the_walker():
    # GaitMemory / GaitSequencer (the API before the library/walker split) build the same walker.
    from sd2_control.gait import GaitMemory, WalkerConfig
    from sd2_control.sequencer import GaitSequencer, SequencerConfig
    old = GaitSequencer(GaitMemory(level_gait()), SequencerConfig(hold_pp=2))
    new = GaitWalker(GaitLibrary(level_gait()), WalkerConfig(hold_pp=2))
    delta = np.full(8, 1e-3)
    for k in range(3 * N):
        args = (2, delta, "static") if k % 7 == 0 else ()
        (q1, s1), (q2, s2) = old.tick(*args), new.tick(*args)
        np.testing.assert_array_equal(q1, q2)
        assert s1 == s2
    assert old.counts == new.counts and old.rejected == new.rejected and new.holding == 2


def test_copy_is_equal_and_independent():
    g = level_gait(df_bal=np.arange(8.0), df_bal_trace=np.full((8, N), np.nan), notes="n")
    c = g.copy()
    assert c.equals(g) and c is not g
    c.pps[0, 0] += 1.0
    c.df_bal[1] = np.nan
    c.df_bal_trace[2, 3] = 4.0
    assert g.pps[0, 0] == made_up_pps()[0, 0] and g.df_bal[1] == 1.0 and math.isnan(g.df_bal_trace[2, 3])
    assert Gait.from_dict(g.to_dict()).equals(g.copy())
