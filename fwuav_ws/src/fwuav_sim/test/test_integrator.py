"""The Crouch-Grossman tableau and the observed order of the integrator (§6)."""
from __future__ import annotations

import numpy as np

from fwuav_sim.model.integrator import CG4, step
from fwuav_sim.model.lie import expm_so3, hat
from fwuav_sim.model.state import make_model
from fwuav_sim.model.simulate import simulate


def test_tableau_invariants():
    assert np.allclose(np.triu(CG4.a), 0.0)  # explicit
    np.testing.assert_allclose(CG4.a.sum(axis=1), CG4.c, atol=1e-15)  # c_i = sum_j a_ij
    np.testing.assert_allclose(CG4.b.sum(), 1.0, atol=1e-15)
    # classical order conditions up to 4 (necessary for the CG method)
    b, c, a = CG4.b, CG4.c, CG4.a
    for lhs, rhs in [(b @ c, 1 / 2), (b @ c**2, 1 / 3), (b @ a @ c, 1 / 6), (b @ c**3, 1 / 4),
                     (b @ (c * (a @ c)), 1 / 8), (b @ a @ c**2, 1 / 12), (b @ a @ a @ c, 1 / 24)]:
        assert abs(lhs - rhs) < 1e-14


def _rigid_body_error(n: int) -> float:
    """Free rigid body (Euler's equations) over 1 s against a 4096-step reference."""
    J = np.diag([1.0, 2.0, 3.0])

    def fun(t, y, Rs):
        w = y[:, 0:3]
        dw = np.linalg.solve(J, -np.cross(w, w @ J.T).T).T
        return dw, w[:, None]

    def run(steps):
        y, Rs = np.array([[1.0, 0.3, -2.0]]), np.eye(3)[None, None]
        h = np.array([1.0 / steps])
        for k in range(steps):
            y, Rs = step(fun, np.array([k / steps]), y, Rs, h)
        return Rs[0, 0]

    return np.linalg.norm(run(n) - run(4096))


def test_observed_order_on_rigid_body():
    e1, e2 = _rigid_body_error(32), _rigid_body_error(64)
    assert 14.0 < e1 / e2 < 18.5, f"ratio {e1 / e2:.2f}"


def _one_period_errors(model, sc, steps=(100, 200), ref_steps=1600):
    def end_state(n):
        return simulate(model, sc.kinematics, sc.state0, 1, n).state_at(-1).to_vector()[0]

    ref = end_state(ref_steps)
    return [np.linalg.norm(end_state(n) - ref) for n in steps]


def test_observed_order_on_flight_model(hover_abdomen):
    """Halving the step divides the one-period error by about 16: the flight model (Lie-group
    dynamics, gravity, prescribed wing and abdomen motion) with aerodynamics off, where the vector
    field is smooth."""
    e1, e2 = _one_period_errors(make_model("paper", aero_enabled=False), hover_abdomen)
    assert 14.0 < e1 / e2 < 18.5, f"ratio {e1 / e2:.2f}"


def test_quasi_steady_lift_is_discontinuous():
    """Why the order test runs with aerodynamics off: the quasi-steady lift of docs/model.md §4 jumps
    where U_1 U_3 changes sign (C_L(0) and C_L(90 deg) are not zero), so with the aerodynamics on
    the global order drops below 4 whatever the integrator (docs/flight-model.md, 'Integrator order')."""
    from fwuav_sim.model.aerodynamics import lift_coefficient

    assert abs(lift_coefficient(np.array(0.0))) > 0.02
    assert abs(lift_coefficient(np.array(np.pi / 2))) > 0.05


def test_so3_advanced_by_products_of_exponentials():
    """Constant angular velocity: one step equals the exact exp(h w^), to round-off."""
    w = np.array([[0.3, -1.2, 2.0]])

    def fun(t, y, Rs):
        return np.zeros_like(y), w[:, None]

    _, Rs = step(fun, np.zeros(1), np.zeros((1, 1)), np.eye(3)[None, None], np.array([0.1]))
    np.testing.assert_allclose(Rs[0, 0], expm_so3(0.1 * w)[0], atol=1e-15)
    assert np.allclose(hat(w)[0], -hat(w)[0].T)
