"""The shared pieces every node uses: parameters, seeds, files, topic names, joint order, tick pairing."""
import json
import math

import numpy as np
import pytest

from sd2_common import topics
from sd2_common.fileio import atomic_write_text, nan_to_none, none_to_nan, write_json
from sd2_common.params import resolve, round_seed
from sd2_common.robot import JOINT_NAMES, N_JOINTS, by_joint_name
from sd2_common.ticks import TickPairer, judging_state

SPECS = {"gain": (1.0, "a gain", (0.0, 10.0)), "slope": (math.nan, "NaN: unknown", (-20.0, 20.0)),
         "names": (["a"], "a list", None)}


def test_resolve_overlays_checks_ranges_and_refuses_unknown_names():
    p = resolve(SPECS, {"gain": 2, "names": ["b", "c"]}, "n")
    assert p["gain"] == 2.0 and p["names"] == ["b", "c"]
    assert math.isnan(resolve(SPECS, {}, "n")["slope"])            # NaN allowed where the default is NaN
    with pytest.raises(ValueError, match="unknown"):
        resolve(SPECS, {"gian": 2.0}, "n")
    with pytest.raises(ValueError, match="outside"):
        resolve(SPECS, {"gain": 11.0}, "n")
    with pytest.raises(ValueError, match="finite"):
        resolve(SPECS, {"gain": math.inf}, "n")


def test_round_seeds_are_fixed_and_differ_by_round_and_stream():
    a = round_seed(3, 1, "adaptive_unit")
    assert a == round_seed(3, 1, "adaptive_unit") and 0 <= a < 2 ** 31
    assert len({a, round_seed(3, 2, "adaptive_unit"), round_seed(3, 1, "sim_node")}) == 3
    with pytest.raises(ValueError):
        round_seed(3, 1, "nobody")


def test_files_are_written_whole_and_json_has_no_nan(tmp_path):
    p = tmp_path / "x.json"
    write_json(p, {"a": np.array([1.0, math.nan]), "b": np.float64(math.inf)})
    assert json.loads(p.read_text()) == {"a": [1.0, None], "b": None}
    assert [q.name for q in tmp_path.iterdir()] == ["x.json"]      # no temporary file left
    atomic_write_text(p, "new")
    assert p.read_text() == "new"
    back = none_to_nan(nan_to_none([1.0, math.nan]))
    assert back[0] == 1.0 and math.isnan(back[1])


def test_topic_names_are_relative_except_clock():
    names = [v for k, v in vars(topics).items() if k.isupper() and isinstance(v, str)]
    assert topics.CLOCK == "/clock"
    assert all(not n.startswith("/") for n in names if n != topics.CLOCK)
    assert topics.resolved(topics.FOOT_FORCES, "/robot1") == "/robot1/foot_forces"


def test_named_joint_values_come_back_in_the_conventions_order():
    assert N_JOINTS == len(JOINT_NAMES) == 8
    q = by_joint_name(list(reversed(JOINT_NAMES)), [float(k) for k in range(8)])
    np.testing.assert_array_equal(q, np.arange(8.0)[::-1])
    with pytest.raises(ValueError):
        by_joint_name(JOINT_NAMES[:7], [0.0] * 7)


def test_forces_pair_with_the_state_of_the_previous_period():
    assert judging_state([0, 10, 20], [10, 10, 10], 30) == (2, True)
    assert judging_state([0, 10], [10, 10], 40) == (1, False)        # the state of t - period is missing
    assert judging_state([5], [10], 5) == (-1, False)
    p = TickPairer()
    p.add_forces(0, "f0")
    p.add_forces(10, "f10")
    assert list(p.ready()) == [(0, "f0", None)]          # the first forces have no state; 10 waits for it
    p.add_state(0, "s0", 10)
    assert list(p.ready()) == [(10, "f10", "s0")]
    assert not p.add_forces(10, "f10 again")             # each stamp is handed out once


def test_localhost_profile_only_on_localhost_and_never_over_the_users(tmp_path, monkeypatch):
    from sd2_common.discovery import LOCALHOST_PROFILE, PROFILE_VARS, localhost_profile
    monkeypatch.chdir(tmp_path)
    env = localhost_profile({})
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST" and env[PROFILE_VARS[0]] == str(LOCALHOST_PROFILE)
    assert LOCALHOST_PROFILE.is_file() and "leaseAnnouncement" in LOCALHOST_PROFILE.read_text()
    assert PROFILE_VARS[0] not in localhost_profile({"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"})
    for var in PROFILE_VARS:          # the user's profile (even an empty variable) wins
        assert localhost_profile({var: "/mine.xml"}) == {var: "/mine.xml", "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    (tmp_path / "DEFAULT_FASTRTPS_PROFILES.xml").write_text("<dds/>")
    assert PROFILE_VARS[0] not in localhost_profile({})


def test_a_nodes_executor_is_named_before_ros_args_and_an_unknown_one_is_refused():
    from sd2_common.ros_utils import executor_choice
    assert executor_choice(["sim_node", "--ros-args", "-p", "x:=1"]) == "single"     # rclpy.spin's
    assert executor_choice(["sim_node", "--executor", "events", "--ros-args", "-p", "x:=1"]) == "events"
    # after --ros-args it is a ROS argument, not ours
    assert executor_choice(["sim_node", "--ros-args", "-p", "executor:=events"]) == "single"
    for bad in (["n", "--executor", "multi"], ["n", "--executor"]):
        with pytest.raises(ValueError, match="single, events"):
            executor_choice(bad)
