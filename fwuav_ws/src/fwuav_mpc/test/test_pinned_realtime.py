"""The real-time MPC's figures pinned against independent computations and recorded values (issue #31).

The other tests of rt-mpc compare it with itself (one and two threads, idle and loaded, a prediction
with the flight it predicts). Here: the numbers ./fwuav demo prints and README.md states (period 0
from the paper's state: J 1.552 -> 0.0002363, 1 step, 9 rollouts; the weighted error 0.1070 /
0.0124 / 0.0054 / 0.0050 at 0..3T; max|Delta| 0.019 rad), recorded at commit 1235c88 with the
tolerance stated, and the problem's matrices against a second derivation (numpy's SVD and least
squares on the stacked system, scipy's rotation log for the tangent error, the weights of
docs/model.md §8 written out).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario

from fwuav_mpc.control import realtime as rt
from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.poincare import cached_jacobians

#: docs/model.md §8: the tangent weights, 15 on x, 1.5 sqrt(2) on log R, 5 on x_dot, 1 on Omega.
W = np.r_[[15.0] * 3, [1.5 * math.sqrt(2.0)] * 3, [5.0] * 3, [1.0] * 3]
W_X = np.r_[[15.0] * 3, [1.5] * 9, [5.0] * 3, [1.0] * 3]


@pytest.fixture(scope="module")
def setup():
    return ControlSetup()


@pytest.fixture(scope="module")
def paper_state():
    return load_scenario("paper_initial").state0


def tangent_error_here(setup: ControlSetup, state) -> np.ndarray:
    """x - x_d, log(R_d^T R) (scipy), x_dot - x_dot_d, Omega - Omega_d against X_d(0)."""
    ref = setup.orbit.state0
    rot = Rotation.from_matrix(ref.R[0].T @ state.R[0]).as_rotvec()
    return np.r_[state.x[0] - ref.x[0], rot, state.x_dot[0] - ref.x_dot[0], state.Omega[0] - ref.Omega[0]]


def test_the_options_are_the_documented_defaults_and_budget():
    o = rt.RealTimeOptions()
    assert (o.lam, o.directions, o.iterations, o.jacobian, o.rtol, o.fd_step_rad, o.bound_rad) == \
        (0.03, 12, 3, "orbit", 0.01, 1e-3, 0.2)
    assert rt.STEP_LENGTHS == (1.0, 0.5, 0.25) and rt.JACOBIANS == ("orbit", "difference")
    assert o.max_rollouts == 12  # README: a work budget of <= 12 one-period rollouts
    assert rt.RealTimeOptions(jacobian="difference").max_rollouts == 3 + 12 + 9
    assert rt.RealTimeOptions(iterations=0, directions=5, jacobian="difference").max_rollouts == 8


@pytest.mark.parametrize("field, good, bad, message", [
    ("lam", 100.0, 100.0001, "lam: must be in (0, 100], got 100.0001"),
    ("lam", 1e-12, 0.0, "lam: must be in (0, 100], got 0.0"),
    ("directions", 1, 0, "directions: must be an integer >= 1, got 0"),
    ("directions", 54, 2.0, "directions: must be an integer >= 1, got 2.0"),
    ("iterations", 0, -1, "iterations: must be an integer in [0, 100], got -1"),
    ("iterations", 100, 101, "iterations: must be an integer in [0, 100], got 101"),
    ("iterations", 100, 1.0, "iterations: must be an integer in [0, 100], got 1.0"),
    ("rtol", 0.0, 1.0, "rtol: must be in [0, 1), got 1.0"),
    ("rtol", 0.999, -0.1, "rtol: must be in [0, 1), got -0.1"),
    ("fd_step_rad", 0.01, 0.0100001, "fd_step_rad: must be in (0, 0.01] rad, got 0.0100001"),
    ("fd_step_rad", 1e-9, 0.0, "fd_step_rad: must be in (0, 0.01] rad, got 0.0"),
    ("bound_rad", 1.5, 1.5000001, "bound_rad: must be in (0, 1.5] rad, got 1.5000001"),
    ("bound_rad", 1e-9, 0.0, "bound_rad: must be in (0, 1.5] rad, got 0.0"),
    ("jacobian", "difference", "exact", "jacobian: must be one of orbit, difference, got 'exact'"),
])
def test_each_option_takes_its_edge_and_refuses_past_it_with_the_message(field, good, bad, message):
    assert getattr(rt.RealTimeOptions(**{field: good}), field) == good
    with pytest.raises(ParameterError) as err:
        rt.RealTimeOptions(**{field: bad})
    assert str(err.value) == message


def test_the_problem_is_a_second_derivation_of_its_matrices(setup):
    """V: the 12 leading right singular vectors of W B (numpy's SVD of W B here, compared as the
    subspace and the singular values); K: the ridge least squares of ||W (A dx + B u)||^2 + lam ||u||^2
    solved as a stacked lstsq; M_orbit = B V; the box the smaller of 0.2 and the simulator's 0.5."""
    pb = rt.boundary_problem(setup, rt.RealTimeOptions())
    A, B = cached_jacobians(setup)
    assert pb.V.shape == (54, 12) and np.allclose(pb.V.T @ pb.V, np.eye(12), atol=1e-12)
    sv = np.linalg.svd(W[:, None] * B, compute_uv=False)
    assert np.allclose(np.linalg.svd((W[:, None] * B) @ pb.V, compute_uv=False), sv[:12], rtol=1e-10)
    lam = 0.03
    stacked = np.vstack([W[:, None] * B, math.sqrt(lam) * np.eye(54)])
    K = np.linalg.lstsq(stacked, np.vstack([W[:, None] * A, np.zeros((54, 12))]), rcond=None)[0]
    assert np.allclose(pb.K, K, rtol=1e-8, atol=1e-10 * np.abs(K).max())
    assert np.allclose(pb.M_orbit, B @ pb.V, rtol=0, atol=1e-14 * np.abs(B).max())
    assert pb.lam == 0.03 and pb.bound_rad == 0.2
    assert rt.boundary_problem(setup, rt.RealTimeOptions(bound_rad=1.0)).bound_rad == 0.5
    assert np.array_equal(pb.W, W)
    assert rt.boundary_problem(setup, rt.RealTimeOptions(directions=3)).V.shape == (54, 3)
    with pytest.raises(ParameterError, match=r"^directions: must be in \[1, 54\] \(6 \(n_s - 1\)\), got 55$"):
        rt.boundary_problem(setup, rt.RealTimeOptions(directions=55))


