"""The bags open in Foxglove (issue #16): a bag recorded by ``./fwuav record`` and one written by
``./fwuav demo`` are read with Foxglove's own TypeScript libraries (tests/foxglove/package.json:
@mcap/core + @mcap/support to read, @foxglove/rosmsg in ros2 mode to parse each schema,
@foxglove/rosmsg2-serialization to decode) with no decode failure and the same body states as
rosbags; the layout the demo ships beside its bag names only topics and message paths that exist
in the bag's message definitions. Needs Node.js (node, npm); skipped, saying so, without it."""
from __future__ import annotations

import fcntl
import hashlib
import json
import shutil
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from processes import Proc

from fwuav_sim.bag import BagReader, BagWriter, mcap_file
from fwuav_sim.foxglove import DELTA_NAMES, LAYOUT_FILE, layout
from fwuav_sim.scenario import resolve

ROOT = Path(__file__).resolve().parent.parent
JS = Path(__file__).resolve().parent / "foxglove"
S = 100  # substeps per period
TOPICS = {"/clock", "/fwuav/simulator_info", "/fwuav/body_state", "/fwuav/boundary_state", "/fwuav/odometry",
          "/fwuav/wing_state", "/fwuav/diagnostics", "/fwuav/markers", "/fwuav/tracking_error", "/tf", "/tf_static"}
CLOSED_LOOP = TOPICS | {"/fwuav/command", "/fwuav/controller_status"}


