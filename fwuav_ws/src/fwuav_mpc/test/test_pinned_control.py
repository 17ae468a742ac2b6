"""The controller package's settings, refusals, messages and solves pinned against independent
computations, hand counts and recorded values (issue #31, the mutation campaign's second pass).

Each test holds what a user of control/ sees: a setting accepted or refused with its message, a
status message of the MPC, the Jacobians a second setup gets, a recorded MPC solve, the work a
solve does counted by hand from docs/mpc.md. Recorded values: at commit 1e397d1, tolerance stated.
"""
from __future__ import annotations

import json
import math
import sys
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import SCENARIO_DIR, load_scenario
from fwuav_sim.session import SimSettings, check_command

from fwuav_mpc.control.controller import ControllerError, ControlSetup, MpcController, OpenLoop
from fwuav_mpc.control.learned import SHIPPED_POLICY, LearnedController, load_policy, mismatch
from fwuav_mpc.control.problem import first_period_knots, problem_from
from fwuav_mpc.control.solver import MpcSolver, SolverOptions

EXAMPLE = Path(__file__).resolve().parents[4] / "examples" / "poincare_feedback.py"


@pytest.fixture(scope="module")
def paper_state():
    return load_scenario("paper_initial").state0


@pytest.fixture(scope="module")
def orbit():
    return load_scenario("hover_abdomen")


# -- ControlSetup ------------------------------------------------------------------------------------------

def test_the_setup_takes_the_consistent_variant_and_refuses_substeps_not_a_multiple_of_n_s():
    assert ControlSetup(variant="consistent").orbit.model.aero.variant == "consistent"
    with pytest.raises(ParameterError) as err:
        ControlSetup(substeps_per_period=105)
    assert str(err.value) == "substeps_per_period: must be a positive multiple of n_s (10), got 105"


def test_the_knot_times_are_t_plus_k_T_over_n_s_and_the_simulator_takes_them():
    setup = ControlSetup()
    T = 1.0 / 11.757539032132236  # hover_abdomen.yaml: f [Hz]
    times = setup.knot_times_s(3)
    assert np.allclose(times, [(3 + k / 10) * T for k in range(11)], rtol=0, atol=1e-15)
    knots = check_command(3, 3 * T, times, np.zeros(66), 3, 3 * T, T, SimSettings())
    assert knots.shape == (6, 11) and not np.any(knots)


def test_a_prediction_leaves_the_envelope_of_the_reference_scenario(tmp_path):
    """A reference scenario of the user's with a tighter envelope (max_rate 5 rad/s; the orbit's |Omega|
    reaches 10.7 rad/s in a period): the prediction of the next boundary leaves it."""
    text = (Path(SCENARIO_DIR) / "hover_abdomen.yaml").read_text()
    tight = tmp_path / "tight.yaml"
    tight.write_text(text.replace("  substeps_per_period: 100\n",
                                  "  substeps_per_period: 100\n  envelope: {max_speed: 20.0, max_rate: 5.0}\n"))
    setup = ControlSetup(reference=str(tight))
    with pytest.raises(ParameterError, match=r"^prediction of the next boundary: .*exceeds max_rate 5 rad/s$"):
        setup.predict_boundary(setup.orbit.state0, 0.0, setup.zero_knots())
    plain = ControlSetup()
    assert np.isfinite(plain.predict_boundary(plain.orbit.state0, 0.0, plain.zero_knots()).Omega).all()


def test_the_loop_flies_the_plant_the_setup_describes():
    from fwuav_mpc.control.loop import sim_settings

    setup = ControlSetup(substeps_per_period=50, n_s=5, sixth_control="psi_m", delta_bound_rad=0.3,
                         delta_rates="without")
    assert sim_settings(setup) == SimSettings(substeps_per_period=50, n_s=5, sixth_control="psi_m",
                                              delta_bound_rad=0.3, delta_rates="without")


# -- the controllers' messages -------------------------------------------------------------------------------

def test_open_loop_says_so(paper_state):
    setup = ControlSetup()
    cmd = OpenLoop(setup).compute(setup.boundary(0, 0.0, paper_state))
    assert cmd.message == "open loop: Delta = 0" and not np.any(cmd.delta)


