"""Lagrangian mechanics on R^3 x SO(3)^4: K_g, f_g and J_g against finite differences (§5)."""
from __future__ import annotations

import numpy as np

from fwuav_sim.model.dynamics import Config, J_g, K_g, f_g, potential_energy
from fwuav_sim.model.lie import expm_so3, rotation_error

EPS = 1e-6


def random_config(rng, B: int = 3) -> Config:
    return Config(
        x=rng.standard_normal((B, 3)) * 0.01,
        R=expm_so3(rng.standard_normal((B, 3))),
        Q=expm_so3(rng.standard_normal((B, 3, 3))),
    )


def moved(g: Config, chi: np.ndarray, eps: float) -> Config:
    """g exp(eps chi) on R^3 x SO(3)^4."""
    B = chi.shape[0]
    return Config(g.x + eps * chi[:, 0:3], g.R @ expm_so3(eps * chi[:, 3:6]),
                  g.Q @ expm_so3(eps * chi[:, 6:15].reshape(B, 3, 3)))


def test_J_g_symmetric_positive_definite(paper_model, rng):
    J = J_g(paper_model.params, random_config(rng))
    np.testing.assert_allclose(J, np.swapaxes(J, 1, 2), atol=0)
    assert np.linalg.eigvalsh(J).min() > 0


def test_K_g_is_derivative_of_J_g(paper_model, rng):
    """K_g(xi) chi = d/de J_{g exp(e chi)} xi at e = 0 (paper eq. KK)."""
    g = random_config(rng)
    xi = rng.standard_normal((3, 15))
    chi = rng.standard_normal((3, 15))
    P = paper_model.params
    Jp = J_g(P, moved(g, chi, EPS)) @ xi[..., None]
    Jm = J_g(P, moved(g, chi, -EPS)) @ xi[..., None]
    fd = ((Jp - Jm) / (2 * EPS))[..., 0]
    exact = np.einsum("bij,bj->bi", K_g(P, g, xi), chi)
    np.testing.assert_allclose(exact, fd, rtol=1e-6, atol=1e-8 * np.abs(fd).max())


def test_f_g_is_negative_gradient_of_U(paper_model, rng):
    """f_g . chi = -d/de U(g exp(e chi)) (paper eq. fg)."""
    g = random_config(rng)
    chi = rng.standard_normal((3, 15))
    P = paper_model.params
    fd = -(potential_energy(P, moved(g, chi, EPS)) - potential_energy(P, moved(g, chi, -EPS))) / (2 * EPS)
    exact = np.einsum("bi,bi->b", f_g(P, g), chi)
    np.testing.assert_allclose(exact, fd, rtol=1e-7)


def test_kinetic_energy_is_sum_over_bodies(paper_model, rng):
    """1/2 xi^T J_g xi equals the kinetic energy summed from each body's mass-centre velocity
    and its rotation about the mass centre (an independent derivation of J_g)."""
    from fwuav_sim.model.lie import cross

    P = paper_model.params
    g = random_config(rng, B=1)
    xi = rng.standard_normal((1, 15))
    x_dot, Om, Om_i = xi[0, 0:3], xi[0, 3:6], xi[0, 6:15].reshape(3, 3)
    R, Q = g.R[0], g.Q[0]
    T = 0.5 * P.m_B * x_dot @ x_dot + 0.5 * Om @ P.J_B @ Om
    for a in range(3):
        nu, mu, Ji, mi = P.nu_i[a], P.mu_i[a], P.J_i[a], P.m_i[a]
        v_c = x_dot + R @ cross(Om, mu + Q[a] @ nu) + R @ Q[a] @ cross(Om_i[a], nu)
        w = Q[a].T @ Om + Om_i[a]  # angular velocity of appendage a in its frame
        J_c = Ji - mi * (nu @ nu * np.eye(3) - np.outer(nu, nu))  # parallel axis to the mass centre
        T += 0.5 * mi * v_c @ v_c + 0.5 * w @ J_c @ w
    np.testing.assert_allclose(0.5 * xi[0] @ J_g(P, g)[0] @ xi[0], T, rtol=1e-12)


def test_expm_stays_rotation(rng):
    R = expm_so3(rng.standard_normal((100, 3)) * np.logspace(-9, 1, 100)[:, None])
    assert rotation_error(R).max() < 1e-14
