"""The hover problem (docs/model.md §7): the objective and constraints on the Table 1 orbits, the
shipped optimized orbits (each genuine: it passes the refinement check), bounds and starts refused
by name."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.studies.hover import (CONSTRAINT_SCALES, PHI_K_MAX, Evaluation, HoverProblem, random_starts,
                                     refinement_check, vector_from)
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import SCENARIO_DIR, load_scenario

PUBLISHED = {"varying": ("hover_abdomen", 0.078708), "fixed": ("hover_no_abdomen", 0.088974)}


def J_of_flight(sc, substeps: int) -> float:
    """The hover objective of paper (24) (docs/model.md §7.2) recomputed from a scenario's own
    kinematics and initial state, one period at ``substeps``: E = 1/2 m |x_dot|^2 - m g x_3 with
    m the sum of the four bodies' masses, 1e4 times its trapezoid integral of |E| plus 1e3 times
    the total variation of E (written out here, not hover.cost_J)."""
    tr = simulate(sc.model, sc.kinematics, sc.state0, 1, substeps)
    p = sc.model.params
    m = p.m_B + p.m_R + p.m_L + p.m_A
    t, x, v = tr.t[0], tr.x[0], tr.x_dot[0]
    E = [0.5 * m * float(vk @ vk) - m * p.g * float(xk[2]) for xk, vk in zip(x, v)]
    integral = sum(0.5 * (abs(E[k]) + abs(E[k + 1])) * (t[k + 1] - t[k]) for k in range(len(E) - 1))
    variation = sum(abs(E[k + 1] - E[k]) for k in range(len(E) - 1))
    return 1e4 * integral + 1e3 * variation


@pytest.mark.parametrize("abdomen", ["varying", "fixed"])
def test_objective_and_constraints_on_table1(abdomen):
    name, J = PUBLISHED[abdomen]
    problem = HoverProblem(abdomen=abdomen)
    sc = load_scenario(name)
    ev = Evaluation(problem, vector_from(problem, sc))
    assert ev.J[0] == pytest.approx(J_of_flight(sc, problem.substeps_per_period), rel=1e-12)
    # the paper's 0.078708 / 0.088974, sampled finer than these 201 points (docs/hover-orbits.md: 3201
    # give 0.078710 / 0.088975); at 201 the measured deviation is 5.7e-4 / 3.0e-4, held to 1e-3
    assert ev.J[0] == pytest.approx(J, rel=1e-3)
    # Table 1 as published closes to 6e-7 m / 4e-5 m/s (with undulation) at 200 substeps; the 1e-5 m/s
    # floor is for the orbits this optimizer reports (test_shipped_orbits_are_periodic...)
    assert ev.residual_x_m[0] < 1e-6 and ev.residual_x_dot_mps[0] < 1e-4
    assert np.all(ev.c_in[0] >= 0.0)
    assert problem.n == (20 if abdomen == "varying" else 18)


@pytest.mark.parametrize("name, variant, abdomen, J_max", [
    ("orbit_paper_varying", "paper", "varying", 0.0787),
    ("orbit_paper_fixed", "paper", "fixed", 0.0890),
    ("orbit_consistent_varying", "consistent", "varying", None),
    ("orbit_consistent_fixed", "consistent", "fixed", None),
])
def test_shipped_orbits_are_periodic_and_record_their_J(name, variant, abdomen, J_max):
    """Each shipped orbit, simulated afresh at its own substeps, closes after one period; its J,
    recomputed from its kinematics and initial state (J_of_flight), is the optimizer's and the
    recorded one, and the paper-model orbits beat the published J."""
    import yaml

    from fwuav_sim.scenario import resolve

    sc = load_scenario(name)
    record = yaml.safe_load(resolve(name).read_text())["orbit"]
    assert sc.model.aero.variant == variant and record["abdomen"] == abdomen
    tr = simulate(sc.model, sc.kinematics, sc.state0, 1, sc.substeps_per_period)
    assert np.linalg.norm(tr.x[0, -1] - tr.x[0, 0]) < 1e-6
    assert np.linalg.norm(tr.x_dot[0, -1] - tr.x_dot[0, 0]) < 1e-5
    problem = HoverProblem(variant=variant, abdomen=abdomen)
    ev = Evaluation(problem, vector_from(problem, sc))
    J = J_of_flight(sc, problem.substeps_per_period)
    assert ev.J[0] == pytest.approx(J, rel=1e-12)
    assert record["J"] == pytest.approx(J, rel=1e-9)  # the file says what the orbit does
    if J_max is not None:
        assert J <= J_max


SHIPPED_ORBITS = sorted(p.stem for p in SCENARIO_DIR.glob("orbit_*.yaml"))


def test_the_orbit_files_are_found():
    assert len(SHIPPED_ORBITS) >= 4 and "orbit_paper_fixed" in SHIPPED_ORBITS


@pytest.mark.parametrize("name", SHIPPED_ORBITS)
def test_every_shipped_orbit_passes_the_refinement_check(name):
    """Flown one period at its own substeps and at 2x and 4x as many, each shipped orbit closes
    (|dx| <= 2e-5 m, |dx_dot| <= 1e-3 m/s, |dOmega| <= 0.03 rad/s) and its J changes by < 0.5 %;
    its phi_K is inside the optimizer's bound; the file records the same check."""
    import yaml

    from fwuav_sim.scenario import resolve

    sc = load_scenario(name)
    r = refinement_check(sc.model, sc.kinematics, sc.state0, sc.substeps_per_period)
    assert r.substeps == tuple(sc.substeps_per_period * k for k in (1, 2, 4))
    assert r.passed, r.describe()
    assert float(sc.kinematics.right.phi_K) <= PHI_K_MAX
    record = yaml.safe_load(resolve(name).read_text())["orbit"]
    J = [J_of_flight(sc, n) for n in r.substeps]
    np.testing.assert_allclose(r.J, J, rtol=1e-12)
    if "refinement" in record:
        assert record["refinement"]["passed"]
        np.testing.assert_allclose(record["refinement"]["J"], J, rtol=1e-9)


