"""Subscribe to /fwuav/tracking_error and print, when EXPECTED boundaries were seen (or after
TIMEOUT_S), one JSON line {period: weighted error at its boundary (substep 0)}.

usage: boundary_errors.py EXPECTED TIMEOUT_S
"""
from __future__ import annotations

import json
import sys
import time

import rclpy

from fwuav_sim.ros import messages as ros_io


def main() -> int:
    expected, timeout = int(sys.argv[1]), float(sys.argv[2])
    rclpy.init()
    node = rclpy.create_node("boundary_errors")
    got: dict[int, float] = {}
    topic, msg_type = ros_io.TOPICS["tracking_error"]
    node.create_subscription(msg_type, topic, lambda m: got.__setitem__(m.period_index, m.weighted_error)
                             if m.substep_index == 0 else None, ros_io.QOS["tracking_error"])
    print("ready", flush=True)
    deadline = time.monotonic() + timeout
    while len(got) < expected and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
    print(json.dumps(got), flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
