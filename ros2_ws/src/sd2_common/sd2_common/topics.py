"""The graph's topic and service names, relative.

So every node can be namespaced (`-r __ns:=/robot1`) and remapped
(`-r joint_commands:=...`).

`/clock` is the one absolute name: rclpy's time source listens on `/clock`
whatever the node's namespace. In the bag (and in analysis code reading it)
the names appear resolved in the root namespace: `resolved(FOOT_FORCES)`.
"""
from __future__ import annotations

CLOCK = "/clock"
JOINT_STATES = "joint_states"
FOOT_FORCES = "foot_forces"
IMU = "imu"
GROUND_TRUTH = "ground_truth"
ROBOT_MARKERS = "robot_markers"
JOINT_COMMANDS = "joint_commands"
JOINT_SETPOINTS = "joint_setpoints"
GAIT_STATE = "gait_state"
PP_CORRECTIONS = "pp_corrections"
ADAPTIVE_UNIT_STATE = "adaptive_unit/state"

# Services (the servers declare them private, `~/start`; clients use these).
SIM_START = "sim_node/start"
SIM_SET_TERRAIN = "sim_node/set_terrain"
SIM_RESET = "sim_node/reset"
GAIT_STORE_LEARNED = "gait_memory/store_learned"


def rejections_service(node: str) -> str:
    """Every node's `~/rejections` (std_srvs/Trigger: JSON {reason: count})."""
    return f"{node}/rejections"


def matched_service(node: str) -> str:
    """Every node's `~/matched` (std_srvs/Trigger: JSON of its endpoints' match counts, sd2_common.ros_utils)."""
    return f"{node}/matched"


def resolved(name: str, namespace: str = "/") -> str:
    """Resolve a relative name as it appears in `namespace` ('/': the root)."""
    if name.startswith("/"):
        return name
    return namespace.rstrip("/") + "/" + name
