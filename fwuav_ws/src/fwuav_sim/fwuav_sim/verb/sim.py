"""``./fwuav sim``: the simulator node (fwuav_sim/sim_node) in this process."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_ros_arguments, count, run_node

NAME = "sim"
HELP = "run the simulator node (publishes state, waits for commands)"
DESCRIPTION = ("Runs fwuav_sim/sim_node. Lock-step by default: at each period boundary it waits for the "
               "command of that period if a controller publishes one.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scenario", help="scenario YAML file or shipped name (default hover_abdomen)")
    parser.add_argument("--variant", choices=["paper", "consistent"], help="aerodynamic variant (default: the scenario's)")
    parser.add_argument("--periods", type=count(0, 10_000_000), help="flapping periods to fly (default 0 = until Ctrl-C)")
    parser.add_argument("--free-running", action="store_true", help="do not wait for commands; pace by --rate")
    parser.add_argument("--rate", type=float, help="free-running real-time factor (default 1; 0 = as fast as possible)")
    add_ros_arguments(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.ros import sim_node

    return run_node(sim_node.main, "sim_node", args, {
        "scenario": args.scenario, "variant": args.variant, "periods": args.periods,
        "lockstep": False if args.free_running else None, "real_time_factor": args.rate})
