"""bag_analysis on a synthetic sd2 bag with known forces and gait states.

The bag is written with BagWriter from the sd2_msgs .msg sources (no built
sd2_msgs needed) and encoded with mcap_ros2's schema-driven CDR encoder.
"""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mcap_ros2._dynamic import serialize_dynamic

from sd2_bag.analysis import mean_xl_per_pp, read_bag, rounds_summary, training_trace, xl_from_forces, xl_trace
from sd2_bag.mcap_bag import BagWriter, MessageDefinitionSource
from sd2_bag.report import analyze

ROOT = Path(__file__).resolve().parents[1]

SPP = 10            # setpoints per phase (small, to keep the bag tiny)
PERIOD_NS = 28_000_000
T0 = 5_000_000_000
TYPES = {"/foot_forces": "sd2_msgs/msg/FootForces", "/gait_state": "sd2_msgs/msg/GaitState",
         "/adaptive_unit/state": "sd2_msgs/msg/AdaptiveUnitState",
         "/joint_setpoints": "sensor_msgs/msg/JointState",
         "/ground_truth": "sd2_msgs/msg/GroundTruth"}

# Gauge readings [l_toe, l_heel, r_toe, r_heel] (N) at the last setpoint of a phase,
# per (step, phase). Elsewhere: 10 N on every gauge.
END_FORCES = {
    (0, 2): [30, 10, 0, 0],    # A: (1.5*30 + 0.5*10) / 40 = 1.25
    (1, 2): [20, 20, 0, 0],    # A: (30 + 10) / 40 = 1.00
    (0, 5): [0, 0, 10, 30],    # B: (2*10 + 30) / 40 = 1.25
    (1, 5): [0, 0, 30, 10],    # B: (60 + 10) / 40 = 1.75
    (0, 8): [10, 10, 10, 10],  # A: (15 + 5 + 10) / 40 = 0.75
    (1, 8): [0, 0, 0, 0],      # unloaded: no X/L, must not count
}
# Hand-computed means per PP (PP k ends phase k, PP0 ends phase 8).
EXPECTED_PP = {2: (1.25 + 1.00) / 2, 5: (1.25 + 1.75) / 2, 0: 0.75}
EVEN_A = (15 + 5 + 10) / 40          # 10 N everywhere, phases 8, 1-3
EVEN_B = (15 + 5 + 20 + 10) / 40     # 10 N everywhere, phases 4-7


