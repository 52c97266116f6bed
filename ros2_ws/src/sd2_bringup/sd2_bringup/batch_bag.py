"""A batch run's bag: the topics the graph's recorder records, from the batch runner's values.

`run_stack.py --backend batch` writes OUT/bag/ with this (unless --no-record),
so the analysis (scripts/analyze_bag.py), replay and any rosbag2/MCAP reader
work on both backends. The messages come from the same builders the nodes
publish with (sd2_sim.messages, sd2_control.messages, sd2_learning.messages),
in the graph's order within a tick, stamped and logged at the tick's sim
time (the recorder logs at the /clock it has seen, which in lockstep is the
same tick). Serializing needs rclpy's serializer, imported here only: a batch
run without a bag never imports rclpy.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from sd2_bag.mcap_bag import BagWriter, QosProfile, qos_profiles_yaml
from sd2_common import topics

# topic -> type, in the order the graph publishes them within a tick
TOPIC_TYPES = {
    topics.CLOCK: "rosgraph_msgs/msg/Clock",
    "/" + topics.JOINT_STATES: "sensor_msgs/msg/JointState",
    "/" + topics.FOOT_FORCES: "sd2_msgs/msg/FootForces",
    "/" + topics.IMU: "sensor_msgs/msg/Imu",
    "/" + topics.GROUND_TRUTH: "sd2_msgs/msg/GroundTruth",
    "/" + topics.ROBOT_MARKERS: "visualization_msgs/msg/MarkerArray",
    "/" + topics.PP_CORRECTIONS: "sd2_msgs/msg/PPCorrection",
    "/" + topics.ADAPTIVE_UNIT_STATE: "sd2_msgs/msg/AdaptiveUnitState",
    "/" + topics.GAIT_STATE: "sd2_msgs/msg/GaitState",
    "/" + topics.JOINT_SETPOINTS: "sensor_msgs/msg/JointState",
    "/" + topics.JOINT_COMMANDS: "sd2_msgs/msg/JointCommand",
}
# What every publisher of the graph offers (sd2_common.ros_utils.LOCKSTEP_QOS), as the recorder stores it.
LOCKSTEP_BAG_QOS = QosProfile(history="keep_last", depth=200, reliability="reliable", durability="volatile")


class BatchBag:
    """Write one tick after another of a batch run into a rosbag2 MCAP bag."""

    def __init__(self, bag_dir: Path | str) -> None:
        from rclpy.serialization import serialize_message
        from sd2_control import messages as control_msgs
        from sd2_learning import messages as learning_msgs
        from sd2_sim import messages as sim_msgs
        self._ser = serialize_message
        self._sim, self._ctl, self._au = sim_msgs, control_msgs, learning_msgs
        self.writer = BagWriter(bag_dir)
        qos = qos_profiles_yaml([LOCKSTEP_BAG_QOS])
        for name, type_name in TOPIC_TYPES.items():
            self.writer.add_topic(name, type_name, qos)
        self.ground_truth, self.marker_every, self.setpoint_period, self.au_mode = True, 10, 0.028, "off"
        self.imu, self.tilt_std = False, 0.0
        self._markers = None    # sim_msgs.RobotMarkers of the episode's model (the sim node keeps one too)

    def begin_episode(self, sim_params: dict, gait_params: dict, au_mode: str) -> None:
        """Take an episode's resolved node parameters (what its nodes would publish with)."""
        self.ground_truth = bool(sim_params["publish_ground_truth"])
        self.imu, self.tilt_std = bool(sim_params["publish_imu"]), float(sim_params["tilt_noise_std"])
        self.marker_every = int(sim_params["marker_every"])
        self.setpoint_period = float(gait_params["setpoint_period"])
        self.au_mode = au_mode

    def _put(self, topic: str, msg: Any, ns: int) -> None:
        self.writer.write(topic, self._ser(msg), ns)

    def sim_state(self, ns: int, tick: int, obs, sim) -> None:
        """Write what sim_node publishes for the state of tick `tick` (time ns)."""
        s = self._sim
        self._put(topics.CLOCK, s.clock_msg(ns), ns)
        self._put("/" + topics.JOINT_STATES, s.joint_state_msg(ns, obs), ns)
        if self.imu:
            self._put("/" + topics.IMU, s.imu_msg(ns, obs, self.tilt_std), ns)
        self._put("/" + topics.FOOT_FORCES, s.foot_forces_msg(ns, obs), ns)
        if self.ground_truth:
            self._put("/" + topics.GROUND_TRUTH, s.ground_truth_msg(ns, sim.ground_truth()), ns)
        if self.marker_every and tick % self.marker_every == 0:
            if self._markers is None or self._markers.model is not sim.model:
                self._markers = s.RobotMarkers(sim.model)
            self._put("/" + topics.ROBOT_MARKERS, self._markers.msg(ns, sim.data), ns)

    def adaptive_unit(self, ns: int, res) -> None:
        """Write what adaptive_unit publishes for the forces of time ns (lockstep: a correction every tick)."""
        if self._au.publishes_correction(res, lockstep=True):
            self._put("/" + topics.PP_CORRECTIONS, self._au.correction_msg(ns, res, self.au_mode), ns)
        if res.decision is not None:
            self._put("/" + topics.ADAPTIVE_UNIT_STATE, self._au.state_msg(ns, res), ns)

    def gait(self, ns: int, q_sp, gs) -> None:
        """Write what gait_memory publishes: the gait state first, then the setpoint."""
        self._put("/" + topics.GAIT_STATE, self._ctl.gait_state_msg(ns, gs, self.setpoint_period), ns)
        self._put("/" + topics.JOINT_SETPOINTS, self._ctl.setpoint_msg(ns, q_sp), ns)

    def command(self, ns: int, u) -> None:
        self._put("/" + topics.JOINT_COMMANDS, self._ctl.joint_command_msg(ns, u), ns)

    def close(self) -> Path:
        return self.writer.close()
