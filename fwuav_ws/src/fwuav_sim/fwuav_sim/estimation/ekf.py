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
from fwuav_sim.model.sensors import ImuSamples, MocapSamples, SensorConfig, true_specific_force
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState, FlightModel
from fwuav_sim.model.wind import Wind
from fwuav_sim.model.wind import _finite
from fwuav_sim.tracking import rotation_vector

N_BODY = 12  #: dx, dtheta, dv, dOmega
N_ERR = 18  #: and b_g, b_a
_X, _TH, _V, _W, _BG, _BA = (slice(3 * i, 3 * i + 3) for i in range(6))
#: when the nominal is flown again from the estimate: at every boundary, or also after every motion capture
RELINEARIZE = ("period", "mean", "mocap")
_VAR_FLOOR = 1e-24  #: a variance of 0 (a noiseless sensor) as this, so that every innovation is invertible


@dataclass(frozen=True)
class EstimatorConfig:
    """The estimator's tuning; the sensors' noise it assumes is their SensorConfig's (a data sheet).

    accel_noise_mps2_rts, angular_noise_radps2_rts: intensity of the accelerations the model does not
    predict (process noise on x_dot and Omega) [m/s^2/sqrt(s)], [rad/s^2/sqrt(s)];
    prior_*: sigma of the initial estimate's error per axis (x [m], theta [rad], x_dot [m/s], Omega [rad/s]);
    defaults: the sigmas the estimator reaches in steady hover (docs/sensing.md). The biases start at 0 with
    the data sheet's sigmas (SensorConfig: they are learned in flight). fd_step: the perturbation of the finite differences.
    relinearize: after a motion-capture update, fly the estimate's mean again to the period's end ("mean",
    one flight; the Jacobians stay the boundary's), the whole nominal with its Jacobians ("mocap", 13
    flights) or nothing ("period": the error is carried linearly to the next boundary; its growth of
    ~20x a period outruns the linearization, measured)."""

    accel_noise_mps2_rts: float = 1e-3
    angular_noise_radps2_rts: float = 1e-2
    prior_x_m: float = 5e-5
    prior_theta_rad: float = 1e-3
    prior_v_mps: float = 1e-3
    prior_omega_radps: float = 0.01
    fd_step: float = 1e-6
    relinearize: str = "mean"

    def __post_init__(self) -> None:
        for name in ("accel_noise_mps2_rts", "angular_noise_radps2_rts", "prior_x_m", "prior_theta_rad",
                     "prior_v_mps", "prior_omega_radps"):
            object.__setattr__(self, name, _finite(name, getattr(self, name), 0.0))
        object.__setattr__(self, "fd_step", _finite("fd_step", self.fd_step, 0.0, strict=True))
        if self.relinearize not in RELINEARIZE:
            raise ParameterError(f"relinearize: must be one of {', '.join(RELINEARIZE)}, got {self.relinearize!r}")


def prior_sigmas(config: EstimatorConfig, sensors: SensorConfig) -> np.ndarray:
    """(18,) the initial estimate's sigmas in the order of the error state: the body's from ``config``, the
    biases' from the data sheet ``sensors``."""
    c = config
    return np.r_[np.full(3, c.prior_x_m), np.full(3, c.prior_theta_rad), np.full(3, c.prior_v_mps),
                 np.full(3, c.prior_omega_radps), sensors.imu.gyro_bias_radps, sensors.imu.accel_bias_mps2]


def oplus(s: BodyState, d: np.ndarray) -> BodyState:
    """s (+) d: the state at body error d (B, 12) from s (batch B)."""
    return BodyState(s.x + d[:, _X], s.R @ expm_so3(d[:, _TH]), s.x_dot + d[:, _V], s.Omega + d[:, _W])


def ominus(s: BodyState, ref: BodyState) -> np.ndarray:
    """s (-) ref: the body error (B, 12) of s from ref (s = ref (+) error)."""
    return np.concatenate([s.x - ref.x, rotation_vector(s.R, ref.R), s.x_dot - ref.x_dot, s.Omega - ref.Omega], 1)


class Nominal(NamedTuple):
    """A nominal of n substeps from substep k0 (a boundary, or where it was flown again within the
    period): rows (BodyState, batch n + 1); Phi (n, 12, 12) the transition of the body error from row r to
    r + 1; f_b (n + 1, 3) its specific force [m/s^2, body]; H_f (n + 1, 3, 12) the force's Jacobian in the
    body error."""

    k0: int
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


