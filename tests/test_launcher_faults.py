"""The launcher against faults from outside (issue #12).

A ROS domain that another graph already uses, and a launcher killed with SIGKILL.
"""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from mcap.reader import make_reader

from sd2_bringup.launcher import LaunchError, choose_domain, free_domain_id, nodes_on_domain
from sd2_common import ros_utils

pytestmark = pytest.mark.graph
ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def busy_domain():
    """Start a sim_node (lockstep: idle until ~/start) alone on a domain of its own."""
    from ament_index_python.packages import get_package_prefix
    exe = os.path.join(get_package_prefix("sd2_sim"), "lib", "sd2_sim", "sim_node")
    d = free_domain_id(10 + (os.getpid() * 7) % 80)
    p = subprocess.Popen([exe], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
                         env=dict(os.environ, ROS_DOMAIN_ID=str(d)))
    deadline = time.monotonic() + 60
    while "sim_node" not in nodes_on_domain(d, 1.0):     # started (mujoco, model) and discovered
        assert time.monotonic() < deadline and p.poll() is None, "the sim_node did not come up"
    yield d
    p.send_signal(signal.SIGINT)
    p.wait(timeout=15)


def test_an_explicit_busy_domain_is_refused_naming_it(busy_domain):
    with pytest.raises(LaunchError, match=rf"ROS domain {busy_domain} is in use: nodes sim_node"):
        choose_domain(str(busy_domain))
    with pytest.raises(LaunchError, match="in use"):       # $ROS_DOMAIN_ID counts as explicit
        choose_domain(None, env={"ROS_DOMAIN_ID": str(busy_domain)})
    assert choose_domain(str(busy_domain), join=True, listen_s=0.1) == busy_domain
    assert free_domain_id(busy_domain, listen_s=5.0) != busy_domain


def test_run_stack_on_a_busy_domain_exits_2_without_a_folder(busy_domain, tmp_path):
    out = tmp_path / "second"
    p = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk", "--steps", "1",
                        "--domain-id", str(busy_domain), "--out", str(out)],
                       capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert p.returncode == 2, p.stderr
    assert f"ROS domain {busy_domain} is in use" in p.stderr and "--join" in p.stderr
    assert "Traceback" not in p.stderr and not out.exists()


def test_default_domain_is_ros_domain_id_else_0():
    assert choose_domain(None, join=True, env={}) == 0
    assert choose_domain(None, join=True, env={"ROS_DOMAIN_ID": "17"}) == 17
    with pytest.raises(LaunchError, match="not an integer"):
        choose_domain(None, join=True, env={"ROS_DOMAIN_ID": "x"})


def _wait_recording(out: Path, timeout=180.0):
    log = out / "logs" / "recorder.log"
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if log.exists() and "messages: " in log.read_text(errors="replace"):
            return
        time.sleep(0.5)
    raise AssertionError("the graph never started recording")


def _kill_9_and_find_survivors(p: subprocess.Popen, out: Path) -> str:
    """SIGKILL run_stack `p`; return the pids of processes of its run folder still alive 10 s later ('' if none).

    Survivors are SIGKILLed after (only this test's own run folder), so that a failing test leaves none.
    """
    p.kill()
    p.wait()
    deadline, left = time.monotonic() + 10.0, "?"
    while time.monotonic() < deadline:
        left = subprocess.run(["pgrep", "-f", str(out)], capture_output=True, text=True).stdout.strip()
        if not left:
            break
        time.sleep(0.25)
    if left:
        subprocess.run(["pkill", "-KILL", "-f", str(out)])
    return left


