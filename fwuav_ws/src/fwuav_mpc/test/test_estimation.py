"""The estimator (fwuav_sim/estimation, docs/sensing.md) on flights of the closed loop: its fixed point is
the truth, it converges on noiseless measurements, its errors on noisy ones lie within its own
covariance, and a flight on estimated state is deterministic and judged against the truth."""
import numpy as np
import pytest

from fwuav_sim.estimation import onboard as onboard_module
from fwuav_sim.estimation.ekf import N_BODY, EstimatorConfig, ominus
from fwuav_sim.estimation.onboard import Sensing
from fwuav_sim.model.sensors import ImuConfig, MocapConfig, SensorConfig
from fwuav_sim.scenario import load_scenario
from fwuav_sim.session import Session, SimSettings

from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.loop import fly
from fwuav_mpc.control.registry import make_controller

QUIET = SensorConfig(MocapConfig(sigma_x_m=0.0, sigma_theta_rad=0.0),
                     ImuConfig(sigma_gyro_radps=0.0, sigma_accel_mps2=0.0, gyro_bias_radps=(0.0, 0.0, 0.0),
                               accel_bias_mps2=(0.0, 0.0, 0.0), gyro_walk_radps_rts=0.0, accel_walk_mps2_rts=0.0))


@pytest.fixture(scope="module")
def commands():
    """The commands of the real-time MPC's flight on the true state from the paper's initial state."""
    return [c.delta for c in fly(make_controller("rt-mpc", ControlSetup()), 20).commands]


def replay(commands, sensing: Sensing, periods: int):
    """The estimator beside a plant flying ``commands``: its error (estimate (-) truth) and sigmas at every
    boundary, each (periods, 12)."""
    sc = load_scenario("paper_initial")
    session = Session(sc, SimSettings())
    ob = sensing.onboard(sc.model, session.T_s, 100, session.state, None)
    err, sig, cov = [], [], []
    for knots in commands[:periods]:
        e = ob.boundary()
        err.append(ominus(e.state, session.state)[0])
        sig.append(e.sigma[:N_BODY])
        cov.append(e.P[:N_BODY, :N_BODY])
        delta = session.schedule(knots)
        ob.command(sc.kinematics, delta)
        out = session.fly_period(knots)
        ob.flown(out.period_index, out.t, out.state, out.n_valid, sc.model, sc.kinematics, delta, None)
    replay.covariances = np.array(cov)  # (periods, 12, 12), for the NEES
    return np.array(err), np.array(sig)


def test_started_on_the_truth_with_noiseless_sensors_the_estimate_stays_the_truth(commands, monkeypatch):
    monkeypatch.setattr(onboard_module, "initial_fix", lambda truth, config, seed: truth)
    err, _ = replay(commands, Sensing(QUIET, assumed=SensorConfig()), 8)
    assert np.abs(err).max() < 1e-12


#: an initial fix far off (2 mm, 0.3 deg, 1 cm/s, 3 deg/s per axis), the biases known (a constant estimated
#: from noiseless data converges only as 1/t: its prior's weight)
FAR = EstimatorConfig(prior_x_m=2e-3, prior_theta_rad=5e-3, prior_v_mps=0.01, prior_omega_radps=0.05)


def test_on_noiseless_sensors_the_estimate_converges_to_the_truth(commands):
    # the estimator is told its sensors are ten times quieter than Flappy's (they are silent): it weighs
    # the measurements against its model as it would quiet ones (with Flappy's figures it converges
    # as its process noise lets it forget the initial fix: 8e-6 after 24 periods, measured)
    m, i = MocapConfig(), ImuConfig()
    quiet_sheet = SensorConfig(MocapConfig(sigma_x_m=m.sigma_x_m / 10, sigma_theta_rad=m.sigma_theta_rad / 10),
                               ImuConfig(sigma_gyro_radps=i.sigma_gyro_radps / 10, sigma_accel_mps2=i.sigma_accel_mps2 / 10,
                                         gyro_bias_radps=(0.0, 0.0, 0.0), accel_bias_mps2=(0.0, 0.0, 0.0),
                                         gyro_walk_radps_rts=0.0, accel_walk_mps2_rts=0.0))
    err, _ = replay(commands, Sensing(QUIET, FAR, assumed=quiet_sheet), 20)
    worst = np.abs(err).max(axis=1)
    assert worst[0] > 1e-2  # the initial fix is off
    assert np.all(worst[10:] < 1e-6)
    assert worst[-1] < 1e-7 and np.all(worst[-5:] < worst[-10:-5].min())  # and still falling


def test_on_noisy_sensors_the_error_lies_within_the_estimators_covariance(commands):
    z, nees = [], []
    for seed in range(4):
        e, s = replay(commands, Sensing(SensorConfig(seed=seed)), 12)
        z.append(np.abs(e[1:] / s[1:]))
        nees += [float(x @ np.linalg.solve(P, x)) for x, P in zip(e[1:], replay.covariances[1:])]
    z = np.concatenate(z)
    assert np.mean(z <= 3.0) >= 0.95  # within the 3-sigma bounds (99.7 % for a Gaussian of this covariance)
    # and the covariance is the error's: the mean normalized estimation error squared e^T P^-1 e per dimension is
    # 1 for a consistent filter, above for an overconfident one, below for one so wide anything fits
    nees = np.mean(nees) / N_BODY  # measured 0.73: a little conservative (0.99 on the diagonal alone)
    assert 0.5 <= nees <= 1.5, nees


