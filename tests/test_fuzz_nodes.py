"""A bounded fuzz test per node (issue #12).

Random and adversarial messages (NaN, inf, wrong lengths, unknown or repeated joint
names, extreme values, impossible fields, stamps far in the future) into a running node
on a ROS domain of its own. Then: the process is alive, nothing was applied (no output
for a bad input; the next good input gives exactly what a fresh core gives), each
rejection is counted once under its reason (the node's ~/rejections equals the count of
each kind sent), and a re-sent lockstep message is answered again with the same output.

Each test sends FUZZ messages (seeded), in a few seconds.
"""
import json
import math
import os
import signal
import subprocess
import time
from collections import Counter
from contextlib import contextmanager

import numpy as np
import pytest
import rclpy
from ament_index_python.packages import get_package_prefix
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState
from std_srvs.srv import Trigger

from sd2_bringup.launcher import free_domain_id
from sd2_common.checks import DEFAULT_BANDS
from sd2_common.robot import JOINT_NAMES
from sd2_common.ros_utils import LOCKSTEP_QOS, to_stamp
from sd2_learning.adaptive_unit_node import NO_IMU_WARN_S
from sd2_msgs.msg import FootForces, GaitState, JointCommand, PPCorrection

pytestmark = pytest.mark.graph
FUZZ = 120
S = 10**9
NOW = 100 * S           # the test's /clock
N = list(JOINT_NAMES)


