"""Wind: the air's own velocity w_I(t) [m/s, inertial NED frame] in every blade element's velocity
through the air (docs/model.md §4.4).

The field is uniform over the vehicle (its span, ~0.1 m, is small against every scale length here) and
a function of time only. A ``Wind`` is the sum of three kinds:

- ``steady_mps``: a constant vector;
- ``Gust``: the discrete "1 - cos" gust of MIL-F-8785C §3.7.4 / CS-25.341, given by its duration (a
  hovering vehicle has no air speed that would turn the standard's gust length into a time);
- ``Turbulence``: Dryden spectra (MIL-F-8785C §3.7.2) along the mean wind (u), across it (v) and down
  (w), as a seeded sum of sinusoids (the spectral representation: any instant, the same bits for the
  same seed, no integrator of its own).

Everything here is numpy; the compiled kernel reads ``velocity`` sampled at its stage times (fast.py).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Sequence

import numpy as np

from .params import ParameterError

Vec3 = tuple[float, float, float]


def _finite(name: str, value: float, low: float | None = None, strict: bool = False) -> float:
    v = float(value)
    if not np.isfinite(v) or (low is not None and (v < low or (strict and v == low))):
        bound = "" if low is None else f" {'>' if strict else '>='} {low:g}"
        raise ParameterError(f"{name}: must be a finite number{bound}, got {value!r}")
    return v


def _vec3(name: str, value) -> Vec3:
    a = np.asarray(value, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ParameterError(f"{name}: must be three finite numbers [m/s, NED], got {value!r}")
    return (float(a[0]), float(a[1]), float(a[2]))


@dataclass(frozen=True)
class Gust:
    """w(t) = A/2 (1 - cos(2 pi (t - t_0) / d)) n for t_0 <= t <= t_0 + d, else 0 [m/s].

    amplitude_mps: A >= 0 (the peak); direction: n, normalized here (NED, e.g. (-1, 0, 0) a headwind
    for a vehicle facing north); onset_s: t_0 [s]; duration_s: d > 0 [s].
    """

    amplitude_mps: float
    direction: Vec3
    onset_s: float
    duration_s: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "amplitude_mps", _finite("amplitude_mps", self.amplitude_mps, 0.0))
        n = np.asarray(_vec3("direction", self.direction))
        norm = float(np.linalg.norm(n))
        if norm == 0.0:
            raise ParameterError("direction: must not be the zero vector")
        object.__setattr__(self, "direction", tuple(float(c) for c in n / norm))
        object.__setattr__(self, "onset_s", _finite("onset_s", self.onset_s))
        object.__setattr__(self, "duration_s", _finite("duration_s", self.duration_s, 0.0, strict=True))

    def velocity(self, t_s: np.ndarray) -> np.ndarray:
        """w (M, 3) [m/s] at times t_s (M,) [s]."""
        tau = (np.asarray(t_s, dtype=float) - self.onset_s) / self.duration_s
        inside = (tau >= 0.0) & (tau <= 1.0)
        magnitude = np.where(inside, 0.5 * self.amplitude_mps * (1.0 - np.cos(2.0 * np.pi * tau)), 0.0)
        return magnitude[:, None] * np.asarray(self.direction)[None, :]


@dataclass(frozen=True)
class Turbulence:
    """Dryden turbulence: one-sided spectra in angular frequency omega [rad/s] (MIL-F-8785C, with the
    frozen field carried past the vehicle at speed V):

        Phi_u(omega) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u omega / V)^2)
        Phi_j(omega) = sigma_j^2 (L_j / (pi V)) (1 + 3 (L_j omega / V)^2) / (1 + (L_j omega / V)^2)^2,  j = v, w

    each with integral sigma^2 over [0, inf). Realized as w_j(t) = sum_k a_jk cos(omega_jk t + phi_jk),
    a_jk = sqrt(2 Phi_j(omega_jk) d omega_jk), over ``n_modes`` log-spaced bands from 1e-3 to 1e3 times
    V / L_j, omega_jk the band's geometric centre (log-spaced frequencies are incommensurate: the record
    does not repeat) and phi_jk uniform in [0, 2 pi), drawn from ``seed`` (numpy's PCG64): 99.8 % of each
    variance (u; more for v, w) lies in the bands, and the modes' autocorrelation is Dryden's within 1 %
    of sigma^2 (test_wind.py).

    sigma_mps: (sigma_u, sigma_v, sigma_w) >= 0 [m/s]; length_m: (L_u, L_v, L_w) > 0 [m]; speed_mps: V > 0
    [m/s]; heading_rad: the direction of u, from north towards east [rad] (v is 90 deg to its right, w
    down); seed >= 0; n_modes >= 16.
    """

    sigma_mps: Vec3
    length_m: Vec3
    speed_mps: float = 1.0
    heading_rad: float = 0.0
    seed: int = 0
    n_modes: int = 256

    def __post_init__(self) -> None:
        sigma = _vec3("sigma_mps", self.sigma_mps)
        if min(sigma) < 0.0:
            raise ParameterError(f"sigma_mps: every intensity must be >= 0 [m/s], got {self.sigma_mps!r}")
        length = _vec3("length_m", self.length_m)
        if min(length) <= 0.0:
            raise ParameterError(f"length_m: every scale length must be > 0 [m], got {self.length_m!r}")
        object.__setattr__(self, "sigma_mps", sigma)
        object.__setattr__(self, "length_m", length)
        object.__setattr__(self, "speed_mps", _finite("speed_mps", self.speed_mps, 0.0, strict=True))
        object.__setattr__(self, "heading_rad", _finite("heading_rad", self.heading_rad))
        for name, low in (("seed", 0), ("n_modes", 16)):
            v = getattr(self, name)
            if isinstance(v, bool) or int(v) != v or v < low:
                raise ParameterError(f"{name}: must be an integer >= {low}, got {v!r}")
            object.__setattr__(self, name, int(v))

    @cached_property
    def modes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(amplitude a [m/s], omega [rad/s], phase phi [rad]), each (3, n_modes): u, v, w."""
        rng = np.random.default_rng(self.seed)
        V, K = self.speed_mps, self.n_modes
        a, omega, phi = np.empty((3, K)), np.empty((3, K)), np.empty((3, K))
        for j, (sigma, L) in enumerate(zip(self.sigma_mps, self.length_m)):
            edges = (V / L) * np.logspace(-3.0, 3.0, K + 1)
            omega[j] = np.sqrt(edges[:-1] * edges[1:])
            phi[j] = 2.0 * np.pi * rng.random(K)
            x = L * omega[j] / V
            if j == 0:
                psd = sigma**2 * (2.0 * L / (np.pi * V)) / (1.0 + x * x)
            else:
                psd = sigma**2 * (L / (np.pi * V)) * (1.0 + 3.0 * x * x) / (1.0 + x * x) ** 2
            a[j] = np.sqrt(2.0 * psd * np.diff(edges))
        return a, omega, phi

    def axes(self) -> np.ndarray:
        """(3, 3): rows u, v, w as NED unit vectors."""
        c, s = np.cos(self.heading_rad), np.sin(self.heading_rad)
        return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])

    def velocity(self, t_s: np.ndarray, block: int = 4096) -> np.ndarray:
        """w (M, 3) [m/s, NED] at times t_s (M,) [s]."""
        t = np.asarray(t_s, dtype=float)
        a, omega, phi = self.modes
        uvw = np.empty((t.size, 3))
        for lo in range(0, t.size, block):
            tb = t[lo:lo + block]
            for j in range(3):
                uvw[lo:lo + block, j] = np.cos(tb[:, None] * omega[j][None, :] + phi[j][None, :]) @ a[j]
        return uvw @ self.axes()

    def velocity_grid(self, T_s: np.ndarray, tau_s: np.ndarray) -> np.ndarray:
        """w (n s, 3) [m/s, NED] at the times T_s[k] + tau_s[i] (n,), (s,), row k s + i (an integrator's stage
        times: steps T_k, stage offsets c_i h), by cos(a + b) = cos a cos b - sin a sin b: (n + s) K sines and
        cosines per axis instead of n s K (velocity's values, to rounding)."""
        T, tau = np.asarray(T_s, dtype=float), np.asarray(tau_s, dtype=float)
        a, omega, phi = self.modes
        uvw = np.empty((T.size, tau.size, 3))
        for j in range(3):
            A = T[:, None] * omega[j][None, :] + phi[j][None, :]
            B = tau[:, None] * omega[j][None, :]
            uvw[:, :, j] = (np.cos(A) * a[j]) @ np.cos(B).T - (np.sin(A) * a[j]) @ np.sin(B).T
        return uvw.reshape(-1, 3) @ self.axes()


