"""The real-time MPC (control/realtime.py) without ROS: its settings refused in one line, its input
directions against the map they reduce, its prediction against the plant's flight, its work bound
counted independently, its determinism, and its closed loop against the linear Poincaré feedback
flown in the same test (the baseline a real-time MPC must beat, docs/mpc.md)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from fwuav_sim.model.params import ParameterError
from fwuav_sim.session import Session

from fwuav_mpc.control import poincare, realtime
from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.loop import fly, sim_settings
from fwuav_mpc.control.realtime import RealTimeMpc, RealTimeOptions, boundary_problem, solve
from fwuav_mpc.control.registry import make_controller

EXAMPLE = f"{Path(__file__).resolve().parents[4] / 'examples' / 'poincare_feedback.py'}:PoincareFeedback"


@pytest.fixture(scope="module")
def setup() -> ControlSetup:
    return ControlSetup()


@pytest.mark.parametrize("field, value, message", [
    ("lam", 0.0, r"lam: must be in \(0, 100\]"),
    ("directions", 0, r"directions: must be an integer >= 1"),
    ("iterations", -1, r"iterations: must be an integer in \[0, 100\]"),
    ("jacobian", "exact", r"jacobian: must be one of orbit, difference"),
    ("fd_step_rad", 0.1, r"fd_step_rad: must be in \(0, 0.01\] rad"),
    ("bound_rad", 2.0, r"bound_rad: must be in \(0, 1.5\] rad"),
])
def test_a_bad_setting_is_refused_naming_the_field(field, value, message):
    with pytest.raises(ParameterError, match=message):
        RealTimeOptions(**{field: value})


def test_more_directions_than_inputs_are_refused(setup):
    with pytest.raises(ParameterError, match=r"directions: must be in \[1, 54\]"):
        boundary_problem(setup, RealTimeOptions(directions=55))


def test_the_directions_span_every_input_the_next_boundary_sees(setup):
    """V is orthonormal and W B V V^T = W B: the 12 directions lose nothing of the map's first order
    (W B has rank 12), so the other 42 inputs move the next boundary only at second order."""
    pb = boundary_problem(setup, RealTimeOptions())
    _, B = poincare.cached_jacobians(setup)
    WB = poincare.TANGENT_WEIGHTS[:, None] * B
    np.testing.assert_allclose(pb.V.T @ pb.V, np.eye(12), rtol=0, atol=1e-12)
    assert np.linalg.norm(WB - WB @ pb.V @ pb.V.T) <= 1e-10 * np.linalg.norm(WB)
    np.testing.assert_allclose(pb.M_orbit, B @ pb.V, rtol=0, atol=0)


def _paper_boundary(setup: ControlSetup):
    from fwuav_sim.scenario import load_scenario

    start = load_scenario("paper_initial")
    return setup.boundary(0, 0.0, start.state0), start


@pytest.mark.parametrize("jacobian", realtime.JACOBIANS)
def test_the_predicted_boundary_is_where_the_plant_flies(setup, jacobian):
    """The solve's e_1 is the tangent error the simulator's Session reaches flying the command from the
    same state: prediction and plant are one model (same variant, substeps, sixth control)."""
    options = RealTimeOptions(jacobian=jacobian)
    controller = RealTimeMpc(setup, options)
    boundary, start = _paper_boundary(setup)
    s = solve(controller.problem, options, boundary.state, boundary.t_s)
    command = controller.compute(boundary)
    session = Session(start, sim_settings(setup))
    session.fly_period(command.delta)
    e_plant = poincare.tangent_error(setup, session.state)[0]
    np.testing.assert_allclose(s.e, e_plant, rtol=0, atol=1e-12)
    assert s.J <= s.J_zero and s.steps >= 1  # it descended from the paper's state


def test_the_work_is_bounded_and_counted(setup, monkeypatch):
    """Every one-period rollout the solve flies, counted at the model's simulate: at most
    max_rollouts (3 + 3 x iterations with the orbit Jacobian, + k with differences), and what the
    solve reports."""
    flown = []
    real = poincare.simulate

    def counting(model, kin, state0, n_periods, *args, **kw):
        flown.append(state0.batch * n_periods)
        return real(model, kin, state0, n_periods, *args, **kw)

    monkeypatch.setattr(poincare, "simulate", counting)
    boundary, _ = _paper_boundary(setup)
    for options in (RealTimeOptions(), RealTimeOptions(jacobian="difference"), RealTimeOptions(iterations=0)):
        pb = boundary_problem(setup, options)
        flown.clear()
        s = solve(pb, options, boundary.state, boundary.t_s)
        assert sum(flown) == s.rollouts <= options.max_rollouts, (options, flown, s)
    assert RealTimeOptions().max_rollouts == 12 and RealTimeOptions(jacobian="difference").max_rollouts == 24


def test_an_answer_depends_on_the_boundary_only(setup):
    """Nothing is kept between periods: the same boundary gets the same knots, bit for bit, from a fresh
    controller and from one that answered other boundaries before."""
    boundary, _ = _paper_boundary(setup)
    used = RealTimeMpc(setup)
    used.compute(setup.boundary(0, 0.0, setup.orbit.state0))
    a, b = RealTimeMpc(setup).compute(boundary).delta, used.compute(boundary).delta
    assert a.tobytes() == b.tobytes()


@pytest.mark.parametrize("substeps", [100, 200])
def test_it_beats_the_linear_poincare_feedback_from_the_paper_state(substeps):
    """The closed loop from the paper's initial state, 6 periods: below the linear feedback on the same
    map (examples/poincare_feedback.py, flown here) at 3T and 6T, and below the initial error at every
    boundary after the first."""
    setup = ControlSetup(substeps_per_period=substeps)
    ours = fly(make_controller("rt-mpc", setup), 6)
    linear = fly(make_controller(EXAMPLE, setup), 6)
    assert ours.status is None and ours.periods_flown == 6
    assert ours.errors[3] < linear.errors[3] and ours.errors[6] < linear.errors[6], (ours.errors, linear.errors)
    assert max(ours.errors[1:]) < ours.errors[0]
