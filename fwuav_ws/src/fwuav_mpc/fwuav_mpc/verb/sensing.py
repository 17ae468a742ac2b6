"""``./fwuav sensing -o DIR``: the sensing study (docs/sensing.md): controllers on true and estimated state."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import add_engine, add_force, count

NAME = "sensing"
HELP = "the sensing study: every controller on the true state and on the estimate of noisy sensors (tables)"
DESCRIPTION = ("Flies every case of docs/sensing.md in-process from the paper's initial state, 12 periods, each a task "
               "on the Dask engine: every built-in controller and the linear example on the true state and on the "
               "estimator's state from Flappy's sensors (--seeds sensor seeds), and the default controller with one "
               "sensor figure improved at a time. Writes sensing.json and sensing.md into DIR. Exits 1 if the floor is "
               "missed (the default controller on Flappy's sensors: median weighted error at 6T below 0.05) or a case "
               "failed.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder (new or empty)")
    parser.add_argument("--seeds", type=count(1, 1000), default=10, help="sensor seeds per estimated-state row (default 10)")
    parser.add_argument("--quick", action="store_true", help="the default controller only, Flappy's sensors and a "
                        "0.3 deg/s gyro")
    add_engine(parser)
    add_force(parser)


def main(args: argparse.Namespace) -> int:
    import json
    import sys
    from pathlib import Path

    from fwuav_sim.engine import Engine, EngineError
    from fwuav_sim.outputs import OutputError, check_outputs
    from fwuav_mpc.studies import sensing as study

    out = Path(args.output)
    try:
        check_outputs(out, "-o/--output", ("sensing.json", "sensing.md"), args.force)
    except OutputError as exc:
        print(f"fwuav sensing: {exc}", file=sys.stderr)
        return 2
    todo = study.cases(args.seeds, args.quick)
    rows, errors = [], []
    try:
        with Engine(workers=args.workers, scheduler=args.scheduler) as engine:
            print(f"fwuav sensing: {len(todo)} flights; {engine.describe()}", flush=True)
            for done in engine.map_unordered(study.fly_case, todo, key_prefix="fwuav-sensing"):
                if done.error is None:
                    rows.append(done.result)
                else:
                    errors.append(f"{done.item.controller} {done.item.variant or 'true state'} seed {done.item.seed}: "
                                  f"{done.error}")
    except EngineError as exc:
        print(f"fwuav sensing: {exc}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    rows.sort(key=lambda r: (r["controller"], r["variant"], -1 if r["seed"] is None else r["seed"]))
    failures = study.floor_failures(rows)
    (out / "sensing.json").write_text(json.dumps({"rows": rows, "summary": study.summary(rows), "errors": errors,
                                                  "floor_failures": failures}, indent=1, allow_nan=False))
    text = study.tables(rows)
    (out / "sensing.md").write_text(text)
    from fwuav_sim.benchmark import load_average

    print(text + f"(load average at the end: {load_average()})")
    for line in errors + failures:
        print(f"fwuav sensing: {line}", file=sys.stderr)
    return 1 if errors or failures else 0
