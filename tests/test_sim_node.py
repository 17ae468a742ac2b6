"""Simulator node + recorder as separate processes over real DDS: the bag holds what the offline
model computes, in both independent readers; lock-step with a stand-in controller reproduces the
offline run with the same Delta schedule; replay re-sends the recorded sequence."""
from __future__ import annotations

import json
import re
from collections import Counter
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import known_delta
from processes import Proc

from fwuav_sim.offline import simulate_to_files
from fwuav_sim import topics
from fwuav_sim.bag import BagReader, decoded
from fwuav_sim.scenario import resolve

HELPERS = Path(__file__).resolve().parent / "helpers"
S = 100  # substeps per period
STREAMS = ["/clock", "/fwuav/body_state", "/fwuav/odometry", "/fwuav/wing_state", "/fwuav/diagnostics"]


def scenario_file(tmp: Path, periods: int, delta_periods: int = 0) -> Path:
    doc = yaml.safe_load(resolve("hover_abdomen").read_text())
    doc["simulation"]["periods"] = periods
    if delta_periods:
        doc["delta"] = {"n_s": known_delta.N_S, "periods": [known_delta.knots(p).tolist() for p in range(delta_periods)]}
    path = tmp / f"scenario_{periods}_{delta_periods}.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def offline(tmp: Path, scenario: Path) -> dict:
    out = tmp / f"{scenario.stem}.npz"
    assert simulate_to_files(str(scenario), str(out), None) == 0
    return dict(np.load(out))


def record_run(tmp: Path, env: dict, name: str, sim_params: dict, controller: list[str] | None = None,
               subscribers: int = 1) -> tuple[Path, Proc]:
    """Recorder, optional stand-in controller, then the simulator; returns the closed bag and the sim."""
    bag = tmp / name
    rec = Proc.node(f"{name}_recorder", "fwuav_sim.ros.record_node", {"output": str(bag)}, env, tmp)
    rec.wait_for("recording to")
    ctl = None
    if controller:
        ctl = Proc.helper(f"{name}_controller", HELPERS / "stand_in_controller.py", controller, env, tmp)
        ctl.wait_for("ready")
    sim = Proc.node(f"{name}_sim", "fwuav_sim.ros.sim_node", {"wait_for_subscribers": subscribers, **sim_params}, env, tmp)
    try:
        assert sim.wait() == 0, sim.output()
        if ctl:
            ctl.wait()
    finally:
        for p in (sim, ctl, rec):
            if p:
                p.interrupt()
    assert "closed" in rec.output(), rec.output()
    return bag, sim


def body_states_mcap(bag: Path) -> dict[str, np.ndarray]:
    rows = [(m.log_time_ns, msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec, msg.time_s,
             msg.period_index, msg.substep_index, msg.position.x, msg.position.y, msg.position.z, *msg.attitude,
             msg.velocity.x, msg.velocity.y, msg.velocity.z, msg.angular_velocity.x, msg.angular_velocity.y,
             msg.angular_velocity.z)
            for m, msg in decoded(bag, {"/fwuav/body_state"})]
    a = np.array(rows)
    return {"log_ns": a[:, 0], "stamp_ns": a[:, 1], "t": a[:, 2], "period": a[:, 3], "substep": a[:, 4],
            "x": a[:, 5:8], "R": np.swapaxes(a[:, 8:17].reshape(-1, 3, 3), 1, 2), "x_dot": a[:, 17:20],
            "Omega": a[:, 20:23]}


def rosbags_read(bag: Path) -> tuple[dict[str, int], dict[str, list], list]:
    """(message count per topic, offered QoS per topic, body-state messages) read with rosbags."""
    from rosbags.highlevel import AnyReader

    with AnyReader([bag]) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        qos = {c.topic: c.ext.offered_qos_profiles for c in reader.connections}
        body = [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages()
                if c.topic == "/fwuav/body_state"]
    return counts, qos, body


def assert_same_states(got: dict, ref: dict, n: int) -> None:
    for name in ("x", "R", "x_dot", "Omega"):
        np.testing.assert_allclose(got[name], ref[name][:n], rtol=0, atol=1e-9, err_msg=name)


# --------------------------------------------------------------------------------------------------
# Open loop, 3 periods


@pytest.fixture(scope="module")
def open_loop(tmp_path_factory, ros_env):
    tmp = tmp_path_factory.mktemp("open_loop")
    scenario = scenario_file(tmp, 3)
    bag, sim = record_run(tmp, ros_env, "open_loop", {"scenario": str(scenario), "periods": 3})
    return {"bag": bag, "ref": offline(tmp, scenario), "sim": sim.output()}


