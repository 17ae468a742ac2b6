"""``ros2 run fwuav_mpc mpc_node`` / ``./fwuav mpc``: the controller node (controller_node.py) under the
node name ``fwuav_mpc``, hosting the MPC unless ``controller`` says otherwise (docs/mpc.md)."""
from __future__ import annotations

import sys
from dataclasses import replace

from fwuav_mpc.ros import controller_node

PARAMS_NODE_NAME = "fwuav_mpc"
#: the controller node's parameters, with controller default mpc
PARAMS = [replace(p, default="mpc") if p.name == "controller" else p for p in controller_node.PARAMS]


def main(argv: list[str] | None = None) -> int:
    return controller_node.main(argv, "mpc_node", PARAMS_NODE_NAME, "mpc")


if __name__ == "__main__":
    sys.exit(main())
