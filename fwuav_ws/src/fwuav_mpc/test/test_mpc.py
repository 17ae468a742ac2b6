"""The MPC core without ROS: the problem's structure, the cost on the reference, the solver's
gradient against finite differences of the cost, and solves that lower the cost in closed loop
with the simulator's session."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_mpc.control.solver import MpcSolver, SolverOptions, box_qp, broyden, jacobian, step_weights
from fwuav_mpc.control.problem import (INTERIOR_WEIGHT, W_X, cost, first_period_knots, knot_states, knot_weights, knots_of,
                               problem_from, residuals, shifted, weighted_error)
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState
from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario
from fwuav_sim.session import Session, SimSettings


def test_problem_is_the_papers(problem):
    assert problem.n_z == 108 and problem.n_knots == 20
    w = knot_weights(20, weighting="paper")
    assert w.sum() == pytest.approx(1.0) and np.all(np.diff(w) > 0)
    assert w[-1] / w[0] == pytest.approx(10 ** 1.5)
    assert list(W_X) == [15.0] * 3 + [1.5] * 9 + [5.0] * 3 + [1.0] * 3


def test_boundaries_weighting_is_the_default(orbit, problem):
    """docs/model.md §8.2: weight 1 at the period boundaries t_10, t_20, INTERIOR_WEIGHT inside, sum 1."""
    w = problem.W_i
    assert problem.weighting == "boundaries" and w.sum() == pytest.approx(1.0)
    assert np.flatnonzero(w == w.max()).tolist() == [9, 19]
    np.testing.assert_allclose(np.delete(w, [9, 19]), INTERIOR_WEIGHT * w.max(), rtol=1e-15)
    np.testing.assert_array_equal(problem_from(orbit, weighting="paper").W_i, knot_weights(20, weighting="paper"))
    np.testing.assert_array_equal(w, knot_weights(20))
    w3 = problem_from(orbit, horizon_periods=3).W_i
    assert np.flatnonzero(w3 == w3.max()).tolist() == [9, 19, 29] and w3.sum() == pytest.approx(1.0)


def test_knots_are_zero_at_every_boundary_and_shift(problem, rng):
    z = rng.uniform(-0.1, 0.1, problem.n_z)
    k = knots_of(problem, z)[0]
    assert k.shape == (6, 21) and np.all(k[:, [0, 10, 20]] == 0.0)
    np.testing.assert_array_equal(knots_of(problem, shifted(problem, z))[0, :, :11], k[:, 10:])
    assert np.all(knots_of(problem, shifted(problem, z))[0, :, 10:] == 0.0)
    np.testing.assert_array_equal(first_period_knots(problem, z), k[:, :11])


@pytest.mark.parametrize("kw, message", [({"n_s": 7}, "n_s: must be >= 2 and divide"),
                                         ({"delta_bound_rad": 0.0}, "delta_bound_rad: must be in"),
                                         ({"horizon_periods": 0}, "horizon_periods: must be >= 1")])
def test_invalid_problem_is_refused(orbit, kw, message):
    with pytest.raises(ParameterError, match=message):
        problem_from(orbit, **kw)


def test_cost_is_zero_on_the_reference_up_to_its_periodicity(problem, orbit):
    """Delta = 0 from the orbit's own state: the first period's residuals vanish exactly; the second
    period's are the orbit's own one-period closure error, repeated."""
    X = knot_states(problem, orbit.state0, 0.0, np.zeros(problem.n_z))
    r = residuals(problem, X)[0]
    assert np.abs(r[:10]).max() < 1e-12
    closure = problem.W_x * (problem.X_ref[10] - problem.X_ref[0])  # weighted periodicity residual
    assert np.linalg.norm(r[10]) <= 2 * np.linalg.norm(closure) + 1e-12
    assert cost(problem, X)[0] < 3e-3


def test_weighted_error_at_the_paper_initial_state(problem):
    s = load_scenario("paper_initial").state0
    assert weighted_error(problem, s, 0.0)[0] == pytest.approx(0.107, abs=5e-4)  # docs/model.md §8


def test_broyden_update_matches_the_secant(rng):
    A = rng.normal(size=(4, 3, 5))
    dz, dX = rng.normal(size=5), rng.normal(size=12)
    np.testing.assert_allclose(broyden(A, dz, dX).reshape(12, 5) @ dz, dX, rtol=1e-12)


def test_solver_gradient_agrees_with_central_differences_of_the_cost(problem, rng):
    """The gradient the solver assembles (reweighted residuals times its difference Jacobian)
    against central differences of J itself along random directions. A step of 1e-7 rad keeps
    the difference clear of the lift discontinuities (the default 1e-4 rad is a smoothing scale: SolverOptions)."""
    s0 = load_scenario("paper_initial").state0
    solver = MpcSolver(problem, SolverOptions(fd_step_rad=1e-7))
    z = rng.uniform(-0.02, 0.02, problem.n_z)
    g = solver.gradient(s0, 0.0, z)
    for _ in range(3):
        d = rng.normal(size=problem.n_z)
        d /= np.linalg.norm(d)
        eps = 1e-6
        Jp, Jm = cost(problem, knot_states(problem, s0, 0.0, np.stack([z + eps * d, z - eps * d])))
        assert g @ d == pytest.approx((Jp - Jm) / (2 * eps), rel=1e-2)


def test_causal_jacobian_equals_full_horizon_differences(problem, rng):
    """Starting each perturbed trajectory at the knot before the perturbed one changes nothing."""
    s0 = load_scenario("paper_initial").state0
    z = rng.uniform(-0.02, 0.02, problem.n_z)
    X = knot_states(problem, s0, 0.0, z)[0]
    step = 1e-4
    A = jacobian(problem, s0, 0.0, z, X, step)
    np.testing.assert_allclose(jacobian(problem, s0, 0.0, z, X, step, tuple(range(20))), A, rtol=0,
                               atol=1e-8 * np.abs(A).max())  # batches from every knot: the same
    cols = [0, 17, 53, 54, 80, 107]  # first and later knots of both periods
    Z = np.repeat(z[None], len(cols), axis=0)
    Z[np.arange(len(cols)), cols] += step
    full = (knot_states(problem, s0, 0.0, Z) - X[None]) / step
    for i, c in enumerate(cols):
        np.testing.assert_allclose(A[:, :, c], full[i], rtol=0, atol=1e-8 * np.abs(full[i]).max())
        knot = problem.n_s * (c // 54) + (c % 9) + 1
        assert np.all(A[: knot - 1, :, c] == 0.0)  # causality: no effect before the knot before it


def test_solve_from_a_small_perturbation_lowers_the_cost_and_the_error(problem, orbit):
    """acados style: solve, apply the first period in the simulator's session, compare."""
    s0 = orbit.state0
    perturbed = BodyState(s0.x + 2e-4, s0.R, s0.x_dot * 1.05, s0.Omega + np.array([[0.05, 0.2, -0.05]]))
    solver = MpcSolver(problem, SolverOptions(time_budget_s=60.0, max_iterations=8))
    r = solver.solve(perturbed, 0.0)
    assert r.cost < 0.5 * r.cost_at_zero and r.iterations >= 1 and r.message
    assert np.abs(r.z).max() <= problem.delta_bound_rad
    scenario = orbit.__class__(**{**orbit.__dict__, "state0": perturbed})
    controlled, free = Session(scenario, SimSettings()), Session(scenario, SimSettings())
    controlled.fly_period(first_period_knots(problem, r.z))
    free.fly_period(None)
    T = problem.T_s
    assert weighted_error(problem, controlled.state, T)[0] < weighted_error(problem, free.state, T)[0]


