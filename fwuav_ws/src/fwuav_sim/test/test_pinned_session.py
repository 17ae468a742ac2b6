"""The simulator workspace's outputs pinned against independent computations (issue #31).

A period flown by Session against the same flight integrated here in one call; the boundary's energy
against E = 1/2 m |x_dot|^2 - m g z written out; the whole start-up line, the whole contract and each
refusal's full text (what the simulator node prints and publishes), at the edges of each range.
"""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario
from fwuav_sim.session import (BOUNDARY_TOL_RAD, TIME_TOL_S, CommandError, LockStep, Session, SimSettings,
                               boundary_samples, check_command, command_slot, contract, settings_from,
                               Verdict, startup_line)

T = 0.0850518


def knots(value: float = 0.01, n_s: int = 10) -> np.ndarray:
    k = np.zeros((6, n_s + 1))
    k[:, 1:-1] = value
    return k


def test_periods_flown_by_the_session_are_one_integration_here():
    sc = load_scenario("paper_initial")
    s = Session(sc, SimSettings())
    k = knots(0.02)
    out = s.fly_period(k)
    assert (out.period_index, out.n_valid, out.status, s.period_index) == (0, 101, None, 1)
    Ts = float(sc.kinematics.T)
    delta = DeltaSchedule(k[None], 0.0, Ts / 10, "psi_0", "with")
    ref = simulate(sc.model, sc.kinematics, sc.state0, 1, 100, delta=delta, envelope=sc.envelope)
    assert np.array_equal(out.state.to_vector(), ref.rows_of(0).to_vector())
    assert np.allclose(out.t, np.arange(101) * Ts / 100, rtol=0, atol=1e-15)
    assert s.period_start_s == Ts and np.array_equal(s.state.to_vector(), ref.state_at(100).to_vector())
    assert set(out.diagnostics) and all(len(v) == 101 for v in out.diagnostics.values())
    out1 = s.fly_period(None)  # Delta = 0 from t = T: this state leaves the envelope in that period
    ref1 = simulate(sc.model, sc.kinematics, ref.state_at(100), 1, 100, t0_s=Ts, envelope=sc.envelope)
    assert out1.period_index == 1 and np.array_equal(out1.state.to_vector(), ref1.rows_of(0).to_vector(),
                                                     equal_nan=True)
    assert out1.status == ref1.status[0] and out1.status.startswith("diverged at t = 0.112268 s (step 32)")
    assert out1.n_valid == 32 and s.period_index == 1 and s.period_start_s == Ts  # not advanced


def test_the_boundary_energy_is_the_hover_energy_written_out():
    sc = load_scenario("paper_initial")
    s = Session(sc, SimSettings())
    s.fly_period(None)
    b = boundary_samples(s)
    p = sc.model.params
    st = s.state
    E = 0.5 * p.m * float(st.x_dot[0] @ st.x_dot[0]) - p.m * p.g * float(st.x[0, 2])
    assert (b.period_index, b.n_valid, b.status) == (1, 1, None)
    assert b.t.tolist() == [s.period_start_s] and b.diagnostics["E"][0] == pytest.approx(E, rel=1e-12)


def test_the_start_up_lines_in_full():
    s = SimSettings(wait_for_controller_s=2.5)
    assert startup_line(s, T, "/c") == ("lock-step; T = 85.0518 ms (f = 11.7575407 Hz), n_s = 10, commands on /c; "
                                        "waiting up to 2.5 s for a controller, then flying Delta = 0 (on_timeout = hold)")
    assert startup_line(SimSettings(), T, "/c") == (
        "lock-step; T = 85.0518 ms (f = 11.7575407 Hz), n_s = 10, commands on /c; a controller already publishing "
        "is waited for, up to 30 s per period; with none, open loop (Delta = 0). Starting a controller later? set "
        "wait_for_controller_s (e.g. 30)")
    free = SimSettings(lockstep=False, real_time_factor=1.5, n_s=5, substeps_per_period=100)
    assert startup_line(free, T, "/c") == (
        "free-running at 1.5x real time; T = 85.0518 ms (f = 11.7575407 Hz), n_s = 5, commands on /c; a period "
        "whose command has not arrived flies Delta = 0. A controller must be publishing before the start "
        "(wait_first_command:=true waits for its first command)")
    first = SimSettings(lockstep=False, wait_first_command=True, wait_for_controller_s=1.0, on_timeout="stop")
    assert startup_line(first, T, "/c") == (
        "free-running at 1x real time after the first command; T = 85.0518 ms (f = 11.7575407 Hz), n_s = 10, "
        "commands on /c; waiting up to 1 s for a controller, then stopping (on_timeout = stop)")
    free_wait = SimSettings(lockstep=False, wait_for_controller_s=1.0)  # free-running waits for nothing
    assert "waiting up to" not in startup_line(free_wait, T, "/c")


