"""``./fwuav fig4-replay MAT_FILE [--json FILE]``: the published Fig. 4 run, replayed period by period."""
from __future__ import annotations

import argparse

NAME = "fig4-replay"
HELP = "the published Fig. 4 run (the authors' .mat) replayed here, with and without the rates of Delta"
DESCRIPTION = ("Flies the authors' recorded Delta(t) of their Fig. 4 run (sim_QS_xR_hover_control_opt_single.mat "
               "of fdcl-gwu/FWUAV, not shipped: it has no licence) from their recorded states, one period at a time, "
               "at 100 and 400 substeps, with the rates of Delta left out (their kinematics) and kept (the default), "
               "and prints the end-state difference to their X and the boundary error beside the one they recorded "
               "(docs/mpc.md).")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("mat", metavar="MAT_FILE", help="the authors' workspace of the run (.mat)")
    parser.add_argument("--json", metavar="FILE", help="also write the rows as JSON to FILE")


def main(args: argparse.Namespace) -> int:
    import json
    import sys
    from pathlib import Path

    from fwuav_sim.outputs import OutputError, check_file

    from fwuav_mpc.studies.fig4_replay import ReplayError, load_authors_run, replay

    if not Path(args.mat).is_file():
        print(f"fwuav fig4-replay: MAT_FILE {args.mat}: no such file", file=sys.stderr)
        return 2
    try:
        out = check_file(args.json, "--json") if args.json else None
        run = load_authors_run(args.mat)
        rows = replay(run)
    except (OutputError, ReplayError) as exc:
        print(f"fwuav fig4-replay: {exc}", file=sys.stderr)
        return 2
    print(f"{run.periods} periods of {args.mat}, each flown from their state with their Delta (sixth control on psi_m)")
    print(f"{'kinematics':<10} {'substeps':>8} {'boundary':>8} {'error':>9} {'published':>9} {'|error-published|':>17} "
          f"{'state difference':>16}")
    for r in rows:
        print(f"{r['kinematics']:<10} {r['substeps']:>8d} {r['boundary']:>8d} {r['error']:>9.5f} "
              f"{r['published_error']:>9.5f} {abs(r['error'] - r['published_error']):>17.2e} "
              f"{r['state_difference']:>16.2e}")
    print("(errors ||W_x o (X - X_ref)|| at the boundary; state difference ||W_x o (X - X_theirs)||; "
          "authors: the rates of Delta left out, default: kept; docs/mpc.md)")
    if out is not None:
        out.write_text(json.dumps({"rows": rows}, indent=1, allow_nan=False))
        print(f"json: {out}")
    return 0
