"""Ctrl-C and SIGTERM in every long-running verb, as a user or a batch system sends them.

Each verb runs in its own process group (``os.killpg(pgid, SIGINT)`` is what a terminal's Ctrl-C
does); the test waits for an event that shows the verb at work, then a random extra moment (the
seed is in every failure message), and sends the signal. It must exit 130 (SIGINT) or 143
(SIGTERM) with one line saying so, print no traceback, and leave no process of its group behind.
SIGTERM goes to the verb's process only, as ``timeout`` or a batch system's kill sends it: the verb
itself must stop its child processes then.
"""
from __future__ import annotations

import os
import random
import re
import signal
import time
from pathlib import Path

import pytest
from processes import Proc, start_in_own_group, stop_group

ROOT = Path(__file__).resolve().parent.parent
FWUAV = str(ROOT / "fwuav")
SEED = int(os.environ.get("FWUAV_INTERRUPT_SEED", random.SystemRandom().randrange(1 << 30)))
RNG = random.Random(SEED)
#: Each verb is given far more work than the random moment before the signal (<= extra_s, a few seconds):
#: >= 100x, so that a verb never ends by itself before it is interrupted, however fast the machine.
#: The demo: 100 periods free-running at 0.01x real time, 850 s of flight.
DEMO_ARGS, DEMO_READY = ["--periods", "100", "--real-time-factor", "0.01"], r"the simulator runs free at 0.01x"
#: The bench's node section: 1000 runs of 30 periods of the simulator and the recorder, ~1,500 s.
BENCH_ARGS = ["--only", "node", "--node-periods", "30", "--node-repeats", "1000", "--memory-periods", "0"]


def group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
        return True
    except ProcessLookupError:
        return False


