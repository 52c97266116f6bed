"""Stamps as integer nanoseconds and builtin_interfaces/Time (message types only: no rclpy)."""
from __future__ import annotations

from builtin_interfaces.msg import Time


def stamp_ns(t: Time) -> int:
    return int(t.sec) * 1_000_000_000 + int(t.nanosec)


def to_stamp(ns: int) -> Time:
    return Time(sec=int(ns // 1_000_000_000), nanosec=int(ns % 1_000_000_000))
