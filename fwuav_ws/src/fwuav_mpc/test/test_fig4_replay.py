"""./fwuav fig4-replay (studies/fig4_replay.py): the authors' recorded Fig. 4 run flown here.

A synthetic workspace, written with scipy.io.savemat from a flight of this model with the authors'
kinematics (Delta without its rates), runs everywhere: the replay must give it back. The authors'
own file is not shipped (no licence); the test on it reads the path from FWUAV_AUTHORS_FIG4_MAT.
"""
from __future__ import annotations

import argparse
import json
import os
from dataclasses import asdict

import numpy as np
import pytest
from scipy.io import savemat

from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import make_model
from fwuav_sim.scenario import load_scenario

from fwuav_sim.tracking import W_X, reference_rows
from fwuav_mpc.studies.fig4_replay import (KNOT_INTERVALS, SAMPLES_PER_PERIOD, ReplayError, load_authors_run,
                                           period_knots, replay)
from fwuav_mpc.verb import fig4_replay as verb

PERIODS = 2
FINE = 400  #: substeps of the synthetic flight: the replay's finer setting


def _weighted(a, b):
    return np.linalg.norm(W_X * (a - b), axis=-1)


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    """A two-period flight from the paper's initial state on the Table 1 kinematics with a Delta
    (sixth on psi_m, no rates: the authors' kinematics) at 400 substeps, saved as their workspace:
    t, X (every 4th row), X_ref, dang, cost (the weighted error at every knot) and WK, WK_R, WK_L."""
    start = load_scenario("paper_initial")
    orbit = load_scenario("hover_abdomen")
    kin = orbit.kinematics
    T = float(kin.T)
    rng = np.random.default_rng(23)
    knots = np.zeros((6, PERIODS * KNOT_INTERVALS + 1))
    inner = np.ones(knots.shape[1], bool)
    inner[::KNOT_INTERVALS] = False
    knots[:, inner] = 0.004 * rng.standard_normal((6, int(inner.sum())))
    delta = DeltaSchedule(knots[None], 0.0, T / KNOT_INTERVALS, sixth="psi_m", rates="without")
    tr = simulate(make_model("paper"), kin, start.state0, PERIODS, FINE, delta=delta)
    assert tr.status[0] is None
    N = PERIODS * SAMPLES_PER_PERIOD + 1
    X = tr.rows_of(0).to_vector()[:: FINE // SAMPLES_PER_PERIOD][:N]
    t = np.arange(N) * T / SAMPLES_PER_PERIOD
    ref = reference_rows(orbit, SAMPLES_PER_PERIOD)
    X_ref = ref[np.arange(N) % SAMPLES_PER_PERIOD]
    dang = np.stack([np.interp(t, np.arange(knots.shape[1]) * T / KNOT_INTERVALS, k) for k in knots])
    cost = _weighted(X[:: SAMPLES_PER_PERIOD // KNOT_INTERVALS], X_ref[:: SAMPLES_PER_PERIOD // KNOT_INTERVALS])
    wk = {"f": kin.f, "beta": kin.beta, "type": "BermanWang", "ab_type": "varying", **asdict(kin.right),
          **asdict(kin.abdomen)}
    path = tmp_path_factory.mktemp("fig4") / "synthetic.mat"
    savemat(path, {"t": t[None], "X": X, "X_ref": X_ref, "dang": dang, "cost": cost[None], "WK": wk,
                   "WK_R": wk, "WK_L": wk})
    return path, X, cost


def test_the_synthetic_run_is_given_back(synthetic):
    """Their kinematics at 400 substeps from each recorded boundary state reproduce the recorded
    states and errors (a one-step integrator restarted where the flight passed: rounding only); at
    100 substeps within the integrator's error; the default kinematics (the rates of Delta kept)
    fly elsewhere from the same Delta."""
    path, X, cost = synthetic
    run = load_authors_run(path)
    assert run.periods == PERIODS
    rows = {(r["kinematics"], r["substeps"], r["boundary"]): r for r in replay(run)}
    assert len(rows) == 2 * 2 * PERIODS
    for p in range(1, PERIODS + 1):
        exact = rows[("authors", FINE, p)]
        assert exact["published_error"] == cost[p * KNOT_INTERVALS]
        assert exact["state_difference"] < 1e-10
        assert abs(exact["error"] - exact["published_error"]) < 1e-10
        coarse = rows[("authors", 100, p)]
        assert 1e-10 < coarse["state_difference"] < 1e-2
        for n in (100, FINE):
            assert rows[("default", n, p)]["state_difference"] > 1e3 * exact["state_difference"] + 1e-4


def test_the_knots_are_read_back_and_a_kink_inside_an_interval_is_refused(synthetic, tmp_path):
    from scipy.io import loadmat

    path, _, _ = synthetic
    run = load_authors_run(path)
    k = period_knots(run, 1)
    assert k.shape == (6, KNOT_INTERVALS + 1) and np.all(k[:, [0, -1]] == 0.0) and np.abs(k).max() > 0
    ws = {key: v for key, v in loadmat(str(path)).items() if not key.startswith("__")}
    ws["dang"] = ws["dang"].copy()
    ws["dang"][0, 5] += 1e-6  # not a knot (knots every 10 samples)
    bad = tmp_path / "kinked.mat"
    savemat(bad, ws)
    with pytest.raises(ReplayError, match=r"dang: period 0 is not piecewise linear over 10 intervals"):
        period_knots(load_authors_run(bad), 0)


@pytest.mark.parametrize("name, change, match", [
    ("X", lambda v: v[:, :17], r"X: expected shape 201 x 18, got 201 x 17"),
    ("t", None, r"t: missing from the workspace"),
    ("WK_R", None, r"WK_R: missing from the workspace"),
])
def test_a_workspace_without_the_run_is_refused_by_name(synthetic, tmp_path, name, change, match):
    from scipy.io import loadmat

    ws = {key: v for key, v in loadmat(str(synthetic[0])).items() if not key.startswith("__")}
    if change is None:
        del ws[name]
    else:
        ws[name] = change(ws[name])
    bad = tmp_path / "bad.mat"
    savemat(bad, ws)
    with pytest.raises(ReplayError, match=match):
        load_authors_run(bad)


def _args(mat, json_path=None):
    p = argparse.ArgumentParser()
    verb.add_arguments(p)
    return p.parse_args([str(mat)] + (["--json", str(json_path)] if json_path else []))


def test_the_command_writes_the_issue_schema(synthetic, tmp_path, capsys):
    out = tmp_path / "replay.json"
    assert verb.main(_args(synthetic[0], out)) == 0
    doc = json.loads(out.read_text())
    assert set(doc) == {"rows"} and len(doc["rows"]) == 2 * 2 * PERIODS
    for r in doc["rows"]:
        assert set(r) == {"kinematics", "substeps", "boundary", "error", "published_error", "state_difference"}
        assert r["kinematics"] in ("authors", "default") and r["substeps"] in (100, 400)
        assert r["boundary"] in range(1, PERIODS + 1)
    assert "authors" in capsys.readouterr().out


def test_the_command_refuses_a_file_that_is_not_the_run(tmp_path, capsys):
    text = tmp_path / "notes.mat"
    text.write_text("not a MATLAB file\n")
    assert verb.main(_args(text)) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"fwuav fig4-replay: {text}: not a readable MATLAB .mat file") and "\n" not in err
    assert verb.main(_args(tmp_path / "missing.mat")) == 2
    assert "no such file" in capsys.readouterr().err


AUTHORS_MAT = os.environ.get("FWUAV_AUTHORS_FIG4_MAT")


@pytest.mark.skipif(not AUTHORS_MAT, reason="FWUAV_AUTHORS_FIG4_MAT not set: the path of the authors' "
                    "sim_QS_xR_hover_control_opt_single.mat (fdcl-gwu/FWUAV, not shipped: no licence)")
def test_the_published_run_replays_to_its_recorded_errors():
    """The floor of issue #23: with their kinematics (no rates of Delta) at 400 substeps, each
    replayed boundary error is within 1e-3 of the one they recorded (0.0714 / 0.0276 / 0.0231) and
    the end state within 1e-3 (weighted) of theirs; with the rates kept, the same Delta fly a
    flight more than ten times further from the reference."""
    run = load_authors_run(AUTHORS_MAT)
    assert run.periods == 3
    rows = replay(run)
    published = [r["published_error"] for r in rows if r["kinematics"] == "authors" and r["substeps"] == 400]
    np.testing.assert_allclose(published, [0.0714, 0.0276, 0.0231], atol=6e-5)
    for r in rows:
        if r["kinematics"] == "authors" and r["substeps"] == 400:
            assert abs(r["error"] - r["published_error"]) <= 1e-3, r
            assert r["state_difference"] <= 1e-3, r
        if r["kinematics"] == "default":
            assert r["error"] > 10 * r["published_error"], r