@pytest.mark.parametrize("when", ["starting", "running"])
def test_kill_9_of_the_launcher_leaves_no_node_and_a_readable_bag(tmp_path, when):
    """Kill -9 a static round mid-run (as the acceptance check does), or while its nodes start.

    While its nodes are still starting (importing, building their cores): no node
    survives, the bag is finished, and no result file could pass for a good one.
    """
    out = tmp_path / "killed"
    p = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "static", "--slope", "7",
                          "--seed", "9", "--domain-id", "auto", "--out", str(out)], cwd=ROOT,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if when == "running":
        _wait_recording(out)
    else:
        deadline = time.monotonic() + 120
        while not (out / "logs" / "adaptive_unit.log").exists():     # every process spawned
            assert time.monotonic() < deadline
            time.sleep(0.05)
    left = _kill_9_and_find_survivors(p, out)
    assert not left, f"node processes outlived the launcher: {left}"
    for name in ("sim_node", "pi_controller", "gait_memory", "adaptive_unit", "recorder"):
        assert "is gone; " in (out / "logs" / f"{name}.log").read_text(errors="replace"), name
    # the unfinished round's neuron values are marked, not left as a good result
    assert not list(out.glob("neurons_*.json")) and not list(out.glob("learned_gaits*.yaml"))
    if when == "starting":
        return          # the bag may not hold a message yet
    assert (out / "neurons_round1.json.failed").exists()
    # the recorder finished the bag itself: metadata written, CRCs valid, counts equal
    meta = yaml.safe_load((out / "bag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert not list((out / "bag").glob("*.partial"))
    with open(next((out / "bag").glob("*.mcap")), "rb") as f:
        n = sum(1 for _ in make_reader(f, validate_crcs=True).iter_messages())
    assert n == meta["message_count"] > 0
    a = subprocess.run([sys.executable, str(ROOT / "scripts" / "analyze_bag.py"), str(out)],
                       capture_output=True, text=True, timeout=300)
    assert a.returncode == 0, a.stderr


def test_kill_9_of_a_composed_launcher_leaves_no_node_and_analyze_bag_finishes_its_bag(tmp_path):
    """--compose records in run_stack's own process: a kill -9 takes the recorder with it.

    The container stops by itself, and analyze_bag.py finishes the bag in place (the writer's lock is
    gone), after which a strict reader (CRCs, summary) reads every message metadata.yaml counts.
    """
    out = tmp_path / "killed_composed"
    p = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk", "--steps", "3",
                          "--compose", "events", "--domain-id", "auto", "--out", str(out)], cwd=ROOT,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 180
    while not any(f.stat().st_size > 200_000 for f in (out / "bag").glob("*.mcap")):   # chunks written
        assert time.monotonic() < deadline and p.poll() is None, "the graph never started recording"
        time.sleep(0.25)
    left = _kill_9_and_find_survivors(p, out)
    assert not left, f"the container outlived the launcher: {left}"
    assert not (out / "bag" / "metadata.yaml").exists()
    a = subprocess.run([sys.executable, str(ROOT / "scripts" / "analyze_bag.py"), str(out)],
                       capture_output=True, text=True, timeout=300)
    assert a.returncode == 0, a.stderr
    assert "recovered" in a.stdout
    meta = yaml.safe_load((out / "bag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert len(list((out / "bag").glob("*.mcap*"))) == 1
    with open(next((out / "bag").glob("*.mcap")), "rb") as f:
        n = sum(1 for _ in make_reader(f, validate_crcs=True).iter_messages())
    assert n == meta["message_count"] > 1000


def test_sigterm_is_reported_as_terminated(tmp_path):
    import json
    out = tmp_path / "term"
    p = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk", "--steps", "5",
                          "--domain-id", "auto", "--out", str(out)], cwd=ROOT,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    _wait_recording(out)
    p.terminate()
    _, err = p.communicate(timeout=120)
    assert p.returncode == 143, err
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "terminated" and s["error"] == "terminated by SIGTERM"
    assert "interrupted by the user" not in err
    left = subprocess.run(["pgrep", "-f", str(out)], capture_output=True, text=True).stdout.strip()
    assert not left


def test_a_node_refuses_a_parameter_it_does_not_declare(tmp_path):
    """Refuse an undeclared name.

    The rclpy layer ignores a --params-file or -p name a node never declares: a typo passed silently.

    Now the node stops, naming it (exit 2).
    """
    from ament_index_python.packages import get_package_prefix
    exe = os.path.join(get_package_prefix("sd2_control"), "lib", "sd2_control", "pi_controller")
    p = subprocess.run([exe, "--ros-args", "-p", "p_gain_typo:=1.0"], capture_output=True, text=True,
                       timeout=60, env=dict(os.environ))
    assert p.returncode == 2, p.stdout + p.stderr
    assert "pi_controller: unknown parameter(s) ['p_gain_typo']" in p.stdout + p.stderr
    assert "Traceback" not in p.stdout + p.stderr


HUNG_TEARDOWN = """
import ctypes, sys
from rclpy.node import Node
from sd2_common import ros_utils

class Stuck(Node):
    def __init__(self):
        super().__init__("stuck_teardown")
        print("spinning", flush=True)

    def destroy_node(self):
        # sleep(30) through ctypes.PyDLL keeps the GIL, as a C++ call that does not release it would
        ctypes.PyDLL(None).sleep(30)

sys.exit(ros_utils.spin_node(Stuck, ["stuck"]))
"""


def test_a_teardown_hung_with_the_gil_held_exits_with_its_stack_before_the_launchers_sigterm(tmp_path):
    """The launcher SIGTERMs a node 10 s after SIGINT; the Python guard cannot run while the GIL is held.

    faulthandler prints the stacks, then the kernel ends the process (SIGALRM): TEARDOWN_EXIT, which the
    launcher counts as a clean run whose teardown was cut short, not as a failed node.
    """
    script = tmp_path / "stuck.py"
    script.write_text(HUNG_TEARDOWN)
    p = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert p.stdout.readline().strip() == "spinning"
        p.send_signal(signal.SIGINT)
        t0 = time.monotonic()
        out, _ = p.communicate(timeout=20)
        took = time.monotonic() - t0
    finally:
        p.kill()
    assert p.returncode == ros_utils.TEARDOWN_EXIT, (p.returncode, out)
    assert 6.0 < took < 10.0, (took, out)         # TEARDOWN_TIMEOUT_S + 2 s, before the launcher's 10 s
    assert "Timeout" in out and "destroy_node" in out, out    # faulthandler's dump names the stuck call


def test_a_frozen_node_stops_the_lockstep_walk_with_a_stall_error(tmp_path):
    """SIGSTOP the PI controller mid-walk: in lockstep the simulator then waits for a command for ever.

    Every process stays alive, so only the simulated time tells: the launcher stops the run after
    --stall-timeout s without a tick (not the 3000 s wall timeout), says why, and leaves no process.
    """
    import json
    out = tmp_path / "stall"
    p = subprocess.Popen([sys.executable, str(ROOT / "scripts" / "run_stack.py"), "level-walk", "--steps", "30",
                          "--stall-timeout", "5", "--domain-id", "auto", "--out", str(out)], cwd=ROOT,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    _wait_recording(out)
    pids = [int(x) for x in subprocess.run(["pgrep", "-f", f"pi_controller.*{out}"], capture_output=True,
                                           text=True).stdout.split()]
    assert pids, "no pi_controller process of this run"
    for pid in pids:
        os.kill(pid, signal.SIGSTOP)
    t0 = time.monotonic()
    try:
        _, err = p.communicate(timeout=120)
    finally:
        for pid in pids:
            try:
                os.kill(pid, signal.SIGCONT)
            except ProcessLookupError:
                pass
    assert p.returncode == 1, err
    assert "simulated time has not moved for" in err and time.monotonic() - t0 < 60, err
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "error" and "simulated time has not moved" in s["error"], s["error"]
    assert s["ticks"] > 0 and s["steps_completed"] < 30 and not s["fell"]      # stopped mid-walk, standing
    left = subprocess.run(["pgrep", "-f", str(out)], capture_output=True, text=True).stdout.strip()
    assert not left
