"""The campaign's wind axis (docs/wind.md, studies/campaign.py): which run flies which wind, the flight it is
(an independent in-process flight in the same wind from the same start), the column and the summary it adds,
and a still-air campaign that reads exactly as before the axis."""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario, load_wind, with_wind
from fwuav_sim.studies.family import held_orbit, held_orbit_file

from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.perturbation import perturbed_state
from fwuav_mpc.studies import campaign as C
from fwuav_mpc.studies.campaign_summary import summarize

WINDS = ("", "-0.5,0,0", "wind/gust_head_0.5")


def test_run_r_flies_the_wind_of_its_block_of_scales_and_records_it():
    """scales (0.25, 0.5): runs 0, 1 calm, 2, 3 in the headwind, 4, 5 in the gust, 6 calm again; open loop for one
    period, each run's row is the flight of its own perturbed start in its own wind (an independent simulate)."""
    cfg = C.make_config("small", scales=[0.25, 0.5], periods=1, controller="open-loop", winds=["calm", *WINDS[1:]])
    assert cfg.winds == WINDS
    finals = {}
    for run_id in range(7):
        row = C.fly_run((cfg, run_id))
        wind = WINDS[(run_id // 2) % 3]
        assert row["wind"] == (wind or "calm") and row["scale"] == (0.25, 0.5)[run_id % 2]
        h = held_orbit(load_wind(wind)) if wind else None  # None too in a wind without a steady x-z part
        held = held_orbit_file(h) if h else None
        orbit = load_scenario(held or "hover_abdomen")
        d = C.perturbation(cfg.seed, run_id, cfg.block_sizes, row["scale"])
        start = replace(orbit, state0=perturbed_state(orbit.state0, d))
        plant = with_wind(start, load_wind(wind)) if wind else start
        tr = simulate(plant.model, plant.kinematics, plant.state0, 1, 100, wind=plant.wind)
        finals[run_id] = tr.x[0, -1]
        e = ControlSetup(reference=held or "hover_abdomen").weighted_error(tr.state_at(100), 1)
        assert row["periods_flown"] == 1 and abs(row["final_error"] - e) <= 1e-9 * e, (run_id, row["final_error"], e)
    # the same perturbation scale in three winds: three flights
    assert len({finals[r].tobytes() for r in (0, 2, 4)}) == 3


def test_a_still_air_campaign_reads_as_before_the_axis(tmp_path):
    cfg = C.make_config("small", controller="open-loop", periods=1)
    assert cfg.winds == ("",) and "winds" not in cfg.to_json()
    assert C.CampaignConfig.from_json(json.loads(json.dumps(cfg.to_json()))) == cfg
    assert "wind" not in C.schema(cfg).names and "wind" not in C.fly_run((cfg, 0))
    windy = C.make_config("small", controller="open-loop", periods=1, winds=WINDS)
    assert C.CampaignConfig.from_json(json.loads(json.dumps(windy.to_json()))) == windy
    assert C.schema(windy).names[-1] == "wind"


@pytest.mark.parametrize("winds, message", [
    (["1,2"], "--wind: '1,2' is neither VX,VY,VZ [m/s], calm, nor a wind file"),
    (["calm", ""], "--wind calm calm: repeated wind"),
    (["1,0,0"], "--wind 1,0,0: no orbit of mean velocity [-1.0, -0.0, -0.0] m/s in the family"),
])
def test_a_bad_wind_axis_is_refused(winds, message):
    with pytest.raises(C.CampaignError, match=message.replace("[", r"\[").replace("]", r"\]")):
        C.make_config("small", controller="open-loop", winds=winds)


def test_the_summary_has_the_fractions_per_wind_and_scale(tmp_path):
    cfg = C.make_config("small", scales=[0.25, 0.5], periods=1, controller="open-loop", winds=WINDS[:2],
                        tolerance=10.0)
    out = tmp_path / "camp"
    C.prepare_dir(out, cfg, 4)
    rows = [C.fly_run((cfg, r)) for r in range(4)]
    for row in rows:
        C.write_part(out, cfg, row)
    C.consolidate(out, cfg)
    s = summarize(C.read_table(out))
    assert [w["wind"] for w in s["per_wind"]] == ["calm", "-0.5,0,0"]
    for w in s["per_wind"]:
        mine = [r for r in rows if r["wind"] == w["wind"]]
        assert w["runs"] == len(mine) == 2
        assert w["fraction_stabilised"] == np.mean([r["outcome"] == "stabilised" for r in mine])
        assert [x["scale"] for x in w["per_scale"]] == [0.25, 0.5]
