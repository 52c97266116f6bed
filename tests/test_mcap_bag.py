"""BagWriter: rosbag2-layout MCAP, read back by independent readers.

Also crash recovery, and the recorder node against a real publisher in
subprocesses.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from mcap_ros2.reader import read_ros2_messages

from sd2_bag.mcap_bag import (SEPARATOR, BagWriter, MessageDefinitionSource,
                              QosProfile, needs_recovery, parse_msg_dependencies,
                              qos_profiles_yaml, read_metadata, read_partial, recover_bag,
                              being_written, recover_if_abandoned)

ROOT = Path(__file__).resolve().parents[1]

rclpy_serialization = pytest.importorskip("rclpy.serialization")
from builtin_interfaces.msg import Time  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import String  # noqa: E402

serialize = rclpy_serialization.serialize_message
JOINTS = ["left_hip_pitch", "left_hip_roll", "left_ankle_pitch", "left_ankle_roll",
          "right_hip_pitch", "right_hip_roll", "right_ankle_pitch", "right_ankle_roll"]


def joint_state(i: int) -> JointState:
    m = JointState()
    m.header.stamp = Time(sec=i // 100, nanosec=(i % 100) * 10_000_000)
    m.header.frame_id = "torso"
    m.name = JOINTS
    m.position = [0.001 * i + k for k in range(8)]
    m.velocity = [-0.5 * k for k in range(8)]
    m.effort = []
    return m


# ------------------------------------------------------------------ schemas
def test_dependency_parser_handles_msg_syntax():
    text = textwrap.dedent("""\
        # a comment naming geometry_msgs/Point that must not count
        uint8 MODE_A=0   # constant
        Header header
        string<=10 short_name
        int32[<=5] bounded
        float64[3] fixed
        geometry_msgs/Point[] points
        Other other
        geometry_msgs/msg/Pose pose
        wstring w
        """)
    assert parse_msg_dependencies(text, "sd2_msgs") == [
        "geometry_msgs/Point", "geometry_msgs/Pose", "sd2_msgs/Other", "std_msgs/Header"]


def test_joint_state_schema_matches_rosbag2_concatenation():
    src = MessageDefinitionSource()
    share = Path(sys.prefix) / "share"
    js = (share / "sensor_msgs/msg/JointState.msg").read_text()
    hdr = (share / "std_msgs/msg/Header.msg").read_text()
    tm = (share / "builtin_interfaces/msg/Time.msg").read_text()
    expected = (js + "\n" + SEPARATOR + "\nMSG: std_msgs/Header\n" + hdr
                + "\n" + SEPARATOR + "\nMSG: builtin_interfaces/Time\n" + tm)
    assert src.full_text("sensor_msgs/msg/JointState") == expected
    assert len(SEPARATOR) == 80 and set(SEPARATOR) == {"="}
    with pytest.raises(FileNotFoundError):
        src.full_text("sensor_msgs/msg/NoSuchType")
    with pytest.raises(ValueError):
        src.full_text("not a type")


def test_qos_yaml_is_rosbag2_jazzy_form():
    text = qos_profiles_yaml([QosProfile(history="unknown", depth=0),
                              QosProfile(reliability="best_effort", durability="transient_local",
                                         deadline_ns=1_500_000_000)])
    assert not text.endswith("\n")
    data = yaml.safe_load(text)
    assert data[0] == {
        "history": "unknown", "depth": 0, "reliability": "reliable", "durability": "volatile",
        "deadline": {"sec": 9223372036, "nsec": 854775807},
        "lifespan": {"sec": 9223372036, "nsec": 854775807}, "liveliness": "automatic",
        "liveliness_lease_duration": {"sec": 9223372036, "nsec": 854775807},
        "avoid_ros_namespace_conventions": False}
    assert data[1]["deadline"] == {"sec": 1, "nsec": 500_000_000}
    assert data[1]["reliability"] == "best_effort"
    with pytest.raises(ValueError):
        QosProfile(reliability="sometimes")


# ------------------------------------------------------------------ round trip
def write_sample_bag(bag: Path, n_js: int = 300, n_clock: int = 300, n_str: int = 40,
                     chunk_size: int = 2048) -> BagWriter:
    w = BagWriter(bag, chunk_size=chunk_size)
    qos = qos_profiles_yaml([QosProfile()])
    w.add_topic("/joint_states", "sensor_msgs/msg/JointState", qos, "RIHS01_" + "a" * 64)
    w.add_topic("/clock", "rosgraph_msgs/msg/Clock", qos, "")
    w.add_topic("/chatter", "std_msgs/msg/String", qos, "")
    t0 = 1_000_000_000
    for i in range(max(n_js, n_clock, n_str)):
        t = t0 + i * 28_000_000
        if i < n_clock:
            w.write("/clock", serialize(Clock(clock=Time(sec=t // 10**9, nanosec=t % 10**9))), t)
        if i < n_js:
            w.write("/joint_states", serialize(joint_state(i)), t + 1)
        if i < n_str:
            w.write("/chatter", serialize(String(data=f"hello {i}")), t + 2)
    return w


def test_round_trip_with_independent_readers(tmp_path):
    bag = tmp_path / "run1"
    w = write_sample_bag(bag)
    assert w.chunks_written > 5          # small chunks: the file really is chunked
    w.close()
    assert sorted(p.name for p in bag.iterdir()) == ["metadata.yaml", "run1_0.mcap"]
    meta = read_metadata(bag)
    assert meta["version"] == 9 and meta["storage_identifier"] == "mcap"
    assert meta["ros_distro"] == "jazzy"
    assert meta["relative_file_paths"] == ["run1_0.mcap"]
    counts = {t["topic_metadata"]["name"]: t["message_count"]
              for t in meta["topics_with_message_count"]}
    assert counts == {"/joint_states": 300, "/clock": 300, "/chatter": 40}
    assert meta["message_count"] == 640 == meta["files"][0]["message_count"]
    assert meta["starting_time"]["nanoseconds_since_epoch"] == 1_000_000_000
    assert meta["duration"]["nanoseconds"] == 299 * 28_000_000 + 1
    js_meta = [t["topic_metadata"] for t in meta["topics_with_message_count"]
               if t["topic_metadata"]["name"] == "/joint_states"][0]
    assert js_meta["type"] == "sensor_msgs/msg/JointState"
    assert js_meta["serialization_format"] == "cdr"
    assert js_meta["type_description_hash"] == "RIHS01_" + "a" * 64
    assert yaml.safe_load(js_meta["offered_qos_profiles"])[0]["history"] == "keep_last"

    with open(bag / "run1_0.mcap", "rb") as f:
        reader = make_reader(f, validate_crcs=True, decoder_factories=[DecoderFactory()])
        header = reader.get_header()
        assert header.profile == "ros2"
        summary = reader.get_summary()
        assert summary.statistics.message_count == 640
        assert summary.statistics.chunk_count == w.chunks_written
        schemas = {s.name: s for s in summary.schemas.values()}
        assert set(schemas) == {"sensor_msgs/msg/JointState", "rosgraph_msgs/msg/Clock",
                                "std_msgs/msg/String"}
        assert all(s.encoding == "ros2msg" for s in schemas.values())
        js_text = schemas["sensor_msgs/msg/JointState"].data.decode()
        assert js_text.count(SEPARATOR) == 2
        assert "\nMSG: std_msgs/Header\n" in js_text and "\nMSG: builtin_interfaces/Time\n" in js_text
        for ch in summary.channels.values():
            assert ch.message_encoding == "cdr"
            assert set(ch.metadata) == {"offered_qos_profiles", "topic_type_hash"}
        js = [(m.log_time, d) for _, _, m, d in reader.iter_decoded_messages(topics=["/joint_states"])]
    assert len(js) == 300
    for i, (log_time, msg) in enumerate(js):
        assert log_time == 1_000_000_000 + i * 28_000_000 + 1
        assert list(msg.name) == JOINTS
        assert msg.position == pytest.approx([0.001 * i + k for k in range(8)])
        assert msg.header.stamp.sec == i // 100 and msg.header.frame_id == "torso"

    strings = [m.ros_msg.data for m in read_ros2_messages(str(bag / "run1_0.mcap"), topics=["/chatter"])]
    assert strings == [f"hello {i}" for i in range(40)]
    clocks = [m.ros_msg.clock for m in read_ros2_messages(str(bag / "run1_0.mcap"),
                                                          topics=["/clock"])]
    assert clocks[299].sec * 10**9 + clocks[299].nanosec == 1_000_000_000 + 299 * 28_000_000


def test_writer_rejects_bad_input(tmp_path):
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "x").write_text("x")
    with pytest.raises(ValueError, match="not empty"):
        BagWriter(tmp_path / "full")
    with pytest.raises(ValueError, match="chunk_size"):
        BagWriter(tmp_path / "a", chunk_size=10)
    with pytest.raises(ValueError, match="compression"):
        BagWriter(tmp_path / "b", compression="bz2")
    with pytest.raises(ValueError, match="flush_interval"):
        BagWriter(tmp_path / "c", flush_interval_s=float("nan"))
    w = BagWriter(tmp_path / "d")
    with pytest.raises(ValueError, match="unknown topic"):
        w.write("/nothing", b"\x00\x01\x00\x00", 1)
    w.add_topic("/chatter", "std_msgs/msg/String")
    with pytest.raises(ValueError, match="already has type"):
        w.add_topic("/chatter", "std_msgs/msg/Header")
    with pytest.raises(ValueError, match="absolute"):
        w.add_topic("chatter", "std_msgs/msg/String")
    with pytest.raises(ValueError, match="log_time_ns"):
        w.write("/chatter", serialize(String(data="x")), -1)
    with pytest.raises(ValueError, match="log_time_ns"):
        w.write("/chatter", serialize(String(data="x")), 1.5)
    w.close()
    with pytest.raises(ValueError, match="closed"):
        w.write("/chatter", serialize(String(data="x")), 1)
    assert read_metadata(tmp_path / "d")["message_count"] == 0


def test_time_bound_flushes_a_quiet_topic(tmp_path):
    now = [0.0]
    w = BagWriter(tmp_path / "q", chunk_size=1 << 20, flush_interval_s=1.0,
                  clock=lambda: now[0])
    w.add_topic("/chatter", "std_msgs/msg/String")
    w.write("/chatter", serialize(String(data="first")), 10)
    assert not w.flush_if_due()               # younger than 1 s: stays buffered
    assert read_partial(w.path).messages == []
    now[0] = 1.01
    assert w.flush_if_due()                   # a timer in the recorder calls this
    part = read_partial(w.path)
    assert len(part.messages) == 1 and not part.complete
    now[0] = 1.5
    w.write("/chatter", serialize(String(data="second")), 20)
    now[0] = 2.6
    w.write("/chatter", serialize(String(data="third")), 30)  # write() checks the bound too
    assert len(read_partial(w.path).messages) == 3
    w.close()
    assert read_partial(w.path).complete


# ------------------------------------------------------------------ crash + recovery
KILLED_WRITER = textwrap.dedent("""
    import os, signal
    from sd2_bag.mcap_bag import BagWriter
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import JointState
    w = BagWriter({bag!r}, chunk_size=4096)
    w.add_topic('/joint_states', 'sensor_msgs/msg/JointState', '', 'RIHS01_x')
    for i in range(1000):
        m = JointState(); m.name = ['a', 'b']; m.position = [float(i), 2.0]
        w.write('/joint_states', serialize_message(m), 1_000 + i)
        if i == 900:
            break
    print(w.flushed_message_count, w.message_count, flush=True)
    os.kill(os.getpid(), signal.{sig})
