"""Compiled (numba) rollout of the reduced dynamics: the hot path of ``simulate``.

A line-by-line port of ``dynamics.reduced_dynamics`` + ``aerodynamics.wing_loads`` +
``integrator.step`` for one trajectory at a time, looping over the batch. The joint motion
(state-independent) is precomputed by ``kinematics.joint_motion`` in numpy and passed in.
The numpy modules stay the reference: test_fast.py checks that both give the same trajectories.
"""
from __future__ import annotations

import numpy as np
from numba import njit, prange


@njit(cache=True, inline="always")
def _hat(v):
    out = np.zeros((3, 3))
    out[0, 1] = -v[2]
    out[0, 2] = v[1]
    out[1, 0] = v[2]
    out[1, 2] = -v[0]
    out[2, 0] = -v[1]
    out[2, 1] = v[0]
    return out


@njit(cache=True, inline="always")
def _cross(a, b):
    out = np.empty(3)
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]
    return out


@njit(cache=True, inline="always")
def _mm(A, B):
    """A @ B for small matrices without BLAS call overhead."""
    n, k, m = A.shape[0], A.shape[1], B.shape[1]
    out = np.zeros((n, m))
    for i in range(n):
        for j in range(m):
            acc = 0.0
            for l in range(k):
                acc += A[i, l] * B[l, j]
            out[i, j] = acc
    return out


@njit(cache=True, inline="always")
def _mv(A, v):
    """A @ v."""
    out = np.zeros(A.shape[0])
    for i in range(A.shape[0]):
        acc = 0.0
        for l in range(A.shape[1]):
            acc += A[i, l] * v[l]
        out[i] = acc
    return out


@njit(cache=True, inline="always")
def _mtv(A, v):
    """A.T @ v."""
    out = np.zeros(A.shape[1])
    for i in range(A.shape[1]):
        acc = 0.0
        for l in range(A.shape[0]):
            acc += A[l, i] * v[l]
        out[i] = acc
    return out


@njit(cache=True)
def _expm(v):
    """Rodrigues, as lie.expm_so3."""
    a2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    if a2 < 1e-8:
        s = 1.0 - a2 / 6.0 + a2 * a2 / 120.0
        c = 0.5 - a2 / 24.0 + a2 * a2 / 720.0
    else:
        a = np.sqrt(a2)
        s = np.sin(a) / a
        c = (1.0 - np.cos(a)) / a2
    K = _hat(v)
    return np.eye(3) + s * K + c * _mm(K, K)


@njit(cache=True)
def _wing_loads(R, x_dot, Om, Q, Om_i, mu_i, rho, r, cw, paper):
    """aerodynamics.wing_loads for one trajectory: F, M (2, 3) in the wing frames."""
    F = np.zeros((2, 3))
    M = np.zeros((2, 3))
    v_body = _mtv(R, x_dot)
    d2r = np.pi / 180.0
    for w in range(2):
        sign = 1.0 if w == 0 else -1.0
        Qw = np.ascontiguousarray(Q[w])
        A = _mtv(Qw, v_body + _cross(Om, mu_i[w]))
        if paper:
            omega = _mv(Qw, Om) + Om_i[w]
        else:
            omega = _mtv(Qw, Om) + Om_i[w]
        for k in range(r.shape[0]):
            sr = sign * r[k]
            U1 = A[0] - sr * omega[2]
            U3 = A[2] + sr * omega[0]
            u = np.sqrt(U1 * U1 + U3 * U3)
            if u == 0.0:
                continue
            ratio = min(abs(U1) / u, 1.0)
            alpha_deg = np.arccos(ratio) / d2r
            CL = 0.225 + 1.58 * np.sin((2.13 * alpha_deg - 7.2) * d2r)
            CD = 1.92 - 1.55 * np.cos((2.04 * alpha_deg - 9.82) * d2r)
            q = 0.5 * rho * u * cw[k]
            sgn = np.sign(U1 * U3)
            lift = CL * sgn * q
            drag = CD * q
            dF1 = lift * U3 - drag * U1
            dF3 = -lift * U1 - drag * U3
            F[w, 0] += dF1
            F[w, 2] += dF3
            M[w, 0] += sr * dF3
            M[w, 2] -= sr * dF1
    return F, M


