"""Compiled (numba) rollout of the reduced dynamics: the hot path of ``simulate``.

The same physics as the numpy reference (kinematics, aerodynamics, dynamics, integrator; the
reference stays the readable definition and test_fast.py checks this kernel against it), written
for speed:

- body frame: with v_b = R^T x_dot the mass matrix is diag(R, I) J_b diag(R^T, I), J_b a function
  of the joint configuration Q_i only, and every other term is a few cross products in
  (v_b, Omega_b, Omega_i) plus gravity along R^T e3; no 15x15 matrix is formed and the 6x6 solve
  of paper Prop. 4 is a 3x3 Schur complement (docs/model.md §5);
- 3-vectors and 3x3 matrices are tuples (registers, no heap); scratch is allocated once per
  trajectory, never in the step loop;
- the span-station loop is branch-free, with polynomial atan/sin/cos, so that LLVM vectorizes it
  (no SVML here: a libm call would stop it);
- the joint motion (Q_i, Omega_i, dOmega_i) is computed here once per distinct kinematics, Delta
  schedule and stage time, and shared by the trajectories that have the same;
- fastmath only with {contract, reassoc, nsz, arcp, afn}: nnan/ninf stay off, the envelope's
  finiteness check needs them.

Layouts: a 3x3 matrix is a 9-tuple, row-major. A joint-table row holds, for R, L, A in turn, Q_i
(9), Omega_i (3), dOmega_i (3): 45 floats. ``body`` packs the Monarch constants (``body_constants``).
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import fields
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numba import njit, prange, typeof
from numba.extending import overload

from . import formulas
from .kinematics import N_DELTA, AbdomenStroke, WingStroke

FASTMATH = {"contract", "reassoc", "nsz", "arcp", "afn"}
JIT = dict(cache=True, fastmath=FASTMATH, error_model="numpy", nogil=True)


# --------------------------------------------------------------------------------------------------
# Primitives of formulas.py in compiled code: branch-free, ~1 ulp on the ranges used here


PIO2_HI = 1.5707963267948966  #: pi/2 = PIO2_HI + PIO2_LO
PIO2_LO = 6.123233995736766e-17
SIN_TAYLOR = tuple((-1.0) ** k / math.factorial(2 * k + 1) for k in range(1, 9))  # r^3 .. r^17
COS_TAYLOR = tuple((-1.0) ** k / math.factorial(2 * k) for k in range(1, 10))  # r^2 .. r^18


@njit(**JIT)
def _sin_quadrant(x, shift):
    """sin(x + shift pi/2), shift 0 or 1: Cody-Waite reduction to |r| <= pi/4 (two-part pi/2), the
    sin and cos Taylor series (truncation < 1e-16) and a branch-free choice, so loops vectorize.
    (One sin series after a reduction by pi is cheaper but moved the final states ~5x further
    from the numpy reference, 4e-14 against 7e-15.)"""
    j = np.floor(x * (1.0 / PIO2_HI) + 0.5)
    r = (x - j * PIO2_HI) - j * PIO2_LO
    z = r * r
    ps = SIN_TAYLOR[7]
    for k in range(6, -1, -1):
        ps = ps * z + SIN_TAYLOR[k]
    pc = COS_TAYLOR[8]
    for k in range(7, -1, -1):
        pc = pc * z + COS_TAYLOR[k]
    sr = r + r * z * ps
    cr = 1.0 + z * pc
    q = (np.int64(j) + shift) & 3
    out = cr if (q & 1) else sr
    return -out if (q & 2) else out


@overload(formulas.sin, jit_options=dict(fastmath=FASTMATH, error_model="numpy"))
def _ov_sin(x):
    return lambda x: _sin_quadrant(x, 0)


@overload(formulas.cos, jit_options=dict(fastmath=FASTMATH, error_model="numpy"))
def _ov_cos(x):
    return lambda x: _sin_quadrant(x, 1)


@overload(formulas.select, jit_options=dict(fastmath=FASTMATH, error_model="numpy"))
def _ov_select(cond, a, b):
    return lambda cond, a, b: a if cond else b


lift_coefficient = njit(**JIT)(formulas.lift_coefficient)
drag_coefficient = njit(**JIT)(formulas.drag_coefficient)
exp_so3_coefficients = njit(**JIT)(formulas.exp_so3_coefficients)

# Cephes atan: rational approximation on |z| <= 0.66 (Moshier, Cephes Math Library)
ATAN_P = (-8.750608600031904122785e-1, -1.615753718733365076637e1, -7.500855792314704667340e1,
          -1.228866684490136173410e2, -6.485021904942025371773e1)
ATAN_Q = (2.485846490142306297962e1, 1.650270098316988542046e2, 4.328810604912902668951e2,
          4.853903996359136964868e2, 1.945506571482613964425e2)
MOREBITS = 6.123233995736765886130e-17


@njit(**JIT)
def angle_of_attack(a1, a3):
    """alpha = acos(a1 / u) = atan2(a3, a1) in [0, pi/2], a1 = |U_1|, a3 = |U_3|; 0 when u = 0
    (docs/model.md §4). Branch-free."""
    swap = a3 > a1
    lo = a1 if swap else a3
    hi = a3 if swap else a1  # atan(lo / hi) in [0, pi/4]
    big = lo > 0.66 * hi  # then atan(t) = pi/4 + atan((t - 1) / (t + 1)), t = lo / hi
    z = (lo - hi if big else lo) / ((lo + hi if big else hi) if hi > 0.0 else 1.0)
    zz = z * z
    p = (((ATAN_P[0] * zz + ATAN_P[1]) * zz + ATAN_P[2]) * zz + ATAN_P[3]) * zz + ATAN_P[4]
    q = ((((zz + ATAN_Q[0]) * zz + ATAN_Q[1]) * zz + ATAN_Q[2]) * zz + ATAN_Q[3]) * zz + ATAN_Q[4]
    at = z + z * zz * (p / q)
    at = (0.5 * PIO2_HI + (at + 0.5 * MOREBITS)) if big else at
    return (PIO2_HI - at + MOREBITS) if swap else at


# --------------------------------------------------------------------------------------------------
# 3-vectors and 3x3 matrices as tuples


@njit(**JIT)
def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@njit(**JIT)
def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@njit(**JIT)
def scale(k, a):
    return (k * a[0], k * a[1], k * a[2])


@njit(**JIT)
def axpy(k, a, b):
    """k a + b."""
    return (k * a[0] + b[0], k * a[1] + b[1], k * a[2] + b[2])


@njit(**JIT)
def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(**JIT)
def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


@njit(**JIT)
def mv(M, a):
    """M a."""
    return (M[0] * a[0] + M[1] * a[1] + M[2] * a[2],
            M[3] * a[0] + M[4] * a[1] + M[5] * a[2],
            M[6] * a[0] + M[7] * a[1] + M[8] * a[2])


@njit(**JIT)
def mtv(M, a):
    """M^T a."""
    return (M[0] * a[0] + M[3] * a[1] + M[6] * a[2],
            M[1] * a[0] + M[4] * a[1] + M[7] * a[2],
            M[2] * a[0] + M[5] * a[1] + M[8] * a[2])


@njit(**JIT)
def mm(A, B):
    """A B."""
    return (A[0] * B[0] + A[1] * B[3] + A[2] * B[6], A[0] * B[1] + A[1] * B[4] + A[2] * B[7],
            A[0] * B[2] + A[1] * B[5] + A[2] * B[8],
            A[3] * B[0] + A[4] * B[3] + A[5] * B[6], A[3] * B[1] + A[4] * B[4] + A[5] * B[7],
            A[3] * B[2] + A[4] * B[5] + A[5] * B[8],
            A[6] * B[0] + A[7] * B[3] + A[8] * B[6], A[6] * B[1] + A[7] * B[4] + A[8] * B[7],
            A[6] * B[2] + A[7] * B[5] + A[8] * B[8])


@njit(**JIT)
def mmt(A, B):
    """A B^T."""
    return (A[0] * B[0] + A[1] * B[1] + A[2] * B[2], A[0] * B[3] + A[1] * B[4] + A[2] * B[5],
            A[0] * B[6] + A[1] * B[7] + A[2] * B[8],
            A[3] * B[0] + A[4] * B[1] + A[5] * B[2], A[3] * B[3] + A[4] * B[4] + A[5] * B[5],
            A[3] * B[6] + A[4] * B[7] + A[5] * B[8],
            A[6] * B[0] + A[7] * B[1] + A[8] * B[2], A[6] * B[3] + A[7] * B[4] + A[8] * B[5],
            A[6] * B[6] + A[7] * B[7] + A[8] * B[8])


@njit(**JIT)
def vec3(a, i):
    """a[i:i+3] as a tuple."""
    return (a[i], a[i + 1], a[i + 2])


@njit(**JIT)
def mat9(a, i):
    """a[i:i+9] as a row-major 3x3 tuple."""
    return (a[i], a[i + 1], a[i + 2], a[i + 3], a[i + 4], a[i + 5], a[i + 6], a[i + 7], a[i + 8])


@njit(**JIT)
def solve3(S, b):
    """S^-1 b by the adjugate (columns s1 x s2, s2 x s0, s0 x s1 over det S)."""
    s0, s1, s2 = (S[0], S[1], S[2]), (S[3], S[4], S[5]), (S[6], S[7], S[8])
    c0, c1, c2 = cross(s1, s2), cross(s2, s0), cross(s0, s1)
    inv_det = 1.0 / dot(s0, c0)
    return (inv_det * (c0[0] * b[0] + c1[0] * b[1] + c2[0] * b[2]),
            inv_det * (c0[1] * b[0] + c1[1] * b[1] + c2[1] * b[2]),
            inv_det * (c0[2] * b[0] + c1[2] * b[1] + c2[2] * b[2]))


@njit(**JIT)
def exp_so3(v):
    """exp(hat v) as a 9-tuple (Rodrigues, docs/model.md §1; coefficients from formulas.py)."""
    a2 = dot(v, v)
    s, c = exp_so3_coefficients(a2)
    x, y, z = v[0], v[1], v[2]
    return (1.0 + c * (x * x - a2), -s * z + c * x * y, s * y + c * x * z,
            s * z + c * y * x, 1.0 + c * (y * y - a2), -s * x + c * y * z,
            -s * y + c * z * x, s * x + c * z * y, 1.0 + c * (z * z - a2))


# --------------------------------------------------------------------------------------------------
# Constants: the Monarch parameters packed in one array

M_TOTAL, GRAV, RHO, M_I, J_B, J_I, NU_I, MU_I, N_BODY = 0, 1, 2, 3, 6, 15, 42, 51, 60


def body_constants(P) -> np.ndarray:
    """m, g, rho, m_i (3), J_B (9), J_i (27), nu_i (9), mu_i (9) of MonarchParams ``P``, flat."""
    out = np.concatenate([[P.m, P.g, P.rho], P.m_i, P.J_B.ravel(), P.J_i.ravel(), P.nu_i.ravel(),
                          P.mu_i.ravel()])
    assert out.size == N_BODY
    return out


# --------------------------------------------------------------------------------------------------
# Aerodynamics (docs/model.md §4)


@njit(**JIT)
def wing_loads(A_w, omega_w, span_sign, r, cw, rho):
    """Blade-element force F and root moment M of one wing, in its frame (docs/model.md §4).

    A_w: wing-root velocity P Q^T (v_b + Omega x mu) [m/s]; omega_w: rotation rate seen by the wing
    [rad/s]; span_sign +1 right wing (+e2), -1 left. Returns (F_1, F_3, M_1, M_3); F_2 = M_2 = 0.
    """
    F1 = 0.0
    F3 = 0.0
    M1 = 0.0
    M3 = 0.0
    half_rho = 0.5 * rho
    for k in range(r.shape[0]):
        sr = span_sign * r[k]
        U1 = A_w[0] - sr * omega_w[2]  # U = A + s r (omega x e2), omega x e2 = (-omega_3, 0, omega_1)
        U3 = A_w[2] + sr * omega_w[0]
        u = np.sqrt(U1 * U1 + U3 * U3)
        alpha = angle_of_attack(abs(U1), abs(U3))
        q = half_rho * u * cw[k]
        p = U1 * U3
        sgn = (1.0 if p > 0.0 else 0.0) - (1.0 if p < 0.0 else 0.0)
        lift = lift_coefficient(alpha) * sgn * q  # along e2 x U = (U3, 0, -U1)
        drag = drag_coefficient(alpha) * q  # along -U
        dF1 = lift * U3 - drag * U1
        dF3 = -lift * U1 - drag * U3
        F1 += dF1
        F3 += dF3
        M1 += sr * dF3  # (s r e2) x dF = s r (dF3, 0, -dF1)
        M3 -= sr * dF1
    return F1, F3, M1, M3


# --------------------------------------------------------------------------------------------------
# Reduced dynamics in the body frame (paper eqs. Jg, Kg, fg, f_a, EL, Prop. 4; docs/model.md §5)
#
# With T = diag(R_wb, I, I, I, I) and xi_b = (v_b, omega_b, Omega_R, Omega_L, Omega_A), v_b = R^T x_dot:
# J_g = T J_b T^T, L_g xi = T L_b xi_b, and the x_dot rows of f_g, f_a are R times body vectors. So
# J_b (a_b, dOmega_b, dOmega_i) = T^T (ad*_xi J_g xi - L_g xi + f_g + f_a) + torques with
# a_b = R^T x_ddot, and nothing depends on R but gravity (through R^T e3). Each appendage i adds
# its share of every block below; fields: Q_bi (i to body), m_i, J_i, nu_i, mu_i as in params.py.


@njit(**JIT)
def J_g_share(Q_bi, m_i, J_i, nu_i, mu_i):
    """Appendage i's part of J_b after [I, -C] (paper eq. Jg, Prop. 4): m_i s_i, s_i = mu_i + Q_i nu_i
    (J_12 = -hat(sum m_i s_i)); m_i Q_i nu_i (C = hat(sum m_i (s_i + Q_i nu_i))); and its term of
    D = J_22 + sum Q_i J_23,i^T: 2 Q J Q^T - m (mu mu^T + q mu^T + 2 mu q^T) + m (|mu|^2 + 3 mu.q) I."""
    q = mv(Q_bi, nu_i)
    QJQ = mmt(mm(Q_bi, J_i), Q_bi)
    mu = mu_i
    dg = m_i * (dot(mu, mu) + 3.0 * dot(mu, q))
    D = (2.0 * QJQ[0] - m_i * (mu[0] * mu[0] + 3.0 * q[0] * mu[0]) + dg,
         2.0 * QJQ[1] - m_i * (mu[0] * mu[1] + q[0] * mu[1] + 2.0 * mu[0] * q[1]),
         2.0 * QJQ[2] - m_i * (mu[0] * mu[2] + q[0] * mu[2] + 2.0 * mu[0] * q[2]),
         2.0 * QJQ[3] - m_i * (mu[1] * mu[0] + q[1] * mu[0] + 2.0 * mu[1] * q[0]),
         2.0 * QJQ[4] - m_i * (mu[1] * mu[1] + 3.0 * q[1] * mu[1]) + dg,
         2.0 * QJQ[5] - m_i * (mu[1] * mu[2] + q[1] * mu[2] + 2.0 * mu[1] * q[2]),
         2.0 * QJQ[6] - m_i * (mu[2] * mu[0] + q[2] * mu[0] + 2.0 * mu[2] * q[0]),
         2.0 * QJQ[7] - m_i * (mu[2] * mu[1] + q[2] * mu[1] + 2.0 * mu[2] * q[1]),
         2.0 * QJQ[8] - m_i * (mu[2] * mu[2] + 3.0 * q[2] * mu[2]) + dg)
    return scale(m_i, add(mu, q)), scale(m_i, q), D


@njit(**JIT)
def J_g_xi_share(Q_bi, m_i, J_i, nu_i, mu_i, v_b, omega_b, Omega_i):
    """Appendage i's part of p = J_b xi_b (paper eq. Jg): its term of the omega_b block (the
    sum m_i s_i x v_b is added by the caller) and its own block p_i."""
    q = mv(Q_bi, nu_i)
    c = cross(mu_i, omega_b)
    JO = add(mv(J_i, mtv(Q_bi, omega_b)), mv(J_i, Omega_i))  # J_i (Q^T omega_b + Omega_i)
    p_b = add(scale(-m_i, add(add(cross(mu_i, c), cross(mu_i, cross(q, omega_b))), cross(q, c))),
              sub(mv(Q_bi, JO), scale(m_i, cross(mu_i, mv(Q_bi, cross(nu_i, Omega_i))))))
    p_i = add(scale(m_i, cross(nu_i, mtv(Q_bi, sub(v_b, c)))), JO)
    return p_b, p_i


@njit(**JIT)
def L_g_xi_share(Q_bi, m_i, J_i, nu_i, mu_i, v_b, omega_b, Omega_i):
    """Appendage i's part of L_g xi = K_g xi - 1/2 K_g^T xi (paper eqs. Kg, EL), body frame: rows
    x_dot, omega_b and its own (the K_g blocks applied with cross products)."""
    w = Omega_i
    s = add(mu_i, mv(Q_bi, nu_i))
    Om_i = mtv(Q_bi, omega_b)  # Q^T omega_b
    v_i = mtv(Q_bi, v_b)
    c = cross(mu_i, omega_b)
    c_i = mtv(Q_bi, c)
    n_w = cross(nu_i, w)
    Qn = mv(Q_bi, n_w)
    Jw = mv(J_i, w)
    JO = mv(J_i, Om_i)
    Q_nww = mv(Q_bi, cross(n_w, w))
    # row x_dot: K_12 omega + K_13 Omega_i (K_g^T has no x_dot row)
    L_x = scale(m_i, add(cross(omega_b, sub(cross(omega_b, s), scale(2.0, Qn))), Q_nww))
    # row omega_b: K_22 omega + K_23 Omega_i - 1/2 (K_12^T v + K_22^T omega + K_32^T Omega_i)
    K_b = add(scale(m_i, add(add(cross(s, cross(v_b, omega_b)), cross(v_b, Qn)),
                             sub(sub(cross(mu_i, Q_nww), cross(mu_i, cross(omega_b, Qn))), cross(c, Qn)))),
              mv(Q_bi, sub(mv(J_i, cross(Om_i, w)), add(cross(JO, w), cross(Jw, w)))))
    L_b = sub(K_b, scale(m_i, cross(v_b, add(cross(s, omega_b), Qn))))
    # row i: K_32 omega + K_33 Omega_i - 1/2 (K_13^T v + K_23^T omega + K_33^T Omega_i)
    K_i = add(scale(m_i, add(cross(nu_i, mtv(Q_bi, cross(v_b, omega_b))),
                             sub(cross(nu_i, cross(v_i, w)), cross(nu_i, cross(c_i, w))))),
              mv(J_i, cross(Om_i, w)))
    hKT_i = add(scale(m_i, add(cross(nu_i, mtv(Q_bi, add(cross(v_b, omega_b), cross(omega_b, c)))),
                               cross(sub(v_i, c_i), n_w))),
                cross(add(JO, Jw), Om_i))
    return L_x, L_b, sub(K_i, hKT_i)


@njit(**JIT)
def J_g_dOmega_share(Q_bi, m_i, J_i, nu_i, mu_i, dOmega_i):
    """J_g[:, i] dOmega_i (paper eq. Jg; the prescribed joint acceleration), rows x_dot, omega_b, i."""
    Qn = mv(Q_bi, cross(nu_i, dOmega_i))
    Jd = mv(J_i, dOmega_i)
    return scale(-m_i, Qn), sub(mv(Q_bi, Jd), scale(m_i, cross(mu_i, Qn))), Jd


@njit(**JIT)
def f_g_share(Q_bi, m_i, nu_i, mu_i, g, e3_b):
    """Appendage i's gravity f_g (paper eq. fg), rows omega_b and i; e3_b = R^T e3."""
    mg = m_i * g
    return scale(mg, cross(add(mu_i, mv(Q_bi, nu_i)), e3_b)), scale(mg, cross(nu_i, mtv(Q_bi, e3_b)))