def test_the_refinement_check_refuses_an_unresolved_flight():
    """Table 1 at 25 substeps: it closes only as well as 25 steps allow, so the check fails."""
    sc = load_scenario("hover_abdomen")
    assert not refinement_check(sc.model, sc.kinematics, sc.state0, 25).passed
    assert refinement_check(sc.model, sc.kinematics, sc.state0, 200).passed


def test_the_optimizer_keeps_phi_K_below_one():
    problem = HoverProblem(abdomen="fixed")
    i = problem.names.index("phi_K")
    assert problem.ub[i] == PHI_K_MAX < 1.0
    v = vector_from(problem, load_scenario("hover_no_abdomen"))
    v[i] = 0.99
    with pytest.raises(ParameterError, match=r"phi_K: start value 0.99 is outside its bounds \[0.001, 0.95\]"):
        problem.check_start(v)


def test_undulation_lowers_J_on_the_shipped_orbits():
    from fwuav_sim.studies.sensitivity import hover_cost

    assert hover_cost(load_scenario("orbit_paper_varying")) < hover_cost(load_scenario("orbit_paper_fixed"))


@pytest.mark.parametrize("lower, upper, message", [
    ({"phi_m": 1.0}, {"phi_m": 0.5}, "phi_m: infeasible bounds [1, 0.5]"),
    ({"f": 12.0}, {}, "f: infeasible bounds"),
    ({"nope": 1.0}, {}, "nope: not a decision variable"),
])
def test_infeasible_bounds_are_refused_by_name(lower, upper, message):
    with pytest.raises(ParameterError, match=message.replace("[", r"\[")):
        HoverProblem(lower=lower, upper=upper)


def test_start_outside_the_bounds_is_refused_by_name():
    problem = HoverProblem()
    v = vector_from(problem, load_scenario("hover_abdomen"))
    v[problem.names.index("theta_B")] = 1.2
    with pytest.raises(ParameterError, match=r"theta_B: start value 1.2 is outside its bounds \[0, 0.785398\]"):
        problem.check_start(v)


def test_random_starts_respect_bounds_and_inequalities():
    problem = HoverProblem()
    V = random_starts(problem, 64, seed=3)
    assert np.all(V >= problem.lb) and np.all(V <= problem.ub)
    ev = Evaluation(problem, V[:8])
    assert np.all(ev.c_in >= -1e-12)
    np.testing.assert_array_equal(random_starts(problem, 64, seed=3), V)  # the seed repeats the run