def stamp(ns: int) -> dict:
    return {"stamp": {"sec": ns // 10**9, "nanosec": ns % 10**9}, "frame_id": ""}


def build_bag(bag: Path, learned_offset: float = 0.0, rounds=((30, 25), (10, 8)),
              state_lead_ns: int = 1_000_000, last_inactive: bool = False) -> None:
    """state_lead_ns: how long before its setpoint's force reading a gait state is stamped.

    In the graph it is one period: the state stamped t is executed until the forces
    of t + period are read, and the next state carries the same stamp as those
    forces.
    """
    src = MessageDefinitionSource(
        prefixes=[sys.prefix],
        package_msg_dirs={"sd2_msgs": ROOT / "ros2_ws" / "src" / "sd2_msgs" / "msg"})
    w = BagWriter(bag, chunk_size=16384, definitions=src)
    enc = {}
    for topic, typ in TYPES.items():
        w.add_topic(topic, typ)
        text = src.full_text(typ)
        enc[topic] = serialize_dynamic(typ, text)[typ]

    def put(topic, msg, t):
        w.write(topic, enc[topic](msg), t)

    # A force sample before any gait state: no phase, must be ignored.
    put("/foot_forces", {"header": stamp(T0 - PERIOD_NS), "left_toe": 99.0}, T0 - PERIOD_NS)
    k = 0
    for step in range(2):
        for phase in range(1, 9):
            for i in range(SPP):
                t = T0 + k * PERIOD_NS
                # gait state stamped 1 ms before its setpoint's force reading ("at or before")
                put("/gait_state", {"header": stamp(t - state_lead_ns), "pp": phase % 8,
                                    "phase": phase, "setpoint_index": i,
                                    "setpoints_per_phase": SPP, "step_count": step,
                                    "setpoint_period": 0.028, "gait_id": "level",
                                    "learned": step == 1, "gait_slope_deg": 0.0,
                                    "holding": False}, t - state_lead_ns)
                f = END_FORCES.get((step, phase), [10, 10, 10, 10]) if i == SPP - 1 \
                    else [10, 10, 10, 10]
                put("/foot_forces", {"header": stamp(t), "left_toe": float(f[0]),
                                     "left_heel": float(f[1]), "right_toe": float(f[2]),
                                     "right_heel": float(f[3])}, t)
                pos = [0.01 * k + j + (learned_offset * step) for j in range(8)]
                put("/joint_setpoints", {"header": stamp(t), "name": [f"j{j}" for j in range(8)],
                                         "position": pos}, t + 1)
                k += 1
    put("/ground_truth", {"header": stamp(T0), "fell": False, "foot_length": 0.2}, T0)
    # Adaptive unit: rounds of training at PP2, converged at the given step.
    t = T0 + k * PERIOD_NS
    for r, (n, conv_at) in enumerate(rounds, start=1):
        for s in range(1, n + 1):
            t += PERIOD_NS
            put("/adaptive_unit/state", {
                "header": stamp(t), "training_step": s, "round": r, "pp": 2,
                "df": 20.0 - s, "df_bal": 5.0, "df_error": 5.0 - (20.0 - s),
                "z": 0.1 * s, "ud": 1, "joint": 1, "direction": 1, "dq": 0.015 * math.pi / 180,
                "w": [0.5 + 0.01 * s, 0.5, 0.5], "v": [0.5] * 12,
                "joint_change": [0.001 * s, 0, 0, 0, 0.001 * s, 0, 0, 0],
                "converged": s >= conv_at, "active": not (last_inactive and s == n)}, t)
    w.close()


@pytest.fixture(scope="module")
def bag(tmp_path_factory) -> Path:
    run = tmp_path_factory.mktemp("run")
    build_bag(run / "bag")
    return run


def test_eqs_1_to_3():
    f = np.array([[30, 10, 0, 0], [0, 0, 10, 30], [10, 10, 10, 10], [10, 10, 10, 10],
                  [0, 0, 0, 0], [10, 10, 10, 10]], dtype=float)
    xl = xl_from_forces(f, np.array([2, 5, 8, 4, 1, 0]))
    assert xl[:4] == pytest.approx([1.25, 1.25, EVEN_A, EVEN_B])
    assert math.isnan(xl[4]) and math.isnan(xl[5])   # unloaded; unknown phase
    with pytest.raises(ValueError):
        xl_from_forces(np.zeros((3, 3)), np.ones(3))


def test_trace_phases_and_mean_xl_per_pp(bag):
    data = read_bag(bag)
    assert data.complete
    assert data.count("/foot_forces") == 2 * 8 * SPP + 1
    tr = xl_trace(data)
    assert math.isnan(tr.xl[0]) and tr.phase[0] == 0        # before the first gait state
    assert tr.setpoint_in_step[1:].tolist() == list(range(8 * SPP)) * 2
    assert tr.step[1:].tolist() == [0] * 80 + [1] * 80
    # a mid-phase sample of phase 6 (B) and of phase 3 (A)
    assert tr.xl[1 + 5 * SPP + 3] == pytest.approx(EVEN_B)
    assert tr.xl[1 + 2 * SPP + 3] == pytest.approx(EVEN_A)
    assert tr.xl_cumulative[1 + 80 + 3] == pytest.approx(EVEN_A + 1)
    means = mean_xl_per_pp(tr)
    assert len(means) == 8
    for pp, v in EXPECTED_PP.items():
        assert means[pp] == pytest.approx(v, abs=1e-12)
    for pp in (1, 3):
        assert means[pp] == pytest.approx(EVEN_A)
    for pp in (4, 6, 7):
        assert means[pp] == pytest.approx(EVEN_B)
    # a window of 2 setpoints mixes in the even 10 N readings
    assert mean_xl_per_pp(tr, window=2)[2] == pytest.approx((1.25 + 1.0 + 2 * EVEN_A) / 4)
    with pytest.raises(ValueError):
        mean_xl_per_pp(tr, window=0)


def test_graph_stamping_pairs_forces_with_the_state_before_them(tmp_path):
    """As in the graph (and as the launcher's monitor pairs them).

    The forces of t belong to the gait state stamped t - period, not to the state
    stamped t that answers them. Paired the other way (main before #12), every
    end-of-phase reading was counted at the next PP.
    """
    build_bag(tmp_path / "bag", state_lead_ns=PERIOD_NS)
    tr = xl_trace(read_bag(tmp_path))
    means = mean_xl_per_pp(tr)
    for pp, v in EXPECTED_PP.items():
        assert means[pp] == pytest.approx(v, abs=1e-12)
    assert tr.setpoint_in_step[1:].tolist() == list(range(8 * SPP)) * 2


def test_the_converging_step_published_inactive_is_counted(tmp_path):
    """The adaptive unit publishes the step that converges with active = False.

    The analysis dropped it and said one step fewer, not converged.
    """
    build_bag(tmp_path / "bag", rounds=((12, 12), (7, 99)), last_inactive=True)
    data = read_bag(tmp_path)
    rounds = rounds_summary(training_trace(data, xl_trace(data)))
    assert [(d["round"], d["training_steps"], d["converged"]) for d in rounds] == [(1, 12, True), (2, 7, False)]


def test_a_round_that_is_within_eps_before_its_end_counts_to_its_end():
    """Under the 'window' rule a step's STEP 2 flag is set before the round ends: the round is its last step.

    As summary.json counts it (the reliability check compares the two: 1817 against 1844 on static +3 deg seed 5).
    """
    from sd2_bag.analysis import training_trace_from_rows
    flags = [False, False, True, False, True, True, False, True]        # the last step: the round's verdict
    rows = [{"round": 1, "t": 0.1 * k, "x_over_l": 1.0, "df": 1.0, "df_bal": 0.5, "z": 0.0, "joint": 1,
             "direction": 1, "joint_change": [0.0] * 8, "w": [0.1, 0.2, 0.3], "converged": c}
            for k, c in enumerate(flags)]
    (d,) = rounds_summary(training_trace_from_rows(rows))
    assert (d["training_steps"], d["converged"], d["first_within_eps_step"]) == (8, True, 3)
    rows[-1]["converged"] = False                                          # ran out of steps: not converged
    (d,) = rounds_summary(training_trace_from_rows(rows))
    assert (d["training_steps"], d["converged"]) == (8, False)


def test_training_rounds(bag):
    data = read_bag(bag)
    tr = training_trace(data, xl_trace(data))
    assert len(tr.training_step) == 40
    rounds = rounds_summary(tr)
    # each round's last step (30, 10: as summary.json counts), its STEP 2 first within eps at 25, 8
    assert [(d["round"], d["training_steps"], d["converged"], d["first_within_eps_step"]) for d in rounds] == \
        [(1, 30, True, 25), (2, 10, True, 8)]
    assert rounds[0]["total_joint_change_rad"] == pytest.approx(2 * 0.030)
    assert tr.w.shape == (40, 3) and tr.v.shape == (40, 12) and tr.joint_change.shape == (40, 8)
    # training states come after the walk: their X/L is the last force sample's,
    # which is unloaded (step 1, PP0) and so undefined
    assert np.isnan(tr.xl).all()


@pytest.mark.slow
def test_analyze_writes_figures_and_summary(bag, tmp_path):
    ref = tmp_path / "ref"
    build_bag(ref / "bag", learned_offset=0.1, rounds=((5, 3),))
    res = analyze(bag, reference=ref)
    assert res.out_dir == bag / "figures"
    names = sorted(p.name for p in res.figures)
    assert names == sorted(["forces.png", "xl_trace.png", "training.png", "joints_neurons.png",
                            "rounds.png", "gait_overlay.png"])
    for p in res.figures:
        assert p.stat().st_size > 8000, p          # a real plot, not an empty canvas
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = res.summary_path.read_text()
    assert "mean_xl_per_pp (PP0..PP7): 0.750 " in text
    assert "  1: 30, True, [2]" in text and "  2: 10, True, [2]" in text
    assert "converged: True" in text and "fell: False" in text
    assert f"/foot_forces: {2 * 8 * SPP + 1}" in text


def test_forces_only_bag_still_gives_xl_and_forces(tmp_path):
    src = MessageDefinitionSource(prefixes=[sys.prefix], package_msg_dirs={
        "sd2_msgs": ROOT / "ros2_ws" / "src" / "sd2_msgs" / "msg"})
    w = BagWriter(tmp_path / "b", definitions=src)
    w.add_topic("/foot_forces", TYPES["/foot_forces"])
    e = serialize_dynamic(TYPES["/foot_forces"], src.full_text(TYPES["/foot_forces"]))[
        TYPES["/foot_forces"]]
    for i in range(50):
        w.write("/foot_forces", e({"header": stamp(i * PERIOD_NS), "left_toe": 10.0 + i,
                                   "left_heel": 10.0, "right_toe": 5.0, "right_heel": 5.0}),
                i * PERIOD_NS)
    w.close()
    res = analyze(tmp_path / "b", out_dir=tmp_path / "out")
    assert sorted(p.name for p in res.figures) == ["forces.png", "xl_trace.png"]
    assert all(math.isnan(v) for v in res.mean_xl_pp)    # no gait state: no PP


@pytest.mark.slow
def test_analyze_script(bag, tmp_path):
    script = ROOT / "scripts" / "analyze_bag.py"
    out = subprocess.run([sys.executable, str(script), str(tmp_path / "nothing")],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 1 and "no rosbag2 MCAP bag" in out.stderr
    out = subprocess.run([sys.executable, str(script), str(bag), "--out", str(tmp_path / "f")],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert f"summary: {tmp_path / 'f' / 'summary.txt'}" in out.stdout
    assert (tmp_path / "f" / "xl_trace.png").stat().st_size > 8000


@pytest.mark.slow            # matplotlib: seconds
def test_the_batch_runners_training_rows_plot_with_the_bag_figures(tmp_path):
    # reproduce_paper draws its figures with sd2_bag.plots from RunMonitor.training_trace rows.
    from sd2_bag import plots
    from sd2_bag.analysis import training_trace_from_rows
    rows = [{"round": 1 + (k >= 4), "t": 0.1 * k, "x_over_l": 0.8 + 0.05 * k, "df": 1.0, "df_bal": 0.5,
             "z": -0.1 * k, "joint": 1, "direction": 1, "joint_change": [0.001 * k] * 8, "w": [0.1, 0.2, 0.3],
             "converged": k == 3} for k in range(6)]
    tr = training_trace_from_rows(rows)
    assert tr.training_step.tolist() == [1, 2, 3, 4, 1, 2] and tr.round.tolist() == [1, 1, 1, 1, 2, 2]
    assert tr.xl[0] == pytest.approx(0.8) and math.isnan(tr.dq[0]) and tr.w.shape == (6, 3)
    assert rounds_summary(tr)[0]["training_steps"] == 4          # converged at its 4th step
    for path in (plots.plot_training(tr, tmp_path / "t.png", "a title", target_xl=1.1),
                 plots.plot_joints_neurons(tr, tmp_path / "j.png", "a title"),
                 plots.plot_curves([(np.linspace(0, 1, 50), "k-.", "level")], tmp_path / "c.png", "curves")):
        assert path.stat().st_size > 5000