def test_the_mpc_reports_its_solve_and_starts_afresh_after_reset(orbit, paper_state):
    """One iteration, no extra start: 2 starts flown + 108 difference rollouts + 4 damping candidates
    = 114 rollouts (docs/mpc.md); the command carries the solver's cost and the horizon's max |Delta|."""
    setup = ControlSetup()
    opts = SolverOptions(max_iterations=1, extra_starts=0)
    ctrl = MpcController(setup, options=opts)
    b = setup.boundary(0, 0.0, paper_state)
    cmd = ctrl.compute(b)
    r = MpcSolver(problem_from(orbit), opts).solve(paper_state, 0.0)
    assert cmd.message == "iteration limit (1); 1 Jacobians, 114 rollouts"
    assert cmd.horizon == f"horizon of 2 periods: {np.abs(r.z).max():.3f} rad"
    assert (cmd.cost, cmd.cost_at_zero, cmd.iterations, cmd.success) == (r.cost, r.cost_at_zero, 1, True)
    assert np.array_equal(cmd.delta, first_period_knots(ctrl.problem, r.z))
    ctrl.compute(b)  # warm-started from the shifted solution
    ctrl.reset()
    assert np.array_equal(ctrl.compute(b).delta, cmd.delta)  # a fresh solve again: the same answer
    assert MpcController(ControlSetup(delta_rates="without"), options=opts).problem.delta_rates == "without"


# -- the registry ------------------------------------------------------------------------------------------

def test_a_controller_file_relative_to_the_working_folder_loads(monkeypatch):
    from fwuav_mpc.control.registry import load_controller

    monkeypatch.chdir(EXAMPLE.parent)
    cls = load_controller("poincare_feedback.py:PoincareFeedback")
    assert cls.__name__ == "PoincareFeedback" and Path(sys.modules[cls.__module__].__file__).resolve() == EXAMPLE


@pytest.mark.parametrize("spec", [":PoincareFeedback", "fwuav_mpc.control.controller:", "nocolon"])
def test_a_spec_without_a_module_or_a_class_is_refused_with_the_forms(spec):
    from fwuav_mpc.control.registry import load_controller

    with pytest.raises(ControllerError) as err:
        load_controller(spec)
    assert str(err.value) == f"{spec!r}: expected one of mpc, open-loop, rt-mpc, learned, MODULE:CLASS or path/to/file.py:CLASS"


def test_make_controller_passes_the_options_on():
    from fwuav_mpc.control.realtime import RealTimeOptions
    from fwuav_mpc.control.registry import make_controller

    assert make_controller("rt-mpc", ControlSetup(), options=RealTimeOptions(lam=0.1)).options.lam == 0.1


# -- the learned controller's refusals ---------------------------------------------------------------------------

def test_a_policy_is_refused_with_the_message_of_what_is_wrong(tmp_path):
    shipped = load_policy(SHIPPED_POLICY)
    with pytest.raises(ParameterError) as err:
        replace(shipped, bound_rad=0.0)
    assert str(err.value) == "bound_rad: must be in (0, 1.5] rad, got 0.0"
    assert replace(shipped, bound_rad=1.5).bound_rad == 1.5
    with pytest.raises(ParameterError) as err:
        replace(shipped, x_mean=np.r_[math.nan, shipped.x_mean[1:]])
    assert str(err.value) == "weights: a policy's arrays must be finite"
    other = tmp_path / "other.npz"
    np.savez(other, meta=np.array(json.dumps({"format": "other/1"})))
    with pytest.raises(ControllerError) as err:
        load_policy(other)
    assert str(err.value) == (f"learned: --policy {other}: not a policy file "
                              "(ValueError: format 'other/1', expected 'fwuav-policy/1')")


def test_a_policy_for_another_period_or_orbit_says_what_differs():
    setup, shipped = ControlSetup(), load_policy(SHIPPED_POLICY)
    narrow = replace(shipped, weights=shipped.weights[:-1] + (shipped.weights[-1][:, :48],),
                     biases=shipped.biases[:-1] + (shipped.biases[-1][:48],), y_mean=shipped.y_mean[:48],
                     y_scale=shipped.y_scale[:48])
    assert mismatch(narrow, setup) == "made with 48 outputs; the plant's period has 54 interior knots"
    moved = replace(shipped, X_d0=shipped.X_d0 + np.r_[1e-6, np.zeros(17)])
    why = "trained on the orbit 'hover_abdomen'; its X_d(0) differs from the plant's reference 'hover_abdomen' by 1e-06"
    assert mismatch(moved, setup) == why
    with pytest.raises(ControllerError) as err:
        LearnedController(setup, moved)
    assert str(err.value) == f"learned: the given policy was {why}"


# -- the MPC problem ---------------------------------------------------------------------------------------------

def test_the_problem_takes_its_knots_from_n_s_and_its_edges(orbit):
    p = problem_from(orbit, n_s=5)
    tr = simulate(orbit.model, orbit.kinematics, orbit.state0, 1, 100)
    assert np.array_equal(p.X_ref, tr.states_at(np.arange(6) * 20).to_vector())  # every 20th of 100 substeps
    two = problem_from(orbit, n_s=2)
    assert (two.n_z, two.X_ref.shape) == (2 * 6 * 1, (3, 18))
    assert problem_from(orbit, delta_bound_rad=1.5).delta_bound_rad == 1.5
    with pytest.raises(ParameterError, match=r"^delta_bound_rad: must be in \(0, 1.5\] rad, got 1.5000001$"):
        problem_from(orbit, delta_bound_rad=1.5000001)


