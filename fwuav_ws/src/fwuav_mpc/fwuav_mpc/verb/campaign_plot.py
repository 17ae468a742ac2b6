"""``./fwuav campaign-plot DIR``: summary.json and the figures of a campaign, from runs.parquet alone."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_force

NAME = "campaign-plot"
HELP = "summary.json and figures of a campaign, from its runs.parquet alone"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("table", metavar="DIR", help="a campaign directory, or a runs.parquet file")
    parser.add_argument("-o", "--output", metavar="OUT", help="where to write (default: DIR, or the file's folder, "
                                                            "whose summary and figures are redrawn)")
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    import sys
    from pathlib import Path

    src = Path(args.table)
    path = src / "runs.parquet" if src.is_dir() else src
    if not path.is_file():
        print(f"fwuav campaign-plot: {path}: no such table (expected DIR/runs.parquet)", file=sys.stderr)
        return 2
    from fwuav_mpc.studies.campaign import read_table
    from fwuav_mpc.studies.campaign_figures import FIGURES, write_outputs
    from fwuav_sim.outputs import OutputError, check_outputs

    out = Path(args.output) if args.output else path.parent
    if out.resolve() != path.parent.resolve():  # elsewhere: the one policy for existing outputs
        try:
            check_outputs(out, "-o/--output", ("summary.json", *FIGURES), args.force)
        except OutputError as exc:
            print(f"fwuav campaign-plot: {exc}", file=sys.stderr)
            return 2
    table = read_table(path)
    if table.num_rows == 0:
        print(f"fwuav campaign-plot: {path}: the table has no runs", file=sys.stderr)
        return 1
    s = write_outputs(table, out)
    print(f"fwuav campaign-plot: {table.num_rows} runs, {s['periods']} periods -> {out}/summary.json, "
          + ", ".join(FIGURES))
    for p in s["per_scale"]:
        print(f"  scale {p['scale']:<8g} {p['runs']:5d} runs: stabilised {p['fraction_stabilised']:.3f}, "
              f"not {p['fraction_not_stabilised']:.3f}, left the envelope {p['fraction_left_envelope']:.3f}"
              + (f", controller error {p['fraction_controller_error']:.3f}" if p.get("fraction_controller_error") else ""))
    b, d = s["ultimate_bound"], s["decay_rate_per_period"]
    print(f"  ultimate bound (k >= {b['from_period']}): {b['value'] if b['value'] is not None else b['note']}"
          f"; decay rate: {d['value'] if d['value'] is not None else d['note']}")
    return 0
