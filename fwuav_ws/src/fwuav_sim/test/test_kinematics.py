"""Wing and abdomen kinematics: Omega_i and dOmega_i/dt against finite differences of Q_i (§3)."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.model.kinematics import Angle, DeltaSchedule, joint_motion, wing_angles
from fwuav_sim.model.lie import vee
from fwuav_sim.model.params import ParameterError

H = 1e-6


def _delta(kin, rng, sixth: str = "psi_0") -> DeltaSchedule:
    knots = np.zeros((1, 6, 11))
    knots[0, :, 1:-1] = 0.05 * rng.standard_normal((6, 9))
    return DeltaSchedule(knots=knots, t0_s=0.0, dt_s=float(kin.T) / 10, sixth=sixth)


@pytest.mark.parametrize("with_delta", [False, "psi_0", "psi_m"])
@pytest.mark.parametrize("orbit", ["hover_abdomen", "hover_no_abdomen"])
def test_angular_velocity_matches_finite_difference_of_Q(orbit, with_delta, request, rng):
    """with_delta: the sixth control on psi_0 (paper) or psi_m (authors' code; its rate enters
    psi' and psi'' by the product rule, docs/model.md §3.3)."""
    kin = request.getfixturevalue(orbit).kinematics
    delta = _delta(kin, rng, with_delta) if with_delta else None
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


def test_psi_amplitude_offset_derivatives(hover_abdomen):
    """psi with a linear offset of psi_m (the authors' sixth control): rate and acceleration
    against central differences of psi and its rate, value = (psi_m + d) cos(.) + psi_0."""
    stroke = hover_abdomen.kinematics.right
    f = float(hover_abdomen.kinematics.f)
    a0, b0 = 0.03, 4.0  # d(t) = a0 + b0 t [rad], |d| <= 0.35 on the times below

    def psi(t):
        return wing_angles(stroke, f, t, d_psi_m=Angle(a0 + b0 * t, np.full_like(t, b0), 0.0)).psi

    t = np.linspace(0.003, 0.08, 7)
    x, xp, xm = psi(t), psi(t + H), psi(t - H)
    np.testing.assert_allclose(x.rate, (xp.value - xm.value) / (2 * H), rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(x.accel, (xp.rate - xm.rate) / (2 * H), rtol=1e-5, atol=1e-3)
    arg = 2 * np.pi * f * stroke.psi_N * t + stroke.psi_a
    np.testing.assert_allclose(x.value, (stroke.psi_m + a0 + b0 * t) * np.cos(arg) + stroke.psi_0, rtol=0, atol=1e-15)
    plain = wing_angles(stroke, f, t).psi  # the amplitude term really contributes to the rate
    assert np.abs(x.rate - plain.rate).max() > 0.1 * np.abs(plain.rate).max()


def test_sixth_control_on_psi_m_is_antisymmetric(hover_abdomen):
    """Only the sixth control non-zero, on psi_m: psi_m,R/L += +-Delta, psi_0 unchanged (§8)."""
    kin = hover_abdomen.kinematics
    knots = np.zeros((1, 6, 11))
    knots[0, 5, 1:-1] = 0.05 * np.sin(np.arange(1, 10))
    delta = DeltaSchedule(knots=knots, t0_s=0.0, dt_s=float(kin.T) / 10, sixth="psi_m")
    t = np.linspace(0.001, float(kin.T) - 0.001, 13)
    D, _ = delta.repeat(t.size).at(t)
    m = joint_motion(kin.repeat(1, t.size), t, delta.repeat(t.size))
    w = 2 * np.pi * float(kin.f)
    for stroke, angles, sg in ((kin.right, m.right, 1.0), (kin.left, m.left, -1.0)):
        arg = w * stroke.psi_N * t + stroke.psi_a
        np.testing.assert_allclose(angles.psi.value, (stroke.psi_m + sg * D[:, 5]) * np.cos(arg) + stroke.psi_0,
                                   rtol=0, atol=1e-15)
    with pytest.raises(ParameterError, match="sixth"):
        DeltaSchedule(knots=knots, t0_s=0.0, dt_s=1.0, sixth="psi_a")


def _frozen_strokes(kin, D: np.ndarray, sixth: str):
    """The authors' kinematics at one instant: the stroke parameters changed by Delta = D (6,) and
    then held constant (docs/model.md §3.3, §8; upper sign right wing)."""
    from dataclasses import replace

    six = "psi_m" if sixth == "psi_m" else "psi_0"
    strokes = []
    for stroke, sg in ((kin.right, 1.0), (kin.left, -1.0)):
        strokes.append(replace(stroke, phi_m=stroke.phi_m + D[0] + sg * D[2], theta_0=stroke.theta_0 + D[1] + sg * D[4],
                               phi_0=stroke.phi_0 + D[3], **{six: getattr(stroke, six) + sg * D[5]}))
    return replace(kin, right=strokes[0], left=strokes[1])


@pytest.mark.parametrize("sixth", ["psi_0", "psi_m"])
def test_delta_rates_without_is_the_stroke_with_changed_parameters(hover_abdomen, sixth, rng):
    """delta_rates "without": at each instant the joint motion (Q, Omega, dOmega) of the stroke
    whose parameters are moved by Delta(t) and held fixed, as the authors' code computes it;
    "with" (the default) has the same attitudes Q but other rates: it differs only through dDelta/dt."""
    kin = hover_abdomen.kinematics
    with_rates = _delta(kin, rng, sixth)
    without = DeltaSchedule(with_rates.knots, 0.0, with_rates.dt_s, sixth, "without")
    t = np.array([0.0123, 0.0417, 0.0711])
    D, dD = with_rates.repeat(t.size).at(t)
    assert np.abs(dD).max() > 1.0  # rad/s: the rates left out are not small
    a = joint_motion(kin.repeat(1, t.size), t, without.repeat(t.size))
    b = joint_motion(kin.repeat(1, t.size), t, with_rates.repeat(t.size))
    for k, tk in enumerate(t):
        frozen = joint_motion(_frozen_strokes(kin, D[k], sixth), np.array([tk]))
        for name in ("Q", "Omega", "dOmega"):
            ref = getattr(frozen, name)[0]
            np.testing.assert_allclose(getattr(a, name)[k], ref, rtol=0, atol=1e-12 * max(1.0, np.abs(ref).max()))
    np.testing.assert_array_equal(a.Q, b.Q)
    assert np.abs(a.Omega[:, :2] - b.Omega[:, :2]).max() > 1e-3 * np.abs(b.Omega[:, :2]).max()


def test_delta_rates_agree_where_delta_is_constant(hover_abdomen):
    """Where Delta does not change (equal knots) its rate is zero and both choices fly the same
    joint motion bit for bit; an unknown choice is refused by name."""
    kin = hover_abdomen.kinematics
    knots = np.full((1, 6, 3), 0.03)
    t = np.linspace(0.0, 2 * float(kin.T) / 10, 7)
    a = joint_motion(kin.repeat(1, t.size), t, DeltaSchedule(knots, 0.0, float(kin.T) / 10).repeat(t.size))
    b = joint_motion(kin.repeat(1, t.size), t,
                     DeltaSchedule(knots, 0.0, float(kin.T) / 10, rates="without").repeat(t.size))
    for name in ("Q", "Omega", "dOmega"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    with pytest.raises(ParameterError, match="delta_rates: must be one of with, without"):
        DeltaSchedule(knots, 0.0, 1.0, rates="none")