def test_bag_holds_every_substep_of_every_stream(open_loop):
    counts, _, body = rosbags_read(open_loop["bag"])
    for topic in STREAMS:
        assert counts[topic] == 3 * S + 1, topic
    assert counts["/fwuav/markers"] == 3  # one per period
    stamps = [m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec for m in body]
    assert np.all(np.diff(stamps) > 0)
    assert [(m.period_index, m.substep_index) for m in body][:2] == [(0, 0), (0, 1)]
    assert (body[-1].period_index, body[-1].substep_index) == (3, 0)


def test_recorded_states_equal_offline_simulation(open_loop):
    got = body_states_mcap(open_loop["bag"])
    assert len(got["t"]) == 3 * S + 1
    np.testing.assert_allclose(got["t"], open_loop["ref"]["t"], rtol=0, atol=1e-12)
    assert_same_states(got, open_loop["ref"], 3 * S + 1)


def test_both_readers_agree(open_loop):
    got = body_states_mcap(open_loop["bag"])
    _, _, body = rosbags_read(open_loop["bag"])
    x = np.array([[m.position.x, m.position.y, m.position.z] for m in body])
    np.testing.assert_array_equal(x, got["x"])


def test_recorded_orbit_closes_each_period(open_loop):
    got = body_states_mcap(open_loop["bag"])
    for p in range(3):  # the model tests' floors (test_simulation.py), now through DDS and the bag
        a, b = p * S, (p + 1) * S
        assert np.linalg.norm(got["x"][b] - got["x"][a]) < 1e-4
        assert np.linalg.norm(got["x_dot"][b] - got["x_dot"][a]) < 1e-3


def test_recorded_streams_carry_the_diagnostics(open_loop):
    ref = open_loop["ref"]
    rows = [(msg.torque_right.x, msg.torque_right.y, msg.torque_right.z, msg.power_abdomen)
            for _, msg in decoded(open_loop["bag"], {"/fwuav/diagnostics"})]
    a = np.array(rows)
    np.testing.assert_allclose(a[:, 0:3], ref["tau"][:, 0:3], rtol=1e-9, atol=1e-9 * np.abs(ref["tau"]).max())
    np.testing.assert_allclose(a[:, 3], ref["power"][:, 2], rtol=1e-9, atol=1e-9 * np.abs(ref["power"]).max())
    odo = [msg for _, msg in decoded(open_loop["bag"], {"/fwuav/odometry"})]
    R0 = ref["R"][0]
    q = odo[0].pose.pose.orientation
    # R from the quaternion equals the recorded attitude
    Rq = np.array([[1 - 2 * (q.y**2 + q.z**2), 2 * (q.x * q.y - q.z * q.w), 2 * (q.x * q.z + q.y * q.w)],
                   [2 * (q.x * q.y + q.z * q.w), 1 - 2 * (q.x**2 + q.z**2), 2 * (q.y * q.z - q.x * q.w)],
                   [2 * (q.x * q.z - q.y * q.w), 2 * (q.y * q.z + q.x * q.w), 1 - 2 * (q.x**2 + q.y**2)]])
    np.testing.assert_allclose(Rq, R0, atol=1e-12)
    v = odo[0].twist.twist.linear
    np.testing.assert_allclose([v.x, v.y, v.z], R0.T @ ref["x_dot"][0], atol=1e-12)


