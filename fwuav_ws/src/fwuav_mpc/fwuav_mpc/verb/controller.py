"""``./fwuav controller``: the controller node (fwuav_mpc/ros/controller_node) in this process, hosting
any controller of the interface (docs/controllers.md)."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_ros_arguments, count, run_node

NAME = "controller"
HELP = "run a controller as a node (rt-mpc, mpc, open-loop or your own MODULE:CLASS) against ./fwuav sim"
DESCRIPTION = ("Answers every period boundary of the simulator with the controller's Delta schedule, and "
               "publishes the command and the controller status, as the MPC node does. "
               "Start the simulator with wait_for_controller_s so that it waits for this node, e.g. "
               "./fwuav sim --periods 6 --scenario paper_initial --ros-args -p wait_for_controller_s:=60")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--controller", default=None, metavar="SPEC",
                        help="rt-mpc (default), mpc, open-loop, MODULE:CLASS or path/to/file.py:CLASS")
    parser.add_argument("--periods", type=count(0, 10_000_000), help="answer periods 0 .. N-1, then exit once the simulator has flown the last (default: every period, until Ctrl-C)")
    parser.add_argument("--ahead", action="store_true", default=None,
                        help="answer one period ahead (for a free-running simulator with wait_first_command)")
    add_ros_arguments(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_mpc.ros import controller_node

    return run_node(controller_node.main, "controller_node", args,
                    {"controller": args.controller, "periods": args.periods, "ahead": args.ahead})
