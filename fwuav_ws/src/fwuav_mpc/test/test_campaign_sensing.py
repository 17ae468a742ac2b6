"""The campaign on estimated state (--sensing noisy, docs/sensing.md): each row is the in-process flight of its
own start with its own sensor seed, the table gains the estimate's RMS errors, the summary their medians, and a
campaign on the true state reads as before."""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from fwuav_sim.estimation.onboard import Sensing, rms_by_component
from fwuav_sim.model.sensors import SensorConfig
from fwuav_sim.scenario import load_scenario

from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.loop import fly
from fwuav_mpc.control.perturbation import perturbed_state
from fwuav_mpc.control.registry import make_controller
from fwuav_mpc.studies import campaign as C
from fwuav_mpc.studies.campaign_summary import summarize


def test_a_noisy_run_is_the_flight_of_its_start_on_its_own_sensors():
    cfg = C.make_config("small", scales=[0.25], periods=2, controller="rt-mpc", sensing="noisy")
    orbit = load_scenario("hover_abdomen")
    controller = make_controller("rt-mpc", ControlSetup())
    finals = []
    for run_id in (0, 1):
        row = C.fly_run((cfg, run_id))
        start = replace(orbit, state0=perturbed_state(orbit.state0, C.perturbation(cfg.seed, run_id, cfg.block_sizes, 0.25)))
        controller.reset()
        flight = fly(controller, 2, start, sensing=Sensing(SensorConfig(seed=C.sensor_seed(cfg.seed, run_id))))
        assert row["error"] == flight.padded_errors(2)
        rms = rms_by_component(flight.estimate_error)
        assert [row[c] for c in C.ESTIMATE_COLUMNS] == [float(v) for v in rms] and np.all(rms > 0)
        finals.append(row["final_error"])
        controller.reset()
        assert row["error"] != fly(controller, 2, start).padded_errors(2)  # not the true state's flight
    assert C.sensor_seed(0, 0) != C.sensor_seed(0, 1) != C.sensor_seed(1, 1)


def test_a_true_state_campaign_reads_as_before_sensing_and_a_noisy_one_round_trips():
    cfg = C.make_config("small", controller="open-loop", periods=1)
    assert cfg.sensing == "true" and "sensing" not in cfg.to_json()
    assert not set(C.ESTIMATE_COLUMNS) & set(C.schema(cfg).names)
    noisy = C.make_config("small", controller="open-loop", periods=1, sensing="noisy")
    assert C.CampaignConfig.from_json(json.loads(json.dumps(noisy.to_json()))) == noisy
    assert C.schema(noisy).names[-4:] == list(C.ESTIMATE_COLUMNS)
    with pytest.raises(C.CampaignError, match="--sensing 'estimated': expected one of true, noisy"):
        C.make_config("small", sensing="estimated")


def test_the_summary_has_the_estimates_median_rms():
    import pyarrow as pa

    cfg = C.make_config("small", scales=[0.25], periods=1, controller="open-loop", sensing="noisy")
    rows = [C.fly_run((cfg, r)) for r in range(3)]
    table = pa.Table.from_pylist(rows, schema=C.schema(cfg))
    s = summarize(table)
    for c in C.ESTIMATE_COLUMNS:
        assert s["estimate_rms_median"][c] == pytest.approx(float(np.median([r[c] for r in rows])))
