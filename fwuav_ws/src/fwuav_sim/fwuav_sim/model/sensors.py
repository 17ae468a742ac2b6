"""Sensors: motion capture (pose, late) and an IMU (angular rate and specific force, biased) sampled
from a flown trajectory, seeded and deterministic (docs/sensing.md). Plain numpy, no ROS.

Both sensors sit at the body frame's origin, aligned with the body axes (no lever arm). They sample
the simulator's substep grid: a sensor of rate r takes its n-th sample at the first substep at or
after n / r (as Flappy's ``Sensor_IMU_Vicon`` does), so a rate may be anything up to the substep rate.

- motion capture: x_m = x + n_x, R_m = R exp(hat(n_theta)) (n_theta a body-frame rotation vector;
  Flappy perturbs roll, pitch and yaw), delivered delay_s after the instant it measures;
- IMU: omega_m = Omega + b_g + n_g, f_m = R^T (x_ddot - g e3) + b_a + n_a (NED, e3 down: at rest it
  reads -g e3), delivered at once. b_g, b_a start at a draw of N(0, diag(bias sigma^2)) and walk:
  b <- b + sigma_walk sqrt(dt) N(0, I) between samples.

The sigmas are per sample (discrete white noise, as Flappy's), not densities.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from .lie import expm_so3
from .params import ParameterError
from .kinematics import DeltaSchedule, FlappingKinematics
from .simulate import accelerations
from .state import BodyState, FlightModel
from .wind import Wind, _finite, batch_winds

#: Sample times are the substeps at or after n / rate; this much of a substep absorbs round-off.
_GRID_TOL = 1e-9


def _sigma3(name: str, value) -> tuple[float, float, float]:
    v = np.asarray(value, dtype=float)
    if v.shape != (3,) or not np.all(np.isfinite(v)) or np.any(v < 0):
        raise ParameterError(f"{name}: must be three finite numbers >= 0, got {value!r}")
    return (float(v[0]), float(v[1]), float(v[2]))


@dataclass(frozen=True)
class MocapConfig:
    """Motion capture of the body's pose. Defaults: Flappy's (sim_config / sensor.py).

    rate_hz: samples per second (> 0, at most the substep rate); sigma_x_m: position noise per axis
    [m]; sigma_theta_rad: attitude noise per body axis [rad]; delay_s: from the instant measured to
    delivery [s] (>= 0, shorter than a period)."""

    rate_hz: float = 200.0
    sigma_x_m: float = 1e-4
    sigma_theta_rad: float = 0.005
    delay_s: float = 0.030

    def __post_init__(self) -> None:
        object.__setattr__(self, "rate_hz", _finite("rate_hz", self.rate_hz, 0.0, strict=True))
        for name in ("sigma_x_m", "sigma_theta_rad", "delay_s"):
            object.__setattr__(self, name, _finite(name, getattr(self, name), 0.0))


@dataclass(frozen=True)
class ImuConfig:
    """An IMU's gyro and accelerometer. Defaults: Flappy's rate, white noise and initial gyro bias
    (sensor.py: N(0, 0.02 / 0.03 / 0.015 rad/s)); the accelerometer bias and both random walks are
    this project's (Flappy has neither), of a consumer MEMS part.

    rate_hz: samples per second (> 0, at most the substep rate); sigma_gyro_radps, sigma_accel_mps2:
    white noise per axis and sample; gyro_bias_radps, accel_bias_mps2: sigma of the initial bias per
    axis; gyro_walk_radps_rts, accel_walk_mps2_rts: random-walk intensity [unit / sqrt(s)]."""

    rate_hz: float = 1000.0
    sigma_gyro_radps: float = math.radians(3.0)
    sigma_accel_mps2: float = 0.5
    gyro_bias_radps: tuple[float, float, float] = (0.02, 0.03, 0.015)
    accel_bias_mps2: tuple[float, float, float] = (0.05, 0.05, 0.05)
    gyro_walk_radps_rts: float = 1e-3
    accel_walk_mps2_rts: float = 1e-3

    def __post_init__(self) -> None:
        object.__setattr__(self, "rate_hz", _finite("rate_hz", self.rate_hz, 0.0, strict=True))
        for name in ("sigma_gyro_radps", "sigma_accel_mps2", "gyro_walk_radps_rts", "accel_walk_mps2_rts"):
            object.__setattr__(self, name, _finite(name, getattr(self, name), 0.0))
        for name in ("gyro_bias_radps", "accel_bias_mps2"):
            object.__setattr__(self, name, _sigma3(name, getattr(self, name)))


@dataclass(frozen=True)
class SensorConfig:
    """Both sensors and the seed of their noise (the same seed, the same bits)."""

    mocap: MocapConfig = field(default_factory=MocapConfig)
    imu: ImuConfig = field(default_factory=ImuConfig)
    seed: int = 0

    def __post_init__(self) -> None:
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ParameterError(f"seed: must be an integer >= 0, got {self.seed!r}")

    def check_timing(self, h_s: float, T_s: float) -> None:
        """ParameterError unless both rates are at most the substep rate 1/h_s and the delay is
        shorter than a period T_s (the estimator has the state at every boundary from measurements
        of the period before at the latest)."""
        substep_hz = 1.0 / h_s
        for name, rate in (("mocap.rate_hz", self.mocap.rate_hz), ("imu.rate_hz", self.imu.rate_hz)):
            if rate > substep_hz * (1 + _GRID_TOL):
                raise ParameterError(f"{name}: must be at most the substep rate {substep_hz:.6g} Hz "
                                     f"(substeps_per_period / T), got {rate:g}")
        if self.mocap.delay_s >= T_s:
            raise ParameterError(f"mocap.delay_s: must be shorter than a period ({T_s:.6g} s), "
                                 f"got {self.mocap.delay_s:g}")


def sample_substeps(rate_hz: float, h_s: float, k_first: int, k_last: int) -> np.ndarray:
    """The substeps k in [k_first, k_last] at which a sensor of ``rate_hz`` samples: k_n =
    ceil(n / (rate h)), the first substep at or after n / rate [s]."""
    per = 1.0 / (rate_hz * h_s)  # substeps per sample, >= 1
    n_lo = math.ceil((k_first - 1) / per + _GRID_TOL) if k_first > 0 else 0
    n = np.arange(n_lo, math.floor(k_last / per + _GRID_TOL) + 1)
    k = np.ceil(n * per - _GRID_TOL).astype(int)
    return k[(k >= k_first) & (k <= k_last)]


class MocapSamples(NamedTuple):
    """n motion-capture samples: k (n,) the substep measured, t_s (n,) its time, available_s (n,) when it
    is delivered (t_s + delay), x_m (n, 3) [m, NED], R_wb (n, 3, 3) body to NED."""

    k: np.ndarray
    t_s: np.ndarray
    available_s: np.ndarray
    x_m: np.ndarray
    R_wb: np.ndarray


class ImuSamples(NamedTuple):
    """n IMU samples: k (n,), t_s (n,), omega_b (n, 3) [rad/s], f_b (n, 3) specific force [m/s^2, body],
    and the true biases at each sample, b_g (n, 3), b_a (n, 3) (for evaluation; never published)."""

    k: np.ndarray
    t_s: np.ndarray
    omega_b: np.ndarray
    f_b: np.ndarray
    b_g: np.ndarray
    b_a: np.ndarray


def specific_force_b(R_wb: np.ndarray, x_ddot: np.ndarray, g: float) -> np.ndarray:
    """f = R^T (x_ddot - g e3) [m/s^2, body] (NED). R_wb (n, 3, 3), x_ddot (n, 3) [m/s^2]."""
    a = x_ddot - np.array([0.0, 0.0, g])
    return np.einsum("nji,nj->ni", R_wb, a)


def true_specific_force(model: FlightModel, kin: FlappingKinematics, t_s: np.ndarray, rows: BodyState,
                        delta: DeltaSchedule | None, wind: Wind | None) -> np.ndarray:
    """(n, 3) the specific force R^T (x_ddot - g e3) [m/s^2, body] of the plant at rows (batch n) at times
    t_s (n,), flown with ``delta`` (batch 1) in ``wind``."""
    n = rows.batch
    red, _ = accelerations(model, kin, t_s, rows, None if delta is None else delta.repeat(n),
                           winds=batch_winds(wind, n))
    return specific_force_b(rows.R, red.x_ddot, model.params.g)


class Sensors:
    """The mutable workspace of both sensors over one flight: their random streams and biases.

    ``measure`` takes the flown rows in time order (each substep once) and returns the samples among them;
    the draws are per sample, so rows measured in pieces give the same bits as measured at once.
    Streams: seed -> numpy Generators of SeedSequence([seed, 1]) (mocap) and ([seed, 2]) (IMU)."""

    def __init__(self, config: SensorConfig, h_s: float, T_s: float) -> None:
        config.check_timing(h_s, T_s)
        self.config, self.h_s = config, float(h_s)
        self._rng_mocap = np.random.default_rng([config.seed, 1])
        self._rng_imu = np.random.default_rng([config.seed, 2])
        imu = config.imu
        self.b_g = self._rng_imu.standard_normal(3) * np.asarray(imu.gyro_bias_radps)
        self.b_a = self._rng_imu.standard_normal(3) * np.asarray(imu.accel_bias_mps2)
        self._k_next = 0  # the first substep not yet measured
        self._t_imu_last: float | None = None

    def measure(self, k: np.ndarray, R_wb: np.ndarray, x_m: np.ndarray, Omega_b: np.ndarray,
                f_b: np.ndarray) -> tuple[MocapSamples, ImuSamples]:
        """Samples of the rows at substeps k (m,) (consecutive, starting where the last call ended):
        the true pose R_wb (m, 3, 3), x_m (m, 3), rate Omega_b (m, 3) and specific force f_b (m, 3)."""
        k = np.asarray(k, dtype=int)
        if k.size == 0:
            raise ParameterError("measure: no rows")
        if k[0] != self._k_next or np.any(np.diff(k) != 1):
            raise ParameterError(f"measure: rows must continue at substep {self._k_next}, got {k[0]}..{k[-1]}")
        self._k_next = int(k[-1]) + 1
        return self._mocap(k, R_wb, x_m), self._imu(k, Omega_b, f_b)

    def _mocap(self, k, R_wb, x_m) -> MocapSamples:
        c = self.config.mocap
        ks = sample_substeps(c.rate_hz, self.h_s, int(k[0]), int(k[-1]))
        rows = ks - k[0]
        n = len(ks)
        noise = self._rng_mocap.standard_normal((n, 6))
        t = ks * self.h_s
        R = R_wb[rows] @ expm_so3(noise[:, 3:] * c.sigma_theta_rad)
        return MocapSamples(ks, t, t + c.delay_s, x_m[rows] + noise[:, :3] * c.sigma_x_m, R)

    def _imu(self, k, Omega_b, f_b) -> ImuSamples:
        c = self.config.imu
        ks = sample_substeps(c.rate_hz, self.h_s, int(k[0]), int(k[-1]))
        rows = ks - k[0]
        n = len(ks)
        t = ks * self.h_s
        draws = self._rng_imu.standard_normal((n, 12))  # per sample: white noise, then the walk's step
        white, walk = draws[:, :6], draws[:, 6:]
        last = t[0] if self._t_imu_last is None else self._t_imu_last
        dt = np.diff(np.concatenate([[last], t]))
        steps = walk * np.sqrt(dt)[:, None] * np.r_[np.full(3, c.gyro_walk_radps_rts), np.full(3, c.accel_walk_mps2_rts)]
        b = np.cumsum(np.vstack([np.concatenate([self.b_g, self.b_a])[None], steps]), axis=0)[1:]  # sample by sample
        if n:
            self.b_g, self.b_a = b[-1, :3].copy(), b[-1, 3:].copy()
            self._t_imu_last = float(t[-1])
        omega = Omega_b[rows] + b[:, :3] + white[:, :3] * c.sigma_gyro_radps
        f = f_b[rows] + b[:, 3:] + white[:, 3:] * c.sigma_accel_mps2
        return ImuSamples(ks, t, omega, f, b[:, :3], b[:, 3:])


__all__ = ["ImuConfig", "ImuSamples", "MocapConfig", "MocapSamples", "SensorConfig", "Sensors", "sample_substeps",
           "specific_force_b", "true_specific_force"]
