"""The sensor models (model/sensors.py, docs/sensing.md): sampling grid, delivery delay, noise and bias
statistics against their configured sigmas, seeds, refusals."""
import math

import numpy as np
import pytest

from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.sensors import ImuConfig, MocapConfig, SensorConfig, Sensors, sample_substeps

T_S = 0.085
H_S = T_S / 100


def _still(n: int):
    """n rows of a body at rest at the origin, level: R = I, x = 0, Omega = 0, f = 0."""
    return np.arange(n), np.broadcast_to(np.eye(3), (n, 3, 3)), np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3))


def test_a_sensor_samples_the_first_substep_at_or_after_each_n_over_rate():
    for rate in (200.0, 1000.0, 1.0 / H_S, 333.3):
        k = sample_substeps(rate, H_S, 0, 5000)
        n = np.arange(len(k))
        assert np.all(k * H_S >= n / rate - 1e-9 * H_S)  # not before its instant
        assert np.all((k - 1) * H_S < n / rate)  # and the first substep that is not
        assert len(k) == math.floor(5000 * H_S * rate + 1e-9) + 1
    # split in pieces, the same samples
    pieces = np.concatenate([sample_substeps(200.0, H_S, a, a + 99) for a in range(0, 1000, 100)])
    assert np.array_equal(pieces, sample_substeps(200.0, H_S, 0, 999))


def test_motion_capture_is_delivered_its_delay_after_the_instant_it_measures():
    s = Sensors(SensorConfig(), H_S, T_S)
    mocap, imu = s.measure(*_still(101))
    assert np.allclose(mocap.available_s - mocap.t_s, 0.030)
    assert np.allclose(mocap.t_s, mocap.k * H_S) and np.allclose(imu.t_s, imu.k * H_S)


def test_noise_has_the_configured_sigmas_and_biases_walk_at_their_intensity():
    imu = ImuConfig(gyro_bias_radps=(0.0, 0.0, 0.0), accel_bias_mps2=(0.0, 0.0, 0.0), gyro_walk_radps_rts=0.0,
                    accel_walk_mps2_rts=0.0)
    s = Sensors(SensorConfig(imu=imu, seed=4), H_S, T_S)
    mocap, meas = s.measure(*_still(200_000))
    n_m, n_i = len(mocap.k), len(meas.k)
    tol = lambda n: 5.0 / math.sqrt(2 * n)  # noqa: E731  # 5 standard errors of a sample sigma
    assert abs(mocap.x_m.std() / 1e-4 - 1) < tol(3 * n_m)
    from fwuav_sim.tracking import rotation_vector
    theta = rotation_vector(mocap.R_wb, np.broadcast_to(np.eye(3), mocap.R_wb.shape))
    assert abs(theta.std() / 0.005 - 1) < tol(3 * n_m)
    assert abs(meas.omega_b.std() / math.radians(3) - 1) < tol(3 * n_i)
    assert abs(meas.f_b.std() / 0.5 - 1) < tol(3 * n_i)
    # a random walk alone: increments of sigma_walk sqrt(dt)
    walk = ImuConfig(sigma_gyro_radps=0.0, sigma_accel_mps2=0.0, gyro_bias_radps=(0.0, 0.0, 0.0),
                     accel_bias_mps2=(0.0, 0.0, 0.0), gyro_walk_radps_rts=0.01, accel_walk_mps2_rts=0.02)
    _, m2 = Sensors(SensorConfig(imu=walk, seed=5), H_S, T_S).measure(*_still(200_000))
    dt = np.diff(m2.t_s)[:, None]
    for b, sigma in ((m2.b_g, 0.01), (m2.b_a, 0.02)):
        z = np.diff(b, axis=0) / np.sqrt(dt)
        assert abs(z.std() / sigma - 1) < tol(z.size)
        assert np.allclose(np.diff(m2.omega_b if sigma == 0.01 else m2.f_b, axis=0), np.diff(b, axis=0))


def test_initial_biases_are_drawn_with_their_sigmas():
    draws = np.array([Sensors(SensorConfig(seed=s), H_S, T_S).b_g for s in range(2000)])
    assert np.allclose(draws.std(0) / np.array([0.02, 0.03, 0.015]), 1, atol=5 / math.sqrt(4000))


def test_the_same_seed_gives_the_same_bits_in_pieces_or_whole():
    a = Sensors(SensorConfig(seed=7), H_S, T_S)
    whole = a.measure(*_still(1000))
    b = Sensors(SensorConfig(seed=7), H_S, T_S)
    k, R, x, w, f = _still(1000)
    first, second = b.measure(k[:400], R[:400], x[:400], w[:400], f[:400]), b.measure(k[400:], R[400:], x[400:], w[400:], f[400:])
    for u, p, q in zip(whole, first, second):
        for a, b1, b2 in zip(u, p, q):
            assert np.array_equal(a, np.concatenate([b1, b2]))
    other = Sensors(SensorConfig(seed=8), H_S, T_S).measure(*_still(1000))
    assert not np.array_equal(whole[1].omega_b, other[1].omega_b)
    again = Sensors(SensorConfig(seed=7), H_S, T_S).measure(*_still(1000))
    for u, v in zip(whole, again):
        for p, q in zip(u, v):
            assert np.array_equal(p, q)


def test_rows_must_continue_where_the_last_measurement_ended():
    s = Sensors(SensorConfig(), H_S, T_S)
    s.measure(*_still(10))
    with pytest.raises(ParameterError, match="continue at substep 10"):
        s.measure(*_still(10))


@pytest.mark.parametrize("make, field", [
    (lambda: MocapConfig(sigma_x_m=-1e-4), "sigma_x_m"),
    (lambda: MocapConfig(sigma_theta_rad=float("nan")), "sigma_theta_rad"),
    (lambda: MocapConfig(delay_s=-0.01), "delay_s"),
    (lambda: MocapConfig(rate_hz=0.0), "rate_hz"),
    (lambda: ImuConfig(sigma_gyro_radps=-0.1), "sigma_gyro_radps"),
    (lambda: ImuConfig(accel_bias_mps2=(0.1, -0.1, 0.0)), "accel_bias_mps2"),
    (lambda: ImuConfig(gyro_walk_radps_rts=-1.0), "gyro_walk_radps_rts"),
    (lambda: SensorConfig(seed=-1), "seed"),
    (lambda: Sensors(SensorConfig(mocap=MocapConfig(delay_s=0.085)), H_S, T_S), "mocap.delay_s"),
    (lambda: Sensors(SensorConfig(imu=ImuConfig(rate_hz=2000.0)), H_S, T_S), "imu.rate_hz"),
    (lambda: Sensors(SensorConfig(mocap=MocapConfig(rate_hz=1200.0)), H_S, T_S), "mocap.rate_hz"),
])
def test_bad_sensor_settings_are_refused_naming_the_field(make, field):
    with pytest.raises(ParameterError) as exc:
        make()
    assert str(exc.value).startswith(f"{field}: must")