def fly_nominal(model: FlightModel, kin: FlappingKinematics, state0: BodyState, k0: int, n: int, S: int,
                delta: DeltaSchedule | None, wind: Wind | None, eps: float) -> Nominal:
    """The nominal of n >= 2 substeps (of S a period) flown from state0 (batch 1) at substep k0 with ``delta``
    in ``wind``, its transition matrices by forward differences (12 flights perturbed by eps along each
    error axis, one batch with the nominal) and its specific force (the model's x_ddot at every row, numpy)."""
    if n < 2:
        raise ParameterError(f"estimator: a nominal needs at least 2 substeps, got {n}")
    h = float(kin.T) / S
    starts = oplus(BodyState(*(np.repeat(a, N_BODY + 1, 0) for a in state0)),
                   np.vstack([np.zeros(N_BODY), eps * np.eye(N_BODY)]))
    d = None if delta is None else delta.repeat(N_BODY + 1)
    traj = simulate(model, kin, starts, n / S, S, delta=d, t0_s=k0 * h, wind=wind)
    if traj.status[0] is not None:
        raise ParameterError(f"estimator: the nominal from substep {k0} left the envelope: {traj.status[0]}")
    nom = traj.rows_of(0)
    # columns of Phi(k, 0): the perturbed flights' errors from the nominal at every row, / eps
    cols = np.stack([ominus(traj.rows_of(j), nom) for j in range(1, N_BODY + 1)], axis=-1) / eps  # (S+1, 12, 12)
    Phi = np.linalg.solve(np.swapaxes(cols[:-1], 1, 2), np.swapaxes(cols[1:], 1, 2)).swapaxes(1, 2)
    f_b = true_specific_force(model, kin, traj.t[0], nom, delta, wind)
    # d x_ddot_k / d error_0 = d/dt of the velocity rows of Phi(k, 0); in the error at row k: times Phi(k, 0)^-1
    dxdd = np.linalg.solve(np.swapaxes(cols, 1, 2), np.swapaxes(_time_derivative(cols[:, _V, :], h), 1, 2)).swapaxes(1, 2)
    H_f = np.einsum("nji,njc->nic", nom.R, dxdd)
    H_f[:, :, _TH] += hat(f_b)
    return Nominal(k0, nom, Phi, f_b, H_f)