def test_a_flight_on_estimated_state_is_judged_against_the_truth_and_repeats_bit_for_bit():
    controller = make_controller("rt-mpc", ControlSetup())
    truth = fly(controller, 3)
    controller.reset()
    a = fly(controller, 3, sensing=Sensing(SensorConfig(seed=3)))
    controller.reset()
    b = fly(controller, 3, sensing=Sensing(SensorConfig(seed=3)))
    controller.reset()
    c = fly(controller, 3, sensing=Sensing(SensorConfig(seed=4)))
    assert a.errors[0] == truth.errors[0]  # boundary 0 is the same true state
    assert a.estimate_error.shape == (3, N_BODY) and np.all(a.estimate_error[0] != 0)
    assert a.errors == b.errors and np.array_equal(a.estimate_error, b.estimate_error)
    assert a.errors[1:] != c.errors[1:]
    assert a.errors[1:] != truth.errors[1:]


def test_the_nominals_transition_and_force_jacobian_equal_finite_differences_of_the_model():
    from fwuav_sim.estimation.ekf import fly_nominal, oplus
    from fwuav_sim.model.sensors import true_specific_force
    from fwuav_sim.model.simulate import simulate

    sc = load_scenario("hover_abdomen")
    nom = fly_nominal(sc.model, sc.kinematics, sc.state0, 0, 100, 100, None, None, 1e-6)
    rng = np.random.default_rng(0)
    for group in (slice(3, 6), slice(6, 9), slice(9, 12)):  # attitude, velocity, rate: each alone
        d0 = np.zeros(N_BODY)
        d0[group] = rng.standard_normal(3) * 1e-7
        tr = simulate(sc.model, sc.kinematics, oplus(sc.state0, d0[None]), 1, 100)
        actual = ominus(tr.rows_of(0), nom.rows)
        linear = [d0]
        for Phi in nom.Phi:
            linear.append(Phi @ linear[-1])
        assert np.abs(actual - np.array(linear)).max() < 1e-3 * np.abs(actual).max()
        df = true_specific_force(sc.model, sc.kinematics, tr.t[0], tr.rows_of(0), None, None) - nom.f_b
        rel = np.linalg.norm(df - np.einsum("nij,nj->ni", nom.H_f, actual), axis=1) / np.abs(df).max()
        assert np.median(rel) < 0.01 and np.percentile(rel, 90) < 0.1  # (time derivative of sampled rows)


def test_the_accelerometer_bias_is_learned(commands):
    big = SensorConfig(imu=ImuConfig(accel_bias_mps2=(0.5, 0.5, 0.5)), seed=2)
    sc = load_scenario("paper_initial")
    session = Session(sc, SimSettings())
    ob = Sensing(big).onboard(sc.model, session.T_s, 100, session.state, None)
    first = None
    for knots in commands[:12]:
        e = ob.boundary()
        miss = np.linalg.norm(e.b_a - ob.sensors.b_a)
        first = miss if first is None else first
        delta = session.schedule(knots)
        ob.command(sc.kinematics, delta)
        out = session.fly_period(knots)
        ob.flown(out.period_index, out.t, out.state, out.n_valid, sc.model, sc.kinematics, delta, None)
    assert first > 0.3 and miss < 0.3 * first


def test_a_boundary_estimate_uses_no_motion_capture_delivered_after_it(commands):
    """Motion capture measured in the last delay before boundary 4 is delivered after it: replaced by nonsense,
    the estimate at boundary 4 keeps its bits (the estimator waited for it), and the one at boundary 5 changes
    (it is used once delivered)."""
    from fwuav_sim.model.sensors import MocapSamples

    def run(spoil: bool):
        sc = load_scenario("paper_initial")
        session = Session(sc, SimSettings())
        ob = Sensing(SensorConfig(seed=1)).onboard(sc.model, session.T_s, 100, session.state, None)
        out = []
        receive = ob.ekf.receive
        for p, knots in enumerate(commands[:6]):
            out.append(ob.boundary().state)
            delta = session.schedule(knots)
            ob.command(sc.kinematics, delta)
            flown = session.fly_period(knots)
            if spoil and p == 3:
                def spoiled(mocap, imu, t_next=flown.t[-1]):
                    late = mocap.available_s > t_next + 1e-12
                    assert late.any()
                    return receive(MocapSamples(mocap.k, mocap.t_s, mocap.available_s,
                                                np.where(late[:, None], mocap.x_m + 0.01, mocap.x_m), mocap.R_wb), imu)
                ob.ekf.receive = spoiled
            ob.flown(flown.period_index, flown.t, flown.state, flown.n_valid, sc.model, sc.kinematics, delta, None)
            ob.ekf.receive = receive
        return out

    clean, spoiled = run(False), run(True)
    for p in range(5):
        assert all(np.array_equal(a, b) for a, b in zip(clean[p], spoiled[p])), p
    assert not np.array_equal(clean[5].x, spoiled[5].x)