def test_the_contract_in_full():
    sc = load_scenario("paper_initial")
    s = SimSettings(substeps_per_period=200, n_s=5, delta_bound_rad=0.3, sixth_control="psi_m", delta_rates="without",
                    lockstep=False, real_time_factor=2.0, wait_first_command=True, command_timeout_s=4.0,
                    on_timeout="stop", wait_for_controller_s=7.0)
    Ts = float(sc.kinematics.T)
    assert contract(s, sc, "paper_initial", "hover_abdomen") == {
        "scenario": "paper_initial", "reference": "hover_abdomen", "variant": "paper", "period_s": Ts,
        "frequency_hz": 1.0 / Ts, "substeps_per_period": 200, "n_s": 5, "time_tolerance_s": 1e-9,
        "delta_bound_rad": 0.3, "sixth_control": "psi_m", "delta_rates": "without", "lockstep": False,
        "real_time_factor": 2.0, "wait_first_command": True, "command_timeout_s": 4.0, "on_timeout": "stop",
        "wait_for_controller_s": 7.0}
    assert (TIME_TOL_S, BOUNDARY_TOL_RAD) == (1e-9, 1e-12)


@pytest.mark.parametrize("name, lo, hi, kind", [
    ("substeps_per_period", 1, 100000, "an integer"), ("periods", 0, 10000000, "an integer"),
    ("real_time_factor", 0.0, 1000.0, "a number"), ("command_timeout_s", 0.001, 86400.0, "a number"),
    ("wait_for_controller_s", 0.0, 86400.0, "a number"), ("delta_bound_rad", 0.0, 1.5, "a number"),
    ("n_s", 1, 1000, "an integer"),
])
def test_each_range_takes_its_edges_and_refuses_past_them(name, lo, hi, kind):
    extra = {"substeps_per_period": 1000} if name == "n_s" else {}
    extra = {"n_s": 1} if name == "substeps_per_period" else extra
    for v in (lo, hi):
        assert getattr(SimSettings(**{name: v}, **extra), name) == v
    step = 1 if kind == "an integer" else 1e-6
    for v in (lo - step, hi + step):
        with pytest.raises(ParameterError) as err:
            SimSettings(**{name: v}, **extra)
        assert str(err.value) == f"{name}: must be {kind} in [{lo:g}, {hi:g}], got {v!r}"
    with pytest.raises(ParameterError, match=f"^{name}: must be {kind}"):
        SimSettings(**{name: True}, **extra)


def test_other_refusals_in_full():
    for name in ("lockstep", "wait_first_command"):
        with pytest.raises(ParameterError) as err:
            SimSettings(**{name: 1})
        assert str(err.value) == f"{name}: must be true or false, got 1"
    with pytest.raises(ParameterError) as err:
        SimSettings(sixth_control="psi_x")
    assert str(err.value) == "sixth_control: must be one of psi_0, psi_m, got 'psi_x'"
    with pytest.raises(ParameterError) as err:
        SimSettings(delta_rates="maybe")
    assert str(err.value) == "delta_rates: must be one of with, without, got 'maybe'"
    with pytest.raises(ParameterError) as err:
        settings_from({"n_s": 5, "zeta": 1, "alpha": 2})
    assert str(err.value).startswith("alpha: unknown setting (allowed: command_timeout_s, delta_bound_rad, ")
    assert settings_from({"n_s": 5}) == SimSettings(n_s=5)


