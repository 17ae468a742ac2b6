"""./fwuav demo end to end (one period, a small work budget): the output directory docs/demo.md
lists, the summary it prints, strict JSON, an honest exit code; bad arguments refused up front."""
from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent


def _strict(text: str) -> dict:
    def refuse(name):
        raise ValueError(f"non-strict JSON constant {name}")

    return json.loads(text, parse_constant=refuse)


def demo(out: Path, env, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(ROOT / "fwuav"), "demo", *args, "-o", str(out)], env=env, capture_output=True,
                          text=True, timeout=600)


def boundary_errors(msg, variant: str) -> tuple[float, np.ndarray]:
    """The weighted error ||W_x o (X - X_d)|| (docs/model.md §8: 15 on x, 1.5 on each entry of R, 5 on
    x_dot, 1 on Omega) and the attitude error log(R_d^T R) (scipy) of a recorded boundary body state
    against X_d at a period boundary: the reference orbit's initial state (the orbit is periodic)."""
    from scipy.spatial.transform import Rotation

    from fwuav_sim.scenario import REFERENCE, load_scenario

    d = load_scenario(REFERENCE[variant]).state0
    vec = lambda v: np.array([v.x, v.y, v.z])  # noqa: E731
    R = np.array(msg.attitude).reshape(3, 3).T  # column-major in the message
    dx, dv, dw = vec(msg.position) - d.x[0], vec(msg.velocity) - d.x_dot[0], vec(msg.angular_velocity) - d.Omega[0]
    weighted = np.sqrt(15.0 ** 2 * dx @ dx + 1.5 ** 2 * np.sum((R - d.R[0]) ** 2) + 5.0 ** 2 * dv @ dv + dw @ dw)
    return float(weighted), Rotation.from_matrix(d.R[0].T @ R).as_rotvec()


@pytest.mark.parametrize("variant, error0", [("paper", 0.107), ("consistent", None)])
def test_demo_writes_bag_figures_and_summary(tmp_path, ros_env, variant, error0):
    out = tmp_path / "run"
    if variant == "consistent":
        out.mkdir()  # an existing empty folder is a fine place to write (a non-empty one is refused)
    run = demo(out, ros_env, "--controller", "mpc", "--periods", "1", "--max-jacobians", "1", "--variant", variant)
    assert run.returncode == 0, run.stdout + run.stderr
    for name in ("bag/metadata.yaml", "fig4.png", "fig4.svg", "error.png", "error.svg", "summary.json",
                 "uncontrolled.npz", "scenario.yaml", "logs/sim.log", "logs/mpc.log", "logs/record.log"):
        assert (out / name).exists(), name
    summary = _strict((out / "summary.json").read_text())
    b = summary["boundaries"]
    assert [x["period"] for x in b] == [0, 1]
    # At every period boundary, the summary's error and the simulator's TrackingError message are
    # the error of the recorded body state against the reference orbit's initial state, computed
    # here from their parts (boundary_errors): every boundary must be recorded.
    from fwuav_sim.bag import decoded
    from fwuav_sim.topics import topic

    err = {(m.period_index, m.substep_index): m for _, m in decoded(out / "bag", {topic("tracking_error")})}
    body = {(m.period_index, m.substep_index): m for _, m in decoded(out / "bag", {topic("body_state")})}
    assert set(err) == set(body)  # the simulator publishes one per body state
    for x in b:
        p = x["period"]
        assert (p, 0) in body and (p, 0) in err, f"boundary {p} not recorded"
        weighted, attitude = boundary_errors(body[p, 0], variant)
        assert x["error_controlled"] == pytest.approx(weighted, rel=1e-12, abs=0)
        assert err[p, 0].weighted_error == pytest.approx(weighted, rel=1e-12, abs=0)
        a = err[p, 0].attitude_error
        np.testing.assert_allclose([a.x, a.y, a.z], attitude, rtol=0, atol=1e-12)
    if error0 is not None:
        assert abs(b[0]["error_controlled"] - error0) < 5e-4
    assert b[1]["error_controlled"] < b[0]["error_controlled"] and b[1]["error_controlled"] < b[1]["error_uncontrolled"]
    assert summary["outcome"] == "stabilised" and summary["outcome_reasons"] == []
    s = summary["solves"]
    assert [v["period"] for v in s] == [0] and not s[0]["wall_cap_bound"]
    assert s[0]["solve_time_over_T"] == pytest.approx(s[0]["solve_time_s"] / summary["flapping_period_s"])
    assert " T" in s[0]["message"] and "compute " in s[0]["message"]  # the ratio, as the status says it
    assert "weighted error ||W_x o (X - X_d)|| at the period boundaries" in run.stdout
    assert "period 0: J" in run.stdout and "outcome: STABILISED" in run.stdout
    svg = (out / "fig4.svg").read_text()  # Delta in the unit of every command and flag
    assert "[rad]" in svg  # the Delta panel's axis (angular velocity is [rad/s], attitude [deg])
    assert "refused" not in (out / "logs" / "sim.log").read_text()


