"""What the controller node solves, from which state (schedule.AnswerSchedule, docs/model.md §8.3), without
ROS: lock-step answers every boundary from its measured state; one period ahead answers the first
boundary from its state and then period p + 1 from the boundary predicted by flying the command
sent for p (Delta = 0 if none was sent), dropping boundaries whose periods have begun."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_mpc.control.schedule import PREDICTION_TOL, AnswerSchedule
from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState


def knots_for(setup, period: int) -> np.ndarray:
    k = np.zeros((6, setup.n_s + 1))
    k[:, 1:-1] = 1e-3 * (period + 1) * np.sin(np.arange(setup.n_s - 1) + np.arange(6)[:, None])
    return k


def flown(orbit, setup, state: BodyState, t0: float, knots: np.ndarray) -> np.ndarray:
    """The state one period later, flown here independently of the schedule."""
    d = DeltaSchedule(knots[None], t0_s=t0, dt_s=setup.T_s / setup.n_s, sixth=setup.sixth_control)
    tr = simulate(orbit.model, orbit.kinematics, state, 1, setup.substeps_per_period, delta=d, t0_s=t0)
    return tr.state_at(setup.substeps_per_period).to_vector()


def answer_all(schedule, setup):
    out = []
    for job in schedule.jobs():
        out.append(job)
        schedule.sent(job.period, knots_for(setup, job.period))
    return out


def test_lockstep_answers_every_boundary_from_its_measured_state(orbit, setup):
    s = AnswerSchedule(setup, periods=2)
    T = setup.T_s
    for p in range(3):  # boundary 2 is past the last period asked for
        s.on_boundary(p, p * T, orbit.state0)
        jobs = answer_all(s, setup)
        assert [(j.period, j.t0_s) for j in jobs] == ([(p, p * T)] if p < 2 else [])
        assert all(j.state is orbit.state0 for j in jobs)
    s.on_boundary(1, T, orbit.state0)  # a repeated boundary is not answered twice
    assert answer_all(s, setup) == []


def test_ahead_answers_the_first_boundary_then_the_next_period_from_its_prediction(orbit, setup):
    s = AnswerSchedule(setup, periods=3, ahead=True)
    T, x0 = setup.T_s, orbit.state0
    s.on_boundary(0, 0.0, x0)
    first, second = answer_all(s, setup)
    assert (first.period, first.state) == (0, x0)
    assert (second.period, second.t0_s) == (1, pytest.approx(T))
    np.testing.assert_allclose(second.state.to_vector(), flown(orbit, setup, x0, 0.0, knots_for(setup, 0)),
                               rtol=0, atol=1e-12)
    measured = second.state  # the simulator flew period 0 with its command
    s.on_boundary(1, T, measured)
    (third,) = answer_all(s, setup)
    assert third.period == 2
    np.testing.assert_allclose(third.state.to_vector(), flown(orbit, setup, measured, T, knots_for(setup, 1)),
                               rtol=0, atol=1e-12)
    s.on_boundary(2, 2 * T, third.state)  # period 3 is past periods = 3
    assert answer_all(s, setup) == []


def test_two_ahead_answers_periods_0_to_2_first_then_p_plus_2_through_two_predicted_periods(orbit, setup):
    """ahead = 2: boundary 0 is answered for periods 0, 1, 2 (each from the prediction through the
    commands just sent), then boundary p for period p + 2, predicted through the commands of p and
    p + 1, flown here period by period independently."""
    s = AnswerSchedule(setup, periods=5, ahead=2)
    T, x0 = setup.T_s, orbit.state0
    s.on_boundary(0, 0.0, x0)
    jobs = answer_all(s, setup)
    assert [(j.period, j.t0_s) for j in jobs] == [(0, 0.0), (1, pytest.approx(T)), (2, pytest.approx(2 * T))]
    x1 = flown(orbit, setup, x0, 0.0, knots_for(setup, 0))
    x2 = flown(orbit, setup, BodyState.from_vector(x1), T, knots_for(setup, 1))
    np.testing.assert_allclose(jobs[2].state.to_vector(), x2, rtol=0, atol=1e-12)
    s.on_boundary(1, T, jobs[1].state)
    (job,) = answer_all(s, setup)
    x3 = flown(orbit, setup, BodyState.from_vector(x2), 2 * T, knots_for(setup, 2))
    assert job.period == 3
    np.testing.assert_allclose(job.state.to_vector(), x3, rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match=r"ahead: must be an integer in \[0, 4\], got 5"):
        AnswerSchedule(setup, ahead=5)


def test_ahead_drops_boundaries_whose_periods_have_begun_and_predicts_delta_zero_without_a_command(orbit, setup):
    """A solver that fell behind: boundaries 0..2 arrive before it looks. Only the newest counts; no
    command was sent for period 2, so the simulator flies Delta = 0 there, and so does the prediction."""
    s = AnswerSchedule(setup, ahead=True)
    T, x0 = setup.T_s, orbit.state0
    s.sent(0, knots_for(setup, 0))
    s.sent(1, knots_for(setup, 1))
    for p in range(3):
        s.on_boundary(p, p * T, x0)
    (job,) = answer_all(s, setup)
    assert job.period == 3 and job.t0_s == pytest.approx(3 * T)
    np.testing.assert_allclose(job.state.to_vector(), flown(orbit, setup, x0, 2 * T, np.zeros((6, setup.n_s + 1))),
                               rtol=0, atol=1e-12)


def test_a_prediction_that_leaves_the_envelope_is_not_answered_and_says_why(orbit, setup):
    s = AnswerSchedule(setup, ahead=True)
    s0 = orbit.state0
    wild = BodyState(s0.x, s0.R, s0.x_dot, s0.Omega + 400.0)
    s.sent(0, knots_for(setup, 0))
    s.on_boundary(0, 0.0, wild)
    (job,) = list(s.jobs())
    assert job.period == 1 and job.state is None and "prediction of the next boundary" in job.why


def _ahead_through_period_0(orbit, setup) -> AnswerSchedule:
    s = AnswerSchedule(setup, ahead=True)
    assert s.on_boundary(0, 0.0, orbit.state0) is None  # nothing was predicted for the first boundary
    answer_all(s, setup)  # period 0 from x0, period 1 from its predicted boundary
    return s


def test_ahead_a_boundary_flown_with_its_command_is_its_prediction(orbit, setup):
    s = _ahead_through_period_0(orbit, setup)
    x1 = flown(orbit, setup, orbit.state0, 0.0, knots_for(setup, 0))  # flown here, independently
    assert s.on_boundary(1, setup.T_s, BodyState.from_vector(x1)) < 1e-12


def test_ahead_a_boundary_flown_without_its_command_is_off_by_the_flights_distance(orbit, setup):
    """The command came late: the simulator flew Delta = 0."""
    s = _ahead_through_period_0(orbit, setup)
    with_command = flown(orbit, setup, orbit.state0, 0.0, knots_for(setup, 0))
    x1 = flown(orbit, setup, orbit.state0, 0.0, np.zeros((6, setup.n_s + 1)))
    gap = s.on_boundary(1, setup.T_s, BodyState.from_vector(x1))
    assert gap == pytest.approx(np.linalg.norm(setup.W_x * (x1 - with_command)), rel=1e-9)
    assert gap > PREDICTION_TOL


def test_lockstep_checks_every_boundary_against_its_prediction(orbit, setup):
    """Lock-step too: a boundary flown with the command sent is its prediction (round-off), one flown
    with Delta = 0 instead (the command was refused) is off by the two flights' distance."""
    s = AnswerSchedule(setup)
    assert s.on_boundary(0, 0.0, orbit.state0) is None
    answer_all(s, setup)
    x1 = flown(orbit, setup, orbit.state0, 0.0, knots_for(setup, 0))
    assert s.on_boundary(1, setup.T_s, BodyState.from_vector(x1)) < 1e-12
    answer_all(s, setup)
    x2 = flown(orbit, setup, BodyState.from_vector(x1), setup.T_s, knots_for(setup, 1))
    x2_zero = flown(orbit, setup, BodyState.from_vector(x1), setup.T_s, np.zeros((6, setup.n_s + 1)))
    gap = s.on_boundary(2, 2 * setup.T_s, BodyState.from_vector(x2_zero))
    assert gap == pytest.approx(np.linalg.norm(setup.W_x * (x2_zero - x2)), rel=1e-9) and gap > PREDICTION_TOL


@pytest.mark.parametrize("ahead", [0, 2])
def test_done_once_every_period_is_answered_and_the_boundary_after_the_last_arrived(orbit, setup, ahead):
    """periods = 2: the node may exit once periods 0 and 1 are answered and boundary 2 has arrived (the
    simulator flew the last command), not before; without a number of periods, never."""
    s = AnswerSchedule(setup, periods=2, ahead=ahead)
    T = setup.T_s
    for p in range(2):
        s.on_boundary(p, p * T, orbit.state0)
        answer_all(s, setup)
        assert not s.done()  # boundary p + 1 has not arrived yet
    s.on_boundary(2, 2 * T, orbit.state0)
    assert answer_all(s, setup) == [] and s.done()
    forever = AnswerSchedule(setup, periods=0, ahead=ahead)
    for p in range(4):
        forever.on_boundary(p, p * T, orbit.state0)
        answer_all(forever, setup)
    assert not forever.done()
