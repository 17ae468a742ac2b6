"""A parameter that a node reads once is read-only: ``ros2 param set`` on it is refused with the reason and
the value stays (it reported success and changed nothing before). Real nodes over real DDS; the client
does what ros2cli's ``param set`` and ``param describe`` do (tests/helpers/param_client.py). The MPC node:
tests/test_params_files.py."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from processes import Proc

HELPERS = Path(__file__).resolve().parent / "helpers"


@pytest.mark.parametrize("module, node, params, name, value, default", [
    ("fwuav_sim.ros.record_node", "/fwuav_recorder", {"output": "BAG"}, "chunk_seconds", "2", 1.0),
    ("fwuav_sim.ros.sim_node", "/fwuav_sim", {"wait_for_subscribers": 1, "startup_timeout_s": 600.0},
     "real_time_factor", "3", 1.0),
], ids=["record_node", "sim_node"])
def test_param_set_on_a_read_once_parameter_is_refused(tmp_path, ros_env, module, node, params, name, value, default):
    params = {k: str(tmp_path / "bag") if v == "BAG" else v for k, v in params.items()}
    target = Proc.node("target", module, params, ros_env, tmp_path)
    try:
        client = Proc.helper("client", HELPERS / "param_client.py", [node, name, value], ros_env, tmp_path)
        assert client.wait(timeout=180) == 0, client.output()
        out = json.loads(client.out_path.read_text().strip().splitlines()[-1])
    finally:
        target.interrupt()
    assert not out["set_successful"] and "read-only" in out["set_reason"], out
    assert out["read_only"] is True
    assert out["value"] == out["value_after_set"] == default
