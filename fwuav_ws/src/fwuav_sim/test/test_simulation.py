"""Whole-system checks of the reduced and full equations: conservation, symmetry, periodicity."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.model.dynamics import Config, J_g, f_a, f_g, f_tau, kinetic_energy
from fwuav_sim.model.kinematics import joint_motion
from fwuav_sim.model.lie import expm_so3, rotation_error
from fwuav_sim.model.state import BodyState, make_model
from fwuav_sim.model.simulate import FullState, accelerations, full_step, simulate
from fwuav_sim.model.dynamics import full_accelerations, reduced_dynamics


def _momenta(P, s: FullState):
    J = J_g(P, Config(s.x, s.R, s.Q))
    p = np.einsum("bij,bj->bi", J, s.xi)
    H = np.cross(s.x, p[:, 0:3]) + np.einsum("bij,bj->bi", s.R, p[:, 3:6])  # about the inertial origin
    return kinetic_energy(J, s.xi), p[:, 0:3], H


def test_free_articulated_system_conserves_energy_and_momentum(paper_model, rng):
    """Aerodynamics, gravity and joint torques off: energy, linear and angular momentum are
    invariants of the full 15-DOF equations (paper eq. EL)."""
    P = paper_model.params
    s = FullState(x=np.zeros((1, 3)), R=expm_so3(rng.standard_normal((1, 3))),
                  Q=expm_so3(rng.standard_normal((1, 3, 3))), xi=rng.standard_normal((1, 15)))
    E0, p0, H0 = _momenta(P, s)
    h = np.array([0.085 / 100])
    zero = lambda t, st: np.zeros((1, 15))  # noqa: E731
    for k in range(1000):  # ten flapping periods' worth of steps
        s = full_step(paper_model, np.array([k * h[0]]), s, h, zero)
    E1, p1, H1 = _momenta(P, s)
    np.testing.assert_allclose(E1, E0, rtol=1e-7)
    np.testing.assert_allclose(p1, p0, rtol=1e-9, atol=1e-12 * np.abs(p0).max())
    np.testing.assert_allclose(H1, H0, rtol=1e-7, atol=1e-7 * np.abs(H0).max())


def _full_from_reduced(model, kin, t, s: BodyState) -> FullState:
    jm = joint_motion(kin, t)
    B = s.batch
    return FullState(s.x, s.R, jm.Q, np.concatenate([s.x_dot, s.Omega, jm.Omega.reshape(B, 9)], 1))


def test_reduced_equals_full_with_reconstructed_torques_vector_field(paper_model, hover_abdomen, rng):
    """At random states, the full equations with tau from Prop. 4's torque reconstruction give the
    reduced accelerations and the prescribed joint accelerations."""
    kin = hover_abdomen.kinematics
    t = rng.uniform(0, 0.085, 4)
    s = BodyState(rng.standard_normal((4, 3)) * 0.01, expm_so3(rng.standard_normal((4, 3))),
                  rng.standard_normal((4, 3)), rng.standard_normal((4, 3)))
    red, jm = accelerations(paper_model, kin, t, s, with_torques=True)
    full = _full_from_reduced(paper_model, kin, t, s)
    g = Config(s.x, s.R, jm.Q)
    f = f_a(paper_model.params, g, red.loads) + f_g(paper_model.params, g) + f_tau(jm.Q, red.tau)
    xi_dot = full_accelerations(paper_model.params, g, full.xi, f)
    np.testing.assert_allclose(xi_dot[:, 0:3], red.x_ddot, rtol=1e-9, atol=1e-9 * np.abs(red.x_ddot).max())
    np.testing.assert_allclose(xi_dot[:, 3:6], red.Omega_dot, rtol=1e-9,
                               atol=1e-9 * np.abs(red.Omega_dot).max())
    np.testing.assert_allclose(xi_dot[:, 6:15], jm.dOmega.reshape(4, 9), rtol=1e-9,
                               atol=1e-9 * np.abs(jm.dOmega).max())


def _full_run(model, kin, state0, n):
    h = np.array([float(kin.T) / n])

    def forces(t, st: FullState):
        # Computed torque on the full state's own joints, demanding the prescribed joint
        # accelerations. (Torques computed for the prescribed joint *configuration* would leave the
        # joint subsystem open loop, and it is exponentially unstable: the wings' inertia is tiny.)
        B = st.x.shape[0]
        prescribed = joint_motion(kin, t)
        joints = prescribed._replace(Q=st.Q, Omega=st.xi[:, 6:15].reshape(B, 3, 3))
        red = reduced_dynamics(model.params, model.aero, model.quad, st.R, st.xi[:, 0:3],
                               st.xi[:, 3:6], joints, with_torques=True)
        g = Config(st.x, st.R, st.Q)
        return f_a(model.params, g, red.loads) + f_g(model.params, g) + f_tau(st.Q, red.tau)

    full = _full_from_reduced(model, kin, np.zeros(1), state0)
    for k in range(n):
        full = full_step(model, np.array([k * h[0]]), full, h, forces)
    return full


def _state_vector(x, R, x_dot, Omega):
    return BodyState(x, R, x_dot, Omega).to_vector()[0]


def _reduced_minus_full(model, sc, n: int) -> float:
    reduced = simulate(model, sc.kinematics, sc.state0, 1, n).state_at(-1).to_vector()[0]
    full = _full_run(model, sc.kinematics, sc.state0, n)
    return np.linalg.norm(_state_vector(full.x, full.R, full.xi[:, 0:3], full.xi[:, 3:6]) - reduced)


def test_reduced_and_full_trajectories_converge_together(hover_abdomen):
    """Aerodynamics off (a smooth vector field): one period of the full 15-DOF system, joints
    driven by computed torques that demand the prescribed motion, and the reduced solution are two
    4th-order discretizations of one ODE, so their difference shrinks ~16x per halving of h."""
    model = make_model("paper", aero_enabled=False)
    d1, d2 = (_reduced_minus_full(model, hover_abdomen, n) for n in (100, 200))
    assert d1 < 1e-3
    assert d1 / d2 > 12.0, f"ratio {d1 / d2:.2f}"


def test_reduced_and_full_trajectories_agree_with_aerodynamics(hover_abdomen):
    """Aerodynamics on: the full and reduced solutions differ by less than the reduced solution's
    own discretization error (against 8x finer steps)."""
    model = make_model("paper")
    sc, n = hover_abdomen, 100
    coarse = simulate(model, sc.kinematics, sc.state0, 1, n).state_at(-1).to_vector()[0]
    fine = simulate(model, sc.kinematics, sc.state0, 1, 8 * n).state_at(-1).to_vector()[0]
    assert _reduced_minus_full(model, sc, n) < np.linalg.norm(coarse - fine)


@pytest.mark.parametrize("variant", ["paper", "consistent"])
def test_symmetric_flight_stays_planar(variant, hover_abdomen):
    """Symmetric wings and a state in the x-z plane keep y, Omega_1, Omega_3 at zero."""
    model = make_model(variant)
    tr = simulate(model, hover_abdomen.kinematics, hover_abdomen.state0, 2, 100)
    assert np.abs(tr.x[..., 1]).max() < 1e-12
    assert np.abs(tr.x_dot[..., 1]).max() < 1e-12
    assert np.abs(tr.Omega[..., [0, 2]]).max() < 1e-12


@pytest.mark.parametrize("orbit", ["hover_abdomen", "hover_no_abdomen"])
def test_table1_orbits_close_after_one_period(orbit, request, paper_model):
    sc = request.getfixturevalue(orbit)
    tr = simulate(paper_model, sc.kinematics, sc.state0, 1, 100)
    s0, s1 = tr.state_at(0), tr.state_at(-1)
    assert np.linalg.norm(s1.x - s0.x) < 1e-5
    assert np.linalg.norm(s1.x_dot - s0.x_dot) < 5e-4
    assert abs(s1.Omega[0, 1] - s0.Omega[0, 1]) < 0.02


def test_consistent_variant_drifts_from_the_paper_orbit(hover_abdomen):
    """docs/model.md §4.2: on the Table 1 orbit the consistent model drifts 4.47 mm in 3 periods, and
    that drift is the model's, not the integrator's: the same at 100 and 400 substeps (measured
    within 0.06 %, held to 0.5 %). The paper model's drift is the integrator's error only (0.058 mm
    at 100 substeps, 0.014 mm at 400): below 2 % of the consistent model's at both."""
    sc = hover_abdomen
    drift = {(v, n): np.linalg.norm(simulate(make_model(v), sc.kinematics, sc.state0, 3, n).x[0, -1])
             for v in ("paper", "consistent") for n in (100, 400)}
    assert drift["consistent", 100] == pytest.approx(drift["consistent", 400], rel=5e-3)
    assert max(drift["paper", 100], drift["paper", 400]) < 0.02 * drift["consistent", 400]


