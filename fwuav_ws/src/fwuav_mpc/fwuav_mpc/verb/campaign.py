"""``./fwuav campaign``: thousands of perturbed closed-loop flights on Dask, one Parquet row per run."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import count

#: Upper bounds of the counts (checked by the parser, before any work; make_config checks them for callers in Python).
MAX_RUNS, MAX_PERIODS = 1_000_000, 100_000

NAME = "campaign"
HELP = "robustness campaign: many perturbed closed-loop flights on Dask (runs.parquet, summary, figures)"
DESCRIPTION = ("Flies --runs closed-loop flights from initial states perturbed as the authors drew them (per "
               "block a random direction times a magnitude uniform in [0, 1] times the block size times the "
               "run's scale; scales assigned round-robin by run id), on an embedded Dask LocalCluster or on an "
               "existing Dask scheduler. Each finished run is written at once; rerunning the same command into "
               "the same DIR flies only the missing runs. Presets: small (default), mpc-study, learned-study.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--runs", type=count(1, MAX_RUNS), default=6, help="number of runs in all (run ids 0..N-1; default 6)")
    parser.add_argument("--scales", type=float, nargs="+", metavar="S",
                        help="perturbation scales, multiplying the preset's block sizes (default: the preset's)")
    parser.add_argument("--periods", type=count(1, MAX_PERIODS), default=12,
                        help=f"flapping periods per run, 1..{MAX_PERIODS} (default 12)")
    parser.add_argument("--controller", default="rt-mpc", metavar="SPEC",
                        help="rt-mpc (default: the real-time MPC), mpc (the paper's two-period MPC), learned (the "
                             "network distilled from rt-mpc, docs/learned.md), open-loop (Delta = 0), MODULE:CLASS or "
                             "path/to/file.py:CLASS (docs/controllers.md)")
    parser.add_argument("--policy", metavar="FILE", help="with --controller learned: the policy file made by "
                        "./fwuav train (default: the shipped policy; its sha256 is part of the campaign's settings)")
    parser.add_argument("--variant", default="paper", help="model variant: paper (default) or consistent")
    parser.add_argument("--seed", type=count(0, 2**31 - 1), default=0, help="campaign seed; run r draws from SeedSequence([seed, r])")
    parser.add_argument("--preset", default="small", help="block sizes and default scales: small (default), "
                        "mpc-study, learned-study")
    parser.add_argument("--tolerance", type=float, default=0.05,
                        help="stabilised: weighted error at the last boundary <= this (default 0.05)")
    parser.add_argument("--mpc-iterations", type=count(1, 10_000), default=40,
                        help="Gauss-Newton iterations per MPC descent (the controller's work budget, with its default "
                             "limits of 2 difference Jacobians per descent and 2 extra starts; the wall-clock cap is made huge so that it never binds "
                             "and results do not depend on load; default 40, the controller's)")
    parser.add_argument("--weighting", default="boundaries",
                        help="knot weights of the MPC cost: boundaries (default) or paper (docs/model.md §8.2)")
    parser.add_argument("--wind", nargs="+", metavar="SPEC", default=None,
                        help="the wind axis: run r flies in the ((r // len(scales)) mod N)-th of these (VX,VY,VZ [m/s, NED], a "
                             "wind file, or calm), from the perturbed orbit held in its steady x-z part (docs/wind.md); "
                             "default: still air")
    parser.add_argument("--sensing", default="true", choices=("true", "noisy"),
                        help="what the controller is told: true (default), the true state; noisy, the estimator's state from "
                             "motion capture and an IMU with Flappy's figures, run r's noise seeded by (seed, r) "
                             "(docs/sensing.md; the table gains the estimate's RMS errors)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=count(1, 1024), help="worker processes of the embedded local cluster (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler, tcp://HOST:PORT")
    parser.add_argument("-o", "--output", required=True, metavar="DIR", help="campaign directory (created or resumed)")


def main(args: argparse.Namespace) -> int:
    import shlex
    import sys
    from pathlib import Path

    from fwuav_mpc.studies.campaign import (CampaignError, check_controller, check_dir, make_config, prepare_dir,
                                              run_campaign)
    from fwuav_sim.engine import Engine, EngineError, check_address

    engine = None
    try:
        if args.scheduler is not None:
            check_address(args.scheduler)
        cfg = make_config(args.preset, args.scales, args.periods, args.controller, args.variant, args.seed,
                          args.tolerance, args.mpc_iterations, args.weighting, args.policy, args.wind, args.sensing)
        out = Path(args.output).resolve()
        check_dir(out, cfg)
        check_controller(cfg)
        engine = Engine(workers=args.workers, scheduler=args.scheduler, connect_timeout_s=10.0)
        engine.start()  # an unreachable scheduler is refused here, before DIR is touched
        prepare_dir(out, cfg, args.runs)
    except (CampaignError, EngineError) as exc:
        if engine is not None:
            engine.close()
        print(f"fwuav campaign: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # while the cluster started: no run was flown
        if engine is not None:
            engine.close()
        print("\nfwuav campaign: interrupted while starting; no run was flown", file=sys.stderr)
        return 130
    resume = " ".join(shlex.quote(a) for a in sys.argv[2:]) if sys.argv[1:2] == ["campaign"] else None
    hint = f"./fwuav campaign {resume}" if resume else f"the same command with -o {out}"
    try:
        return run_campaign(cfg, args.runs, out, engine, hint)
    except KeyboardInterrupt:  # before the first run or after the last (run_campaign handles those between)
        print(f"\nfwuav campaign: interrupted; finished runs are kept in {out}. Resume with:\n  {hint}",
              file=sys.stderr)
        return 130
    finally:
        engine.close()