@njit(**JIT)
def f_a_share(Q_bi, mu_i, v_b, omega_b, Omega_i, span_sign, r, cw, rho, paper):
    """Wing i's aerodynamic force Q_i F_i [N, body] and root moment M_i [N m, wing frame] (paper eq.
    f_a; docs/model.md §4). 'paper' variant: the wing sees Q_i omega_b + Omega_i, as published."""
    A_w = mtv(Q_bi, add(v_b, cross(omega_b, mu_i)))  # wing-root velocity, wing frame (P applied below)
    omega_w = add(mv(Q_bi, omega_b) if paper else mtv(Q_bi, omega_b), Omega_i)
    F1, F3, M1, M3 = wing_loads(A_w, omega_w, span_sign, r, cw, rho)
    return mv(Q_bi, (F1, 0.0, F3)), (M1, 0.0, M3)


@njit(**JIT)
def appendage(tab, row, body, a):
    """Appendage a (0 = R, 1 = L, 2 = A) at joint-table row ``row``: Q_i (9-tuple), Omega_i, dOmega_i
    (3-tuples), and its constants m_i, J_i, nu_i, mu_i from ``body``."""
    o = 15 * a
    Q = (tab[row, o], tab[row, o + 1], tab[row, o + 2], tab[row, o + 3], tab[row, o + 4],
         tab[row, o + 5], tab[row, o + 6], tab[row, o + 7], tab[row, o + 8])
    w = (tab[row, o + 9], tab[row, o + 10], tab[row, o + 11])
    dw = (tab[row, o + 12], tab[row, o + 13], tab[row, o + 14])
    return (Q, w, dw, body[M_I + a], mat9(body, J_I + 9 * a), vec3(body, NU_I + 3 * a),
            vec3(body, MU_I + 3 * a))


