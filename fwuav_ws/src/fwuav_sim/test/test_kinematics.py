"""Wing and abdomen kinematics: Omega_i and dOmega_i/dt against finite differences of Q_i (§3)."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.model.kinematics import DeltaSchedule, joint_motion, wing_angles
from fwuav_sim.model.lie import vee

H = 1e-6


def _delta(kin, rng) -> DeltaSchedule:
    knots = np.zeros((1, 6, 11))
    knots[0, :, 1:-1] = 0.05 * rng.standard_normal((6, 9))
    return DeltaSchedule(knots=knots, t0_s=0.0, dt_s=float(kin.T) / 10)


@pytest.mark.parametrize("with_delta", [False, True])
@pytest.mark.parametrize("orbit", ["hover_abdomen", "hover_no_abdomen"])
def test_angular_velocity_matches_finite_difference_of_Q(orbit, with_delta, request, rng):
    kin = request.getfixturevalue(orbit).kinematics
    delta = _delta(kin, rng) if with_delta else None
    for t in (0.0123, 0.0417, 0.0711):  # inside Delta intervals (the rate jumps at knots)
        m = joint_motion(kin, np.array([t]), delta)
        mp = joint_motion(kin, np.array([t + H]), delta)
        mm = joint_motion(kin, np.array([t - H]), delta)
        dQ = (mp.Q - mm.Q) / (2 * H)
        Omega_fd = vee(np.swapaxes(m.Q, -1, -2) @ dQ)  # hat(Omega_i) = Q_i^T dQ_i/dt
        np.testing.assert_allclose(m.Omega, Omega_fd, atol=1e-6 * np.abs(m.Omega).max())
        dOmega_fd = (mp.Omega - mm.Omega) / (2 * H)
        np.testing.assert_allclose(m.dOmega, dOmega_fd, atol=1e-5 * np.abs(m.dOmega).max())


@pytest.mark.parametrize("phi_K", [0.01, 0.5, 0.9492606745002763, 0.999])
def test_flapping_angle_derivatives(hover_abdomen, phi_K):
    from dataclasses import replace

    stroke = replace(hover_abdomen.kinematics.right, phi_K=phi_K)
    f = float(hover_abdomen.kinematics.f)
    t = np.linspace(0.003, 0.08, 7)
    a, ap, am = (wing_angles(stroke, f, t + d) for d in (0.0, H, -H))
    for name in ("phi", "theta", "psi"):
        x, xp, xm = getattr(a, name), getattr(ap, name), getattr(am, name)
        np.testing.assert_allclose(x.rate, (xp.value - xm.value) / (2 * H), rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(x.accel, (xp.rate - xm.rate) / (2 * H), rtol=1e-5, atol=1e-3)


def test_symmetric_wings_mirror(hover_abdomen):
    """Left and right wing frames are mirror images in the body x-z plane for symmetric strokes."""
    m = joint_motion(hover_abdomen.kinematics, np.linspace(0, 0.08, 9))
    S = np.diag([1.0, -1.0, 1.0])
    np.testing.assert_allclose(m.Q[:, 1], S @ m.Q[:, 0] @ S, atol=1e-15)
