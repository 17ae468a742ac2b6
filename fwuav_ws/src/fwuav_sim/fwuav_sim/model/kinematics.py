"""Prescribed wing and abdomen motion with exact derivatives (paper eqs. phi, theta, psi; docs/model.md §3, §8).

Parameters are floats for one trajectory or arrays of shape (B,) for a batch; every function
broadcasts them against the time array t (B,).
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import NamedTuple

import numpy as np

from .lie import axis_rotation, cross
from .params import ParameterError

TWO_PI = 2.0 * np.pi
N_DELTA = 6  #: number of control parameters Delta (docs/model.md §8)
DELTA_NAMES = ("d_phi_ms", "d_theta_0s", "d_phi_mk", "d_phi_0s", "d_theta_0k", "d_psi_0k")
#: What the sixth control acts on (docs/model.md §3.3, §8): "psi_0" the paper's psi_0,R/L += +-Delta
#: (default); "psi_m" the authors' MPC code, psi_m,R/L += +-Delta (the amplitude of the deviation).
SIXTH_CONTROL_TARGETS = ("psi_0", "psi_m")
#: Whether the rates of Delta enter the joint motion (docs/model.md §3.3): "with" (default) the
#: angles' derivatives carry dDelta/dt as the product rule gives; "without" as the authors' code,
#: which changes the stroke parameters and differentiates with them held constant.
DELTA_RATES = ("with", "without")


def _check(name: str, value: object, ok=None, allowed: str = "") -> None:
    """Refuse a non-finite value, or one for which ``ok(array)`` is not all true (``allowed``: the
    accepted range with unit, for the message)."""
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        raise ParameterError(f"{name}: must be finite, got {value!r}")
    if ok is not None and not np.all(ok(arr)):
        raise ParameterError(f"{name}: must be in {allowed}, got {value!r}")


def _check_fields_finite(obj) -> None:
    for f in fields(obj):
        _check(f.name, getattr(obj, f.name))


@dataclass(frozen=True)
class WingStroke:
    """Euler-angle waveforms of one wing [rad]; paper eqs. (phi), (theta), (psi)."""

    phi_m: float
    phi_K: float
    phi_0: float
    theta_m: float
    theta_C: float
    theta_0: float
    theta_a: float
    psi_m: float
    psi_a: float
    psi_0: float
    psi_N: float = 2.0

    def __post_init__(self) -> None:
        _check_fields_finite(self)
        # phi_K = 1 (triangle wave) has an impulsive stroke reversal: refused (docs/model.md §7)
        _check("phi_K", self.phi_K, lambda a: (a > 0.0) & (a < 1.0), "(0, 1)")
        _check("theta_C", self.theta_C, lambda a: a > 0.0, "(0, inf)")


@dataclass(frozen=True)
class AbdomenStroke:
    """Abdomen pitch theta_A(t) = theta_A_m cos(2 pi f t + theta_A_a) + theta_A_0 [rad]."""

    theta_A_m: float
    theta_A_0: float
    theta_A_a: float = 0.0

    def __post_init__(self) -> None:
        _check_fields_finite(self)


@dataclass(frozen=True)
class FlappingKinematics:
    """Frequency f [Hz], stroke-plane angle beta [rad], both wings and the abdomen."""

    f: float
    beta: float
    right: WingStroke
    left: WingStroke
    abdomen: AbdomenStroke

    def __post_init__(self) -> None:
        _check("f", self.f, lambda a: a > 0.0, "(0, inf) Hz")
        _check("beta", self.beta)

    @property
    def T(self) -> float | np.ndarray:
        """Flapping period [s]."""
        return 1.0 / np.asarray(self.f, dtype=float)

    def _map(self, fn) -> "FlappingKinematics":
        """The same kinematics with ``fn`` applied to every parameter array."""

        def map_dc(obj):
            return type(obj)(**{f.name: fn(getattr(obj, f.name)) for f in fields(obj)})

        return FlappingKinematics(f=fn(self.f), beta=fn(self.beta), right=map_dc(self.right),
                                  left=map_dc(self.left), abdomen=map_dc(self.abdomen))

    def take(self, batch: int, index: np.ndarray) -> "FlappingKinematics":
        """The trajectories ``index`` of a batch of ``batch`` (fields broadcast to (batch,) first)."""
        return self._map(lambda v: np.broadcast_to(np.asarray(v, dtype=float), (batch,))[index])

    def repeat(self, batch: int, times: int) -> "FlappingKinematics":
        """Each of the ``batch`` trajectories' parameters repeated ``times`` times, (batch*times,):
        for evaluating many instants of every trajectory in one call."""
        return self._map(lambda v: np.repeat(np.broadcast_to(np.asarray(v, dtype=float), (batch,)), times))

    @staticmethod
    def stack(items: list["FlappingKinematics"]) -> "FlappingKinematics":
        """One batched kinematics whose fields are arrays (B,), from B single ones."""

        def stack_dc(objs):
            return type(objs[0])(**{f.name: np.array([getattr(o, f.name) for o in objs], dtype=float)
                                    for f in fields(objs[0])})

        return FlappingKinematics(
            f=np.array([k.f for k in items], dtype=float),
            beta=np.array([k.beta for k in items], dtype=float),
            right=stack_dc([k.right for k in items]),
            left=stack_dc([k.left for k in items]),
            abdomen=stack_dc([k.abdomen for k in items]),
        )


def symmetric(f: float, beta: float, wing: WingStroke, abdomen: AbdomenStroke) -> FlappingKinematics:
    """Kinematics with the left wing the mirror of the right (the hover case)."""
    return FlappingKinematics(f=f, beta=beta, right=wing, left=replace(wing), abdomen=abdomen)


# --------------------------------------------------------------------------------------------------
# Delta schedules (docs/model.md §8)


@dataclass(frozen=True)
class DeltaSchedule:
    """Piecewise-linear control parameters Delta(t) over consecutive knot intervals.

    knots : (B, 6, M + 1) values [rad] at times ``t0_s + k * dt_s``, k = 0..M; Delta = 0 outside.
    t0_s : (B,) or float, time of knot 0 [s]; dt_s : (B,) or float, knot spacing T / N_s [s].
    sixth : what the sixth control acts on, for the whole batch (SIXTH_CONTROL_TARGETS): "psi_0"
        (the paper, default) or "psi_m" (the authors' MPC code).
    rates : whether dDelta/dt enters the angles' derivatives, for the whole batch (DELTA_RATES):
        "with" (default) or "without" (the authors' kinematics, docs/model.md §3.3).
    """

    knots: np.ndarray
    t0_s: float | np.ndarray
    dt_s: float | np.ndarray
    sixth: str = "psi_0"
    rates: str = "with"

    def __post_init__(self) -> None:
        if self.sixth not in SIXTH_CONTROL_TARGETS:
            raise ParameterError(f"Delta sixth: must be one of {', '.join(SIXTH_CONTROL_TARGETS)}, "
                                 f"got {self.sixth!r}")
        if self.rates not in DELTA_RATES:
            raise ParameterError(f"delta_rates: must be one of {', '.join(DELTA_RATES)}, got {self.rates!r}")
        k = np.asarray(self.knots, dtype=float)
        if k.ndim != 3 or k.shape[1] != N_DELTA or k.shape[2] < 2:
            raise ParameterError(f"Delta knots: expected shape (B, 6, M+1) with M >= 1, got {k.shape}")
        if not np.all(np.isfinite(k)):
            raise ParameterError("Delta knots: every value must be finite")
        _check("Delta dt_s", self.dt_s, lambda a: a > 0.0, "(0, inf) s")
        object.__setattr__(self, "knots", k)

    def repeat(self, times: int) -> "DeltaSchedule":
        """Each trajectory's schedule repeated ``times`` times (see FlappingKinematics.repeat)."""
        B = self.knots.shape[0]
        rep = lambda v: np.repeat(np.broadcast_to(np.asarray(v, dtype=float), (B,)), times)  # noqa: E731
        return DeltaSchedule(np.repeat(self.knots, times, axis=0), rep(self.t0_s), rep(self.dt_s), self.sixth,
                             self.rates)

    def take(self, index: np.ndarray) -> "DeltaSchedule":
        """The schedules of trajectories ``index``."""
        B = self.knots.shape[0]
        sel = lambda v: np.broadcast_to(np.asarray(v, dtype=float), (B,))[index]  # noqa: E731
        return DeltaSchedule(self.knots[index], sel(self.t0_s), sel(self.dt_s), self.sixth, self.rates)

    def at(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Delta(t) and dDelta/dt, each (B, 6). Within an interval the rate is its slope; at a knot
        the interval that starts there applies (right derivative)."""
        M = self.knots.shape[2] - 1
        s = (np.asarray(t) - self.t0_s) / self.dt_s
        inside = (s >= -1e-9) & (s <= M + 1e-9)
        k = np.clip(np.floor(s + 1e-9).astype(int), 0, M - 1)
        frac = np.clip(s - k, 0.0, 1.0)
        b = np.arange(self.knots.shape[0])
        lo, hi = self.knots[b, :, k], self.knots[b, :, k + 1]  # (B, 6)
        value = lo + frac[:, None] * (hi - lo)
        rate = (hi - lo) / np.asarray(self.dt_s, dtype=float).reshape(-1, 1)
        return np.where(inside[:, None], value, 0.0), np.where(inside[:, None], rate, 0.0)


# --------------------------------------------------------------------------------------------------
# Angles and their derivatives


class Angle(NamedTuple):
    """An angle [rad] with its first [rad/s] and second [rad/s^2] time derivatives, each (B,)."""

    value: np.ndarray
    rate: np.ndarray
    accel: np.ndarray


class WingAngles(NamedTuple):
    phi: Angle
    theta: Angle
    psi: Angle


def _phi_shape(phi_K, w, t) -> Angle:
    """S(t) = asin(phi_K cos(w t)) / asin(phi_K) and its derivatives (paper eq. phi without phi_m)."""
    c, s = np.cos(w * t), np.sin(w * t)
    u, du, ddu = phi_K * c, -phi_K * w * s, -phi_K * w * w * c
    one_minus = np.maximum(1.0 - u * u, 0.0)
    root = np.sqrt(one_minus)
    # phi_K = 1 is a triangle wave: at its turn-arounds (root = 0) the rate is taken as 0.
    safe = np.where(root > 0.0, root, 1.0)
    norm = np.arcsin(phi_K)
    rate = np.where(root > 0.0, du / safe, 0.0) / norm
    accel = np.where(root > 0.0, ddu / safe + u * du * du / (safe * safe * safe), 0.0) / norm
    return Angle(np.arcsin(u) / norm, rate, accel)


def wing_angles(stroke: WingStroke, f, t: np.ndarray, d_phi_m: Angle | None = None,
                d_theta_0: Angle | None = None, d_phi_0: Angle | None = None,
                d_psi_0: Angle | None = None, d_psi_m: Angle | None = None) -> WingAngles:
    """phi, theta, psi of one wing at times t, with optional time-varying offsets Delta (§8).

    The offsets enter as phi_m -> phi_m + d_phi_m(t), theta_0 -> theta_0 + d_theta_0(t), etc.; each
    is an Angle whose accel is zero for piecewise-linear Delta. The amplitudes phi_m and psi_m
    multiply a waveform, so their offsets' rates enter the product rule (docs/model.md §3.3).
    """
    zero = Angle(0.0, 0.0, 0.0)
    d_phi_m, d_theta_0 = d_phi_m or zero, d_theta_0 or zero
    d_phi_0, d_psi_0, d_psi_m = d_phi_0 or zero, d_psi_0 or zero, d_psi_m or zero
    w = TWO_PI * np.asarray(f)

    S = _phi_shape(stroke.phi_K, w, t)
    amp = stroke.phi_m + d_phi_m.value
    phi = Angle(
        amp * S.value + stroke.phi_0 + d_phi_0.value,
        d_phi_m.rate * S.value + amp * S.rate + d_phi_0.rate,
        d_phi_m.accel * S.value + 2.0 * d_phi_m.rate * S.rate + amp * S.accel + d_phi_0.accel,
    )

    v = stroke.theta_C * np.sin(w * t + stroke.theta_a)
    dv = stroke.theta_C * w * np.cos(w * t + stroke.theta_a)
    ddv = -w * w * v
    th, k = np.tanh(v), stroke.theta_m / np.tanh(stroke.theta_C)
    sech2 = 1.0 - th * th
    theta = Angle(
        k * th + stroke.theta_0 + d_theta_0.value,
        k * sech2 * dv + d_theta_0.rate,
        k * (sech2 * ddv - 2.0 * th * sech2 * dv * dv) + d_theta_0.accel,
    )

    wn = w * stroke.psi_N
    arg = wn * t + stroke.psi_a
    ca, sa = np.cos(arg), np.sin(arg)
    pamp = stroke.psi_m + d_psi_m.value
    psi = Angle(
        pamp * ca + stroke.psi_0 + d_psi_0.value,
        d_psi_m.rate * ca - pamp * wn * sa + d_psi_0.rate,
        d_psi_m.accel * ca - 2.0 * d_psi_m.rate * wn * sa - pamp * wn * wn * ca + d_psi_0.accel,
    )
    return WingAngles(phi, theta, psi)


def abdomen_angle(abdomen: AbdomenStroke, f, t: np.ndarray) -> Angle:
    """theta_A(t) and its derivatives (paper §4.2)."""
    w = TWO_PI * np.asarray(f)
    arg = w * t + abdomen.theta_A_a
    return Angle(
        abdomen.theta_A_m * np.cos(arg) + abdomen.theta_A_0,
        -abdomen.theta_A_m * w * np.sin(arg),
        -abdomen.theta_A_m * w * w * np.cos(arg),
    )


# --------------------------------------------------------------------------------------------------
# Relative attitudes Q_i, angular velocities Omega_i and accelerations dOmega_i/dt


class Frame(NamedTuple):
    """Q (B,3,3), Omega (B,3) with dQ/dt = Q hat(Omega), dOmega (B,3)."""

    Q: np.ndarray
    Omega: np.ndarray
    dOmega: np.ndarray


def compose_axis_rotations(factors: list[tuple[int, Angle]], batch: int) -> Frame:
    """Q = prod_k exp(a_k hat(e_{n_k})) with its body angular velocity and acceleration.

    Recursion for Q_k = Q_{k-1} E_k, E_k = exp(a_k hat(e_n)):
    Omega_k = E_k^T Omega_{k-1} + a_k' e_n,
    dOmega_k = E_k^T dOmega_{k-1} - a_k' e_n x (E_k^T Omega_{k-1}) + a_k'' e_n.
    """
    Q = np.broadcast_to(np.eye(3), (batch, 3, 3))
    Om = np.zeros((batch, 3))
    dOm = np.zeros((batch, 3))
    for axis, ang in factors:
        E = axis_rotation(axis, np.broadcast_to(ang.value, (batch,)))
        Et = np.swapaxes(E, -1, -2)
        Om_rot = np.einsum("bij,bj->bi", Et, Om)
        e = np.zeros(3)
        e[axis] = 1.0
        rate = np.broadcast_to(ang.rate, (batch,))[:, None]
        dOm = np.einsum("bij,bj->bi", Et, dOm) - rate * cross(e, Om_rot) \
            + np.broadcast_to(ang.accel, (batch,))[:, None] * e
        Om = Om_rot + rate * e
        Q = Q @ E
    return Frame(Q, Om, dOm)


def _neg(a: Angle) -> Angle:
    return Angle(-a.value, -a.rate, -a.accel)


def _const(value) -> Angle:
    return Angle(value, 0.0, 0.0)


class JointMotion(NamedTuple):
    """The prescribed part g2, xi2, dxi2/dt of the configuration (paper eq. g2xi2), stacked over
    the appendages (R, L, A): Q (B,3,3,3), Omega (B,3,3), dOmega (B,3,3); and the angles."""

    Q: np.ndarray
    Omega: np.ndarray
    dOmega: np.ndarray
    right: WingAngles
    left: WingAngles
    theta_A: Angle


def joint_angles(kin: FlappingKinematics, t: np.ndarray,
                 delta: DeltaSchedule | None = None) -> tuple[WingAngles, WingAngles, Angle]:
    """The right and left wings' angles and the abdomen's theta_A at times t (B,) with Delta (paper
    eqs. phi, theta, psi; §4.2; docs/model.md §3, §8): (right, left, theta_A)."""
    t = np.asarray(t, dtype=float)
    if delta is None:
        offsets_R = offsets_L = {}
    else:
        D, dD = delta.at(t)
        if delta.rates == "without":  # the authors' kinematics: no dDelta/dt term (docs/model.md §3.3)
            dD = np.zeros_like(dD)
        d = [Angle(D[:, p], dD[:, p], 0.0) for p in range(N_DELTA)]
        phi_ms, theta_0s, phi_mk, phi_0s, theta_0k, psi_k = d
        plus = lambda a, b: Angle(a.value + b.value, a.rate + b.rate, 0.0)  # noqa: E731
        minus = lambda a, b: Angle(a.value - b.value, a.rate - b.rate, 0.0)  # noqa: E731
        # docs/model.md §8: upper sign right wing; the sixth on psi_0 (paper) or psi_m (authors' code)
        sixth = "d_psi_m" if delta.sixth == "psi_m" else "d_psi_0"
        offsets_R = {"d_phi_m": plus(phi_ms, phi_mk), "d_theta_0": plus(theta_0s, theta_0k),
                     "d_phi_0": phi_0s, sixth: psi_k}
        offsets_L = {"d_phi_m": minus(phi_ms, phi_mk), "d_theta_0": minus(theta_0s, theta_0k),
                     "d_phi_0": phi_0s, sixth: _neg(psi_k)}
    return (wing_angles(kin.right, kin.f, t, **offsets_R), wing_angles(kin.left, kin.f, t, **offsets_L),
            abdomen_angle(kin.abdomen, kin.f, t))


def joint_motion(kin: FlappingKinematics, t: np.ndarray, delta: DeltaSchedule | None = None) -> JointMotion:
    """Q_R, Q_L, Q_A (paper §3.1) with Omega_i and dOmega_i/dt at times t (B,)."""
    t = np.asarray(t, dtype=float)
    B = t.shape[0]
    aR, aL, aA = joint_angles(kin, t, delta)
    beta = _const(kin.beta)
    # Q_R = exp(beta e2^) exp(phi_R e1^) exp(-psi_R e3^) exp(theta_R e2^)
    fR = compose_axis_rotations([(1, beta), (0, aR.phi), (2, _neg(aR.psi)), (1, aR.theta)], B)
    # Q_L = exp(beta e2^) exp(-phi_L e1^) exp(psi_L e3^) exp(theta_L e2^)
    fL = compose_axis_rotations([(1, beta), (0, _neg(aL.phi)), (2, aL.psi), (1, aL.theta)], B)
    # Q_A = exp(theta_A e2^)
    fA = compose_axis_rotations([(1, aA)], B)
    return JointMotion(
        Q=np.stack([fR.Q, fL.Q, fA.Q], axis=1),
        Omega=np.stack([fR.Omega, fL.Omega, fA.Omega], axis=1),
        dOmega=np.stack([fR.dOmega, fL.dOmega, fA.dOmega], axis=1),
        right=aR, left=aL, theta_A=aA,
    )
