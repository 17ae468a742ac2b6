"""Ask a running node about its parameters over DDS, as `ros2 param get/describe/set` would.

usage: param_client.py NODE NAME [SET_VALUE]
Prints one JSON line: the value and its type, the descriptor's type and ranges, and, with
SET_VALUE (an integer), the result of setting it and the value read back; read_only from the descriptor.
"""
from __future__ import annotations

import json
import sys

import rclpy
from rclpy.parameter import Parameter, parameter_value_to_python
from rclpy.parameter_client import AsyncParameterClient

TYPES = {1: "BOOL", 2: "INTEGER", 3: "DOUBLE", 4: "STRING"}


def main() -> int:
    node_name, name = sys.argv[1], sys.argv[2]
    rclpy.init()
    node = rclpy.create_node("fwuav_param_client")
    client = AsyncParameterClient(node, node_name)
    if not client.wait_for_services(timeout_sec=60.0):
        print(json.dumps({"error": f"no parameter services of {node_name}"}), flush=True)
        return 1

    def call(future):
        rclpy.spin_until_future_complete(node, future, timeout_sec=30.0)
        return future.result()

    def get():
        v = call(client.get_parameters([name])).values[0]
        return parameter_value_to_python(v), TYPES.get(v.type, str(v.type))

    out = {}
    out["value"], out["type"] = get()
    d = call(client.describe_parameters([name])).descriptors[0]
    out["descriptor_type"] = TYPES.get(d.type, str(d.type))
    out["floating_point_range"] = [[r.from_value, r.to_value] for r in d.floating_point_range]
    out["integer_range"] = [[r.from_value, r.to_value] for r in d.integer_range]
    out["read_only"] = d.read_only
    if len(sys.argv) > 3:
        result = call(client.set_parameters([Parameter(name, Parameter.Type.INTEGER, int(sys.argv[3]))])).results[0]
        out["set_successful"], out["set_reason"] = result.successful, result.reason
        out["value_after_set"], out["type_after_set"] = get()
    print(json.dumps(out), flush=True)
    node.destroy_node()
    rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
