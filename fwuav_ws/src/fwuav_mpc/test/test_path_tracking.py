"""Forward flight and paths in-process (docs/maneuvers.md): the built-in controllers track a forward orbit
of the shipped family from the paper's perturbation as they track hover, and rt-mpc flies a two-leg path
within the floors of issue #32 (hover ends <= 5 cm, cross-track <= 10 cm at <= 0.5 m/s), the controller
told each period's reference."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from fwuav_sim.path import FLOOR_CROSS_TRACK_M, FLOOR_HOVER_END_M, floor_failures, parse_path, path_report, plan_path
from fwuav_sim.scenario import load_scenario
from fwuav_sim.studies.family import Family

from fwuav_mpc.control.controller import ControlSetup
from fwuav_mpc.control.loop import fly
from fwuav_mpc.control.poincare import perturbed, tangent_error
from fwuav_mpc.control.registry import make_controller

FORWARD = "family/orbit_paper_varying_vx+0.10_vz+0.00"
EXAMPLE = f"{Path(__file__).resolve().parents[4] / 'examples' / 'poincare_feedback.py'}:PoincareFeedback"


def perturbed_start(reference: str):
    """The paper's initial state's tangent offset from hover, applied to ``reference``'s initial state."""
    dx = tangent_error(ControlSetup(), load_scenario("paper_initial").state0)
    return perturbed(ControlSetup(reference=reference), dx)


@pytest.mark.parametrize("spec, periods, at_end", [("rt-mpc", 6, 0.01), ("mpc", 3, 0.02), (EXAMPLE, 6, 0.05)],
                         ids=["rt-mpc", "mpc", "example"])
def test_a_controller_tracks_a_forward_orbit_as_it_tracks_hover(spec, periods, at_end):
    """From the paper's perturbation of the 0.1 m/s orbit, the weighted error against the moving orbit
    (X_d moved by v T each period) falls below ``at_end`` and far below the start's, and the vehicle moved
    forward by about v T per period."""
    setup = ControlSetup(reference=FORWARD)
    start = perturbed_start(FORWARD)
    initial = replace(load_scenario(FORWARD), state0=start)
    flight = fly(make_controller(spec, setup), periods, initial)
    assert flight.status is None
    assert flight.errors[-1] < at_end and flight.errors[-1] < flight.errors[0] / 5, flight.errors
    travelled = flight.x_m[-1, 0] - flight.x_m[0, 0]
    assert travelled == pytest.approx(0.1 * periods * setup.T_s, abs=0.01)


TWO_LEGS = """path:
  - hover: 2
  - to: [0.2, 0.0, 0.0]
    speed: 0.3
  - hover: 2
  - to: [0.2, 0.0, -0.1]
    speed: 0.1
  - hover: 3
"""


def test_rt_mpc_flies_a_forward_and_a_climbing_leg_within_the_floors(tmp_path, monkeypatch):
    monkeypatch.setenv("FWUAV_ORBIT_CACHE", str(tmp_path))  # the shipped family only: nothing computed
    family = Family(compute=False)
    spec = parse_path(TWO_LEGS, "two_legs", family.T_s)
    plan = plan_path(spec, family.hover, family.T_s, family.orbit_for)
    setup = ControlSetup()
    flight = fly(make_controller("rt-mpc", setup), len(plan.references), family.hover, plan=plan)
    assert flight.status is None and len(flight.x_m) == len(plan.references) * setup.substeps_per_period + 1
    report = path_report(spec, plan, flight.x_m, setup.substeps_per_period)
    assert floor_failures(report) == [], report
    hover_ends = [s["position_error_m"] for s in report["segments"] if s["kind"] == "hover"]
    legs = [s["max_cross_track_m"] for s in report["segments"] if s["kind"] == "to"]
    assert max(hover_ends) <= FLOOR_HOVER_END_M and max(legs) <= FLOOR_CROSS_TRACK_M
