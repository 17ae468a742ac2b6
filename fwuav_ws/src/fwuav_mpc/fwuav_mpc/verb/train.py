"""``./fwuav train -o POLICY_DIR``: a learned controller distilled from the MPC by DAgger (docs/learned.md)."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import ranged

NAME = "train"
HELP = "DAgger: distil the MPC into a small network (the learned controller's policy file)"
DESCRIPTION = ("Round 0 flies the expert (rt-mpc by default) on --runs-per-round perturbed flights drawn like the "
               "campaign's; every later round flies the policy fitted so far on new flights and labels each period "
               "boundary they reached with the expert's Delta; after every round the network is refitted on all "
               "labels (scikit-learn, L-BFGS, an iteration budget). Labelling runs on Dask (an embedded local "
               "cluster, or --scheduler); labels are written as flights finish, so rerunning the same command into "
               "the same POLICY_DIR resumes, and a larger --rounds continues. Writes POLICY_DIR/policy.npz (use it "
               "with --controller learned --policy FILE) and training.json.")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("-o", "--output", required=True, metavar="POLICY_DIR", help="training folder (created or resumed)")
    parser.add_argument("--rounds", type=ranged(int, 1, 100), default=6, help="DAgger rounds, round 0 the expert's (default 6)")
    parser.add_argument("--runs-per-round", type=ranged(int, 1, 100_000), default=200,
                        help="perturbed flights per round (default 200)")
    parser.add_argument("--seed", type=ranged(int, 0, 2**31 - 1), default=0,
                        help="seed of the flights' perturbations and of the initial weights (default 0)")
    parser.add_argument("--periods", type=ranged(int, 1, 1000), default=12, help="periods per flight (default 12)")
    parser.add_argument("--preset", default="small", help="perturbations as the campaign's preset: small (default), "
                        "mpc-study, learned-study")
    parser.add_argument("--scales", type=float, nargs="+", metavar="S", help="perturbation scales (default: the preset's)")
    parser.add_argument("--variant", default="paper", help="model variant: paper (default) or consistent")
    parser.add_argument("--expert", default="rt-mpc", help="the controller imitated: rt-mpc (default) or mpc")
    parser.add_argument("--expert-lam", type=ranged(float, 0.0, 100.0, lo_open=True), default=0.3,
                        help="the rt-mpc expert's weight of ||Delta||^2, (0, 100] (default 0.3: smaller, smoother answers "
                             "than rt-mpc's own 0.03, which a network imitates better; docs/learned.md)")
    parser.add_argument("--hidden", type=ranged(int, 1, 1024), nargs="+", default=[64, 64], metavar="N",
                        help="hidden layer widths (default 64 64)")
    parser.add_argument("--targets", choices=("effect", "knots"), default="effect",
                        help="what the fit compares: effect (default: the knots' first-order effect on the next "
                             "boundary, W B u, per singular direction) or knots (the 54 values)")
    parser.add_argument("--label-max-error", type=ranged(float, 0.0, 1e6, lo_open=True), default=3.0,
                        help="leave out of the fit the labels at states with weighted error above this (diverging "
                             "flights; default 3)")
    parser.add_argument("--alpha", type=ranged(float, 0.0, 10.0), default=0.1, help="L2 penalty of the fit (default 0.1)")
    parser.add_argument("--fit-iterations", type=ranged(int, 1, 100_000), default=1500,
                        help="L-BFGS iterations per fit at most: the fit's work budget (default 1500)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=ranged(int, 1, 1024), help="worker processes of the embedded local cluster "
                       "(default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler, tcp://HOST:PORT")


def main(args: argparse.Namespace) -> int:
    import sys
    from pathlib import Path

    from fwuav_sim.engine import Engine, EngineError, check_address

    from fwuav_mpc.studies.train import TrainConfig, TrainError, check_dir, command_line, prepare_dir, run_training

    engine = None
    try:
        if args.scheduler is not None:
            check_address(args.scheduler)
        cfg = TrainConfig(rounds=args.rounds, runs_per_round=args.runs_per_round, seed=args.seed, periods=args.periods,
                          preset=args.preset, scales=tuple(args.scales or ()), variant=args.variant,
                          expert=args.expert, expert_lam=args.expert_lam, hidden=tuple(args.hidden), fit_iterations=args.fit_iterations,
                          targets=args.targets, alpha=args.alpha,
                          label_max_error=args.label_max_error)
        out = Path(args.output).resolve()
        check_dir(out, cfg)
        engine = Engine(workers=args.workers, scheduler=args.scheduler, connect_timeout_s=10.0)
        engine.start()  # an unreachable scheduler is refused here, before POLICY_DIR is touched
        prepare_dir(out, cfg)
    except (TrainError, EngineError) as exc:
        if engine is not None:
            engine.close()
        print(f"fwuav train: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        if engine is not None:
            engine.close()
        print("\nfwuav train: interrupted while starting; nothing was flown", file=sys.stderr)
        return 130
    command = command_line()
    try:
        return run_training(cfg, out, engine, command, command)
    except KeyboardInterrupt:
        print(f"\nfwuav train: interrupted; finished labels are kept in {out}. Resume with:\n  {command}",
              file=sys.stderr)
        return 130
    finally:
        engine.close()
