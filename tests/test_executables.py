"""Every node executable starts, declares its parameters and exits cleanly on SIGINT.

Each is where `ros2 run` looks for it (ament index prefix +
lib/<pkg>/<exe>). Run in subprocesses, as a user would.
"""
import os
import signal
import subprocess
import time

import pytest
import rclpy
from ament_index_python.packages import get_package_prefix
from rcl_interfaces.srv import ListParameters
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

pytestmark = pytest.mark.graph

NODES = [("sd2_sim", "sim_node"), ("sd2_control", "pi_controller"), ("sd2_control", "gait_memory"),
         ("sd2_learning", "adaptive_unit"), ("sd2_bag", "recorder")]


def declared(exe):
    """Return the parameters each node must have declared once it is up."""
    if exe == "sim_node":
        from sd2_sim.config import SIM_SPECS
        return set(SIM_SPECS)
    if exe == "pi_controller":
        from sd2_control.config import PI_SPECS
        return set(PI_SPECS)
    if exe == "gait_memory":
        from sd2_control.config import GAIT_SPECS
        return set(GAIT_SPECS)
    if exe == "adaptive_unit":
        from sd2_learning.config import AU_SPECS
        return set(AU_SPECS)
    return {"bag_dir", "topics", "exclude", "chunk_size", "compression", "queue_depth"}


def ros2_run_path(pkg, exe):
    return os.path.join(get_package_prefix(pkg), "lib", pkg, exe)


def parameters_when_up(exe, proc, log, timeout=60.0):
    """Readiness from the graph, not from log text.

    The node's list_parameters service answers only once its constructor
    has finished and it spins.
    """
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = Node("exe_probe", context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    try:
        cli = node.create_client(ListParameters, f"/{exe}/list_parameters")
        end = time.monotonic() + timeout
        while time.monotonic() < end and not cli.service_is_ready():
            assert proc.poll() is None, f"{exe} exited early:\n{log.read_text()}"
            ex.spin_once(timeout_sec=0.1)
        assert cli.service_is_ready(), f"{exe} never came up:\n{log.read_text()}"
        fut = cli.call_async(ListParameters.Request())
        while time.monotonic() < end and not fut.done():
            ex.spin_once(timeout_sec=0.1)
        assert fut.done(), f"{exe} did not answer list_parameters"
        return set(fut.result().result.names)
    finally:
        ex.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)


@pytest.mark.parametrize("pkg,exe", NODES)
def test_executable_starts_and_stops_on_sigint(pkg, exe, tmp_path):
    path = ros2_run_path(pkg, exe)
    assert os.access(path, os.X_OK), path
    args = [path, "--ros-args"]
    if exe == "recorder":
        args += ["-p", f"bag_dir:={tmp_path / 'bag'}"]
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    log = tmp_path / "out.log"
    with open(log, "w") as f:
        p = subprocess.Popen(args, stdout=f, stderr=subprocess.STDOUT, env=env, cwd=tmp_path)
    try:
        names = parameters_when_up(exe, p, log)
        assert declared(exe) <= names, declared(exe) - names
        p.send_signal(signal.SIGINT)
        rc = p.wait(timeout=15)
    finally:
        if p.poll() is None:
            p.kill()
    out = log.read_text()
    assert rc == 0, f"{exe} exit code {rc}:\n{out}"
    assert "Traceback" not in out, out


def test_bad_parameter_is_a_clear_error(tmp_path):
    """A parameter outside its range stops the node with a message, not a traceback."""
    p = subprocess.run([ros2_run_path("sd2_learning", "adaptive_unit"), "--ros-args", "-p", "pp:=9"],
                       capture_output=True, text=True, timeout=30, cwd=tmp_path)
    out = p.stdout + p.stderr
    assert p.returncode != 0
    assert "pp" in out and ("range" in out.lower() or "outside" in out), out


def test_env_script_gives_a_working_shell():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = {k: v for k, v in os.environ.items()
           if k not in ("AMENT_PREFIX_PATH", "PYTHONPATH", "LD_LIBRARY_PATH", "VIRTUAL_ENV",
                        "_ROS_WHEELS_BOOTSTRAP_COMPLETE", "COLCON_PREFIX_PATH", "CMAKE_PREFIX_PATH")}
    env["PATH"] = "/usr/local/bin:/usr/bin:/bin:" + env.get("PATH", "")
    code = ("import rclpy, sd2_msgs.msg, mujoco, mcap, numpy, os; "
            "print('OK', os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'], sd2_msgs.msg.FootForces.__name__)")
    p = subprocess.run(["bash", "-c", f"source scripts/env.sh && python -c \"{code}\""],
                       cwd=root, env=env, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "OK LOCALHOST FootForces" in p.stdout
