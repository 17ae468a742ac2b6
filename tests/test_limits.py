"""Every count that sizes memory or work has an upper bound, checked before anything is allocated
(fwuav_sim/model/limits.py): each integer option of every command refuses 10^12 at the parser, and
the flight model refuses a flight it could not store before it allocates it. Static: no ROS."""
from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _cli():
    spec = importlib.util.spec_from_file_location("fwuav_cli_for_limits", ROOT / "cli" / "fwuav_cli.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _integer_options() -> list[tuple[str, str, object]]:
    """(verb, option, argparse type) of every option of every command that parses "3" as an integer."""
    parser = _cli().build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    out = []
    for verb, p in sub.choices.items():
        for action in p._actions:
            if not action.option_strings or not callable(action.type):
                continue
            try:
                value = action.type("3")
            except (argparse.ArgumentTypeError, ValueError, TypeError):
                continue
            if isinstance(value, int) and not isinstance(value, bool):
                out.append((verb, action.option_strings[-1], action.type))
    return out


def test_the_commands_have_integer_options_to_check():
    options = _integer_options()
    assert len(options) >= 25, options
    assert ("campaign", "--runs") in {(v, o) for v, o, _ in options}


@pytest.mark.parametrize("verb, option, kind", _integer_options(), ids=lambda v: v if isinstance(v, str) else "")
def test_every_integer_option_has_an_upper_bound(verb, option, kind):
    """An integer option without a bound lets ``--batch 1000000000`` reach numpy; each one names its range."""
    with pytest.raises(argparse.ArgumentTypeError, match=r"must be in \[\d+, \d+\], got 1000000000000"):
        kind("1000000000000")


def test_a_flight_too_long_to_store_is_refused_before_it_is_allocated():
    """10^7 periods of one trajectory (10^9 samples, ~400 GB) raise at once, naming the limit."""
    import time

    from fwuav_sim.model.limits import MAX_STORED_ROWS
    from fwuav_sim.model.params import ParameterError
    from fwuav_sim.model.simulate import simulate
    from fwuav_sim.scenario import load_scenario

    sc = load_scenario("hover_abdomen")
    t0 = time.process_time()
    with pytest.raises(ParameterError, match=rf"n_periods: 10000000 periods of 100 substeps: 1 x 1000000001 samples "
                                             rf"exceed the {MAX_STORED_ROWS:,} a flight may store"):
        simulate(sc.model, sc.kinematics, sc.state0, 10_000_000, 100)
    assert time.process_time() - t0 < 5.0  # refused, not computed (a CPU-time check with ~10^4x slack)
