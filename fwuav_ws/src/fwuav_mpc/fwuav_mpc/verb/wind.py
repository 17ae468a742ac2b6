"""``./fwuav wind -o DIR``: the wind study (docs/wind.md): hold, gusts, turbulence, on the Dask engine."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_engine, add_force

NAME = "wind"
HELP = "the wind study: holding position in steady wind, gusts and turbulence (tables and a figure)"
DESCRIPTION = ("Flies every case of docs/wind.md in-process (the simulator node's plant, lock-step), each a task "
               "on the Dask engine, and writes wind.json, wind.md (the tables) and gusts.png into DIR. Exits 1 if "
               "the floor is missed (0.5 m/s head- and tailwind: |x - x_d| <= 5 cm at 12T and from 6T on) or a case "
               "failed; solve times are wall time, measured beside the load average.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder (new or empty)")
    parser.add_argument("--quick", action="store_true", help="the 0.5 m/s head- and tailwind and one gust only")
    add_engine(parser)
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    import json
    import sys
    from pathlib import Path

    from fwuav_sim.engine import Engine, EngineError
    from fwuav_sim.outputs import OutputError, check_outputs
    from fwuav_mpc.studies import wind as study

    out = Path(args.output)
    try:
        check_outputs(out, "-o/--output", ("wind.json", "wind.md", "gusts.png"), args.force)
    except OutputError as exc:
        print(f"fwuav wind: {exc}", file=sys.stderr)
        return 2
    todo = study.cases(args.quick)
    rows, errors = [], []
    try:
        with Engine(workers=args.workers, scheduler=args.scheduler) as engine:
            print(f"fwuav wind: {len(todo)} flights; {engine.describe()}", flush=True)
            for done in engine.map_unordered(study.fly_case, todo, key_prefix="fwuav-wind"):
                if done.error is None:
                    rows.append(done.result)
                    r = done.result
                    print(f"  {r['kind']} {r['label']} ({r['controller']}, {r['start']}): "
                          f"{r['status'] or 'flown'}", flush=True)
                else:
                    errors.append(f"{done.item.kind} {done.item.label} ({done.item.controller}): {done.error}")
    except EngineError as exc:
        print(f"fwuav wind: {exc}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    rows.sort(key=lambda r: (r["kind"], r["label"], r["controller"], r["start"]))
    failures = study.floor_failures(rows)
    (out / "wind.json").write_text(json.dumps({"rows": rows, "errors": errors, "floor_failures": failures},
                                              indent=1, allow_nan=False))
    text = study.tables(rows)
    (out / "wind.md").write_text(text)
    study.figure_gusts(rows, out / "gusts.png")
    from fwuav_sim.benchmark import load_average

    print(text + f"(load average at the end: {load_average()})")
    for line in errors + failures:
        print(f"fwuav wind: {line}", file=sys.stderr)
    return 1 if errors or failures else 0