def test_a_command_at_the_edges_of_its_tolerances():
    s = SimSettings(delta_bound_rad=0.5)
    t0 = 3 * T
    times = t0 + np.arange(11) * (T / 10)
    k = knots(0.5)
    k[:, 0] = k[:, -1] = 0.9e-12  # within BOUNDARY_TOL_RAD: accepted, and set to 0
    out = check_command(3, t0 + 0.9e-9, times + 0.9e-9, k.reshape(-1), 3, t0, T, s)
    assert np.array_equal(out[:, [0, -1]], np.zeros((6, 2))) and np.array_equal(out[:, 1:-1], k[:, 1:-1])
    cases = [
        ((3, t0 + 2e-9, times, k), f"start_time_s {t0 + 2e-9!r}: period 3 starts at {t0!r} s"),
        ((3, t0, times + np.r_[np.zeros(10), 2e-9], k), f"knot_times_s: expected 11 times {T / 10:.6g} s apart from "
                                                         f"{t0:.6g} s"),
        ((3, t0, times[:-1], k), "knot_times_s: expected 11 times"),
        ((3, t0, times, knots(0.5000001)), "delta: |Delta| = 0.5 rad exceeds delta_bound_rad 0.5 rad"),
        ((3, t0, times, np.pad(np.full((6, 9), 0.1), ((0, 0), (1, 1)), constant_values=2e-12)),
         "delta: must be 0 at both period boundaries (docs/model.md §8)"),
        ((3, t0, times, k[:, :-1]), "delta: expected 6 x 11 = 66 values, got 60"),
        ((2, t0, times, k), "period_index 2: expected 3"),
    ]
    for (period, start, tt, d), message in cases:
        with pytest.raises(CommandError) as err:
            check_command(period, start, tt, np.asarray(d).reshape(-1), 3, t0, T, s)
        assert str(err.value).startswith(message), (str(err.value), message)
    assert command_slot(4, 3, t0, T) == (4, t0 + T)
    assert command_slot(3, 3, t0, T) == (3, t0) and command_slot(5, 3, t0, T) == (3, t0)


def test_the_held_note_counts_and_lists_the_held_periods():
    ls = LockStep(SimSettings(on_timeout="hold"), "/c")
    assert ls.held_note() == ""
    for p in range(12):
        ls.decide(p, publishers=1)
    assert ls.held == list(range(12)) and ls.never_commanded()
    assert ls.held_note() == ("; 12 of 12 periods flew Delta = 0 in place of a command "
                              "(periods 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, ...)")
    ls.receive(12, knots())
    v = ls.decide(12, publishers=1)
    assert v.go and v.knots is not None and not ls.never_commanded() and ls.commanded == 1
    v = ls.decide(13, publishers=1)
    assert v == (True, None, "warning", "period 13: no command within 30 s: flying Delta = 0 (on_timeout = hold)")
    ten = LockStep(SimSettings(), "/c")
    for p in range(10):
        ten.decide(p, publishers=1)
    assert ten.held_note().endswith("(periods 0, 1, 2, 3, 4, 5, 6, 7, 8, 9)")


def test_a_controller_awaited_for_half_a_second_is_waited_for_in_every_period():
    """wait_for_controller_s > 0 (here 0.5 s) means a controller is expected: each lock-step period
    waits for its command and, with none, times out (on_timeout hold) rather than flying open loop."""
    lock = LockStep(SimSettings(wait_for_controller_s=0.5), "/fwuav/cmd")
    assert lock.controller_expected(0) and lock.must_wait(0, 0)
    assert lock.decide(0, 0) == Verdict(True, None, "warning",
                                        "period 0: no command within 30 s: flying Delta = 0 (on_timeout = hold)")
    assert lock.held == [0] and lock.never_commanded()
    idle = LockStep(SimSettings(), "/fwuav/cmd")
    assert not idle.controller_expected(0) and not idle.must_wait(0, 0)
