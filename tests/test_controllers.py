"""Any controller of the interface through the ROS stack, as real processes over real DDS: the
example controller (examples/poincare_feedback.py) (b) in ./fwuav demo, (c) as the controller node
against the simulator, (d) in a campaign; each flight equals the offline flight of the same class
(a, control.loop.fly). The simulator's contract on /fwuav/simulator_info reaches a controller that
starts after it, and a controller that cannot answer is refused in one line before anything runs."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from processes import Proc

ROOT = Path(__file__).resolve().parent.parent
FWUAV = str(ROOT / "fwuav")
EXAMPLE = f"{ROOT / 'examples' / 'poincare_feedback.py'}:PoincareFeedback"


@pytest.fixture(scope="module")
def offline():
    """(a): the example flown offline, the errors at the boundaries of 3 periods."""
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.registry import make_controller
    from fwuav_mpc.control.loop import fly

    return fly(make_controller(EXAMPLE, ControlSetup()), 3).errors


def test_the_example_in_the_demo_is_the_offline_flight(tmp_path, ros_env, offline):
    """(b) the demo over DDS, lock-step: the recorded boundary errors are the offline ones."""
    out = tmp_path / "run"
    run = subprocess.run([FWUAV, "demo", "--controller", EXAMPLE, "--periods", "3", "-o", str(out)], env=ros_env,
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    summary = json.loads((out / "summary.json").read_text())
    errors = [b["error_controlled"] for b in summary["boundaries"]]
    assert np.allclose(errors, offline, rtol=1e-9, atol=0), (errors, offline)
    assert summary["controller"] == EXAMPLE and summary["outcome"] == "stabilised"
    assert [s["period"] for s in summary["solves"]] == [0, 1, 2]
    assert "linear Poincare feedback" in summary["solves"][0]["message"]
    assert "refused" not in (out / "logs" / "sim.log").read_text()


def test_the_example_as_a_node_against_the_simulator(tmp_path, ros_env, offline):
    """(c) ./fwuav sim and the controller node, started after it (the simulator waits for a
    controller, wait_for_controller_s): the node gets the simulator's contract, every period flies
    its command, and the flight is the offline one (the boundary errors the node publishes)."""
    from fwuav_sim.ros.launch import ros_argv

    listener = Proc.helper("listener", ROOT / "tests" / "helpers" / "boundary_errors.py", ["4", "300"], ros_env,
                           tmp_path)
    listener.wait_for("ready", timeout=120)
    sim = Proc("sim", [sys.executable, "-m", "fwuav_sim.ros.sim_node",
                       *ros_argv({"scenario": "paper_initial", "periods": 3, "wait_for_controller_s": 120.0})],
               ros_env, tmp_path)
    try:
        sim.wait_for(r"waiting up to 120 s for a controller", timeout=240)
        ctl = Proc("controller", [str(ROOT / "fwuav"), "controller", "--controller", EXAMPLE, "--periods", "3"],
                   ros_env, tmp_path)  # as a user types it (the issue: "--periods N ... never exits")
        try:
            assert sim.wait(timeout=300) == 0, sim.output()
            assert listener.wait(timeout=300) == 0, listener.output()
            assert ctl.wait(timeout=120) == 0, ctl.output()  # periods:=3: it ends by itself once boundary 3 came
        finally:
            ctl.interrupt()
    finally:
        sim.kill()
        listener.kill()
    log, sim_log = ctl.output(), sim.output()
    got = json.loads(listener.output().splitlines()[-1])
    errors = [got[str(p)] for p in range(4)]
    assert np.allclose(errors, offline, rtol=1e-9, atol=0), (errors, offline)
    assert "the simulator's" not in log, log  # the contract matched this node's setup
    assert "refused" not in sim_log and "no command" not in sim_log and "no controller" not in sim_log, sim_log
    assert "controller ready" in log and "FALLBACK" not in log and "period 2: " in log
    assert "controller: done: answered periods 0-2, and boundary 3 arrived" in log and "stopped by" not in log


def test_a_controller_node_names_a_contract_it_does_not_meet(tmp_path, ros_env):
    """The simulator flies n_s = 5; a controller node set up for 10 knot intervals says so in one
    line, from the latched /fwuav/simulator_info it receives after the simulator started."""
    from fwuav_sim.ros.launch import ros_argv

    sim = Proc("sim", [sys.executable, "-m", "fwuav_sim.ros.sim_node",
                       *ros_argv({"scenario": "paper_initial", "periods": 1, "n_s": 5,
                                  "wait_for_controller_s": 120.0, "on_timeout": "stop"})], ros_env, tmp_path)
    try:
        sim.wait_for(r"waiting up to 120 s", timeout=240)
        ctl = Proc("controller", [sys.executable, "-m", "fwuav_mpc.ros.controller_node",
                                  *ros_argv({"controller": "open-loop"})], ros_env, tmp_path)
        try:
            line = ctl.wait_for(r"controller: the simulator's n_s is 5, this controller's 10[^\n]*", timeout=120)
        finally:
            ctl.interrupt()
    finally:
        sim.kill()
    assert "set the parameter n_s" in line


FLY_RUNS = """
import json, sys
from fwuav_mpc.studies.campaign import CampaignConfig, fly_run
cfg = CampaignConfig.from_json(json.loads(open(sys.argv[1]).read())["config"])
print(json.dumps([fly_run((cfg, r)) for r in range(int(sys.argv[2]))]))
"""


def test_the_example_in_a_campaign_equals_its_rows_computed_afresh(tmp_path, ros_env):
    """(d) a 3-run, 2-period campaign of the example on the embedded cluster: each row is the row a
    new process computes for (settings, run id). (In this long-lived pytest process the example's rows
    came out 5e-12 apart from the workers' in a fresh-clone run, unexplained so far, while the MPC's
    and the open loop's agree bit for bit here: tests/test_campaign.py.)"""
    import pyarrow.parquet as pq

    out = tmp_path / "camp"
    run = subprocess.run([FWUAV, "campaign", "--controller", EXAMPLE, "--runs", "3", "--periods", "2", "--workers", "1",
                          "-o", str(out)], env=ros_env, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stdout + run.stderr
    config = json.loads((out / "campaign.json").read_text())["config"]
    assert config["controller"] == EXAMPLE and len(config["controller_source"]) == 64
    rows = pq.read_table(out / "runs.parquet").to_pylist()
    fresh = subprocess.run([sys.executable, "-c", FLY_RUNS, str(out / "campaign.json"), "3"], env=ros_env,
                           capture_output=True, text=True, timeout=600, check=True)
    for row, here in zip(rows, json.loads(fresh.stdout.splitlines()[-1])):
        assert row["error"] == here["error"] and row["outcome"] == here["outcome"], row["run_id"]
    assert [r["run_id"] for r in rows] == [0, 1, 2]


BAD = {
    "does not import": ("raise RuntimeError('boom')\n", r"cannot import .* \(RuntimeError: boom\)"),
    "not a controller": ("C = 3\n", r"C is not a controller"),
    "wrong shape": ("import numpy as np\nclass C:\n    def __init__(self, setup):\n        self.setup = setup\n"
                    "    def compute(self, b):\n        return np.zeros((6, 3))\n",
                    r"compute returned Delta of shape \(6, 3\), expected \(6, 11\)"),
    "non-finite": ("import numpy as np\nclass C:\n    def __init__(self, setup):\n        self.setup = setup\n"
                   "    def compute(self, b):\n        return np.full((6, 11), np.inf)\n", r"non-finite Delta"),
}


@pytest.mark.parametrize("verb", ["demo", "campaign"])
@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_controller_is_refused_before_anything_runs(tmp_path, ros_env, verb, case):
    body, message = BAD[case]
    path = tmp_path / "bad.py"
    path.write_text(body)
    out = tmp_path / "out"
    run = subprocess.run([FWUAV, verb, "--controller", f"{path}:C", "--periods", "1", "-o", str(out)], env=ros_env,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 2, run.stdout + run.stderr
    lines = [ln for ln in run.stderr.splitlines() if not ln.startswith("fwuav: ")]  # the entry script's build lines
    assert len(lines) == 1 and "Traceback" not in run.stderr, run.stderr
    assert lines[0].startswith(f"fwuav {verb}: --controller {path}:C: "), lines[0]
    import re

    assert re.search(message, lines[0]), lines[0]
    assert not out.exists() or not any(out.iterdir())
