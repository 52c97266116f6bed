"""Headless rendering for the simulator's tests, set before any test imports mujoco."""
import os

os.environ.setdefault("MUJOCO_GL", "egl")