class Harness:
    """One node process and a test node on a free domain of their own."""

    def __init__(self, pkg, exe, tmp_path, *params):
        self.domain = free_domain_id(10 + (os.getpid() * 13) % 80)
        self.log = tmp_path / f"{exe}.log"
        path = os.path.join(get_package_prefix(pkg), "lib", pkg, exe)
        cmd = [path, "--ros-args", *sum((["-p", p] for p in params), [])]
        with open(self.log, "w") as f:
            self.p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT,
                                      env=dict(os.environ, PYTHONUNBUFFERED="1", ROS_DOMAIN_ID=str(self.domain)))
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=self.domain)
        self.node = Node("fuzzer", context=self.ctx)
        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        self.got: dict[str, list] = {}
        self.clock = self.node.create_publisher(Clock, "/clock", LOCKSTEP_QOS)
        self.name = exe

    def sub(self, typ, topic):
        self.got[topic] = []
        self.node.create_subscription(typ, topic, self.got[topic].append, LOCKSTEP_QOS)

    def pub(self, typ, topic):
        return self.node.create_publisher(typ, topic, LOCKSTEP_QOS)

    def spin(self, seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.ex.spin_once(timeout_sec=0.02)

    def until(self, cond, timeout=30.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not cond():
            self.ex.spin_once(timeout_sec=0.02)
        return cond()

    def wait_matched(self, publisher, n=1, clock=True):
        for pub in (publisher, self.clock) if clock else (publisher,):
            assert self.until(lambda: pub.get_subscription_count() >= n, 60), \
                f"{self.name} did not come up: {self.log.read_text()[-2000:]}"

    def tick_clock(self, ns=NOW):
        self.clock.publish(Clock(clock=to_stamp(ns)))

    def rejections(self) -> dict:
        c = self.node.create_client(Trigger, f"/{self.name}/rejections")
        assert c.wait_for_service(timeout_sec=20)
        f = c.call_async(Trigger.Request())
        assert self.until(f.done, 20)
        return json.loads(f.result().message)

    def fuzz(self, seed, message, clock=True):
        """Send FUZZ messages; ``message(k, rng)`` returns (publisher, message, kind, stamp ns).

        Returns how many of each kind were sent (what ~/rejections must count).
        """
        rng = np.random.default_rng(seed)
        sent = Counter()
        for k in range(FUZZ):
            if clock:
                self.tick_clock()              # as the sim does every tick
            pub, m, kind, stamp = message(k, rng)
            m.header.stamp = to_stamp(stamp)
            pub.publish(m)
            sent[kind] += 1
        return sent

    def close(self):
        alive = self.p.poll() is None
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.ctx)
        self.p.send_signal(signal.SIGINT)
        rc = self.p.wait(timeout=20)
        assert alive, f"{self.name} crashed: {self.log.read_text()[-2000:]}"
        assert rc == 0


@contextmanager
def harness(tmp_path, pkg, exe, *params, subs=(), pubs=(), clock=True):
    """Start node ``exe``, subscribe to ``subs``, publish on ``pubs`` once it listens; stop it after.

    Yields the Harness and the publishers. With ``clock`` the test owns /clock
    (at NOW) as the sim would; without, the node does.
    """
    h = Harness(pkg, exe, tmp_path, *params)
    try:
        for typ, topic in subs:
            h.sub(typ, topic)
        out = [h.pub(typ, topic) for typ, topic in pubs]
        for pub in out:
            h.wait_matched(pub, clock=clock)
        if clock:
            h.tick_clock()
            h.spin(0.5)
        yield h, out
    finally:
        h.close()


# ---- adversarial joint vectors: (names, values, expected reason)
def bad_joint_vector(rng, limit):
    kind = rng.choice(["wrong_length", "unknown_names", "non_finite", "out_of_band"])
    v = list(rng.uniform(-0.1, 0.1, 8))
    names = list(N)
    if kind == "wrong_length":
        n = int(rng.choice([0, 1, 7, 9, 64]))
        v = list(rng.uniform(-0.1, 0.1, n))
        names = (names * 9)[:n] if rng.random() < 0.5 else names
    elif kind == "unknown_names":
        j = int(rng.integers(8))
        names[j] = rng.choice(["knee", "", N[(j + 1) % 8], "left_hip_pitch "])
    elif kind == "non_finite":
        v[int(rng.integers(8))] = float(rng.choice([math.nan, math.inf, -math.inf]))
    else:
        v[int(rng.integers(8))] = float(rng.choice([1.0, -1.0])) * float(rng.choice([limit * 1.5, 1e6, 1e300]))
    return names, v, kind


def test_fuzz_pi_controller(tmp_path):
    limit = max(DEFAULT_BANDS.joint_limit_rad) + DEFAULT_BANDS.joint_margin_rad
    with harness(tmp_path, "sd2_control", "pi_controller", "use_sim_time:=true",
                 subs=[(JointCommand, "/joint_commands")],
                 pubs=[(JointState, "/joint_states"), (JointState, "/joint_setpoints")]) as (h, (js, sp)):
        def message(k, rng):
            stamp = NOW + k * 28_000_000
            if rng.random() < 0.2:                          # good values, stamp far ahead
                names, v, kind = N, [0.0] * 8, "future_stamp"
                stamp = NOW + int(rng.choice([5, 1000, 10**6])) * S
            else:
                names, v, kind = bad_joint_vector(rng, limit)
            return (js if rng.random() < 0.5 else sp), JointState(name=names, position=v), kind, stamp
        sent = h.fuzz(12, message)
        # a valid pair: the command is the fresh controller's first output
        q, r = np.linspace(-0.1, 0.1, 8), np.linspace(0.05, -0.05, 8)
        t = NOW + FUZZ * 28_000_000
        h.tick_clock(t)
        h.spin(0.3)
        for pub, vals in ((sp, r), (js, q)):
            m = JointState(name=N, position=[float(x) for x in vals])
            m.header.stamp = to_stamp(t)
            pub.publish(m)
        assert h.until(lambda: len(h.got["/joint_commands"]) >= 1)
        h.spin(0.5)
        cmds = h.got["/joint_commands"]
        assert len(cmds) == 1, "a malformed message produced a command"
        from sd2_control.config import pi_from_params
        _, pi, _ = pi_from_params({})
        want = pi.compute(r, q, 0.028)
        assert np.array_equal(np.array(cmds[0].command), want)
        # the sim re-sends the state (our command was lost): the same command again
        m = JointState(name=N, position=[float(x) for x in q])
        m.header.stamp = to_stamp(t)
        js.publish(m)
        assert h.until(lambda: len(h.got["/joint_commands"]) >= 2)
        assert list(cmds[1].command) == list(cmds[0].command) and cmds[1].header.stamp == cmds[0].header.stamp
        assert h.rejections() == dict(sent)
        assert sum(sent.values()) == FUZZ


def test_fuzz_gait_memory(tmp_path):
    with harness(tmp_path, "sd2_control", "gait_memory", "use_sim_time:=true",
                 subs=[(JointState, "/joint_setpoints"), (GaitState, "/gait_state")],
                 pubs=[(JointState, "/joint_states"), (PPCorrection, "/pp_corrections")]) as (h, (js, pc)):
        def message(k, rng):
            stamp = NOW
            if rng.random() < 0.7:         # corrections to PP0, the posture the first setpoint shows
                names, v, kind = bad_joint_vector(rng, DEFAULT_BANDS.correction_max_rad)
                m = PPCorrection(mode=0, pp=0, name=names, delta=v)
                u = rng.random()
                if u < 0.15:
                    m.name, m.delta, m.pp, kind = N, [0.01] * 8, int(rng.choice([8, 200])), "bad_field"
                elif u < 0.3:
                    m.name, m.delta, m.mode, kind = N, [0.01] * 8, int(rng.choice([2, 255])), "bad_field"
                elif u < 0.45:
                    m.name, m.delta, kind = N, [0.01] * 8, "future_stamp"
                    stamp = NOW + 1000 * S
            else:
                names, v, kind = bad_joint_vector(rng, 1.0)
                m = JointState(name=names, position=v)
            return (pc if isinstance(m, PPCorrection) else js), m, kind, stamp
        sent = h.fuzz(13, message)
        h.spin(1.0)
        assert h.got["/joint_setpoints"] == [], "a malformed joint state produced a setpoint"
        m = JointState(name=N, position=[0.0] * 8)
        m.header.stamp = to_stamp(NOW)
        js.publish(m)
        assert h.until(lambda: len(h.got["/joint_setpoints"]) >= 1)
        from sd2_control.config import gait_from_params
        _, walker = gait_from_params({})
        q0, _ = walker.tick()
        assert np.array_equal(np.array(h.got["/joint_setpoints"][0].position), q0), "a bad correction was applied"
        js.publish(m)                                # re-sent: the same setpoint and gait state again
        assert h.until(lambda: len(h.got["/joint_setpoints"]) >= 2 and len(h.got["/gait_state"]) >= 2)
        a, b = h.got["/joint_setpoints"][:2]
        assert list(a.position) == list(b.position) and a.header.stamp == b.header.stamp
        assert h.rejections() == dict(sent)


def good_forces():
    m = FootForces(left_toe=20.0, left_heel=20.0, right_toe=20.0, right_heel=20.0)
    m.header.stamp = to_stamp(NOW)
    return m


def answered_once_the_reading_comes(h, ff, pub, reading, what):
    """Check that forces of NOW wait for their stamp's reading on pub, then are answered (twice if re-sent)."""
    def reading_last():
        h.spin(1.0)
        assert h.got["/pp_corrections"] == [], f"answered before the {what} of its stamp came"
        pub.publish(reading)
    return answered_twice(h, ff, good_forces(), reading_last)


def unanswered_log(h, ff):
    """Send forces for longer than the warning's time (as a lockstep sim re-sends); none answered: the log."""
    end = time.monotonic() + NO_IMU_WARN_S + 1.5
    while time.monotonic() < end:
        ff.publish(good_forces())
        h.spin(0.25)
    assert h.got["/pp_corrections"] == [], "answered without a reading its stamp waits for"
    return h.log.read_text()


def answered_twice(h, ff, m, before_answer):
    """Publish forces m, call before_answer(), expect a correction; re-send m: the same correction again."""
    ff.publish(m)
    before_answer()
    assert h.until(lambda: len(h.got["/pp_corrections"]) >= 1)
    ff.publish(m)                                # re-sent: the same correction again
    assert h.until(lambda: len(h.got["/pp_corrections"]) >= 2)
    a, b = h.got["/pp_corrections"][:2]
    assert a.header.stamp == b.header.stamp == m.header.stamp and list(a.delta) == list(b.delta)
    return a


def test_fuzz_adaptive_unit(tmp_path):
    with harness(tmp_path, "sd2_learning", "adaptive_unit", "use_sim_time:=true", "mode:=static",
                 subs=[(PPCorrection, "/pp_corrections")],
                 pubs=[(FootForces, "/foot_forces"), (GaitState, "/gait_state")]) as (h, (ff, gs)):
        def message(k, rng):
            stamp = NOW + k * 28_000_000
            if rng.random() < 0.6:
                f = list(rng.uniform(0, 40, 4))
                kind = rng.choice(["non_finite", "out_of_band", "future_stamp"])
                if kind == "non_finite":
                    f[int(rng.integers(4))] = float(rng.choice([math.nan, math.inf, -math.inf]))
                elif kind == "out_of_band":
                    f[int(rng.integers(4))] = float(rng.choice([5000.0, 1e9, -100.0]))
                else:
                    stamp = NOW + 1000 * S
                m = FootForces(left_toe=f[0], left_heel=f[1], right_toe=f[2], right_heel=f[3])
                pub = ff
            else:
                m = GaitState(pp=2, phase=2, setpoint_index=0, setpoints_per_phase=250, setpoint_period=0.028)
                kind = "bad_field"
                u = rng.random()
                if u < 0.25:
                    m.phase = int(rng.choice([0, 9, 255]))
                elif u < 0.5:
                    m.pp = 5
                elif u < 0.75:
                    m.setpoint_index = 250 + int(rng.integers(1000))
                else:
                    m.setpoint_period = float(rng.choice([math.nan, -0.028, 0.0, 1e9]))
                    kind = "non_finite" if math.isnan(m.setpoint_period) else "bad_field"
                pub = gs
            return pub, m, kind, stamp
        sent = h.fuzz(14, message)
        h.spin(1.0)
        assert h.got["/pp_corrections"] == [], "a malformed reading was answered"
        a = answered_twice(h, ff, good_forces(), lambda: None)
        assert a.training_step == 0 and not any(a.delta)
        assert h.rejections() == dict(sent)


def test_fuzz_adaptive_unit_imu(tmp_path):
    """Climb mode with the roll reflex: bad /imu readings are counted; forces wait for their stamp's tilt."""
    with harness(tmp_path, "sd2_learning", "adaptive_unit", "use_sim_time:=true", "mode:=climb",
                 "su_seat_reflex:=false", subs=[(PPCorrection, "/pp_corrections")],
                 pubs=[(FootForces, "/foot_forces"), (Imu, "/imu")]) as (h, (ff, imu)):
        def message(k, rng):
            stamp = NOW + (k + 1) * 28_000_000
            q = [0.0, 0.0, 0.0, 1.0]
            kind = rng.choice(["non_finite", "bad_field", "future_stamp"])
            if kind == "non_finite":
                q[int(rng.integers(4))] = float(rng.choice([math.nan, math.inf, -math.inf]))
            elif kind == "bad_field":           # not a unit quaternion
                v = rng.normal(size=4)
                q = list(v / np.linalg.norm(v) * float(rng.choice([0.0, 0.5, 1.01, 3.0, 1e9])))
            else:
                stamp = NOW + 1000 * S
            m = Imu()
            m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = (float(c) for c in q)
            return imu, m, kind, stamp
        sent = h.fuzz(15, message)
        h.spin(1.0)
        assert h.got["/pp_corrections"] == [], "a malformed reading was answered"
        good = Imu()
        good.header.stamp = to_stamp(NOW)
        good.orientation.w = 1.0
        answered_once_the_reading_comes(h, ff, imu, good, "tilt")
        assert h.rejections() == dict(sent)


def test_fuzz_adaptive_unit_joint_states(tmp_path):
    """Climb mode with the seat reflex: bad /joint_states efforts are counted; forces wait for their stamp's."""
    with harness(tmp_path, "sd2_learning", "adaptive_unit", "use_sim_time:=true", "mode:=climb",
                 "su_roll_reflex:=false", subs=[(PPCorrection, "/pp_corrections")],
                 pubs=[(FootForces, "/foot_forces"), (JointState, "/joint_states")]) as (h, (ff, js)):
        def message(k, rng):
            stamp = NOW + (k + 1) * 28_000_000
            if rng.random() < 0.15:
                return js, JointState(name=N, position=[0.0] * 8, effort=[0.0] * 8), "future_stamp", NOW + 1000 * S
            names, v, kind = bad_joint_vector(rng, DEFAULT_BANDS.effort_max_nm)
            return js, JointState(name=names, position=[0.0] * len(v), effort=v), kind, stamp
        sent = h.fuzz(16, message)
        h.spin(1.0)
        assert h.got["/pp_corrections"] == [], "a malformed reading was answered"
        good = JointState(name=N, position=[0.0] * 8, effort=[0.0] * 8)
        good.header.stamp = to_stamp(NOW)
        answered_once_the_reading_comes(h, ff, js, good, "efforts")
        assert h.rejections() == dict(sent)


def test_adaptive_unit_says_why_forces_wait_when_no_efforts_come(tmp_path):
    """Climb mode with the seat reflex on a driver whose /joint_states carry no efforts (or that sends none)."""
    with harness(tmp_path, "sd2_learning", "adaptive_unit", "use_sim_time:=true", "mode:=climb",
                 "su_roll_reflex:=false", subs=[(PPCorrection, "/pp_corrections")],
                 pubs=[(FootForces, "/foot_forces")]) as (h, (ff,)):
        log = unanswered_log(h, ff)
        assert log.count("joint efforts") == 1 and "su_seat_reflex false" in log, log[-2000:]


def test_adaptive_unit_says_why_forces_wait_when_no_imu_comes(tmp_path):
    """Climb mode with the roll reflex on a graph whose simulator does not publish /imu (publish_imu false)."""
    with harness(tmp_path, "sd2_learning", "adaptive_unit", "use_sim_time:=true", "mode:=climb",
                 subs=[(PPCorrection, "/pp_corrections")], pubs=[(FootForces, "/foot_forces")]) as (h, (ff,)):
        log = unanswered_log(h, ff)
        assert log.count("no imu reading") == 1 and "publish_imu true" in log, log[-2000:]


def test_fuzz_sim_node(tmp_path):
    """Lockstep: a bad command never advances the simulation."""
    with harness(tmp_path, "sd2_sim", "sim_node", subs=[(JointState, "/joint_states")],
                 pubs=[(JointCommand, "/joint_commands")], clock=False) as (h, (cmd,)):   # the sim owns the clock
        start = h.node.create_client(Trigger, "/sim_node/start")
        assert start.wait_for_service(timeout_sec=30)
        f = start.call_async(Trigger.Request())
        assert h.until(f.done) and h.until(lambda: len(h.got["/joint_states"]) >= 1)
        t0 = h.got["/joint_states"][0].header.stamp
        t0_ns = t0.sec * S + t0.nanosec

        def message(k, rng):
            if rng.random() < 0.15:
                return cmd, JointCommand(mode=int(rng.choice([1, 7])), name=N, command=[0.0] * 8), "wrong_mode", t0_ns
            names, v, kind = bad_joint_vector(rng, 12.0)
            return cmd, JointCommand(mode=0, name=names, command=v), kind, t0_ns
        sent = h.fuzz(15, message, clock=False)
        h.spin(1.0)
        stamps = {(s.header.stamp.sec, s.header.stamp.nanosec) for s in h.got["/joint_states"]}
        assert stamps == {(t0.sec, t0.nanosec)}, "a malformed command advanced the simulation"
        cmd.publish(JointCommand(mode=0, name=N, command=[0.0] * 8, header=h.got["/joint_states"][0].header))
        assert h.until(lambda: len({s.header.stamp.nanosec for s in h.got["/joint_states"]}) >= 2)
        assert h.rejections() == dict(sent)