def refly_mean(model: FlightModel, kin: FlappingKinematics, state: BodyState, nominal: Nominal, k: int, S: int,
               delta: DeltaSchedule | None, wind: Wind | None) -> Nominal:
    """``nominal`` from substep k on, its rows flown again from ``state`` (batch 1; one flight, no finite
    differences): the transition matrices and force Jacobian stay the nominal's, its specific force moves
    by that Jacobian times the rows' difference (the accelerometer's prediction to first order)."""
    r = k - nominal.k0
    n = len(nominal.Phi) - r
    traj = simulate(model, kin, state, n / S, S, delta=delta, t0_s=k * float(kin.T) / S, wind=wind)
    if traj.status[0] is not None:
        raise ParameterError(f"estimator: the nominal from substep {k} left the envelope: {traj.status[0]}")
    rows = traj.rows_of(0)
    moved = np.einsum("nij,nj->ni", nominal.H_f[r:], ominus(rows, nominal.rows.index(np.arange(r, r + n + 1))))
    return Nominal(k, rows, nominal.Phi[r:], nominal.f_b[r:] + moved, nominal.H_f[r:])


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
                 mean0: BodyState, wind: Wind | None = None,
                 bias0: tuple[np.ndarray, np.ndarray] = (np.zeros(3), np.zeros(3))) -> None:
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
        prior = prior_sigmas(c, sensors)
        self._mean0 = mean0
        self._segments: list[Nominal] = []  # in the order flown; each period's first one starts at its boundary
        self._inputs: list[tuple[FlappingKinematics, DeltaSchedule | None]] = []  # per period: what it flies
        self._k = -1  # the committed substep: every measurement at or before it is applied
        self._chart: Nominal | None = None  # the nominal the committed error is about
        self._d = np.zeros(N_ERR)
        self._d[_BG], self._d[_BA] = bias0
        self._P = np.diag(np.maximum(prior ** 2, _VAR_FLOOR))
        self._mocap: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {}
        self._imu: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self.last: Estimate | None = None
        self._boundary_of = -1  # the period whose boundary() was the last call

    # -- the per-period calls ---------------------------------------------------------------------------

    def boundary(self) -> Estimate:
        """The estimate at the boundary of the period about to be flown (p S), from every measurement
        delivered by then: the committed filter advanced to t - delay, carried forward by the IMU."""
        p = len(self._inputs)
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
        p = len(self._inputs)
        if self._boundary_of != p:
            raise ParameterError("estimator: command() must follow boundary() once per period")
        self._inputs.append((kin, delta))
        self._segments.append(self._fly(self.last.state, p * self.S))
        if self._chart is None:
            self._chart = self._segments[0]

    def receive(self, mocap: MocapSamples, imu: ImuSamples) -> None:
        """Measurements of the period just flown (applied in time order as they are delivered)."""
        for k, x, R in zip(mocap.k, mocap.x_m, mocap.R_wb):
            self._mocap.setdefault(int(k), []).append((x, R))
        for k, w, f in zip(imu.k, imu.omega_b, imu.f_b):
            self._imu[int(k)] = (w, f)

    # -- the filter ------------------------------------------------------------------------------------

    def _fly(self, state: BodyState, k0: int) -> Nominal:
        """The nominal from ``state`` at substep k0 to the end of its period."""
        kin, delta = self._inputs[k0 // self.S]
        n = (k0 // self.S + 1) * self.S - k0
        return fly_nominal(self.model, kin, state, k0, n, self.S, delta, self.wind, self.config.fd_step)

    def _advance(self, k_target: int) -> None:
        """Apply every measurement up to k_target (all of them are delivered by now) to the committed filter;
        after a motion-capture update, fly the nominal again from the corrected estimate (``relinearize``)."""
        d, P, chart = self._d, self._P, self._chart
        for k in range(self._k + 1, k_target + 1):
            d, P, chart = self._step(d, P, chart, k)
            if k in self._imu:
                d, P = self._update_imu(d, P, chart, k)
                del self._imu[k]
            corrected = False
            for x, R in self._mocap.pop(k, []):
                d, P = self._update_mocap(d, P, chart, k, x, R)
                corrected = True
            if (corrected and self.config.relinearize != "period" and k // self.S < len(self._inputs)
                    and (k // self.S + 1) * self.S - k >= 2):  # (at a boundary: the next period's own nominal)
                state = self._estimate(d, P, chart, k).state
                if self.config.relinearize == "mocap":
                    chart = self._fly(state, k)
                else:
                    kin, delta = self._inputs[k // self.S]
                    chart = refly_mean(self.model, kin, state, self._segment(k), k, self.S, delta, self.wind)
                self._segments.append(chart)
                d = d.copy()
                d[:N_BODY] = 0.0
        self._d, self._P, self._chart, self._k = d, P, chart, max(self._k, k_target)
        first = min(self._k, k_target) // self.S * self.S  # forget the nominals of periods done
        self._segments = [g for g in self._segments if g.k0 + len(g.Phi) > first or g is chart]

    def _segment(self, k_step: int) -> Nominal:
        """The latest nominal that flies the step from substep k_step to k_step + 1."""
        for g in reversed(self._segments):
            if g.k0 <= k_step < g.k0 + len(g.Phi):
                return g
        raise ParameterError(f"estimator: no nominal flies substep {k_step} (a period without command())")

    def _step(self, d, P, chart: Nominal | None, k: int):
        """Propagate (d, P) from substep k - 1 to k (k = 0: the prior, nothing to propagate)."""
        if k == 0:
            return d, P, chart
        g = self._segment(k - 1)
        if g is not chart:  # onto another nominal: the same state as an error about it
            X = oplus(chart.rows.index(k - 1 - chart.k0), d[None, :N_BODY])
            d = d.copy()
            d[:N_BODY] = ominus(X, g.rows.index(k - 1 - g.k0))[0]
            chart = g
        F = np.eye(N_ERR)
        F[:N_BODY, :N_BODY] = g.Phi[k - 1 - g.k0]
        return F @ d, F @ P @ F.T + self._Q, chart

    def _update(self, d, P, H: np.ndarray, z: np.ndarray, Rn: np.ndarray):
        """Kalman update with innovation z (m,), Jacobian H (m, 18), noise Rn (m, m), Joseph form."""
        S = H @ P @ H.T + Rn
        K = np.linalg.solve(S, H @ P).T
        A = np.eye(N_ERR) - K @ H
        return d + K @ z, A @ P @ A.T + K @ Rn @ K.T

    def _update_imu(self, d, P, chart: Nominal, k: int):
        r = k - chart.k0
        w, f = self._imu[k]
        H = np.zeros((6, N_ERR))
        H[0:3, _W] = np.eye(3)
        H[0:3, _BG] = np.eye(3)
        H[3:6, :N_BODY] = chart.H_f[r]
        H[3:6, _BA] = np.eye(3)
        z = np.r_[w - chart.rows.Omega[r], f - chart.f_b[r]] - H @ d
        return self._update(d, P, H, z, self._R_imu)

    def _update_mocap(self, d, P, chart: Nominal, k: int, x: np.ndarray, R: np.ndarray):
        r = k - chart.k0
        H = np.zeros((6, N_ERR))
        H[0:3, _X] = np.eye(3)
        H[3:6, _TH] = np.eye(3)
        theta = rotation_vector(R[None], chart.rows.R[r:r + 1])[0]
        z = np.r_[x - chart.rows.x[r], theta] - H @ d
        return self._update(d, P, H, z, self._R_mocap)

    def _estimate(self, d, P, chart: Nominal, k: int) -> Estimate:
        state = oplus(chart.rows.index(k - chart.k0), d[None, :N_BODY])
        return Estimate(k * self.h, state, d[_BG].copy(), d[_BA].copy(), P)