@njit(**JIT)
def reduced_accel(R_wb, x_dot, omega_b, w_I, tab, row, body, r, cw, paper, aero):
    """x_ddot [m/s^2, inertial] and domega_b/dt [rad/s^2, body] of the reduced dynamics (paper
    Prop. 4; docs/model.md §5), as dynamics.reduced_dynamics. R_wb body to world (9-tuple), x_dot
    [m/s], omega_b [rad/s], w_I the wind [m/s, inertial] (3-tuples; the wings see x_dot - w_I,
    docs/model.md §4.4); joints Q_bi, Omega_i, dOmega_i from tab[row]."""
    m, g = body[M_TOTAL], body[GRAV]
    v_b = mtv(R_wb, x_dot)
    v_air_b = mtv(R_wb, sub(x_dot, w_I))
    e3_b = (R_wb[6], R_wb[7], R_wb[8])  # R^T e3: gravity direction, body frame
    sigma = (0.0, 0.0, 0.0)  # sum m_i s_i
    gamma = sigma  # sum m_i (s_i + Q_i nu_i)
    D = mat9(body, J_B)  # J_22 + sum Q_i J_23,i^T
    p_b = mv(D, omega_b)  # omega_b block of J_g xi
    b_x = scale(m * g, e3_b)  # x_dot rows of the right-hand side (f_g of the total mass first)
    b_b = (0.0, 0.0, 0.0)  # omega_b rows plus Q_i times the joint rows ([I, -C], Prop. 4)
    for a in range(3):
        Q, w, dw, m_i, J_i, nu_i, mu_i = appendage(tab, row, body, a)
        ms, mq, D_i = J_g_share(Q, m_i, J_i, nu_i, mu_i)
        sigma = add(sigma, ms)
        gamma = add(gamma, add(ms, mq))
        D = add9(D, D_i)
        pb_i, p_i = J_g_xi_share(Q, m_i, J_i, nu_i, mu_i, v_b, omega_b, w)
        p_b = add(p_b, pb_i)
        L_x, L_b, L_i = L_g_xi_share(Q, m_i, J_i, nu_i, mu_i, v_b, omega_b, w)
        Jd_x, Jd_b, Jd_i = J_g_dOmega_share(Q, m_i, J_i, nu_i, mu_i, dw)
        g_b, g_i = f_g_share(Q, m_i, nu_i, mu_i, g, e3_b)
        # everything of paper eq. EL but J xi1_dot: ad*_xi J xi - L_g xi + f - J_g[:, i] dOmega_i
        b_x = sub(b_x, add(L_x, Jd_x))
        b_b = add(b_b, sub(g_b, add(L_b, Jd_b)))
        r_i = sub(g_i, add(add(cross(w, p_i), L_i), Jd_i))  # ad*: -Omega_i x p_i
        if aero and a < 2:
            QF, M_i = f_a_share(Q, mu_i, v_air_b, omega_b, w, 1.0 - 2.0 * a, r, cw, body[RHO], paper)
            b_x = add(b_x, QF)
            b_b = add(b_b, cross(mu_i, QF))
            r_i = add(r_i, M_i)
        b_b = add(b_b, mv(Q, r_i))
    p_b = add(p_b, cross(sigma, v_b))
    b_b = sub(b_b, cross(omega_b, p_b))  # ad*: -omega_b x p_b
    return schur_solve(R_wb, m, sigma, gamma, D, b_x, b_b)


