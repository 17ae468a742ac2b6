"""The one-period (Poincaré) map of the hover orbit, linearized: the boundary-to-boundary map
delta_x1 = A delta_x0 + B u in tangent coordinates, from central differences flown as one batch of
the compiled model. No ROS. What a linear feedback on the orbit (examples/poincare_feedback.py,
docs/controllers.md) is built from.

Tangent coordinates of a boundary state against the reference X_d(0) (12,): x - x_d [m],
log(R_d^T R) [rad], x_dot - x_dot_d [m/s], Omega - Omega_d [rad/s]. The input u is the 6 (n_s - 1)
interior knot values of one period's Delta [rad], in the order of ControlSetup.knots_from_interior.
"""
from __future__ import annotations

import numpy as np

from fwuav_sim.model.kinematics import N_DELTA, FlappingKinematics
from fwuav_sim.model.lie import expm_so3
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState

from fwuav_mpc.control.controller import ControlSetup
from fwuav_sim.tracking import rotation_vector

#: The weights of the tangent coordinates that match the weighted error ||W_x o (X - X_d)|| to first
#: order: 15 on x, 1.5 sqrt(2) on log R (||R - R_d||_F = sqrt(2) |log(R_d^T R)| for small errors),
#: 5 on x_dot, 1 on Omega (docs/model.md §8).
TANGENT_WEIGHTS = np.r_[np.full(3, 15.0), np.full(3, 1.5 * np.sqrt(2.0)), np.full(3, 5.0), np.ones(3)]
#: Central-difference steps of the Jacobians: state coordinates, inputs [rad].
STATE_STEP, INPUT_STEP = 1e-6, 1e-4


def tangent_error(setup: ControlSetup, state: BodyState, periods_ahead: int = 0) -> np.ndarray:
    """(B, 12) tangent coordinates of boundary states (batch B, relative to this period's reference:
    ControlSetup.relative) against the reference X_d(0), or ``periods_ahead`` periods on (moved by that
    many v T: the target of a prediction)."""
    ref = setup.orbit.state0
    if periods_ahead:
        ref = ref._replace(x=ref.x + periods_ahead * setup.displacement_m)
    R_d = np.broadcast_to(ref.R[0], state.R.shape)
    return np.concatenate([state.x - ref.x, rotation_vector(state.R, R_d), state.x_dot - ref.x_dot,
                           state.Omega - ref.Omega], axis=1)


def perturbed(setup: ControlSetup, dx: np.ndarray) -> BodyState:
    """Boundary states (B) at tangent coordinates dx (B, 12) from the reference X_d(0)."""
    ref = setup.orbit.state0
    return BodyState(ref.x + dx[:, 0:3], ref.R @ expm_so3(dx[:, 3:6]), ref.x_dot + dx[:, 6:9], ref.Omega + dx[:, 9:12])


def next_boundary(setup: ControlSetup, state: BodyState, t0_s: float, u: np.ndarray) -> np.ndarray:
    """Tangent coordinates (B, 12) of the boundary after one period flown by the full model from
    ``state`` (batch 1 or B) at t0_s [s] with the interior knots u (B, 6 (n_s - 1)) [rad]; NaN rows
    where a flight left the envelope."""
    u = np.atleast_2d(u)
    B = u.shape[0]
    orbit = setup.orbit
    if state.batch != B:
        state = BodyState(*(np.repeat(a, B, axis=0) for a in state))
    knots = np.stack([setup.knots_from_interior(ui) for ui in u])
    kin = FlappingKinematics.stack([orbit.kinematics] * B) if B > 1 else orbit.kinematics
    traj = simulate(orbit.model, kin, state, 1, setup.substeps_per_period, delta=setup.schedule(knots, t0_s),
                    t0_s=t0_s, envelope=orbit.envelope, wind=orbit.wind)
    return tangent_error(setup, traj.state_at(setup.substeps_per_period), periods_ahead=1)


def one_period(setup: ControlSetup, dx: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The map itself for a batch: dx (B, 12), u (B, 6 (n_s - 1)) -> tangent coordinates (B, 12) of
    the next boundary (NaN where a flight left the envelope)."""
    return next_boundary(setup, perturbed(setup, dx), 0.0, u)


def jacobians(setup: ControlSetup) -> tuple[np.ndarray, np.ndarray]:
    """(A (12, 12), B (12, 6 (n_s - 1))): central differences of ``one_period`` at the orbit, all
    2 (12 + 6 (n_s - 1)) flights in one batch."""
    n_u = N_DELTA * (setup.n_s - 1)
    steps = np.r_[np.full(12, STATE_STEP), np.full(n_u, INPUT_STEP)]
    E = np.diag(steps)
    P = np.concatenate([E, -E])  # (2 n, 12 + n_u)
    Y = one_period(setup, P[:, :12], P[:, 12:])
    n = 12 + n_u
    J = (Y[:n] - Y[n:]).T / (2.0 * steps)  # (12, 12 + n_u)
    return J[:, :12], J[:, 12:]


_JACOBIANS: dict = {}


def cached_jacobians(setup: ControlSetup) -> tuple[np.ndarray, np.ndarray]:
    """``jacobians(setup)``, computed once per setup and process (one batch, ~0.2 s) and kept in
    memory: every controller of the process built on the same setup shares them. Not kept on disk, so
    they always come from the kernel this process runs (docs/flight-model.md, bit for bit)."""
    key = (setup.reference, setup.orbit.model.aero.variant, setup.substeps_per_period, setup.n_s,
           setup.sixth_control, setup.rates, STATE_STEP, INPUT_STEP)
    if key not in _JACOBIANS:
        _JACOBIANS[key] = jacobians(setup)
    return _JACOBIANS[key]


def least_squares_gain(A: np.ndarray, B: np.ndarray, lam: float = 1.0,
                       W: np.ndarray = TANGENT_WEIGHTS) -> np.ndarray:
    """K = (B^T W^2 B + lam I)^-1 B^T W^2 A: u = -K dx minimizes ||W (A dx + B u)||^2 + lam ||u||^2,
    the weighted error at the next boundary (one period of least squares)."""
    W2 = W**2
    return np.linalg.solve(B.T @ (W2[:, None] * B) + lam * np.eye(B.shape[1]), B.T @ (W2[:, None] * A))
