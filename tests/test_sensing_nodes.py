"""Sensing over real DDS (docs/sensing.md): ./fwuav demo --sensing noisy runs the simulator with its sensors, the
estimator node and the controller remapped onto the estimate, lock-step. The flight is the in-process flight on
the same sensors (control.loop.fly with sensing), the bag holds the sensors' and the estimator's streams as a ROS
user's tools read them (rosbags, independently of this project's reader), and bad sensor settings are refused."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
PERIODS = 3


@pytest.fixture(scope="module")
def noisy_demo(tmp_path_factory, ros_env):
    out = tmp_path_factory.mktemp("sensing") / "run"
    run = subprocess.run([str(ROOT / "fwuav"), "demo", "--sensing", "noisy", "--sensor-seed", "5", "--periods",
                          str(PERIODS), "-o", str(out)], env=ros_env, capture_output=True, text=True, timeout=900)
    return out, run


def test_the_flight_on_the_estimate_over_dds_is_the_in_process_flight(noisy_demo):
    from fwuav_sim.estimation.onboard import Sensing
    from fwuav_sim.model.sensors import SensorConfig

    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.realtime import RealTimeMpc

    out, run = noisy_demo
    assert run.returncode == 0, run.stdout + run.stderr
    summary = json.loads((out / "summary.json").read_text())
    flown = [b["error_controlled"] for b in summary["boundaries"]]
    inproc = fly(RealTimeMpc(ControlSetup()), PERIODS, sensing=Sensing(SensorConfig(seed=5)))
    # the motion capture's attitude travels as a quaternion: ~1e-16, grown by the closed loop
    np.testing.assert_allclose(flown, inproc.errors, rtol=0, atol=1e-8)
    assert flown[1:] != fly(RealTimeMpc(ControlSetup()), PERIODS).errors[1:]  # not the true state's flight
    s = summary["sensing"]
    assert s["boundaries"] == PERIODS + 1 and s["sensor_seed"] == 5
    from fwuav_sim.estimation.onboard import rms_by_component

    # the summary's errors per period are the in-process estimator's at the boundaries a command answered
    # (the summary has one more: the last boundary)
    by_period = s["estimate_error_by_period"]
    for p, e in enumerate(inproc.estimate_error):
        assert by_period[p]["Omega_radps"] == pytest.approx(np.linalg.norm(e[9:12]), rel=1e-4)
        assert by_period[p]["x_m"] == pytest.approx(np.linalg.norm(e[0:3]), rel=1e-4)
    got = [s["estimate_rms"][k] for k in ("x_m", "theta_rad", "x_dot_mps", "Omega_radps")]
    assert all(g > 0 for g in got) and rms_by_component(inproc.estimate_error).shape == (4,)
    assert "on estimated state (flappy sensors, seed 5)" in run.stdout and (out / "logs" / "estimator.log").is_file()


def test_the_bag_has_the_sensors_and_the_estimate_in_standard_messages(noisy_demo):
    from rosbags.highlevel import AnyReader

    from fwuav_sim.model.sensors import SensorConfig, sample_substeps

    out, run = noisy_demo
    assert run.returncode == 0, run.stdout + run.stderr
    T = json.loads((out / "summary.json").read_text())["flapping_period_s"]
    h = T / 100
    stamps: dict[str, list] = {}
    types: dict[str, str] = {}
    with AnyReader([out / "bag"]) as reader:
        for c in reader.connections:
            types[c.topic] = c.msgtype
        wanted = [c for c in reader.connections if c.topic in ("/fwuav/imu", "/fwuav/mocap/pose", "/fwuav/estimate/error",
                                                               "/fwuav/estimate/boundary_state", "/fwuav/estimate/odometry")]
        for c, t_log, raw in reader.messages(connections=wanted):
            msg = reader.deserialize(raw, c.msgtype)
            stamps.setdefault(c.topic, []).append((msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec, t_log * 1e-9, msg))
    assert types["/fwuav/imu"] == "sensor_msgs/msg/Imu" and types["/fwuav/mocap/pose"] == "geometry_msgs/msg/PoseStamped"
    assert types["/fwuav/estimate/odometry"] == "nav_msgs/msg/Odometry"
    sensors = SensorConfig()
    k_end = PERIODS * 100
    imu = stamps["/fwuav/imu"]
    assert len(imu) == len(sample_substeps(sensors.imu.rate_hz, h, 0, k_end))  # every sample, once
    assert imu[0][2].header.frame_id == "fwuav_body" and imu[0][2].orientation_covariance[0] == -1.0
    assert imu[0][2].angular_velocity_covariance[0] == pytest.approx(sensors.imu.sigma_gyro_radps ** 2)
    mocap = stamps["/fwuav/mocap/pose"]
    delivered = [t for t, _, _ in mocap]
    # delivered by the end: those measured at least the delay before it
    k_last = int(np.floor((k_end * h - sensors.mocap.delay_s) / h + 1e-9))
    assert len(mocap) == len(sample_substeps(sensors.mocap.rate_hz, h, 0, k_last))
    # the IMU is a simulator stream stamped at its substep: logged at its stamp at the earliest (record_node); the
    # motion capture's stamp is the instant measured, its log time the recorder's last /clock when it came
    assert all(t_log >= t - 1e-9 for t, t_log, _ in imu)
    assert all(abs(t / h - round(t / h)) < 1e-6 for t, _, _ in mocap + imu)  # measured at substeps
    assert np.allclose(np.diff(delivered), 1 / sensors.mocap.rate_hz, atol=h)
    errors = [m for _, _, m in stamps["/fwuav/estimate/error"]]
    summary = json.loads((out / "summary.json").read_text())["sensing"]["estimate_error_by_period"]
    assert [m.period_index for m in errors] == [b["period"] for b in summary] == list(range(PERIODS + 1))
    for m, b in zip(errors, summary):  # the node's error of each boundary is the demo's, from the two bag streams
        v = lambda a: np.array([a.x, a.y, a.z])  # noqa: E731
        for field, key in (("position_error", "x_m"), ("attitude_error", "theta_rad"),
                           ("velocity_error", "x_dot_mps"), ("angular_velocity_error", "Omega_radps")):
            assert np.linalg.norm(v(getattr(m, field))) == pytest.approx(b[key], rel=1e-12, abs=1e-15)
    est = stamps["/fwuav/estimate/boundary_state"]
    assert [m.period_index for _, _, m in est] == list(range(PERIODS + 1))
    odo = stamps["/fwuav/estimate/odometry"]
    cov = np.array(odo[-1][2].pose.covariance).reshape(6, 6)
    assert np.all(np.linalg.eigvalsh(cov) > 0) and np.sqrt(cov[0, 0]) < 1e-3  # a covariance, sub-millimetre


@pytest.mark.parametrize("args, message", [
    (["--sensing", "noisy", "--real-time-factor", "1"], "--sensing noisy: lock-step only"),
    (["--sensor-seed", "3"], "--sensor-seed: the sensors' seed, for --sensing noisy only"),
    (["--sensing", "estimated"], "--sensing: invalid choice"),
])
def test_bad_sensing_arguments_are_refused(tmp_path, ros_env, args, message):
    run = subprocess.run([str(ROOT / "fwuav"), "demo", *args, "--periods", "1", "-o", str(tmp_path / "run")],
                         env=ros_env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 2 and message in run.stderr, run.stderr
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("param, message", [
    ("sensors:=/no/such.yaml", "sensors: '/no/such.yaml' is neither flappy nor a sensors file"),
    ("sensor_seed:=-2", "sensor_seed"),
])
def test_the_simulator_refuses_bad_sensors_naming_the_parameter(ros_env, param, message):
    import sys

    run = subprocess.run([sys.executable, "-m", "fwuav_sim.ros.sim_node", "--ros-args", "-p", param, "-p", "periods:=1"],
                         env=ros_env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2 and message in run.stderr + run.stdout, run.stderr + run.stdout
