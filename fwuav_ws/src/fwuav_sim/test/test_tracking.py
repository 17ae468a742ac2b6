"""The tracking error (fwuav_sim/tracking.py, docs/model.md §8) against independent formulas: the
attitude error against scipy's rotation vector, the weighted error against the weights written
out per quantity (15 on x, 1.5 on each entry of R, 5 on x_dot, 1 on Omega)."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from fwuav_sim.tracking import rotation_vector, tracking_error
from fwuav_sim.model.state import BodyState

#: rotation angles of the attitude errors checked [rad]: zero, tiny, small, large, up to pi - 1e-3
ANGLES = np.r_[0.0, 1e-12, 1e-8, 1e-4, 0.01, 0.1, 0.5, 1.0, 2.0, 2.5, 3.0, 3.1, np.pi - 1e-2, np.pi - 1e-3]


def log_map_tolerance(theta: np.ndarray) -> np.ndarray:
    """The error bound of log(R_d^T R) [rad] at angle theta: a few ulp, growing as 1 / (pi - theta)^2
    near pi (arccos of a trace near -1, then theta / sin(theta)): measured 4e-16 at 1 rad, 8e-14 at
    3 rad, 1.4e-9 at pi - 1e-3 and 1.9e-5 at pi - 1e-5 (against scipy, seed below)."""
    return 3e-15 + 2e-15 / (np.pi - theta) ** 2


def _errors(rng, n_per_angle: int = 20):
    """(R, R_d, rotation vector v of R_d^T R, tolerance per row): random desired attitudes, random
    error axes, ANGLES."""
    angles = np.repeat(ANGLES, n_per_angle)
    axes = rng.standard_normal((angles.size, 3))
    axes /= np.linalg.norm(axes, axis=1, keepdims=True)
    R_d = Rotation.random(angles.size, random_state=rng).as_matrix()
    E = Rotation.from_rotvec(axes * angles[:, None]).as_matrix()
    return R_d @ E, R_d, axes * angles[:, None], log_map_tolerance(angles)[:, None]


def test_rotation_vector_is_scipys_log_of_the_relative_rotation(rng):
    """log(R_d^T R) equals scipy's Rotation.as_rotvec of R_d^T R, from 0 to pi - 1e-3 rad
    (log_map_tolerance: a few ulp up to 2.5 rad, fewer digits as theta nears pi)."""
    R, R_d, _, tol = _errors(rng)
    want = Rotation.from_matrix(np.swapaxes(R_d, 1, 2) @ R).as_rotvec()
    assert np.all(np.abs(rotation_vector(R, R_d) - want) <= tol)


def test_rotation_vector_recovers_the_applied_error(rng):
    """R = R_d exp(hat(v)): the error is v itself, in the desired body frame (not R_d v)."""
    R, R_d, v, tol = _errors(rng)
    assert np.all(np.abs(rotation_vector(R, R_d) - v) <= tol)
    assert np.all(np.abs(rotation_vector(R_d, R) + v) <= tol)  # the other way round: -v


def test_tracking_error_is_the_weighted_norm_of_each_quantity(rng):
    """Each component of TrackingError, and the weighted error
    sqrt(15^2 |x - x_d|^2 + 1.5^2 ||R - R_d||_F^2 + 5^2 |x_dot - x_dot_d|^2 + |Omega - Omega_d|^2),
    computed here from the states' parts (the 18-vector's layout plays no part)."""
    R, R_d, _, tol = _errors(rng, 2)
    n = len(R)
    now = BodyState(rng.standard_normal((n, 3)), R, rng.standard_normal((n, 3)), rng.standard_normal((n, 3)))
    ref = BodyState(rng.standard_normal((n, 3)), R_d, rng.standard_normal((n, 3)), rng.standard_normal((n, 3)))
    substep = np.arange(n) + n * rng.integers(0, 3, n)  # sample i in some period, at substep i
    got = tracking_error(now.to_vector(), substep, ref.to_vector())  # reference row k: substep k of a period
    k = substep % n
    dx, dv, dw = now.x - ref.x[k], now.x_dot - ref.x_dot[k], now.Omega - ref.Omega[k]
    dR = np.linalg.norm(now.R - ref.R[k], ord="fro", axis=(1, 2))
    weighted = np.sqrt(15.0 ** 2 * (dx ** 2).sum(1) + 1.5 ** 2 * dR ** 2 + 5.0 ** 2 * (dv ** 2).sum(1)
                       + (dw ** 2).sum(1))
    np.testing.assert_allclose(got.weighted, weighted, rtol=1e-14, atol=0)
    np.testing.assert_array_equal(got.position_m, dx)
    np.testing.assert_array_equal(got.velocity_mps, dv)
    np.testing.assert_array_equal(got.angular_velocity_radps, dw)
    want = Rotation.from_matrix(np.swapaxes(ref.R[k], 1, 2) @ now.R).as_rotvec()
    assert np.all(np.abs(got.attitude_rad - want) <= tol)


@pytest.fixture
def rng():
    return np.random.default_rng(20261217)
