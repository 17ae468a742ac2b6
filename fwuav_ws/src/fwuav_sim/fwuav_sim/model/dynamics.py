"""Lagrangian mechanics of the articulated body on G = R^3 x SO(3)^4 (paper §3) and the reduced
equations for (x, R, x_dot, Omega) with prescribed joints (paper Prop. 4; docs/model.md §5).

Generalized velocity xi = (x_dot, Omega, Omega_R, Omega_L, Omega_A) in R^15, variations
chi = (dx, eta, eta_R, eta_L, eta_A). Appendage quantities are stacked on an axis a = (R, L, A).
All arrays carry a leading batch axis B.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .aerodynamics import AeroConfig, SpanQuadrature, WingLoads, wing_loads
from .kinematics import JointMotion
from .lie import cross, hat
from .params import MonarchParams

E3 = np.array([0.0, 0.0, 1.0])  #: NED: e3 points down, gravity along +e3


def _blk(a: int) -> slice:
    """Columns/rows of appendage a (0 = R, 1 = L, 2 = A) in the 15-vector."""
    return slice(6 + 3 * a, 9 + 3 * a)


class Config(NamedTuple):
    """The configuration g = (x, R, Q_R, Q_L, Q_A): x (B,3), R (B,3,3), Q (B,3,3,3)."""

    x: np.ndarray
    R: np.ndarray
    Q: np.ndarray


def J_g(params: MonarchParams, g: Config) -> np.ndarray:
    """Configuration-dependent inertia J_g (paper eq. Jg), (B, 15, 15), symmetric."""
    R, Q = g.R, g.Q
    B = R.shape[0]
    m = params.m_i[None, :, None, None]
    q_hat = hat(np.einsum("baij,aj->bai", Q, params.nu_i))  # (Q_i nu_i)^
    mu_hat = hat(params.mu_i)[None]  # (1,3,3,3)
    nu_hat = hat(params.nu_i)[None]
    mu_hat_T = np.swapaxes(mu_hat, -1, -2)
    J = np.zeros((B, 15, 15))
    J[:, 0:3, 0:3] = params.m * np.eye(3)
    J12 = -(m * (R[:, None] @ (mu_hat + q_hat))).sum(1)  # sum_i -m_i R (mu_i^ + (Q_i nu_i)^)
    J13 = -m * (R[:, None] @ Q @ nu_hat)  # -m_i R Q_i nu_i^
    QJQt = Q @ params.J_i[None] @ np.swapaxes(Q, -1, -2)
    J22 = params.J_B + (m * (mu_hat_T @ mu_hat + mu_hat_T @ q_hat + np.swapaxes(q_hat, -1, -2) @ mu_hat)
                       + QJQt).sum(1)
    J23 = Q @ params.J_i[None] + m * (mu_hat_T @ Q @ nu_hat)
    J[:, 0:3, 3:6] = J12
    J[:, 3:6, 0:3] = np.swapaxes(J12, -1, -2)
    J[:, 3:6, 3:6] = J22
    for a in range(3):
        J[:, 0:3, _blk(a)] = J13[:, a]
        J[:, _blk(a), 0:3] = np.swapaxes(J13[:, a], -1, -2)
        J[:, 3:6, _blk(a)] = J23[:, a]
        J[:, _blk(a), 3:6] = np.swapaxes(J23[:, a], -1, -2)
        J[:, _blk(a), _blk(a)] = params.J_i[a]
    return J


def K_g(params: MonarchParams, g: Config, xi: np.ndarray) -> np.ndarray:
    """Left-trivialized derivative of J_g(xi) (paper eqs. KK, Kg): K_g(xi) chi is the derivative
    of J_g xi along g exp(t chi) at t = 0. (B, 15, 15)."""
    R, Q = g.R, g.Q
    B = R.shape[0]
    x_dot, Om = xi[:, 0:3], xi[:, 3:6]
    Om_i = xi[:, 6:15].reshape(B, 3, 3)
    m = params.m_i[None, :, None, None]
    nu, mu, Ji = params.nu_i[None], params.mu_i[None], params.J_i[None]
    Qt = np.swapaxes(Q, -1, -2)
    nu_hat, mu_hat = hat(nu), hat(mu)
    u = np.einsum("bji,bj->bi", R, x_dot)  # R^T x_dot
    u_hat, Om_hat = hat(u)[:, None], hat(Om)[:, None]
    s = mu + np.einsum("baij,aj->bai", Q, params.nu_i)  # mu_i + Q_i nu_i
    nu_x_Om_i = cross(nu, Om_i)  # nu_i^ Omega_i
    Qt_Om = np.einsum("baji,bj->bai", Q, Om)  # Q_i^T Omega
    Rb = R[:, None]
    # rows of x_dot
    a_vec = cross(Om[:, None], s) + np.einsum("baij,baj->bai", Q, cross(Om_i, nu))
    K12 = -(m * (Rb @ hat(a_vec))).sum(1)
    K13 = m * (Rb @ (-Om_hat @ Q @ nu_hat + Q @ hat(nu_x_Om_i)))
    # rows of Omega
    K22 = (m * (hat(s) @ u_hat)).sum(1)
    K23 = (m * (u_hat @ Q @ nu_hat)
           - Q @ hat(np.einsum("aij,baj->bai", params.J_i, Qt_Om))
           + Q @ Ji @ hat(Qt_Om)
           - m * (mu_hat @ Om_hat @ Q @ nu_hat)
           - m * (hat(cross(mu, Om[:, None])) @ Q @ nu_hat)
           - Q @ hat(np.einsum("aij,baj->bai", params.J_i, Om_i))
           + m * (mu_hat @ Q @ hat(nu_x_Om_i)))
    # rows of Omega_i
    K32 = m * (nu_hat @ Qt @ u_hat)
    Qt_mu_Om = np.einsum("baji,baj->bai", Q, cross(mu, Om[:, None]))
    K33 = (m * (nu_hat @ hat(np.einsum("baji,bj->bai", Q, u)))
           + Ji @ hat(Qt_Om)
           - m * (nu_hat @ hat(Qt_mu_Om)))
    K = np.zeros((B, 15, 15))
    K[:, 0:3, 3:6] = K12
    K[:, 3:6, 3:6] = K22
    for a in range(3):
        K[:, 0:3, _blk(a)] = K13[:, a]
        K[:, 3:6, _blk(a)] = K23[:, a]
        K[:, _blk(a), 3:6] = K32[:, a]
        K[:, _blk(a), _blk(a)] = K33[:, a]
    return K


def L_g(K: np.ndarray) -> np.ndarray:
    """L_g = K_g - 1/2 K_g^T (paper eq. EL)."""
    return K - 0.5 * np.swapaxes(K, -1, -2)


def ad_star(xi: np.ndarray, p: np.ndarray) -> np.ndarray:
    """ad*_xi p with ad*_xi = diag(0, -Omega^, -Omega_R^, -Omega_L^, -Omega_A^). (B,15)."""
    out = np.zeros_like(p)
    for k in range(1, 5):
        sl = slice(3 * k, 3 * k + 3)
        out[:, sl] = -cross(xi[:, sl], p[:, sl])
    return out


def potential_energy(params: MonarchParams, g: Config) -> np.ndarray:
    """U = -m g e3 . x - sum_i m_i g e3 . R (mu_i + Q_i nu_i) (paper proof of Prop. fg), (B,).
    The body's mass centre is the body-frame origin."""
    s = params.mu_i[None] + np.einsum("baij,aj->bai", g.Q, params.nu_i)
    depth_i = np.einsum("bj,baj->ba", g.R[:, 2, :], s)  # e3 . R s_i
    return -params.g * (params.m * g.x[:, 2] + depth_i @ params.m_i)


