"""The climb on the simulated robot.

The batch runner on -3 deg (one round, then every PP at its level X/L with
the level margin), and the lockstep graph on +3 deg making the same
decisions, setpoint for setpoint, as the batch runner on the graph's own
parameter file.
"""
import glob
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from mcap_ros2.reader import read_ros2_messages

from sd2_bringup.batch import run_episode, run_scenario
from sd2_bringup.scenarios import episodes, scenario_args
from sd2_bringup.stack_params import read_params_file

ROOT = Path(__file__).resolve().parents[1]
GAIT_FILE = ROOT / "ros2_ws" / "src" / "sd2_control" / "config" / "gait_level.yaml"
# The climb's sensor unit compares X/L with the level gait's recorded reference;
# a gait designed but not yet measured by scripts/record_level_reference.py has none
# (the redesigned gait of 2026-12-14 landed without it), and the climb refuses to start.
pytestmark = pytest.mark.skipif(
    "x_over_l_level" not in (yaml.safe_load(GAIT_FILE.read_text()) or {}),
    reason="gait_level.yaml has no level reference yet: run scripts/record_level_reference.py")


def check_learned(s, steps):
    assert not s["fell"] and s["steps_completed"] >= steps
    assert s["rounds"] and all(r["converged"] for r in s["rounds"])
    ref, last = s["reference_x_over_l_by_pp"], s["cog_x_over_l_by_step"][-1]
    assert len(ref) == 8 and all(abs(x - r) < 0.08 for x, r in zip(last, ref)), (last, ref)
    assert min(s["support_margin_ratio_by_pp"]) >= 0.8, s["support_margin_ratio_by_pp"]


@pytest.mark.slow
def test_batch_climb_down_3_deg_learns_at_the_first_pp_off_and_walks_on(tmp_path):
    """Uniform -3 deg from the start (course start behind the robot).

    Every margin ratio >= 0.8 since the landing rule's level band (session 15; before it 0.68 at PP0,
    an expected failure).

    PP1 reads 0.18 toeward, is trained on the hip pair alone, and the prior
    carries the lean to every later PP, which then pass the sensor unit's
    check.
    """
    a = scenario_args("climb", slope=-3.0, steps=3, seed=1, course_start=-1.0)
    res = run_scenario(list(episodes(a, tmp_path)))[-1]
    s = res.summary
    check_learned(s, 3)
    assert [r["pp"] for r in s["rounds"]] == [1]
    assert s["cog_x_over_l_by_step"][0][1] - s["reference_x_over_l_by_pp"][1] > 0.1   # before learning
    assert s["steps_without_training_at_end"] == 2
    hips = np.degrees(res.memory.correction(1))
    assert hips[0] == pytest.approx(hips[4], abs=1e-9) and hips[0] > 5.0   # torso back
    assert hips[2] == hips[6] == 0.0                                        # ankles untouched
    assert np.degrees(res.memory.correction(5))[[0, 4]] == pytest.approx([hips[0]] * 2, abs=1e-9)  # the prior
    assert (tmp_path / "neurons_climb.json").exists()


@pytest.mark.slow
def test_a_re_climb_recalls_the_learned_gait_and_trains_a_tenth(tmp_path):
    """+3 deg, seed 3, 5 steps (the feet reach the slope in steps 2-3): the landing PPs 7 and 3 are trained.

    (The default robot of session 21, the reflexes and the re-seek off: seeds 3 and 5 train both, seed 5 PP1 too.)

    Started from the first climb's neurons_climb.json (neurons and climb_learned)
    the same climb recalls every change at the same holds and only confirms them.
    The recall alone, without the roll reflex, the landing re-seek and the seat reflex: with them
    their own roll changes differ between the two climbs and a round is trained
    on (the reflex, seed 2 of the narrow robot: 1857 -> 775 training steps; the
    re-seek, this cell: 1442 -> 360, PP3; the ratios over the sweep's cells are
    in docs/climb.md "Re-climbing").
    """
    first_dir, again_dir = tmp_path / "first", tmp_path / "again"
    first_dir.mkdir(), again_dir.mkdir()
    off = tmp_path / "reflex_off.yaml"
    off.write_text("adaptive_unit:\n  ros__parameters:\n    su_roll_reflex: false\n    su_landing_restop: false\n"
                   "    su_seat_reflex: false\n")
    a = scenario_args("climb", slope=3.0, steps=5, seed=3, params=str(off))
    first = run_scenario(list(episodes(a, first_dir)))[-1].summary
    pps = [r["pp"] for r in first["rounds"]]
    assert not first["fell"] and {7, 3} <= set(pps), pps
    saved = json.loads((first_dir / "neurons_climb.json").read_text())
    assert [m["pp"] for m in saved["climb_learned"]] == pps
    b = scenario_args("climb", slope=3.0, steps=5, seed=3, params=str(off),
                      neurons_in=str(first_dir / "neurons_climb.json"))
    res = run_scenario(list(episodes(b, again_dir)))[-1]
    again = res.summary
    assert not again["fell"] and again["steps_completed"] >= 5
    assert [r["pp"] for r in again["rounds"]] == pps and all(r["converged"] for r in again["rounds"])
    n1, n2 = (sum(r["training_steps"] for r in s["rounds"]) for s in (first, again))
    assert n1 > 500 and n2 < 0.15 * n1, (n1, n2)
    assert all(r["recalled"] for r in res.driver.sensor_unit.rounds)
    # the recalled hip changes are the learned ones, give or take the confirming steps
    for m in saved["climb_learned"]:
        got = res.memory.correction(m["pp"])[0]
        assert abs(got - m["delta"][0]) < np.radians(0.015) * 80, (m["pp"], got, m["delta"][0])


