"""Republish a rosbag2 MCAP bag's messages on their topics (raw CDR bytes).

usage: replay_bag.py BAG  (python -m sd2_bag.replay BAG) [--rate R | --max-speed] [--topics T ...] [--clock]

Messages go out in log-time order at the recorded pace scaled by --rate, or as
fast as possible with --max-speed. --clock also publishes /clock from the log
times (skip a recorded /clock then, or it is published twice). Each topic's
publisher offers the reliability/durability recorded in the bag.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import yaml

from sd2_bag.mcap_bag import find_bag, find_mcap_files, iter_bag_messages
from sd2_common.discovery import local_discovery


def read_raw(bag: Path, topics):
    """(log_time, topic, bytes) of every readable message; {topic: (type, qos yaml)}."""
    files = [bag] if bag.is_file() else find_mcap_files(bag)
    out, info = [], {}
    for schema, ch, rec in iter_bag_messages(files, topics):
        info[ch.topic] = (schema.name, ch.metadata.get("offered_qos_profiles", ""))
        out.append((rec.log_time, len(out), ch.topic, rec.data))
    out.sort()  # log time, then file order
    return out, info


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("bag")
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--rate", type=float, default=1.0, help="playback speed factor (default 1)")
    g.add_argument("--max-speed", action="store_true", help="publish as fast as possible")
    ap.add_argument("--topics", nargs="+", help="only these topics")
    ap.add_argument("--clock", action="store_true", help="publish /clock from the log times")
    ap.add_argument("--wait", type=float, default=1.0,
                    help="s to wait at most for every topic to have a subscriber (default 1)")
    a = ap.parse_args(argv)
    if not (math.isfinite(a.rate) and a.rate > 0):
        print("replay_bag: --rate must be finite and > 0", file=sys.stderr)
        return 2
    try:
        bag = find_bag(a.bag)
    except FileNotFoundError as e:
        print(f"replay_bag: {e}", file=sys.stderr)
        return 1
    msgs, info = read_raw(bag, set(a.topics or []))
    if not msgs:
        print(f"replay_bag: no messages to play in {bag}", file=sys.stderr)
        return 1

    local_discovery()
    import rclpy
    from sd2_bag.recorder_node import get_message_class
    from rclpy.duration import Duration
    from rclpy.executors import ExternalShutdownException
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rosgraph_msgs.msg import Clock

    rclpy.init()
    node = rclpy.create_node("replay_bag")
    pubs = {}
    for topic, (type_name, qos_yaml) in info.items():
        offered = yaml.safe_load(qos_yaml) if qos_yaml else None
        qos = QoSProfile(depth=1000)
        if isinstance(offered, list) and offered:
            if offered[0].get("reliability") == "best_effort":
                qos.reliability = ReliabilityPolicy.BEST_EFFORT
            if offered[0].get("durability") == "transient_local":
                qos.durability = DurabilityPolicy.TRANSIENT_LOCAL
        try:
            pubs[topic] = node.create_publisher(get_message_class(type_name), topic, qos)
        except (ImportError, AttributeError) as e:
            node.get_logger().warn(f"skipping {topic}: no message class for {type_name} ({e})")
    clock_pub = node.create_publisher(Clock, "/clock", 10) if a.clock else None
    sent = 0
    try:
        # Discovery: start once every topic has a subscriber (or after --wait s:
        # a topic nobody listens to is played anyway, as ros2 bag play does).
        end = time.monotonic() + a.wait
        while time.monotonic() < end and any(p.get_subscription_count() == 0 for p in pubs.values()):
            rclpy.spin_once(node, timeout_sec=0.05)
        t_bag0, t_wall0 = msgs[0][0], time.monotonic()
        for log_time, _, topic, data in msgs:
            if not a.max_speed:
                due = t_wall0 + (log_time - t_bag0) * 1e-9 / a.rate
                delay = due - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            if clock_pub is not None:
                c = Clock()
                c.clock.sec, c.clock.nanosec = divmod(log_time, 1_000_000_000)
                clock_pub.publish(c)
            if topic in pubs:
                pubs[topic].publish(bytes(data))
                sent += 1
        # Reliable publishers: do not leave before the subscribers have everything.
        for p in pubs.values():
            p.wait_for_all_acked(Duration(seconds=5))
        node.get_logger().info(f"replayed {sent} messages on {len(pubs)} topics")
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