def test_demo_without_optimization_says_not_stabilised_and_fails(tmp_path, ros_env):
    """--max-iterations 0 sends Delta = 0: the flight departs, and the demo must say so."""
    out = tmp_path / "run"
    run = demo(out, ros_env, "--controller", "mpc", "--periods", "1", "--max-iterations", "0")
    assert run.returncode == 1, run.stdout + run.stderr
    summary = _strict((out / "summary.json").read_text())
    assert summary["outcome"] == "not stabilised"
    assert any("fell back to Delta = 0" in r for r in summary["outcome_reasons"])
    b = summary["boundaries"]
    assert b[1]["error_controlled"] > b[0]["error_controlled"]  # the premise: uncontrolled, it departs
    assert "outcome: NOT STABILISED" in run.stdout and "NOT STABILISED" in run.stderr


@pytest.mark.parametrize("args, flag", [(["--time-budget", "-5"], "--time-budget"),
                                        (["--time-budget", "0"], "--time-budget"),
                                        (["--time-budget", "nan"], "--time-budget"),
                                        (["--periods", "0"], "--periods"),
                                        (["--periods", "2.5"], "--periods"),
                                        (["--max-jacobians", "0"], "--max-jacobians"),
                                        (["--max-iterations", "-1"], "--max-iterations"),
                                        (["--formulation", "fmincon"], "--formulation"),
                                        (["--weighting", "uniform"], "--weighting"),
                                        (["--delta-rates", "none"], "--delta-rates"),
                                        (["--real-time-factor", "-1"], "--real-time-factor"),
                                        (["--extra-starts", "-1"], "--extra-starts"),
                                        (["--seed", "-1"], "--seed")])
