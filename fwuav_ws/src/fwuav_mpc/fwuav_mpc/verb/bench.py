"""``./fwuav bench``: the flight model per period, the sim node + recorder, the MPC (measurements, not tests).

The verb lives in fwuav_mpc because it runs sections of both packages; fwuav_sim imports nothing of
fwuav_mpc.
"""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_force, count, ranged

NAME = "bench"
HELP = ("benchmark the flight model, the simulator node + recorder, the MPC, any controller, the learned "
        "controller's inference and the Gymnasium env")
SECTIONS = ("model", "node", "mpc", "realtime", "controllers", "sensing", "learned", "gym")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--repeats", type=count(1, 1000), default=7, help="timed repetitions per case (median reported)")
    parser.add_argument("--batch", type=count(1, 10_000), default=128, help="batch size of the batched case")
    parser.add_argument("--only", nargs="+", choices=SECTIONS, help="run only these sections (default: all)")
    parser.add_argument("--node-periods", type=count(1, 10_000), default=10,
                        help="periods per sim+recorder run (the open-loop hover orbit diverges after ~16)")
    parser.add_argument("--node-repeats", type=count(1, 1000), default=3, help="sim+recorder runs (median reported)")
    parser.add_argument("--mpc-periods", type=count(1, 1000), default=6,
                        help="closed-loop periods of the mpc section, flown with the real-time MPC, the two-period "
                             "descent and the pre-#11 settings (default 6)")
    parser.add_argument("--formulation", choices=("paper", "authors"), default="paper",
                        help="MPC problem of the mpc section (docs/model.md §8): paper (sixth control on psi_0, "
                             "|Delta| <= 0.2) or authors (their code: sixth control on psi_m, Delta changing <= "
                             "0.05 rad per interval); the closed loop flies Delta as the formulation defines it")
    parser.add_argument("--rt-factors", type=ranged(float, 0.0, 10.0, lo_open=True), nargs="+",
                        default=(0.5, 1.0, 1.5, 2.0, 3.0), metavar="R",
                        help="realtime section: real-time factors of the free-running closed loop over DDS "
                             "(default 0.5 1 1.5 2 3)")
    parser.add_argument("--rt-periods", type=count(1, 1000), default=10, help="realtime section: periods per run (default 10)")
    parser.add_argument("--rt-controller", default="rt-mpc", metavar="SPEC",
                        help="realtime section: the controller of the free-running loop (default rt-mpc)")
    parser.add_argument("--controller", nargs="+", default=["rt-mpc", "mpc", "open-loop"], metavar="SPEC", dest="controllers",
                        help="controllers section: the controllers flown in-process from the paper's initial state, "
                             "side by side (rt-mpc, mpc, open-loop, MODULE:CLASS, path/to/file.py:CLASS; default rt-mpc mpc open-loop)")
    parser.add_argument("--controller-periods", type=count(1, 1000), default=6,
                        help="controllers section: periods per flight (default 6)")
    parser.add_argument("--policy", metavar="FILE", default=None,
                        help="learned section: the policy whose inference is timed (default: the shipped one)")
    parser.add_argument("--env-batch", type=count(1, 10_000), default=128,
                        help="gym section: flights of the vector environment (default 128)")
    parser.add_argument("--memory-periods", type=count(0, 100_000), default=1000,
                        help="periods of messages for the recorder-memory run (0: skip)")
    parser.add_argument("--json", metavar="FILE",
                        help="also write the figures to FILE (strict JSON, one key per section run, e.g. "
                             "--only model: {\"model\": {\"single_ms_per_period\": ..., ...}}; the same shape "
                             "whatever --only selects)")
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    import json
    import sys
    from pathlib import Path

    from fwuav_mpc.ros.realtime_bench import realtime_section
    from fwuav_mpc.studies.bench import controllers_section, gym_section, learned_section, mpc_section, sensing_section
    from fwuav_sim.benchmark import model_section
    from fwuav_sim.outputs import OutputError, check_new_file
    from fwuav_sim.ros.bench_node import node_section

    if args.json:
        try:  # before any measurement
            check_new_file(args.json, "--json", args.force)
        except OutputError as exc:
            print(f"fwuav bench: {exc}", file=sys.stderr)
            return 2
    sections = {"model": model_section, "node": node_section, "mpc": mpc_section, "realtime": realtime_section,
                "controllers": controllers_section, "sensing": sensing_section, "learned": learned_section,
                "gym": gym_section}
    names = args.only or SECTIONS
    figures = {name: sections[name](args) for name in names}
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=2, allow_nan=False) + "\n")
        print(f"figures written to {args.json}")
        empty = [name for name, value in figures.items() if not value]
        if empty:  # a section that printed figures and wrote none: a gap in the file, said and not a success
            print(f"fwuav bench: no figures in {args.json} for {', '.join(empty)}", file=sys.stderr)
            return 1
    return 0
