"""Issue #11: the closed loop's result does not depend on how busy the machine is. The same two
periods (Session + solver, the work budget only) flown on an idle machine and with two busy-loop
processes competing for the 2 cores give the same Delta and the same weighted errors."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from fwuav_mpc.control.solver import MpcSolver, SolverOptions
from fwuav_mpc.control.problem import first_period_knots, problem_from, shifted, weighted_error
from fwuav_sim.scenario import load_scenario
from fwuav_sim.session import Session, SimSettings

OPTIONS = SolverOptions(max_iterations=4, max_jacobians=1)


def fly(problem, periods=2):
    solver = MpcSolver(problem, OPTIONS)
    session = Session(load_scenario("paper_initial"), SimSettings())
    deltas, errors, z = [], [weighted_error(problem, session.state, 0.0)[0]], None
    for _ in range(periods):
        r = solver.solve(session.state, session.period_start_s, None if z is None else shifted(problem, z))
        n = OPTIONS.extra_starts + 1  # the budget is per descent (SolverOptions)
        assert not r.wall_cap_bound and r.iterations <= n * OPTIONS.max_iterations and r.jacobians <= n
        z = r.z
        deltas.append(first_period_knots(problem, z))
        session.fly_period(deltas[-1])
        errors.append(weighted_error(problem, session.state, session.period_start_s)[0])
    return np.array(deltas), np.array(errors)


@pytest.fixture
def busy():
    """Two processes spinning on the CPU for the duration of the test."""
    procs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    yield procs
    for p in procs:
        p.kill()
        p.wait()


def test_same_delta_and_errors_idle_and_loaded(busy):
    problem = problem_from(load_scenario("hover_abdomen"))
    for p in busy:  # pause the load for the idle run
        p.send_signal(19)  # SIGSTOP
    d_idle, e_idle = fly(problem)
    for p in busy:
        p.send_signal(18)  # SIGCONT
    d_load, e_load = fly(problem)
    assert all(p.poll() is None for p in busy)  # the load ran through the second flight
    np.testing.assert_allclose(d_load, d_idle, rtol=0, atol=1e-9)
    np.testing.assert_allclose(e_load, e_idle, rtol=0, atol=1e-9)
    assert np.abs(d_idle).max() > 0.0 and e_idle[-1] < e_idle[0]  # it did control the flight
