"""The wind study's arithmetic (studies/wind.py; docs/wind.md): the changed winds, the recovery count, the
floor, the tables; and one hold of the issue's floor, flown (a 0.5 m/s headwind: within 5 cm)."""
from __future__ import annotations

import math

import numpy as np

from fwuav_sim.scenario import load_wind
from fwuav_mpc.studies import wind as W


def test_a_scaled_or_in_plane_wind_is_its_spec_changed_as_named():
    gust = W.wind_of(W.WindCase("gust", "side", "wind/gust_side_0.5", scale=0.5))
    assert gust.gusts[0].amplitude_mps == 0.25 and gust.gusts[0].direction == (0.0, 1.0, 0.0)
    flat = W.wind_of(W.WindCase("gust", "side", "wind/gust_side_0.5", plane=True))
    assert flat.calm  # a side gust has nothing in the plane
    turb = W.wind_of(W.WindCase("turbulence", "t", "wind/turbulence_light", plane=True, scale=2.0))
    want = np.asarray(load_wind("wind/turbulence_light").turbulence.sigma_mps) * [2.0, 0.0, 2.0]
    np.testing.assert_array_equal(turb.turbulence.sigma_mps, want)
    assert W.wind_of(W.WindCase("hold", "h", "-0.5,0.25,0", plane=True)).steady_mps == (-0.5, 0.0, 0.0)


def test_recovery_counts_the_periods_until_the_error_stays_below_the_tolerance():
    e = [0.0, 0.0, 0.8, 0.3, 0.04, 0.06, 0.03, 0.02]
    assert W._recovery(e, 1) == 5  # 0.04 at 4 is followed by 0.06: from 6 on it stays below
    assert W._recovery(e[:6], 1) is None
    assert W._recovery([0.0, 0.01], 0) == 0


def _hold(label, end, worst, solve=0.05, status=None):
    return {"kind": "hold", "label": label, "start": "perturbed", "status": status, "position_error_end_m": end,
            "position_error_max_from_half_m": worst, "solve_time_median_s": solve}


def test_the_floor_is_5_cm_at_0_5_m_s_head_and_tail():
    assert W.floor_failures([_hold("head 0.5 m/s", 0.01, 0.02), _hold("tail 0.5 m/s", 0.0, 0.049)]) == []
    assert W.floor_failures([_hold("head 1 m/s", None, None, status="diverged")]) == []  # a goal, not the floor
    assert W.floor_failures([_hold("tail 0.5 m/s", 0.0, 0.0, solve=0.09)]) == []  # wall time: measured, not judged
    fails = W.floor_failures([_hold("head 0.5 m/s", 0.01, 0.051), _hold("tail 0.5 m/s", None, None, status="x")])
    assert [f.split(":")[0] for f in fails] == ["head 0.5 m/s", "tail 0.5 m/s"]
    assert "5.10 cm > 5 cm" in fails[0] and "did not end" in fails[1]


def test_a_0_5_m_s_headwind_is_held_within_the_floor():
    case = next(c for c in W.cases(quick=True) if c.label == "head 0.5 m/s" and c.kind == "hold")
    row = W.fly_case(case)
    assert row["status"] is None and row["held_orbit"] == "family/orbit_paper_varying_vx+0.50_vz+0.00"
    assert row["position_error_end_m"] <= W.HOLD_FLOOR_M and row["position_error_max_from_half_m"] <= W.HOLD_FLOOR_M
    assert not math.isnan(row["errors"][-1]) and row["errors"][-1] < 0.05
    assert "| head 0.5 m/s (-0.5,0,0) | perturbed | orbit_paper_varying_vx+0.50_vz+0.00 |" in W.tables([row])
    assert "gust" not in W.tables([row]) and "turbulence" not in W.tables([row])  # no table without rows