def test_each_setup_gets_its_own_orbit_jacobians():
    from fwuav_mpc.control.poincare import cached_jacobians, jacobians

    for setup in (ControlSetup(), ControlSetup(n_s=5), ControlSetup(variant="consistent")):
        A, B = cached_jacobians(setup)
        A2, B2 = jacobians(setup)
        assert B.shape == (12, 6 * (setup.n_s - 1)) and np.array_equal(A, A2) and np.array_equal(B, B2)


# -- the MPC solver ------------------------------------------------------------------------------------------------

def test_the_solver_refuses_a_start_spread_beyond_0_1_rad():
    assert SolverOptions(start_spread_rad=0.1).start_spread_rad == 0.1
    with pytest.raises(ParameterError) as err:
        SolverOptions(start_spread_rad=0.11)
    assert str(err.value) == "start_spread_rad: must be in [0, 0.1] rad, got 0.11"


def test_the_default_solve_from_the_papers_state_is_the_recorded_one(orbit, paper_state):
    """One descent (extra_starts 0), the defaults otherwise: J 0.0645835 after 8 iterations on 2
    Jacobians, 250 rollouts (recorded at 1e397d1, rel 1e-6), and no RuntimeWarning on the way (the box
    step's 0/0 ratios of components that do not move are never used, and not reported); with no
    iteration the start alone."""
    pb = problem_from(orbit)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        r = MpcSolver(pb, SolverOptions(extra_starts=0)).solve(paper_state, 0.0)
    assert (r.iterations, r.jacobians, r.rollouts, r.message, r.success) == (8, 2, 250, "Jacobian limit (2)", True)
    assert r.cost == pytest.approx(0.06458345963511584, rel=1e-6)
    assert r.cost_at_zero == pytest.approx(10.960570850503451, rel=1e-6)
    r0 = MpcSolver(pb, SolverOptions(max_iterations=0)).solve(paper_state, 0.0)
    assert (r0.message, r0.iterations, r0.rollouts, r0.cost) == ("iteration limit (0)", 0, 2, r0.cost_at_zero)


def test_a_descent_no_step_lowers_ends_after_three_dampings(orbit, paper_state, monkeypatch):
    """Every step subproblem answered with the box corner (J higher): the damping grows 1e-4 -> 0.1 ->
    100 -> 1e5 > 1e4 on one fresh Jacobian, so 3 iterations, 2 + 108 + 3 x 4 = 122 rollouts, Delta = 0."""
    monkeypatch.setattr(MpcSolver, "_steps", lambda self, z, X, A, lams: np.ones((len(lams), self.problem.n_z)))
    r = MpcSolver(problem_from(orbit), SolverOptions(extra_starts=0)).solve(paper_state, 0.0)
    assert (r.message, r.success) == ("converged (no descent step from a fresh Jacobian)", True)
    assert (r.iterations, r.jacobians, r.rollouts) == (3, 1, 122)
    assert not np.any(r.z) and r.cost == r.cost_at_zero


def test_the_knot_by_knot_jacobian_gives_the_same_step(orbit, paper_state):
    """jacobian_starts 'knots' (./fwuav bench's legacy settings) and 'periods' difference the same
    trajectories from other start points: the same step to 1e-7 rad (measured 1.5e-9)."""
    pb = problem_from(orbit)
    knots = MpcSolver(pb, SolverOptions(max_iterations=1, extra_starts=0, jacobian_starts="knots")).solve(paper_state, 0.0)
    periods = MpcSolver(pb, SolverOptions(max_iterations=1, extra_starts=0)).solve(paper_state, 0.0)
    assert np.abs(knots.z - periods.z).max() <= 1e-7 and knots.cost == pytest.approx(periods.cost, rel=1e-6)
    assert (knots.rollouts, knots.jacobians, knots.message) == (114, 1, "iteration limit (1)")


def test_the_authors_formulation_keeps_a_box_tighter_than_its_step_limit(orbit, paper_state):
    """|Delta| <= 0.095 rad with the 0.05 rad per-interval limit (which alone allows 0.25): the box
    binds after two iterations (without it |Delta| reaches 0.102) and the step limit holds."""
    pb = problem_from(orbit, formulation="authors", delta_bound_rad=0.095)
    r = MpcSolver(pb, SolverOptions(max_iterations=2, extra_starts=0)).solve(paper_state, 0.0)
    assert pb.feasible(r.z) and np.abs(r.z).max() == pytest.approx(0.095, abs=1e-12)
    knots = np.concatenate([np.zeros((2, 6, 1)), r.z.reshape(2, 6, 9), np.zeros((2, 6, 1))], axis=2)
    assert np.abs(np.diff(knots, axis=2)).max() <= 0.05 + 1e-12
    assert r.cost < r.cost_at_zero