def test_rotation_preserved_over_ten_periods(paper_model, hover_abdomen):
    sc = hover_abdomen
    tr = simulate(paper_model, sc.kinematics, sc.state0, 10, 100)
    assert rotation_error(tr.R).max() < 1e-12


def test_batch_equals_single_runs(paper_model, hover_abdomen, hover_no_abdomen):
    """A batch of two different orbits (different f, hence step sizes) gives each single run."""
    from fwuav_sim.model.kinematics import FlappingKinematics

    scs = [hover_abdomen, hover_no_abdomen]
    kin = FlappingKinematics.stack([s.kinematics for s in scs])
    s0 = BodyState(*(np.concatenate(parts) for parts in zip(*(s.state0 for s in scs))))
    batch = simulate(paper_model, kin, s0, 1, 50)
    for b, sc in enumerate(scs):
        single = simulate(paper_model, sc.kinematics, sc.state0, 1, 50)
        np.testing.assert_allclose(batch.x[b], single.x[0], rtol=1e-13, atol=1e-18)
        np.testing.assert_allclose(batch.Omega[b], single.Omega[0], rtol=1e-13, atol=1e-14)


def test_divergence_stops_cleanly(paper_model, hover_abdomen):
    from fwuav_sim.model.state import Envelope

    sc = hover_abdomen
    tr = simulate(paper_model, sc.kinematics, sc.state0, 1, 100, envelope=Envelope(max_rate=3.0))
    assert tr.status[0] is not None and "|Omega|" in tr.status[0] and "t = " in tr.status[0]
    n = tr.n_valid[0]
    assert 0 < n < 101
    assert np.all(np.isfinite(tr.x[0, :n])) and np.all(np.isnan(tr.x[0, n:]))
    assert np.all(np.linalg.norm(tr.Omega[0, :n], axis=1) <= 3.0)


