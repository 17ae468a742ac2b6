"""./fwuav campaign end to end, open loop and few periods (quick), one short MPC case.

The same campaign on the embedded cluster (1 or 2 workers), on a separately started Dask scheduler
with two workers, and killed with SIGKILL then resumed, gives the same table bit for bit (except
the wall-clock solve times); bad settings are refused before any work. All on 127.0.0.1.
"""
from __future__ import annotations

import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from processes import start_in_own_group, stop_group

ROOT = Path(__file__).resolve().parent.parent
FWUAV = str(ROOT / "fwuav")
#: Open loop, 12 runs over the default scales, 5 periods: some runs stay, some leave the envelope.
OPEN = ["--controller", "open-loop", "--runs", "12", "--periods", "5", "--seed", "7"]


def campaign(args: list[str], out: Path, timeout: float = 300, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([FWUAV, "campaign", *args, "-o", str(out)], capture_output=True, text=True,
                          timeout=timeout, **kw)


def comparable(path: Path) -> dict:
    """Every column but the wall-clock ones; floats as repr (exact: bit-for-bit, NaN equal to NaN)."""
    import pyarrow.parquet as pq

    from fwuav_mpc.studies.campaign import WALL_COLUMNS

    table = pq.read_table(path)
    out = {}
    for name in table.column_names:
        if name in WALL_COLUMNS:
            continue
        out[name] = [repr(v) if isinstance(v, float) else [repr(x) for x in v] if isinstance(v, list) else v
                     for v in table.column(name).to_pylist()]
    return out


def fly_run_here(campaign_json: Path, run_id: int) -> dict:
    """fly_run((config, run_id)) in this pytest process, after whatever the suite ran in it before:
    a row is a pure function of (config, run id), whichever process computes it."""
    from fwuav_mpc.studies.campaign import CampaignConfig, fly_run

    cfg = CampaignConfig.from_json(json.loads(campaign_json.read_text())["config"])
    return fly_run((cfg, run_id))


def read_rows(out: Path) -> list[dict]:
    import pyarrow.parquet as pq

    return pq.read_table(out / "runs.parquet").to_pylist()


def strict_load(path: Path):
    def refuse(token):
        raise AssertionError(f"{path}: non-standard JSON token {token}")
    return json.loads(path.read_text(), parse_constant=refuse)


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    """The uninterrupted open-loop campaign on the embedded cluster with 2 workers."""
    out = tmp_path_factory.mktemp("ref") / "camp"
    run = campaign([*OPEN, "--workers", "2"], out)
    assert run.returncode == 0, run.stdout + run.stderr
    return out


def test_embedded_campaign_writes_table_summary_and_figures(reference, tmp_path):
    import pyarrow.parquet as pq

    from fwuav_mpc.studies.campaign import PERTURBATION_COLUMNS

    table = pq.read_table(reference / "runs.parquet")
    rows = table.to_pylist()
    assert [r["run_id"] for r in rows] == list(range(12))
    assert [r["scale"] for r in rows] == [0.25, 0.5, 1.0] * 4  # the small preset, round-robin
    for r in rows:
        assert len(r["error"]) == 6 and r["error"][0] == r["initial_error"]
        assert r["outcome"] in ("stabilised", "not_stabilised", "left_envelope")
        assert (r["outcome"] == "left_envelope") == (r["status"] is not None) == math.isnan(r["final_error"])
        assert r["delta_min_rad"] == r["delta_max_rad"] == 0.0  # open loop: Delta = 0
        d = [r[c] for c in PERTURBATION_COLUMNS]
        for b, size in enumerate((0.025, 0.25, 0.1, 1.0)):  # each block within its size times the scale
            assert math.hypot(*d[3 * b: 3 * b + 3]) <= size * r["scale"]
    assert {r["outcome"] for r in rows} >= {"left_envelope"}
    assert not list((reference / "parts").glob("*.parquet"))  # consolidated
    summary = strict_load(reference / "summary.json")
    assert summary["runs"] == 12 and summary["periods"] == 5
    assert [s["scale"] for s in summary["per_scale"]] == [0.25, 0.5, 1.0]
    assert summary["ultimate_bound"]["value"] is None  # 5 periods < 10: said so, not invented
    for name in ("error_vs_period.png", "stabilised_vs_scale.png", "initial_vs_final.png", "timing.json"):
        assert (reference / name).stat().st_size > 0, name

    # campaign-plot on a copy of the table alone, elsewhere, gives the same summary
    copy = tmp_path / "elsewhere"
    copy.mkdir()
    shutil.copy(reference / "runs.parquet", copy / "runs.parquet")
    plot = subprocess.run([FWUAV, "campaign-plot", str(copy)], capture_output=True, text=True, timeout=300)
    assert plot.returncode == 0, plot.stdout + plot.stderr
    assert strict_load(copy / "summary.json") == summary
    assert "scale 0.25" in plot.stdout


def test_one_worker_and_in_process_give_the_same_rows(reference, tmp_path):
    from fwuav_mpc.studies.campaign import CampaignConfig, schema

    out = tmp_path / "one"
    run = campaign([*OPEN, "--workers", "1"], out)
    assert run.returncode == 0, run.stdout + run.stderr
    assert comparable(out / "runs.parquet") == comparable(reference / "runs.parquet")
    # the worker's row 5 is what this process computes for (config, 5), bit for bit
    import pyarrow as pa
    import pyarrow.parquet as pq

    cfg = CampaignConfig.from_json(json.loads((out / "campaign.json").read_text())["config"])
    here = tmp_path / "here.parquet"
    row = fly_run_here(out / "campaign.json", 5)
    pq.write_table(pa.Table.from_pylist([row], schema=schema(cfg)), here)
    got = comparable(here)
    want = {k: v[5:6] for k, v in comparable(reference / "runs.parquet").items()}
    assert got == want


def test_external_scheduler_and_two_workers_give_the_same_table(reference, tmp_path):
    scheduler, address = _scheduler(tmp_path)
    workers = None
    try:
        assert address.startswith("tcp://127.0.0.1:")
        workers = start_in_own_group([sys.executable, "-m", "distributed.cli.dask_worker", "--scheduler-file",
                                      str(tmp_path / "scheduler.json"), "--nworkers", "2", "--nthreads", "1",
                                      "--no-dashboard", "--host", "127.0.0.1"], tmp_path / "workers.log")
        _registered(tmp_path / "workers.log", 2)  # both workers before the campaign connects
        out = tmp_path / "sched"
        run = campaign([*OPEN, "--scheduler", address], out)
        assert run.returncode == 0, run.stdout + run.stderr + (tmp_path / "workers.log").read_text()
        assert f"Dask scheduler {address}" in run.stdout
        assert comparable(out / "runs.parquet") == comparable(reference / "runs.parquet")
    finally:
        if workers is not None:
            stop_group(workers)
        stop_group(scheduler)


@pytest.mark.parametrize("bare", ["worker", "scheduler"])
def test_a_scheduler_or_worker_without_the_project_is_refused_in_one_line_before_any_run(tmp_path, bare):
    """One of scheduler and worker started with ./fwuav exec (the project's environment), the other
    with the venv's dask but without it (it cannot import fwuav): the campaign names the one that
    cannot, and the fix, in one line, exits 2, and leaves no folder behind (without the check, such a
    scheduler fails every run with "Error during deserialization of the task graph", such a worker
    with a ModuleNotFoundError traceback)."""
    plain = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AMENT_PREFIX_PATH")}

    def start(role: str, args: list[str], log: Path) -> subprocess.Popen:
        if role == bare:
            argv, env = [sys.executable, "-m", f"distributed.cli.dask_{role}", *args], plain
        else:
            argv, env = [FWUAV, "exec", "--", "dask", role, *args], None
        return subprocess.Popen(argv, env=env, cwd=tmp_path, stdout=open(log, "w"), stderr=subprocess.STDOUT,
                                start_new_session=True)

    sched_file = tmp_path / "scheduler.json"
    scheduler = start("scheduler", ["--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file",
                                    str(sched_file)], tmp_path / "scheduler.log")
    workers = None
    try:
        address = _scheduler_address(sched_file, scheduler, tmp_path / "scheduler.log")
        workers = start("worker", [address, "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1"],
                        tmp_path / "worker.log")
        _registered(tmp_path / "worker.log")
        out = tmp_path / "refused"
        run = campaign([*OPEN, "--scheduler", address], out)
    finally:
        if workers is not None:
            stop_group(workers)
        stop_group(scheduler)
    assert run.returncode == 2, run.stdout + run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in run.stderr, run.stderr
    who = "worker tcp://127.0.0.1:" if bare == "worker" else "the scheduler"
    assert f"--scheduler {address}: {who}" in lines[0], lines[0]
    assert "cannot import the project (ModuleNotFoundError: No module named 'fwuav_sim')" in lines[0], lines[0]
    assert f"./fwuav exec -- dask {bare}" in lines[0], lines[0]
    assert not out.exists()


def test_a_worker_running_other_fwuav_code_is_refused(tmp_path):
    """A worker importing a copy of the packages with one line changed (another checkout, another
    commit) is refused, naming both code ids and where each came from."""
    copy = tmp_path / "other"
    for pkg in ("fwuav_sim", "fwuav_mpc"):
        shutil.copytree(ROOT / "fwuav_ws" / "src" / pkg / pkg, copy / pkg / pkg,
                        ignore=shutil.ignore_patterns("__pycache__"))
    with open(copy / "fwuav_sim" / "fwuav_sim" / "geometry.py", "a") as f:
        f.write("# a change on another checkout\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(copy / "fwuav_sim"), str(copy / "fwuav_mpc"),
                                                       os.environ.get("PYTHONPATH", "")]))
    scheduler, address = _scheduler(tmp_path)
    workers = None
    try:
        workers = start_in_own_group([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                                      "--no-dashboard", "--host", "127.0.0.1"], tmp_path / "worker.log", env)
        _registered(tmp_path / "worker.log")
        run = campaign([*OPEN, "--scheduler", address], tmp_path / "refused")
    finally:
        if workers is not None:
            stop_group(workers)
        stop_group(scheduler)
    assert run.returncode == 2, run.stdout + run.stderr
    assert re.search(rf"worker tcp://127\.0\.0\.1:\d+ runs other fwuav code \([0-9a-f]{{12}} at {re.escape(str(copy))}/"
                     r"fwuav_sim, this client [0-9a-f]{12} at ", run.stderr), run.stderr
    assert len(run.stderr.strip().splitlines()) == 1, run.stderr


