"""What a careless user meets: every refused input class of the table in docs/refused-input.md,
as the user gives it (./fwuav's command line, the node executables, params files, scenario files).

Each case asserts the exit status 2, a message naming the field and what it accepts, no traceback
on stderr, and that no output claiming success is left behind. The node cases start real node
processes (they fail before any DDS traffic, as they should)."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from fwuav_sim.scenario import resolve

ROOT = Path(__file__).resolve().parent.parent
CLI = ROOT / "cli" / "fwuav_cli.py"
PNG = b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x01"


def scenario(tmp: Path, name: str, edit) -> Path:
    doc = yaml.safe_load(resolve("hover_abdomen").read_text())
    edit(doc)
    path = tmp / f"{name}.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def scenario_text(tmp: Path, name: str, edit) -> Path:
    """A scenario file as a user may type it: hover_abdomen dumped, then its text edited."""
    doc = yaml.safe_load(resolve("hover_abdomen").read_text())
    doc["initial_state"]["R"] = {"matrix": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], "project_to_so3": False}
    path = tmp / f"{name}.yaml"
    path.write_text(edit(yaml.safe_dump(doc, sort_keys=False)))
    return path


def reflection(doc, project=None):
    doc["initial_state"]["R"] = {"matrix": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]}
    if project is not None:
        doc["initial_state"]["R"]["project_to_so3"] = project


def params_file(tmp: Path, text: str | bytes, name: str = "params.yaml") -> Path:
    path = tmp / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return path


def fwuav(*args) -> list[str]:
    return [sys.executable, str(CLI), *map(str, args)]


def node(module: str, *ros_args) -> list[str]:
    return [sys.executable, "-m", module, "--ros-args", *map(str, ros_args)]


SIM, REC, REPLAY, MPC = "fwuav_sim.ros.sim_node", "fwuav_sim.ros.record_node", "fwuav_sim.ros.replay_node", \
    "fwuav_mpc.ros.mpc_node"

# id -> (argv(tmp), message regex, paths (relative to tmp) that must not exist afterwards)
SCENARIO = {
    "binary_file_simulate": (lambda t: fwuav("simulate", params_file(t, PNG, "scen.png"), "-o", t / "out.npz"),
                             r"scen\.png: not a UTF-8 text file \(byte 0 is 0x89\); a scenario is a YAML file",
                             ["out.npz"]),
    "non_utf8_text_sim": (lambda t: fwuav("sim", "--scenario", params_file(t, "# caf\xe9\n".encode("latin-1"),
                                                                            "latin1.yaml")),
                          r"latin1\.yaml: not a UTF-8 text file \(byte 5 is 0xe9\)", []),
    "folder_as_scenario": (lambda t: fwuav("simulate", t, "-o", t / "out.npz"), r": is a folder, not a scenario file",
                           ["out.npz"]),
    "reflection": (lambda t: fwuav("simulate", scenario(t, "refl", reflection), "-o", t / "out.npz"),
                   r"initial_state\.R\.matrix: a reflection: det R = -1, a rotation has det R = \+1", ["out.npz"]),
    "reflection_with_projection_sim": (
        lambda t: fwuav("sim", "--scenario", scenario(t, "reflp", lambda d: reflection(d, True))),
        r"initial_state\.R\.matrix: a reflection: det R = -1.*project_to_so3 does not turn a reflection", []),
    "far_from_rotation_with_projection": (
        lambda t: fwuav("simulate", scenario(t, "far", lambda d: d["initial_state"].update(
            R={"matrix": [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], "project_to_so3": True})),
            "-o", t / "out.npz"),
        r"initial_state\.R\.matrix: too far from a rotation to project: \|\|R\^T R - I\|\| = 3\.00e\+00, "
        r"project_to_so3 accepts up to 0\.01", ["out.npz"]),
    "periods_1e9": (lambda t: fwuav("simulate", scenario(t, "p9", lambda d: d["simulation"].update(periods=1e9)),
                                    "-o", t / "out.npz"),
                    r"invalid scenario: simulation\.periods: must be in \(0, 1e\+07\], got 1000000000\.0$", ["out.npz"]),
    "periods_1e12_sim": (lambda t: fwuav("sim", "--scenario", scenario(t, "p12", lambda d: d["simulation"].update(
        periods=1e12))), r"simulation\.periods: must be in \(0, 1e\+07\], got 1000000000000\.0$", []),
    "periods_beyond_what_a_flight_stores": (
        lambda t: fwuav("simulate", scenario(t, "p5", lambda d: d["simulation"].update(periods=100000)),
                        "-o", t / "out.npz"),
        r"invalid scenario: simulation\.periods: 100000 periods of 100 substeps: 1 x 10000001 samples exceed the "
        r"5,000,000 a flight may store \(~3\.84 GiB\); fly fewer periods, or stream a long flight with \./fwuav sim$",
        ["out.npz"]),
    "substeps_huge": (lambda t: fwuav("simulate", scenario(t, "s", lambda d: d["simulation"].update(
        substeps_per_period=10**9)), "-o", t / "out.npz"),
        r"simulation\.substeps_per_period: expected an integer in \[1, 100000\], got 1000000000$", ["out.npz"]),
    "frequency_out_of_range": (
        lambda t: fwuav("simulate", scenario(t, "f", lambda d: d["kinematics"].update(f=-11.7)), "-o", t / "out.npz"),
        r"kinematics\.f: must be in \(0, inf\) Hz, got -11\.7", ["out.npz"]),
}

SCENARIO.update({  # wind (docs/model.md §4.4): in the scenario, on the command line, as a node parameter
    "wind_not_a_vector": (lambda t: fwuav("simulate", "hover_abdomen", "-o", t / "out.npz", "--wind", "1,2"),
                          r"--wind: '1,2' is neither VX,VY,VZ \[m/s\], calm, nor a wind file \(shipped: gust_head_0\.5, ",
                          ["out.npz"]),
    "wind_negative_gust": (lambda t: fwuav("simulate", scenario(t, "g", lambda d: d.update(wind={"gusts": [
        {"amplitude_mps": -1, "direction": [1, 0, 0], "onset_s": 0, "duration_s": 1}]})), "-o", t / "out.npz"),
        r"invalid scenario: wind\.gusts\[0\]\.amplitude_mps: must be a finite number >= 0, got -1\.0$", ["out.npz"]),
    "wind_unknown_key": (lambda t: fwuav("simulate", scenario(t, "k", lambda d: d.update(wind={"steady": [1, 0, 0]})),
                                         "-o", t / "out.npz"),
                         r"wind\.steady: unknown key \(allowed: gusts, steady_mps, turbulence\)", ["out.npz"]),
    "wind_turbulence_without_length": (
        lambda t: fwuav("simulate", scenario(t, "tl", lambda d: d.update(wind={"turbulence": {"sigma_mps": [0.1] * 3}})),
                        "-o", t / "out.npz"), r"wind\.turbulence\.length_m: missing key", ["out.npz"]),
    "wind_nan_node": (lambda t: node(SIM, "-p", "wind:=0,nan,0"), r"wind: every component must be finite", []),
})

SCENARIO.update({  # sensors (docs/sensing.md): in the scenario, as node parameters, on the command line
    "sensors_negative_noise": (lambda t: fwuav("simulate", scenario(t, "sn", lambda d: d.update(
        sensors={"imu": {"sigma_gyro_radps": -0.1}})), "-o", t / "out.npz"),
        r"invalid scenario: sensors\.imu\.sigma_gyro_radps: must be a finite number >= 0, got -0\.1$", ["out.npz"]),
    "sensors_delay_beyond_a_period": (lambda t: fwuav("simulate", scenario(t, "sd", lambda d: d.update(
        sensors={"mocap": {"delay_s": 0.1}})), "-o", t / "out.npz"),
        r"invalid scenario: sensors\.mocap\.delay_s: must be shorter than a period \(0\.0850518 s\), got 0\.1$",
        ["out.npz"]),
    "sensors_rate_above_the_substep_rate": (lambda t: fwuav("simulate", scenario(t, "sr", lambda d: d.update(
        sensors={"imu": {"rate_hz": 5000}})), "-o", t / "out.npz"),
        r"invalid scenario: sensors\.imu\.rate_hz: must be at most the substep rate 1175\.75 Hz "
        r"\(substeps_per_period / T\), got 5000$", ["out.npz"]),
    "sensors_file_missing_node": (lambda t: node(SIM, "-p", "sensors:=/no/such.yaml"),
                                  r"sensors: '/no/such\.yaml' is neither flappy nor a sensors file", []),
    "sensors_unknown_key_estimator": (lambda t: node("fwuav_sim.ros.estimator_node", "-p", "sensors:=" + str(
        params_file(t, b"mocap: {rate: 200}\n", "s.yaml"))), r"sensors\[s\.yaml\]\.mocap\.rate: unknown key", []),
})

SCENARIO.update({  # what YAML itself accepts but nobody meant (fwuav_sim.yamlfile)
    "yaml_syntax_error": (lambda t: fwuav("simulate", scenario_text(t, "syn", lambda x: x + "  oops: [1,\n"),
                                          "-o", t / "out.npz"),
                          r"invalid scenario: .*syn\.yaml:\d+:1: not valid YAML: expected the node content", ["out.npz"]),
    "duplicate_key": (lambda t: fwuav("simulate", scenario_text(t, "dup", lambda x: x + "simulation:\n  periods: 9\n"),
                                      "-o", t / "out.npz"),
                      r"dup\.yaml:\d+:1: key 'simulation' given twice \(first at line \d+\)", ["out.npz"]),
    "yes_as_boolean": (lambda t: fwuav("sim", "--scenario", scenario_text(
        t, "yes", lambda x: x.replace("project_to_so3: false", "project_to_so3: yes"))),
        r"yes\.yaml:\d+:\d+: 'yes' is a boolean in YAML 1\.1; write true or false", []),
    "empty_file": (lambda t: fwuav("simulate", params_file(t, "", "empty.yaml"), "-o", t / "out.npz"),
                   r"empty\.yaml: expected a mapping \(key: value lines\), got nothing \(an empty file or value\)",
                   ["out.npz"]),
    "hover_polish_unknown": (lambda t: fwuav("hover", "--polish", "nosuch", "-o", t / "o.yaml"),
                             r"--polish nosuch: no such file or shipped scenario \(shipped: ", ["o.yaml"]),
    "octal_number": (lambda t: fwuav("simulate", scenario_text(
        t, "oct", lambda x: x.replace("substeps_per_period: 100", "substeps_per_period: 0100")), "-o", t / "out.npz"),
        r"oct\.yaml:\d+:\d+: '0100' is an octal number in YAML 1\.1 \(64\)", ["out.npz"]),
})

CLI_ARGUMENTS = {
    "bench_repeats_0": (lambda t: fwuav("bench", "--repeats", 0), r"argument --repeats: must be in \[1, 1000\], got 0",
                        []),
    "bench_node_repeats_negative": (lambda t: fwuav("bench", "--node-repeats", -2),
                                    r"argument --node-repeats: must be in \[1, 1000\], got -2", []),
    "bench_batch_huge": (lambda t: fwuav("bench", "--batch", 10**9), r"argument --batch: must be in \[1, 10000\], "
                         r"got 1000000000", []),
    "campaign_runs_huge": (lambda t: fwuav("campaign", "--runs", 10**9, "-o", t / "c"),
                           r"argument --runs: must be in \[1, 1000000\], got 1000000000", ["c"]),
    "campaign_periods_huge": (lambda t: fwuav("campaign", "--periods", 10**12, "-o", t / "c"),
                              r"argument --periods: must be in \[1, 100000\], got 1000000000000", ["c"]),
    "bench_rt_factor_0": (lambda t: fwuav("bench", "--only", "realtime", "--rt-factors", 0.1, 0),
                          r"argument --rt-factors: must be in \(0, 10\], got 0", []),
    "bench_rt_factor_negative": (lambda t: fwuav("bench", "--only", "realtime", "--rt-factors", -1),
                                 r"argument --rt-factors: must be in \(0, 10\], got -1", []),
    "hover_starts_0": (lambda t: fwuav("hover", "--starts", 0, "-o", t / "orbit.yaml"),
                       r"argument --starts: must be in \[1, 100000\], got 0", ["orbit.yaml"]),
    "hover_screen_huge": (lambda t: fwuav("hover", "--screen", 10**9, "-o", t / "orbit.yaml"),
                          r"argument --screen: must be in \[0, 100000\], got 1000000000", ["orbit.yaml"]),
    "hover_time_limit_0": (lambda t: fwuav("hover", "--time-limit", 0, "-o", t / "orbit.yaml"),
                           r"argument --time-limit: must be a number in \(0, inf\), got 0", ["orbit.yaml"]),
    "simulate_output_not_npz": (lambda t: fwuav("simulate", "hover_abdomen", "-o", t / "out.txt"),
                                r"-o/--output .*out\.txt: must be a \.npz file name", ["out.txt", "out.txt.npz"]),
    "simulate_csv_is_a_file": (lambda t: fwuav("simulate", "hover_abdomen", "-o", t / "out.npz", "--csv",
                                               params_file(t, "x", "afile")),
                               r"--csv .*afile: exists and is not a folder", ["out.npz"]),
    "simulate_csv_unwritable": (lambda t: fwuav("simulate", "hover_abdomen", "-o", t / "out.npz", "--csv",
                                                "/sys/kernel/fwuav_csv"),
                                r"--csv /sys/kernel/fwuav_csv: cannot be created in /sys/kernel \(Permission denied\)",
                                ["out.npz"]),
    "simulate_output_unwritable": (lambda t: fwuav("simulate", "hover_abdomen", "-o", "/sys/kernel/out.npz"),
                                   r"-o/--output /sys/kernel/out\.npz: cannot be created in /sys/kernel", []),
    "demo_output_not_empty": (lambda t: fwuav("demo", "-o", t / "full"),
                              r"-o/--output .*full: exists and is not empty; give a new or empty folder", []),
    "demo_output_is_a_file": (lambda t: fwuav("demo", "-o", params_file(t, "x", "file")),
                              r"-o/--output .*file: exists and is not a folder", []),
}

NODE_PARAMETERS = {
    "decimal_out_of_range": (lambda t: node(SIM, "-p", "real_time_factor:=-1"),
                             r"real_time_factor: must be a number in \[0, 1000\], got -1\.0", []),
    "integer_given_a_decimal": (lambda t: node(SIM, "-p", "periods:=2.5"),
                                r"periods: must be an integer in \[0, 10000000\], got 2\.5", []),
    "bool_given_a_word": (lambda t: node(SIM, "-p", "lockstep:=maybe"),
                          r"lockstep: must be true or false, got 'maybe'", []),
    "string_given_a_number": (lambda t: node(SIM, "-p", "scenario:=5"), r"scenario: must be a string, got 5", []),
    "unknown_parameter": (lambda t: node(SIM, "-p", "perods:=3"),
                          r"perods: no such parameter of fwuav_sim \(its parameters: scenario, reference, variant, ", []),
    "malformed_override": (lambda t: node(SIM, "-p", "periods"), r"-p periods: expected -p name:=value", []),
    "sim_verb_periods_negative": (lambda t: fwuav("sim", "--periods", -1),
                                  r"argument --periods: must be in \[0, 10000000\], got -1", []),
    "mpc_reference_unknown": (lambda t: node(MPC, "-p", "reference:=orbit_nosuch"),
                              r"reference: orbit_nosuch: no such file or shipped scenario \(shipped: hover_abdomen, "
                              r".*orbit_paper_varying", []),
    "sensitivity_orbit_unknown": (lambda t: fwuav("sensitivity", "--orbit", "nosuch"),
                                  r"--orbit nosuch: no such file or shipped scenario \(shipped: hover_abdomen, ", []),
    "mpc_time_budget_0": (lambda t: node(MPC, "-p", "time_budget_s:=0"),
                          r"time_budget_s: must be a number in \[0\.01, 3600\], got 0\.0", []),
    "record_chunk_bytes": (lambda t: node(REC, "-p", f"output:={t / 'bag'}", "-p", "chunk_bytes:=10"),
                           r"chunk_bytes: must be an integer in \[1024, 1073741824\], got 10", ["bag"]),
    "replay_rate_negative": (lambda t: node(REPLAY, "-p", f"bag:={t}", "-p", "rate:=-1"),
                             r"rate: must be a number in \[0, 1e\+06\], got -1\.0", []),
}

PARAMS_FILES = {
    "missing": (lambda t: fwuav("sim", "--params-file", t / "missing.yaml"),
                r"params file .*missing\.yaml: no such file", []),
    "not_yaml": (lambda t: fwuav("sim", "--params-file", params_file(t, "fwuav_sim:\n  ros__parameters:\n    a: [1,\n")),
                 r"params file .*params\.yaml:4:1: not valid YAML: expected the node content", []),
    "duplicate_key": (lambda t: fwuav("sim", "--params-file", params_file(
        t, "fwuav_sim:\n  ros__parameters:\n    periods: 3\n    periods: 30\n")),
        r"params file .*params\.yaml:4:5: key 'periods' given twice \(first at line 3\)", []),
    "binary": (lambda t: node(SIM, "--params-file", params_file(t, PNG)),
               r"params file .*params\.yaml: not a UTF-8 text file \(byte 0 is 0x89\)", []),
    "top_level_list": (lambda t: node(REPLAY, "--params-file", params_file(t, "- rate: 2\n")),
                       r"params file .*params\.yaml: top level: expected NODE_NAME: \{ros__parameters: ", []),
    "value_outside_ros__parameters": (
        lambda t: fwuav("sim", "--params-file", params_file(t, "fwuav_sim:\n  periods: 3\n")),
        r"params file .*: fwuav_sim/periods: a value outside ros__parameters", []),
    "no_section_for_the_node": (
        lambda t: fwuav("sim", "--params-file", params_file(t, "sim_node:\n  ros__parameters:\n    periods: 3\n")),
        r"params file .*params\.yaml: no section for the node fwuav_sim \(it has: sim_node\); "
        r"write 'fwuav_sim:' or '/\*\*:' above ros__parameters", []),
    "value_out_of_range_in_file": (
        lambda t: node(REC, "-p", f"output:={t / 'bag'}", "--params-file",
                       params_file(t, "fwuav_recorder:\n  ros__parameters:\n    chunk_seconds: -2\n")),
        r"chunk_seconds: must be a number in \[0\.01, 3600\], got -2\.0", ["bag"]),
    "wrong_type_in_file": (
        lambda t: node(MPC, "--params-file", params_file(t, "fwuav_mpc:\n  ros__parameters:\n    reference: 5\n")),
        r"reference: must be a string, got 5", []),
    "unknown_parameter_in_the_nodes_section": (
        lambda t: node(SIM, "--params-file", params_file(t, "fwuav_sim:\n  ros__parameters:\n    real_time_factr: 2\n")),
        r"real_time_factr: no such parameter of fwuav_sim", []),
}


def _run(argv: list[str], env: dict, tmp: Path) -> subprocess.CompletedProcess:
    return subprocess.run(argv, capture_output=True, text=True, env=env, cwd=tmp, timeout=180)


def _check(case, tmp: Path, env: dict) -> None:
    make_argv, pattern, leaves = case
    (tmp / "full").mkdir()
    (tmp / "full" / "keep.txt").write_text("the user's file")
    run = _run(make_argv(tmp), env, tmp)
    err = run.stderr
    assert run.returncode == 2, f"exit {run.returncode}\nstdout: {run.stdout}\nstderr: {err}"
    assert "Traceback" not in err and "Error:" not in err.replace("error:", ""), err
    message = [line for line in err.splitlines() if not line.startswith(("usage:", " "))]
    assert len(message) == 1, err  # one line (after argparse's usage lines)
    assert re.search(pattern, message[0]), f"{pattern!r} not in {message[0]!r}"
    for rel in leaves:
        assert not (tmp / rel).exists(), f"{rel} left behind"
    assert [p.name for p in (tmp / "full").iterdir()] == ["keep.txt"]  # nothing written into the user's folder
    assert "wrote" not in run.stdout and "closed" not in run.stdout, run.stdout


@pytest.mark.parametrize("case", SCENARIO, ids=list(SCENARIO))
def test_refused_scenario(case, tmp_path, ros_env):
    _check(SCENARIO[case], tmp_path, ros_env)


@pytest.mark.parametrize("case", CLI_ARGUMENTS, ids=list(CLI_ARGUMENTS))
def test_refused_command_line_argument(case, tmp_path, ros_env):
    _check(CLI_ARGUMENTS[case], tmp_path, ros_env)


@pytest.mark.parametrize("case", NODE_PARAMETERS, ids=list(NODE_PARAMETERS))
def test_refused_node_parameter(case, tmp_path, ros_env):
    _check(NODE_PARAMETERS[case], tmp_path, ros_env)


@pytest.mark.parametrize("case", PARAMS_FILES, ids=list(PARAMS_FILES))
def test_refused_params_file(case, tmp_path, ros_env):
    _check(PARAMS_FILES[case], tmp_path, ros_env)


def test_an_empty_output_folder_is_fine(tmp_path):
    """demo -o EMPTY (and simulate --csv EMPTY) pass the check that refuses a non-empty folder."""
    from fwuav_sim.outputs import OutputError, check_dir

    (tmp_path / "empty").mkdir()
    assert check_dir(tmp_path / "empty", "-o/--output", empty=True) == tmp_path / "empty"
    assert check_dir(tmp_path / "new" / "deeper", "-o/--output", empty=True) == tmp_path / "new" / "deeper"
    assert not (tmp_path / "new").exists()  # checking creates nothing
    (tmp_path / "empty" / "x").write_text("")
    with pytest.raises(OutputError, match="exists and is not empty"):
        check_dir(tmp_path / "empty", "-o/--output", empty=True)


def test_simulate_writes_both_outputs_when_they_are_fine(tmp_path, ros_env):
    """The checks do not refuse good paths: a new .npz in a new folder and a new CSV folder."""
    run = _run(fwuav("simulate", "hover_abdomen", "-o", tmp_path / "a" / "out.npz", "--csv", tmp_path / "csv"),
               ros_env, tmp_path)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "a" / "out.npz").exists() and (tmp_path / "csv" / "x.csv").exists()
    assert not list((tmp_path / "a").glob("*.partial"))


def test_a_shared_wildcard_section_may_carry_other_nodes_parameters(tmp_path, ros_env):
    """``/**:`` applies to every node: a parameter another node has (the MPC's time_budget_s) is
    ignored with a warning that names it, as rcl ignores it, and the simulator flies."""
    shared = params_file(tmp_path, "/**:\n  ros__parameters:\n    time_budget_s: 20\n    periods: 1\n")
    run = _run(node(SIM, "--params-file", shared), ros_env, tmp_path)
    assert run.returncode == 0, run.stdout + run.stderr
    out = run.stdout + run.stderr
    assert "ignoring parameters this node does not have" in out and "time_budget_s" in out, out
    assert "done: 1 periods" in out, out