def interrupt(argv: list[str], ready: str, log: Path, sig: int = signal.SIGINT, whole_group: bool = True,
              extra_s: float = 1.5, env: dict | None = None, sigint_ignored: bool = False,
              target=None) -> tuple[int, str]:
    """Start ``./fwuav ARGV`` in its own group, wait for ``ready`` (regex) in its output, then up to
    ``extra_s`` more (random), send ``sig`` (to ``target(proc)``'s pid if given: one of its children);
    (exit status, output) once it and its group are gone."""
    proc = start_in_own_group([FWUAV, *argv], log, env, sigint_ignored)
    delay = RNG.uniform(0.0, extra_s)
    try:
        end = time.monotonic() + 300
        while time.monotonic() < end and proc.poll() is None and not re.search(ready, log.read_text()):
            time.sleep(0.05)
        assert proc.poll() is None, f"ended before {ready!r} (seed {SEED}):\n{log.read_text()}"
        time.sleep(delay)
        assert proc.poll() is None, f"ended by itself within the random {delay:.2f} s (seed {SEED})"
        if target is not None:
            os.kill(target(proc), sig)
        else:
            (os.killpg if whole_group else os.kill)(proc.pid, sig)
        rc = proc.wait(timeout=120)
        end = time.monotonic() + 60  # the group's other processes (nodes, workers) finish their exit
        while group_alive(proc.pid) and time.monotonic() < end:
            time.sleep(0.05)
        orphans = group_alive(proc.pid)
    finally:
        stop_group(proc)
        if group_alive(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
    text = log.read_text()
    where = f"(seed {SEED}, signal {delay:.2f} s after {ready!r}):\n{text}"
    assert not orphans, f"processes of the group outlived the verb {where}"
    assert "Traceback" not in text, where
    return rc, text + f"\n[{where.splitlines()[0]}]"


@pytest.fixture(scope="module")
def small_bag(tmp_path_factory, ros_env) -> Path:
    """A 3-period bag recorded from the simulator (for replay)."""
    tmp = tmp_path_factory.mktemp("bag")
    rec = Proc.node("rec", "fwuav_sim.ros.record_node", {"output": str(tmp / "bag")}, ros_env, tmp)
    rec.wait_for("recording to")
    sim = Proc.node("sim", "fwuav_sim.ros.sim_node", {"periods": 3, "wait_for_subscribers": 1}, ros_env, tmp)
    assert sim.wait() == 0, sim.output()
    assert rec.interrupt() == 0, rec.output()
    return tmp / "bag"


def test_demo_ctrl_c_keeps_a_readable_bag_and_marks_the_folder(tmp_path, ros_env):
    from mcap.reader import make_reader

    from fwuav_sim.bag import mcap_file

    out = tmp_path / "demo"
    rc, text = interrupt(["demo", *DEMO_ARGS, "-o", str(out)], DEMO_READY, tmp_path / "demo.log", extra_s=4.0,
                         env=ros_env)
    assert rc == 130, text
    assert re.search(r"fwuav demo: interrupted after \d+ of 100 periods answered; kept the bag", text), text
    with open(mcap_file(out / "bag"), "rb") as f:
        assert make_reader(f).get_summary() is not None  # the recorder closed it: readable
    again = start_in_own_group([FWUAV, "demo", "-o", str(out)], tmp_path / "again.log", ros_env)
    assert again.wait(timeout=120) == 2
    said = (tmp_path / "again.log").read_text()
    assert "exists and is not empty; give a new or empty folder, or --force to replace an interrupted demo it holds" \
        in said, said


def test_demo_started_in_the_background_by_a_script_stops_on_sigint(tmp_path, ros_env):
    """A script's ``./fwuav demo &`` has SIGINT ignored; the nodes stop on SIGINT regardless, so the demo
    must too: 130 and the interrupt line, not a flight reported as failed for want of its nodes."""
    rc, text = interrupt(["demo", *DEMO_ARGS, "-o", str(tmp_path / "demo")], DEMO_READY, tmp_path / "demo.log",
                         extra_s=4.0, env=ros_env, sigint_ignored=True)
    assert rc == 130, text
    assert "fwuav demo: interrupted after" in text and "NOT STABILISED" not in text, text


def _sim_node_of(proc) -> int:
    """The pid of the simulator node the demo ``proc`` started (a safety net of 120 s)."""
    import psutil

    end = time.monotonic() + 120
    while time.monotonic() < end:
        for child in psutil.Process(proc.pid).children(recursive=True):
            if "fwuav_sim.ros.sim_node" in " ".join(child.cmdline()):
                return child.pid
        time.sleep(0.05)
    raise AssertionError("the demo started no simulator node")


def test_demo_whose_simulator_is_interrupted_from_outside_says_so(tmp_path, ros_env):
    """SIGINT to the simulator node alone (not to the demo): the demo says the nodes were interrupted and
    ends as interrupted (130), instead of NOT STABILISED with a reason for every period left."""
    rc, text = interrupt(["demo", *DEMO_ARGS, "-o", str(tmp_path / "demo")], DEMO_READY, tmp_path / "demo.log",
                         extra_s=4.0, env=ros_env, target=_sim_node_of)
    assert rc == 130, text  # the signal may land while the node is still importing: the demo says the same
    assert "the nodes were interrupted from outside the demo (sim_node)" in text, text
    assert "NOT STABILISED" not in text and "no command" not in text, text
    assert '"interrupted_while": "the nodes were interrupted"' in (tmp_path / "demo" / "summary.json").read_text()


@pytest.mark.parametrize("where, said", [
    ("analyse", "interrupted after 2 of 2 periods answered (the flight was over; while analysing it: no figures)"),
    ("stop", "interrupted after 2 of 2 periods answered; kept the bag")])
def test_demo_ctrl_c_after_the_flight_is_not_lost(tmp_path, ros_env, where, said):
    """A Ctrl-C that lands while the nodes are being stopped (signals held, so that clean-up finishes) or
    during the analysis after the flight: recorded, acted on after, 130 (not a success without figures)."""
    import subprocess

    from mcap.reader import make_reader

    from fwuav_sim.bag import mcap_file

    out = tmp_path / "demo"
    helper = Path(__file__).resolve().parent / "helpers" / "demo_signal_at.py"
    run = subprocess.run([FWUAV, "exec", "--", "python", str(helper), where, "--periods", "2", "-o", str(out)],
                         capture_output=True, text=True, env=ros_env, timeout=600)
    assert run.returncode == 130, run.stdout + run.stderr
    assert f"fwuav demo: {said}" in run.stderr, run.stderr
    assert "Traceback" not in run.stderr and not (out / "fig4.png").exists()
    with open(mcap_file(out / "bag"), "rb") as f:
        assert make_reader(f).get_summary() is not None  # the recorder closed the bag
    assert '"outcome": "interrupted"' in (out / "summary.json").read_text()


def test_demo_sigterm_to_the_verb_alone_stops_its_nodes(tmp_path, ros_env):
    rc, text = interrupt(["demo", *DEMO_ARGS, "-o", str(tmp_path / "demo")], DEMO_READY, tmp_path / "demo.log",
                         sig=signal.SIGTERM, whole_group=False, extra_s=4.0, env=ros_env)
    assert rc == 143, text
    assert "fwuav demo: interrupted after" in text, text


@pytest.mark.parametrize("sig, whole_group, rc_expected", [(signal.SIGINT, True, 130), (signal.SIGTERM, False, 143)])
def test_record_ends_with_a_closed_bag(tmp_path, ros_env, sig, whole_group, rc_expected):
    from mcap.reader import make_reader

    from fwuav_sim.bag import mcap_file

    bag = tmp_path / "bag"
    rc, text = interrupt(["record", "-o", str(bag)], r"recording to", tmp_path / "rec.log", sig=sig,
                         whole_group=whole_group, env=ros_env)
    assert rc == rc_expected, text
    assert f"fwuav record: stopped by {signal.Signals(sig).name}; the bag {bag} is closed and readable" in text, text
    with open(mcap_file(bag), "rb") as f:
        assert make_reader(f).get_summary() is not None  # closed with its summary


def test_sim_ctrl_c_mid_flight(tmp_path, ros_env):
    # ready: the verb's Python has started (its only output comes at the end); the random moment (<= 6 s)
    # falls in start-up or in flight (1000 periods at 0.1x real time: 850 s)
    rc, text = interrupt(["sim", "--periods", "1000", "--free-running", "--rate", "0.1"], r"^", tmp_path / "sim.log",
                         extra_s=6.0, env=ros_env)
    assert rc == 130, text
    assert re.search(r"fwuav( sim)?: (stopped by SIGINT|interrupted)", text), text


def test_replay_ctrl_c(tmp_path, ros_env, small_bag):
    # the 3-period bag 1000 times at 0.05x: 5,100 s of replay beside the random moment (<= 5 s)
    rc, text = interrupt(["replay", str(small_bag), "--rate", "0.05", "--wait-for-subscribers", "0", "--ros-args",
                          "-p", "loop:=1000"], r"^", tmp_path / "replay.log", extra_s=5.0, env=ros_env)
    assert rc == 130, text
    assert re.search(r"fwuav( replay)?: (stopped by SIGINT|interrupted)", text), text


def test_bench_ctrl_c_while_its_nodes_run(tmp_path, ros_env):
    rc, text = interrupt(["bench", *BENCH_ARGS], r"sim_node \(lock-step", tmp_path / "bench.log", extra_s=3.0,
                         env=ros_env)
    assert rc == 130, text
    assert "fwuav bench: interrupted (SIGINT)" in text, text


def test_bench_sigterm_to_the_verb_alone_stops_its_nodes(tmp_path, ros_env):
    rc, text = interrupt(["bench", *BENCH_ARGS], r"sim_node \(lock-step", tmp_path / "bench.log",
                         sig=signal.SIGTERM, whole_group=False, extra_s=3.0, env=ros_env)
    assert rc == 143, text
    assert "fwuav bench: interrupted (SIGTERM)" in text, text


def test_hover_sigterm_to_the_verb_alone_stops_its_workers(tmp_path):
    orbit = tmp_path / "orbit.yaml"
    # 400 starts of tens of seconds each on 2 workers beside the random moment (<= 1.5 s)
    rc, text = interrupt(["hover", "--starts", "400", "--workers", "2", "--screen", "16", "-o", str(orbit)],
                         r"engine:", tmp_path / "hover.log", sig=signal.SIGTERM, whole_group=False)
    assert rc == 143, text
    assert "fwuav hover: interrupted after" in text and not orbit.exists(), text


def test_campaign_sigterm_to_the_verb_alone_keeps_the_finished_runs(tmp_path):
    out = tmp_path / "camp"
    # 100,000 open-loop runs of 5 periods (~10 ms each) on 2 workers: minutes, beside the random moment (<= 1.5 s)
    rc, text = interrupt(["campaign", "--controller", "open-loop", "--runs", "100000", "--periods", "5", "--workers",
                          "2", "-o", str(out)], r"fwuav campaign: 100000 runs", tmp_path / "camp.log",
                         sig=signal.SIGTERM, whole_group=False)
    assert rc == 143, text
    assert "interrupted" in text and "Resume with:" in text, text


@pytest.mark.parametrize("sig, whole_group, rc_expected", [(signal.SIGINT, True, 130), (signal.SIGTERM, False, 143)])
def test_mpc_waiting_for_the_simulator(tmp_path, ros_env, sig, whole_group, rc_expected):
    rc, text = interrupt(["mpc"], r"mpc ready", tmp_path / "mpc.log", sig=sig, whole_group=whole_group, env=ros_env)
    assert rc == rc_expected, text
    assert f"fwuav mpc: stopped by {signal.Signals(sig).name}" in text, text


@pytest.mark.parametrize("sig, whole_group, rc_expected", [(signal.SIGINT, True, 130), (signal.SIGTERM, False, 143)])
def test_train_keeps_the_finished_labels_and_says_how_to_resume(tmp_path, sig, whole_group, rc_expected):
    """Ctrl-C to the group or SIGTERM to the verb alone while flights are labelled (or the fit runs):
    one line, the resume command, no traceback, the labels written so far readable."""
    import numpy as np

    out = tmp_path / "policy"
    # 10,000 expert flights of 3 periods (~0.1 s each) on 2 workers: minutes, beside the random moment (<= 4 s)
    rc, text = interrupt(["train", "--runs-per-round", "10000", "--periods", "3", "--rounds", "2", "--hidden", "8",
                          "-o", str(out)], r"round 0: 10000 flights", tmp_path / "train.log", sig=sig,
                         whole_group=whole_group, extra_s=4.0)
    assert rc == rc_expected, text
    assert "fwuav train: interrupted" in text and "Resume with:" in text and "Traceback" not in text, text
    for path in (out / "labels").rglob("run-*.npz"):
        with np.load(path, allow_pickle=False) as z:
            assert z["dx"].shape[1] == 12


def test_a_node_killed_by_a_signal_before_it_could_say_so_counts_as_stopped_by_it(tmp_path):
    """A signal that lands while a node's Python is still importing kills it (exit status -2) before its
    handler can log "stopped by SIGINT": NodeProcess.stopped_by reads the exit status then, so the demo
    reports the nodes as interrupted from outside instead of a failed flight."""
    import os

    from fwuav_sim.ros.launch import NodeProcess

    (tmp_path / "slow_import.py").write_text("import time\ntime.sleep(600)\n")
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    node = NodeProcess("slow_import", {}, env, tmp_path / "slow.log")
    time.sleep(1.0)  # inside the 600 s import
    node.popen.send_signal(signal.SIGINT)
    assert node.popen.wait(timeout=120) == -signal.SIGINT
    assert node.stopped_by() == "SIGINT" and "stopped by" not in node.text()
