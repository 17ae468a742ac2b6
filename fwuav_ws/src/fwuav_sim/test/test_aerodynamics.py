"""Quasi-steady aerodynamics (docs/model.md §4): quadratures, mirror symmetry, the two variants, one
blade element by hand."""
from __future__ import annotations

import math

import numpy as np
import pytest

from fwuav_sim.model.state import BodyState, make_model
from fwuav_sim.model.simulate import accelerations

N_T = 40


def _loads(hover_abdomen, variant: str, n_stations: int | None = None):
    sc = hover_abdomen
    t = np.linspace(0.0, float(sc.kinematics.T), N_T)
    s = BodyState(*(np.repeat(a, N_T, axis=0) for a in sc.state0))
    red, _ = accelerations(make_model(variant, n_stations), sc.kinematics.repeat(1, N_T), t, s)
    return red.loads


def test_paper_quadrature_is_the_published_rule(paper_model):
    q = paper_model.quad
    l = paper_model.params.l
    np.testing.assert_allclose(q.r, np.arange(50) * l / 49, rtol=1e-15)
    np.testing.assert_allclose(q.w, l / 49, rtol=1e-15)


def test_consistent_quadrature_is_converged(hover_abdomen):
    """Gauss-Legendre with 50 nodes: loads within 2e-3 (relative to their peak) of a 400-node rule
    over the orbit (the integrand has kinks where U1 U3 changes sign, so convergence is algebraic)."""
    F50 = _loads(hover_abdomen, "consistent", 50).F
    F400 = _loads(hover_abdomen, "consistent", 400).F
    assert np.abs(F50 - F400).max() < 2e-3 * np.abs(F400).max()


@pytest.mark.parametrize("variant", ["paper", "consistent"])
def test_symmetric_flight_gives_mirrored_wing_loads(variant, hover_abdomen):
    """Symmetric strokes in the x-z plane: the left wing's load is the right's mirrored in y."""
    loads = _loads(hover_abdomen, variant)
    S = np.array([1.0, -1.0, 1.0])
    np.testing.assert_allclose(loads.F[:, 1], loads.F[:, 0] * S, atol=1e-15 * np.abs(loads.F).max())
    np.testing.assert_allclose(loads.M[:, 1], -loads.M[:, 0] * S, atol=1e-15 * np.abs(loads.M).max())


def test_variants_differ_only_through_the_body_rate(hover_abdomen):
    """With Omega = 0 the two frame conventions agree, so the loads differ only by quadrature."""
    sc = hover_abdomen
    t = np.linspace(0.0, float(sc.kinematics.T), N_T)
    s = BodyState(*(np.repeat(a, N_T, axis=0) for a in sc.state0))
    s = s._replace(Omega=np.zeros_like(s.Omega))
    kin = sc.kinematics.repeat(1, N_T)
    Fp = accelerations(make_model("paper", 400), kin, t, s)[0].loads.F
    Fc = accelerations(make_model("consistent", 400), kin, t, s)[0].loads.F
    # the paper rule (equal weights l/399, both ends included) against Gauss-Legendre: the gap is
    # the quadrature's, measured 6.6e-4 of the peak (1.00059 in the mean); held to 1e-3
    gap = np.abs(Fp - Fc).max() / np.abs(Fc).max()
    assert 3e-4 < gap < 1e-3


def _one_element_by_hand(p, variant: str, s_w: float, r: float, w: float, x_dot, Omega, mu, Q, Omega_w):
    """F, M of one blade element (docs/model.md §4.1), written out component by component with the
    math module, angles in degrees as the fits are published. Q is a rotation about e2."""
    v = [x_dot[i] + (Omega[(i + 1) % 3] * mu[(i + 2) % 3] - Omega[(i + 2) % 3] * mu[(i + 1) % 3]) for i in range(3)]
    A1 = Q[0][0] * v[0] + Q[1][0] * v[1] + Q[2][0] * v[2]  # (Q^T v)_1; the spanwise part is dropped
    A3 = Q[0][2] * v[0] + Q[1][2] * v[1] + Q[2][2] * v[2]
    Qw = Q if variant == "paper" else [[Q[j][i] for j in range(3)] for i in range(3)]  # Q Omega | Q^T Omega
    w1 = sum(Qw[0][j] * Omega[j] for j in range(3)) + Omega_w[0]
    w3 = sum(Qw[2][j] * Omega[j] for j in range(3)) + Omega_w[2]
    U1, U3 = A1 - s_w * r * w3, A3 + s_w * r * w1
    u = math.hypot(U1, U3)
    alpha_deg = math.degrees(math.acos(abs(U1) / u))
    C_L = 0.225 + 1.58 * math.sin(math.radians(2.13 * alpha_deg - 7.2))
    C_D = 1.92 - 1.55 * math.cos(math.radians(2.04 * alpha_deg - 9.82))
    q = 0.5 * p.rho * u * float(p.chord(np.array([r]))[0]) * w
    sgn = math.copysign(1.0, U1 * U3)
    dF1 = C_L * sgn * q * U3 - C_D * q * U1
    dF3 = -C_L * sgn * q * U1 - C_D * q * U3
    return (U1, U3, alpha_deg), np.array([dF1, 0.0, dF3]), s_w * r * np.array([dF3, 0.0, -dF1])


@pytest.mark.parametrize("variant", ["paper", "consistent"])
def test_one_blade_element_by_hand(paper_model, variant):
    """One station (r = 30 mm, weight 2 mm) on each wing, pitched 90 deg about its span (Q_w), the
    body rolling at 2 rad/s and the wings flapping: wing_loads gives the load computed by hand from
    docs/model.md §4.1, for both variants (which differ here: Q_w Omega != Q_w^T Omega)."""
    from fwuav_sim.model.aerodynamics import AeroConfig, SpanQuadrature, wing_loads

    p = paper_model.params
    r, w = 0.03, 0.002
    quad = SpanQuadrature(np.array([r]), np.array([w]), p.chord(np.array([r])) * w)
    x_dot, Omega = (1.0, 0.5, -2.0), (2.0, 0.0, 0.0)
    Q = [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]  # 90 deg about e2
    Omega_w = [(5.0, 0.0, 30.0), (-5.0, 0.0, 30.0)]  # right, left
    got = wing_loads(p, AeroConfig(variant), quad, np.eye(3)[None], np.array([x_dot]), np.array([Omega]),
                     np.array([[Q, Q]]), np.array([Omega_w]))
    for i, s_w in enumerate((1.0, -1.0)):
        (U1, U3, alpha), F, M = _one_element_by_hand(p, variant, s_w, r, w, x_dot, Omega, p.mu_i[i], Q, Omega_w[i])
        assert U1 * U3 != 0.0 and 0.0 < alpha < 90.0  # a station with lift and drag, off the fits' ends
        np.testing.assert_allclose(got.F[0, i], F, rtol=1e-13, atol=1e-13 * np.abs(F).max())
        np.testing.assert_allclose(got.M[0, i], M, rtol=1e-13, atol=1e-13 * np.abs(M).max())
