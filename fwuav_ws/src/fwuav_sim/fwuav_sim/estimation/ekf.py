"""The state estimator: an error-state EKF on SO(3) x R^9 (plus the IMU's two biases) that flies the
flight model as its process model and is corrected by the IMU and the delayed motion capture
(docs/sensing.md). Plain numpy, no ROS.

Why the model and not the IMU drives it: the wing kinematics and the command Delta are known on board,
so the flight model predicts x_ddot and dOmega/dt to round-off in still air; the gyro and the
accelerometer then become measurements, and their noise averages out along the predicted motion
instead of entering the estimate sample by sample (a gyro's 3 deg/s is ten times the default
controller's error at 3T).

Error state (18,): delta = (dx [m], dtheta [rad, body: R = R_nom exp(hat dtheta)], dv [m/s], dOmega
[rad/s], b_g [rad/s], b_a [m/s^2]) about a nominal trajectory. Each period the nominal is flown from
that period's boundary estimate with the period's kinematics and Delta (``Nominal``), with its
substep transition matrices Phi_k (finite differences of 12 perturbed flights in one batch), its
specific force and that force's Jacobian. The filter runs in measurement time, as late as the motion
capture: at a boundary it has every measurement up to t - delay applied ("committed"), and the
estimate handed to the controller is the committed one carried forward through the IMU samples since.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import DeltaSchedule, FlappingKinematics
from fwuav_sim.model.lie import expm_so3, hat
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.sensors import ImuSamples, MocapSamples, SensorConfig, specific_force_b
from fwuav_sim.model.simulate import accelerations, simulate
from fwuav_sim.model.state import BodyState, FlightModel
from fwuav_sim.model.wind import Wind, batch_winds
from fwuav_sim.model.wind import _finite
from fwuav_sim.tracking import rotation_vector

N_BODY = 12  #: dx, dtheta, dv, dOmega
N_ERR = 18  #: and b_g, b_a
_X, _TH, _V, _W, _BG, _BA = (slice(3 * i, 3 * i + 3) for i in range(6))
_VAR_FLOOR = 1e-24  #: a variance of 0 (a noiseless sensor) as this, so that every innovation is invertible


@dataclass(frozen=True)
class EstimatorConfig:
    """The estimator's tuning; the sensors' noise it assumes is their SensorConfig's (a data sheet).

    accel_noise_mps2_rts, angular_noise_radps2_rts: intensity of the accelerations the model does not
    predict (process noise on x_dot and Omega) [m/s^2/sqrt(s)], [rad/s^2/sqrt(s)];
    prior_*: sigma of the initial estimate's error per axis (x [m], theta [rad], x_dot [m/s], Omega [rad/s]);
    the biases' prior is the sensors' bias sigma. fd_step: the perturbation of the finite differences."""

    accel_noise_mps2_rts: float = 0.05
    angular_noise_radps2_rts: float = 0.5
    prior_x_m: float = 1e-4
    prior_theta_rad: float = 0.005
    prior_v_mps: float = 0.01
    prior_omega_radps: float = 0.05
    fd_step: float = 1e-6

    def __post_init__(self) -> None:
        for name in ("accel_noise_mps2_rts", "angular_noise_radps2_rts", "prior_x_m", "prior_theta_rad",
                     "prior_v_mps", "prior_omega_radps"):
            object.__setattr__(self, name, _finite(name, getattr(self, name), 0.0))
        object.__setattr__(self, "fd_step", _finite("fd_step", self.fd_step, 0.0, strict=True))


def oplus(s: BodyState, d: np.ndarray) -> BodyState:
    """s (+) d: the state at body error d (B, 12) from s (batch B)."""
    return BodyState(s.x + d[:, _X], s.R @ expm_so3(d[:, _TH]), s.x_dot + d[:, _V], s.Omega + d[:, _W])


def ominus(s: BodyState, ref: BodyState) -> np.ndarray:
    """s (-) ref: the body error (B, 12) of s from ref (s = ref (+) error)."""
    return np.concatenate([s.x - ref.x, rotation_vector(s.R, ref.R), s.x_dot - ref.x_dot, s.Omega - ref.Omega], 1)


class Nominal(NamedTuple):
    """One period's nominal: rows (BodyState, batch S + 1) from the boundary k0 = p S; Phi (S, 12, 12) the
    transition of the body error from row k to k + 1; f_b (S + 1, 3) its specific force [m/s^2, body];
    H_f (S + 1, 3, 12) the force's Jacobian in the body error."""

    period: int
    rows: BodyState
    Phi: np.ndarray
    f_b: np.ndarray
    H_f: np.ndarray


