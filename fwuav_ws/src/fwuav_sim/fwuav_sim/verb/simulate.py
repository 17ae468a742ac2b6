"""``./fwuav simulate SCENARIO -o OUT.npz [--csv DIR]``: one offline simulation, written to disk."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_force, add_wind

NAME = "simulate"
HELP = "offline simulation of a scenario file to .npz (and CSV)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scenario", help="scenario YAML file, or the name of a shipped scenario")
    parser.add_argument("-o", "--output", required=True, help="output .npz file")
    parser.add_argument("--csv", metavar="DIR", help="also write one CSV file per quantity into DIR")
    add_wind(parser)
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.offline import simulate_to_files

    return simulate_to_files(args.scenario, args.output, args.csv, args.force, args.wind)
