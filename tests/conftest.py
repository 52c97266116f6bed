"""Every test process that starts a node keeps DDS on this machine.

And on a domain of its own (tests may run beside a user's graph).
"""
import os

os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("ROS_DOMAIN_ID", str(60 + os.getpid() % 50))
os.environ.setdefault("MUJOCO_GL", "egl")   # headless rendering, before any test imports mujoco
