"""The on-board pipeline of one flight in-process: the sensors measure each flown period, the
estimator turns what has been delivered into the state at the next boundary (docs/sensing.md).

What the loop (fwuav_mpc.control.loop.fly) and the simulator node share: the sensors' samples of the
flown rows (their true specific force: model/sensors.true_specific_force) and the estimator's initial fix.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fwuav_sim.estimation.ekf import N_BODY, EstimatorConfig, Estimate, Ekf, oplus, prior_sigmas
from fwuav_sim.model.kinematics import DeltaSchedule, FlappingKinematics
from fwuav_sim.model.sensors import ImuSamples, MocapSamples, SensorConfig, Sensors, true_specific_force
from fwuav_sim.model.state import BodyState, FlightModel
from fwuav_sim.model.wind import Wind


def initial_fix(truth: BodyState, config: EstimatorConfig, seed: int) -> BodyState:
    """The estimator's first estimate of the body: the true initial state (+) a draw of its prior
    (EstimatorConfig.prior_*) from the stream SeedSequence([seed, 3]) (the vehicle seen on the stand). The
    biases start at 0 (Ekf)."""
    draw = np.random.default_rng([seed, 3]).standard_normal(N_BODY) * prior_sigmas(config, SensorConfig())[:N_BODY]
    return oplus(truth, draw[None])


def rms_by_component(error: np.ndarray) -> np.ndarray:
    """(4,) the RMS over samples of |x|, |theta|, |x_dot|, |Omega| of body errors (n, 12) (estimate (-) truth):
    [m], [rad], [m/s], [rad/s]; NaN without a sample."""
    e = np.asarray(error, dtype=float).reshape(-1, N_BODY)
    if len(e) == 0:
        return np.full(4, np.nan)
    return np.sqrt(np.mean(np.sum(e.reshape(-1, 4, 3) ** 2, axis=2), axis=0))


@dataclass(frozen=True)
class Sensing:
    """What ``--sensing noisy`` flies on: the sensors, the estimator's tuning, and the sensors the
    estimator believes it has (None: the same; a noiseless flight's estimator still assumes noise)."""

    sensors: SensorConfig = field(default_factory=SensorConfig)
    estimator: EstimatorConfig = field(default_factory=EstimatorConfig)
    assumed: SensorConfig | None = None

    def onboard(self, model: FlightModel, T_s: float, S: int, truth0: BodyState, wind: Wind | None) -> "Onboard":
        return Onboard(self.sensors, self.estimator, model, T_s, S, truth0, wind, self.assumed)


class Onboard:
    """Sensors and estimator of one flight: ``boundary()`` -> ``command(kin, delta)`` -> the plant flies
    -> ``flown(...)``, once per period. ``model``/``wind``: what the estimator believes (the controller's
    reference model and told wind); the plant's own come with each flown period."""

    def __init__(self, sensors: SensorConfig, config: EstimatorConfig, model: FlightModel, T_s: float, S: int,
                 truth0: BodyState, wind: Wind | None = None, assumed: SensorConfig | None = None) -> None:
        self.sensors = Sensors(sensors, T_s / S, T_s)
        self.S = S
        self.ekf = Ekf(model, T_s, S, assumed or sensors, config, initial_fix(truth0, config, sensors.seed), wind)
        self.mocap: list[MocapSamples] = []
        self.imu: list[ImuSamples] = []

    def boundary(self) -> Estimate:
        return self.ekf.boundary()

    def command(self, kin: FlappingKinematics, delta: DeltaSchedule | None) -> None:
        self.ekf.command(kin, delta)

    def flown(self, period: int, t_s: np.ndarray, rows: BodyState, n_valid: int, model: FlightModel,
              kin: FlappingKinematics, delta: DeltaSchedule | None, wind: Wind | None) -> None:
        """The plant flew ``period``: rows 0..S at t_s (row 0 its boundary, measured with the period before
        except in period 0); n_valid rows before any divergence."""
        first = 0 if period == 0 else 1
        sel = np.arange(first, n_valid)
        if sel.size == 0:
            return
        part = rows.index(sel)
        f_b = true_specific_force(model, kin, t_s[sel], part, delta, wind)
        k = period * self.S + sel
        mocap, imu = self.sensors.measure(k, part.R, part.x, part.Omega, f_b)
        self.mocap.append(mocap)
        self.imu.append(imu)
        self.ekf.receive(mocap, imu)
