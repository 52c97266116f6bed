"""The whole graph in subprocesses through scripts/run_stack.py.

The bag read back by an independent reader (mcap + mcap_ros2, with only the
schemas in the file), lockstep bit-identical to the batch runner, analysis
figures, and a clean stop on SIGINT.
"""
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.reader import read_ros2_messages

from sd2_bringup.batch import run_episode
from sd2_bringup.stack_params import read_params_file
from sd2_common.ros_utils import stamp_ns

pytestmark = [pytest.mark.graph, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[1]


def run_stack(*args, timeout=600):
    """run_stack.py on a ROS domain of its own (tests run beside other graphs)."""
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "--domain-id", "auto", *args],
                       capture_output=True, text=True, timeout=timeout, cwd=ROOT)
    return p


def bag_messages(run_dir, topics):
    mcap = next((Path(run_dir) / "bag").glob("*.mcap"))
    out = {t: [] for t in topics}
    for m in read_ros2_messages(str(mcap), topics=topics):
        out[m.channel.topic].append(m.ros_msg)
    return out


@pytest.fixture(scope="module")
def level_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("stack") / "level"
    p = run_stack("level-walk", "--steps", "1", "--seed", "3", "--out", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    return out


def test_level_walk_summary_and_bag(level_run):
    s = json.loads((level_run / "summary.json").read_text())
    for k in ("scenario", "seed", "slope_deg", "mode", "sim_time_s", "wall_time_s", "real_time_factor",
              "fell", "steps_completed", "cog_x_over_l_by_pp"):
        assert k in s, k
    assert s["scenario"] == "level-walk" and s["seed"] == 3 and s["mode"] == "lockstep"
    assert not s["fell"] and s["steps_completed"] == 1
    assert len(s["cog_x_over_l_by_pp"]) == 8 and all(x is not None for x in s["cog_x_over_l_by_pp"])
    # The gait memory ends the walk on the tick that completes the step (stop_after_steps):
    # no ticks run while the launcher's stop travels (up to 22 did under load before).
    assert s["sim_time_s"] == pytest.approx(2000 * 0.028, abs=1e-9)
    # metadata.yaml beside the .mcap, counts equal to what an independent reader finds
    meta = yaml.safe_load((level_run / "bag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap"
    want = {t["topic_metadata"]["name"]: t["message_count"] for t in meta["topics_with_message_count"]}
    got = {}
    with open(next((level_run / "bag").glob("*.mcap")), "rb") as f:
        r = make_reader(f, validate_crcs=True)
        assert r.get_header().profile == "ros2"
        for schema, channel, _ in r.iter_messages():
            assert schema.encoding == "ros2msg" and channel.message_encoding == "cdr"
            assert "offered_qos_profiles" in channel.metadata and "topic_type_hash" in channel.metadata
            got[channel.topic] = got.get(channel.topic, 0) + 1
    assert got == want
    for t in ("/clock", "/joint_states", "/foot_forces", "/joint_commands", "/joint_setpoints", "/gait_state"):
        assert got.get(t, 0) >= 2000, (t, got.get(t))


def test_lockstep_graph_is_bit_identical_to_batch(level_run):
    """The forces the graph recorded are, bit for bit, the batch runner's."""
    params = read_params_file(level_run / "params_walk.yaml")
    res = run_episode(params, max_ticks=2001, stop_steps=1, record=True)
    msgs = bag_messages(level_run, ["/foot_forces", "/joint_commands"])
    # A state the sim re-sent (no command within 2 s: a node slow to start under load) is
    # recorded twice with one stamp; the batch runner has each tick once.
    by_stamp = {}
    for m in msgs["/foot_forces"]:
        by_stamp.setdefault((m.header.stamp.sec, m.header.stamp.nanosec), m)
    graph = np.array([[m.left_toe, m.left_heel, m.right_toe, m.right_heel] for m in by_stamp.values()])
    batch = res.trace["gauges"]
    n = min(len(graph), len(batch))
    assert n >= 1990
    assert np.array_equal(graph[:n], batch[:n])
    s = json.loads((level_run / "summary.json").read_text())
    assert s["cog_x_over_l_by_pp"] == pytest.approx(res.summary["cog_x_over_l_by_pp"], abs=1e-12)


def test_analysis_makes_figures(level_run, tmp_path):
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "analyze_bag.py"), str(level_run),
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    pngs = sorted(x.name for x in tmp_path.glob("*.png"))
    assert "xl_trace.png" in pngs and "forces.png" in pngs
    assert all((tmp_path / x).stat().st_size > 5000 for x in pngs)


SAME_IN_BOTH = ("scenario", "seed", "mode", "slope_deg", "status", "fell", "fall_reason", "steps_completed",
                "cog_x_over_l_by_pp", "cog_x_over_l_by_step", "df_by_pp")


def assert_same_summary(graph: dict, batch: dict) -> None:
    """Compare the two backends' summary.json: same keys; same numbers.

    Except the min support margin (it needs /ground_truth, which only the
    graph computes) and ticks and sim time at the stop (they depend on when
    the launcher sees the end).
    """
    assert graph["backend"] == "graph" and batch["backend"] == "batch"
    assert set(batch) <= set(graph), set(batch) - set(graph)
    for k in SAME_IN_BOTH:
        assert graph[k] == batch[k], (k, graph[k], batch[k])
    assert [(e["label"], e["stop_reason"]) for e in graph["episodes"]] == \
        [(e["label"], e["stop_reason"]) for e in batch["episodes"]]
    assert len(graph["rounds"]) == len(batch["rounds"])
    times = ("sim_time_start_s", "sim_time_end_s")
    # The graph's stop lags by the ticks run before the launcher's stop arrives (4 seen under load,
    # 3 in one loaded CI run): the next episode's sim starts after the last tick seen, so a round
    # starts later in the graph by the lag of the episodes before it, and lasts exactly as long.
    for i, (rg, rb) in enumerate(zip(graph["rounds"], batch["rounds"])):
        assert {k: v for k, v in rg.items() if k not in times} == {k: v for k, v in rb.items() if k not in times}
        dur_g, dur_b = (r["sim_time_end_s"] - r["sim_time_start_s"] for r in (rg, rb))
        assert abs(dur_g - dur_b) < 1e-6, (i, dur_g, dur_b)
        lag = rg["sim_time_start_s"] - rb["sim_time_start_s"]
        assert -1e-9 <= lag <= 0.028 * 12 * i + 1e-9, (i, rg["sim_time_start_s"], rb["sim_time_start_s"])
    assert abs(graph["ticks"] - batch["ticks"]) <= 12 * max(1, len(graph["episodes"]))


def test_level_walk_on_the_batch_backend(level_run, tmp_path):
    """run_stack --backend batch: the same walk, the same summary.json."""
    out = tmp_path / "level_batch"
    p = run_stack("level-walk", "--steps", "1", "--seed", "3", "--backend", "batch", "--out", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    g, b = (json.loads((d / "summary.json").read_text()) for d in (level_run, out))
    assert_same_summary(g, b)
    assert b["steps_completed"] == 1 and not b["fell"]
    assert (out / "params_walk.yaml").read_text() == (level_run / "params_walk.yaml").read_text()


def _raw_by_stamp(run_dir):
    """{topic: {stamp ns: [message, ...]}} of a run's bag (stamp from the message header; /clock its time).

    A message as its decoded repr (every field; floats in shortest round-trip
    form, so equal reprs are equal bits): the CDR bytes differ in their
    alignment padding, which rclpy's serializer leaves uninitialised.
    """
    from mcap_ros2.decoder import DecoderFactory
    out = {}
    with open(next((Path(run_dir) / "bag").glob("*.mcap")), "rb") as f:
        for _, channel, message, ros in make_reader(f, decoder_factories=[DecoderFactory()]).iter_decoded_messages():
            stamp = ros.clock if channel.topic == "/clock" else getattr(getattr(ros, "header", None), "stamp", None)
            if stamp is None:      # MarkerArray: its markers carry the stamp
                stamp = ros.markers[0].header.stamp
            ns = stamp.sec * 1_000_000_000 + stamp.nanosec
            out.setdefault(channel.topic, {}).setdefault(ns, []).append(repr(ros))
    return out


def test_batch_backend_bag_holds_the_graphs_messages(level_run, tmp_path):
    """--backend batch --record: OUT/bag/ with the graph's topics, every message the graph's, bit for bit."""
    out = tmp_path / "level_batch_bag"
    p = run_stack("level-walk", "--steps", "1", "--seed", "3", "--backend", "batch", "--record",
                  "--out", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    g, b = _raw_by_stamp(level_run), _raw_by_stamp(out)
    assert set(b) == set(g) - {"/rosout", "/parameter_events"}, (sorted(g), sorted(b))
    for topic in b:
        common = set(g[topic]) & set(b[topic])
        # the graph runs a few ticks past the end before the launcher's stop arrives (test_level_walk_summary_and_bag)
        assert len(common) >= len(b[topic]) - 2 and len(common) > 0, (topic, len(common), len(b[topic]))
        for ns in common:
            assert g[topic][ns] == b[topic][ns], (topic, ns)
    meta = yaml.safe_load((out / "bag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["storage_identifier"] == "mcap" and meta["message_count"] == sum(
        len(v) for t in b.values() for v in t.values())


@pytest.mark.parametrize("executor", ["single", "events"])
def test_composed_graph_walks_the_same_walk(level_run, tmp_path, executor):
    """--compose: the four nodes in one stack_container process give the same walk, bit for bit.

    Recorded with the events executor (the benchmark's layout): the recorder is then a node of run_stack's
    own process, and its bag holds the per-node run's messages, bit for bit, with the same metadata.
    """
    out = tmp_path / f"composed_{executor}"
    record = executor == "events"
    p = run_stack("level-walk", "--steps", "1", "--seed", "3", "--compose", executor,
                  *(() if record else ("--no-record",)), "--out", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    g, c = (json.loads((d / "summary.json").read_text()) for d in (level_run, out))
    for k in SAME_IN_BOTH:
        assert g[k] == c[k], (k, g[k], c[k])
    assert c["episodes"][0]["exit_codes"] == {"stack_container": 0}
    assert g["ticks"] == c["ticks"] == 2001
    if not record:
        return
    assert c["recorder_exit"] == 0 and "recorder" not in c["episodes"][0]["exit_codes"]
    gb, cb = _raw_by_stamp(level_run), _raw_by_stamp(out)
    for topic in ("/clock", "/joint_states", "/foot_forces", "/ground_truth", "/joint_commands",
                  "/joint_setpoints", "/gait_state"):
        assert len(cb[topic]) >= 2000, (topic, len(cb[topic]))
        assert cb[topic] == gb[topic], topic
    metas = [yaml.safe_load((d / "bag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
             for d in (level_run, out)]
    assert [m["storage_identifier"] for m in metas] == ["mcap", "mcap"]
    assert "messages to" in (out / "logs" / "recorder.log").read_text()


def test_static_learning_graph_matches_batch(tmp_path):
    """Same seed, same decisions, in the lockstep graph and in the batch runner.

    The adaptive unit in the graph chooses the same joints and directions as
    in the batch runner; the batch backend of run_stack gives the same
    rounds and the same learned PPs.
    """
    pfile = tmp_path / "short.yaml"
    pfile.write_text("adaptive_unit:\n  ros__parameters:\n    max_training_steps: 120\n")
    out = tmp_path / "static"
    args = ("static", "--slope", "3", "--pp", "2", "--rounds", "2", "--seed", "7", "--params", str(pfile))
    p = run_stack(*args, "--out", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    p = run_stack(*args, "--backend", "batch", "--out", str(tmp_path / "static_batch"))
    assert p.returncode == 0, p.stdout + p.stderr
    s = json.loads((out / "summary.json").read_text())
    assert_same_summary(s, json.loads((tmp_path / "static_batch" / "summary.json").read_text()))
    for r in (1, 2):      # the learned gait (final PPs) each round stored
        g, b = (yaml.safe_load((d / f"learned_gaits_round{r}.yaml").read_text())
                for d in (out, tmp_path / "static_batch"))
        assert g == b and g
    assert s["rounds"][1]["training_steps"] > 0
    assert s["rounds"] and s["rounds"][0]["training_steps"] > 0
    graph = [(m.training_step, m.joint, m.direction, m.df)
             for m in bag_messages(out, ["/adaptive_unit/state"])["/adaptive_unit/state"]
             if stamp_ns(m.header.stamp) * 1e-9 <= s["rounds"][0]["sim_time_end_s"] + 1e-6]
    params = read_params_file(out / "params_round1.yaml")
    # The graph stored its learned gait there at the end; the replay must start,
    # as the graph did, before any gait was learned.
    params["gait_memory"]["learned_gaits_file"] = str(tmp_path / "replay_learned.yaml")
    res = run_episode(params, max_ticks=100000, round_number=1)
    assert (out / "learned_gaits_round1.yaml").exists()     # the learned PP2, stored under 3 deg
    batch = [(i + 1, j, d, df) for i, (j, d, df) in enumerate(res.monitor.decisions)]
    assert len(graph) == len(batch) == s["rounds"][0]["training_steps"]
    assert graph == batch


def test_sigint_leaves_a_finalised_bag_and_no_processes(tmp_path):
    out = tmp_path / "interrupted"
    p = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk",
                          "--steps", "5", "--join", "--out", str(out)], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # Wait on the graph (run_stack uses this process's ROS_DOMAIN_ID, --join:
    # this test's probe node is on it on purpose): the sim
    # publishes joint states only after the launcher found every node and the
    # recorder subscribed, and started it.
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from sensor_msgs.msg import JointState
    from sd2_common.ros_utils import LOCKSTEP_QOS
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    probe = Node("sigint_probe", context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(probe)
    got = []
    probe.create_subscription(JointState, "/joint_states", got.append, LOCKSTEP_QOS)
    deadline = time.monotonic() + 180
    while time.monotonic() < deadline and not got and p.poll() is None:
        ex.spin_once(timeout_sec=0.1)
    ex.shutdown()
    probe.destroy_node()
    rclpy.try_shutdown(context=ctx)
    assert got, "the graph never ran"
    p.send_signal(signal.SIGINT)
    stdout, _ = p.communicate(timeout=120)
    assert p.returncode == 130, stdout
    meta = yaml.safe_load((out / "bag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["message_count"] > 0
    with open(next((out / "bag").glob("*.mcap")), "rb") as f:
        n = sum(1 for _ in make_reader(f, validate_crcs=True).iter_messages())
    assert n == meta["message_count"]
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "interrupted"
    left = subprocess.run(["pgrep", "-f", str(out)], capture_output=True, text=True)
    assert left.stdout.strip() == "", f"stray processes: {left.stdout}"


def test_level_gait_on_a_slope_through_the_graph(level_run, tmp_path):
    """The paper's Fig. 5 through the real nodes.

    On +5 deg the same gait's X/L at every single-support PP sits toward the
    heel, by about (h/L) tan 5.
    """
    out = tmp_path / "slope5"
    p = run_stack("slope-walk", "--slope", "5", "--steps", "1", "--seed", "3", "--out", str(out))
    assert p.returncode == 0, p.stdout + p.stderr
    s5 = json.loads((out / "summary.json").read_text())
    lv = json.loads((level_run / "summary.json").read_text())
    assert not s5["fell"] and s5["steps_completed"] == 1 and s5["slope_deg"] == 5.0
    for pp in (1, 2, 3, 5, 6, 7):
        shift = lv["cog_x_over_l_by_pp"][pp] - s5["cog_x_over_l_by_pp"][pp]
        assert 0.2 < shift < 0.45, (pp, shift)