class _FailingEngine:
    """An engine whose every run fails on the worker (as a worker without the project would)."""

    n_workers = 2

    def describe(self) -> str:
        return "a test engine"

    def worker_memory_mb(self) -> dict:
        return {}

    def map_unordered(self, fn, items, key_prefix=""):
        from fwuav_sim.engine import Done

        for i, item in enumerate(items):
            yield Done(i, item, None, f"RuntimeError: boom {i}\nsecond line")


def test_a_campaign_whose_runs_all_fail_says_why_in_one_line_and_blocks_nothing(tmp_path, capsys):
    from fwuav_mpc.studies.campaign import check_dir, make_config, prepare_dir, run_campaign

    cfg = make_config("small", None, 5, "open-loop", "paper", 0, 0.05, 40, "boundaries")
    out = tmp_path / "c"
    prepare_dir(out, cfg, 3)
    rc = run_campaign(cfg, 3, out, _FailingEngine(), "./fwuav campaign ...")
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.startswith("fwuav campaign:")]
    assert rc == 1
    assert err == ["fwuav campaign: all 3 runs failed, the table is empty; the first: run 0: RuntimeError: boom 0"]
    assert not (out / "runs.parquet").exists()
    check_dir(out, make_config("small", None, 7, "open-loop", "paper", 1, 0.05, 40, "boundaries"))  # not refused