@njit(cache=True)
def reduced_accel(R, x_dot, Om, Q, Om_i, dOm_i, m_B, m_i, m, g, rho, J_B, J_i, nu_i, mu_i,
                  r, cw, paper, aero):
    """dynamics.reduced_dynamics for one trajectory: x_ddot (3), Omega_dot (3)."""
    J = np.zeros((15, 15))
    K = np.zeros((15, 15))
    f = np.zeros(15)
    xi = np.zeros(15)
    xi[0:3] = x_dot
    xi[3:6] = Om
    u = _mtv(R, x_dot)
    u_hat = _hat(u)
    Om_hat = _hat(Om)
    Rt_e3 = R[2, :].copy()
    for i in range(3):
        xi[6 + 3 * i:9 + 3 * i] = Om_i[i]
    for i in range(3):
        mi = m_i[i]
        Qi = np.ascontiguousarray(Q[i])
        Qt = Qi.T.copy()
        Ji = np.ascontiguousarray(J_i[i])
        nu = nu_i[i]
        mu = mu_i[i]
        nu_hat = _hat(nu)
        mu_hat = _hat(mu)
        q = _mv(Qi, nu)
        q_hat = _hat(q)
        s = mu + q
        s_hat = _hat(s)
        c = slice(6 + 3 * i, 9 + 3 * i)
        oi = Om_i[i]
        # J_g blocks (paper eq. Jg)
        J12 = -mi * _mm(R, s_hat)
        Q_nu_hat = _mm(Qi, nu_hat)
        J13 = -mi * _mm(R, Q_nu_hat)
        mu_hat_T = mu_hat.T.copy()
        QJ = _mm(Qi, Ji)
        J22 = mi * (_mm(mu_hat_T, mu_hat) + _mm(mu_hat_T, q_hat) + _mm(q_hat.T.copy(), mu_hat)) + _mm(QJ, Qt)
        J23 = QJ + mi * _mm(mu_hat_T, Q_nu_hat)
        J[0:3, 3:6] += J12
        J[3:6, 0:3] += J12.T
        J[3:6, 3:6] += J22
        J[0:3, c] = J13
        J[c, 0:3] = J13.T
        J[3:6, c] = J23
        J[c, 3:6] = J23.T
        J[c, c] = Ji
        # K_g blocks (paper eq. Kg)
        nu_x_oi = _cross(nu, oi)
        Qt_Om = _mv(Qt, Om)
        a_vec = _cross(Om, s) + _mv(Qi, _cross(oi, nu))
        K[0:3, 3:6] += -mi * _mm(R, _hat(a_vec))
        K[0:3, c] = mi * _mm(R, -_mm(Om_hat, Q_nu_hat) + _mm(Qi, _hat(nu_x_oi)))
        K[3:6, 3:6] += mi * _mm(s_hat, u_hat)
        K[3:6, c] = (mi * _mm(u_hat, Q_nu_hat) - _mm(Qi, _hat(_mv(Ji, Qt_Om))) + _mm(QJ, _hat(Qt_Om))
                     - mi * _mm(_mm(mu_hat, Om_hat), Q_nu_hat) - mi * _mm(_hat(_cross(mu, Om)), Q_nu_hat)
                     - _mm(Qi, _hat(_mv(Ji, oi))) + mi * _mm(_mm(mu_hat, Qi), _hat(nu_x_oi)))
        K[c, 3:6] = mi * _mm(_mm(nu_hat, Qt), u_hat)
        K[c, c] = (mi * _mm(nu_hat, _hat(_mv(Qt, u))) + _mm(Ji, _hat(Qt_Om))
                   - mi * _mm(nu_hat, _hat(_mv(Qt, _cross(mu, Om)))))
        # gravity (paper eq. fg)
        f[3:6] += mi * g * _cross(s, Rt_e3)
        f[c] = mi * g * _cross(nu, _mv(Qt, Rt_e3))
    for k in range(3):
        J[k, k] += m
    J[3:6, 3:6] += J_B
    f[2] += m * g
    if aero:
        F, Mw = _wing_loads(R, x_dot, Om, Q, Om_i, mu_i, rho, r, cw, paper)
        for w in range(2):
            QF = _mv(np.ascontiguousarray(Q[w]), F[w])
            f[0:3] += _mv(R, QF)
            f[3:6] += _cross(mu_i[w], QF)
            f[6 + 3 * w:9 + 3 * w] += Mw[w]
    L = K - 0.5 * K.T
    p = _mv(J, xi)
    rhs = -_mv(L, xi) + f
    for k in range(1, 5):
        rhs[3 * k:3 * k + 3] -= _cross(xi[3 * k:3 * k + 3], p[3 * k:3 * k + 3])  # ad*
    for i in range(3):
        rhs -= _mv(J[:, 6 + 3 * i:9 + 3 * i], dOm_i[i])
    # [I, -C] eliminates the joint torques (paper Prop. 4)
    A = J[0:6, 0:6].copy()
    b = rhs[0:6].copy()
    for i in range(3):
        Qi = np.ascontiguousarray(Q[i])
        A[3:6, :] += _mm(Qi, J[6 + 3 * i:9 + 3 * i, 0:6])
        b[3:6] += _mv(Qi, rhs[6 + 3 * i:9 + 3 * i])
    xi1 = np.linalg.solve(A, b)
    return xi1[0:3], xi1[3:6]