def bag(run_dir, topics):
    mcap = next((Path(run_dir) / "bag").glob("*.mcap"))
    out = {t: [] for t in topics}
    for m in read_ros2_messages(str(mcap), topics=topics):
        out[m.channel.topic].append(m.ros_msg)
    return out


@pytest.mark.graph
def test_graph_climb_matches_the_batch_runner(tmp_path):
    out = tmp_path / "climb"
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "climb", "--slope", "3",
                        "--steps", "2", "--course-start", "-1", "--seed", "4", "--out", str(out)],
                       capture_output=True, text=True, timeout=3000, cwd=ROOT)
    assert p.returncode == 0, p.stdout + p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "ok"
    # what the climb learns is the batch test's (xfail on the redesigned model); here: the graph
    # walks the climb and makes the batch runner's decisions
    assert not s["fell"] and s["steps_completed"] >= 2
    # the robot is never told the slope: only the simulator's section carries one
    for f in glob.glob(str(out / "params*.yaml")):
        for node, body in yaml.safe_load(open(f)).items():
            if "sim" not in node:
                assert not any("slope" in k and v for k, v in body["ros__parameters"].items()
                               if isinstance(v, (int, float))), (node, body)
    params = read_params_file(out / "params_climb.yaml")
    res = run_episode(params, max_ticks=200000, stop_steps=2, record=True)
    b = res.summary
    # seed 4: the seat reflex turns an ankle in two phases, on the efforts the node pairs from /joint_states
    assert len(res.driver.sensor_unit.seats) == 2, res.driver.sensor_unit.seats
    key = [(r["round"], r["pp"], r["training_steps"], r["converged"]) for r in s["rounds"]]
    assert key == [(r["round"], r["pp"], r["training_steps"], r["converged"]) for r in b["rounds"]]
    msgs = bag(out, ["/adaptive_unit/state", "/joint_setpoints"])
    graph = [(m.training_step, m.joint, m.direction, m.df) for m in msgs["/adaptive_unit/state"]]
    batch = [(i + 1, j, d, df) for i, (j, d, df) in enumerate(res.monitor.decisions)]
    # training_step counts within a round: compare decisions, not the counter
    assert [g[1:] for g in graph] == [x[1:] for x in batch]
    sp = np.array([m.position for m in msgs["/joint_setpoints"]])
    n = min(len(sp), len(res.trace["setpoint"]))
    assert n > 4000 and np.array_equal(sp[:n], res.trace["setpoint"][:n])   # the learned PPs, bit for bit
    # (pytest.approx takes no nested lists: compare as arrays, None -> NaN)
    np.testing.assert_allclose(np.array(s["cog_x_over_l_by_step"], dtype=float),
                               np.array(b["cog_x_over_l_by_step"], dtype=float), rtol=0, atol=1e-12)
    # the heading from /ground_truth is the batch runner's, and a uniform +3 deg slope does not turn the feet
    assert s["torso_yaw_deg_by_step"] == b["torso_yaw_deg_by_step"] and len(b["torso_yaw_deg_by_step"]) >= 2
    assert s["max_abs_torso_yaw_deg"] == b["max_abs_torso_yaw_deg"] < 1.0, b["torso_yaw_deg_by_step"]