@pytest.fixture(scope="session")
def node() -> str:
    """The node binary, with the pinned libraries installed by ``npm ci`` into the git-ignored
    tests/foxglove/node_modules (once per package-lock.json; a lock file serializes sessions)."""
    exe, npm = shutil.which("node"), shutil.which("npm")
    if exe is None or npm is None:
        reason = ("Node.js (node and npm) is not on PATH: the Foxglove check runs Foxglove's TypeScript "
                  "libraries (@mcap/core, @foxglove/rosmsg, @foxglove/rosmsg2-serialization) under node")
        warnings.warn(f"tests/test_foxglove.py skipped: {reason}", stacklevel=1)  # shown without -rs
        pytest.skip(reason)
    want = hashlib.sha256((JS / "package-lock.json").read_bytes()).hexdigest()
    stamp = JS / "node_modules" / ".fwuav-package-lock.sha256"
    with open(JS / ".npm-ci.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not stamp.exists() or stamp.read_text() != want:
            run = subprocess.run([npm, "ci", "--ignore-scripts", "--no-audit", "--no-fund"], cwd=JS,
                                 capture_output=True, text=True, timeout=600)
            assert run.returncode == 0, f"npm ci in {JS} failed:\n{run.stdout}\n{run.stderr}"
            stamp.write_text(want)
    return exe


def foxglove_check(node: str, bag: Path, layout_file: Path | None = None) -> dict:
    argv = [node, str(JS / "check.mjs"), str(mcap_file(bag))] + ([str(layout_file)] if layout_file else [])
    run = subprocess.run(argv, cwd=JS, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    return json.loads(run.stdout)


def rosbags_body_states(bag: Path) -> np.ndarray:
    """Rows as check.mjs writes them, read and decoded by rosbags (an independent reader)."""
    from rosbags.highlevel import AnyReader

    with AnyReader([bag]) as reader:
        conns = [c for c in reader.connections if c.topic == "/fwuav/body_state"]
        rows = []
        for c, _, raw in reader.messages(connections=conns):
            m = reader.deserialize(raw, c.msgtype)
            rows.append([m.time_s, m.period_index, m.substep_index, m.position.x, m.position.y, m.position.z,
                         *m.attitude, m.velocity.x, m.velocity.y, m.velocity.z,
                         m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z])
    return np.array(rows, dtype=float)


def assert_opens_in_foxglove(result: dict, bag: Path, topics: set[str]) -> None:
    assert topics <= set(result["topics"]), sorted(result["topics"])
    for topic, t in result["topics"].items():
        assert t["error"] is None and t["failures"] == 0, (topic, t)
        assert t["count"] > 0, topic
    got = np.array(result["bodyStates"], dtype=float)
    ref = rosbags_body_states(bag)
    assert got.shape == ref.shape and len(got) > S
    assert np.abs(got - ref).max() <= 1e-12
    # the butterfly's markers ride its TF frames (frame-locked): the body, the abdomen and the wings
    assert sorted(result["markerFrames"]) == sorted(["fwuav_body", "abdomen", "wing_right", "wing_left"])


# --------------------------------------------------------------------------------------------------
# A bag recorded by ./fwuav record (open loop, 2 periods)


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, ros_env) -> Path:
    tmp = tmp_path_factory.mktemp("foxglove_record")
    bag = tmp / "bag"
    rec = Proc("fwuav_record", [str(ROOT / "fwuav"), "record", "-o", str(bag)], ros_env, tmp)
    try:
        rec.wait_for("recording to", timeout=300)
        doc = yaml.safe_load(resolve("hover_abdomen").read_text())
        doc["simulation"]["periods"] = 2
        (tmp / "scenario.yaml").write_text(yaml.safe_dump(doc))
        sim = Proc.node("foxglove_sim", "fwuav_sim.ros.sim_node",
                        {"scenario": str(tmp / "scenario.yaml"), "periods": 2, "wait_for_subscribers": 1}, ros_env, tmp)
        assert sim.wait() == 0, sim.output()
    finally:
        rec.interrupt()
    assert "closed" in rec.output(), rec.output()
    return bag


def test_recorded_bag_opens_in_foxglove(node, recorded):
    result = foxglove_check(node, recorded)
    assert result["reader"] == "indexed"
    assert_opens_in_foxglove(result, recorded, TOPICS)
    assert result["topics"]["/fwuav/body_state"]["count"] == 2 * S + 1
    assert result["topics"]["/fwuav/tracking_error"]["count"] == 2 * S + 1  # the simulator's, every sample
    assert result["topics"]["/fwuav/boundary_state"]["count"] == 3  # the boundaries of periods 0, 1, 2


def test_old_section_labels_are_rejected_by_foxglove(node, recorded, tmp_path):
    """The check sees the defect of #16: the same messages under the old ``MSG: pkg/msg/Type``
    labels fail to decode on every topic but /clock (its one dependency is built into the parser)."""
    reader = BagReader(recorded)
    topics = reader.topic_list()
    old = tmp_path / "old"
    with BagWriter(old) as w:
        ids = {}
        for m in reader.messages():
            if m.topic not in ids:
                t = topics[m.topic]
                text = "\n".join(f"MSG: {ln[5:].replace('/', '/msg/', 1)}" if ln.startswith("MSG: ") else ln
                                 for ln in t.definition.split("\n"))
                ids[m.topic] = w.add_topic(m.topic, t.type_name, t.qos, definition=text)
            w.write(ids[m.topic], m.log_time_ns, m.data)
    result = foxglove_check(node, old)
    failed = {t for t, v in result["topics"].items() if v["failures"]}
    assert failed == TOPICS - {"/clock"}, result["topics"]
    assert all(v["failures"] == v["count"] for t, v in result["topics"].items() if t in failed)
    assert "Expected 1 top level type definition for 'std_msgs/Header'" in result["topics"]["/fwuav/body_state"]["error"]


def test_a_bag_cut_short_opens_in_foxglove(node, recorded, tmp_path):
    """What kill -9 leaves (no summary, no index): read front to back, as Foxglove does an
    unindexed file, every message of the completed chunks decodes."""
    reader = BagReader(recorded)
    topics = reader.topic_list()
    cut = tmp_path / "cut"
    w = BagWriter(cut, chunk_bytes=16384)
    ids = {}
    for m in reader.messages():
        if m.topic not in ids:
            ids[m.topic] = w.add_topic(m.topic, topics[m.topic].type_name, topics[m.topic].qos)
        w.write(ids[m.topic], m.log_time_ns, m.data)
    durable = w.message_counts()  # the bag is left open: no summary, the last chunk not written
    assert 0 < sum(durable.values()) < sum(1 for _ in reader.messages())
    result = foxglove_check(node, cut)
    assert result["reader"] == "stream"
    assert {t: v["count"] for t, v in result["topics"].items() if v["count"]} == {t: n for t, n in durable.items() if n}
    assert all(v["failures"] == 0 and v["error"] is None for v in result["topics"].values()), result["topics"]


# --------------------------------------------------------------------------------------------------
# The demo's bag and layout (1 period, a small work budget: the outcome does not depend on the load)


@pytest.fixture(scope="module")
def demo_run(tmp_path_factory, ros_env) -> Path:
    out = tmp_path_factory.mktemp("foxglove_demo") / "run"
    run = subprocess.run([str(ROOT / "fwuav"), "demo", "--controller", "mpc", "--periods", "1", "--max-jacobians", "1", "-o",
                          str(out)],
                         env=ros_env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    return out


@pytest.fixture(scope="module")
def demo_check(node, demo_run) -> dict:
    return foxglove_check(node, demo_run / "bag", demo_run / LAYOUT_FILE)


def test_demo_bag_opens_in_foxglove(demo_check, demo_run):
    assert_opens_in_foxglove(demo_check, demo_run / "bag", CLOSED_LOOP)
    assert demo_check["topics"]["/fwuav/command"]["count"] == 1


def test_demo_layout_names_what_the_bag_holds(demo_check, demo_run):
    """Every topic and message path of the shipped layout resolves against the bag's parsed
    definitions (a wrong field name fails) and gives numbers on the recorded messages."""
    doc = json.loads((demo_run / LAYOUT_FILE).read_text())
    items = demo_check["layout"]
    assert {i["panel"] for i in items} == set(doc["configById"])  # every panel was checked
    for i in items:
        assert i["error"] is None, i
        assert i["messages"] > 0, i
    three_d = doc["configById"]["3D!fwuav"]
    assert three_d["followTf"] == "world" and set(three_d["topics"]) == {"/fwuav/markers"}
    assert next(i for i in items if i["panel"] == "3D!fwuav")["schema"] == "visualization_msgs/msg/MarkerArray"
    series = [i for i in items if i["role"] == "series"]
    assert all(i["numeric"] for i in series), [i for i in series if not i["numeric"]]
    assert all(isinstance(i["sample"], float | int) for i in series if not i["mapped"])
    # The six Delta: each slice is one parameter's knots, as long as the knot times on the x axis.
    x = next(i for i in items if i["panel"] == "Plot!delta" and i["role"] == "x")
    deltas = [i for i in series if i["panel"] == "Plot!delta"]
    assert len(deltas) == len(DELTA_NAMES) == 6
    knots = len(x["sample"])
    assert all(len(i["sample"]) == knots for i in deltas)
    from rosbags.highlevel import AnyReader

    with AnyReader([demo_run / "bag"]) as reader:
        conns = [c for c in reader.connections if c.topic == "/fwuav/command"]
        cmd = next(reader.deserialize(raw, c.msgtype) for c, _, raw in reader.messages(connections=conns))
    table = np.asarray(cmd.delta).reshape(6, -1)  # delta[p * (N_s + 1) + k]: parameter p at knot k
    assert knots == table.shape[1] == len(cmd.knot_times_s)
    labels = [p["label"] for p in doc["configById"]["Plot!delta"]["paths"]]
    assert labels == list(DELTA_NAMES)
    for p, delta_series in enumerate(deltas):  # delta_series p is parameter p, knot by knot
        np.testing.assert_array_equal(delta_series["sample"], table[p], err_msg=DELTA_NAMES[p])
    np.testing.assert_array_equal(x["sample"], cmd.knot_times_s)
    paths = {i["path"] for i in series}
    for needed in ("/fwuav/tracking_error.position_error.x", "/fwuav/tracking_error.attitude_error.z",
                   "/fwuav/tracking_error.weighted_error", "/fwuav/controller_status.cost"):
        assert needed in paths


def test_a_wrong_field_name_in_the_layout_fails(node, demo_run, tmp_path):
    doc = layout(11)
    doc["configById"]["Plot!position"]["paths"][0]["value"] = "/fwuav/body_state.pos.x"
    doc["configById"]["Plot!attitude"]["paths"][0]["value"] = "/fwuav/odometry.pose.orientation.x"
    doc["configById"]["RawMessages!status"]["topicPath"] = "/fwuav/controller_state"
    bad = tmp_path / "bad_layout.json"
    bad.write_text(json.dumps(doc))
    items = foxglove_check(node, demo_run / "bag", bad)["layout"]
    errors = {i["path"]: i["error"] for i in items if i["error"]}
    assert set(errors) == {"/fwuav/body_state.pos.x", "/fwuav/odometry.pose.orientation.x",
                           "/fwuav/controller_state"}, errors
    assert "has no field 'pos'" in errors["/fwuav/body_state.pos.x"]
    assert "has no field 'orientation'" in errors["/fwuav/odometry.pose.orientation.x"]


# --------------------------------------------------------------------------------------------------
# A demo in a steady headwind (docs/wind.md): the wind on its topic, in the bag and in the layout


@pytest.fixture(scope="module")
def wind_demo(tmp_path_factory, ros_env) -> Path:
    out = tmp_path_factory.mktemp("foxglove_wind") / "run"
    run = subprocess.run([str(ROOT / "fwuav"), "demo", "--wind", "-0.5,0,0", "--periods", "2", "-o", str(out)],
                         env=ros_env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "holding its place on family/orbit_paper_varying_vx+0.50_vz+0.00" in run.stdout, run.stdout
    return out


def test_wind_demo_holds_its_place_and_records_the_wind(node, wind_demo):
    """The demo in a 0.5 m/s headwind: the held orbit's file is the 0.5 m/s forward orbit seen from the ground
    (it closes in place in its wind), the summary names the wind and the position error, the bag opens in
    Foxglove with /fwuav/wind (-0.5, 0, 0 at every substep), and every panel of the layout, the wind's too,
    resolves against it."""
    from fwuav_sim.bag import decoded
    from fwuav_sim.model.simulate import simulate
    from fwuav_sim.scenario import load_scenario

    held = load_scenario(str(wind_demo / "held_orbit.yaml"))
    assert held.wind.steady_mps == (-0.5, 0.0, 0.0) and held.mean_velocity == (0.0, 0.0, 0.0)
    tr = simulate(held.model, held.kinematics, held.state0, 1, 200, wind=held.wind)
    assert np.abs(tr.x[0, -1] - tr.x[0, 0]).max() < 1e-6  # held in place (the orbit's own residual: 4e-14 m)
    summary = json.loads((wind_demo / "summary.json").read_text())
    assert summary["wind"]["plant"] == {"steady_mps": [-0.5, 0.0, 0.0]} and summary["wind"]["told_mps"] == [-0.5, 0, 0]
    assert summary["outcome"] == "stabilised" and summary["position_error_at_end_m"] < 0.05
    w = np.array([[m.vector.x, m.vector.y, m.vector.z] for _, m in decoded(wind_demo / "bag", {"/fwuav/wind"})])
    assert w.shape == (2 * S + 1, 3) and (w == [-0.5, 0.0, 0.0]).all()
    result = foxglove_check(node, wind_demo / "bag", wind_demo / LAYOUT_FILE)
    assert_opens_in_foxglove(result, wind_demo / "bag", CLOSED_LOOP | {"/fwuav/wind"})
    items = result["layout"]
    assert "Plot!wind" in {i["panel"] for i in items}
    for i in items:
        assert i["error"] is None and i["messages"] > 0, i
    wind = [i for i in items if i["panel"] == "Plot!wind" and i["role"] == "series"]
    assert len(wind) == 3 and [i["sample"] for i in wind] == [-0.5, 0.0, 0.0]


# --------------------------------------------------------------------------------------------------
# A demo on estimated state (docs/sensing.md): the sensors and the estimate in the bag and in the layout


def test_a_demo_on_estimated_state_opens_in_foxglove_with_its_sensing_panel(node, tmp_path, ros_env):
    out = tmp_path / "run"
    run = subprocess.run([str(ROOT / "fwuav"), "demo", "--sensing", "noisy", "--periods", "2", "-o", str(out)],
                         env=ros_env, capture_output=True, text=True, timeout=900)
    # a flown demo (its outcome is the flight's: on Flappy's sensors 2 periods from the paper's state do not
    # bring the error below its start, docs/sensing.md)
    assert run.returncode in (0, 1) and "outcome: " in run.stdout, run.stdout + run.stderr
    result = foxglove_check(node, out / "bag", out / LAYOUT_FILE)
    sensing = {"/fwuav/imu", "/fwuav/mocap/pose", "/fwuav/estimate/boundary_state", "/fwuav/estimate/odometry",
               "/fwuav/estimate/error"}
    assert_opens_in_foxglove(result, out / "bag", CLOSED_LOOP | sensing)
    items = result["layout"]
    assert "Plot!sensing" in {i["panel"] for i in items}
    for i in items:
        assert i["error"] is None and i["messages"] > 0, i
    series = [i for i in items if i["panel"] == "Plot!sensing" and i["role"] == "series"]
    assert len(series) == 3 and all(isinstance(i["sample"], float) for i in series)