def test_constraint_scaling_is_the_published_one():
    assert list(CONSTRAINT_SCALES) == [1.0, 1.0, 1e-2, 1e-1, 1e-1, 1e-3, 1.0]


def test_polish_from_a_start_outside_the_bounds_is_refused(tmp_path, capsys):

    import yaml

    from fwuav_sim.scenario import resolve
    from fwuav_sim.verb import hover as hover_verb
    from fwuav_sim.verb import parse

    doc = yaml.safe_load(resolve("hover_abdomen").read_text())
    doc["initial_state"]["Omega"] = [0.0, -7.0, 0.0]
    path = tmp_path / "outside.yaml"
    path.write_text(yaml.safe_dump(doc))
    args = parse(hover_verb, ["--polish", str(path), "--workers", "1", "--polish-top", "0", "--time-limit", "1",
                              "--max-iterations", "1", "--screen", "0", "-o", str(tmp_path / "o.yaml")])
    assert hover_verb.main(args) == 2
    assert "Omega_2: start value -7 is outside its bounds [-5, 5]" in capsys.readouterr().err
    assert not (tmp_path / "o.yaml").exists()


def test_lateral_velocity_is_not_an_orbit():
    """x_dot_2(0) != 0 breaks the lateral symmetry: the equality refuses it, and the full
    residuals (roll and yaw rates) show the flight is not periodic."""
    problem = HoverProblem()
    v = vector_from(problem, load_scenario("hover_abdomen"))
    v[problem.names.index("x_dot_2")] = 0.1
    ev = Evaluation(problem, v)
    assert ev.c_eq[0, -1] == pytest.approx(0.1)
    assert not ev.is_orbit(1e-7)[0]


def test_polish_writes_the_refinement_check_it_decided_by(tmp_path, capsys):
    """--polish from the shipped fixed-abdomen orbit (already optimal): the written orbit records the
    refinement check, passed, at 200 / 400 / 800 substeps, and its phi_K is inside the bound."""
    import yaml

    from fwuav_sim.verb import hover as hover_verb
    from fwuav_sim.verb import parse

    out = tmp_path / "o.yaml"
    args = parse(hover_verb, ["--variant", "paper", "--abdomen", "fixed", "--polish", "orbit_paper_fixed",
                              "--max-iterations", "2", "-o", str(out)])
    assert hover_verb.main(args) == 0
    assert "refinement check passes" in capsys.readouterr().out
    doc = yaml.safe_load(out.read_text())
    assert doc["orbit"]["refinement"]["passed"] and doc["orbit"]["refinement"]["substeps"] == [200, 400, 800]
    assert doc["kinematics"]["right"]["phi_K"] <= PHI_K_MAX
    sc = load_scenario(out)
    assert refinement_check(sc.model, sc.kinematics, sc.state0, 200).passed


# --- the multistart's budget, abandonment and verdict (issue #17; docs/model.md §7) ---

@pytest.mark.parametrize("history, stalls", [
    ([1.3, 1.25] + [1.25] * 20, True),  # merit flat for the patience window: abandoned
    ([2.0, 1.5] + [1.5 * 0.97 ** k for k in range(1, 21)], False),  # 3 % per iteration: kept
    ([0.9 * 0.99 ** k for k in range(25)], True),  # progressing, but above the hopeless merit after 25
    ([0.9 * 0.99 ** k for k in range(24)], False),  # ... not yet after 24
    ([0.08] + [0.0799] * 21, True),  # nearly converged (0.1 % in 20 iterations): stops, left to the polish
])
def test_abandonment_stops_a_stalled_merit_and_keeps_a_progressing_one(history, stalls):
    from fwuav_sim.studies.hover import Abandonment

    rule = Abandonment(patience=20, min_progress=0.01, hopeless_after=25, hopeless_merit=0.5)
    assert (rule.stalled(history) is not None) == stalls