def test_diagnostics_in_chunks_equal_diagnostics_in_one_call():
    """simulate computes the diagnostics a few thousand rows at a time (a long flight in one call would
    need ~10 kB of temporaries per row): the chunking changes no bit, for a batch of three flights, one
    of which leaves the envelope (NaN rows), and a chunk size that splits trajectories."""
    from fwuav_sim.model import simulate as sim
    from fwuav_sim.scenario import load_scenario

    sc = load_scenario("hover_abdomen")
    s0 = sc.state0
    three = BodyState(np.repeat(s0.x, 3, 0) + np.array([[0.0], [1e-3], [2e-3]]), np.repeat(s0.R, 3, 0),
                      np.repeat(s0.x_dot, 3, 0), np.repeat(s0.Omega, 3, 0) * np.array([[1.0], [3.0], [300.0]]))
    tr = sim.simulate(sc.model, sc.kinematics, three, 2, 100)
    assert tr.n_valid.min() < tr.t.shape[1] == tr.n_valid.max()  # one flight stopped early, the others did not
    whole = sim._all_diagnostics(sc.model, sc.kinematics, tr, None, chunk_rows=10**9)
    parts = sim._all_diagnostics(sc.model, sc.kinematics, tr, None, chunk_rows=77)
    assert sorted(whole) == sorted(parts) and len(whole) == 11
    for name in whole:
        np.testing.assert_array_equal(parts[name], whole[name])
    assert np.isnan(whole["E"][np.argmin(tr.n_valid), -1])


def test_divergence_messages_of_a_batch_are_each_flights_own():
    """The offending steps of a batch are re-taken in one numpy step: each stopped flight's message is the
    one it gets flown alone (two stop at different steps, one flies on)."""
    from fwuav_sim.model import simulate as sim
    from fwuav_sim.scenario import load_scenario

    sc = load_scenario("hover_abdomen")
    s0 = sc.state0
    scale = np.array([[1.0], [150.0], [300.0]])
    three = BodyState(np.repeat(s0.x, 3, 0), np.repeat(s0.R, 3, 0), np.repeat(s0.x_dot, 3, 0),
                      np.repeat(s0.Omega, 3, 0) * scale)
    batch = sim.simulate(sc.model, sc.kinematics, three, 1, 100, envelope=sc.envelope)
    assert batch.status[0] is None and batch.status[1] and batch.status[2]
    assert batch.n_valid[1] != batch.n_valid[2]
    for b in range(3):
        alone = sim.simulate(sc.model, sc.kinematics, three.index(slice(b, b + 1)), 1, 100, envelope=sc.envelope)
        assert alone.status[0] == batch.status[b]