@dataclass(frozen=True)
class Wind:
    """w_I(t) = steady + sum of gusts + turbulence [m/s, NED] (docs/model.md §4.4)."""

    steady_mps: Vec3 = (0.0, 0.0, 0.0)
    gusts: tuple[Gust, ...] = field(default=())
    turbulence: Turbulence | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "steady_mps", _vec3("steady_mps", self.steady_mps))
        object.__setattr__(self, "gusts", tuple(self.gusts))
        for g in self.gusts:
            if not isinstance(g, Gust):
                raise ParameterError(f"gusts: every entry must be a Gust, got {g!r}")
        if self.turbulence is not None and not isinstance(self.turbulence, Turbulence):
            raise ParameterError(f"turbulence: must be a Turbulence or None, got {self.turbulence!r}")

    @property
    def calm(self) -> bool:
        """No wind at any time (the kernels then skip the wind tables)."""
        return (self.steady_mps == (0.0, 0.0, 0.0) and all(g.amplitude_mps == 0.0 for g in self.gusts)
                and (self.turbulence is None or max(self.turbulence.sigma_mps) == 0.0))

    def velocity(self, t_s: np.ndarray) -> np.ndarray:
        """w_I (M, 3) [m/s, NED] at times t_s (M,) [s]."""
        t = np.atleast_1d(np.asarray(t_s, dtype=float))
        w = np.broadcast_to(np.asarray(self.steady_mps), (t.size, 3)).copy()
        for g in self.gusts:
            w += g.velocity(t)
        if self.turbulence is not None:
            w += self.turbulence.velocity(t)
        return w

    def velocity_grid(self, T_s: np.ndarray, tau_s: np.ndarray) -> np.ndarray:
        """w_I (n s, 3) [m/s, NED] at T_s[k] + tau_s[i], row k s + i (Turbulence.velocity_grid)."""
        T, tau = np.asarray(T_s, dtype=float), np.asarray(tau_s, dtype=float)
        t = (T[:, None] + tau[None, :]).reshape(-1)
        w = np.broadcast_to(np.asarray(self.steady_mps), (t.size, 3)).copy()
        for g in self.gusts:
            w += g.velocity(t)
        if self.turbulence is not None:
            w += self.turbulence.velocity_grid(T, tau)
        return w


