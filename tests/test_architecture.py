"""The package rule (robot-side packages never depend on the simulator or on bringup) and relative topic names.

A node namespaced and remapped with `--ros-args` publishes and listens
where it is told.
"""
import os
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import rclpy
from ament_index_python.packages import get_package_prefix
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from sensor_msgs.msg import JointState

from sd2_common.robot import JOINT_NAMES
from sd2_common.ros_utils import LOCKSTEP_QOS, to_stamp
from sd2_msgs.msg import JointCommand

SRC = Path(__file__).resolve().parents[1] / "ros2_ws" / "src"
ROBOT_SIDE = ("sd2_common", "sd2_control", "sd2_learning")
SIM_SIDE = {"sd2_sim", "sd2_bringup", "sd2_bag", "python3-mujoco"}


def depends(pkg: str) -> set[str]:
    root = ET.parse(SRC / pkg / "package.xml").getroot()
    return {e.text for e in root if e.tag.endswith("depend")}


@pytest.mark.parametrize("pkg", ROBOT_SIDE)
def test_robot_side_packages_do_not_depend_on_the_simulator(pkg):
    assert depends(pkg) & SIM_SIDE == set(), depends(pkg)


def test_nothing_depends_on_bringup():
    others = [p.name for p in SRC.iterdir() if (p / "package.xml").exists() and p.name != "sd2_bringup"]
    assert len(others) >= 6
    assert [p for p in others if "sd2_bringup" in depends(p)] == []


def test_the_package_graph_in_the_docs_is_current():
    root = SRC.parents[1]
    p = subprocess.run([sys.executable, str(root / "scripts" / "package_graph.py"), "--check"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stdout + p.stderr


def test_robot_side_modules_import_without_mujoco_or_the_simulator():
    code = f"""
import importlib, pkgutil, sys
sys.modules['mujoco'] = None          # import mujoco now raises ImportError
n = 0
for pkg in {ROBOT_SIDE!r}:
    p = importlib.import_module(pkg)
    for m in pkgutil.walk_packages(p.__path__, pkg + '.'):
        importlib.import_module(m.name)
        n += 1
        assert 'sd2_sim' not in sys.modules, m.name + ' pulled in sd2_sim'
print('modules', n)
"""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr
    # every node and core: 4 + 8 + 5 modules at the time of writing
    assert int(p.stdout.split()[-1]) >= 15, p.stdout


def spin_until(executor, cond, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end and not cond():
        executor.spin_once(timeout_sec=0.05)
    return cond()


@pytest.mark.graph
def test_pi_controller_namespaced_and_remapped(tmp_path):
    """-r __ns:=/robot1 -r joint_commands:=cmd_remapped.

    The PI listens on /robot1/joint_states and /robot1/joint_setpoints
    and answers on /robot1/cmd_remapped (and nowhere else).
    """
    exe = os.path.join(get_package_prefix("sd2_control"), "lib", "sd2_control", "pi_controller")
    log = tmp_path / "pi.log"
    with open(log, "w") as f:
        proc = subprocess.Popen([exe, "--ros-args", "-r", "__ns:=/robot1", "-r", "joint_commands:=cmd_remapped"],
                                stdout=f, stderr=subprocess.STDOUT, env=dict(os.environ, PYTHONUNBUFFERED="1"))
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = Node("arch_probe", context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    try:
        got = []
        node.create_subscription(JointCommand, "/robot1/cmd_remapped", got.append, LOCKSTEP_QOS)
        pub_js = node.create_publisher(JointState, "/robot1/joint_states", LOCKSTEP_QOS)
        pub_sp = node.create_publisher(JointState, "/robot1/joint_setpoints", LOCKSTEP_QOS)

        def connected():
            assert proc.poll() is None, log.read_text()
            return (node.count_publishers("/robot1/cmd_remapped") == 1
                    and node.count_subscribers("/robot1/joint_states") == 1
                    and node.count_subscribers("/robot1/joint_setpoints") == 1)

        assert spin_until(ex, connected, 30), log.read_text()
        topics = {t for t, _ in node.get_topic_names_and_types()}
        assert "/joint_commands" not in topics and "/robot1/joint_commands" not in topics
        stamp = to_stamp(28_000_000)
        js = JointState(name=list(JOINT_NAMES), position=[0.0] * 8)
        js.header.stamp = stamp
        sp = JointState(name=list(JOINT_NAMES), position=[0.01] + [0.0] * 7)
        sp.header.stamp = stamp
        pub_sp.publish(sp)
        pub_js.publish(js)
        assert spin_until(ex, lambda: len(got) >= 1, 20), log.read_text()
        c = got[0]
        assert (c.header.stamp.sec, c.header.stamp.nanosec) == (0, 28_000_000)
        assert list(c.name) == list(JOINT_NAMES)
        # p = 200 V/rad on the left hip pitch: at least the proportional 2 V, the rest 0
        assert c.command[0] >= 2.0 and all(x == 0.0 for x in c.command[1:])
    finally:
        ex.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
        proc.send_signal(signal.SIGINT)
        try:
            assert proc.wait(timeout=15) == 0, log.read_text()
        finally:
            if proc.poll() is None:
                proc.kill()
