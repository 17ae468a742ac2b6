"""``./fwuav demo``: the paper's closed loop (sim + MPC + recorder), figures and a summary."""
from __future__ import annotations

import argparse

from fwuav_sim.verb import count, add_wind, ranged

NAME = "demo"
HELP = "the paper's closed loop: sim + MPC (or --controller) + recorder, figures and a summary"
DESCRIPTION = ("Flies the paper's initial state with the real-time MPC or --controller (in lock-step, or with "
               "--real-time-factor against a free-running simulator, the controller two periods ahead) and without "
               "control; writes the bag, the Fig. 4 "
               "figures and summary.json into runs/<timestamp>/. Exits 1 if the flight was not stabilised (last "
               "boundary error above the initial one, a period without its command or flown without it, or a "
               "period fell back to Delta = 0).")


#: problem.FORMULATIONS' and problem.WEIGHTINGS' names (not imported: the parser runs before the workspace
#: is built; a test checks they are the same).
FORMULATIONS = ("paper", "authors")
WEIGHTINGS = ("boundaries", "paper")
DELTA_RATES = ("with", "without")  #: kinematics.DELTA_RATES (a test checks it)


def one_of(names: tuple[str, ...]):
    """An argparse type: one of ``names`` ("argument --weighting: expected one of ..., got 'x'")."""
    def parse(text: str) -> str:
        if text not in names:
            raise argparse.ArgumentTypeError(f"expected one of {', '.join(names)}, got {text!r}")
        return text

    parse.__name__ = "name"
    return parse


formulation = one_of(FORMULATIONS)
weighting = one_of(WEIGHTINGS)
delta_rates = one_of(DELTA_RATES)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--controller", default="rt-mpc", metavar="SPEC",
                        help="the controller: rt-mpc (default: the real-time MPC), mpc (the paper's two-period "
                             "MPC), learned (the network distilled from rt-mpc, docs/learned.md), open-loop, "
                             "MODULE:CLASS or path/to/file.py:CLASS (docs/controllers.md); the MPC options below "
                             "apply to mpc only")
    parser.add_argument("--policy", metavar="FILE", default=None,
                        help="with --controller learned: the policy file made by ./fwuav train (default: the shipped "
                             "policy for the paper's closed loop)")
    parser.add_argument("--periods", type=ranged(int, 1, 1000), default=None,
                        help="flapping periods to fly, 1..1000 (default 3; with --path, the path's)")
    parser.add_argument("--max-iterations", type=ranged(int, 0, 10_000), default=None,
                        help="work budget: Gauss-Newton iterations per MPC descent, 0..10000 (0: no optimization, "
                             "Delta = 0; default: the node's, 40)")
    parser.add_argument("--max-jacobians", type=ranged(int, 1, 1000), default=None,
                        help="work budget: difference Jacobians per MPC descent, 1..1000 (default: the node's, 2)")
    parser.add_argument("--time-budget", type=ranged(float, 0.0, 3600.0, lo_open=True), default=None,
                        help="wall-clock safety cap of one MPC solve in seconds, (0, 3600] (default: the node's, "
                             "600); the result depends on machine load only if it binds, which the status flags")
    parser.add_argument("--variant", choices=["paper", "consistent"], default="paper",
                        help="model variant of simulator and MPC (consistent: reference orbit_consistent_varying)")
    parser.add_argument("--formulation", type=formulation, default="paper", metavar="{paper,authors}",
                        help="MPC problem (docs/model.md §8): paper (default) or authors (their code: sixth control "
                             "on psi_m, slope-limited Delta; the simulator then flies the sixth control on psi_m)")
    parser.add_argument("--weighting", type=weighting, default=None, metavar="{boundaries,paper}",
                        help="knot weights of the MPC cost (docs/model.md §8.2): boundaries (default: the period "
                             "boundaries, where the error is measured) or paper (10^linspace(-0.5, 1, 20))")
    parser.add_argument("--delta-rates", type=delta_rates, default=None, metavar="{with,without}",
                        help="whether simulator and MPC fly the rates of Delta in the joint motion (docs/model.md "
                             "§3.3): with (default) or without (the authors' kinematics, as in the published run)")
    parser.add_argument("--extra-starts", type=ranged(int, 0, 100), default=None,
                        help="work budget: MPC descents besides the warm start, 0..100 (default: the node's, 2)")
    parser.add_argument("--seed", type=ranged(int, 0, 2**31 - 1), default=None,
                        help="seed of the MPC's perturbed starts (default: the node's, 0)")
    parser.add_argument("--real-time-factor", type=ranged(float, 0.0, 10.0), default=0.0,
                        help="0 (default): lock-step; R in (0, 10]: the simulator runs free at R x real time after the "
                             "first period's command and the controller answers two periods ahead (docs/model.md §8.3); the "
                             "summary names every period whose command came too late")
    parser.add_argument("--reference", metavar="ORBIT",
                        help="the orbit to track (a shipped name or an orbit file, e.g. one of ./fwuav orbit: "
                             "forward or climbing flight), from its initial state moved by the paper's perturbation "
                             "(default: the variant's hover orbit, from the paper's initial state)")
    parser.add_argument("--path", metavar="FILE",
                        help="fly this path (docs/maneuvers.md: hover: N / to: [x, y, z] with speed: S, NED metres "
                             "relative to the start) from the hover orbit; the orbits it needs are found first (the "
                             "shipped family, the orbit cache, else computed into it); summary.json gets a path entry "
                             "per segment and path.png the track")
    add_wind(parser)
    parser.add_argument("--wind-start", choices=["perturbed", "paper"], default=None,
                        help="with --wind: start from the paper's perturbation of the orbit held in the wind (default: "
                             "the same weighted error as the paper's start, as --reference does) or from the paper's "
                             "initial state itself (a hover trim the wind meets at t = 0; docs/wind.md)")
    parser.add_argument("--sensing", choices=["true", "noisy"], default="true",
                        help="what the controller flies on: true (default), the true state; noisy, the estimator node's "
                             "state from the simulator's motion capture and IMU with Flappy's figures (lock-step; "
                             "docs/sensing.md); summary.json gets the estimate's RMS errors")
    parser.add_argument("--sensor-seed", type=count(0, 2**31 - 1), default=None, metavar="N",
                        help="with --sensing noisy: the seed of the sensors' noise (default 0)")
    parser.add_argument("-o", "--output", help="output directory, new or empty (default runs/<UTC timestamp>)")
    parser.add_argument("--force", action="store_true",
                        help="-o may be the folder of an earlier (or interrupted) demo: its outputs are replaced")


def main(args: argparse.Namespace) -> int:
    from fwuav_mpc.ros.demo import main as run

    return run(args)
