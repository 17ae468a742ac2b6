"""``./fwuav abdomen-study``: with vs without abdomen undulation (paper Fig. 3, §4.4) and Table 1 (§4.3) beside the paper."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_force

NAME = "abdomen-study"
HELP = "paper Fig. 3 and Table 1 beside the paper: J of the published and the optimized orbits, with vs without undulation"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--with-orbit", default="orbit_paper_varying", help="orbit with undulation")
    parser.add_argument("--without-orbit", default="orbit_paper_fixed", help="orbit with the abdomen fixed")
    parser.add_argument("-o", "--output", default="runs/abdomen-study", help="directory for the figures")
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.studies.report import abdomen_study

    return abdomen_study(args)
