"""The campaign's figures pinned against independent computations and recorded values (issue #31).

tests/test_campaign.py runs ./fwuav campaign end to end and compares a worker's row with the same
row computed in the test process: code against itself. Here, in process and without Dask, each
number a campaign writes (a row of runs.parquet, summary.json, the settings it records and the
settings it refuses) is checked against something else: a flight integrated here from the documented
recipe (numpy SeedSequence, scipy's rotation exponential, the published weights W_x), a summary
worked out by hand, or a value recorded from this code at commit 1235c88 (tolerance stated).
"""
from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario

from fwuav_mpc.studies import campaign as C
from fwuav_mpc.studies.campaign_summary import strict_json, summarize

#: docs/model.md §8: 15 on x, 1.5 on the nine entries of R, 5 on x_dot, 1 on Omega.
W_X = np.r_[[15.0] * 3, [1.5] * 9, [5.0] * 3, [1.0] * 3]
#: docs/campaigns.md: the MPC study's block sizes (x, theta, x_dot, Omega).
BLOCKS = (0.025, 0.25, 0.1, 1.0)
PKG = Path(__file__).resolve().parents[1] / "fwuav_mpc"


def documented_draw(seed: int, run_id: int, blocks, scale: float) -> np.ndarray:
    """docs/campaigns.md: per block a direction uniform in [-1, 1]^3, normalised, times a magnitude
    uniform in [0, 1], times block size and scale; the stream SeedSequence([seed, run id])."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, run_id]))
    out = []
    for size in blocks:
        u = rng.uniform(-1.0, 1.0, 3)
        out += list(u / math.sqrt(float(u @ u)) * rng.uniform(0.0, 1.0) * size * scale)
    return np.array(out)


def independent_errors(d: np.ndarray, periods: int) -> tuple[list[float], str | None]:
    """The weighted error at the boundaries 0..periods of an open-loop flight from the reference
    perturbed by d, integrated here in one call (not period by period) with scipy's exp map."""
    orbit = load_scenario("hover_abdomen")
    s0 = orbit.state0
    R = s0.R[0] @ Rotation.from_rotvec(d[3:6]).as_matrix()
    state = type(s0)(s0.x + d[0:3], R[None], s0.x_dot + d[6:9], s0.Omega + d[9:12])
    S = orbit.substeps_per_period
    tr = simulate(orbit.model, orbit.kinematics, state, periods, S, envelope=orbit.envelope)
    X = tr.states_at(np.arange(periods + 1) * S).to_vector().reshape(periods + 1, 18)
    Xd = s0.to_vector().reshape(18)
    return [float(np.linalg.norm(W_X * (x - Xd))) for x in X], tr.status[0]


# -- one run -------------------------------------------------------------------------------------------

def test_a_run_perturbation_is_the_documented_draw_and_a_recorded_one():
    for seed, run_id, scale in ((0, 0, 1.0), (7, 3, 0.5), (11, 12, 0.25)):
        d = C.perturbation(seed, run_id, BLOCKS, scale)
        assert np.allclose(d, documented_draw(seed, run_id, BLOCKS, scale), rtol=0, atol=1e-15)
        for b, size in enumerate(BLOCKS):
            assert np.linalg.norm(d[3 * b:3 * b + 3]) <= size * scale + 1e-15
    recorded = [0.00650635819456904, 0.0052672746482829574, -0.0036711014506414365, -0.008705828435885864,
                0.028003471016881203, 0.044436232863553735, 0.006415665597389844, 0.007078458003076863,
                -0.0026465807528751038, -0.14493733357525157, -0.2731121075819076, 0.3246613059553001]
    assert np.allclose(C.perturbation(7, 3, BLOCKS, 0.5), recorded, rtol=1e-12, atol=0)


