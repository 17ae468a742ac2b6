"""Bad input is refused before any work, with the offending field named."""
from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from fwuav_sim.model.params import MONARCH_JSON, ParameterError, params_from_dict
from fwuav_sim.scenario import SCENARIO_DIR, ScenarioError, parse_scenario


def _monarch() -> dict:
    return json.loads(MONARCH_JSON.read_text())


@pytest.mark.parametrize("field,value,match", [
    ("m_B", -1e-4, "m_B"),
    ("J_R", [[1.0, 0.1, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], "J_R: inertia matrix must be symmetric"),
    ("J_A", [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]], "J_A: inertia matrix must be positive"),
    ("nu_L", [0.0, 1.0], "nu_L: expected shape"),
    ("rho", float("nan"), "rho"),
])
def test_invalid_parameters_are_refused(field, value, match):
    data = _monarch()
    data[field] = value
    with pytest.raises(ParameterError, match=match):
        params_from_dict(data)


def _doc(name: str = "hover_abdomen") -> dict:
    return yaml.safe_load((SCENARIO_DIR / f"{name}.yaml").read_text())


def _set(doc: dict, path: str, value) -> dict:
    *parents, leaf = path.split(".")
    node = doc
    for p in parents:
        node = node[p]
    if value is KeyError:
        del node[leaf]
    else:
        node[leaf] = value
    return doc


@pytest.mark.parametrize("path,value,match", [
    ("kinematics.right.phi_K", 0.0, r"kinematics\.right\.phi_K"),
    ("kinematics.right.phi_K", 1.2, r"kinematics\.right\.phi_K"),
    ("kinematics.right.theta_C", -1.0, r"kinematics\.right\.theta_C"),
    ("kinematics.f", 0.0, r"kinematics\.f"),
    ("kinematics.right.theta_m", float("inf"), r"kinematics\.right\.theta_m: must be finite"),
    ("kinematics.right.phi_m", "big", r"kinematics\.right\.phi_m: expected a number"),
    ("kinematics.right.wingspan", 1.0, r"kinematics\.right\.wingspan: unknown key"),
    ("kinematics.right.phi_0", KeyError, r"kinematics\.right\.phi_0: missing key"),
    ("initial_state.x_dot", [0.0, 1.0], r"initial_state\.x_dot: expected shape"),
    ("initial_state.R", {"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1.01]]}, r"initial_state\.R\.matrix: not a rotation"),
    ("model.variant", "exact", r"model\.variant"),
    ("model.delta_rates", "none", r"model\.delta_rates: must be one of with, without, got 'none'"),
    ("simulation.substeps_per_period", 0, r"simulation\.substeps_per_period"),
    ("simulation.envelope", {"max_rate": -1.0}, r"simulation\.envelope\.max_rate"),
    ("extra", 1, r"extra: unknown key"),
])
def test_invalid_scenarios_are_refused(path, value, match):
    doc = _set(_doc(), path, value)
    with pytest.raises(ScenarioError, match=match):
        parse_scenario(yaml.safe_dump(doc), source="scenario")


def test_paper_four_digit_rotation_needs_projection():
    """The paper prints R(0) with 4 digits: not a rotation to 1e-6 unless projection is asked for."""
    R4 = [[0.7365, 0.0163, 0.6763], [-0.0130, 0.9999, -0.0100], [-0.6764, -0.0014, 0.7366]]
    doc = _set(_doc(), "initial_state.R", {"matrix": R4})
    with pytest.raises(ScenarioError, match="project_to_so3"):
        parse_scenario(yaml.safe_dump(doc))
    doc = _set(_doc(), "initial_state.R", {"matrix": R4, "project_to_so3": True})
    R = parse_scenario(yaml.safe_dump(doc)).state0.R[0]
    assert np.linalg.norm(R.T @ R - np.eye(3)) < 1e-14
    assert np.abs(R - np.array(R4)).max() < 1e-3


def test_delta_must_vanish_at_period_boundaries():
    doc = _doc()
    knots = np.zeros((6, 11))
    knots[0, 0] = 0.01
    doc["delta"] = {"n_s": 10, "periods": [knots.tolist()]}
    with pytest.raises(ScenarioError, match=r"delta\.periods\[0\]"):
        parse_scenario(yaml.safe_dump(doc))


@pytest.mark.parametrize("rates", [None, "with", "without"])
def test_model_delta_rates_reaches_the_scenario_and_its_delta(rates):
    """model.delta_rates (default with) is the scenario's, and its delta schedule flies with it."""
    doc = _doc()
    if rates is not None:
        doc.setdefault("model", {})["delta_rates"] = rates
    knots = np.zeros((6, 11))
    knots[0, 1:-1] = 0.01
    doc["delta"] = {"n_s": 10, "periods": [knots.tolist()]}
    sc = parse_scenario(yaml.safe_dump(doc))
    assert sc.delta_rates == sc.delta.rates == (rates or "with")


@pytest.mark.parametrize("name", ["hover_abdomen", "hover_no_abdomen", "paper_initial_uncontrolled"])
def test_shipped_scenarios_parse(name):
    sc = parse_scenario((SCENARIO_DIR / f"{name}.yaml").read_text())
    assert sc.substeps_per_period == 100
