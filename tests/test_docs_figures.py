"""The figures the docs attribute to a command are that command's output today (tests/docs_figures.py).

Each claim's page shows the figure as computed now (deterministic in-process flights, the code the demo
flies over DDS) or as read from the documented command's recorded output (docs/campaign/NAME); each
recorded campaign is the documented command under today's settings, its summary is its table's, and
sampled runs fly again to the same bits. A change to a result fails here, naming every page that still
shows the old figure and how to record the costly outputs again. No ROS, no DDS.
"""
from __future__ import annotations

import json
from pathlib import Path

import pytest

import docs_figures as F

ROOT = Path(__file__).resolve().parent.parent


@pytest.mark.parametrize("claim", F.CLAIMS, ids=lambda c: f"{c.page}:{c.figure}:{c.anchor[:40]}")
def test_the_page_shows_the_figure_as_computed_today(claim):
    text = F.flat((ROOT / claim.page).read_text())
    assert claim.anchor in text, f"{claim.page}: the text {claim.anchor!r} of this claim is gone; update the claim"
    want = claim.expected()
    assert F.agrees(F.shown(claim), want), (f"{claim.page}: after {claim.anchor!r} the page shows "
                                            f"{' / '.join(F.shown(claim))}, today's {claim.figure} is {' / '.join(want)}")


def test_every_claim_names_a_known_figure_and_the_check_can_fail(tmp_path, monkeypatch):
    assert len(F.CLAIMS) >= 25 and all(c.figure in F.FIGURES for c in F.CLAIMS)
    claim = F.Claim("page.md", "rt-mpc 3T / 6T:", "rt-mpc", F.E36)
    monkeypatch.setattr(F, "ROOT", tmp_path)
    (tmp_path / "page.md").write_text("the\n**rt-mpc** 3T / 6T: **0.0050** /\n0.0031 (a stale 6T)\n")
    assert F.shown(claim) == ["0.0050", "0.0031"] and not F.agrees(F.shown(claim), claim.expected())
    assert F.agrees(["0", "0.107"], ["0.00", "0.1070"]) and not F.agrees(["0.0050"], ["0.0051"])


def _config(name: str) -> dict:
    """A recorded campaign's settings, with its controller file's path relative to the repository."""
    cfg = json.loads((F.CAMPAIGN_DIR / name / "campaign.json").read_text())["config"]
    where, sep, cls = cfg["controller"].rpartition(":")
    if sep and where.endswith(".py"):
        cfg["controller"] = f"{Path(where).relative_to(Path(where).parents[1])}:{cls}"
    return cfg


@pytest.mark.parametrize("name", F.CAMPAIGNS)
def test_a_recorded_campaign_is_the_documented_command_with_todays_settings(name):
    """The settings of docs/campaign/NAME equal what the documented arguments give today (the controller's
    source file included, by its sha256), and its summary.json is its table's."""
    import argparse

    from fwuav_mpc.studies.campaign import make_config, read_table
    from fwuav_mpc.studies.campaign_summary import strict_json, summarize
    from fwuav_mpc.verb import campaign as verb

    parser = argparse.ArgumentParser()
    verb.add_arguments(parser)
    args = parser.parse_args([*F.CAMPAIGNS[name], "-o", "unused"])
    controller = str(ROOT / args.controller) if args.controller.startswith("examples/") else args.controller
    today = make_config(args.preset, args.scales, args.periods, controller, args.variant, args.seed, args.tolerance,
                        args.mpc_iterations, args.weighting, args.policy).to_json()
    today["controller"] = args.controller
    recorded = _config(name)
    changed = {k: (recorded.get(k), today[k]) for k in today if recorded.get(k) != today[k]}
    assert not changed, (f"docs/campaign/{name} was recorded with other settings {changed}: record it again: "
                         f"./fwuav exec -- python tests/docs_figures.py record {name}")
    table = read_table(F.CAMPAIGN_DIR / name)
    runs = json.loads((F.CAMPAIGN_DIR / name / "campaign.json").read_text())["runs"]
    assert table.num_rows == runs
    assert strict_json(summarize(table)) == (F.CAMPAIGN_DIR / name / "summary.json").read_text()


@pytest.mark.parametrize("name", F.REFLOWN)
def test_sampled_runs_of_a_recorded_campaign_fly_again_to_the_same_bits(name):
    """Two runs of docs/campaign/NAME (the first and the last) flown here: every column but the wall-clock
    ones equals the recorded row, bit for bit (a run is a pure function of its settings and its id)."""
    import pyarrow.parquet as pq

    from threadpoolctl import threadpool_limits

    from fwuav_mpc.studies.campaign import WALL_COLUMNS, CampaignConfig, fly_run

    cfg = CampaignConfig.from_json(json.loads((F.CAMPAIGN_DIR / name / "campaign.json").read_text())["config"])
    if cfg.controller.endswith(":PoincareFeedback"):  # recorded in another checkout: this one's example
        cfg = CampaignConfig.from_json({**cfg.to_json(), "controller": str(ROOT / F.EXAMPLE)})
    rows = pq.read_table(F.CAMPAIGN_DIR / name / "runs.parquet").to_pylist()
    for run_id in (0, len(rows) - 1):
        with threadpool_limits(limits=1):  # as in the campaign's Dask workers (one BLAS thread each)
            got = fly_run((cfg, run_id))
        want = rows[run_id]
        for column, value in got.items():
            if column not in WALL_COLUMNS:
                assert repr(value) == repr(want[column]), (name, run_id, column)