@njit(cache=True)
def _rollout_one(bb, x, R, x_dot, Om, h, Q, Om_i, dOm_i, m_B, m_i, m, g, rho, J_B, J_i, nu_i, mu_i,
                 r, cw, paper, aero, a, b, max_speed, max_rate, out_x, out_R, out_xd, out_Om, n_valid):
    """Trajectory bb of ``rollout``: CG steps as integrator.step, stopping outside the envelope."""
    n, s = Q.shape[1], Q.shape[2]
    xb, Rb, vb, wb = x[bb].copy(), R[bb].copy(), x_dot[bb].copy(), Om[bb].copy()
    hb = h[bb]
    for k in range(n):
        dx = np.zeros((s, 3))
        dv = np.zeros((s, 3))
        dw = np.zeros((s, 3))
        ws = np.zeros((s, 3))
        for i in range(s):
            xi_, vi, wi = xb.copy(), vb.copy(), wb.copy()
            Ri = Rb.copy()
            for j in range(i):
                if a[i, j] != 0.0:
                    xi_ += hb * a[i, j] * dx[j]
                    vi += hb * a[i, j] * dv[j]
                    wi += hb * a[i, j] * dw[j]
                    Ri = _mm(Ri, _expm(hb * a[i, j] * ws[j]))
            acc, alpha = reduced_accel(Ri, vi, wi, Q[bb, k, i], Om_i[bb, k, i], dOm_i[bb, k, i],
                                       m_B, m_i, m, g, rho, J_B, J_i, nu_i, mu_i, r, cw, paper, aero)
            dx[i] = vi
            dv[i] = acc
            dw[i] = alpha
            ws[i] = wi
        for i in range(s):
            xb += hb * b[i] * dx[i]
            vb += hb * b[i] * dv[i]
            wb += hb * b[i] * dw[i]
        for i in range(s):
            Rb = _mm(Rb, _expm(hb * b[i] * ws[i]))
        speed = np.sqrt(np.sum(vb * vb))
        rate = np.sqrt(np.sum(wb * wb))
        finite = np.all(np.isfinite(xb)) and np.all(np.isfinite(Rb)) and np.isfinite(speed) \
            and np.isfinite(rate)
        if not finite or speed > max_speed or rate > max_rate:
            return
        out_x[bb, k + 1] = xb
        out_R[bb, k + 1] = Rb
        out_xd[bb, k + 1] = vb
        out_Om[bb, k + 1] = wb
        n_valid[bb] = k + 2


@njit(cache=True, parallel=True)
def rollout(x, R, x_dot, Om, h, Q, Om_i, dOm_i, m_B, m_i, m, g, rho, J_B, J_i, nu_i, mu_i,
            r, cw, paper, aero, a, b, max_speed, max_rate, out_x, out_R, out_xd, out_Om, n_valid):
    """Integrate B trajectories over n steps, in parallel over the batch; joints Q (B, n, s, 3, 3, 3)
    etc. at every stage. Writes rows 1..n of out_* (row 0, the initial state, is the caller's) and
    counts valid rows in n_valid (a trajectory stops at its first row outside the envelope;
    n_valid = 0 on entry skips it)."""
    for bb in prange(Q.shape[0]):
        if n_valid[bb] > 0:
            _rollout_one(bb, x, R, x_dot, Om, h, Q, Om_i, dOm_i, m_B, m_i, m, g, rho, J_B, J_i, nu_i,
                         mu_i, r, cw, paper, aero, a, b, max_speed, max_rate, out_x, out_R, out_xd,
                         out_Om, n_valid)
