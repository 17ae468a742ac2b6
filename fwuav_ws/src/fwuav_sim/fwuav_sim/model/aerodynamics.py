"""Quasi-steady blade-element aerodynamics of the wings (docs/model.md §4; paper eq. f_a cites it).

Both wings are evaluated in one array expression: axes (B, wing, station, component), wing 0 the
right and 1 the left. The abdomen produces no aerodynamic force.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .formulas import drag_coefficient, lift_coefficient  # one definition, also compiled (fast.py)
from .lie import cross
from .params import MonarchParams, ParameterError

VARIANTS = ("paper", "consistent")
SPAN_SIGN = np.array([1.0, -1.0])  #: the right wing's span is +e2 of its frame, the left wing's -e2


@dataclass(frozen=True)
class AeroConfig:
    """Which aerodynamic model: ``variant`` 'paper' (published numbers) or 'consistent'
    (frame-correct body rate, Gauss-Legendre span quadrature with ``n_stations`` nodes)."""

    variant: str = "paper"
    n_stations: int = 50
    enabled: bool = True

    def __post_init__(self) -> None:
        if self.variant not in VARIANTS:
            raise ParameterError(f"variant: must be one of {VARIANTS}, got {self.variant!r}")
        if int(self.n_stations) != self.n_stations or self.n_stations < 2:
            raise ParameterError(f"n_stations: must be an integer >= 2, got {self.n_stations!r}")


class SpanQuadrature(NamedTuple):
    """Stations r_k [m], weights w_k [m] and chords c(r_k) [m] times weights, each (K,)."""

    r: np.ndarray
    w: np.ndarray
    cw: np.ndarray


def span_quadrature(params: MonarchParams, aero: AeroConfig) -> SpanQuadrature:
    """'paper': r_k = (k-1) l/49, w_k = l/49 for k = 1..50 (ends included, as published);
    'consistent': Gauss-Legendre on [0, l] with n_stations nodes."""
    if aero.variant == "paper":
        n = aero.n_stations
        r = np.linspace(0.0, params.l, n)
        w = np.full(n, params.l / (n - 1))
    else:
        x, wx = np.polynomial.legendre.leggauss(aero.n_stations)
        r = 0.5 * params.l * (x + 1.0)
        w = 0.5 * params.l * wx
    return SpanQuadrature(r, w, params.chord(r) * w)


class WingLoads(NamedTuple):
    """Net aerodynamic force F_i [N] and moment M_i about the wing root [N m], in the wing frames,
    each (B, 2, 3) for (right, left)."""

    F: np.ndarray
    M: np.ndarray


def wing_loads(params: MonarchParams, aero: AeroConfig, quad: SpanQuadrature, R: np.ndarray,
               x_dot: np.ndarray, Omega: np.ndarray, Q_w: np.ndarray, Omega_w: np.ndarray) -> WingLoads:
    """Blade-element loads of both wings (docs/model.md §4).

    R (B,3,3), x_dot (B,3), Omega (B,3): body state, x_dot the velocity through the air (the inertial
    velocity minus the wind, docs/model.md §4.4); Q_w (B,2,3,3), Omega_w (B,2,3): the two wings.
    """
    B = R.shape[0]
    if not aero.enabled:
        z = np.zeros((B, 2, 3))
        return WingLoads(z, z)
    Qt = np.swapaxes(Q_w, -1, -2)
    v_body = np.einsum("bji,bj->bi", R, x_dot)  # R^T x_dot
    v_root = v_body[:, None, :] + cross(Omega[:, None, :], params.mu_i[None, :2, :])  # (B,2,3)
    A = np.einsum("bwij,bwj->bwi", Qt, v_root)
    A[..., 1] = 0.0  # P = I - e2 e2^T
    if aero.variant == "paper":
        omega = np.einsum("bwij,bj->bwi", Q_w, Omega) + Omega_w  # as published: Q_i Omega
    else:
        omega = np.einsum("bwij,bj->bwi", Qt, Omega) + Omega_w  # the body rate seen by the wing
    # U_k = A + s_w r_k (omega x e2), omega x e2 = (-omega_3, 0, omega_1)
    sr = SPAN_SIGN[None, :, None] * quad.r[None, None, :]  # (1,2,K)
    U1 = A[..., 0:1] - sr * omega[..., 2:3]
    U3 = A[..., 2:3] + sr * omega[..., 0:1]
    u = np.sqrt(U1 * U1 + U3 * U3)
    alpha = np.arccos(np.clip(np.abs(U1) / np.where(u > 0.0, u, 1.0), 0.0, 1.0))
    q = 0.5 * params.rho * u * quad.cw  # (B,2,K)
    lift = lift_coefficient(alpha) * np.sign(U1 * U3) * q  # along e2 x U = (U3, 0, -U1)
    drag = drag_coefficient(alpha) * q  # along -U
    dF1 = lift * U3 - drag * U1
    dF3 = -lift * U1 - drag * U3
    F = np.zeros((B, 2, 3))
    M = np.zeros((B, 2, 3))
    F[..., 0] = dF1.sum(-1)
    F[..., 2] = dF3.sum(-1)
    # M = sum (s_w r_k e2) x dF = s_w r_k (dF3, 0, -dF1)
    M[..., 0] = (sr * dF3).sum(-1)
    M[..., 2] = -(sr * dF1).sum(-1)
    return WingLoads(F, M)