def test_open_loop_rows_are_an_independent_flight_with_the_documented_outcomes():
    """Six open-loop runs of 2 periods, tolerance 10: runs 0 and 4 end below it (stabilised), 1, 2 and 3
    above (not_stabilised), run 5 leaves the envelope in period 1 (recorded at 1235c88)."""
    cfg = C.make_config("small", periods=2, controller="open-loop", seed=7, tolerance=10.0)
    want = ["stabilised", "not_stabilised", "not_stabilised", "not_stabilised", "stabilised", "left_envelope"]
    for run_id in range(6):
        row = C.fly_run((cfg, run_id))
        k = run_id % 3
        assert (row["run_id"], row["seed"], row["scale_index"], row["scale"]) == (run_id, 7, k, (0.25, 0.5, 1.0)[k])
        d = documented_draw(7, run_id, BLOCKS, row["scale"])
        assert np.allclose([row[c] for c in C.PERTURBATION_COLUMNS], d, rtol=0, atol=1e-15)
        assert C.PERTURBATION_COLUMNS[:4] == ["dx_0", "dx_1", "dx_2", "dtheta_0"]
        assert C.PERTURBATION_COLUMNS[-1] == "dOmega_2"
        errors, status = independent_errors(d, 2)
        assert len(row["error"]) == 3
        for mine, theirs in zip(row["error"], errors):
            assert (math.isnan(mine) and math.isnan(theirs)) or abs(mine - theirs) <= 1e-9 * theirs
        assert row["initial_error"] == row["error"][0]
        assert row["final_error"] == row["error"][-1] or math.isnan(row["final_error"]) == math.isnan(row["error"][-1])
        assert row["outcome"] == want[run_id]
        if want[run_id] == "left_envelope":
            assert status is not None and row["status"].startswith("period 1: diverged")
            assert row["periods_flown"] == 1 and math.isnan(row["final_error"])
        else:
            assert status is None and row["status"] is None and row["periods_flown"] == 2
            assert (row["final_error"] <= 10.0) == (want[run_id] == "stabilised")
        assert (row["solver_iterations"], row["solver_unsuccessful"]) == (0, 0)
        assert (row["delta_min_rad"], row["delta_max_rad"]) == (0.0, 0.0)
        assert row["solve_time_max_s"] >= row["solve_time_median_s"] >= 0.0


def test_a_real_time_mpc_row_is_its_flight_and_the_recorded_figures():
    """rt-mpc, 2 periods from seed 3 run 0 at scale 0.25: the row's error is the weighted error of the
    boundaries the controller flew (measured here from the commands, flown again in one open call
    per period), its Delta extremes those of the commands; figures recorded at 1235c88, rel 1e-6."""
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.realtime import RealTimeMpc

    cfg = C.make_config("small", periods=2, seed=3, scales=[0.25])
    row = C.fly_run((cfg, 0))
    recorded = [0.2544649064834287, 0.05261000472397363, 0.034424120618413205]
    assert np.allclose(row["error"], recorded, rtol=1e-6, atol=0)
    assert row["outcome"] == "stabilised" and row["periods_flown"] == 2 and row["status"] is None
    assert row["solver_iterations"] == 6 and row["solver_unsuccessful"] == 0
    assert row["delta_min_rad"] == pytest.approx(-0.050432740261875615, rel=1e-6)
    assert row["delta_max_rad"] == pytest.approx(0.039755030607384334, rel=1e-6)
    # the same flight, the commands flown here by the setup's own prediction
    setup = ControlSetup(reference="hover_abdomen", variant="paper", substeps_per_period=100)
    ctrl = RealTimeMpc(setup)
    orbit = load_scenario("hover_abdomen")
    d = documented_draw(3, 0, BLOCKS, 0.25)
    s0 = orbit.state0
    state = type(s0)(s0.x + d[0:3], (s0.R[0] @ Rotation.from_rotvec(d[3:6]).as_matrix())[None],
                     s0.x_dot + d[6:9], s0.Omega + d[9:12])
    lo = hi = 0.0
    iterations = 0
    for p in range(2):
        cmd = ctrl.compute(setup.boundary(p, p * setup.T_s, state))
        lo, hi, iterations = min(lo, cmd.delta.min()), max(hi, cmd.delta.max()), iterations + cmd.iterations
        state = setup.predict_boundary(state, p * setup.T_s, cmd.delta)
        e = float(np.linalg.norm(W_X * (state.to_vector()[0] - s0.to_vector()[0])))
        assert e == pytest.approx(row["error"][p + 1], rel=1e-9)
    assert iterations == row["solver_iterations"]  # the same flight to round-off (scipy's exp map here):
    assert (lo, hi) == (pytest.approx(row["delta_min_rad"], rel=1e-9), pytest.approx(row["delta_max_rad"], rel=1e-9))