CALM = Wind()


def as_mapping(wind: Wind) -> dict:
    """The wind as a scenario's ``wind:`` mapping (plain floats; scenario.parse_wind reads it back)."""
    out: dict = {}
    if any(wind.steady_mps):
        out["steady_mps"] = list(wind.steady_mps)
    if wind.gusts:
        out["gusts"] = [{"amplitude_mps": g.amplitude_mps, "direction": list(g.direction), "onset_s": g.onset_s,
                         "duration_s": g.duration_s} for g in wind.gusts]
    if wind.turbulence is not None:
        t = wind.turbulence
        out["turbulence"] = {"sigma_mps": list(t.sigma_mps), "length_m": list(t.length_m), "speed_mps": t.speed_mps,
                             "heading_rad": t.heading_rad, "seed": t.seed, "n_modes": t.n_modes}
    return out


def batch_winds(wind: Wind | Sequence[Wind] | None, B: int) -> tuple[Wind, ...] | None:
    """One Wind per trajectory of a batch of B, or None if all are calm."""
    if wind is None:
        return None
    winds = (wind,) * B if isinstance(wind, Wind) else tuple(wind)
    if len(winds) != B:
        raise ParameterError(f"wind: one per trajectory: {B} expected, got {len(winds)}")
    for w in winds:
        if not isinstance(w, Wind):
            raise ParameterError(f"wind: every entry must be a Wind, got {w!r}")
    return None if all(w.calm for w in winds) else winds


def wind_at(winds: tuple[Wind, ...] | None, t_s: np.ndarray) -> np.ndarray:
    """w_I (B, 3) [m/s] of each trajectory's wind at its time t_s (B,); zeros if winds is None."""
    t = np.broadcast_to(np.asarray(t_s, dtype=float), (len(winds) if winds else np.size(t_s),))
    if winds is None:
        return np.zeros((t.size, 3))
    out = np.empty((t.size, 3))
    for w in set(winds):
        rows = np.array([i for i, v in enumerate(winds) if v == w])
        out[rows] = w.velocity(t[rows])
    return out
