"""./fwuav train end to end on the embedded Dask cluster: a tiny DAgger (2 rounds of 3 flights of 3
periods), killed and resumed, continued to a third round, and compared bit for bit with the same
training in one go; bad settings refused before any work; the policy used by the campaign and the demo.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from processes import start_in_own_group, stop_group

ROOT = Path(__file__).resolve().parent.parent
FWUAV = str(ROOT / "fwuav")
TINY = ["--runs-per-round", "3", "--periods", "3", "--hidden", "8", "--fit-iterations", "40", "--seed", "5"]


def train(out: Path, *args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    return subprocess.run([FWUAV, "train", "-o", str(out), *TINY, *args], capture_output=True, text=True,
                          timeout=timeout)


def weights(path: Path) -> dict:
    with np.load(path, allow_pickle=False) as z:
        return {k: z[k] for k in z.files if k != "meta"}


def same_bits(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


@pytest.fixture(scope="module")
def one_go(tmp_path_factory):
    """Three rounds in one command."""
    out = tmp_path_factory.mktemp("train") / "one_go"
    r = train(out, "--rounds", "3")
    assert r.returncode == 0, r.stdout + r.stderr
    return out, r


def test_a_training_writes_the_policy_and_its_report(one_go):
    out, r = one_go
    report = json.loads((out / "training.json").read_text())
    assert [row["round"] for row in report["rounds"]] == [0, 1, 2]
    assert report["rounds"][0]["pilot_vs_expert_rms_rad"] == 0.0  # round 0: the expert flies
    sizes = [row["aggregate_labels"] for row in report["rounds"]]
    assert sizes == sorted(sizes) and sizes[0] < sizes[-1]  # DAgger aggregates
    for k in range(3):
        assert len(list((out / "labels" / f"round-{k:02d}").glob("run-*.npz"))) == 3
    meta = json.loads(str(np.load(out / "policy.npz")["meta"]))
    assert meta["samples"] == sizes[-1] and meta["seed"] == 5 and meta["flights"] == 9
    assert meta["command"].startswith("./fwuav train -o ") and "--rounds 3" in meta["command"]
    assert "policy.npz" in r.stdout and "0T..6T" in r.stdout


def test_killed_resumed_and_continued_gives_the_same_policy_bit_for_bit(one_go, tmp_path):
    out_one, _ = one_go
    out = tmp_path / "resumed"
    r = train(out, "--rounds", "1")
    assert r.returncode == 0, r.stdout + r.stderr
    first = {p: p.stat().st_mtime_ns for p in (out / "labels" / "round-00").glob("*.npz")}
    proc = start_in_own_group([FWUAV, "train", "-o", str(out), *TINY, "--rounds", "3"], tmp_path / "killed.log")
    deadline = time.monotonic() + 240
    round1 = out / "labels" / "round-01"
    while time.monotonic() < deadline and not (round1.is_dir() and any(round1.glob("run-*.npz"))):
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)  # a kill in round 1: no handler runs
    proc.wait(timeout=30)
    stop_group(proc)
    r = train(out, "--rounds", "3")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "(3 already in" in r.stdout  # round 0 was not flown again
    assert {p: p.stat().st_mtime_ns for p in (out / "labels" / "round-00").glob("*.npz")} == first
    assert same_bits(weights(out / "policy.npz"), weights(out_one / "policy.npz"))


def test_other_settings_in_the_same_folder_are_refused(one_go):
    out, _ = one_go
    r = subprocess.run([FWUAV, "train", "-o", str(out), *TINY[:-2], "--seed", "6"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 2 and "seed = 5, not 6" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("args, message", [
    (["--expert", "open-loop"], "--expert 'open-loop': expected one of rt-mpc, mpc"),
    (["--rounds", "0"], "argument --rounds: must be in [1, 100]"),
    (["--scheduler", "nowhere"], "--scheduler 'nowhere': expected a Dask scheduler address"),
])
def test_bad_settings_are_refused_before_any_work(tmp_path, args, message):
    out = tmp_path / "never"
    r = subprocess.run([FWUAV, "train", "-o", str(out), *args], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and message in r.stderr, r.stderr
    assert not out.exists() and "Traceback" not in r.stderr


def test_a_campaign_flies_a_trained_policy_and_records_its_hash(one_go, tmp_path):
    import hashlib

    out, _ = one_go
    policy = out / "policy.npz"
    r = subprocess.run([FWUAV, "campaign", "--controller", "learned", "--policy", str(policy), "--runs", "3",
                        "--periods", "2", "--workers", "1", "-o", str(tmp_path / "c")], capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    cfg = json.loads((tmp_path / "c" / "campaign.json").read_text())["config"]
    assert cfg["policy"] == str(policy) and cfg["controller_source"] == hashlib.sha256(policy.read_bytes()).hexdigest()
    r = subprocess.run([FWUAV, "campaign", "--policy", str(policy), "--runs", "1", "-o", str(tmp_path / "d")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "--policy: the learned controller's policy, for --controller learned only" in r.stderr


def test_a_policy_for_another_variant_is_refused_by_the_demo(one_go, tmp_path):
    out, _ = one_go
    r = subprocess.run([FWUAV, "demo", "--controller", "learned", "--policy", str(out / "policy.npz"), "--variant",
                        "consistent", "-o", str(tmp_path / "demo")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "trained for variant 'paper'; the plant has 'consistent'" in r.stderr and "Traceback" not in r.stderr
    r = subprocess.run([FWUAV, "demo", "--policy", str(out / "policy.npz"), "-o", str(tmp_path / "demo2")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "for --controller learned only" in r.stderr
