"""Receive one message of every fwuav_msgs type and print them as one JSON line, then exit."""
from __future__ import annotations

import json
import sys
import time

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from msg_samples import samples, to_plain


def main() -> int:
    rclpy.init()
    node = rclpy.create_node("fwuav_msg_subscriber")
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    received: dict[str, object] = {}
    subs = []
    for name, msg in samples().items():
        def callback(m, name=name):
            received[name] = to_plain(m)
        subs.append(node.create_subscription(type(msg), f"/fwuav_test/{name}", callback, qos))
    deadline = time.monotonic() + float(sys.argv[1])
    while len(received) < len(subs) and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    print(json.dumps(received), flush=True)
    node.destroy_node()
    rclpy.shutdown()
    return 0 if len(received) == len(subs) else 1


if __name__ == "__main__":
    sys.exit(main())