""")


def test_a_bag_being_written_is_not_recovered_under_its_writer(tmp_path):
    """recover_if_abandoned (analyze_bag's repair) leaves a live writer's file alone, and a finished bag too."""
    from rclpy.serialization import serialize_message
    from sensor_msgs.msg import JointState
    w = BagWriter(tmp_path / "live", chunk_size=1024)
    w.add_topic("/joint_states", "sensor_msgs/msg/JointState", "", "RIHS01_x")
    for i in range(200):
        m = JointState()
        m.position = [float(i)]
        w.write("/joint_states", serialize_message(m), 1_000 + i)
    assert w.chunks_written > 0 and needs_recovery(tmp_path / "live")
    size = w.path.stat().st_size
    assert being_written(tmp_path / "live") and recover_if_abandoned(tmp_path / "live") is None
    assert w.path.stat().st_size == size and not (tmp_path / "live" / "metadata.yaml").exists()
    w.close()
    assert not being_written(tmp_path / "live") and recover_if_abandoned(tmp_path / "live") is None
    assert read_metadata(tmp_path / "live")["message_count"] == 200


@pytest.mark.parametrize("sig", ["SIGKILL", "SIGTERM"])
def test_killed_writer_leaves_readable_chunks_and_recovers(tmp_path, sig):
    bag = tmp_path / "crashed"
    script = KILLED_WRITER.format(bag=str(bag), sig=sig)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=60, env=dict(os.environ))
    assert out.returncode == -getattr(signal, sig), out.stderr
    flushed, total = map(int, out.stdout.split())
    assert 0 < flushed < total == 901          # some messages were still in the open chunk
    assert needs_recovery(bag) and not being_written(bag)      # the dead writer's lock went with it
    part = read_partial(bag / "crashed_0.mcap")
    assert not part.complete
    assert len(part.messages) == flushed
    assert [m.log_time for m in part.messages] == list(range(1000, 1000 + flushed))

    report = recover_bag(bag)
    assert report.message_count == flushed and not report.was_complete
    assert report.partial_copy is not None and report.partial_copy.exists()
    assert not needs_recovery(bag)
    meta = read_metadata(bag)
    assert meta["message_count"] == flushed
    assert meta["topics_with_message_count"][0]["topic_metadata"]["type_description_hash"] == "RIHS01_x"
    with open(bag / "crashed_0.mcap", "rb") as f:
        reader = make_reader(f, validate_crcs=True, decoder_factories=[DecoderFactory()])
        assert reader.get_summary().statistics.message_count == flushed
        pos = [d.position[0] for _, _, _, d in reader.iter_decoded_messages()]
    assert pos == [float(i) for i in range(flushed)]


# ------------------------------------------------------------------ recorder node
PUBLISHER = textwrap.dedent("""
    import sys, time, rclpy
    from std_msgs.msg import String
    rclpy.init()
    node = rclpy.create_node('talker')
    pub = node.create_publisher(String, '/chatter', 10)
    t0 = time.monotonic()
    while pub.get_subscription_count() == 0 and time.monotonic() - t0 < 20:
        rclpy.spin_once(node, timeout_sec=0.05)
    time.sleep(0.5)
    for i in range({n}):
        pub.publish(String(data=f'msg {{i}}'))
        time.sleep(0.005)
    print('done', flush=True)
    time.sleep(30)
""")


@pytest.mark.graph
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_recorder_node_records_a_publisher(tmp_path, sig):
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               ROS_DOMAIN_ID=str(40 + os.getpid() % 50))
    bag = tmp_path / "rec"
    n = 200
    rec = subprocess.Popen([sys.executable, "-m", "sd2_bag.recorder_node", "--ros-args",
                            "-p", f"bag_dir:={bag}", "-p", "topics:=[/chatter]"],
                           env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    pub = subprocess.Popen([sys.executable, "-c", PUBLISHER.format(n=n)], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert pub.stdout.readline().strip() == "done"
        rec.send_signal(sig)       # right after the last publish: the drain must catch it all
        rec_out, _ = rec.communicate(timeout=20)
        assert rec.returncode == 0, rec_out
    finally:
        for p in (pub, rec):
            if p.poll() is None:
                p.kill()
                p.wait()
    meta = read_metadata(bag)
    assert meta["message_count"] == n, rec_out
    tm = meta["topics_with_message_count"][0]["topic_metadata"]
    assert tm["name"] == "/chatter" and tm["type"] == "std_msgs/msg/String"
    assert tm["type_description_hash"].startswith("RIHS01_")
    assert yaml.safe_load(tm["offered_qos_profiles"])[0]["reliability"] == "reliable"
    data = [m.ros_msg.data for m in read_ros2_messages(str(bag / "rec_0.mcap"))]
    assert data == [f"msg {i}" for i in range(n)]


LISTENER = textwrap.dedent("""
    import sys, time, rclpy
    from std_msgs.msg import String
    from sensor_msgs.msg import JointState
    rclpy.init()
    node = rclpy.create_node('listener')
    got = {'/chatter': [], '/joint_states': []}
    node.create_subscription(String, '/chatter', lambda m: got['/chatter'].append(m.data), 100)
    node.create_subscription(JointState, '/joint_states',
                             lambda m: got['/joint_states'].append(m.position[0]), 1000)
    print('ready', flush=True)
    t0 = time.monotonic()
    while time.monotonic() - t0 < 25 and len(got['/chatter']) < {n_str}:
        rclpy.spin_once(node, timeout_sec=0.05)
    t1 = time.monotonic() + 0.5
    while time.monotonic() < t1:
        rclpy.spin_once(node, timeout_sec=0.05)
    print(len(got['/chatter']), len(got['/joint_states']), got['/chatter'][-1:], flush=True)
""")


@pytest.mark.graph
def test_replay_bag_republishes_recorded_bytes(tmp_path):
    bag = tmp_path / "replay"
    write_sample_bag(bag, n_js=100, n_clock=0, n_str=40).close()
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               ROS_DOMAIN_ID=str(100 + os.getpid() % 50))
    lis = subprocess.Popen([sys.executable, "-c", LISTENER.replace("{n_str}", "40")], env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert lis.stdout.readline().strip() == "ready"
        rep = subprocess.run([sys.executable, str(ROOT / "scripts" / "replay_bag.py"), str(bag),
                              "--max-speed", "--topics", "/chatter", "/joint_states",
                              "--wait", "20"], env=env, capture_output=True, text=True, timeout=60)
        assert rep.returncode == 0, rep.stderr
        out, err = lis.communicate(timeout=40)
    finally:
        if lis.poll() is None:
            lis.kill()
            lis.wait()
    n_str, n_js, last = out.split(maxsplit=2)
    assert (int(n_str), int(n_js)) == (40, 100), err
    assert last.strip() == "['hello 39']"


def test_file_cut_inside_a_chunk_keeps_the_chunks_before(tmp_path):
    w = write_sample_bag(tmp_path / "cut", n_js=300, n_clock=0, n_str=0, chunk_size=4096)
    w.close()
    path = w.path
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    chunks = sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset)
    assert len(chunks) >= 4
    third = chunks[2]
    # messages in the first two chunks, from their log-time ranges (one message per log time)
    with open(path, "rb") as f:
        times = [m.log_time for _, _, m in make_reader(f).iter_messages()]
    before = sum(1 for t in times if t <= chunks[1].message_end_time)
    data = path.read_bytes()
    path.write_bytes(data[:third.chunk_start_offset + third.chunk_length // 2])
    part = read_partial(path)
    assert not part.complete and part.error
    assert len(part.messages) == before > 0
    report = recover_bag(tmp_path / "cut", keep_partial=False)
    assert report.message_count == before == read_metadata(tmp_path / "cut")["message_count"]
    assert sorted(p.name for p in (tmp_path / "cut").iterdir()) == ["cut_0.mcap", "metadata.yaml"]
