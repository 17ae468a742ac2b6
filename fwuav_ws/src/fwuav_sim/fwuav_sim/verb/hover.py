"""``./fwuav hover``: the hover-orbit optimizer (multistart SQP, paper §4.3) to an orbit scenario file."""
from __future__ import annotations

import argparse
import os

from fwuav_sim.verb import add_force, count, positive, scheduler_address

NAME = "hover"
HELP = "hover-orbit optimizer (multistart SQP, paper §4.3) to a scenario file"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    # budgets in work (starts, SQP iterations, screened candidates); --time-limit is only a safety net
    parser.add_argument("--variant", choices=["paper", "consistent"], default="paper")
    parser.add_argument("--abdomen", choices=["varying", "fixed"], default="varying")
    parser.add_argument("--starts", type=count(1, 100_000), default=24, help="SQP starts (default 24)")
    parser.add_argument("--seed", type=count(0, 2**31 - 1), default=0, help="seed of the random starts (recorded in the output)")
    where = parser.add_mutually_exclusive_group()  # the engine of ./fwuav campaign (fwuav_sim.engine)
    where.add_argument("--workers", type=count(1, 1024), default=os.cpu_count() or 1,
                       help="worker processes of the embedded Dask cluster on 127.0.0.1 (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS", type=scheduler_address,
                       help="run the starts on an existing Dask scheduler, tcp://HOST:PORT (as ./fwuav campaign)")
    parser.add_argument("--time-limit", type=positive, default=4.5,
                        help="minutes; safety net only: no new start once the time plus the reserved polish "
                             "reaches it; the polish always runs and an overrun is reported (default 4.5)")
    parser.add_argument("--max-iterations", type=count(1, 100_000), default=150, help="SQP iterations per start (default 150)")
    parser.add_argument("--patience", type=count(1, 100_000), default=20,
                        help="abandon a start whose best merit J + 10 x violation gains < 1%% in this many "
                             "iterations (default 20)")
    parser.add_argument("--no-abandon", action="store_true", help="run every start to its iteration limit")
    parser.add_argument("--screen", type=count(0, 100_000), default=4096,
                        help="random candidates evaluated (batched) to pick the starts with the lowest merit")
    parser.add_argument("--polish-top", type=count(0, 1000), default=2,
                        help="after the starts, re-converge the best N nearly feasible results (default 2)")
    parser.add_argument("--polish-iterations", type=count(1, 100_000), default=300,
                        help="SQP iterations of each polish (default 300)")
    parser.add_argument("--polish", metavar="ORBIT.yaml", help="re-converge from this orbit instead of random starts")
    parser.add_argument("-o", "--output", help="orbit scenario file to write (default "
                                               "runs/hover/orbit_VARIANT_ABDOMEN_seedS.yaml)")
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    from fwuav_sim.studies.multistart import main as run

    return run(args)
