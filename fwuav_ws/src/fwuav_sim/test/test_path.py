"""Paths (docs/maneuvers.md): a path file refused in one line naming the entry, the leg's speed profile
(travel within half a ramp step's period of the leg, steps no larger than the ramp), the plan's reference
track (each period starts where the one before ends: origin + v T), the cross-track distance against
plane geometry, and the report of a flight that follows the track exactly."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.path import (FLOOR_HOVER_END_M, Hover, Leg, PathError, cross_track_m, floor_failures, leg_speeds,
                            parse_path, path_report, plan_path)

T = 1.0 / 11.7575  # the hover orbit's period [s]
GOOD = "path:\n  - hover: 3\n  - to: [1.0, 0.0, -0.3]\n    speed: 0.5\n  - hover: 5\n"


def test_the_issues_path_parses_into_its_segments():
    spec = parse_path(GOOD, "p.yaml", T)
    assert spec.segments == (Hover(3), Leg((1.0, 0.0, -0.3), 0.5), Hover(5))
    assert [p.tolist() for p in spec.points()] == [[0, 0, 0], [1.0, 0.0, -0.3], [1.0, 0.0, -0.3]]


@pytest.mark.parametrize("text, says", [
    ("path: []", "non-empty list"),
    ("nothing: 1", "expected one key, path"),
    ("path: [{hover: 0}]", "path[0].hover"),
    ("path: [{hover: 2.5}]", "path[0].hover"),
    ("path: [{hover: 2}, {to: [1, 0], speed: 0.5}]", "path[1].to"),
    ("path: [{to: [1, 0, .nan], speed: 0.5}]", "path[0].to"),
    ("path: [{to: [1, 0, 0], speed: 0}]", "path[0].speed"),
    ("path: [{to: [1, 0, 0], speed: 2.0}]", "path[0].speed"),
    ("path: [{to: [1, 0, 0]}]", "path[0]: expected hover"),
    ("path: [{to: [1, 0.2, 0], speed: 0.5}]", "x-z plane"),
    ("path: [{to: [-1, 0, 0], speed: 0.5}]", "backward"),
    ("path: [{to: [0.1, 0, -1], speed: 0.5}]", "vertical speed"),
    ("path: [{to: [150, 0, 0], speed: 0.5}]", "path envelope"),
    ("path: [{to: [0.01, 0, 0], speed: 0.5}]", "shorter than one period of travel"),
    ("path: [{to: [0.5, 0, 0], speed: 0.5}, {to: [0.5, 0, 0], speed: 0.5}]", "path[1].to: the leg starts there"),
])
def test_a_bad_path_is_refused_in_one_line_naming_the_entry(text, says):
    with pytest.raises(PathError) as exc:
        parse_path(text, "p.yaml", T)
    assert says in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("dwell", [(1, 1), (2, 4), (3, 1)])
@pytest.mark.parametrize("length, speed", [(0.3, 0.3), (1.0, 0.5), (0.05, 0.5), (2.0, 1.0), (0.031, 0.2)])
def test_a_legs_speeds_ramp_up_and_down_and_travel_its_length(length, speed, dwell):
    ramp = 0.05
    u = np.array(leg_speeds(length, speed, ramp, T, dwell))
    assert u.max() <= speed + 1e-12 and u.min() > 0
    assert abs(u.sum() * T - length) <= ramp * T / 2 + 1e-12
    steps = np.abs(np.diff(np.concatenate([[0.0], u, [0.0]])))
    assert steps.max() <= ramp + 1e-9, u


def test_the_plan_is_a_continuous_reference_track():
    """Each period's reference starts where the one before ends (origin + v T); a hover segment holds
    its point; the leg's track ends within half a ramp step's travel of its end point."""
    spec = parse_path(GOOD, "p.yaml", T)
    plan = plan_path(spec, "hover", T, lambda v: f"orbit{np.round(v, 6).tolist()}")
    refs = plan.references
    assert [r.segment for r in refs[:3]] == [0, 0, 0] and all(r.orbit == "hover" for r in refs[:3])
    leg = [r for r in refs if r.segment == 1]
    for a, b in zip(leg, leg[1:]):
        assert np.allclose(b.origin_m, a.origin_m + np.asarray(a.velocity_mps) * T, atol=1e-12)
    end = leg[-1].origin_m + np.asarray(leg[-1].velocity_mps) * T
    assert np.linalg.norm(end - [1.0, 0.0, -0.3]) <= 0.05 * T / 2 + 1e-12
    d = np.array([1.0, 0.0, -0.3]) / np.linalg.norm([1.0, 0.0, -0.3])
    assert all(np.allclose(np.asarray(r.velocity_mps) / np.linalg.norm(r.velocity_mps), d) for r in leg)
    assert all(np.allclose(r.origin_m, [1.0, 0.0, -0.3]) for r in refs if r.segment == 2)
    assert plan.at(len(refs) + 10).orbit == "hover" and np.allclose(plan.at(len(refs)).origin_m, plan.end_m)
    moved = plan.shifted(np.array([0.2, 0.0, 0.0]), 4)
    assert len(moved.references) == len(refs) + 4 and np.allclose(moved.at(4).origin_m, [0.2, 0.0, 0.0])
    kept = plan.shifted(np.array([0.2, 0.0, 0.0]), 6, before=plan.at)  # periods 0-5 were commanded already
    assert kept.references[:6] == refs[:6] and np.allclose(kept.at(6).origin_m, [0.2, 0.0, 0.0])


def test_a_missing_orbit_is_refused_naming_the_leg():
    def none(v):
        raise PathError(f"no orbit of mean velocity {list(v)}")

    with pytest.raises(PathError, match=r"path\[1\]: no orbit"):
        plan_path(parse_path(GOOD, "p.yaml", T), "hover", T, none)


def test_cross_track_is_the_distance_from_the_line():
    a, b = np.zeros(3), np.array([3.0, 0.0, -4.0])  # the line along (0.6, 0, -0.8)
    n = np.array([0.8, 0.0, 0.6])  # normal to it in the plane
    x = np.array([a + 0.5 * b + 0.02 * n, a + 2.0 * b - 0.07 * n, a + 0.3 * np.array([0, 1.0, 0])])
    assert cross_track_m(x, a, b) == pytest.approx([0.02, 0.07, 0.3])


def test_a_flight_on_the_reference_track_meets_the_floors_and_one_off_it_does_not():
    spec = parse_path(GOOD, "p.yaml", T)
    plan = plan_path(spec, "hover", T, lambda v: "orbit")
    S = 10
    track = np.concatenate([np.linspace(r.origin_m, r.origin_m + np.asarray(r.velocity_mps) * T, S, endpoint=False)
                            for r in plan.references] + [plan.end_m[None]])
    report = path_report(spec, plan, track, S)
    assert [s["kind"] for s in report["segments"]] == ["hover", "to", "hover"]
    assert report["segments"][1]["max_cross_track_m"] < 1e-12
    assert report["segments"][2]["position_error_m"] < 1e-12 and report["final_position_error_m"] < 1e-12
    assert floor_failures(report) == []
    off = track.copy()
    off[-1] += [0.0, 0.0, 2 * FLOOR_HOVER_END_M]
    assert "path[2]: hover end" in floor_failures(path_report(spec, plan, off, S))[0]
    short = path_report(spec, plan, track[: 5 * S], S)
    assert short["segments"][2]["position_error_m"] is None and "not reached" in floor_failures(short)[-1]