@njit(**JIT)
def add9(A, B):
    return (A[0] + B[0], A[1] + B[1], A[2] + B[2], A[3] + B[3], A[4] + B[4], A[5] + B[5],
            A[6] + B[6], A[7] + B[7], A[8] + B[8])


@njit(**JIT)
def schur_solve(R_wb, m, sigma, gamma, D, b_x, b_b):
    """Solve [[m I, -hat(sigma)], [hat(gamma), D]] (a_b, domega) = (b_x, b_b) by the Schur complement
    S = D + hat(gamma) hat(sigma) / m of m I (paper Prop. 4); returns (R_wb a_b, domega)."""
    k = 1.0 / m
    gs = dot(gamma, sigma)
    S = (D[0] + k * (sigma[0] * gamma[0] - gs), D[1] + k * sigma[0] * gamma[1],
         D[2] + k * sigma[0] * gamma[2], D[3] + k * sigma[1] * gamma[0],
         D[4] + k * (sigma[1] * gamma[1] - gs), D[5] + k * sigma[1] * gamma[2],
         D[6] + k * sigma[2] * gamma[0], D[7] + k * sigma[2] * gamma[1],
         D[8] + k * (sigma[2] * gamma[2] - gs))
    domega = solve3(S, sub(b_b, scale(k, cross(gamma, b_x))))
    return mv(R_wb, scale(k, add(b_x, cross(sigma, domega)))), domega


# --------------------------------------------------------------------------------------------------
# Joint kinematics (docs/model.md §3, §8): Q_i, Omega_i, dOmega_i at the stage times

WING_FIELDS = tuple(f.name for f in fields(WingStroke))
ABDOMEN_FIELDS = tuple(f.name for f in fields(AbdomenStroke))
#: offsets in a kinematics row: f, beta, right wing, left wing, abdomen (fields in dataclass order)
K_F, K_BETA, K_RIGHT = 0, 1, 2
K_LEFT = K_RIGHT + len(WING_FIELDS)
K_ABDOMEN = K_LEFT + len(WING_FIELDS)
N_KIN = K_ABDOMEN + len(ABDOMEN_FIELDS)
(PHI_M, PHI_K, PHI_0, THETA_M, THETA_C, THETA_0, THETA_A, PSI_M, PSI_A, PSI_0,
 PSI_N) = (WING_FIELDS.index(n) for n in ("phi_m", "phi_K", "phi_0", "theta_m", "theta_C", "theta_0",
                                            "theta_a", "psi_m", "psi_a", "psi_0", "psi_N"))
TH_AM, TH_A0, TH_AA = (ABDOMEN_FIELDS.index(n) for n in ("theta_A_m", "theta_A_0", "theta_A_a"))
N_JOINT = 45  #: floats per joint-table row


def kinematics_rows(kin, B: int) -> np.ndarray:
    """The parameters of FlappingKinematics ``kin`` as rows (B, N_KIN) in the layout above."""
    cols = [kin.f, kin.beta] + [getattr(kin.right, n) for n in WING_FIELDS] \
        + [getattr(kin.left, n) for n in WING_FIELDS] + [getattr(kin.abdomen, n) for n in ABDOMEN_FIELDS]
    if all(np.ndim(c) == 0 for c in cols):  # one kinematics for the whole batch
        return np.tile(np.array(cols, dtype=float), (B, 1))
    return np.stack([np.broadcast_to(np.asarray(c, dtype=float), (B,)) for c in cols], 1)


@njit(**JIT)
def delta_at(knots, d_t0, d_dt, t, p):
    """Delta_p(t) and its rate, piecewise linear, 0 outside the knots (as DeltaSchedule.at, §8)."""
    M = knots.shape[1] - 1
    s = (t - d_t0) / d_dt
    if s < -1e-9 or s > M + 1e-9:
        return 0.0, 0.0
    k = min(max(int(np.floor(s + 1e-9)), 0), M - 1)
    frac = min(max(s - k, 0.0), 1.0)
    lo, hi = knots[p, k], knots[p, k + 1]
    return lo + frac * (hi - lo), (hi - lo) / d_dt


