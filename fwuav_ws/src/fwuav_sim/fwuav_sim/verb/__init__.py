"""One module per ``./fwuav`` command, as ros2cli verbs: ``add_arguments(parser)`` and ``main(args)``.

A verb module imports only the standard library at its top, so that ``./fwuav --help`` and usage
errors work before the environment is set up; its ``main`` imports the code that does the work.
``cli/fwuav_cli.py`` only registers the verbs.
"""
from __future__ import annotations

import argparse
import math
import sys
from types import ModuleType
from typing import Callable


def ranged(kind: type, lo: float, hi: float, lo_open: bool = False):
    """An argparse type: ``kind`` in [lo, hi] ((lo, hi] with lo_open). argparse puts the flag in
    front of the message: "argument --time-budget: must be in (0, 3600], got -5"."""
    fmt = (lambda v: str(int(v))) if kind is int else (lambda v: f"{v:g}")  # noqa: E731
    span = f"{'(' if lo_open else '['}{fmt(lo)}, {fmt(hi)}]"

    def parse(text: str):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {'an integer' if kind is int else 'a number'} in {span}, "
                                             f"got {text!r}") from None
        if not (math.isfinite(v) and (lo < v if lo_open else lo <= v) and v <= hi):
            raise argparse.ArgumentTypeError(f"must be in {span}, got {text}")
        return v

    parse.__name__ = kind.__name__  # argparse names the type in its messages
    return parse


def parser_for(verb: ModuleType, prog: str | None = None) -> argparse.ArgumentParser:
    """A stand-alone parser of one verb (tests, and scripts that call a verb directly)."""
    parser = argparse.ArgumentParser(prog=prog or f"fwuav {verb.NAME}", description=getattr(verb, "DESCRIPTION", None))
    verb.add_arguments(parser)
    return parser


def parse(verb: ModuleType, argv: list[str]) -> argparse.Namespace:
    """The arguments of one verb from a command line, as ``./fwuav NAME ARGV`` would parse them."""
    return parser_for(verb).parse_args(argv)


def count(minimum: int, maximum: int) -> Callable[[str], int]:
    """argparse ``type`` of a count: an integer in [minimum, maximum]. Every count has an upper bound,
    checked before any work: a count sizes memory or time, and ``--batch 1000000000`` must be refused in
    one line ("argument --batch: must be in [1, 10000], got 1000000000", exit 2), not fail in numpy."""
    return ranged(int, minimum, maximum)


def scheduler_address(text: str) -> str:
    """An argparse type for --scheduler: a Dask address tcp://HOST:PORT (fwuav_sim.engine.check_address)."""
    from fwuav_sim.engine import EngineError, check_address  # stdlib-only at its top, like the verbs

    try:
        return check_address(text)
    except EngineError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix(f"--scheduler {text!r}: ") + f", got {text!r}") from None


def positive(text: str) -> float:
    """argparse ``type`` of a finite number > 0 (a duration, a budget)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number in (0, inf), got {text!r}") from None
    if not (0.0 < value < float("inf")):
        raise argparse.ArgumentTypeError(f"must be a number in (0, inf), got {text}")
    return value


def add_force(parser: argparse.ArgumentParser) -> None:
    """``--force``: the one way to replace an existing output (docs/commands.md, "Existing outputs")."""
    parser.add_argument("--force", action="store_true", help="replace outputs that exist already (refused otherwise)")


def add_engine(parser: argparse.ArgumentParser) -> None:
    """``--workers N | --scheduler ADDRESS``: where a study's flights run (fwuav_sim.engine, as ./fwuav campaign)."""
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=count(1, 1024), help="worker processes of the embedded local cluster (default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS", type=scheduler_address, help="an existing Dask scheduler, tcp://HOST:PORT")


def add_wind(parser: argparse.ArgumentParser) -> None:
    """``--wind SPEC``: the air the vehicle flies in (scenario.load_wind; docs/model.md §4.4)."""
    parser.add_argument("--wind", metavar="SPEC", default=None,
                        help="the air's velocity: VX,VY,VZ [m/s, NED; -0.5,0,0 is a 0.5 m/s headwind], or a wind "
                             "file (path, or shipped: wind/gust_head_0.5, wind/turbulence_light, ...); replaces the "
                             "scenario's wind:")


def add_ros_arguments(parser: argparse.ArgumentParser) -> None:
    """``--params-file`` and ``--ros-args ...`` of every verb that runs a node."""
    parser.add_argument("--params-file", help="ROS parameter YAML file for the node")
    parser.add_argument("--ros-args", nargs=argparse.REMAINDER, default=[], dest="ros_args", metavar="ARG",
                        help="everything after this goes to the node as ROS arguments (e.g. -p name:=value)")


def run_node(node_main: Callable[[list[str]], int], name: str, args: argparse.Namespace, params: dict,
             kept: str = "") -> int:
    """Run a node's ``main(argv)`` in this process with ``params`` (None: the node's default). A node
    that finished cleanly on SIGINT/SIGTERM (its exit status 0, as ``ros2 run`` expects) makes the
    verb end with one line (naming ``kept``, what it leaves behind) and 130/143, as any interrupted verb."""
    import signal

    from fwuav_sim.ros.launch import ros_argv
    from fwuav_sim.ros.runtime import stop_signal

    extra = list(args.ros_args)
    if extra and extra[0] == "--ros-args":
        extra = extra[1:]
    rc = int(node_main([name, *ros_argv(params, args.params_file), *extra]) or 0)
    sig = stop_signal()
    if rc == 0 and sig is not None:
        print(f"fwuav {args.command if hasattr(args, 'command') else name}: stopped by "
              f"{signal.Signals(sig).name}{'; ' + kept if kept else ''}", file=sys.stderr, flush=True)
        return 128 + int(sig)
    return rc
