"""Publish one sample of every fwuav_msgs type (reliable, transient local), then wait to be stopped."""
from __future__ import annotations

import sys
import time

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from msg_samples import samples


def main() -> int:
    rclpy.init()
    node = rclpy.create_node("fwuav_msg_publisher")
    qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
    pubs = []
    for name, msg in samples().items():
        pub = node.create_publisher(type(msg), f"/fwuav_test/{name}", qos)
        pub.publish(msg)
        pubs.append(pub)
    print("published", flush=True)
    deadline = time.monotonic() + float(sys.argv[1]) if len(sys.argv) > 1 else time.monotonic() + 30
    while time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
    node.destroy_node()
    rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