def test_the_cost_and_the_box(setup):
    pb = rt.boundary_problem(setup, rt.RealTimeOptions())
    E = np.array([np.arange(12) * 0.01, np.full(12, np.nan)])
    C = np.array([np.full(12, 0.1), np.zeros(12)])
    J = pb.cost(E, C)
    assert J[0] == pytest.approx(float(((W * E[0]) ** 2).sum() + 0.03 * 12 * 0.01), rel=1e-14)
    assert J[1] == math.inf
    big = np.zeros((1, 12))
    big[0, 0] = 10.0
    u = pb.u_of(big)
    assert np.abs(u).max() == pytest.approx(0.2, rel=1e-15)
    assert np.allclose(u, np.clip(10.0 * pb.V[:, 0], -0.2, 0.2)[None], rtol=0, atol=1e-15)


def test_period_0_from_the_papers_state_is_the_recorded_solve(setup, paper_state):
    """README and ./fwuav demo: J 1.552 -> 0.0002363, 1 step, 9 rollouts, 'converged (no step length
    lowers J)', predicted error 0.01245, max|Delta| 0.019 rad (recorded at 1235c88; rel 1e-6). J at
    Delta = 0 and the predicted error are also the flight of Delta = 0 and of the command, measured here."""
    opt = rt.RealTimeOptions()
    pb = rt.boundary_problem(setup, opt)
    s = rt.solve(pb, opt, paper_state, 0.0)
    assert s.J_zero == pytest.approx(1.5524455236811112, rel=1e-6)
    assert s.J == pytest.approx(0.00023630225479846152, rel=1e-6)
    assert (s.steps, s.rollouts, s.why) == (1, 9, "converged (no step length lowers J)")
    assert s.J == pytest.approx(float(((W * s.e) ** 2).sum() + 0.03 * (s.c ** 2).sum()), rel=1e-12)
    orbit = setup.orbit
    free = simulate(orbit.model, orbit.kinematics, paper_state, 1, 100, envelope=orbit.envelope).state_at(100)
    e0 = tangent_error_here(setup, free)
    assert s.J_zero == pytest.approx(float(((W * e0) ** 2).sum()), rel=1e-9)
    cmd = rt.RealTimeMpc(setup).compute(setup.boundary(0, 0.0, paper_state))
    assert cmd.message == ("rt-mpc: converged (no step length lowers J); 1 steps, 9 rollouts, "
                           "predicted error 0.01245")
    assert (cmd.cost, cmd.cost_at_zero, cmd.iterations, cmd.success) == (s.J, s.J_zero, 1, True)
    assert np.abs(cmd.delta).max() == pytest.approx(0.019239054116833326, rel=1e-6)
    assert np.array_equal(cmd.delta[:, [0, -1]], np.zeros((6, 2)))
    flown = setup.predict_boundary(paper_state, 0.0, cmd.delta)
    assert np.linalg.norm(W * tangent_error_here(setup, flown)) == pytest.approx(0.012447855308627945, rel=1e-6)


