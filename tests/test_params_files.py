"""Every node starts from its shipped params file (share/<package>/config/<node>.yaml, found through
the ament index as `ros2 pkg prefix --share` would), as real processes over real DDS; whole numbers
are accepted for decimal parameters at start-up; a later `ros2 param set` is refused (read-only)."""
from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import pytest
import yaml

from processes import Proc

from fwuav_mpc.ros import controller_node, mpc_node
from fwuav_sim.bag import BagReader, decoded
from fwuav_sim.ros import estimator_node, record_node, replay_node, sim_node
from fwuav_sim.ros.launch import ros_argv

HELPERS = Path(__file__).resolve().parent / "helpers"
SRC = Path(__file__).resolve().parent.parent / "fwuav_ws" / "src"
#: executable -> (package, module, parameter table, node name)
NODES = {
    "sim_node": ("fwuav_sim", "fwuav_sim.ros.sim_node", sim_node.PARAMS, "fwuav_sim"),
    "record_node": ("fwuav_sim", "fwuav_sim.ros.record_node", record_node.PARAMS, "fwuav_recorder"),
    "replay_node": ("fwuav_sim", "fwuav_sim.ros.replay_node", replay_node.PARAMS, "fwuav_replay"),
    "estimator_node": ("fwuav_sim", "fwuav_sim.ros.estimator_node", estimator_node.PARAMS, "fwuav_estimator"),
    "mpc_node": ("fwuav_mpc", "fwuav_mpc.ros.mpc_node", mpc_node.PARAMS, "fwuav_mpc"),
    "controller_node": ("fwuav_mpc", "fwuav_mpc.ros.controller_node", controller_node.PARAMS, "fwuav_controller"),
}


def shipped(executable: str) -> Path:
    from ament_index_python.packages import get_package_share_directory

    package = NODES[executable][0]
    return Path(get_package_share_directory(package)) / "config" / f"{executable}.yaml"


def start(executable: str, params: dict, env: dict, tmp: Path) -> Proc:
    """``python -m MODULE --ros-args --params-file <shipped file> -p k:=v ...``"""
    module = NODES[executable][1]
    return Proc(executable, [sys.executable, "-m", module, *ros_argv(params, shipped(executable))], env, tmp)


@pytest.mark.parametrize("executable", sorted(NODES))
def test_shipped_params_file_has_every_parameter_at_its_default_with_a_comment(executable):
    package, _, table, node_name = NODES[executable]
    path = shipped(executable)
    assert path.read_text() == (SRC / package / "config" / f"{executable}.yaml").read_text()  # installed = source
    section = yaml.safe_load(path.read_text())[node_name]["ros__parameters"]
    assert list(section) == [p.name for p in table]
    for p in table:
        assert section[p.name] == p.default and type(section[p.name]) is type(p.default), p.name
    lines = path.read_text().splitlines()
    for p in table:
        i = next(i for i, line in enumerate(lines) if line.strip().startswith(f"{p.name}:"))
        assert lines[i - 1].strip().startswith(f"# {p.description}"), p.name
        if p.range is not None and not isinstance(p.default, bool):
            assert re.search(r"\[[-0-9.e+]+, [-0-9.e+]+\]", lines[i - 1]), lines[i - 1]


#: How a row of the executable's parameter table in docs/nodes.md begins (mpc_node: a list in its
#: paragraph of docs/mpc.md).
DOC_ROWS = {"sim_node": "| ", "record_node": "| record | ", "replay_node": "| replay | ", "estimator_node": "| estimator | ",
            "mpc_node": None,
            "controller_node": None}
DOCS = SRC.parent.parent / "docs"
NODES_DOC = (DOCS / "nodes.md").read_text()


def mpc_paragraph() -> str:
    """The paragraph of docs/mpc.md that lists mpc_node's parameters: '`mpc_node` (parameters ... )'."""
    text = (DOCS / "mpc.md").read_text()
    start = text.index("`mpc_node` (the controller node")
    return text[start:text.index(")\nsolves at every period boundary", start)]


@pytest.mark.parametrize("executable, param", [(e, p) for e in sorted(NODES) for p in NODES[e][2]],
                         ids=lambda v: v if isinstance(v, str) else v.name)
