"""``./fwuav mpc``: the MPC node (fwuav_mpc/mpc_node) in this process."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_ros_arguments, count, run_node

NAME = "mpc"
HELP = "run the MPC node (answers each period boundary of the simulator)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--time-budget", type=float,
                        help="wall-clock safety cap of one solve [s] (default 600; flagged in the status if it binds)")
    parser.add_argument("--max-iterations", type=count(0, 10_000), help="work budget: Gauss-Newton iterations per descent (default 40)")
    parser.add_argument("--max-jacobians", type=count(1, 1000), help="work budget: difference Jacobians per descent (default 2)")
    parser.add_argument("--extra-starts", type=count(0, 100), help="work budget: descents besides the warm start (default 2)")
    parser.add_argument("--weighting", help="knot weights of the cost: boundaries (default) | paper (docs/model.md §8.2)")
    parser.add_argument("--periods", type=count(0, 10_000_000), help="answer periods 0 .. N-1, then exit once the simulator has flown the last (default: every period, until Ctrl-C)")
    add_ros_arguments(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_mpc.ros import mpc_node

    return run_node(mpc_node.main, "mpc_node", args, {"time_budget_s": args.time_budget, "periods": args.periods,
                                                         "max_iterations": args.max_iterations,
                                                         "max_jacobians": args.max_jacobians,
                                                         "extra_starts": args.extra_starts,
                                                         "weighting": args.weighting})