def test_channels_carry_offered_qos_and_full_schemas(open_loop):
    _, qos, _ = rosbags_read(open_loop["bag"])
    assert qos["/fwuav/body_state"] and qos["/fwuav/body_state"][0].reliability.name == "RELIABLE"
    assert qos["/fwuav/markers"][0].durability.name == "TRANSIENT_LOCAL"
    meta = yaml.safe_load((open_loop["bag"] / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["storage_identifier"] == "mcap" and meta["version"] == 9
    topics = {t["topic_metadata"]["name"]: t for t in meta["topics_with_message_count"]}
    assert topics["/fwuav/body_state"]["message_count"] == 3 * S + 1
    assert topics["/fwuav/body_state"]["topic_metadata"]["type_description_hash"].startswith("RIHS01_")
    from fwuav_sim.bag import BagReader

    reader = BagReader(open_loop["bag"])
    definition = reader.topic_list()["/fwuav/body_state"].definition
    for dep in ("std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/Vector3"):  # as rosbag2 labels them
        assert f"\nMSG: {dep}\n" in definition


def test_open_loop_without_controller_is_announced(open_loop):
    assert "open loop (Delta = 0)" in open_loop["sim"]


# --------------------------------------------------------------------------------------------------
# Lock-step with a stand-in controller


def test_lockstep_applies_each_periods_command(tmp_path, ros_env):
    periods = 2
    bag, sim = record_run(tmp_path, ros_env, "lockstep",
                          {"scenario": "hover_abdomen", "periods": periods, "wait_for_controller_s": 20.0},
                          controller=["good", str(periods)], subscribers=2)
    ref = offline(tmp_path, scenario_file(tmp_path, periods, delta_periods=periods))
    open_ref = offline(tmp_path, scenario_file(tmp_path, periods))
    got = body_states_mcap(bag)
    assert len(got["t"]) == periods * S + 1
    assert_same_states(got, ref, periods * S + 1)
    assert np.abs(got["x"] - open_ref["x"]).max() > 1e-5  # the commands did change the flight
    assert "refused" not in sim.output()


# --------------------------------------------------------------------------------------------------
# Bad input and timeouts


def test_malformed_commands_are_refused_and_timeout_holds(tmp_path, ros_env):
    ctl = Proc.helper("bad_controller", HELPERS / "stand_in_controller.py", ["bad", "1", str(tmp_path / "bad_sim")],
                      ros_env, tmp_path)
    ctl.wait_for("ready")
    sim = Proc.node("bad_sim", "fwuav_sim.ros.sim_node", {"periods": 1, "wait_for_controller_s": 20.0,
                                                       "command_timeout_s": 8.0, "on_timeout": "hold"},
                    ros_env, tmp_path)
    try:
        rc = sim.wait()
    finally:
        ctl.interrupt()
    log = sim.output()
    assert rc == 3, log  # every command was refused: it never flew one of those it waited for
    assert "1 of 1 periods flew Delta = 0 in place of a command (periods 0)" in log, log
    assert "no period flew a command" in log, log
    for reason in ("period_index 7: expected 0", "delta: expected 6 x 11 = 66 values, got 60",
                   "delta: every value must be finite", "delta: |Delta| = 0.9 rad exceeds delta_bound_rad 0.5 rad"):
        assert f"command refused: {reason}" in log, log
    assert "period 0: no command within 8 s: flying Delta = 0 (on_timeout = hold)" in log


def test_silent_controller_stops_the_run_on_timeout(tmp_path, ros_env):
    ctl = Proc.helper("silent_controller", HELPERS / "stand_in_controller.py", ["silent", "1"], ros_env, tmp_path)
    ctl.wait_for("ready")
    sim = Proc.node("silent_sim", "fwuav_sim.ros.sim_node", {"periods": 2, "wait_for_controller_s": 20.0,
                                                          "command_timeout_s": 1.0, "on_timeout": "stop"},
                    ros_env, tmp_path)
    try:
        assert sim.wait() == 3
    finally:
        ctl.interrupt()
    assert "period 0: no command within 1 s: stopping (on_timeout = stop)" in sim.output()


def test_missing_controller_triggers_the_timeout_behaviour(tmp_path, ros_env):
    sim = Proc.node("lonely_sim", "fwuav_sim.ros.sim_node", {"periods": 1, "wait_for_controller_s": 1.0,
                                                          "on_timeout": "stop"}, ros_env, tmp_path)
    assert sim.wait() == 3
    assert "no controller publishing on /fwuav/command after 1 s: stopping" in sim.output()


def test_the_wind_is_flown_published_and_recorded(tmp_path, ros_env):
    """wind:= a gust file: the simulator flies it (its states = ./fwuav simulate --wind of the same file, to
    1e-9) and publishes the air's velocity at every substep on fwuav/wind (geometry_msgs/Vector3Stamped, NED),
    recorded: the gust's own 1 - cos at each stamp. (States to 1e-9 as the other node tests: the period-by-period
    flight is not the same sum as the whole flight.)"""
    from fwuav_sim.model.wind import Gust

    gust_file = tmp_path / "gust.yaml"
    gust_file.write_text(yaml.safe_dump({"steady_mps": [-0.1, 0.0, 0.0], "gusts": [
        {"amplitude_mps": 0.5, "direction": [-1.0, 0.0, -1.0], "onset_s": 0.02, "duration_s": 0.1}]}))
    scenario = scenario_file(tmp_path, 2)
    bag, _ = record_run(tmp_path, ros_env, "windy", {"scenario": str(scenario), "periods": 2, "wind": str(gust_file)})
    out = tmp_path / "windy.npz"
    assert simulate_to_files(str(scenario), str(out), None, wind=str(gust_file)) == 0
    ref = dict(np.load(out))
    got = body_states_mcap(bag)
    assert len(got["t"]) == 2 * S + 1
    assert_same_states(got, ref, 2 * S + 1)
    still = offline(tmp_path, scenario)
    assert np.abs(ref["x"][-1] - still["x"][-1]).max() > 1e-4  # the wind moved it
    wind = [(msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec, msg.header.frame_id,
             (msg.vector.x, msg.vector.y, msg.vector.z)) for _, msg in decoded(bag, {"/fwuav/wind"})]
    assert len(wind) == 2 * S + 1 and {f for _, f, _ in wind} == {topics.INERTIAL_FRAME}
    g = Gust(0.5, (-1.0, 0.0, -1.0), 0.02, 0.1)
    t = np.array([w[0] for w in wind])
    want = np.array([-0.1, 0.0, 0.0]) + g.velocity(t)
    recorded = np.array([w[2] for w in wind])
    np.testing.assert_allclose(recorded, ref["wind"], rtol=0, atol=1e-12)  # the same times, flown in two ways
    np.testing.assert_allclose(recorded, want, rtol=0, atol=2e-8)  # stamps are whole ns: slope <= 0.5 pi / 0.1 m/s^2
    np.testing.assert_allclose(ref["wind"], np.array([-0.1, 0.0, 0.0]) + g.velocity(ref["t"]), rtol=0, atol=1e-15)


def test_still_air_publishes_no_wind(open_loop):
    counts, _, _ = rosbags_read(open_loop["bag"])
    assert "/fwuav/wind" not in counts


@pytest.mark.parametrize("param, value, message", [
    ("wind", "1,2", "wind: '1,2' is neither VX,VY,VZ [m/s], calm, nor a wind file"),
    ("wind", "0,nan,0", "wind: every component must be finite"),
    ("periods", -1, "periods: must be an integer in [0, 10000000], got -1"),
    ("on_timeout", "never", "on_timeout: must be one of hold, stop"),
    ("scenario", "no_such_scenario", "no_such_scenario: no such file or shipped scenario"),
    ("delta_bound_rad", 2.0, "delta_bound_rad: must be a number in [0, 1.5], got 2.0"),
])
def test_invalid_parameters_are_refused_by_name(tmp_path, ros_env, param, value, message):
    sim = Proc.node("invalid_sim", "fwuav_sim.ros.sim_node", {param: value}, ros_env, tmp_path)
    assert sim.wait() == 2
    assert message in sim.output()


# --------------------------------------------------------------------------------------------------
# Replay


def test_replay_sends_the_recorded_sequence(open_loop, tmp_path, ros_env):
    n = 3 * S + 1
    listener = Proc.helper("listener", HELPERS / "state_listener.py", [str(n), "60"], ros_env, tmp_path)
    listener.wait_for("ready")
    replay = Proc.node("replay", "fwuav_sim.ros.replay_node", {"bag": str(open_loop["bag"]), "rate": 0.0,
                                                            "topics": ["/fwuav/body_state"], "wait_for_subscribers": 1},
                       ros_env, tmp_path)  # the listener takes the body state only
    assert replay.wait() == 0, replay.output()
    assert "starting anyway" not in replay.output()  # it waited for the listener, not for its timeout
    assert listener.wait() == 0, listener.output()
    got = json.loads(listener.output().strip().splitlines()[-1])
    rec = body_states_mcap(open_loop["bag"])
    assert [g[0] for g in got] == rec["stamp_ns"].astype(int).tolist()
    assert [g[1] for g in got] == rec["t"].tolist()


# --------------------------------------------------------------------------------------------------
# Figures


def test_plot_draws_both_figures_from_the_bag_alone(open_loop, tmp_path, ros_env):
    import subprocess

    root = Path(__file__).resolve().parent.parent
    out = tmp_path / "figs"
    run = subprocess.run([str(root / "fwuav"), "plot", str(open_loop["bag"]), "-o", str(out)], env=ros_env,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"{3 * S + 1} body states" in run.stdout
    for name in ("fig2_flight", "fig3_energy"):
        assert (out / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg2 = (out / "fig2_flight.svg").read_text()
    for unit in ("position [mm]", "velocity [m/s]", "[deg]", "[rad/s]", "t [ms]"):
        assert unit in svg2, unit
    svg3 = (out / "fig3_energy.svg").read_text()
    for unit in ("energy E [mJ]", "joint power [mW]", "torque magnitude"):
        assert unit in svg3, unit


def test_parameters_load_from_a_params_file(tmp_path, ros_env):
    params = tmp_path / "sim.yaml"
    params.write_text(yaml.safe_dump({"fwuav_sim": {"ros__parameters": {
        "periods": 3, "lockstep": False, "real_time_factor": 1.0, "scenario": "hover_no_abdomen"}}}))
    sim = Proc("params_sim", [sys.executable, "-m", "fwuav_sim.ros.sim_node", "--ros-args", "--params-file", str(params)],
               ros_env, tmp_path)
    assert sim.wait() == 0, sim.output()
    done = re.search(r"done: 3 periods, t = 0\.\d+ s, in ([0-9.]+) s wall", sim.output())
    assert done, sim.output()
    T = 1.0 / yaml.safe_load(resolve("hover_no_abdomen").read_text())["kinematics"]["f"]
    assert float(done.group(1)) >= 0.95 * 3 * T  # free-running at 1x: paced by the wall clock


def test_a_recorder_started_after_the_replay_gets_every_message(open_loop, tmp_path, ros_env):
    """./fwuav replay waits by default until every replayed topic has a subscriber (here with a timeout of
    600 s, ~100x a recorder's start-up under load): a recorder started once the replay is waiting
    records every message of the bag, the first substeps too."""
    replay = Proc("replay", [str(Path(__file__).resolve().parent.parent / "fwuav"), "replay", str(open_loop["bag"]),
                             "--rate", "0", "--startup-timeout", "600"], ros_env, tmp_path)
    rec = None
    try:
        replay.wait_for(r"waiting up to 600 s for 1 subscriber\(s\) on every replayed topic", timeout=240)
        rec = Proc.node("late_recorder", "fwuav_sim.ros.record_node", {"output": str(tmp_path / "copy")}, ros_env,
                        tmp_path)
        assert replay.wait(timeout=900) == 0, replay.output()
    finally:
        replay.kill()
        if rec:
            rec.interrupt()
    assert "starting anyway" not in replay.output(), replay.output()
    source = Counter(m.topic for m in BagReader(open_loop["bag"]).messages())
    copy = Counter(m.topic for m in BagReader(tmp_path / "copy").messages())
    assert copy == source and copy["/fwuav/body_state"] == 3 * S + 1, (copy, source)


def test_replay_refuses_a_topic_not_in_the_bag(open_loop, tmp_path, ros_env):
    replay = Proc.node("bad_replay", "fwuav_sim.ros.replay_node", {"bag": str(open_loop["bag"]), "topics": ["/nope"]},
                       ros_env, tmp_path)
    assert replay.wait() == 2
    assert "topics: /nope is not in the bag" in replay.output()


def test_a_recorder_stopped_as_the_simulator_ends_keeps_every_message(tmp_path, ros_env):
    """Every sample of every topic is in the bag, the latched markers too (published every period with
    keep-last 1: the recorder's own depth keeps them when it is busy) and the simulator's contract
    (once), although record_run interrupts the recorder the moment the simulator exits."""
    periods = 10
    bag, _ = record_run(tmp_path, ros_env, "drained", {"scenario": "hover_abdomen", "periods": periods})
    counts = dict(Counter(m.topic for m in BagReader(bag).messages()))
    streams = ["/clock", "/fwuav/body_state", "/fwuav/diagnostics", "/fwuav/odometry", "/fwuav/wing_state",
               "/fwuav/tracking_error"]
    assert counts == {**{t: periods * S + 1 for t in streams}, "/fwuav/markers": periods,
                      "/fwuav/boundary_state": periods + 1, "/fwuav/simulator_info": 1,
                      "/tf": periods * S + 1 + periods, "/tf_static": 1}, counts  # /tf: + the joints' at row 0
    # each stamped stream's message logged at its own substep's time at the earliest (RecordNode.log_time_ns:
    # DDS does not order two topics' deliveries, and a /clock a period late gave a body state of 0.147 s the
    # log time 0.062 s on a fresh machine), and the log times never go back (what replay paces by)
    streams = {f"/{topics.TOPICS[k].name}" for k in topics.SUBSTEP_STREAMS}
    logged = [m.log_time_ns for m in BagReader(bag).messages()]
    assert all(np.diff(logged) >= 0), "log times go back"
    for m, msg in decoded(bag, streams):
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        assert m.log_time_ns >= stamp_ns, (m.topic, m.log_time_ns, stamp_ns)
