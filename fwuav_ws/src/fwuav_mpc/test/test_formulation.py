"""The authors' formulation of the MPC problem (docs/model.md §8, problem.FORMULATIONS): the sixth
control on psi_m, Delta changing by at most 0.05 rad per interval (a linear inequality, solved by
ineq_qp); its constraints, its step solver, and a closed loop with it."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from fwuav_mpc.studies.bench import closed_loop
from fwuav_mpc.control.solver import MpcSolver, SolverOptions, box_qp, ineq_qp, jacobian
from fwuav_mpc.control.problem import knot_states, knots_of, problem_from, weighted_error
from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.params import ParameterError
from fwuav_sim.scenario import load_scenario
from fwuav_sim.session import Session, SimSettings


@pytest.fixture(scope="module")
def authors(orbit):
    return problem_from(orbit, formulation="authors")


@pytest.fixture
def rng():
    return np.random.default_rng(11)


def test_delta_rates_reach_the_prediction(orbit):
    """MpcProblem.delta_rates (default: the reference scenario's, 'with') is what its predictions
    fly: a 'without' problem predicts the flight of DeltaSchedule(rates='without'); bad names refused."""
    from dataclasses import replace

    from fwuav_sim.model.simulate import simulate

    assert problem_from(orbit).delta_rates == "with"
    assert problem_from(replace(orbit, delta_rates="without")).delta_rates == "without"
    without = problem_from(orbit, formulation="authors", delta_rates="without")
    z = 0.002 * np.sin(np.arange(without.n_z))
    X = knot_states(without, orbit.state0, 0.0, z)[0]
    assert np.all(np.isfinite(X))
    d = DeltaSchedule(knots_of(without, z), 0.0, without.T_s / without.n_s, "psi_m", "without")
    tr = simulate(orbit.model, orbit.kinematics, orbit.state0, 2, 100, delta=d)
    np.testing.assert_array_equal(X[-1], tr.state_at(200).to_vector()[0])
    with_rates = knot_states(problem_from(orbit, formulation="authors"), orbit.state0, 0.0, z)[0]
    assert np.abs(with_rates[-1] - X[-1]).max() > 1e-6
    with pytest.raises(ParameterError, match=r"delta_rates: must be one of with, without, got 'no'"):
        problem_from(orbit, delta_rates="no")


def test_formulations_set_the_sixth_control_and_the_bounds(orbit, authors):
    paper = problem_from(orbit)
    assert (paper.formulation, paper.sixth, paper.delta_bound_rad) == ("paper", "psi_0", 0.2)
    assert paper.delta_step_rad is None
    assert (authors.sixth, authors.delta_bound_rad, authors.delta_step_rad) == ("psi_m", 0.25, 0.05)
    assert paper.step_constraints() is None
    assert problem_from(orbit, formulation="authors", delta_bound_rad=0.1).delta_bound_rad == 0.1
    assert problem_from(orbit, formulation="authors", delta_step_rad=0.0).step_constraints() is None
    with pytest.raises(ParameterError, match="formulation: must be one of paper, authors"):
        problem_from(orbit, formulation="fmincon")
    with pytest.raises(ParameterError, match="step_method: only 'cholesky'"):
        MpcSolver(authors, SolverOptions(step_method="bvls"))


def test_step_constraints_are_the_knot_differences(authors, rng):
    """G z = Delta_k - Delta_(k-1) over every interval of every period and control, boundaries
    (Delta = 0) included; the largest feasible |Delta| is 5 steps of 0.05 = 0.25 rad."""
    G, s = authors.step_constraints()
    assert G.shape == (2 * 6 * 10, authors.n_z) and s == 0.05
    z = rng.uniform(-0.2, 0.2, authors.n_z)
    diffs = np.diff(knots_of(authors, z)[0].reshape(6, 21), axis=1)  # (6, 20): both periods in turn
    np.testing.assert_allclose(np.sort(G @ z), np.sort(diffs.ravel()), rtol=0, atol=1e-15)
    tent = np.r_[0.05 * np.arange(1, 6), 0.05 * np.arange(4, 0, -1)]  # 0.05 .. 0.25 .. 0.05
    z = np.tile(tent, 12)
    assert authors.feasible(z) and not authors.feasible(z * 1.01)
    assert not authors.feasible(np.r_[0.06, np.zeros(authors.n_z - 1)])  # one jump of 0.06 from 0


def test_ineq_qp_is_box_qp_on_a_box_and_the_optimum_on_general_rows(rng):
    """ineq_qp against box_qp (box rows) and against SLSQP (random rows): feasible, and an
    objective no higher than the reference's."""
    n = 24
    for _ in range(10):
        M = rng.normal(size=(40, n))
        H, g = M.T @ M + 0.05 * np.eye(n), 3.0 * rng.normal(size=n)
        lo, hi = -rng.uniform(0.01, 0.5, n), rng.uniform(0.01, 0.5, n)
        eye = np.eye(n)
        np.testing.assert_allclose(ineq_qp(H, g, np.concatenate([eye, -eye]), np.r_[hi, -lo]),
                                   box_qp(H, g, lo, hi), rtol=0, atol=1e-12)
        A, b = rng.normal(size=(36, n)), rng.uniform(0.05, 1.0, 36)
        d = ineq_qp(H, g, A, b)
        f = lambda x: 0.5 * x @ H @ x - g @ x  # noqa: E731
        ref = minimize(f, np.zeros(n), jac=lambda x: H @ x - g, method="SLSQP",
                       constraints=[{"type": "ineq", "fun": lambda x: b - A @ x, "jac": lambda x: -A}],
                       options={"ftol": 1e-14, "maxiter": 1000}).x
        assert np.max(A @ d - b) <= 1e-12
        assert f(d) <= f(ref) + 1e-10 * abs(f(ref))


def test_ineq_qp_at_a_degenerate_vertex_is_the_optimum(rng):
    """Box |d| <= 0.1 and differences |d_k - d_(k-1)| <= 0.05 from d_0 = 0 (the authors' rows with a tight
    box): d_2 = 0.1 is reached by two steps of 0.05, so the box row is the sum of two difference rows, a
    degenerate vertex that made the Schur complement singular (LinAlgError). A gradient pulling every
    component up puts the optimum there: feasible, and no higher than SLSQP's."""
    n = 6
    eye = np.eye(n)
    diff = eye - np.eye(n, k=-1)  # d_k - d_(k-1), with d_(-1) = 0
    A, b = np.concatenate([eye, -eye, diff, -diff]), np.r_[np.full(2 * n, 0.1), np.full(2 * n, 0.05)]
    f = None
    for _ in range(5):
        H = np.diag(rng.uniform(0.5, 2.0, n))  # separable: each component wants to be as high as it may
        g = H @ np.full(n, 1.0)  # the unconstrained optimum d = 1 lies far outside
        d = ineq_qp(H, g, A, b)
        f = lambda x: 0.5 * x @ H @ x - g @ x  # noqa: E731
        ref = minimize(f, np.zeros(n), jac=lambda x: H @ x - g, method="SLSQP",
                       constraints=[{"type": "ineq", "fun": lambda x: b - A @ x, "jac": lambda x: -A}],
                       options={"ftol": 1e-14, "maxiter": 1000}).x
        assert np.max(A @ d - b) <= 1e-12 and f(d) <= f(ref) + 1e-10 * abs(f(ref))
        np.testing.assert_allclose(d, [0.05, 0.1, 0.1, 0.1, 0.1, 0.1], rtol=0, atol=1e-12)  # d_1: the vertex
    assert f is not None


@pytest.mark.parametrize("bound", [0.1, 0.075, 0.05])
def test_the_authors_formulation_with_a_tight_box_solves(orbit, bound):
    """delta_bound_rad below what the per-interval limit alone allows (0.25): the solve answers inside both
    limits and lowers the cost (it raised LinAlgError from the paper's state at these bounds)."""
    pb = problem_from(orbit, formulation="authors", delta_bound_rad=bound)
    r = MpcSolver(pb, SolverOptions(max_iterations=3, max_jacobians=1, extra_starts=0)).solve(
        load_scenario("paper_initial").state0, 0.0)
    assert pb.feasible(r.z) and np.abs(r.z).max() <= bound + 1e-12 and r.cost < r.cost_at_zero


def test_steps_keep_the_per_interval_limit(authors, rng):
    """The solver's steps from a feasible point stay feasible, and some limit is active at small
    damping (so the limit matters and is not just the box)."""
    s0 = load_scenario("paper_initial").state0
    z = np.zeros(authors.n_z)
    X = knot_states(authors, s0, 0.0, z)[0]
    A = jacobian(authors, s0, 0.0, z, X, 1e-4)
    steps = MpcSolver(authors)._steps(z, X, A, [1e-6, 1e-2])
    G, s = authors.step_constraints()
    for d in steps:
        assert authors.feasible(z + d, tol=1e-12)
    assert np.max(np.abs(G @ steps[0])) >= s - 1e-9  # active at the smallest damping


def test_authors_closed_loop_lowers_the_error_and_is_deterministic(authors):
    """Two periods from the paper's initial state, in-process, at the default work budget (2
    Jacobians per descent):
    the weighted error at 1T and 2T below the uncontrolled flight's (with the same psi_m
    kinematics) and below the initial one; Delta within the authors' limits; the same Delta twice."""
    opts = SolverOptions(max_jacobians=2)
    a = closed_loop(authors, opts, 2)
    b = closed_loop(authors, opts, 2)
    free = Session(load_scenario("paper_initial"), SimSettings(sixth_control="psi_m"))
    open_loop = []
    for _ in range(2):
        free.fly_period(np.zeros((6, 11)))
        open_loop.append(float(weighted_error(authors, free.state, free.period_start_s)[0]))
    err = a["errors"]
    assert err[1] < open_loop[0] and err[2] < open_loop[1]
    assert err[1] < err[0] and err[2] < err[0]
    for s in a["solves"]:
        assert authors.feasible(np.array(s["z"]), tol=1e-12) and s["jacobians"] <= 2 * (1 + opts.extra_starts)
    np.testing.assert_array_equal(np.array([s["z"] for s in a["solves"]]), np.array([s["z"] for s in b["solves"]]))
    assert a["errors"] == b["errors"]


def test_the_command_line_names_the_same_formulations_and_weightings():
    """The verbs spell the names out (their parsers run before the workspace is built)."""
    import argparse

    from fwuav_sim.model.kinematics import DELTA_RATES

    from fwuav_mpc.control.problem import FORMULATIONS, WEIGHTINGS
    from fwuav_mpc.verb import bench, demo

    assert demo.FORMULATIONS == tuple(FORMULATIONS) and demo.WEIGHTINGS == WEIGHTINGS
    assert demo.DELTA_RATES == DELTA_RATES
    p = argparse.ArgumentParser()
    bench.add_arguments(p)
    assert next(a for a in p._actions if a.dest == "formulation").choices == tuple(FORMULATIONS)