def test_every_parameter_is_in_the_docs_with_its_default(executable, param):
    """docs/nodes.md is where a ROS user looks a parameter up: the sim, record and replay tables have one
    row per parameter with its declared default; the MPC node's paragraph names each of its own."""
    if DOC_ROWS[executable] is None:
        assert f"`{param.name}`" in mpc_paragraph()
        return
    rows = re.findall(rf"^{re.escape(DOC_ROWS[executable])}`{param.name}` \| ([^|]+) \|", NODES_DOC, re.M)
    assert len(rows) == 1, rows
    if isinstance(param.default, (int, float)) and not isinstance(param.default, bool):
        assert float(rows[0].split()[0]) == pytest.approx(float(param.default)), rows[0]


@pytest.fixture(scope="module")
def flights(tmp_path_factory, ros_env):
    """record_node and sim_node (free-running, 2 periods), then replay_node of the bag, each from its
    shipped file; decimal parameters given as whole numbers (real_time_factor:=0, rate:=0, ...)."""
    tmp = tmp_path_factory.mktemp("params_files")
    bag = tmp / "bag"
    rec = start("record_node", {"output": str(bag), "chunk_seconds": 1}, ros_env, tmp)
    sim = None
    try:
        rec.wait_for("recording to")
        sim = start("sim_node", {"periods": 2, "lockstep": False, "real_time_factor": 0, "wait_for_subscribers": 1,
                                 "startup_timeout_s": 60}, ros_env, tmp)
        sim_rc = sim.wait(timeout=240)
    finally:
        for p in (sim, rec):
            if p:
                p.interrupt()
    replay = start("replay_node", {"bag": str(bag), "rate": 0, "startup_timeout_s": 1}, ros_env, tmp)
    replay_rc = replay.wait(timeout=120)
    return {"bag": bag, "sim_rc": sim_rc, "sim": sim.output(), "rec": rec.output(), "replay_rc": replay_rc,
            "replay": replay.output()}


def test_sim_and_record_nodes_run_from_their_params_files(flights):
    assert flights["sim_rc"] == 0, flights["sim"]
    assert "done: 2 periods" in flights["sim"], flights["sim"]
    assert "closed" in flights["rec"], flights["rec"]
    states = [msg for _, msg in decoded(flights["bag"], {"/fwuav/body_state"})]
    assert len(states) == 2 * 100 + 1  # every substep of both periods and the final boundary


def test_replay_node_runs_from_its_params_file(flights):
    assert flights["replay_rc"] == 0, flights["replay"]
    n = sum(1 for _ in BagReader(flights["bag"]).messages(None))
    assert re.search(rf"replayed {n} messages", flights["replay"]), flights["replay"]


def test_mpc_node_runs_from_its_params_file_and_takes_whole_numbers_for_decimals(tmp_path, ros_env):
    mpc = start("mpc_node", {"time_budget_s": 20}, ros_env, tmp_path)  # -p time_budget_s:=20, an INTEGER
    try:
        mpc.wait_for("mpc ready", timeout=240)
        ask = Proc.helper("param_client", HELPERS / "param_client.py", ["fwuav_mpc", "time_budget_s", "5"], ros_env,
                          tmp_path)
        assert ask.wait(timeout=120) == 0, ask.output()
        answer = json.loads(ask.out_path.read_text().strip().splitlines()[-1])
    finally:
        rc = mpc.interrupt()
    assert rc == 0, mpc.output()
    assert answer["value"] == 20.0 and answer["type"] == "DOUBLE", answer  # read as 20.0
    assert answer["descriptor_type"] == "DOUBLE" and answer["floating_point_range"] == [[0.01, 3600.0]], answer
    # `ros2 param set /fwuav_mpc time_budget_s 5`: refused, as the node reads it once (it reported success and
    # changed nothing before; tests/test_read_only_params.py)
    assert not answer["set_successful"] and "read-only" in answer["set_reason"], answer
    assert answer["read_only"] and answer["value_after_set"] == 20.0 and answer["type_after_set"] == "DOUBLE", answer


def test_bag_qos_metadata_holds_what_discovery_reports(flights):
    """offered_qos_profiles hold the publishers' reliability and durability; their history and depth
    are not in DDS discovery, so the bag says history unknown, depth 0 (as rosbag2's bags do), not
    the publishers' keep-last 1000 (docs/nodes.md, "Bags")."""
    meta = yaml.safe_load((flights["bag"] / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    qos = {t["topic_metadata"]["name"]: t["topic_metadata"]["offered_qos_profiles"]
           for t in meta["topics_with_message_count"]}
    (body,) = qos["/fwuav/body_state"]
    assert (body["reliability"], body["durability"]) == ("reliable", "volatile")
    assert (body["history"], body["depth"]) == ("unknown", 0), body
    (markers,) = qos["/fwuav/markers"]
    assert markers["durability"] == "transient_local" and markers["depth"] == 0
