"""The tracking error of a flight against a reference orbit X_d(t) and the weights of the
weighted error ||W_x o (X - X_d)|| (docs/model.md §8), no ROS.

The reference repeats every period: row k of ``reference_rows`` is X_d at substep k of any period, up to
the orbit's origin: an orbit of mean velocity v (docs/maneuvers.md) is displaced by v T every period, so
X_d at substep k of period p is row k with its position moved by p v T (``origin_m``; 0 for hover).
Used by the simulator node (one TrackingError message per body state, against the reference it names
on /fwuav/simulator_info), the controllers (their figure of merit), the demo's summary and Fig. 4.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import Scenario

#: Published state weights (docs/model.md §8): x, R (column-major), x_dot, Omega.
W_X = np.r_[np.full(3, 15.0), np.full(9, 1.5), np.full(3, 5.0), np.ones(3)]


def reference_rows(orbit: Scenario, substeps_per_period: int) -> np.ndarray:
    """The hover orbit as 18-vectors at every substep of one period, (S, 18); row k = t mod T (in the
    orbit's wind, if it has one: scenario.orbit_in_wind)."""
    tr = simulate(orbit.model, orbit.kinematics, orbit.state0, 1, substeps_per_period, wind=orbit.wind)
    return tr.rows_of(0).to_vector()[:substeps_per_period]


def rotation_vector(R: np.ndarray, R_d: np.ndarray) -> np.ndarray:
    """log(R_d^T R) as a rotation vector [rad] in the desired body frame, (N, 3) (SO(3) log map)."""
    E = np.einsum("nji,njk->nik", R_d, R)
    c = np.clip((np.einsum("nii->n", E) - 1.0) / 2.0, -1.0, 1.0)
    th = np.arccos(c)
    v = 0.5 * np.stack([E[:, 2, 1] - E[:, 1, 2], E[:, 0, 2] - E[:, 2, 0], E[:, 1, 0] - E[:, 0, 1]], axis=1)
    s = np.sin(th)
    k = np.where(s > 1e-12, th / np.where(s > 1e-12, s, 1.0), 1.0)
    return v * k[:, None]


class TrackingError(NamedTuple):
    """Errors of N samples: position [m], attitude log(R_d^T R) [rad], velocity [m/s] and angular
    velocity [rad/s], each (N, 3), and the weighted error ||W_x o (X - X_d)|| (N,)."""

    position_m: np.ndarray
    attitude_rad: np.ndarray
    velocity_mps: np.ndarray
    angular_velocity_radps: np.ndarray
    weighted: np.ndarray


def tracking_error(X: np.ndarray, substep: np.ndarray, X_ref: np.ndarray,
                   origin_m: np.ndarray | None = None) -> TrackingError:
    """Errors of the 18-vectors X (N, 18) at substeps ``substep`` (N,) of their periods against
    the reference rows X_ref (S, 18) moved to ``origin_m`` ((N, 3) or (3,) [m]: where the orbit's period
    started, p v T for a moving orbit; None: 0) (docs/model.md §8)."""
    Xd = X_ref[np.asarray(substep) % len(X_ref)]
    if origin_m is not None:
        Xd = Xd.copy()
        Xd[:, 0:3] += origin_m
    R = np.swapaxes(X[:, 3:12].reshape(-1, 3, 3), 1, 2)
    R_d = np.swapaxes(Xd[:, 3:12].reshape(-1, 3, 3), 1, 2)
    return TrackingError(X[:, 0:3] - Xd[:, 0:3], rotation_vector(R, R_d), X[:, 12:15] - Xd[:, 12:15],
                         X[:, 15:18] - Xd[:, 15:18], np.linalg.norm(W_X * (X - Xd), axis=1))
