"""DDS stays on this machine unless the user says otherwise.

The one place that says so for every node, launcher, script and test. No ROS
here (it must run before rclpy initialises).
"""
from __future__ import annotations

import os
from typing import MutableMapping, Optional

DISCOVERY_VAR = "ROS_AUTOMATIC_DISCOVERY_RANGE"
DEFAULT_RANGE = "LOCALHOST"


def local_discovery(env: Optional[MutableMapping[str, str]] = None) -> MutableMapping[str, str]:
    """Set ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST in `env` unless it is set; return `env`.

    `env` defaults to this process's environment.
    """
    env = os.environ if env is None else env
    env.setdefault(DISCOVERY_VAR, DEFAULT_RANGE)
    return env
