"""``./fwuav plot BAG -o FIGDIR``: Fig. 2 and Fig. 3 panels (PNG + SVG) from a recorded bag alone."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_force

NAME = "plot"
HELP = "figures (Fig. 2 and 3 panels, PNG + SVG) from a recorded bag"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("bag", help="bag directory")
    parser.add_argument("-o", "--output", required=True, help="directory for the figures")
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.figures import plot_bag

    return plot_bag(args.bag, args.output, args.force)
