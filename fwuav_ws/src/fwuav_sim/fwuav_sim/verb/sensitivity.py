"""``./fwuav sensitivity``: the paper's Table 2 (force and moment change per unit Delta), with the paper's."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_force

NAME = "sensitivity"
HELP = "paper Table 2: force and moment change per unit Delta (clean or the published recipe), with the paper's"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--recipe", choices=["clean", "published"], default="clean",
                        help="clean: central derivative of the plain period mean (default); published: the "
                             "authors' recipe behind the paper's Table 2 (docs/model.md §9)")
    parser.add_argument("--orbit", default=None,
                        help="hover orbit scenario (default: hover_table2, the orbit Table 2 was computed on, for "
                             "--recipe published; hover_abdomen, Table 1 with undulation, for clean)")
    parser.add_argument("--frame", choices=["inertial", "body"], default="inertial",
                        help="frame of the force for --recipe clean (the moment is in the body frame)")
    parser.add_argument("--json", metavar="FILE", help="also write the table as JSON")
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.studies.report import sensitivity

    if args.orbit is None:
        args.orbit = "hover_table2" if args.recipe == "published" else "hover_abdomen"
    return sensitivity(args)