def test_bad_arguments_are_refused_before_anything_starts(tmp_path, args, flag):
    """The parser refuses (exit 2, the flag and its range named) without the environment: no
    process started, no run folder."""
    out = tmp_path / "run"
    run = subprocess.run([str(ROOT / "fwuav"), "demo", *args, "-o", str(out)], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 2, run.stdout + run.stderr
    assert flag in run.stderr and ("must be in" in run.stderr or "expected" in run.stderr)
    assert "building" not in run.stderr and not out.exists() and list(tmp_path.iterdir()) == []


def test_the_authors_formulation_flies_the_plant_it_predicts(tmp_path, ros_env):
    """--formulation authors: the MPC acts on psi_m and the simulator applies the sixth control on
    psi_m too (sixth_control:=psi_m), so the recorded flight is the one the MPC's model predicts:
    it equals the offline flight of the recorded commands with that sixth control."""
    from fwuav_sim.bag import decoded
    from fwuav_sim.model.kinematics import DeltaSchedule
    from fwuav_sim.model.simulate import simulate
    from fwuav_sim.scenario import load_scenario
    from fwuav_sim.topics import topic

    out = tmp_path / "run"
    run = demo(out, ros_env, "--controller", "mpc", "--periods", "1", "--max-jacobians", "1", "--formulation", "authors")
    assert run.returncode == 0, run.stdout + run.stderr
    (cmd,) = [m for _, m in decoded(out / "bag", {topic("command")})]
    knots = np.asarray(cmd.delta).reshape(6, -1)
    assert np.abs(knots[5]).max() > 0  # the sixth control is used
    states = [m for _, m in decoded(out / "bag", {topic("body_state")})]
    end = states[-1]
    sc = load_scenario(str(out / "scenario.yaml"))
    flights = {}
    for sixth in ("psi_m", "psi_0"):
        d = DeltaSchedule(knots[None], t0_s=0.0, dt_s=float(sc.kinematics.T) / (knots.shape[1] - 1), sixth=sixth)
        tr = simulate(sc.model, sc.kinematics, sc.state0, 1, sc.substeps_per_period, delta=d)
        flights[sixth] = tr.x[0, -1]
    recorded = np.array([end.position.x, end.position.y, end.position.z])
    assert np.abs(recorded - flights["psi_m"]).max() < 1e-9
    assert np.abs(recorded - flights["psi_0"]).max() > 1e-7  # and the choice matters


def test_without_delta_rates_both_nodes_fly_the_authors_kinematics(tmp_path, ros_env):
    """--delta-rates without (with --formulation authors: the published run's model): the MPC
    predicts and the simulator flies Delta without its rates (docs/model.md §3.3), so the recorded
    flight equals the offline flight of the recorded command with rates 'without', not 'with'."""
    from fwuav_sim.bag import decoded
    from fwuav_sim.model.kinematics import DeltaSchedule
    from fwuav_sim.model.simulate import simulate
    from fwuav_sim.scenario import load_scenario
    from fwuav_sim.topics import topic

    out = tmp_path / "run"
    run = demo(out, ros_env, "--controller", "mpc", "--periods", "1", "--max-jacobians", "1", "--formulation", "authors",
               "--delta-rates", "without")
    assert run.returncode == 0, run.stdout + run.stderr
    (cmd,) = [m for _, m in decoded(out / "bag", {topic("command")})]
    knots = np.asarray(cmd.delta).reshape(6, -1)
    end = [m for _, m in decoded(out / "bag", {topic("body_state")})][-1]
    sc = load_scenario(str(out / "scenario.yaml"))
    assert sc.delta_rates == "without"
    flights = {}
    for rates in ("without", "with"):
        d = DeltaSchedule(knots[None], t0_s=0.0, dt_s=float(sc.kinematics.T) / (knots.shape[1] - 1), sixth="psi_m",
                          rates=rates)
        flights[rates] = simulate(sc.model, sc.kinematics, sc.state0, 1, sc.substeps_per_period, delta=d).x[0, -1]
    recorded = np.array([end.position.x, end.position.y, end.position.z])
    assert np.abs(recorded - flights["without"]).max() < 1e-9
    assert np.abs(recorded - flights["with"]).max() > 1e-7
    assert _strict((out / "summary.json").read_text())["periods_flown_without_their_command"] == []


def test_outcome_rules():
    from fwuav_mpc.ros.demo import outcome

    class Cmd:
        def __init__(self, p, delta):
            self.period_index, self.delta = p, delta

    good = [{"error_controlled": 0.1}, {"error_controlled": 0.07}]
    assert outcome(good, [], [Cmd(0, [0.0, 0.1])], 1, 0) == (True, [])
    assert not outcome([{"error_controlled": 0.1}, {"error_controlled": 0.2}], [], [Cmd(0, [0.1])], 1, 0)[0]
    assert "fell back" in outcome(good, [], [Cmd(0, [0.0, 0.0])], 1, 0)[1][0]
    assert "no command" in outcome(good, [], [], 1, 0)[1][0]
    assert "not reached" in outcome([{"error_controlled": 0.1}, {"error_controlled": None}], [], [Cmd(0, [1.0])],
                                    1, 0)[1][0]
    assert "simulator exited" in outcome(good, [], [Cmd(0, [0.1])], 1, 1)[1][0]
    assert "arrived after the period began" in outcome(good, [], [Cmd(0, [0.1])], 1, 0, [0])[1][0]


def test_free_running_loop_flies_the_lockstep_flight_when_every_command_is_on_time(tmp_path, ros_env):
    """--real-time-factor 0.02 with the learned controller: a period lasts 4.25 s of wall time, ~10^4 x the
    controller's compute (55-81 us) and ~100 x the simulator's own work per period (~40 ms with every topic
    published and recorded), so no load makes a command late. The controller answers two periods ahead
    from the boundary it predicts, the simulator runs free after the first command, every period flies
    its own command (each re-flown offline from the recorded states), the controller finds each boundary
    where it predicted it, and the boundary errors are those of the same policy flown in-process in
    lock-step. (How fast the loop can run is a benchmark: ./fwuav bench --only realtime.)"""
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.learned import LearnedController
    from fwuav_mpc.control.loop import fly

    out = tmp_path / "run"
    run = demo(out, ros_env, "--controller", "learned", "--periods", "3", "--real-time-factor", "0.02")
    assert run.returncode == 0, run.stdout + run.stderr
    summary = _strict((out / "summary.json").read_text())
    assert summary["outcome"] == "stabilised" and summary["periods_flown_without_their_command"] == []
    assert summary["real_time_factor"] == 0.02 and "free-running" in summary["mode"]
    assert summary["controller"] == "learned" and summary["solves"][0]["message"].startswith("learned policy")
    flown = [b["error_controlled"] for b in summary["boundaries"]]
    np.testing.assert_allclose(flown, fly(LearnedController(ControlSetup()), 3).errors, rtol=0, atol=1e-9)
    sim_log = (out / "logs" / "sim.log").read_text()
    assert "no command at its start" not in sim_log and "refused" not in sim_log and "(0.02x real time)" in sim_log
    log = (out / "logs" / "controller.log").read_text()
    for p in (1, 2):  # the controller found each boundary where it predicted it: its period flew its command
        gap = re.search(rf"controller: boundary {p} is (\S+) \(weighted\) from its prediction: as predicted, "
                        rf"period {p - 1} flew its command$", log, re.M)
        assert gap and float(gap.group(1)) < 1e-9, log


def test_free_running_loop_with_a_late_command_says_so(tmp_path, ros_env):
    """--real-time-factor 5, with a controller whose answer for period 3 waits until the simulator has
    finished (tests/helpers/late_controller.py: late by construction, not by a wall-clock margin): periods
    0-2 are answered at the first boundary, which the simulator waits at; period 3's command arrives after
    its period began; the simulator flies it with Delta = 0, and the demo names it and fails."""
    out = tmp_path / "run"
    env = {**ros_env, "FWUAV_TEST_RELEASE": str(out / "logs" / "sim.log")}
    late = Path(__file__).resolve().parent / "helpers" / "late_controller.py"
    run = demo(out, env, "--controller", f"{late}:LateFromPeriod3", "--periods", "4", "--real-time-factor", "5")
    assert run.returncode == 1, run.stdout + run.stderr
    summary = _strict((out / "summary.json").read_text())
    assert summary["outcome"] == "not stabilised" and summary["periods_flown_without_their_command"] == [3]
    assert "period 3: its command arrived after the period began (flown with Delta = 0)" in summary["outcome_reasons"]
    assert "period 3: no command at its start (free-running)" in (out / "logs" / "sim.log").read_text()
    assert "fwuav demo: NOT STABILISED (1 reason, in the outcome line above and in summary.json)" in run.stderr


def test_the_default_demo_flies_the_real_time_mpc_as_in_process(tmp_path, ros_env):
    """./fwuav demo with no controller named flies the real-time MPC (rt-mpc) over DDS: the recorded
    boundary errors are those of the same controller flown in-process (control.loop.fly), and the
    demo stabilises the paper's initial state."""
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.realtime import RealTimeMpc

    out = tmp_path / "run"
    run = demo(out, ros_env, "--periods", "3")
    assert run.returncode == 0, run.stdout + run.stderr
    summary = _strict((out / "summary.json").read_text())
    assert summary["controller"] == "rt-mpc" and summary["outcome"] == "stabilised"
    flown = [b["error_controlled"] for b in summary["boundaries"]]
    np.testing.assert_allclose(flown, fly(RealTimeMpc(ControlSetup()), 3).errors, rtol=0, atol=1e-9)
    assert "rt-mpc: " in summary["solves"][0]["message"] and (out / "logs" / "controller.log").is_file()


def test_the_mpc_settings_with_another_controller_are_refused(tmp_path, ros_env):
    """--max-iterations (a setting of the two-period MPC) with the default controller would be
    ignored: refused in one line naming it, before anything starts."""
    out = tmp_path / "run"
    run = demo(out, ros_env, "--max-iterations", "3", "--seed", "1")
    assert run.returncode == 2, run.stdout + run.stderr
    assert "--max-iterations, --seed: the two-period MPC's settings, for --controller mpc only" in run.stderr
    assert not out.exists()


@pytest.mark.parametrize("args, message", [
    (["--wind", "1,2"], "fwuav demo: --wind: '1,2' is neither VX,VY,VZ [m/s], calm, nor a wind file"),
    (["--wind", "-0.5,0,0", "--reference", "hover_abdomen"], "fwuav demo: --wind: the demo in wind holds the paper's"),
    (["--wind-start", "paper"], "fwuav demo: --wind-start: where a demo in wind starts, for --wind only"),
])
def test_demo_refuses_a_bad_wind_before_any_work(tmp_path, ros_env, args, message):
    out = tmp_path / "run"
    run = demo(out, ros_env, *args)
    assert run.returncode == 2 and message in run.stderr, run.stdout + run.stderr
    assert not out.exists() or not any(out.iterdir())