def _time_derivative(y: np.ndarray, h: float) -> np.ndarray:
    """dy/dt along axis 0 of rows spaced h: central differences, second-order one-sided at the ends."""
    d = np.empty_like(y)
    d[1:-1] = (y[2:] - y[:-2]) / (2 * h)
    d[0] = (-3 * y[0] + 4 * y[1] - y[2]) / (2 * h)
    d[-1] = (3 * y[-1] - 4 * y[-2] + y[-3]) / (2 * h)
    return d


def fly_nominal(model: FlightModel, kin: FlappingKinematics, state0: BodyState, period: int, t0_s: float, S: int,
                delta: DeltaSchedule | None, wind: Wind | None, eps: float) -> Nominal:
    """The nominal of one period flown from state0 (batch 1) at t0_s with ``delta`` in ``wind``, its
    transition matrices by forward differences (12 flights perturbed by eps along each error axis, one
    batch with the nominal) and its specific force (the model's x_ddot at every row, numpy)."""
    if S < 3:
        raise ParameterError(f"substeps_per_period: the estimator needs at least 3, got {S}")
    starts = oplus(BodyState(*(np.repeat(a, N_BODY + 1, 0) for a in state0)),
                   np.vstack([np.zeros(N_BODY), eps * np.eye(N_BODY)]))
    d = None if delta is None else delta.repeat(N_BODY + 1)
    traj = simulate(model, kin, starts, 1, S, delta=d, t0_s=t0_s, wind=wind)
    if traj.status[0] is not None:
        raise ParameterError(f"estimator: the nominal of period {period} left the envelope: {traj.status[0]}")
    nom = traj.rows_of(0)
    # columns of Phi(k, 0): the perturbed flights' errors from the nominal at every row, / eps
    cols = np.stack([ominus(traj.rows_of(j), nom) for j in range(1, N_BODY + 1)], axis=-1) / eps  # (S+1, 12, 12)
    Phi = np.linalg.solve(np.swapaxes(cols[:-1], 1, 2), np.swapaxes(cols[1:], 1, 2)).swapaxes(1, 2)
    red, _ = accelerations(model, kin, traj.t[0], nom, None if delta is None else delta.repeat(S + 1),
                           winds=batch_winds(wind, S + 1))
    f_b = specific_force_b(nom.R, red.x_ddot, model.params.g)
    h = float(kin.T) / S
    # d x_ddot_k / d error_0 = d/dt of the velocity rows of Phi(k, 0); in the error at row k: times Phi(k, 0)^-1
    dxdd = np.linalg.solve(np.swapaxes(cols, 1, 2), np.swapaxes(_time_derivative(cols[:, _V, :], h), 1, 2)).swapaxes(1, 2)
    H_f = np.einsum("nji,njc->nic", nom.R, dxdd)
    H_f[:, :, _TH] += hat(f_b)
    return Nominal(period, nom, Phi, f_b, H_f)


