"""Issue #11's accuracy floors, in closed loop with the simulator's session (no ROS): from the
paper's initial state on the paper variant the default controller (boundaries weighting, docs/model.md
§8.2) brings the weighted error to <= 0.023 at 3T (the published run: 0.0231) and <= 0.015 at 6T,
also with the integrator refined (twice the substeps for the simulator and the prediction alike) and
with another seed of the multistart. The paper's own weighting, flown the same way, stays above
0.023 at 3T (docs/model.md §8.2 says why: it spends the horizon on the knots inside the periods)."""
from __future__ import annotations

import pytest

from fwuav_mpc.studies.bench import closed_loop
from fwuav_mpc.control.solver import SolverOptions
from fwuav_mpc.control.problem import problem_from

FLOOR_3T, FLOOR_6T = 0.023, 0.015


@pytest.mark.parametrize("substeps, seed", [(100, 0), (200, 0), (100, 1)])
def test_default_controller_reaches_the_floors(orbit, substeps, seed):
    problem = problem_from(orbit, substeps_per_period=substeps)
    run = closed_loop(problem, SolverOptions(seed=seed), 6)
    e = run["errors"]
    assert e[0] == pytest.approx(0.107, abs=5e-4)
    assert e[3] <= FLOOR_3T and e[6] <= FLOOR_6T, e
    assert all(s["jacobians"] <= 2 * (1 + SolverOptions().extra_starts) for s in run["solves"])


def test_paper_weighting_flown_the_same_way_stays_above_the_published_3T(orbit):
    run = closed_loop(problem_from(orbit, weighting="paper"), SolverOptions(), 3)
    e = run["errors"]
    assert e[3] < e[0] and e[3] > FLOOR_3T, e