def _scheduler(tmp_path: Path) -> tuple[subprocess.Popen, str]:
    """A Dask scheduler on 127.0.0.1 (a free port, tmp_path/scheduler.json) in its own group, and its address."""
    sched_file = tmp_path / "scheduler.json"
    scheduler = start_in_own_group([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                                    "--port", "0", "--no-dashboard", "--scheduler-file", str(sched_file)],
                                   tmp_path / "scheduler.log")
    try:
        return scheduler, _scheduler_address(sched_file, scheduler, tmp_path / "scheduler.log")
    except BaseException:
        stop_group(scheduler)
        raise


def _registered(log: Path, n: int = 1) -> None:
    """Until ``n`` workers logging to ``log`` registered with their scheduler (a safety net of 120 s)."""
    end = time.monotonic() + 120
    while log.read_text().count("Registered to") < n and time.monotonic() < end:
        time.sleep(0.1)


def _scheduler_address(sched_file: Path, scheduler, log: Path) -> str:
    """The address in Dask's scheduler file, once the file is there and whole (parses as JSON)."""
    end = time.monotonic() + 60
    while time.monotonic() < end and scheduler.poll() is None:
        try:
            return json.loads(sched_file.read_text())["address"]
        except (OSError, ValueError, KeyError):
            time.sleep(0.1)
    raise AssertionError(f"no scheduler file {sched_file}:\n{log.read_text()}")


