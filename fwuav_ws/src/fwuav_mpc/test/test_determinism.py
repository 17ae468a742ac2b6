"""Issue #11: the closed loop's result does not depend on how busy the machine is. The same two
periods (Session + solver, the work budget only) flown on an idle machine and with two busy-loop
processes competing for the 2 cores give the same Delta and the same weighted errors, bit for bit."""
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
    np.testing.assert_array_equal(d_load, d_idle)  # bit for bit: load changes only how long it takes
    np.testing.assert_array_equal(e_load, e_idle)
    assert np.abs(d_idle).max() > 0.0 and e_idle[-1] < e_idle[0]  # it did control the flight


SOLVE_IN_A_PROCESS = """
import sys
from fwuav_mpc.control.solver import MpcSolver, SolverOptions
from fwuav_mpc.control.problem import problem_from
from fwuav_sim.scenario import load_scenario
r = MpcSolver(problem_from(load_scenario("hover_abdomen")), SolverOptions(max_iterations=4, max_jacobians=1)).solve(
    load_scenario("paper_initial").state0, 0.0)
print(repr([float(v) for v in r.z] + [float(r.cost)]))
"""


def test_same_solve_with_one_and_two_blas_threads():
    """A campaign's Dask workers run with one BLAS thread (distributed sets OPENBLAS_NUM_THREADS=1
    in the processes it starts), the process that resumes or checks a campaign with as many as it
    likes: the same solve (the Cholesky steps of box_qp, the normal equations) gives the same bits
    with 1 and with 2 BLAS threads."""
    import os

    out = {}
    for n in ("1", "2"):
        env = {**os.environ, "OPENBLAS_NUM_THREADS": n, "OMP_NUM_THREADS": n}
        out[n] = subprocess.run([sys.executable, "-c", SOLVE_IN_A_PROCESS], env=env, capture_output=True, text=True,
                                timeout=300, check=True).stdout
    assert out["1"] == out["2"] and out["1"].startswith("[")


def _real_time_flight(periods: int = 3):
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly as fly_controller
    from fwuav_mpc.control.realtime import RealTimeMpc

    flight = fly_controller(RealTimeMpc(ControlSetup()), periods)
    return np.array([c.delta for c in flight.commands]), np.array(flight.errors)


def test_the_real_time_mpc_is_the_same_idle_and_loaded(busy):
    """The real-time MPC's budget is work too (iterations, rollouts): the same knots and errors, bit for
    bit, with the cores idle and with two busy loops on them."""
    for p in busy:
        p.send_signal(19)  # SIGSTOP
    d_idle, e_idle = _real_time_flight()
    for p in busy:
        p.send_signal(18)  # SIGCONT
    d_load, e_load = _real_time_flight()
    assert all(p.poll() is None for p in busy)
    np.testing.assert_array_equal(d_load, d_idle)
    np.testing.assert_array_equal(e_load, e_idle)
    assert e_idle[-1] < e_idle[0]


REAL_TIME_IN_A_PROCESS = """
from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.loop import fly
from fwuav_mpc.control.realtime import RealTimeMpc
f = fly(RealTimeMpc(ControlSetup()), 2)
print(repr([float(v) for c in f.commands for v in c.delta.ravel()] + [float(e) for e in f.errors]))
"""


def test_the_real_time_mpc_is_the_same_with_one_and_two_kernel_threads():
    """Free-running, the controller node runs the compiled model on one thread (kernel_threads:=1), the
    in-process harness on all: each trajectory of a batch is integrated by one thread, so the answers
    are the same bits."""
    import os

    out = {n: subprocess.run([sys.executable, "-c", REAL_TIME_IN_A_PROCESS], env={**os.environ, "NUMBA_NUM_THREADS": n},
                             capture_output=True, text=True, timeout=300, check=True).stdout for n in ("1", "2")}
    assert out["1"] == out["2"] and out["1"].startswith("[")
