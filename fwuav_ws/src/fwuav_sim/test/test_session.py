"""The simulator workspace without ROS: settings validation, command checks, period-by-period flight."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.session import (CommandError, LockStep, Session, SimSettings, check_command, command_slot,
                               settings_from)

N_S = 10


@pytest.mark.parametrize("field, value, message", [
    ("substeps_per_period", 0, "substeps_per_period: must be an integer in [1, 100000], got 0"),
    ("substeps_per_period", 2.5, "substeps_per_period: must be an integer in [1, 100000], got 2.5"),
    ("periods", -1, "periods: must be an integer in [0, 1e+07], got -1"),
    ("real_time_factor", -0.5, "real_time_factor: must be a number in [0, 1000], got -0.5"),
    ("command_timeout_s", 0.0, "command_timeout_s: must be a number in [0.001, 86400], got 0.0"),
    ("on_timeout", "retry", "on_timeout: must be one of hold, stop, got 'retry'"),
    ("lockstep", "yes", "lockstep: must be true or false, got 'yes'"),
    ("delta_bound_rad", 3.0, "delta_bound_rad: must be a number in [0, 1.5], got 3.0"),
])
def test_invalid_settings_name_the_field_and_range(field, value, message):
    with pytest.raises(ParameterError) as exc:
        SimSettings(**{field: value})
    assert str(exc.value) == message


def test_unknown_setting_is_refused():
    with pytest.raises(ParameterError, match="substep_per_period: unknown setting"):
        settings_from({"substep_per_period": 100})


def _knots(scale: float = 0.01) -> np.ndarray:
    k = np.zeros((6, N_S + 1))
    k[:, 1:-1] = scale * np.arange(1, 7)[:, None] * np.sin(np.linspace(0, np.pi, N_S + 1)[1:-1])
    return k


def _check(period=3, start=None, times=None, delta=None, settings=SimSettings()):
    T = 0.085
    start = 3 * T if start is None else start
    times = start + np.arange(N_S + 1) * T / N_S if times is None else times
    delta = _knots().reshape(-1) if delta is None else delta
    return check_command(period, start, times, delta, 3, 3 * T, T, settings)


def test_valid_command_gives_its_knots():
    np.testing.assert_array_equal(_check(), _knots())


@pytest.mark.parametrize("kwargs, message", [
    ({"period": 4}, "period_index 4: expected 3"),
    ({"start": 0.2}, "start_time_s 0.2: period 3 starts at"),
    ({"times": np.linspace(0.255, 0.34, 5)}, "knot_times_s: expected 11 times"),
    ({"delta": np.zeros(65)}, "delta: expected 6 x 11 = 66 values, got 65"),
    ({"delta": np.full(66, np.nan)}, "delta: every value must be finite"),
    ({"delta": _knots(0.2).reshape(-1)}, "delta: |Delta| = 1.2 rad exceeds delta_bound_rad 0.5 rad"),
    ({"delta": np.full(66, 0.01)}, "delta: must be 0 at both period boundaries"),
])
def test_malformed_commands_are_refused_with_the_reason(kwargs, message):
    with pytest.raises(CommandError) as exc:
        _check(**kwargs)
    assert str(exc.value).startswith(message)


def test_periods_flown_one_by_one_equal_one_offline_run(hover_abdomen):
    """The session's split into periods (with a different Delta each period) reproduces one
    simulate() call over both periods with the concatenated schedule."""
    sc = hover_abdomen
    session = Session(sc, SimSettings())
    k0, k1 = _knots(0.003), -_knots(0.004)  # up to 0.024 rad: larger Delta tumble the body in 2 periods
    a = session.fly_period(k0)
    b = session.fly_period(k1)
    assert a.status is None and b.status is None
    T = float(sc.kinematics.T)
    joined = np.concatenate([k0[:, :-1], k1], axis=1)[None]
    ref = simulate(sc.model, sc.kinematics, sc.state0, 2, 100, delta=DeltaSchedule(joined, 0.0, T / N_S))
    x = np.concatenate([a.state.x[:-1], b.state.x])
    np.testing.assert_allclose(x, ref.x[0], rtol=0, atol=1e-13)
    np.testing.assert_allclose(b.state.Omega, ref.Omega[0, 100:], rtol=0, atol=1e-10)
    assert (a.period_index, b.period_index, session.period_index) == (0, 1, 2)
    np.testing.assert_allclose(b.t[0], T, rtol=1e-15)


def test_divergent_period_is_reported_and_not_advanced(hover_abdomen):
    from dataclasses import replace

    from fwuav_sim.model.state import Envelope

    sc = replace(hover_abdomen, envelope=Envelope(max_speed=0.26))  # |x_dot| reaches 0.29 m/s in period 0
    session = Session(sc, SimSettings())
    out = session.fly_period(None)
    assert out.status is not None and "exceeds max_speed 0.26 m/s" in out.status
    assert out.n_valid < 101 and session.period_index == 0


# -- lock-step decisions (session.LockStep), as the simulator node takes them -----------------------
TOPIC = "/fwuav/command"
KNOTS = np.zeros((6, N_S + 1))


def _lockstep(**settings) -> LockStep:
    return LockStep(SimSettings(**settings), TOPIC)


@pytest.mark.parametrize("lockstep, seen, wait_s, publishers, must_wait", [
    (True, False, 0.0, 0, False),   # nobody to wait for: open loop
    (True, False, 0.0, 1, True),    # a publisher on the command topic
    (True, True, 0.0, 0, True),     # a controller has spoken (and went quiet)
    (True, False, 5.0, 0, True),    # a controller is awaited by configuration
    (False, True, 5.0, 1, False),   # free-running never waits
])
def test_when_the_simulator_waits_for_a_command(lockstep, seen, wait_s, publishers, must_wait):
    ls = _lockstep(lockstep=lockstep, wait_for_controller_s=wait_s)
    ls.controller_seen = seen
    assert ls.must_wait(3, publishers) is must_wait


def test_a_received_command_is_flown_once_and_older_ones_are_dropped():
    ls = _lockstep()
    ls.receive(2, KNOTS + 0.0)
    ls.receive(4, KNOTS + 0.1)
    assert not ls.must_wait(4, publishers=1)
    v = ls.decide(4, publishers=1)
    assert v.go and v.level is None and np.array_equal(v.knots, KNOTS + 0.1)
    assert not ls.has(2) and not ls.has(4)  # period 2 is in the past


@pytest.mark.parametrize("on_timeout, go, level", [("hold", True, "warning"), ("stop", False, "error")])
def test_a_missing_command_after_the_wait_holds_or_stops(on_timeout, go, level):
    ls = _lockstep(on_timeout=on_timeout, command_timeout_s=2.5)
    v = ls.decide(7, publishers=1)
    assert (v.go, v.knots, v.level) == (go, None, level)
    assert v.message.startswith("period 7: no command within 2.5 s")


def test_periods_held_at_delta_0_are_counted_and_a_run_without_one_command_is_not_a_success():
    """on_timeout = hold: every period whose awaited command did not come is counted; a run in
    which not one period flew a command (all refused, or a controller that went silent at once)
    is 'never commanded' (sim_node exits 3), one with a single command flown is not."""
    ls = _lockstep(on_timeout="hold", command_timeout_s=1.0)
    for p in range(3):
        assert ls.decide(p, publishers=1).go
    assert ls.held == [0, 1, 2] and ls.commanded == 0 and ls.never_commanded()
    assert ls.held_note() == "; 3 of 3 periods flew Delta = 0 in place of a command (periods 0, 1, 2)"
    ls.receive(3, KNOTS + 0.1)
    assert ls.decide(3, publishers=1).knots is not None
    assert ls.commanded == 1 and not ls.never_commanded() and ls.held == [0, 1, 2]


def test_open_loop_without_a_controller_holds_nothing():
    ls = _lockstep()
    for p in range(3):
        ls.decide(p, publishers=0)
    assert ls.held == [] and ls.held_note() == "" and not ls.never_commanded()


def test_open_loop_is_announced_once():
    ls = _lockstep()
    first, second = ls.decide(0, publishers=0), ls.decide(1, publishers=0)
    assert first.go and first.knots is None and first.level == "warning" and TOPIC in first.message
    assert second == (True, None, None, "")


@pytest.mark.parametrize("on_timeout, go, level", [("hold", True, "warning"), ("stop", False, "error")])
def test_free_running_with_wait_first_command_waits_for_the_first_period_only(on_timeout, go, level):
    """wait_first_command: the first decision waits (and times out as in lock-step), the next ones
    do not; a missing command in free-running is flown as Delta = 0 with a warning once a
    controller has spoken."""
    ls = _lockstep(lockstep=False, wait_first_command=True, on_timeout=on_timeout)
    assert ls.must_wait(0, publishers=1) and not ls.must_wait(0, publishers=0)
    first = ls.decide(0, publishers=1)
    assert (first.go, first.knots, first.level) == (go, None, level)
    assert not ls.must_wait(1, publishers=1)  # from here on it runs free
    ls.receive(2, KNOTS + 0.2)
    late = ls.decide(1, publishers=1)
    assert late.go and late.knots is None and late.level == "warning" and "period 1: no command at its start" in late.message
    on_time = ls.decide(2, publishers=1)
    assert on_time.go and on_time.level is None and np.array_equal(on_time.knots, KNOTS + 0.2)


def test_free_running_without_a_controller_stays_silent():
    ls = _lockstep(lockstep=False)
    assert not ls.must_wait(0, publishers=0)
    assert ls.decide(0, publishers=0) == (True, None, None, "") == ls.decide(1, publishers=0)


@pytest.mark.parametrize("lockstep, wait_s, publishers, on_timeout, go", [
    (True, 0.0, 0, "stop", True),    # no start-up wait configured
    (True, 1.0, 1, "stop", True),    # the controller appeared
    (True, 1.0, 0, "stop", False),   # it did not: stop ...
    (True, 1.0, 0, "hold", True),    # ... or hold
    (False, 1.0, 0, "stop", True),   # free-running does not wait
])
def test_start_up_wait_for_a_controller(lockstep, wait_s, publishers, on_timeout, go):
    v = _lockstep(lockstep=lockstep, wait_for_controller_s=wait_s, on_timeout=on_timeout).startup(publishers)
    assert v.go is go
    if not go:
        assert v.message == f"no controller publishing on {TOPIC} after 1 s: stopping (on_timeout = stop)"


@pytest.mark.parametrize("setting, field, choices", [("sixth_control", "sixth", ("psi_0", "psi_m")),
                                                     ("delta_rates", "rates", ("with", "without"))])
@pytest.mark.parametrize("pick", [0, 1])
def test_the_delta_options_act_where_the_settings_say(hover_abdomen, setting, field, choices, pick):
    """SimSettings.sixth_control chooses what a command's sixth Delta acts on, SimSettings.delta_rates
    whether the joint motion carries dDelta/dt (docs/model.md §3.3): the period flown equals
    simulate() with a DeltaSchedule of that choice, and the two choices differ."""
    knots = np.zeros((6, N_S + 1))
    knots[5, 1:-1] = 0.05
    s = Session(hover_abdomen, SimSettings(**{setting: choices[pick]}))
    flown = s.fly_period(knots).state.x[-1]
    sc = hover_abdomen
    flights = {}
    for choice in choices:
        d = DeltaSchedule(knots[None], t0_s=0.0, dt_s=float(sc.kinematics.T) / N_S, **{field: choice})
        flights[choice] = simulate(sc.model, sc.kinematics, sc.state0, 1, 100, delta=d, envelope=sc.envelope).x[0, -1]
    assert np.array_equal(flown, flights[choices[pick]])
    assert np.abs(flights[choices[0]] - flights[choices[1]]).max() > 1e-7


def test_an_unknown_sixth_control_or_delta_rates_is_refused():
    with pytest.raises(ParameterError, match=r"sixth_control: must be one of psi_0, psi_m, got 'psi_x'"):
        SimSettings(sixth_control="psi_x")
    with pytest.raises(ParameterError, match=r"delta_rates: must be one of with, without, got 'off'"):
        SimSettings(delta_rates="off")


@pytest.mark.parametrize("named, accepted", [(4, True), (5, True), (6, False), (3, False)])
def test_a_command_for_this_period_or_the_next_is_accepted(named, accepted):
    """The simulator at the start of period 4 accepts a command for period 4 or for period 5 (a
    controller one period ahead, docs/model.md §8.3), each at its own start time; any other period is
    refused with the period it expected."""
    T, current = 0.085, 4
    period, start = command_slot(named, current, current * T, T)
    times = named * T + np.arange(N_S + 1) * T / N_S  # the command's own period
    args = (named, named * T, times, _knots().reshape(-1), period, start, T, SimSettings())
    if accepted:
        np.testing.assert_array_equal(check_command(*args), _knots())
    else:
        with pytest.raises(CommandError, match=f"period_index {named}: expected {current}"):
            check_command(*args)


# -- the timing contract and the start-up line (docs/controllers.md) ---------------------------------
def test_the_startup_line_says_what_happens_without_a_controller():
    from fwuav_sim.session import startup_line

    T = 0.0850518
    wait = startup_line(SimSettings(wait_for_controller_s=60.0), T, "/fwuav/command")
    assert wait.startswith("lock-step; T = 85.0518 ms (f = 11.7575") and "n_s = 10" in wait
    assert wait.endswith("waiting up to 60 s for a controller, then flying Delta = 0 (on_timeout = hold)")
    stop = startup_line(SimSettings(wait_for_controller_s=5.0, on_timeout="stop"), T, "/fwuav/command")
    assert stop.endswith("then stopping (on_timeout = stop)")
    open_loop = startup_line(SimSettings(), T, "/fwuav/command")
    assert "with none, open loop (Delta = 0)" in open_loop and "set wait_for_controller_s" in open_loop
    free = startup_line(SimSettings(lockstep=False, real_time_factor=2.0), T, "/fwuav/command")
    assert free.startswith("free-running at 2x real time;") and "flies Delta = 0" in free


def test_the_contract_is_the_settings_and_the_scenario():
    from fwuav_sim.scenario import load_scenario, reference_of
    from fwuav_sim.session import TIME_TOL_S, contract

    sc = load_scenario("paper_initial")
    assert reference_of(sc) == "hover_abdomen"  # the paper's initial state flies the Table 1 kinematics
    assert reference_of(load_scenario("hover_no_abdomen")) == ""  # no shipped reference has those kinematics
    c = contract(SimSettings(n_s=5, sixth_control="psi_m"), sc, "paper_initial", reference_of(sc))
    assert c["period_s"] == float(sc.kinematics.T) and c["frequency_hz"] * c["period_s"] == pytest.approx(1.0)
    assert (c["n_s"], c["sixth_control"], c["time_tolerance_s"], c["variant"]) == (5, "psi_m", TIME_TOL_S, "paper")
