"""DDS stays on this machine unless the user says otherwise.

The one place that says so for every node, launcher, script and test. No ROS
here (it must run before rclpy initialises).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import MutableMapping, Optional

DISCOVERY_VAR = "ROS_AUTOMATIC_DISCOVERY_RANGE"
DEFAULT_RANGE = "LOCALHOST"
# Fast DDS reads its XML profiles from the first of these variables (2.x the first, 3.x the second),
# else from ./DEFAULT_FASTRTPS_PROFILES.xml.
PROFILE_VARS = ("FASTRTPS_DEFAULT_PROFILES_FILE", "FASTDDS_DEFAULT_PROFILES_FILE")
CWD_PROFILE = "DEFAULT_FASTRTPS_PROFILES.xml"
LOCALHOST_PROFILE = Path(__file__).with_name("fastdds_localhost.xml")


def local_discovery(env: Optional[MutableMapping[str, str]] = None) -> MutableMapping[str, str]:
    """Set ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST in `env` unless it is set; return `env`.

    `env` defaults to this process's environment.
    """
    env = os.environ if env is None else env
    env.setdefault(DISCOVERY_VAR, DEFAULT_RANGE)
    return env


def localhost_profile(env: Optional[MutableMapping[str, str]] = None) -> MutableMapping[str, str]:
    """Give Fast DDS the project's localhost discovery profile (fastdds_localhost.xml) in `env`; return `env`.

    Only when discovery stays on this machine (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST, the default
    set by local_discovery) and the user has no Fast DDS profile of their own (either variable set, even
    empty, or the file Fast DDS looks for in the working directory): theirs always wins. The profile
    announces each participant every 0.2 s instead of 3 s, so that a graph whose processes start at
    different times is connected sooner (docs/benchmarks.md). `env` defaults to this process's
    environment; call it before rclpy.init.
    """
    env = local_discovery(env)
    if env.get(DISCOVERY_VAR, "").strip().upper() != DEFAULT_RANGE:
        return env
    if any(v in env for v in PROFILE_VARS) or os.path.exists(CWD_PROFILE):
        return env
    if LOCALHOST_PROFILE.is_file():
        env[PROFILE_VARS[0]] = str(LOCALHOST_PROFILE)
    return env