def test_wall_clock_cap_still_answers_and_flags_itself(problem, monkeypatch):
    """The solver's clock advances 1 s at each reading, so the 0.05 s cap binds at its first check
    whatever the machine's speed or load; the solve still answers, and says so."""
    import itertools
    import types

    from fwuav_mpc.control import solver

    ticks = itertools.count()
    monkeypatch.setattr(solver, "time", types.SimpleNamespace(perf_counter=lambda: float(next(ticks)),
                                                              process_time=solver.time.process_time))
    s0 = load_scenario("paper_initial").state0
    r = MpcSolver(problem, SolverOptions(time_budget_s=0.05)).solve(s0, 0.0)
    assert not r.success and r.wall_cap_bound and "WALL-CLOCK CAP" in r.message
    assert r.z.shape == (problem.n_z,) and np.isfinite(r.cost)


@pytest.mark.parametrize("extra_starts", [0, 2])
def test_work_budget_is_kept_and_counted(problem, extra_starts):
    """The budget is work, per descent: at most max_jacobians difference Jacobians (108 rollouts
    each) and max_iterations iterations (4 damping candidates each), plus the 2 rollouts of each
    start; a start already descended from costs only those 2."""
    s0 = load_scenario("paper_initial").state0
    r = MpcSolver(problem, SolverOptions(max_iterations=3, max_jacobians=1, extra_starts=extra_starts)).solve(s0, 0.0)
    assert 1 <= r.starts <= extra_starts + 1 and r.jacobians == r.starts and not r.wall_cap_bound
    assert r.starts <= r.iterations <= 3 * r.starts
    assert r.rollouts == 2 * (extra_starts + 1) + problem.n_z * r.jacobians + 4 * r.iterations
    assert r.cost < r.cost_at_zero
    r0 = MpcSolver(problem, SolverOptions(max_iterations=0, extra_starts=extra_starts)).solve(s0, 0.0)
    assert r0.iterations == 0 and r0.cost <= r0.cost_at_zero


