"""The reference rows every tracking error is measured against, pinned (issue #31).

reference_rows(orbit, S) is X_d at the S substeps of one period: here against one period integrated
at S substeps in one call, against the 100-substep rows at the same times (the integrator's step
error apart), and against the orbit's own initial state at row 0.
"""
from __future__ import annotations

import numpy as np

from fwuav_sim.model.simulate import simulate
from fwuav_sim.scenario import load_scenario
from fwuav_sim.tracking import reference_rows


def test_the_reference_rows_are_one_period_at_the_given_substeps():
    orbit = load_scenario("hover_abdomen")
    rows = reference_rows(orbit, 50)
    assert rows.shape == (50, 18)
    tr = simulate(orbit.model, orbit.kinematics, orbit.state0, 1, 50)
    assert np.array_equal(rows, tr.states_at(np.arange(50)).to_vector())  # t = k T / 50, k = 0..49
    assert np.array_equal(rows[0], orbit.state0.to_vector()[0])
    # the same times at 100 substeps: the step error of h = T/50 against T/100 is 0.018 rad/s at most on
    # Omega (measured), 2e-3 elsewhere; half a period off would be 14
    fine = reference_rows(orbit, 100)[::2]
    assert np.abs(rows - fine).max() <= 0.02 and np.abs(rows - fine)[:, :15].max() <= 2e-3
