"""Orbits of a commanded mean velocity (docs/maneuvers.md): one found from hover in the suite within a
work budget and checked by flying it (x(T) - x(0) = v T at the problem's and at twice its substeps), its
Floquet multipliers (three neutral translations), the shipped family (every orbit flaps at hover's
frequency and is periodic up to its displacement when flown finer)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario
from fwuav_sim.studies.family import FAMILY_DIR, Family
from fwuav_sim.studies.hover import HoverProblem, unpack, vector_from
from fwuav_sim.studies.orbits import Continuation, continuation, floquet_multipliers, orbit_record

HOVER = "hover_abdomen"


def displacement_defect(kin, s0, model, v_mps, substeps: int) -> tuple[float, float]:
    """|x(T) - x(0) - v T| [m] and |x_dot(T) - x_dot(0)| [m/s] of one period flown at ``substeps``."""
    tr = simulate(model, kin, s0, 1, substeps)
    T = float(kin.T)
    dx = tr.x[0, -1] - tr.x[0, 0] - np.asarray(v_mps) * T
    return float(np.linalg.norm(dx)), float(np.linalg.norm(tr.x_dot[0, -1] - tr.x_dot[0, 0]))


def test_an_orbit_of_5_cm_per_s_is_found_from_hover_within_a_budget():
    """Continuation from the shipped hover orbit to 0.05 m/s forward (frequency held at hover's), at most
    300 SQP iterations: the orbit flies x(T) - x(0) = v T, also at twice the substeps, and its Floquet
    multipliers hold three of 1 (a translation of the start translates the flight)."""
    hover = load_scenario(HOVER)
    base = HoverProblem(abdomen="varying", fixed={"f": float(hover.kinematics.f)})
    v = (0.05, 0.0, 0.0)
    steps = continuation(base, vector_from(base, hover), (0.0, 0.0, 0.0), v,
                         Continuation(step=0.05, min_step=0.05, max_iterations=300, trust=0.1))
    assert steps and steps[-1].genuine and np.allclose(steps[-1].velocity_mps, v), [s.velocity_mps for s in steps]
    problem = replace(base, velocity_mps=v)
    r = steps[-1].result
    kin, s0 = unpack(problem, r.v[None])
    assert float(kin.f) == pytest.approx(float(hover.kinematics.f), rel=1e-12)
    for S, tol_x, tol_v in ((problem.substeps_per_period, 1e-7, 1e-5), (2 * problem.substeps_per_period, 2e-5, 1e-3)):
        dx, dv = displacement_defect(kin, s0, problem.model, v, S)
        assert dx < tol_x and dv < tol_v, (S, dx, dv)
    lam = floquet_multipliers(problem, r.v)
    assert np.sum(np.abs(lam - 1.0) < 1e-5) >= 3, lam
    record = orbit_record(problem, r)
    assert record["displacement_per_period_m"] == pytest.approx(list(np.asarray(v) * float(kin.T)))


def shipped_family() -> list:
    return sorted(FAMILY_DIR.glob("*.yaml"))


@pytest.mark.parametrize("path", shipped_family(), ids=lambda p: p.stem)
def test_every_shipped_family_orbit_flies_its_displacement_when_flown_finer(path):
    """Each orbit of scenarios/family/ flaps at the hover orbit's frequency (a path switches between them
    period by period) and, flown at 2x its substeps, moves by its v T within the refinement check's limits."""
    sc, hover = load_scenario(str(path)), load_scenario(HOVER)
    assert float(sc.kinematics.T) == float(hover.kinematics.T)
    v = sc.mean_velocity
    assert np.any(v)
    dx, dv = displacement_defect(sc.kinematics, sc.state0, sc.model, v, 2 * sc.substeps_per_period)
    assert dx < 2e-5 and dv < 1e-3, (dx, dv)


def test_the_family_finds_shipped_orbits_by_velocity_and_hover_at_zero(tmp_path, monkeypatch):
    monkeypatch.setenv("FWUAV_ORBIT_CACHE", str(tmp_path))
    fam = Family(compute=False)
    assert fam.orbit_for((0.0, 0.0, 0.0)) == HOVER
    for path in shipped_family():
        v = tuple(load_scenario(str(path)).mean_velocity)
        assert fam.orbit_for(v) == f"family/{path.stem}"
    with pytest.raises(ValueError, match="no orbit of mean velocity"):
        fam.orbit_for((0.0123, 0.0, 0.0))


def test_an_installed_workspace_finds_the_shipped_family_in_share(tmp_path, monkeypatch):
    """Without a source tree's scenarios/family/ (a colcon install without --symlink-install), the family is
    share/fwuav_sim/scenarios/family/, and its orbits keep their shipped names (family/<stem>)."""
    import shutil

    from fwuav_sim import scenario
    from fwuav_sim.studies import family

    share = tmp_path / "share" / "scenarios"
    shutil.copytree(FAMILY_DIR, share / "family")
    monkeypatch.setattr(family, "FAMILY_DIR", tmp_path / "no_source_tree")
    monkeypatch.setattr(scenario, "_installed_candidates", lambda name: [share / name, share / f"{name}.yaml"])
    monkeypatch.setenv("FWUAV_ORBIT_CACHE", str(tmp_path / "cache"))
    fam = Family(compute=False)
    assert fam.shipped == share / "family"
    assert fam.orbit_for((0.5, 0.0, 0.0)) == "family/orbit_paper_varying_vx+0.50_vz+0.00"