def test_the_best_start_wins_and_a_solve_is_a_pure_function_of_its_inputs(problem):
    """Multistart: the result is the lowest J of the single descents from the start points, which
    derive from (seed, period index) only; another seed gives other points."""
    s0 = load_scenario("paper_initial").state0
    opts = SolverOptions(max_jacobians=1, max_iterations=4, extra_starts=2)
    solver = MpcSolver(problem, opts)
    r = solver.solve(s0, 0.0)
    points = solver.start_points(0.0, None)
    assert len(points) == 3 and points[0] is None
    assert all(np.abs(p).max() <= opts.start_spread_rad for p in points[1:])
    single = [MpcSolver(problem, SolverOptions(max_jacobians=1, max_iterations=4, extra_starts=0)).solve(s0, 0.0, p)
              for p in points]
    assert r.cost == min(s.cost for s in single)
    np.testing.assert_array_equal(r.z, single[r.best_start].z)
    again = MpcSolver(problem, opts).solve(s0, 0.0)
    np.testing.assert_array_equal(again.z, r.z)
    other = MpcSolver(problem, SolverOptions(max_jacobians=1, max_iterations=4, extra_starts=2, seed=1))
    assert not np.array_equal(other.start_points(0.0, None)[1], points[1])
    assert not np.array_equal(solver.start_points(problem.T_s, None)[1], points[1])  # another period


def test_step_weights_bound_a_vanishing_residual_and_keep_the_others():
    """A knot whose residual vanishes weighs at most W_i / mu in the step model (unsmoothed, its
    weight grows as 1 / ||r_i|| up to the floor 1e-9 + 1e-6 max ||r||); the weight falls with the
    residual; far from zero it is the reweighted norm's W_i / ||r_i|| (docs/model.md §8.2)."""
    mu = SolverOptions().norm_smoothing
    norms = np.array([0.0, 1e-12, 1e-6, 1e-4, 1e-3, 0.03, 0.1, 2.0])
    W = np.full(len(norms), 0.5)
    c = step_weights(W, norms, mu)
    assert np.all(np.isfinite(c)) and np.all(c <= W / mu) and np.all(np.diff(c) <= 0) and np.all(np.diff(c[2:]) < 0)
    far = norms >= 30 * mu
    np.testing.assert_allclose(c[far], W[far] / norms[far], rtol=1e-3)
    legacy = step_weights(W, norms, 0.0)
    assert legacy[1] > 100 * W[1] / mu  # the pull the smoothing removes (floor 1e-9 + 1e-6 max ||r||)
    np.testing.assert_allclose(legacy[far], W[far] / norms[far], rtol=1e-12)


def test_box_qp_matches_bvls(rng):
    """The step subproblem's active-set solver against scipy's BVLS on random bounded least squares."""
    from scipy.optimize import lsq_linear

    for _ in range(50):
        M, b = rng.normal(size=(60, 20)), rng.normal(size=60) * rng.uniform(0.1, 5.0)
        lo, hi = -rng.uniform(0, 0.3, 20), rng.uniform(0, 0.3, 20)
        ref = lsq_linear(M, b, bounds=(np.minimum(lo, -1e-15), np.maximum(hi, 1e-15)), method="bvls").x
        d = box_qp(M.T @ M, M.T @ b, lo, hi)
        assert np.all(d >= lo) and np.all(d <= hi)
        f = lambda x: np.sum((M @ x - b) ** 2)  # noqa: E731
        assert f(d) <= f(ref) * (1 + 1e-10) + 1e-12


def test_cholesky_and_bvls_steps_agree(problem, rng):
    """The two step methods (SolverOptions.step_method) give the same Gauss-Newton steps."""
    s0 = load_scenario("paper_initial").state0
    z = rng.uniform(-0.02, 0.02, problem.n_z)
    X = knot_states(problem, s0, 0.0, z)[0]
    A = jacobian(problem, s0, 0.0, z, X, 1e-4)
    lams = [1e-5, 1e-2]  # many bounds active, and few
    a = MpcSolver(problem, SolverOptions(step_method="cholesky"))._steps(z, X, A, lams)
    b = MpcSolver(problem, SolverOptions(step_method="bvls"))._steps(z, X, A, lams)
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-6 * np.abs(b).max())


def test_diverging_prediction_falls_back_to_zero(problem, orbit):
    s0 = orbit.state0
    wild = BodyState(s0.x, s0.R, s0.x_dot, s0.Omega + 400.0)
    r = MpcSolver(problem).solve(wild, 0.0)
    assert not r.success and np.all(r.z == 0.0) and "Delta = 0" in r.message


@pytest.fixture
def rng():
    return np.random.default_rng(5)


def test_uncontrolled_flight_leaves_the_orbit_within_two_periods(problem):
    """The paper's premise (§4.5): without control the weighted error passes 10 by t = 2T."""
    sc = load_scenario("paper_initial")
    tr = simulate(sc.model, sc.kinematics, sc.state0, 2, 100)
    end = tr.state_at(200)
    assert weighted_error(problem, sc.state0, 0.0)[0] < 0.11
    assert weighted_error(problem, end, 2 * problem.T_s)[0] > 10.0
