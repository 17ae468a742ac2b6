"""A path over DDS (docs/maneuvers.md): ./fwuav demo --path flies it with the default controller in
lock-step, its summary measured again here from the bag by rosbags (an independent reader), the
reference track on fwuav/path (nav_msgs/Path) and every command naming its period's orbit; a path given
to a running controller node over fwuav/set_path, as a third-party node would; bad paths refused in one
line before anything starts."""
from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from processes import Proc

ROOT = Path(__file__).resolve().parent.parent
HELPERS = ROOT / "tests" / "helpers"
SHORT = "path:\n  - hover: 2\n  - to: [0.1, 0.0, 0.0]\n    speed: 0.15\n  - hover: 2\n"


def demo(out: Path, env, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([str(ROOT / "fwuav"), "demo", *args, "-o", str(out)], env=env, capture_output=True,
                          text=True, timeout=900)


def rosbags_messages(bag: Path, topic: str) -> list:
    """The messages of ``topic`` in the bag, read and decoded by rosbags (the definitions the bag carries)."""
    from rosbags.highlevel import AnyReader

    with AnyReader([bag]) as reader:
        conns = [c for c in reader.connections if c.topic == topic]
        return [reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages(connections=conns)]


@pytest.fixture(scope="module")
def flown(tmp_path_factory, ros_env):
    tmp = tmp_path_factory.mktemp("path")
    (tmp / "short.yaml").write_text(SHORT)
    run = demo(tmp / "run", ros_env, "--path", str(tmp / "short.yaml"))
    return tmp / "run", run


def test_the_demo_flies_a_path_and_reports_every_segment(flown):
    out, run = flown
    assert run.returncode == 0, run.stdout + run.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["outcome"] == "flown" and summary["periods_flown_without_their_command"] == []
    kinds = [s["kind"] for s in summary["path"]]
    assert kinds == ["hover", "to", "hover"]
    assert summary["path"][0]["max_cross_track_m"] is None and summary["path"][1]["max_cross_track_m"] < 0.10
    assert all(s["position_error_m"] <= 0.05 for s in summary["path"] if s["kind"] == "hover")
    assert (out / "path.png").exists() and "final position error" in run.stdout
    layout = json.loads((out / "foxglove_layout.json").read_text())
    assert set(layout["configById"]["3D!fwuav"]["topics"]) == {"/fwuav/markers", "/fwuav/path"}


def test_the_summary_is_the_bags_flight_and_the_track_is_on_a_path_topic(flown):
    """Read with rosbags: the body state at the last boundary is final_position_error_m from the path's end,
    every substep of the leg is within the reported cross-track of its line, fwuav/path's poses are the
    reference track (one per period and its end), and each command names its period's orbit."""
    out, run = flown
    summary = json.loads((out / "summary.json").read_text())
    bag = out / "bag"
    states = rosbags_messages(bag, "/fwuav/body_state")
    x = np.array([[m.position.x, m.position.y, m.position.z] for m in states])
    periods, S = summary["periods"], 100
    assert len(x) == periods * S + 1
    assert np.linalg.norm(x[-1] - [0.1, 0.0, 0.0]) == pytest.approx(summary["final_position_error_m"], abs=1e-12)
    leg = summary["path"][1]
    rows = x[leg["first_period"] * S:(leg["first_period"] + leg["periods"]) * S + 1]
    assert np.abs(rows[:, 1:]).max() <= leg["max_cross_track_m"] + 1e-12  # the line is the x axis
    (track,) = rosbags_messages(bag, "/fwuav/path")
    assert track.header.frame_id == "fwuav_ned" and len(track.poses) == periods + 1
    assert [track.poses[-1].pose.position.x, track.poses[-1].pose.position.z] == pytest.approx([0.1, 0.0])
    commands = rosbags_messages(bag, "/fwuav/command")
    names = {c.period_index: c.reference for c in commands}
    assert names[0] == "hover_abdomen" and names[periods - 1] == "hover_abdomen"
    assert any(n.startswith("family/orbit_paper_varying_vx+0.05") for n in names.values())


def test_a_running_controller_takes_a_path_over_its_service(tmp_path, ros_env):
    """sim_node and controller_node hovering in lock-step; a client refuses a bad path (the reply names the
    entry) and gives a good one: the commands from the reply's first period name the family's orbits and
    move the reference along the leg."""
    good, bad = tmp_path / "good.yaml", tmp_path / "bad.yaml"
    good.write_text("path:\n  - to: [0.05, 0.0, 0.0]\n    speed: 0.1\n  - hover: 1\n")
    bad.write_text("path:\n  - hover: 1\n  - to: [0.05, 0.3, 0.0]\n    speed: 0.1\n")
    ctl = Proc.node("controller", "fwuav_mpc.ros.controller_node", {}, ros_env, tmp_path)
    procs = [ctl]
    try:
        ctl.wait_for(r" ready \(")
        sim = Proc.node("sim", "fwuav_sim.ros.sim_node", {"scenario": "hover_abdomen", "periods": 100_000,
                                                            "wait_for_controller_s": 60.0}, ros_env,
                        tmp_path)
        procs.append(sim)
        ctl.wait_for(r"period 3:")
        client = Proc.helper("client", HELPERS / "set_path_client.py", [str(good), str(bad)], ros_env, tmp_path)
        procs.append(client)
        assert client.wait() == 0, client.output()
        reply = json.loads(client.output().strip().splitlines()[-1])
    finally:
        for p in procs[::-1]:
            p.kill()
    assert not reply["bad"]["accepted"] and "path[1].to" in reply["bad"]["message"]
    g = reply["good"]
    assert g["accepted"] and g["first_period"] >= 4 and g["periods"] >= 2, g
    cmds = {int(p): c for p, c in reply["commands"].items()}
    first = g["first_period"]
    assert cmds[first][0].startswith("family/orbit_paper_varying_vx+0.05")
    origins = [cmds[p][1][0] for p in range(first, first + g["periods"] + 1)]
    assert origins[0] == pytest.approx(0.0, abs=1e-12) and all(b >= a for a, b in zip(origins, origins[1:]))
    assert cmds[first + g["periods"]][0] == "hover_abdomen" and origins[-1] == pytest.approx(0.05)
    assert "path refused: path: path[1].to" in ctl.output() and "path accepted" in ctl.output()
    assert "command refused" not in sim.output()  # the simulator flew every command, the path's orbits too


@pytest.mark.parametrize("text, says", [
    ("path: []", "--path short.yaml: path: expected a non-empty list"),
    ("path:\n  - hover: 2\n  - to: [0.5, 0.0, 0.0]\n    speed: 3.0\n", "path[1].speed"),
    ("path:\n  - to: [0.004, 0.0, 0.0]\n    speed: 0.5\n", "path[0]: the leg is 0.4 cm, shorter than one period"),
    ("path:\n  - to: [0.5, 0.0, -0.5]\n    speed: 0.5\n", "path[0]: a vertical speed of 0.354 m/s"),
    ("path:\n  - to: [500.0, 0.0, 0.0]\n    speed: 0.5\n", "path[0].to: [500.0, 0.0, 0.0] is 500.0 m from the start"),
])
def test_a_bad_path_is_refused_in_one_line_before_anything_starts(tmp_path, ros_env, text, says):
    (tmp_path / "short.yaml").write_text(text)
    run = demo(tmp_path / "run", ros_env, "--path", str(tmp_path / "short.yaml"))
    assert run.returncode == 2 and says in run.stderr and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert not (tmp_path / "run").exists()


def test_path_with_periods_or_reference_is_refused(tmp_path, ros_env):
    (tmp_path / "short.yaml").write_text(SHORT)
    for extra in (["--periods", "4"], ["--reference", "family/orbit_paper_varying_vx+0.10_vz+0.00"]):
        run = demo(tmp_path / "run", ros_env, "--path", str(tmp_path / "short.yaml"), *extra)
        assert run.returncode == 2 and "--path" in run.stderr, run.stderr
