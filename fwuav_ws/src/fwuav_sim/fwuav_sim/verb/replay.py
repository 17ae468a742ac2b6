"""``./fwuav replay BAG``: the replay node (fwuav_sim/replay_node) in this process."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_ros_arguments, count, ranged, run_node

NAME = "replay"
HELP = "republish a recorded bag with /clock"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("bag", help="bag directory")
    parser.add_argument("--rate", type=float,
                        help="multiple of recorded time (default 1; 0 = as fast as possible)")
    parser.add_argument("--topics", nargs="+", help="replay only these topics")
    parser.add_argument("--wait-for-subscribers", type=count(0, 1000), default=1, metavar="N",
                        help="before the first message, wait until every replayed topic has N subscribers, so that "
                             "a recorder or viewer started just after gets every message (default 1; 0: at once)")
    parser.add_argument("--startup-timeout", type=ranged(float, 0.0, 3600.0), default=10.0, metavar="S",
                        help="longest wait for them [s], then replay anyway with a warning (default 10)")
    add_ros_arguments(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.ros import replay_node

    return run_node(replay_node.main, "replay_node", args, {"bag": args.bag, "rate": args.rate, "topics": args.topics,
                                                           "wait_for_subscribers": args.wait_for_subscribers,
                                                           "startup_timeout_s": args.startup_timeout})