# -- the settings ----------------------------------------------------------------------------------------

def test_the_defaults_and_presets_are_the_documented_ones():
    cfg = C.make_config("small")
    assert (cfg.preset, cfg.block_sizes, cfg.scales, cfg.periods, cfg.controller, cfg.variant, cfg.seed,
            cfg.tolerance, cfg.mpc_iterations, cfg.weighting, cfg.controller_source, cfg.policy) == \
        ("small", BLOCKS, (0.25, 0.5, 1.0), 12, "rt-mpc", "paper", 0, 0.05, 40, "boundaries", "", "")
    assert json.loads(cfg.mpc_solver) == {"bound_rad": 0.2, "directions": 12, "fd_step_rad": 0.001, "iterations": 3,
                                          "jacobian": "orbit", "lam": 0.03, "rtol": 0.01}
    assert C.make_config("mpc-study", controller="open-loop").scales == (1.0,)
    assert C.make_config("mpc-study", controller="open-loop").block_sizes == BLOCKS
    learned = C.make_config("learned-study", controller="open-loop")
    assert np.allclose(learned.scales, 10.0 ** np.linspace(1, -2, 13), rtol=1e-15)
    # 0.2 max|x_d|, 2.86 deg, 0.05 max|x_dot_d|, 0.05 max|Omega_d| over the orbit (recorded, rel 1e-9)
    assert np.allclose(learned.block_sizes, (0.0011096938881576754, 0.04991641660703782, 0.0163721123057856,
                                             0.5364247216771385), rtol=1e-9, atol=0)
    assert learned.block_sizes[1] == pytest.approx(2.86 * math.pi / 180, rel=1e-15)
    consistent = C.make_config("learned-study", controller="open-loop", variant="consistent")
    assert np.allclose(consistent.block_sizes, (0.0007864592687212406, 0.04991641660703782, 0.013255710601725167,
                                                1.1965967167142795), rtol=1e-9, atol=0)
    mpc = json.loads(C.make_config("small", controller="mpc", mpc_iterations=7).mpc_solver)
    assert mpc["max_iterations"] == 7 and mpc["time_budget_s"] == 1e9
    assert C.make_config("small", controller="open-loop").mpc_solver == ""
    assert C.solver_settings("open-loop", 40) == "" and C.solver_settings("learned", 40) == ""


@pytest.mark.parametrize("kw, message", [
    ({"preset": "nosuch"}, "--preset 'nosuch': unknown (known: small, mpc-study, learned-study)"),
    ({"variant": "other"}, "--variant 'other': expected one of paper, consistent"),
    ({"scales": [0.5, 0.0]}, "--scales 0.0: every scale must be a finite number > 0"),
    ({"scales": [-1.0]}, "--scales -1.0: every scale must be a finite number > 0"),
    ({"scales": [float("inf")]}, "--scales inf: every scale must be a finite number > 0"),
    ({"scales": [0.5, 1, 0.5]}, "--scales 0.5 1 0.5: repeated scale"),
    ({"periods": 0}, "--periods 0: expected an integer >= 1"),
    ({"periods": 1.5}, "--periods 1.5: expected an integer >= 1"),
    ({"seed": -1}, "--seed -1: expected an integer >= 0"),
    ({"seed": 0.5}, "--seed 0.5: expected an integer >= 0"),
    ({"tolerance": 0.0}, "--tolerance 0.0: expected a finite number > 0"),
    ({"tolerance": float("nan")}, "--tolerance nan: expected a finite number > 0"),
    ({"mpc_iterations": 0}, "--mpc-iterations 0: expected an integer >= 1"),
    ({"mpc_iterations": 2.0}, "--mpc-iterations 2.0: expected an integer >= 1"),
    ({"weighting": "uniform"}, "--weighting 'uniform': expected one of boundaries, paper"),
    ({"policy": "x.npz"}, "--policy: the learned controller's policy, for --controller learned only "
                          "(the controller is open-loop)"),
    ({"controller": "pid"}, "--controller 'pid': expected one of"),
])
def test_each_bad_setting_is_refused_with_its_message(kw, message):
    kw = {"preset": "small", "controller": "open-loop", **kw}
    with pytest.raises(C.CampaignError) as err:
        C.make_config(kw.pop("preset"), **kw)
    assert str(err.value).startswith(message)