@njit(**JIT)
def stroke_angles(kp, o, w, t, dphi_m, dphi_m_rate, dtheta_0, dtheta_0_rate, dphi_0, dphi_0_rate,
                  dpsi_0, dpsi_0_rate, dpsi_m, dpsi_m_rate):
    """(phi, theta, psi) of one wing with rates and accelerations (paper eqs. phi, theta, psi;
    docs/model.md §3) with Delta offsets (value, rate; §8; their accelerations are 0). kp[o:]: the
    wing's stroke."""
    # S(t) = asin(phi_K cos wt) / asin(phi_K)
    K = kp[o + PHI_K]
    cw_, sw_ = np.cos(w * t), np.sin(w * t)
    u, du, ddu = K * cw_, -K * w * sw_, -K * w * w * cw_
    root = np.sqrt(max(1.0 - u * u, 0.0))
    norm = np.arcsin(K)
    S = np.arcsin(u) / norm
    S_rate = du / root / norm if root > 0.0 else 0.0  # phi_K = 1: turn-around rate taken as 0
    S_acc = (ddu / root + u * du * du / (root * root * root)) / norm if root > 0.0 else 0.0
    amp = kp[o + PHI_M] + dphi_m
    phi = (amp * S + kp[o + PHI_0] + dphi_0, dphi_m_rate * S + amp * S_rate + dphi_0_rate,
           2.0 * dphi_m_rate * S_rate + amp * S_acc)
    C, ta = kp[o + THETA_C], kp[o + THETA_A]
    v = C * np.sin(w * t + ta)
    dv = C * w * np.cos(w * t + ta)
    ddv = -w * w * v
    th = np.tanh(v)
    kk = kp[o + THETA_M] / np.tanh(C)
    sech2 = 1.0 - th * th
    theta = (kk * th + kp[o + THETA_0] + dtheta_0, kk * sech2 * dv + dtheta_0_rate,
             kk * (sech2 * ddv - 2.0 * th * sech2 * dv * dv))
    wn = w * kp[o + PSI_N]
    arg = wn * t + kp[o + PSI_A]
    pm = kp[o + PSI_M] + dpsi_m
    ca, sa = np.cos(arg), np.sin(arg)
    psi = (pm * ca + kp[o + PSI_0] + dpsi_0, dpsi_m_rate * ca - pm * wn * sa + dpsi_0_rate,
           -2.0 * dpsi_m_rate * wn * sa - pm * wn * wn * ca)
    return phi, theta, psi