def f_g(params: MonarchParams, g: Config) -> np.ndarray:
    """Generalized gravity force f_g = -T_e^* L_g D_g U (paper eq. fg), (B, 15)."""
    B = g.R.shape[0]
    Rt_e3 = g.R[:, 2, :]  # R^T e3
    s = params.mu_i[None] + np.einsum("baij,aj->bai", g.Q, params.nu_i)
    mg = params.g * params.m_i[None, :, None]
    out = np.zeros((B, 15))
    out[:, 0:3] = params.m * params.g * E3
    out[:, 3:6] = (mg * cross(s, Rt_e3[:, None])).sum(1)
    Qt_Rt_e3 = np.einsum("baji,bj->bai", g.Q, Rt_e3)
    out[:, 6:15] = (mg * cross(params.nu_i[None], Qt_Rt_e3)).reshape(B, 9)
    return out


def f_a(params: MonarchParams, g: Config, loads: WingLoads) -> np.ndarray:
    """Generalized aerodynamic force (paper eq. f_a), (B, 15); F_A = M_A = 0."""
    B = g.R.shape[0]
    QF = np.einsum("bwij,bwj->bwi", g.Q[:, :2], loads.F)  # Q_i F_i (body frame)
    out = np.zeros((B, 15))
    out[:, 0:3] = np.einsum("bij,bj->bi", g.R, QF.sum(1))
    out[:, 3:6] = cross(params.mu_i[None, :2], QF).sum(1)
    out[:, 6:12] = loads.M.reshape(B, 6)
    return out