def test_runs_whose_controller_raised_are_in_the_table_and_in_every_fraction(tmp_path):
    """A controller that raises on the far runs (tests/helpers/raising_controller.py) loses them: each is a
    row with outcome controller_error and the exception in its status, counted in every fraction (they
    sum to 1 over all runs) and in the summary, named once on stdout; the campaign itself succeeded."""
    raising = ROOT / "tests" / "helpers" / "raising_controller.py"
    out = tmp_path / "camp"
    run = campaign(["--controller", f"{raising}:RaisesWhenFar", "--runs", "12", "--periods", "4", "--scales", "0.25",
                    "2", "--workers", "1"], out)
    assert run.returncode == 0, run.stdout + run.stderr
    rows = read_rows(out)
    assert [r["run_id"] for r in rows] == list(range(12))
    lost = [r for r in rows if r["outcome"] == "controller_error"]
    assert 0 < len(lost) < 12, [r["outcome"] for r in rows]  # the premise: some runs lost, not all
    for r in lost:
        assert re.match(r"period [123]: the controller raised ValueError: too far to act: weighted error ", r["status"])
        assert r["periods_flown"] < 4 and math.isnan(r["final_error"]) and len(r["error"]) == 5
    summary = strict_load(out / "summary.json")
    assert summary["controller_errors"] == len(lost) and summary["fraction"]["controller_error"] == len(lost) / 12
    for s in summary["per_scale"]:
        here = [r for r in rows if r["scale"] == s["scale"]]
        assert s["runs"] == len(here) == 6
        assert s["fraction_controller_error"] == sum(r["outcome"] == "controller_error" for r in here) / 6
        assert sum(s[f"fraction_{o}"] for o in ("stabilised", "not_stabilised", "left_envelope",
                                                "controller_error")) == pytest.approx(1.0, abs=1e-12)
    assert f"fwuav campaign: {len(lost)} of the 12 runs were lost to the controller raising" in run.stdout
    assert "kept out of the table" not in run.stdout + run.stderr


def test_a_scheduler_without_workers_is_refused_with_the_command_that_starts_one(tmp_path):
    """The hint names the command a user of this project types: ./fwuav exec -- dask worker ADDRESS."""
    scheduler, address = _scheduler(tmp_path)
    try:
        run = campaign(["--controller", "open-loop", "--runs", "2", "--periods", "2", "--scheduler", address],
                       tmp_path / "camp")
    finally:
        stop_group(scheduler)
    assert run.returncode == 2, run.stdout + run.stderr
    assert f"no worker connected within 10 s (start some with `./fwuav exec -- dask worker {address}`)" in run.stderr