@njit(**JIT)
def compose_axis(Q, Om, dOm, axis, ang):
    """Q <- Q exp(a hat e_axis) with body rate and acceleration (kinematics.compose_axis_rotations):
    Omega <- E^T Omega + a' e, dOmega <- E^T dOmega - a' e x (E^T Omega) + a'' e."""
    c, s = np.cos(ang[0]), np.sin(ang[0])
    if axis == 0:
        E = (1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
    elif axis == 1:
        E = (c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
    else:
        E = (c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
    e = (1.0 if axis == 0 else 0.0, 1.0 if axis == 1 else 0.0, 1.0 if axis == 2 else 0.0)
    Om_rot = mtv(E, Om)
    dOm = add(sub(mtv(E, dOm), scale(ang[1], cross(e, Om_rot))), scale(ang[2], e))
    return mm(Q, E), add(Om_rot, scale(ang[1], e)), dOm


@njit(**JIT)
def put_joint(out, row, a, Q, Om, dOm):
    o = 15 * a
    for k in range(9):
        out[row, o + k] = Q[k]
    for k in range(3):
        out[row, o + 9 + k] = Om[k]
        out[row, o + 12 + k] = dOm[k]


@njit(**JIT)
def joint_row(kp, knots, d_t0, d_dt, t, out, row, sixth_on_psi_m=False, with_rates=True):
    """Q_R, Q_L, Q_A with Omega_i, dOmega_i at time t into out[row] (kinematics.joint_motion);
    sixth_on_psi_m: the sixth control acts on psi_m (DeltaSchedule.sixth == "psi_m"), else psi_0;
    with_rates: dDelta/dt enters the angles' rates (DeltaSchedule.rates == "with", docs/model.md §3.3)."""
    w = 2.0 * np.pi * kp[K_F]
    phi_ms, phi_ms_r = delta_at(knots, d_t0, d_dt, t, 0)
    theta_0s, theta_0s_r = delta_at(knots, d_t0, d_dt, t, 1)
    phi_mk, phi_mk_r = delta_at(knots, d_t0, d_dt, t, 2)
    phi_0s, phi_0s_r = delta_at(knots, d_t0, d_dt, t, 3)
    theta_0k, theta_0k_r = delta_at(knots, d_t0, d_dt, t, 4)
    psi_k, psi_k_r = delta_at(knots, d_t0, d_dt, t, 5)
    m6 = 1.0 if sixth_on_psi_m else 0.0  # exactly one of psi_0, psi_m gets the sixth (x * 0 = 0)
    if not with_rates:  # the authors' kinematics: Delta without its rates (§3.3)
        phi_ms_r = theta_0s_r = phi_mk_r = phi_0s_r = theta_0k_r = psi_k_r = 0.0
    beta = (kp[K_BETA], 0.0, 0.0)
    eye, z = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0)
    for side in range(2):
        sg = 1.0 - 2.0 * side  # upper sign right wing (§8)
        phi, theta, psi = stroke_angles(kp, K_RIGHT if side == 0 else K_LEFT, w, t,
                                        phi_ms + sg * phi_mk, phi_ms_r + sg * phi_mk_r,
                                        theta_0s + sg * theta_0k, theta_0s_r + sg * theta_0k_r,
                                        phi_0s, phi_0s_r, (1.0 - m6) * sg * psi_k, (1.0 - m6) * sg * psi_k_r,
                                        m6 * sg * psi_k, m6 * sg * psi_k_r)
        # Q_R = exp(beta e2^) exp(phi e1^) exp(-psi e3^) exp(theta e2^); left: -phi, +psi (§3)
        Q, Om, dOm = compose_axis(eye, z, z, 1, beta)
        Q, Om, dOm = compose_axis(Q, Om, dOm, 0, (sg * phi[0], sg * phi[1], sg * phi[2]))
        Q, Om, dOm = compose_axis(Q, Om, dOm, 2, (-sg * psi[0], -sg * psi[1], -sg * psi[2]))
        Q, Om, dOm = compose_axis(Q, Om, dOm, 1, theta)
        put_joint(out, row, side, Q, Om, dOm)
    arg = w * t + kp[K_ABDOMEN + TH_AA]
    am = kp[K_ABDOMEN + TH_AM]
    th_A = (am * np.cos(arg) + kp[K_ABDOMEN + TH_A0], -am * w * np.sin(arg), -am * w * w * np.cos(arg))
    Q, Om, dOm = compose_axis(eye, z, z, 1, th_A)  # Q_A = exp(theta_A e2^)
    put_joint(out, row, 2, Q, Om, dOm)


@njit(**JIT)
def _joint_rows_of(u, kp, knots, d_t0, d_dt, t0, h, k0, n, c, out, sixth_m, rates):
    """Rows of kinematics group u: steps k0..k0+n-1, every stage c_i, at t0 + (k + c_i) h."""
    s = c.shape[0]
    for k in range(n):
        for i in range(s):
            joint_row(kp[u], knots[u], d_t0[u], d_dt[u], t0[u] + ((k0 + k) + c[i]) * h[u], out,
                      (u * n + k) * s + i, sixth_m, rates)


@njit(**JIT)
def joint_table_serial(kp, knots, d_t0, d_dt, t0, h, k0, n, c, out, sixth_m, rates):
    """The joint table (U * n * s, N_JOINT) of U kinematics groups, one thread; sixth_m: the sixth
    control acts on psi_m, rates: dDelta/dt enters the joint motion (each for the whole batch)."""
    for u in range(kp.shape[0]):
        _joint_rows_of(u, kp, knots, d_t0, d_dt, t0, h, k0, n, c, out, sixth_m, rates)


@njit(parallel=True, **JIT)
def joint_table_parallel(kp, knots, d_t0, d_dt, t0, h, k0, n, c, out, sixth_m, rates):
    """As joint_table_serial, groups spread over the threads."""
    for u in prange(kp.shape[0]):
        _joint_rows_of(u, kp, knots, d_t0, d_dt, t0, h, k0, n, c, out, sixth_m, rates)


# --------------------------------------------------------------------------------------------------
# Crouch-Grossman rollout (docs/model.md §6)


@njit(**JIT)
def _rollout_one(b, group, tab, wgroup, wind, k0, n, h, body, r, cw, paper, aero, A, bw, max_speed,
                 max_rate, out_x, out_R, out_xd, out_Om, n_valid, scratch):
    """Trajectory b, steps k0..k0+n-1 from row k0 of out_*: CG4 as integrator.step, stopping at the
    first state outside the envelope. scratch (4, s, 3): stage derivatives, allocated by the caller.
    wind (W, n s, 3): the wind at each stage time of wind group wgroup[b] (W = 0: still air)."""
    s = A.shape[0]
    hb = h[b]
    base = group[b] * n * s
    windy = wind.shape[0] > 0
    wg = wgroup[b] if windy else 0
    w_I = (0.0, 0.0, 0.0)
    x = (out_x[b, k0, 0], out_x[b, k0, 1], out_x[b, k0, 2])
    x_dot = (out_xd[b, k0, 0], out_xd[b, k0, 1], out_xd[b, k0, 2])
    omega_b = (out_Om[b, k0, 0], out_Om[b, k0, 1], out_Om[b, k0, 2])
    Rr = out_R[b, k0]
    R_wb = (Rr[0, 0], Rr[0, 1], Rr[0, 2], Rr[1, 0], Rr[1, 1], Rr[1, 2], Rr[2, 0], Rr[2, 1], Rr[2, 2])
    # stage derivatives: dx = x_dot, dv = x_ddot, dw = domega_b, ws = omega_b (rotation of R_wb)
    dx, dv, dw, ws = scratch[0], scratch[1], scratch[2], scratch[3]
    for k in range(n):
        for i in range(s):
            x_s, x_dot_s, omega_s, R_s = x, x_dot, omega_b, R_wb
            for j in range(i):
                aij = hb * A[i, j]
                if A[i, j] != 0.0:
                    x_s = axpy(aij, vec3(dx[j], 0), x_s)
                    x_dot_s = axpy(aij, vec3(dv[j], 0), x_dot_s)
                    omega_s = axpy(aij, vec3(dw[j], 0), omega_s)
                    R_s = mm(R_s, exp_so3(scale(aij, vec3(ws[j], 0))))
            if windy:
                w_I = vec3(wind[wg, k * s + i], 0)
            x_ddot, domega = reduced_accel(R_s, x_dot_s, omega_s, w_I, tab, base + k * s + i, body, r, cw,
                                           paper, aero)
            for q in range(3):
                dx[i, q] = x_dot_s[q]
                dv[i, q] = x_ddot[q]
                dw[i, q] = domega[q]
                ws[i, q] = omega_s[q]
        for i in range(s):
            hbi = hb * bw[i]
            x = axpy(hbi, vec3(dx[i], 0), x)
            x_dot = axpy(hbi, vec3(dv[i], 0), x_dot)
            omega_b = axpy(hbi, vec3(dw[i], 0), omega_b)
        for i in range(s):  # R <- R exp(h b_1 hat w_1) ... exp(h b_s hat w_s) (docs/model.md §6)
            R_wb = mm(R_wb, exp_so3(scale(hb * bw[i], vec3(ws[i], 0))))
        speed = math.sqrt(dot(x_dot, x_dot))
        rate = math.sqrt(dot(omega_b, omega_b))
        finite = math.isfinite(speed) and math.isfinite(rate) and math.isfinite(x[0]) \
            and math.isfinite(x[1]) and math.isfinite(x[2])
        for q in range(9):
            finite = finite and math.isfinite(R_wb[q])
        if not finite or speed > max_speed or rate > max_rate:
            return
        row = k0 + k + 1
        for q in range(3):
            out_x[b, row, q] = x[q]
            out_xd[b, row, q] = x_dot[q]
            out_Om[b, row, q] = omega_b[q]
            for p in range(3):
                out_R[b, row, q, p] = R_wb[3 * q + p]
        n_valid[b] = row + 1


@njit(**JIT)
def rollout_serial(group, tab, wgroup, wind, k0, n, h, body, r, cw, paper, aero, A, bw, max_speed, max_rate,
                   out_x, out_R, out_xd, out_Om, n_valid):
    """Steps k0..k0+n-1 of every trajectory whose rows so far are all valid, one thread."""
    scratch = np.empty((4, A.shape[0], 3))
    for b in range(group.shape[0]):
        if n_valid[b] == k0 + 1:
            _rollout_one(b, group, tab, wgroup, wind, k0, n, h, body, r, cw, paper, aero, A, bw, max_speed,
                         max_rate, out_x, out_R, out_xd, out_Om, n_valid, scratch)


@njit(parallel=True, **JIT)
def rollout_parallel(group, tab, wgroup, wind, k0, n, h, body, r, cw, paper, aero, A, bw, max_speed, max_rate,
                     out_x, out_R, out_xd, out_Om, n_valid):
    """As rollout_serial, trajectories spread over the threads (scratch per trajectory)."""
    for b in prange(group.shape[0]):
        if n_valid[b] == k0 + 1:
            scratch = np.empty((4, A.shape[0], 3))
            _rollout_one(b, group, tab, wgroup, wind, k0, n, h, body, r, cw, paper, aero, A, bw, max_speed,
                         max_rate, out_x, out_R, out_xd, out_Om, n_valid, scratch)


# --------------------------------------------------------------------------------------------------
# Diagnostics at the stored rows (paper Prop. 4's second block row; docs/model.md §5): what
# simulate(..., diagnostics=True) reports beside the state


@njit(**JIT)
def diagnostics_row(R_wb, x_dot, omega_b, w_I, tab, row, body, r, cw, paper, aero, tau, F, M, P):
    """Joint torques, wing loads and joint powers at one state, as dynamics.reduced_dynamics(...,
    with_torques=True): writes tau (3, 3) [N m, body frame] of R, L, A; F, M (2, 3) [N, N m] in the
    wing frames of R, L; P (3,) [W]. The joints' rows of paper eq. EL give f_tau2,i = (J_g xi_dot)_i -
    rhs_i, tau_i = Q_i f_tau2,i, with (J_g xi_dot)_i = J_i Q_i^T domega_b + m_i nu_i x Q_i^T (a_b -
    mu_i x domega_b) (paper eq. Jg, a_b = R^T x_ddot) and rhs_i as in reduced_accel; w_I the wind."""
    x_ddot, domega = reduced_accel(R_wb, x_dot, omega_b, w_I, tab, row, body, r, cw, paper, aero)
    g = body[GRAV]
    v_b, a_b = mtv(R_wb, x_dot), mtv(R_wb, x_ddot)
    v_air_b = mtv(R_wb, sub(x_dot, w_I))
    e3_b = (R_wb[6], R_wb[7], R_wb[8])
    for a in range(3):
        Q, w, dw, m_i, J_i, nu_i, mu_i = appendage(tab, row, body, a)
        _, p_i = J_g_xi_share(Q, m_i, J_i, nu_i, mu_i, v_b, omega_b, w)
        _, _, L_i = L_g_xi_share(Q, m_i, J_i, nu_i, mu_i, v_b, omega_b, w)
        _, _, Jd_i = J_g_dOmega_share(Q, m_i, J_i, nu_i, mu_i, dw)
        _, g_i = f_g_share(Q, m_i, nu_i, mu_i, g, e3_b)
        rhs_i = sub(g_i, add(add(cross(w, p_i), L_i), Jd_i))
        if aero and a < 2:
            QF, M_i = f_a_share(Q, mu_i, v_air_b, omega_b, w, 1.0 - 2.0 * a, r, cw, body[RHO], paper)
            rhs_i = add(rhs_i, M_i)
            F_i = mtv(Q, QF)
            for q in range(3):
                F[a, q] = F_i[q]
                M[a, q] = M_i[q]
        elif a < 2:
            for q in range(3):
                F[a, q] = 0.0
                M[a, q] = 0.0
        J_xi_dot = add(mv(J_i, mtv(Q, domega)), scale(m_i, cross(nu_i, mtv(Q, sub(a_b, cross(mu_i, domega))))))
        tau_i = mv(Q, sub(J_xi_dot, rhs_i))
        for q in range(3):
            tau[a, q] = tau_i[q]
        P[a] = dot(tau_i, mv(Q, w))  # P_i = tau_i . (Q_i Omega_i) (paper §4.4)


@njit(**JIT)
def diagnostics_rows(group, tab, wgroup, wind, k0, n, body, r, cw, paper, aero, out_R, out_xd, out_Om, n_valid,
                     tau, F, M, P, Q):
    """Rows k0..k0+n-1 of every trajectory, those before n_valid only (the others keep their NaN):
    tau (B, N, 3, 3), F, M (B, N, 2, 3), P (B, N, 3) as diagnostics_row, and Q (B, N, 3, 3, 3)
    from the joint table tab (one row per group and step: stage c = 0); wind (W, n, 3) at those rows
    per wind group wgroup[b] (W = 0: still air)."""
    windy = wind.shape[0] > 0
    for b in range(group.shape[0]):
        for k in range(n):
            i = k0 + k
            if i >= n_valid[b]:
                break
            row = group[b] * n + k
            Rr = out_R[b, i]
            R_wb = (Rr[0, 0], Rr[0, 1], Rr[0, 2], Rr[1, 0], Rr[1, 1], Rr[1, 2], Rr[2, 0], Rr[2, 1], Rr[2, 2])
            w_I = vec3(wind[wgroup[b], k], 0) if windy else (0.0, 0.0, 0.0)
            diagnostics_row(R_wb, vec3(out_xd[b, i], 0), vec3(out_Om[b, i], 0), w_I, tab, row, body, r, cw, paper,
                            aero, tau[b, i], F[b, i], M[b, i], P[b, i])
            for a in range(3):
                for q in range(9):
                    Q[b, i, a, q // 3, q % 3] = tab[row, 15 * a + q]


# --------------------------------------------------------------------------------------------------
# Driver: what simulate() calls

TABLE_ROWS = 1 << 16  #: joint-table rows per chunk (~23 MB): bounds memory for long or wide runs


def _groups(kin, delta, t0, h, B: int):
    """Kinematics rows, Delta knots and timing per distinct trajectory setup, and each
    trajectory's group: trajectories with the same kinematics, Delta and times share a table."""
    kp = kinematics_rows(kin, B)
    if delta is None:
        knots = np.zeros((B, N_DELTA, 2))
        d_t0, d_dt = np.zeros(B), np.ones(B)
    else:
        knots = np.ascontiguousarray(delta.knots, dtype=float)
        d_t0 = np.broadcast_to(np.asarray(delta.t0_s, dtype=float), (B,)).copy()
        d_dt = np.broadcast_to(np.asarray(delta.dt_s, dtype=float), (B,)).copy()
    if B == 1:
        return kp, knots, d_t0, d_dt, t0, h, np.zeros(1, dtype=np.int64)
    key = np.concatenate([kp, knots.reshape(B, -1), np.stack([d_t0, d_dt, t0, h], 1)], 1)
    _, first, group = np.unique(key, axis=0, return_index=True, return_inverse=True)
    c = np.ascontiguousarray
    return (c(kp[first]), c(knots[first]), c(d_t0[first]), c(d_dt[first]), c(t0[first]),
            c(h[first]), c(group.reshape(-1), dtype=np.int64))


class _Inputs(NamedTuple):
    """What rollout and diagnostics pass to the kernels (in this order, as they unpack it)."""

    kp: np.ndarray  #: kinematics rows per group (_groups), with knots, d_t0, d_dt, t0_g, h_g
    knots: np.ndarray
    d_t0: np.ndarray
    d_dt: np.ndarray
    t0_g: np.ndarray
    h_g: np.ndarray
    group: np.ndarray  #: each trajectory's group
    sixth_m: bool  #: the sixth control acts on psi_m (for the whole batch)
    rates: bool  #: dDelta/dt enters the joint motion
    joint_table: object  #: joint_table_parallel or joint_table_serial
    body: np.ndarray  #: body_constants
    r: np.ndarray  #: span stations and chord weights
    cw: np.ndarray
    paper: bool  #: the paper's aerodynamic variant
    aero: bool  #: aerodynamics on


def _inputs(model, kin, delta, t0, h, B: int) -> _Inputs:
    """The kernels' inputs for B trajectories: the groups (_groups), the batch's Delta choices, the
    joint-table kernel, and the model's constants."""
    kp, knots, d_t0, d_dt, t0_g, h_g, group = _groups(kin, delta, t0, h, B)
    sixth_m = delta is not None and delta.sixth == "psi_m"  # one choice per DeltaSchedule (batch)
    rates = delta is None or delta.rates == "with"
    # The compiled variant depends on the batch only, never on the thread count, so that a result is
    # the same bits on any number of cores (fastmath's reassociation compiles the two differently).
    joint_table = joint_table_parallel if kp.shape[0] > 1 else joint_table_serial
    r, cw = np.ascontiguousarray(model.quad.r), np.ascontiguousarray(model.quad.cw)
    return _Inputs(kp, knots, d_t0, d_dt, t0_g, h_g, group, sixth_m, rates, joint_table, body_constants(model.params),
                   r, cw, model.aero.variant == "paper", bool(model.aero.enabled))


def _wind_groups(winds, t0: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, list]:
    """Each trajectory's wind group (B,) and the groups' (Wind, t0 [s], h [s]): trajectories with the same
    wind, start and step share a wind table. winds None (still air): no group."""
    wgroup = np.zeros(h.shape[0], dtype=np.int64)
    if winds is None:
        return wgroup, []
    keys: dict = {}
    for b, key in enumerate(zip(winds, t0.tolist(), h.tolist())):
        wgroup[b] = keys.setdefault(key, len(keys))
    return wgroup, list(keys)


def wind_table(keys: list, k0: int, n: int, c: np.ndarray) -> np.ndarray:
    """w_I (W, n s, 3) [m/s] of each wind group at the stage times t0 + (k + c_i) h of steps k0..k0+n-1
    (as integrator.step evaluates them: (t0 + k h) + c_i h); W = 0 rows for still air."""
    out = np.empty((len(keys), n * c.size, 3))
    steps = np.arange(k0, k0 + n, dtype=float)
    for j, (wind, t0, h) in enumerate(keys):
        out[j] = wind.velocity_grid(t0 + steps * h, c * h)  # = wind.velocity((t0 + k h) + c_i h), to rounding
    return out


def rollout(model, kin, h, t0, n_steps, delta, envelope, out, n_valid, winds=None) -> None:
    """Integrate every trajectory whose row 0 is valid over n_steps, writing rows 1.. of ``out``
    (x, R, x_dot, Omega, each (B, n_steps + 1, ...)) and counting valid rows in ``n_valid``. winds:
    one model.wind.Wind per trajectory, or None (still air)."""
    B = h.shape[0]
    tab_ = model.tableau
    s = tab_.c.size
    (kp, knots, d_t0, d_dt, t0_g, h_g, group, sixth_m, rates, joint_table, body, r, cw, paper,
     aero) = _inputs(model, kin, delta, t0, h, B)
    U = kp.shape[0]
    wgroup, wkeys = _wind_groups(winds, t0, h)
    A, bw, c = (np.ascontiguousarray(a, dtype=float) for a in (tab_.a, tab_.b, tab_.c))
    chunk = max(1, min(n_steps, TABLE_ROWS // (max(U, len(wkeys)) * s)))
    table = np.empty((U * chunk * s, N_JOINT))
    args = (body, r, cw, paper, aero, A, bw, envelope.max_speed, envelope.max_rate, out["x"], out["R"],
            out["x_dot"], out["Omega"], n_valid)
    _load_in_order(kp, knots, d_t0, d_dt, t0_g, h_g, c, table, sixth_m, rates, group, h, args)
    done = 0
    while done < n_steps:
        n = min(chunk, n_steps - done)
        alive = int(np.count_nonzero(n_valid == done + 1))
        if alive == 0:
            break
        joint_table(kp, knots, d_t0, d_dt, t0_g, h_g, done, n, c, table, sixth_m, rates)
        step = rollout_parallel if alive > 1 else rollout_serial
        step(group, table, wgroup, wind_table(wkeys, done, n, c), done, n, h, *args)
        done += n


def diagnostics(model, kin, h, t0, delta, out, n_valid, winds=None) -> dict[str, np.ndarray]:
    """Joint torques, powers, wing loads and joint attitudes at the valid rows of a rollout's ``out``
    (x, R, x_dot, Omega, each (B, N, ...); n_valid (B,)): tau (B, N, 3, 3), power (B, N, 3), F, M
    (B, N, 2, 3), Q (B, N, 3, 3, 3), NaN at the rows past n_valid. Called after ``rollout`` on the same
    arguments (which loaded the joint-table kernels in their order: _load_in_order)."""
    B, N = out["x"].shape[:2]
    (kp, knots, d_t0, d_dt, t0_g, h_g, group, sixth_m, rates, joint_table, body, r, cw, paper,
     aero) = _inputs(model, kin, delta, t0, h, B)
    U = kp.shape[0]
    wgroup, wkeys = _wind_groups(winds, t0, h)
    c = np.zeros(1)  # the stored rows themselves: one "stage" at c = 0
    res = {"tau": np.full((B, N, 3, 3), np.nan), "F": np.full((B, N, 2, 3), np.nan),
           "M": np.full((B, N, 2, 3), np.nan), "power": np.full((B, N, 3), np.nan),
           "Q": np.full((B, N, 3, 3, 3), np.nan)}
    chunk = max(1, min(N, TABLE_ROWS // max(U, len(wkeys))))
    table = np.empty((U * chunk, N_JOINT))
    for k0 in range(0, int(n_valid.max(initial=0)), chunk):
        n = min(chunk, N - k0)
        joint_table(kp, knots, d_t0, d_dt, t0_g, h_g, k0, n, c, table, sixth_m, rates)
        diagnostics_rows(group, table, wgroup, wind_table(wkeys, k0, n, c), k0, n, body, r, cw, paper, aero,
                         out["R"], out["x_dot"], out["Omega"], n_valid, res["tau"], res["F"], res["M"], res["power"],
                         res["Q"])
    return res


_LOADED: set = set()  #: the argument types whose kernels this process has loaded (_load_in_order)
_LOADED_CHEAP: set = set()  #: the same, by _cheap_key (what numba's typeof of each argument depends on)


def _cheap_key(values) -> tuple | None:
    """A key equal for two argument lists only if numba types them alike (an array by dtype, ndim, layout
    flags, writeability and alignment; a Python float, bool or int64-sized int by its type), or None for any
    other argument (then typeof decides). numba's typeof costs ~30 us an argument, ~1 ms a rollout call."""
    out = []
    for a in values:
        if isinstance(a, np.ndarray):
            f = a.flags
            out.append((a.dtype, a.ndim, f.c_contiguous, f.f_contiguous, f.writeable, f.aligned))
        elif type(a) in (float, bool) or (type(a) is int and -2**63 <= a < 2**63):
            out.append(type(a))
        else:
            return None
    return tuple(out)


def _load_in_order(kp, knots, d_t0, d_dt, t0_g, h_g, c, table, sixth_m, rates, group, h, args) -> None:
    """Load the four kernels for these argument types in one fixed order (parallel, then serial), by
    calling each for zero steps, before the first real call. numba links a cached kernel's callees by
    name, the serial and parallel variants have callees of the same names whose machine code differs
    (fastmath compiles them in their callers' contexts), and the variant loaded first in a process
    supplies them to the other: measured, the same period flown from the same state with the same
    command gave other last bits (~1e-15) in a process that had flown a batch before. With the order
    fixed, every process runs the same code."""
    values = (kp, knots, d_t0, d_dt, t0_g, h_g, c, table, sixth_m, rates, group, h, *args)
    cheap = _cheap_key(values)
    if cheap is not None and cheap in _LOADED_CHEAP:
        return
    key = tuple(typeof(a) for a in values)
    if cheap is not None:
        _LOADED_CHEAP.add(cheap)
    if key in _LOADED:
        return
    no_wind = np.zeros((0, 1, 3))
    for table_kernel, step in ((joint_table_parallel, rollout_parallel), (joint_table_serial, rollout_serial)):
        table_kernel(kp, knots, d_t0, d_dt, t0_g, h_g, 0, 0, c, table, sixth_m, rates)
        step(group, table, group, no_wind, 0, 0, h, *args)
    _LOADED.add(key)


def _drop_stale_cache() -> None:
    """numba keys a cached function to its own source file only, but fast.py's functions inline
    formulas.py's, formulas.py's compiled here inline fast.py's primitives, and both freeze the
    kinematics field order: when any of these changes, cache entries of the other file are stale.
    Record what the cache was built with beside it and drop both files' entries if it differs."""
    built_with = Path(__file__).read_bytes() + Path(formulas.__file__).read_bytes() \
        + repr((WING_FIELDS, ABDOMEN_FIELDS)).encode()
    stamp = hashlib.sha256(built_with).hexdigest()
    try:
        cache_dir = Path(rollout_serial._cache._cache_path)  # numba internal: guarded
        mark = cache_dir / "fast.built-with.sha256"
        if mark.is_file() and mark.read_text() == stamp:
            return
        for pattern in ("fast.*.nb[ic]", "formulas.*.nb[ic]"):
            for f in cache_dir.glob(pattern):
                f.unlink(missing_ok=True)
        cache_dir.mkdir(parents=True, exist_ok=True)
        mark.write_text(stamp)
    except (AttributeError, OSError):
        pass  # no cache directory we can use: numba compiles in memory


_drop_stale_cache()
