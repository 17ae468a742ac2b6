"""``./fwuav orbit --velocity VX,VY,VZ [...] -o FILE.yaml|DIR``: periodic orbits of a commanded mean
velocity (forward, climbing, descending flight) by continuation from a hover orbit (docs/maneuvers.md)."""
from __future__ import annotations

import argparse
import math

from fwuav_sim.verb import add_force, count, ranged

NAME = "orbit"
HELP = "periodic orbit of a commanded mean velocity (forward, climbing flight), by continuation from hover"
DESCRIPTION = ("Finds a periodic orbit with x(T) - x(0) = v T (v in m/s, NED: -z is up) with the paper's objective "
               "and constraints otherwise (docs/maneuvers.md), by continuation: SLSQP from the previous orbit at "
               "velocities at most --step apart, from --from (default: the variant's hover orbit). Each orbit is "
               "refinement-checked (2x and 4x the substeps) and written as a scenario with its Floquet "
               "multipliers and mechanical power. Several --velocity values are flown in order, each from the "
               "last, into the folder -o DIR with a family table and figure. Exits 1 where no orbit is found, "
               "naming the velocity reached and the bounds that were active.")


def velocity(text: str) -> tuple[float, float, float]:
    """argparse type of a velocity VX,VY,VZ [m/s]: three finite numbers within +-5 m/s."""
    parts = text.split(",")
    try:
        v = tuple(float(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected VX,VY,VZ in m/s (three numbers), got {text!r}") from None
    if len(v) != 3 or not all(math.isfinite(c) and abs(c) <= 5.0 for c in v):
        raise argparse.ArgumentTypeError(f"expected VX,VY,VZ, each a number in [-5, 5] m/s, got {text!r}")
    return v


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--velocity", type=velocity, nargs="+", required=True, metavar="VX,VY,VZ",
                        help="mean velocity [m/s, NED; -VZ climbs]; several: each from the last, -o is a folder")
    parser.add_argument("--variant", choices=["paper", "consistent"], default="paper")
    parser.add_argument("--abdomen", choices=["varying", "fixed"], default="varying")
    parser.add_argument("--from", dest="start", metavar="ORBIT",
                        help="the genuine orbit the continuation starts from (default: the variant's hover orbit)")
    parser.add_argument("--step", type=ranged(float, 0.0, 1.0, lo_open=True), default=0.1,
                        help="largest velocity step of the continuation [m/s] (default 0.1; halved where it fails, "
                             "down to a step of 1/8 of this)")
    parser.add_argument("--max-iterations", type=count(1, 100_000), default=300,
                        help="SQP iterations per continuation step (default 300)")
    parser.add_argument("--frequency", choices=["free", "start"], default="free",
                        help="free: f is decided as the paper's problem decides it (default); start: every orbit "
                             "flaps at the start orbit's frequency, so that a path can switch between them period "
                             "by period (the shipped family: docs/maneuvers.md)")
    parser.add_argument("--trust", type=ranged(float, 0.0, 1.0, lo_open=True), default=0.1,
                        help="each step searches within this fraction of every variable's range of the orbit before "
                             "it, so the family follows one branch (default 0.1; 1: the whole published box)")
    parser.add_argument("-o", "--output", required=True, metavar="FILE.yaml|DIR",
                        help="orbit file (one velocity) or folder (several)")
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.studies.orbits import main as run

    return run(args)