def test_sigkill_mid_way_then_resume_gives_the_same_table(reference, tmp_path):
    out = tmp_path / "killed"
    log = tmp_path / "killed.log"
    # one worker; the kill follows the second part's file within one 5 ms poll, while the 10 runs
    # left take ~2 s (AMD EPYC, 2 cores): mid-way unless a run takes under 0.5 ms
    proc = start_in_own_group([FWUAV, "campaign", *OPEN, "--workers", "1", "-o", str(out)], log)
    try:
        end = time.monotonic() + 240
        while time.monotonic() < end and proc.poll() is None and len(list((out / "parts").glob("run-*.parquet"))) < 2:
            time.sleep(0.005)
        os.killpg(proc.pid, signal.SIGKILL)  # the campaign and its local cluster, no clean-up
        proc.wait()
    finally:
        stop_group(proc)
    kept = len(list((out / "parts").glob("run-*.parquet")))
    assert 2 <= kept < 12, f"kill not mid-way ({kept} runs done):\n{log.read_text()}"
    assert not (out / "runs.parquet").exists()
    run = campaign([*OPEN, "--workers", "2"], out)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"({kept} already in" in run.stdout
    assert comparable(out / "runs.parquet") == comparable(reference / "runs.parquet")
    again = campaign([*OPEN, "--workers", "2"], out)  # complete: nothing left to fly
    assert again.returncode == 0 and "(12 already in" in again.stdout and "0 to fly" in again.stdout


def test_ctrl_c_stops_and_says_how_to_resume(tmp_path):
    out = tmp_path / "interrupted"
    log = tmp_path / "int.log"
    # 100,000 runs: far more than finish before the interrupt (open loop, ~1,500 runs/min on 2 workers: an hour)
    proc = start_in_own_group([FWUAV, "campaign", "--controller", "open-loop", "--runs", "100000", "--periods", "5",
                               "--workers", "2", "-o", str(out)], log)
    try:
        end = time.monotonic() + 240
        while time.monotonic() < end and proc.poll() is None and not list((out / "parts").glob("run-*.parquet")):
            time.sleep(0.02)
        listening = _listening(proc.pid)
        os.killpg(proc.pid, signal.SIGINT)  # the whole process group, as a terminal's Ctrl-C
        rc = proc.wait(timeout=60)
    finally:
        stop_group(proc)
    text = log.read_text()
    assert rc == 130, text
    assert "interrupted" in text and "Resume with:" in text and f"-o {out}" in text, text
    assert "Traceback" not in text, text
    assert (out / "runs.parquet").exists()
    assert listening and all(ip == "127.0.0.1" for ip, _ in listening), listening  # scheduler, workers: loopback


def _listening(pid: int) -> list[tuple[str, int]]:
    """Listening sockets of a process and its descendants (the embedded scheduler and workers)."""
    import psutil

    root = psutil.Process(pid)
    out = []
    for p in [root, *root.children(recursive=True)]:
        try:
            out += [(c.laddr.ip, c.laddr.port) for c in p.net_connections(kind="inet") if c.status == psutil.CONN_LISTEN]
        except psutil.Error:
            pass
    return out


@pytest.mark.parametrize("args, names", [
    (["--preset", "nosuch"], "--preset 'nosuch'"),
    (["--scales", "0.5", "0"], "--scales 0.0"),
    (["--scales", "nan"], "--scales nan"),
    (["--scheduler", "localhost:8786"], "--scheduler 'localhost:8786'"),
    (["--scheduler", "tcp://127.0.0.1:9"], "--scheduler tcp://127.0.0.1:9"),  # nothing listens on port 9
    (["--controller", "pid"], "--controller 'pid'"),
])
def test_bad_setting_is_refused_before_any_work(tmp_path, args, names):
    out = tmp_path / "bad"
    run = campaign(["--controller", "open-loop", *args], out, timeout=120)
    assert run.returncode == 2, run.stdout + run.stderr
    assert names in run.stderr
    assert "Traceback" not in run.stderr
    assert not out.exists()  # nothing written, nothing flown


def test_a_directory_of_another_campaign_is_refused(reference):
    run = campaign(["--controller", "open-loop", "--runs", "12", "--periods", "6", "--seed", "7"], reference)
    assert run.returncode == 2
    assert "periods = 5" in run.stderr and "Traceback" not in run.stderr