def test_the_smallest_good_settings_are_taken():
    cfg = C.make_config("small", controller="open-loop", periods=1, seed=0, tolerance=1e-300, mpc_iterations=1,
                        scales=[1e-9])
    assert (cfg.periods, cfg.seed, cfg.tolerance, cfg.mpc_iterations, cfg.scales) == (1, 0, 1e-300, 1, (1e-9,))


def test_the_controller_and_policy_sources_are_the_files_sha256(tmp_path):
    shipped = PKG / "policies" / "paper.npz"
    cfg = C.make_config("small", controller="learned")
    assert cfg.controller_source == hashlib.sha256(shipped.read_bytes()).hexdigest() and cfg.policy == ""
    copy = tmp_path / "p.npz"
    copy.write_bytes(shipped.read_bytes())
    cfg = C.make_config("small", controller="learned", policy=str(copy))
    assert cfg.policy == str(copy.resolve()) and cfg.controller_source == hashlib.sha256(copy.read_bytes()).hexdigest()
    with pytest.raises(C.CampaignError, match=r"^--policy .*missing\.npz: no such file$"):
        C.make_config("small", controller="learned", policy=str(tmp_path / "missing.npz"))
    example = Path(__file__).resolve().parents[4] / "examples" / "poincare_feedback.py"
    spec, sha = C.controller_spec(f"{example}:PoincareFeedback")
    assert spec == f"{example.resolve()}:PoincareFeedback"
    assert sha == hashlib.sha256(example.read_bytes()).hexdigest()
    assert C.controller_spec("rt-mpc") == ("rt-mpc", "")
    with pytest.raises(C.CampaignError, match=r"^--controller .*nosuch\.py:C: no such file"):
        C.controller_spec(str(tmp_path / "nosuch.py") + ":C")


def test_the_config_round_trips_through_json_and_old_files_read_as_documented():
    cfg = C.make_config("small", controller="mpc", periods=3, scales=[0.5, 1.0])
    d = json.loads(json.dumps(cfg.to_json()))
    assert d["block_sizes"] == list(BLOCKS) and d["scales"] == [0.5, 1.0]
    assert C.CampaignConfig.from_json(d) == cfg
    del d["weighting"], d["mpc_solver"]
    old = C.CampaignConfig.from_json(d)
    assert (old.weighting, old.mpc_solver) == ("paper", C.NOT_RECORDED)


# -- the table and its folder ------------------------------------------------------------------------------

def _row(run_id: int, errors, outcome: str, scale: float = 0.5) -> dict:
    row = {"run_id": run_id, "seed": 0, "scale_index": 0, "scale": scale}
    row.update({c: 0.0 for c in C.PERTURBATION_COLUMNS})
    row.update({"error": list(errors), "initial_error": errors[0], "final_error": errors[-1], "outcome": outcome,
                "periods_flown": len(errors) - 1, "status": None, "solve_time_median_s": 0.0,
                "solve_time_max_s": 0.0, "solver_iterations": 0, "solver_unsuccessful": 0,
                "delta_min_rad": 0.0, "delta_max_rad": 0.0})
    return row


