"""Two vehicles in one ROS graph over real DDS: simulators under /uav1 and /uav2 (``-r __ns:=``), the
second without /clock, recorded by one recorder at the root (both vehicles, one bag) and by one under
/uav1 with its default prefixes (its own vehicle only). docs/ros2.md, "Namespaces and two vehicles"."""
from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from processes import Proc

from fwuav_sim.bag import BagReader, decoded
from fwuav_sim.ros.launch import ros_argv

S = 100
PERIODS = 3
VEHICLE_TOPICS = ("body_state", "boundary_state", "odometry", "wing_state", "diagnostics", "tracking_error",
                  "markers", "simulator_info")


def _node(name: str, module: str, params: dict, namespace: str, env: dict, tmp: Path) -> Proc:
    argv = [sys.executable, "-m", module, *ros_argv(params)] + (["-r", f"__ns:={namespace}"] if namespace else [])
    return Proc(name, argv, env, tmp)


@pytest.fixture(scope="module")
def two_vehicles(tmp_path_factory, ros_env):
    tmp = tmp_path_factory.mktemp("namespaces")
    both = _node("rec_both", "fwuav_sim.ros.record_node",
                 {"output": str(tmp / "both"), "prefixes": ["/uav1/", "/uav2/", "/clock", "/tf", "/tf_static"]}, "",
                 ros_env, tmp)
    own = _node("rec_uav1", "fwuav_sim.ros.record_node", {"output": str(tmp / "uav1")}, "/uav1", ros_env, tmp)
    procs = [both, own]
    try:
        both.wait_for("recording to")
        own.wait_for("recording to")
        sims = [_node("sim_uav1", "fwuav_sim.ros.sim_node", {"periods": PERIODS, "wait_for_subscribers": 2}, "/uav1",
                      ros_env, tmp),
                _node("sim_uav2", "fwuav_sim.ros.sim_node", {"periods": PERIODS, "wait_for_subscribers": 1,
                                                             "publish_clock": False}, "/uav2", ros_env, tmp)]
        procs += sims
        for sim in sims:
            assert sim.wait() == 0, sim.output()
    finally:
        for p in procs:
            p.interrupt()
    for rec in (both, own):
        assert "closed" in rec.output(), rec.output()
    return tmp / "both", tmp / "uav1"


def test_one_recorder_records_both_vehicles_and_one_clock(two_vehicles):
    both, _ = two_vehicles
    counts = Counter(m.topic for m in BagReader(both).messages())
    for ns in ("/uav1", "/uav2"):
        assert counts[f"{ns}/fwuav/body_state"] == PERIODS * S + 1, counts
        assert counts[f"{ns}/fwuav/boundary_state"] == PERIODS + 1, counts
        assert counts[f"{ns}/fwuav/markers"] == PERIODS, counts
        for key in VEHICLE_TOPICS:
            assert counts[f"{ns}/fwuav/{key}"] > 0, (key, counts)
    assert counts["/clock"] == PERIODS * S + 1, counts  # /uav1's only: publish_clock false on /uav2
    assert counts["/tf_static"] == 2, counts  # one latched message per vehicle
    assert counts["/tf"] == 2 * (PERIODS * S + 1 + PERIODS), counts


def test_each_vehicle_has_its_own_frames_under_one_world(two_vehicles):
    both, _ = two_vehicles
    edges = Counter()
    for _, msg in decoded(both, {"/tf", "/tf_static"}):
        for ts in msg.transforms:
            edges[(ts.header.frame_id, ts.child_frame_id)] += 1
    for v in ("uav1", "uav2"):
        assert edges[(f"{v}/fwuav_ned", f"{v}/fwuav_body")] == PERIODS * S + 1
        for child in ("wing_right", "wing_left", "abdomen"):
            assert edges[(f"{v}/fwuav_body", f"{v}/{child}")] == PERIODS * S + 1
        assert edges[("world", f"{v}/odom")] == 1
        info = [msg for _, msg in decoded(both, {f"/{v}/fwuav/simulator_info"})]
        assert [m.header.frame_id for m in info] == [f"{v}/fwuav_ned"]  # the vehicle's own NED frame
        assert edges[(f"{v}/odom", f"{v}/fwuav_ned")] == 1
        assert edges[(f"{v}/fwuav_body", f"{v}/base_link")] == 1
    assert all(e[0] == "world" or e[0].split("/")[0] == e[1].split("/")[0] for e in edges), edges


def test_the_two_vehicles_fly_the_same_flight_undisturbed(two_vehicles):
    """Same scenario, separate nodes: their body states agree to the bit (neither took the other's
    commands or samples)."""
    both, _ = two_vehicles
    x = {ns: np.array([[m.position.x, m.position.y, m.position.z, *m.attitude]
                       for _, m in decoded(both, {f"{ns}/fwuav/body_state"})]) for ns in ("/uav1", "/uav2")}
    assert x["/uav1"].shape == (PERIODS * S + 1, 12)
    assert np.array_equal(x["/uav1"], x["/uav2"])


def test_a_namespaced_recorder_records_its_own_vehicle(two_vehicles):
    """Under /uav1 the default prefixes (fwuav/ relative, /clock, /tf, /tf_static absolute) record /uav1's
    topics and none of /uav2's (a root prefix /fwuav/ recorded only /clock here before)."""
    _, own = two_vehicles
    counts = Counter(m.topic for m in BagReader(own).messages())
    assert counts["/uav1/fwuav/body_state"] == PERIODS * S + 1, counts
    assert not [t for t in counts if t.startswith("/uav2/")], counts
    assert {t for t in counts if not t.startswith("/uav1/fwuav/")} == {"/clock", "/tf", "/tf_static"}, counts