class Estimate(NamedTuple):
    """The estimate at t_s: the body state (batch 1), the biases b_g [rad/s], b_a [m/s^2] and the error
    covariance P (18, 18) in the order of the error state."""

    t_s: float
    state: BodyState
    b_g: np.ndarray
    b_a: np.ndarray
    P: np.ndarray

    @property
    def sigma(self) -> np.ndarray:
        """(18,) the standard deviations of the error state."""
        return np.sqrt(np.diag(self.P))


class Ekf:
    """The estimator's workspace over one flight. Per period: ``boundary()`` (the estimate the
    controller flies on), ``command(kin, delta)`` (the period's kinematics and Delta, which fly its
    nominal), ``receive(mocap, imu)`` (what the sensors measured in it)."""

    def __init__(self, model: FlightModel, T_s: float, S: int, sensors: SensorConfig, config: EstimatorConfig,
                 mean0: BodyState, wind: Wind | None = None) -> None:
        sensors.check_timing(T_s / S, T_s)
        self.model, self.T_s, self.S, self.h = model, float(T_s), int(S), float(T_s) / S
        self.sensors, self.config, self.wind = sensors, config, wind
        c, m, imu = config, sensors.mocap, sensors.imu
        self._R_mocap = np.diag(np.maximum(np.r_[np.full(3, m.sigma_x_m), np.full(3, m.sigma_theta_rad)] ** 2, _VAR_FLOOR))
        self._R_imu = np.diag(np.maximum(np.r_[np.full(3, imu.sigma_gyro_radps), np.full(3, imu.sigma_accel_mps2)] ** 2,
                                         _VAR_FLOOR))
        q = np.r_[np.zeros(6), np.full(3, c.accel_noise_mps2_rts), np.full(3, c.angular_noise_radps2_rts),
                  np.full(3, imu.gyro_walk_radps_rts), np.full(3, imu.accel_walk_mps2_rts)] ** 2
        self._Q = np.diag(q * self.h)
        prior = np.r_[np.full(3, c.prior_x_m), np.full(3, c.prior_theta_rad), np.full(3, c.prior_v_mps),
                      np.full(3, c.prior_omega_radps), imu.gyro_bias_radps, imu.accel_bias_mps2]
        self._mean0 = mean0
        self._nominals: list[Nominal] = []
        self._k = -1  # the committed substep: every measurement at or before it is applied
        self._chart = 0  # the nominal the error is about
        self._d = np.zeros(N_ERR)
        self._P = np.diag(np.maximum(prior ** 2, _VAR_FLOOR))
        self._mocap: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {}
        self._imu: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self.last: Estimate | None = None
        self._boundary_of = -1  # the period whose boundary() was the last call

    # -- the per-period calls ---------------------------------------------------------------------------

    def boundary(self) -> Estimate:
        """The estimate at the boundary of the period about to be flown (p S), from every measurement
        delivered by then: the committed filter advanced to t - delay, carried forward by the IMU."""
        p = len(self._nominals)
        k_now = p * self.S
        self._boundary_of = p
        if p == 0:
            self.last = Estimate(0.0, self._mean0, self._d[_BG].copy(), self._d[_BA].copy(), self._P.copy())
            return self.last
        k_c = int(np.floor((k_now * self.h - self.sensors.mocap.delay_s) / self.h + 1e-9))
        self._advance(max(min(k_c, k_now), self._k))
        d, P, chart = self._d.copy(), self._P.copy(), self._chart
        for k in range(self._k + 1, k_now + 1):
            d, P, chart = self._step(d, P, chart, k)
            if k in self._imu:
                d, P = self._update_imu(d, P, chart, k)
        self.last = self._estimate(d, P, chart, k_now)
        return self.last

    def command(self, kin: FlappingKinematics, delta: DeltaSchedule | None) -> None:
        """The period that starts at the last boundary flies ``kin`` with ``delta``: fly its nominal."""
        p = len(self._nominals)
        if self._boundary_of != p:
            raise ParameterError("estimator: command() must follow boundary() once per period")
        self._nominals.append(fly_nominal(self.model, kin, self.last.state, p, self.last.t_s, self.S, delta, self.wind,
                                          self.config.fd_step))

    def receive(self, mocap: MocapSamples, imu: ImuSamples) -> None:
        """Measurements of the period just flown (applied in time order as they are delivered)."""
        for k, x, R in zip(mocap.k, mocap.x_m, mocap.R_wb):
            self._mocap.setdefault(int(k), []).append((x, R))
        for k, w, f in zip(imu.k, imu.omega_b, imu.f_b):
            self._imu[int(k)] = (w, f)

    # -- the filter ------------------------------------------------------------------------------------

    def _advance(self, k_target: int) -> None:
        """Apply every measurement up to k_target (all of them are delivered by now) to the committed filter."""
        d, P, chart = self._d, self._P, self._chart
        for k in range(self._k + 1, k_target + 1):
            d, P, chart = self._step(d, P, chart, k)
            if k in self._imu:
                d, P = self._update_imu(d, P, chart, k)
                del self._imu[k]
            for x, R in self._mocap.pop(k, []):
                d, P = self._update_mocap(d, P, chart, k, x, R)
        self._d, self._P, self._chart, self._k = d, P, chart, max(self._k, k_target)

    def _row(self, chart: int, k: int) -> tuple[Nominal, int]:
        nom = self._nominals[chart]
        return nom, k - chart * self.S

    def _step(self, d, P, chart: int, k: int):
        """Propagate (d, P) from substep k - 1 to k (k = 0: the prior, nothing to propagate)."""
        if k == 0:
            return d, P, chart
        q = (k - 1) // self.S
        if q != chart:  # entering period q: the error about its nominal
            old, new = self._nominals[chart], self._nominals[q]
            X = oplus(old.rows.index(self.S), d[None, :N_BODY])
            d = d.copy()
            d[:N_BODY] = ominus(X, new.rows.index(0))[0]
            chart = q
        nom, r = self._row(chart, k - 1)
        F = np.eye(N_ERR)
        F[:N_BODY, :N_BODY] = nom.Phi[r]
        return F @ d, F @ P @ F.T + self._Q, chart

    def _update(self, d, P, H: np.ndarray, z: np.ndarray, Rn: np.ndarray):
        """Kalman update with innovation z (m,), Jacobian H (m, 18), noise Rn (m, m), Joseph form."""
        S = H @ P @ H.T + Rn
        K = np.linalg.solve(S, H @ P).T
        A = np.eye(N_ERR) - K @ H
        return d + K @ z, A @ P @ A.T + K @ Rn @ K.T

    def _update_imu(self, d, P, chart: int, k: int):
        nom, r = self._row(chart, k)
        w, f = self._imu[k]
        H = np.zeros((6, N_ERR))
        H[0:3, _W] = np.eye(3)
        H[0:3, _BG] = np.eye(3)
        H[3:6, :N_BODY] = nom.H_f[r]
        H[3:6, _BA] = np.eye(3)
        z = np.r_[w - nom.rows.Omega[r], f - nom.f_b[r]] - H @ d
        return self._update(d, P, H, z, self._R_imu)

    def _update_mocap(self, d, P, chart: int, k: int, x: np.ndarray, R: np.ndarray):
        nom, r = self._row(chart, k)
        H = np.zeros((6, N_ERR))
        H[0:3, _X] = np.eye(3)
        H[3:6, _TH] = np.eye(3)
        theta = rotation_vector(R[None], nom.rows.R[r:r + 1])[0]
        z = np.r_[x - nom.rows.x[r], theta] - H @ d
        return self._update(d, P, H, z, self._R_mocap)

    def _estimate(self, d, P, chart: int, k: int) -> Estimate:
        nom, r = self._row(chart, k)
        state = oplus(nom.rows.index(r), d[None, :N_BODY])
        return Estimate(k * self.h, state, d[_BG].copy(), d[_BA].copy(), P)