def test_parts_merge_into_one_sorted_table_and_the_folder_is_checked(tmp_path):
    cfg = C.make_config("small", controller="open-loop", periods=1)
    out = tmp_path / "camp"
    assert C.prepare_dir(out, cfg, 4) == set()
    written = json.loads((out / C.CONFIG).read_text())
    assert written == {"config": cfg.to_json(), "runs": 4}
    assert C.consolidate(out, cfg) == 0  # nothing yet
    for run_id in (2, 0):
        C.write_part(out, cfg, _row(run_id, [0.1 * (run_id + 1), 0.01], "stabilised"))
    assert sorted(p.name for p in (out / C.PARTS).iterdir()) == ["run-0000000.parquet", "run-0000002.parquet"]
    assert C.done_ids(out) == {0, 2}
    assert C.consolidate(out, cfg) == 2
    assert list((out / C.PARTS).iterdir()) == []
    C.write_part(out, cfg, _row(1, [0.2, 0.3], "not_stabilised"))
    C.write_part(out, cfg, _row(0, [9.0, 9.0], "not_stabilised"))  # a run already merged: the first one is kept
    assert C.done_ids(out) == {0, 1, 2}
    assert C.consolidate(out, cfg) == 3
    table = C.read_table(out)
    assert table.column("run_id").to_pylist() == [0, 1, 2]
    assert table.column("error").to_pylist() == [[0.1, 0.01], [0.2, 0.3], [0.30000000000000004, 0.01]]
    assert json.loads(table.schema.metadata[b"fwuav.campaign"]) == cfg.to_json()
    assert C.read_table(out / C.TABLE).num_rows == 3
    assert C.prepare_dir(out, cfg, 5) == {0, 1, 2}  # the same settings: reopened
    other = C.make_config("small", controller="open-loop", periods=2)
    with pytest.raises(C.CampaignError, match=r"holds a campaign with periods = 1, not 2; use another -o DIR"):
        C.check_dir(out, other)
    stranger = tmp_path / "other"
    stranger.mkdir()
    (stranger / "x.txt").write_text("x")
    with pytest.raises(C.CampaignError, match=r"^-o .*other: exists and is not a campaign directory \(no campaign\.json\)$"):
        C.check_dir(stranger, cfg)
    empty = tmp_path / "empty"
    C.prepare_dir(empty, other, 1)
    C.check_dir(empty, cfg)  # a campaign folder with no finished run may be taken over


class _Engine:
    """The engine's interface as run_campaign uses it, flying each item here (no Dask)."""

    n_workers = 1

    def describe(self) -> str:
        return "in this process"

    def worker_memory_mb(self) -> dict:
        return {"w": 1.0}

    def map_unordered(self, fn, items, key_prefix="item"):
        from fwuav_sim.engine import Done

        for i, item in enumerate(items):
            try:
                yield Done(i, item, fn(item), None)
            except Exception as exc:  # noqa: BLE001
                yield Done(i, item, None, f"{type(exc).__name__}: {exc}")