def f_tau(Q: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """Generalized force of the joint torques tau_i (body frame), (paper eq. f_tau), (B, 15)."""
    B = Q.shape[0]
    out = np.zeros((B, 15))
    out[:, 3:6] = -tau.sum(1)
    out[:, 6:15] = np.einsum("baji,baj->bai", Q, tau).reshape(B, 9)
    return out


def kinetic_energy(J: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """T = 1/2 xi^T J_g xi, (B,)."""
    return 0.5 * np.einsum("bi,bij,bj->b", xi, J, xi)


def el_residual(params: MonarchParams, g: Config, xi: np.ndarray, xi_dot: np.ndarray,
                J: np.ndarray, f_ext: np.ndarray) -> np.ndarray:
    """J_g xi_dot - ad*_xi J_g xi + L_g xi - f_ext (paper eq. EL): zero along a solution when
    f_ext includes every generalized force. (B, 15)."""
    K = K_g(params, g, xi)
    return (np.einsum("bij,bj->bi", J, xi_dot) - ad_star(xi, np.einsum("bij,bj->bi", J, xi))
            + np.einsum("bij,bj->bi", L_g(K), xi) - f_ext)


def full_accelerations(params: MonarchParams, g: Config, xi: np.ndarray, f_ext: np.ndarray) -> np.ndarray:
    """xi_dot of the full 15-DOF system (paper eq. EL) for a given total external force, (B, 15)."""
    J = J_g(params, g)
    L = L_g(K_g(params, g, xi))
    rhs = ad_star(xi, np.einsum("bij,bj->bi", J, xi)) - np.einsum("bij,bj->bi", L, xi) + f_ext
    return np.linalg.solve(J, rhs[..., None])[..., 0]


def _eliminate_torques(Q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """[I_6, -C] v with C = [[0, 0, 0], [-Q_R, -Q_L, -Q_A]] (paper Prop. 4): removes f_tau.
    v (B, 15, ...) -> (B, 6, ...)."""
    B = v.shape[0]
    rest = v.shape[2:]
    v2 = v[:, 6:15].reshape((B, 3, 3) + rest)
    out = v[:, 0:6].copy()
    out[:, 3:6] += np.einsum("baij,baj...->bi...", Q, v2)
    return out


class Reduced(NamedTuple):
    """Result of the reduced dynamics at one instant: accelerations and the reconstructed joint
    torques. x_ddot (B,3) [m/s^2], Omega_dot (B,3) [rad/s^2], tau (B,3,3) [N m, body frame]
    for (R, L, A), loads: the wings' aerodynamic loads."""

    x_ddot: np.ndarray
    Omega_dot: np.ndarray
    tau: np.ndarray
    loads: WingLoads


def reduced_dynamics(params: MonarchParams, aero: AeroConfig, quad: SpanQuadrature, R: np.ndarray,
                     x_dot: np.ndarray, Omega: np.ndarray, joints: JointMotion,
                     with_torques: bool = False, wind_I: np.ndarray | None = None) -> Reduced:
    """xi1_dot = (J11 - C J21)^-1 [...] (paper eq. EL_xR) for prescribed Q_i, Omega_i, dOmega_i.

    wind_I (B, 3) [m/s, inertial]: the air's velocity; the wings see x_dot - wind_I (docs/model.md §4.4),
    everything else the inertial x_dot. None: still air.

    Written as [I, -C] (J xi_dot - ad* J xi + L xi - f_a - f_g) = 0 with xi2_dot known; the joint
    torques follow from the second block row: f_tau2 = (J xi_dot - ad* J xi + L xi - f_a - f_g)_2.
    """
    B = R.shape[0]
    g = Config(np.zeros((B, 3)), R, joints.Q)
    xi = np.concatenate([x_dot, Omega, joints.Omega.reshape(B, 9)], axis=1)
    J = J_g(params, g)
    x_dot_air = x_dot if wind_I is None else x_dot - wind_I
    loads = wing_loads(params, aero, quad, R, x_dot_air, Omega, joints.Q[:, :2], joints.Omega[:, :2])
    f = f_a(params, g, loads) + f_g(params, g)
    L = L_g(K_g(params, g, xi))
    dxi2 = joints.dOmega.reshape(B, 9)
    # everything of EL except the J_11 / J_21 xi1_dot part, moved to the right-hand side
    rhs = (ad_star(xi, np.einsum("bij,bj->bi", J, xi)) - np.einsum("bij,bj->bi", L, xi)
           - np.einsum("bij,bj->bi", J[:, :, 6:15], dxi2) + f)
    A = _eliminate_torques(joints.Q, J[:, :, 0:6])
    xi1_dot = np.linalg.solve(A, _eliminate_torques(joints.Q, rhs)[..., None])[..., 0]
    tau = np.zeros((B, 3, 3))
    if with_torques:
        f_tau2 = (np.einsum("bij,bj->bi", J[:, 6:15, 0:6], xi1_dot) - rhs[:, 6:15]).reshape(B, 3, 3)
        tau = np.einsum("baij,baj->bai", joints.Q, f_tau2)  # f_tau2,i = Q_i^T tau_i
    return Reduced(xi1_dot[:, 0:3], xi1_dot[:, 3:6], tau, loads)


def joint_powers(joints: JointMotion, tau: np.ndarray) -> np.ndarray:
    """P_i = tau_i^T (Q_i Omega_i) [W] (paper §4.4), (B, 3) for (R, L, A)."""
    return np.einsum("bai,baij,baj->ba", tau, joints.Q, joints.Omega)


def hover_energy(params: MonarchParams, x: np.ndarray, x_dot: np.ndarray) -> np.ndarray:
    """E = 1/2 m |x_dot|^2 - m g e3 . x [J] (paper eq. obj_func), (...)."""
    return 0.5 * params.m * np.einsum("...i,...i->...", x_dot, x_dot) - params.m * params.g * x[..., 2]
