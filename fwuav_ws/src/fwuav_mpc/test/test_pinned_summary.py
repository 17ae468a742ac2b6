"""A campaign's summary.json and figures pinned against a summary worked out by hand (issue #31).

test_pinned_campaign.py compares summary.json with summarize() of the same table: code against
itself. Here small tables are written out run by run and every field of the summary is the number
worked out here from docs/campaigns.md's definitions (outcome fractions per scale, the error band,
the ultimate bound b = max e_10 over the runs that started below 1 and stayed in, the decay rate
min (ln e_0 - ln e_k) / k up to the first e_k <= b); the figures are checked for what they draw
(the data of each line, band and marker, the labels and legends), not for their pixels.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pyarrow as pa
import pytest

from fwuav_mpc.studies import campaign as C
from fwuav_mpc.studies.campaign_figures import FIGURES, write_outputs
from fwuav_mpc.studies.campaign_summary import OUTCOMES, summarize

NAN = math.nan
CFG = C.make_config("small", controller="open-loop", periods=10)

#: (scale, outcome, weighted error at the boundaries 0..10); NaN after a run stopped.
RUNS = [
    (0.5, "stabilised", [0.5, 0.25, 0.125, 0.0625, 0.03125, 0.02, 0.02, 0.02, 0.02, 0.02, 0.01]),
    (0.5, "not_stabilised", [2.0, 1.8, 1.6, 1.4, 1.2, 1.0, 0.9, 0.8, 0.7, 0.6, 0.5]),
    (0.5, "left_envelope", [0.8, 0.9] + [NAN] * 9),
    (1.0, "controller_error", [0.6, 0.5] + [NAN] * 9),
    (1.0, "stabilised", [3.0, 0.3, 0.03, 0.03, 0.03, 0.03, 0.03, 0.03, 0.03, 0.03, 0.03]),
    (1.0, "controller_error", [5.0] + [NAN] * 10),
    (1.0, "stabilised", [0.8, 0.4, 0.2, 0.1, 0.05, 0.04, 0.04, 0.04, 0.04, 0.04, 0.04]),
    (0.5, "stabilised", [0.03, 0.05, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.01]),
]


def table_of(runs, cfg=CFG):
    rows = []
    for run_id, (scale, outcome, errors) in enumerate(runs):
        row = {"run_id": run_id, "seed": 0, "scale_index": int(scale == 1.0), "scale": scale}
        row.update({c: 0.0 for c in C.PERTURBATION_COLUMNS})
        final = [e for e in errors if not math.isnan(e)]
        row.update({"error": errors, "initial_error": errors[0], "final_error": errors[-1], "outcome": outcome,
                    "periods_flown": len(final) - 1, "status": None if outcome in ("stabilised", "not_stabilised")
                    else "period 1: stopped", "solve_time_median_s": 0.0, "solve_time_max_s": 0.0,
                    "solver_iterations": 0, "solver_unsuccessful": 0, "delta_min_rad": 0.0, "delta_max_rad": 0.0})
        rows.append(row)
    return pa.Table.from_pylist(rows, schema=C.schema(cfg))


def same(got, want, path="summary"):
    """got == want, floats to rel 1e-12 (hand arithmetic against numpy's), NaN never expected."""
    if isinstance(want, dict):
        assert isinstance(got, dict) and set(got) == set(want), f"{path}: keys {sorted(got)} != {sorted(want)}"
        for k in want:
            same(got[k], want[k], f"{path}.{k}")
    elif isinstance(want, list):
        assert isinstance(got, list) and len(got) == len(want), f"{path}: {got!r} != {want!r}"
        for i, (g, w) in enumerate(zip(got, want)):
            same(g, w, f"{path}[{i}]")
    elif isinstance(want, float):
        assert isinstance(got, float) and got == pytest.approx(want, rel=1e-12, abs=0), f"{path}: {got!r} != {want!r}"
    else:
        assert got == want and type(got) is type(want), f"{path}: {got!r} != {want!r}"


def q(v, p):
    """numpy's default (linear) quantile written out: position p (n - 1) in the sorted values."""
    v = sorted(v)
    pos = p * (len(v) - 1)
    i = int(math.floor(pos))
    return v[i] + (pos - i) * (v[min(i + 1, len(v) - 1)] - v[i])


def band(values_by_period):
    return [{"period": k, "runs": len(v), "median": q(v, 0.5) if v else None, "p10": q(v, 0.1) if v else None,
             "p90": q(v, 0.9) if v else None} for k, v in enumerate(values_by_period)]


def test_the_summary_of_a_ten_period_table_is_the_hand_worked_one():
    s = summarize(table_of(RUNS))
    # per scale: the runs at 0.5 are 0, 1, 2, 7; at 1.0 runs 3, 4, 5, 6. Band: the finite errors at each boundary.
    half = [[0.5, 2.0, 0.8, 0.03], [0.25, 1.8, 0.9, 0.05]] + [[r[2][k] for r in (RUNS[0], RUNS[1], RUNS[7])]
                                                              for k in range(2, 11)]
    one = [[0.6, 3.0, 5.0, 0.8], [0.5, 0.3, 0.4]] + [[r[2][k] for r in (RUNS[4], RUNS[6])] for k in range(2, 11)]
    assert q([0.5, 2.0, 0.8, 0.03], 0.1) == pytest.approx(0.03 + 0.3 * 0.47, rel=1e-15)  # the quantile by hand
    # the ultimate bound: runs 0, 6, 7 started below 1 and stayed in (2 left, 3 lost to its controller): b = max
    # of their e_10 = max(0.01, 0.04, 0.01). Decay over the runs with e_0 > b that stayed in (0, 1, 4, 6; 7
    # started at 0.03 < b): run 0 halves (ln 2 per period) until e_4 <= b; run 6 halves to 0.05, then
    # ln(0.8 / 0.04) / 5; run 4 ln 10 per period; run 1 never reaches b, its lowest is k = 1: ln(2 / 1.8).
    rates = [math.log(2.0)] * 4 + [math.log(2.0)] * 4 + [math.log(20.0) / 5] + [math.log(10.0)] * 2 + \
        [math.log(2.0 / e) / k for k, e in enumerate(RUNS[1][2][1:], start=1)]
    assert min(rates) == math.log(2.0 / 1.8)
    want = {
        "runs": 8, "periods": 10, "campaign": CFG.to_json(),
        "fraction": {"stabilised": 4 / 8, "not_stabilised": 1 / 8, "left_envelope": 1 / 8, "controller_error": 2 / 8},
        "controller_errors": 2,
        "per_scale": [
            {"scale": 0.5, "runs": 4, "fraction_stabilised": 0.5, "fraction_not_stabilised": 0.25,
             "fraction_left_envelope": 0.25, "fraction_controller_error": 0.0, "error_by_period": band(half)},
            {"scale": 1.0, "runs": 4, "fraction_stabilised": 0.5, "fraction_not_stabilised": 0.0,
             "fraction_left_envelope": 0.0, "fraction_controller_error": 0.5, "error_by_period": band(one)},
        ],
        "ultimate_bound": {"from_period": 10, "value": 0.04, "runs": 3, "left_envelope_excluded": 1,
                           "controller_error_excluded": 1, "note": None},
        "decay_rate_per_period": {"value": math.log(2.0 / 1.8), "runs": 4, "note": None},
    }
    same(s, want)
    assert [b["runs"] for b in s["per_scale"][0]["error_by_period"]] == [4, 4] + [3] * 9
    # the same table with one more period asked of the bound: the bound needs 11 periods, the table has 10
    assert summarize(table_of(RUNS), bound_from=11)["ultimate_bound"]["note"] == "needs at least 11 periods; the table has 10"


def test_the_summary_says_why_there_is_no_bound_or_no_decay_rate():
    short = [(1.0, "stabilised", [0.5, 0.2, 0.01]), (1.0, "left_envelope", [0.5, NAN, NAN]),
             (1.0, "controller_error", [0.4, NAN, NAN])]
    s = summarize(table_of(short, C.make_config("small", controller="open-loop", periods=2)))
    same(s["ultimate_bound"], {"from_period": 10, "value": None, "runs": 0, "left_envelope_excluded": 0,
                               "controller_error_excluded": 0, "note": "needs at least 10 periods; the table has 2"})
    same(s["decay_rate_per_period"], {"value": None, "runs": 0, "note": "needs the ultimate bound"})
    same(s["fraction"], {"stabilised": 1 / 3, "not_stabilised": 0.0, "left_envelope": 1 / 3, "controller_error": 1 / 3})
    assert s["controller_errors"] == 1 and s["runs"] == 3 and s["periods"] == 2
    high = [(1.0, "not_stabilised", [2.0] * 11), (1.0, "left_envelope", [0.5] + [NAN] * 10)]
    s = summarize(table_of(high))
    same(s["ultimate_bound"], {"from_period": 10, "value": None, "runs": 0, "left_envelope_excluded": 1,
                               "controller_error_excluded": 0,
                               "note": "no run started below 1 and stayed in the envelope"})
    same(s["decay_rate_per_period"], {"value": None, "runs": 0, "note": "needs the ultimate bound"})
    flat = [(1.0, "not_stabilised", [0.5] * 11), (1.0, "stabilised", [0.2] * 11)]
    s = summarize(table_of(flat))  # b = 0.5: no run starts above it
    same(s["ultimate_bound"], {"from_period": 10, "value": 0.5, "runs": 2, "left_envelope_excluded": 0,
                               "controller_error_excluded": 0, "note": None})
    same(s["decay_rate_per_period"], {"value": None, "runs": 0,
                                      "note": "no run inside the envelope started above the bound"})


@pytest.fixture
def drawn(monkeypatch):
    """The figures write_outputs saves, kept open for inspection: {file name: Figure}."""
    from matplotlib.figure import Figure

    figures = {}
    real = Figure.savefig

    def keep(fig, path, *args, **kw):
        figures[str(path).rsplit("/", 1)[-1]] = fig
        return real(fig, path, *args, **kw)

    monkeypatch.setattr(Figure, "savefig", keep)
    return figures


def test_the_figures_draw_the_summary(tmp_path, drawn):
    out = tmp_path / "new" / "folder"  # parents made as needed (./fwuav campaign-plot -o)
    summary = write_outputs(table_of(RUNS), out)
    assert json.loads((out / "summary.json").read_text())["decay_rate_per_period"]["value"] == \
        pytest.approx(math.log(2.0 / 1.8), rel=1e-12)
    assert sorted(drawn) == sorted(FIGURES) and all((out / f).is_file() for f in FIGURES)

    ax = drawn["error_vs_period.png"].axes[0]
    assert ax.get_xlabel() == "period k" and ax.get_yscale() == "log"
    for line, s in zip(ax.lines, summary["per_scale"]):
        b = s["error_by_period"]
        assert list(line.get_xdata()) == list(range(11)) and list(line.get_ydata()) == [x["median"] for x in b]
    bound = ax.lines[2]
    assert list(bound.get_ydata()) == [0.04, 0.04]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["scale 0.5 (4 runs)", "scale 1 (4 runs)",
                                                                   "ultimate bound 0.04"]
    for poly, s in zip(ax.collections, summary["per_scale"]):  # the 10-90 % band between p10 and p90
        y = poly.get_paths()[0].vertices[:, 1]
        lo, hi = [x["p10"] for x in s["error_by_period"]], [x["p90"] for x in s["error_by_period"]]
        assert min(y) == pytest.approx(min(lo), rel=1e-12) and max(y) == pytest.approx(max(hi), rel=1e-12)
        assert set(np.round(y, 12)) <= set(np.round(lo + hi, 12))

    ax = drawn["stabilised_vs_scale.png"].axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_xscale()) == ("perturbation scale", "fraction of runs", "log")
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [o.replace("_", " ") for o in OUTCOMES]
    for line, o in zip(ax.lines, OUTCOMES):
        assert list(line.get_xdata()) == [0.5, 1.0]
        assert list(line.get_ydata()) == [s[f"fraction_{o}"] for s in summary["per_scale"]]

    ax = drawn["initial_vs_final.png"].axes[0]
    assert ax.get_ylabel() == "weighted error after 10 periods" and ax.get_xlabel() == "initial weighted error"
    points = {c.get_label(): c.get_offsets().tolist() for c in ax.collections}
    assert points == {
        "stabilised": [[0.5, 0.01], [3.0, 0.03], [0.8, 0.04], [0.03, 0.01]],
        "not stabilised": [[2.0, 0.5]],
        # a run that left has no final error: drawn at twice the largest error of the figure (5.0, run 5's e_0)
        "left the envelope (drawn at the top)": [[0.8, 10.0]],
    }