@pytest.mark.parametrize("abandon, abandoned", [(True, True), (False, False)])
def test_solve_start_abandons_by_merit_counted_in_iterations(abandon, abandoned):
    """A rule that no merit can satisfy stops the SQP run after its patience (2 iterations); without
    the rule the same start runs to its iteration limit (4)."""
    from fwuav_sim.studies.hover import Abandonment, solve_start

    problem = HoverProblem(abdomen="fixed")
    v = vector_from(problem, load_scenario("hover_no_abdomen"))
    rule = Abandonment(patience=1, min_progress=1.0, hopeless_after=99, hopeless_merit=1e9) if abandon else None
    r = solve_start(problem, v, max_iterations=4, abandon=rule)
    assert r.abandoned == abandoned and r.message.startswith("abandoned") == abandoned
    assert r.iterations == (2 if abandon else 4) and len(r.merit_history) == r.iterations


def _result(index, J, violation, orbit=False):
    from fwuav_sim.studies.hover import StartResult

    return StartResult(index, np.zeros(18), J, violation, 0.0, 0.0, orbit, 10, 1.0, False, "test")


def test_polish_candidates_are_the_lowest_J_nearly_feasible_results():
    from fwuav_sim.studies.multistart import polish_candidates

    results = [_result(0, 0.05, 2e-3), _result(1, 0.09, 1e-9, orbit=True), _result(2, 0.07, 5e-4),
               _result(3, 0.06, 1e-6), _result(4, 1e3, 1e-9)]
    assert [r.start_index for r in polish_candidates(results, 2)] == [3, 2]
    assert [r.start_index for r in polish_candidates(results, 9)] == [3, 2, 1]


def test_the_time_limit_never_drops_the_polish_of_a_nearly_feasible_candidate(capsys):
    """A safety net that has already passed (1 ms) when the first start finishes: no further start is
    submitted, but the nearly feasible result (the shipped fixed-abdomen orbit, one SQP iteration)
    is still polished, and the overrun is reported."""
    from concurrent.futures import ThreadPoolExecutor

    from fwuav_sim.studies.multistart import SearchBudget, multistart

    problem = HoverProblem(abdomen="fixed")
    v = vector_from(problem, load_scenario("orbit_paper_fixed"))
    starts = np.vstack([v, v, v, v])
    budget = SearchBudget(max_iterations=1, abandon=None, polish_top=1, polish_iterations=2, time_limit_s=1e-3)
    with ThreadPoolExecutor(2) as pool:  # 2 workers: the first 2 starts run, the other 2 are not submitted
        out = multistart(problem, starts, 2, budget, pool=pool)
    assert out.cut and len(out.results) == 2 and out.skipped_starts == 2
    assert all(r.nearly_feasible for r in out.results)
    assert len(out.polished) == 1 and out.polished[0].message.startswith("polished")
    assert out.polished[0].iterations >= 1 and out.overrun_s > 0
    assert f"polish of start {out.polished[0].start_index}:" in capsys.readouterr().err


@pytest.mark.parametrize("passes", [True, False])
def test_found_is_decided_by_the_refinement_check(monkeypatch, passes):
    """The same periodic result counts as found (StartResult.orbit, the progress line) only when
    refinement_check passes."""
    from fwuav_sim.studies import hover
    from fwuav_sim.studies.multistart import _found

    real = hover.refinement_check

    def check(model, kin, s0, substeps, velocity_mps=(0.0, 0.0, 0.0)):
        r = real(model, kin, s0, substeps, velocity_mps)
        return r if passes else hover.Refinement(r.substeps, r.x_m, r.x_dot_mps, (1.0,) * 3, r.J)

    monkeypatch.setattr(hover, "refinement_check", check)
    problem = HoverProblem(abdomen="fixed")
    r = hover.solve_start(problem, vector_from(problem, load_scenario("orbit_paper_fixed")), max_iterations=1)
    assert r.refinement is not None and r.refinement.passed == passes
    assert r.orbit == passes
    assert _found([r]).startswith("found 1 genuine") == passes


def test_a_search_that_finds_nothing_genuine_exits_non_zero(tmp_path, capsys):
    from fwuav_sim.verb import hover as hover_verb
    from fwuav_sim.verb import parse

    out = tmp_path / "o.yaml"
    args = parse(hover_verb, ["--starts", "1", "--max-iterations", "1", "--screen", "0", "--workers", "1",
                              "--polish-top", "0", "-o", str(out)])
    assert hover_verb.main(args) == 1
    assert "NOT FOUND: no run converged to a genuine orbit" in capsys.readouterr().err
    assert not out.exists()