def test_run_campaign_flies_the_missing_runs_and_writes_what_it_says(tmp_path, capsys):
    cfg = C.make_config("small", controller="open-loop", periods=1, seed=7, tolerance=1.0)
    out = tmp_path / "camp"
    C.prepare_dir(out, cfg, 3)
    assert C.run_campaign(cfg, 3, out, _Engine(), "RESUME") == 0
    text = capsys.readouterr().out
    assert text.startswith("fwuav campaign: 3 runs (0 already in %s, 3 to fly), controller open-loop, 1 periods, "
                           "preset small, scales 0.25 0.5 1; in this process" % out)
    assert f"fwuav campaign: 3 runs in {out / C.TABLE}; this session 3 in " in text
    table = C.read_table(out)
    assert table.column("run_id").to_pylist() == [0, 1, 2]
    # run 0 ends at 0.590751 <= 1 (stabilised); runs 1 and 2 above (recorded at 1235c88, tests above)
    assert table.column("outcome").to_pylist() == ["stabilised", "not_stabilised", "not_stabilised"]
    summary = json.loads((out / "summary.json").read_text())
    assert summary == json.loads(strict_json(summarize(table)))
    assert summary["fraction"]["stabilised"] == pytest.approx(1 / 3, rel=1e-15)
    timing = json.loads((out / "timing.json").read_text())
    assert (timing["runs_flown"], timing["workers"], timing["controller"], timing["periods"]) == (3, 1, "open-loop", 1)
    assert timing["worker_rss_mb"] == [1.0] and timing["runs_per_min"] > 0
    for name in ("error_vs_period.png", "stabilised_vs_scale.png", "initial_vs_final.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # resumed: nothing left to fly
    assert C.run_campaign(cfg, 3, out, _Engine(), "RESUME") == 0
    assert "3 runs (3 already in" in capsys.readouterr().out


def test_a_campaign_whose_runs_fail_says_so_and_exits_1(tmp_path, capsys, monkeypatch):
    cfg = C.make_config("small", controller="open-loop", periods=1, seed=7)
    out = tmp_path / "camp"
    C.prepare_dir(out, cfg, 2)
    real = C.fly_run
    monkeypatch.setattr(C, "fly_run", lambda item: real(item) if item[1] == 0 else 1 / 0)
    assert C.run_campaign(cfg, 2, out, _Engine(), "RESUME") == 1
    err = capsys.readouterr().err
    assert "fwuav campaign: 1 runs failed outside the controller (kept out of the table), e.g. run 1: ZeroDivisionError" in err
    assert "Rerun to retry them:\n  RESUME" in err
    assert C.read_table(out).num_rows == 1
    monkeypatch.setattr(C, "fly_run", lambda item: 1 / 0)
    out2 = tmp_path / "camp2"
    C.prepare_dir(out2, cfg, 2)
    assert C.run_campaign(cfg, 2, out2, _Engine(), "RESUME") == 1
    err = capsys.readouterr().err
    assert "fwuav campaign: all 2 runs failed, the table is empty; the first: run 0: ZeroDivisionError" in err
    assert not (out2 / "summary.json").exists()


# -- what campaign.json, runs.parquet and timing.json record (mutation campaign, second pass) ------------------

def test_the_solver_settings_are_recorded_as_sorted_json_text():
    """campaign.json records the text itself and a resume compares it: a campaign written with these
    exact strings (keys sorted, the documented defaults) must be the same setting again."""
    assert C.solver_settings("rt-mpc", 40) == ('{"bound_rad": 0.2, "directions": 12, "fd_step_rad": 0.001, "iterations": 3, '
                                              '"jacobian": "orbit", "lam": 0.03, "rtol": 0.01}')
    assert C.solver_settings("mpc", 7) == (
        '{"damping0": 0.0001, "extra_starts": 2, "fd_step_rad": 0.0001, "jacobian_starts": "periods", '
        '"max_iterations": 7, "max_jacobians": 2, "norm_smoothing": 0.001, "refresh_below": 0.02, "rtol": 1e-06, '
        '"seed": 0, "start_spread_rad": 0.003, "step_method": "cholesky", "time_budget_s": 1000000000.0}')


def test_a_controller_file_named_relative_to_the_working_folder_is_recorded_absolute(monkeypatch):
    example = Path(__file__).resolve().parents[4] / "examples" / "poincare_feedback.py"
    monkeypatch.chdir(example.parent)
    spec, sha = C.controller_spec("poincare_feedback.py:PoincareFeedback")
    assert spec == f"{example}:PoincareFeedback" and sha == hashlib.sha256(example.read_bytes()).hexdigest()


def test_each_worker_builds_the_controller_the_config_records(tmp_path, monkeypatch):
    from dataclasses import replace

    from fwuav_mpc.control.learned import SHIPPED_POLICY, load_policy, save_policy
    from fwuav_mpc.control.realtime import RealTimeOptions
    from fwuav_mpc.control.solver import SolverOptions

    monkeypatch.setattr(C, "_CACHE", {})  # built here, not taken from an earlier test's cache
    cfg = C.make_config("small", controller="mpc", mpc_iterations=3, weighting="paper")
    ctrl = C._controller(cfg)[1]
    assert ctrl.solver.options == SolverOptions(max_iterations=3, time_budget_s=1e9) and ctrl.problem.weighting == "paper"
    assert C._controller(C.make_config("small"))[1].options == RealTimeOptions()
    shipped = load_policy(SHIPPED_POLICY)  # another policy: the shipped one with its last bias moved
    other = replace(shipped, biases=shipped.biases[:-1] + (shipped.biases[-1] + 0.01,))
    save_policy(other, tmp_path / "other.npz")
    cfg = C.make_config("small", controller="learned", policy=str(tmp_path / "other.npz"))
    flown = C._controller(cfg)[1].policy
    assert np.array_equal(flown.biases[-1], other.biases[-1]) and not np.array_equal(flown.biases[-1], shipped.biases[-1])
    C.check_controller(cfg)  # the dry run before the workers start takes the same policy
    C.check_controller(C.make_config("small", controller="learned"))


def test_a_row_reads_back_from_runs_parquet_under_its_documented_columns(tmp_path):
    cfg = C.make_config("small", controller="open-loop", periods=1)
    out = tmp_path / "camp"
    C.prepare_dir(out, cfg, 1)
    row = _row(0, [0.5, 0.25], "stabilised")
    row.update({"periods_flown": 1, "solver_iterations": 7, "solver_unsuccessful": 2, "status": "x"})
    C.write_part(out, cfg, row)
    C.consolidate(out, cfg)
    table = C.read_table(out)
    assert table.column_names == (["run_id", "seed", "scale_index", "scale"] + C.PERTURBATION_COLUMNS +
                                  ["error", "initial_error", "final_error", "outcome", "periods_flown", "status",
                                   "solve_time_median_s", "solve_time_max_s", "solver_iterations",
                                   "solver_unsuccessful", "delta_min_rad", "delta_max_rad"])
    assert table.to_pylist() == [row]


def test_the_load_average_is_recorded_or_null(monkeypatch):
    import fwuav_sim.benchmark

    monkeypatch.setattr(fwuav_sim.benchmark, "load_average", lambda: "0.5 0.25 1.00")
    assert C._loadavg() == [0.5, 0.25, 1.0]
    monkeypatch.setattr(fwuav_sim.benchmark, "load_average", lambda: None)  # a system without /proc/loadavg
    assert C._loadavg() is None


def test_the_table_and_summary_name_their_campaign_and_timing_json_has_its_keys(tmp_path, monkeypatch):
    import fwuav_sim.benchmark

    monkeypatch.setattr(fwuav_sim.benchmark, "load_average", lambda: "1.5 1.25 1.00")
    cfg = C.make_config("small", controller="open-loop", periods=1, seed=7, tolerance=1.0)
    out = tmp_path / "camp"
    C.prepare_dir(out, cfg, 2)
    assert C.run_campaign(cfg, 2, out, _Engine(), "RESUME") == 0
    assert json.loads(C.read_table(out).schema.metadata[b"fwuav.campaign"]) == cfg.to_json()
    assert json.loads((out / "summary.json").read_text())["campaign"] == cfg.to_json()
    timing = json.loads((out / "timing.json").read_text())
    assert set(timing) == {"wall_s", "runs_flown", "runs_per_min", "workers", "engine", "controller", "periods",
                           "loadavg_start", "loadavg_end", "cpu_count", "worker_rss_mb"}
    assert timing["loadavg_start"] == timing["loadavg_end"] == [1.5, 1.25, 1.0]
    assert (timing["engine"], timing["runs_flown"], timing["workers"]) == ("in this process", 2, 1)


def test_runs_lost_to_the_controller_are_counted_and_the_first_one_named(tmp_path, capsys, monkeypatch):
    cfg = C.make_config("small", controller="open-loop", periods=1)
    out = tmp_path / "camp"
    C.prepare_dir(out, cfg, 3)

    def fly(item):
        run_id = item[1]
        if run_id == 1:
            return _row(1, [0.5, 0.01], "stabilised")
        row = _row(run_id, [0.5, math.nan], "controller_error")
        row.update(periods_flown=0, status=f"period 0: the controller raised RuntimeError: boom {run_id}")
        return row

    monkeypatch.setattr(C, "fly_run", fly)
    assert C.run_campaign(cfg, 3, out, _Engine(), "RESUME") == 0
    assert C.controller_errors(out) == [(0, "period 0: the controller raised RuntimeError: boom 0"),
                                        (2, "period 0: the controller raised RuntimeError: boom 2")]
    assert ("fwuav campaign: 2 of the 3 runs were lost to the controller raising (outcome controller_error, in the "
            "table and in every fraction), e.g. run 0: period 0: the controller raised RuntimeError: boom 0\n"
            in capsys.readouterr().out)
    assert json.loads((out / "summary.json").read_text())["controller_errors"] == 2


class _Interrupted(_Engine):
    """Flies the first item, then the user presses Ctrl-C."""

    def map_unordered(self, fn, items, key_prefix="item"):
        for done in super().map_unordered(fn, items[:1], key_prefix):
            yield done
        raise KeyboardInterrupt


def test_an_interrupted_campaign_keeps_what_it_flew_and_says_how_to_resume(tmp_path, capsys):
    cfg = C.make_config("small", controller="open-loop", periods=1, seed=7)
    out = tmp_path / "camp"
    C.prepare_dir(out, cfg, 3)
    assert C.run_campaign(cfg, 3, out, _Interrupted(), "RESUME") == 130
    err = capsys.readouterr().err
    assert err.endswith(f"\nfwuav campaign: interrupted; 1 of 3 runs are kept in {out / C.TABLE}. Resume with:\n"
                        "  RESUME\n")
    assert C.read_table(out).column("run_id").to_pylist() == [0]
