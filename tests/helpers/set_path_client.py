"""Give the running controller node a path over its service, as a third-party node would, and watch the
commands that follow.

usage: set_path_client.py PATH_FILE [BAD_PATH_FILE]
Calls fwuav/set_path (fwuav_msgs/srv/SetPath) with BAD_PATH_FILE's text first (if given) and then with
PATH_FILE's, subscribes to fwuav/command, and prints one JSON line: both responses and, for every period
from the accepted path's first until its last, the reference the command named and its origin.
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from fwuav_msgs.msg import WingKinematicsCommand
from fwuav_msgs.srv import SetPath


def main() -> int:
    rclpy.init()
    node = rclpy.create_node("fwuav_set_path_client")
    seen: dict[int, tuple] = {}
    qos = QoSProfile(depth=8, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    node.create_subscription(WingKinematicsCommand, "fwuav/command",
                             lambda m: seen.__setitem__(m.period_index, (m.reference, [m.reference_origin.x,
                                                                                       m.reference_origin.y,
                                                                                       m.reference_origin.z])), qos)
    client = node.create_client(SetPath, "fwuav/set_path")
    out: dict = {}
    if not client.wait_for_service(timeout_sec=120.0):
        print(json.dumps({"error": "no service fwuav/set_path"}), flush=True)
        return 1

    def call(text: str):
        future = client.call_async(SetPath.Request(path=text))
        rclpy.spin_until_future_complete(node, future, timeout_sec=120.0)
        r = future.result()
        return {"accepted": r.accepted, "message": r.message, "first_period": r.first_period, "periods": r.periods}

    if len(sys.argv) > 2:
        out["bad"] = call(Path(sys.argv[2]).read_text())
    out["good"] = good = call(Path(sys.argv[1]).read_text())
    if good["accepted"]:
        last = good["first_period"] + good["periods"]
        end = time.monotonic() + 300.0
        while time.monotonic() < end and not all(p in seen for p in range(good["first_period"], last + 1)):
            rclpy.spin_once(node, timeout_sec=0.1)
        out["commands"] = {p: seen.get(p) for p in range(good["first_period"], last + 1)}
    print(json.dumps(out), flush=True)
    node.destroy_node()
    rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