def test_short_mpc_campaign(tmp_path):
    """Two runs, one period, one Gauss-Newton iteration per descent (the solve's 1 + 2 extra starts, less
    any start already descended from): the iteration limit binds (not the wall clock), Delta stays in
    the box, and the worker's row is what this process computes, bit for bit."""
    import pyarrow.parquet as pq

    out = tmp_path / "mpc"
    run = campaign(["--controller", "mpc", "--runs", "2", "--periods", "1", "--mpc-iterations", "1",
                    "--scales", "0.5", "--workers", "2"], out)
    assert run.returncode == 0, run.stdout + run.stderr
    rows = pq.read_table(out / "runs.parquet").to_pylist()
    for r in rows:
        assert 1 <= r["solver_iterations"] <= 3 and r["solver_unsuccessful"] == 0
        assert math.isfinite(r["solve_time_median_s"]) and r["solve_time_max_s"] >= r["solve_time_median_s"]
        assert -0.2 <= r["delta_min_rad"] < 0 < r["delta_max_rad"] <= 0.2
        here = fly_run_here(out / "campaign.json", r["run_id"])
        assert exact(here) == exact(r)


def exact(row: dict) -> dict:
    """A row without its wall-clock columns, floats as repr (bit-for-bit, NaN equal to NaN)."""
    from fwuav_mpc.studies.campaign import WALL_COLUMNS

    return {k: repr(v) for k, v in row.items() if k not in WALL_COLUMNS}


def test_a_campaign_written_before_the_controller_was_recorded_is_not_resumed(tmp_path):
    """campaign.json without 'weighting' and 'mpc_solver' was flown with the paper's knot weights and
    an older solver: it reads as such, and resuming it is refused, naming the setting, whatever
    --weighting says (a table must not mix two controllers). The recorded solver is what is flown."""
    import dataclasses

    from fwuav_mpc.studies.campaign import CONFIG, NOT_RECORDED, CampaignConfig, CampaignError, _controller, check_dir, make_config
    from fwuav_mpc.control.solver import SolverOptions

    cfg = make_config("small", periods=3, controller="mpc")
    assert cfg.weighting == "boundaries"
    recorded = json.loads(cfg.mpc_solver)
    assert recorded["max_iterations"] == cfg.mpc_iterations and recorded["time_budget_s"] >= 1e9
    assert dataclasses.asdict(_controller(cfg)[1].solver.options) == recorded
    assert SolverOptions(**recorded) == dataclasses.replace(SolverOptions(), time_budget_s=recorded["time_budget_s"])
    old = cfg.to_json()
    del old["weighting"], old["mpc_solver"]
    back = CampaignConfig.from_json(old)
    assert (back.weighting, back.mpc_solver) == ("paper", NOT_RECORDED)
    (tmp_path / CONFIG).write_text(json.dumps({"config": old}))
    (tmp_path / "parts").mkdir()  # one finished run: the folder holds a run to keep (an empty one may be taken over)
    (tmp_path / "parts" / "run-0.parquet").write_bytes(b"")
    for weighting in ("boundaries", "paper"):
        with pytest.raises(CampaignError, match="weighting = 'paper'" if weighting == "boundaries" else "mpc_solver"):
            check_dir(tmp_path, make_config("small", periods=3, controller="mpc", weighting=weighting))
    open_loop = make_config("small", periods=3, controller="open-loop").to_json()
    del open_loop["weighting"], open_loop["mpc_solver"]
    assert CampaignConfig.from_json(open_loop).mpc_solver == ""  # an open-loop campaign has no solver
    with pytest.raises(CampaignError, match="--weighting 'uniform'"):
        make_config("small", weighting="uniform")


def test_the_default_controller_is_the_real_time_mpc_with_its_settings_recorded(tmp_path):
    """A campaign without --controller flies rt-mpc; its RealTimeOptions are part of campaign.json (so
    a resumed campaign cannot mix two settings) and what the workers build."""
    import dataclasses

    from fwuav_mpc.control.realtime import RealTimeOptions
    from fwuav_mpc.studies.campaign import _controller, make_config

    cfg = make_config("small", periods=3)
    assert cfg.controller == "rt-mpc"
    recorded = json.loads(cfg.mpc_solver)
    assert recorded == dataclasses.asdict(RealTimeOptions())
    assert _controller(cfg)[1].options == RealTimeOptions(**recorded)
