"""``./fwuav record -o DIR``: the recorder node (fwuav_sim/record_node) in this process."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_ros_arguments, run_node

NAME = "record"
HELP = "record every fwuav topic and /clock to a rosbag2 MCAP bag (Ctrl-C ends)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("-o", "--output", required=True, help="bag directory to create")
    parser.add_argument("--wall-time", action="store_true", help="log times from the wall clock instead of /clock")
    add_ros_arguments(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.ros import record_node

    return run_node(record_node.main, "record_node", args, {
        "output": args.output, "time_source": "wall" if args.wall_time else None},
        kept=f"the bag {args.output} is closed and readable")
