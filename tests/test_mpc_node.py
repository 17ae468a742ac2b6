"""One closed-loop period over real DDS: recorder, mpc_node and sim_node as separate processes.
The command is for period 0, the status is published, and the recorded flight is the offline
flight with exactly the commanded Delta."""
from __future__ import annotations

import re

import numpy as np
import pytest
import yaml

from processes import Proc

from fwuav_sim.offline import simulate_to_files
from fwuav_sim.bag import decoded
from fwuav_sim.scenario import resolve

S = 100


@pytest.fixture(scope="module")
def closed_loop(tmp_path_factory, ros_env):
    tmp = tmp_path_factory.mktemp("closed_loop")
    bag = tmp / "bag"
    rec = Proc.node("rec", "fwuav_sim.ros.record_node", {"output": str(bag)}, ros_env, tmp)
    mpc = Proc.node("mpc", "fwuav_mpc.ros.mpc_node", {"periods": 1, "max_iterations": 3, "max_jacobians": 1},
                    ros_env, tmp)
    sim = None
    try:
        rec.wait_for("recording to")
        mpc.wait_for("mpc ready", timeout=240)  # a safety net: a cold numba cache compiles first
        sim = Proc.node("sim", "fwuav_sim.ros.sim_node", {"scenario": "paper_initial", "periods": 1,
                                                      "wait_for_subscribers": 2, "wait_for_controller_s": 30.0,
                                                      "command_timeout_s": 60.0, "on_timeout": "stop"},
                        ros_env, tmp)
        assert sim.wait(timeout=180) == 0, sim.output() + mpc.output()
    finally:
        for p in (sim, mpc, rec):
            if p:
                p.interrupt()
    return {"tmp": tmp, "bag": bag, "mpc": mpc.output(), "sim": sim.output()}


def test_command_and_status_for_period_zero(closed_loop):
    cmds = [m for _, m in decoded(closed_loop["bag"], {"/fwuav/command"})]
    status = [m for _, m in decoded(closed_loop["bag"], {"/fwuav/controller_status"})]
    assert [c.period_index for c in cmds] == [0] and cmds[0].start_time_s == 0.0
    assert [s.period_index for s in status] == [0]
    assert status[0].iterations >= 1 and status[0].cost < status[0].cost_at_zero and status[0].message
    ratio = float(status[0].message.rsplit("= ", 1)[1].removesuffix(" T"))  # "...; solve 0.5 s = 5.9 T"
    assert ratio == pytest.approx(status[0].solve_time_s / 0.0851, rel=0.01, abs=0.01)
    jacobians = int(re.search(r"(\d+) Jacobians", status[0].message).group(1))
    assert "WALL-CLOCK CAP" not in status[0].message and 1 <= jacobians <= 3  # 1 per descent, 1 + 2 extra starts
    assert np.abs(np.asarray(cmds[0].delta)).max() > 0.0
    assert "period 0: J" in closed_loop["mpc"] and "refused" not in closed_loop["sim"]
    # the printed max|Delta| is the applied command's (the recorded one), the horizon's labelled as such
    m = re.search(r"max\|Delta\| (\d\.\d{3}) rad applied \(horizon of 2 periods: (\d\.\d{3}) rad\)", closed_loop["mpc"])
    assert m, closed_loop["mpc"]
    assert float(m.group(1)) == pytest.approx(np.abs(np.asarray(cmds[0].delta)).max(), abs=5e-4)
    assert float(m.group(2)) >= float(m.group(1))


def test_recorded_flight_is_the_offline_flight_with_the_command(closed_loop):
    cmd = next(m for _, m in decoded(closed_loop["bag"], {"/fwuav/command"}))
    knots = np.asarray(cmd.delta).reshape(6, -1)
    doc = yaml.safe_load(resolve("paper_initial").read_text())
    doc["simulation"]["periods"] = 1
    doc["delta"] = {"n_s": knots.shape[1] - 1, "periods": [knots.tolist()]}
    path = closed_loop["tmp"] / "commanded.yaml"
    path.write_text(yaml.safe_dump(doc))
    out = closed_loop["tmp"] / "commanded.npz"
    assert simulate_to_files(str(path), str(out), None) == 0
    ref = np.load(out)
    x = np.array([[m.position.x, m.position.y, m.position.z] for _, m in decoded(closed_loop["bag"],
                                                                                 {"/fwuav/body_state"})])
    assert x.shape == (S + 1, 3)
    np.testing.assert_allclose(x, ref["x"], rtol=0, atol=1e-9)


def test_ahead_a_boundary_off_its_prediction_is_reported(tmp_path, ros_env):
    """One period ahead, the node predicts boundary 1 from boundary 0 and its command for period 0; a
    plant that did not fly that command (a late command, in a free-running loop) is named."""
    from pathlib import Path

    helpers = Path(__file__).resolve().parent / "helpers"
    mpc = Proc.node("mpc_ahead", "fwuav_mpc.ros.mpc_node", {"periods": 2, "ahead": True, "max_iterations": 2,
                                                        "max_jacobians": 1, "extra_starts": 0}, ros_env, tmp_path)
    plant = None
    try:
        mpc.wait_for("mpc ready", timeout=240)  # a safety net: a cold numba cache compiles first
        plant = Proc.helper("plant", helpers / "stand_in_plant.py", [], ros_env, tmp_path)
        plant.wait_for("boundary 1 sent", timeout=120)
        line = mpc.wait_for(r"mpc: boundary 1 is .*", timeout=300)
        assert plant.interrupt() == 0, plant.output()
    finally:
        for p in (plant, mpc):
            if p:
                p.interrupt()
    assert "period 0: J" in mpc.output() and "period 1: J" in mpc.output()
    gap = float(re.match(r"mpc: boundary 1 is (\S+) \(weighted\)", line).group(1))
    assert gap > 1e-3 and "period 0 was not flown with the command sent for it" in line, line