def test_the_difference_jacobian_solve_is_the_recorded_one(setup, paper_state):
    """jacobian='difference': 3 steps, 24 rollouts, 'converged (J lowered by 3.6e-03 < rtol 0.01)',
    J 0.00016156 (recorded at 1235c88, rel 1e-6)."""
    opt = rt.RealTimeOptions(jacobian="difference")
    pb = rt.boundary_problem(setup, opt)
    s = rt.solve(pb, opt, paper_state, 0.0)
    assert (s.steps, s.rollouts, s.why) == (3, 24, "converged (J lowered by 3.6e-03 < rtol 0.01)")
    assert s.J == pytest.approx(0.00016155537092168054, rel=1e-6)
    assert s.J_zero == pytest.approx(1.5524455236811112, rel=1e-6)


def test_no_iteration_flies_the_best_start_only(setup, paper_state):
    opt = rt.RealTimeOptions(iterations=0)
    s = rt.solve(rt.boundary_problem(setup, opt), opt, paper_state, 0.0)
    assert (s.steps, s.rollouts, s.why) == (0, 3, "iteration limit (0)")
    assert s.J_zero == pytest.approx(1.5524455236811112, rel=1e-6)
    assert s.J < s.J_zero


def test_a_state_every_start_flies_out_of_the_envelope_gets_delta_0(setup):
    ref = setup.orbit.state0
    far = type(ref)(ref.x, ref.R, ref.x_dot, ref.Omega + np.array([[0.0, 480.0, 0.0]]))
    opt = rt.RealTimeOptions()
    s = rt.solve(rt.boundary_problem(setup, opt), opt, far, 0.0)
    assert s.why == "every start leaves the envelope: Delta = 0"
    assert (s.steps, s.rollouts, s.J) == (0, 3, math.inf) and not np.any(s.c)
    cmd = rt.RealTimeMpc(setup).compute(setup.boundary(0, 0.0, far))
    assert cmd.success is False and not np.any(cmd.delta)


def test_the_closed_loop_from_the_papers_state_is_the_recorded_one(setup):
    """README: 0.1070 / 0.0124 / 0.0054 / 0.0050 at 0..3T (recorded at 1235c88 to rel 1e-6), each the
    weighted error ||W_x o (X - X_d(0))|| of the boundary reached, measured here."""
    from fwuav_mpc.control.loop import fly

    f = fly(rt.RealTimeMpc(setup), 3)
    assert np.allclose(f.errors, [0.10703734525794444, 0.012447855305612664, 0.005446132250154732,
                                  0.004950795949779644], rtol=1e-6, atol=0)
    assert [c.iterations for c in f.commands] == [1, 3, 1]
    assert f.commands[1].message.startswith("rt-mpc: iteration limit (3); 3 steps, 12 rollouts")
    X0 = setup.orbit.state0.to_vector()[0]
    assert f.errors[0] == pytest.approx(float(np.linalg.norm(W_X * (load_scenario("paper_initial").state0.to_vector()[0]
                                                                     - X0))), rel=1e-12)


def test_one_iteration_on_the_difference_jacobian_flies_its_directions(setup, paper_state):
    """jacobian='difference', iterations=1: 3 starts + 12 difference rollouts (one per direction) + 3
    step lengths = 18 rollouts, the budget max_rollouts counts (docs/mpc.md)."""
    opt = rt.RealTimeOptions(jacobian="difference", iterations=1)
    s = rt.solve(rt.boundary_problem(setup, opt), opt, paper_state, 0.0)
    assert s.rollouts == opt.max_rollouts == 3 + 12 + 3 and s.steps == 1
