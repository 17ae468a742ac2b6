"""Wind (model/wind.py; docs/model.md §4.4): each kind's shape and statistics against its own
definition, the wind in the dynamics against Galilean invariance (hovering in a headwind is forward
flight through the air), the compiled kernel against the numpy reference, and every refusal."""
from __future__ import annotations

import numpy as np
import pytest

from fwuav_sim.model.dynamics import reduced_dynamics
from fwuav_sim.model.kinematics import joint_motion
from fwuav_sim.model.lie import expm_so3
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import _all_diagnostics, simulate
from fwuav_sim.model.state import BodyState, make_model
from fwuav_sim.model.wind import Gust, Turbulence, Wind
from fwuav_sim.scenario import load_scenario

REL = 1e-13  #: compiled against numpy, as test_fast.REL
LIGHT = Turbulence(sigma_mps=(0.2, 0.2, 0.1), length_m=(15.0, 15.0, 2.0), speed_mps=1.0, seed=7)


# -- the kinds ---------------------------------------------------------------------------------------

def test_gust_is_one_minus_cosine_between_onset_and_end():
    g = Gust(amplitude_mps=0.5, direction=(0.0, 0.0, -2.0), onset_s=0.1, duration_s=0.4)
    assert g.direction == (0.0, 0.0, -1.0)  # normalized
    t = np.array([0.0, 0.0999, 0.1, 0.2, 0.3, 0.5, 0.5001, 1.0])
    w = g.velocity(t)
    np.testing.assert_array_equal(w[:, :2], 0.0)
    np.testing.assert_allclose(-w[:, 2], [0, 0, 0, 0.25, 0.5, 0, 0, 0], atol=1e-15)
    # C1: the slope vanishes at both ends (finite differences just inside)
    eps = 1e-6
    for edge in (0.1, 0.5):
        inside = edge + eps if edge == 0.1 else edge - eps
        assert abs(g.velocity(np.array([inside]))[0, 2]) < 1e-9


@pytest.mark.parametrize("j, kind", [(0, "u"), (1, "v"), (2, "w")])
def test_turbulence_autocorrelation_is_drydens(j, kind):
    """The modes' autocorrelation sum a_k^2/2 cos(omega_k tau) is the Fourier pair of the Dryden spectrum:
    sigma^2 exp(-V tau / L) (u), sigma^2 (1 - V tau / (2 L)) exp(-V tau / L) (v, w)."""
    a, omega, _ = LIGHT.modes
    sigma, L, V = LIGHT.sigma_mps[j], LIGHT.length_m[j], LIGHT.speed_mps
    for tau in (0.0, 0.25 * L / V, L / V, 3.0 * L / V):
        got = float(np.sum(0.5 * a[j] ** 2 * np.cos(omega[j] * tau)))
        x = V * tau / L
        want = sigma**2 * np.exp(-x) * (1.0 if kind == "u" else 1.0 - 0.5 * x)
        assert abs(got - want) <= 0.01 * sigma**2, (tau, got, want)


def test_turbulence_time_record_has_the_intensities_and_axes():
    """Over 2000 s (130 scale lengths of u) the sample RMS of each axis is its sigma within 10 %, and the
    heading turns u: heading 90 deg puts u east."""
    t = np.arange(0.0, 2000.0, 0.05)
    w = LIGHT.velocity(t)
    rms = np.sqrt(np.mean(w**2, axis=0))
    np.testing.assert_allclose(rms, LIGHT.sigma_mps, rtol=0.1)
    east = Turbulence(LIGHT.sigma_mps, LIGHT.length_m, LIGHT.speed_mps, heading_rad=np.pi / 2, seed=7)
    np.testing.assert_allclose(east.velocity(t[:100])[:, 1], w[:100, 0], atol=1e-14)
    np.testing.assert_allclose(east.velocity(t[:100])[:, 0], -w[:100, 1], atol=1e-14)


def test_turbulence_same_seed_same_bits_other_seed_other_field():
    t = np.linspace(0.0, 3.0, 777)
    a = LIGHT.velocity(t)
    again = Turbulence(LIGHT.sigma_mps, LIGHT.length_m, LIGHT.speed_mps, seed=7).velocity(t)
    assert a.tobytes() == again.tobytes()
    other = Turbulence(LIGHT.sigma_mps, LIGHT.length_m, LIGHT.speed_mps, seed=8).velocity(t)
    assert np.abs(a - other).max() > 0.05


def test_wind_is_the_sum_of_its_kinds():
    g = Gust(0.5, (1.0, 0.0, 0.0), 0.0, 1.0)
    w = Wind(steady_mps=(0.1, -0.2, 0.3), gusts=(g, g), turbulence=LIGHT)
    t = np.linspace(0.0, 1.0, 11)
    np.testing.assert_allclose(w.velocity(t), np.array([0.1, -0.2, 0.3]) + 2 * g.velocity(t) + LIGHT.velocity(t),
                               rtol=0, atol=1e-15)
    assert Wind().calm and Wind(gusts=(Gust(0.0, (1, 0, 0), 0, 1),)).calm and not w.calm


@pytest.mark.parametrize("make, field", [
    (lambda: Wind(steady_mps=(0.0, np.nan, 0.0)), "steady_mps"),
    (lambda: Wind(steady_mps=(1.0, 2.0)), "steady_mps"),
    (lambda: Gust(-0.1, (1, 0, 0), 0.0, 1.0), "amplitude_mps"),
    (lambda: Gust(0.1, (0, 0, 0), 0.0, 1.0), "direction"),
    (lambda: Gust(0.1, (1, 0, 0), np.inf, 1.0), "onset_s"),
    (lambda: Gust(0.1, (1, 0, 0), 0.0, 0.0), "duration_s"),
    (lambda: Turbulence((0.1, -0.1, 0.1), (1, 1, 1)), "sigma_mps"),
    (lambda: Turbulence((0.1, 0.1, 0.1), (1, 0, 1)), "length_m"),
    (lambda: Turbulence((0.1, 0.1, 0.1), (1, 1, 1), speed_mps=0.0), "speed_mps"),
    (lambda: Turbulence((0.1, 0.1, 0.1), (1, 1, 1), seed=-1), "seed"),
    (lambda: Turbulence((0.1, 0.1, 0.1), (1, 1, 1), seed=1.5), "seed"),
    (lambda: Turbulence((0.1, 0.1, 0.1), (1, 1, 1), n_modes=4), "n_modes"),
    (lambda: Wind(gusts=("strong",)), "gusts"),
])
def test_bad_wind_is_refused_naming_the_field(make, field):
    with pytest.raises(ParameterError, match=f"^{field}: "):
        make()


def test_one_wind_per_trajectory_or_one_for_all(hover_abdomen, paper_model):
    sc = hover_abdomen
    state = BodyState(*(np.repeat(a, 2, axis=0) for a in sc.state0))
    with pytest.raises(ParameterError, match="^wind: one per trajectory: 2 expected, got 3"):
        simulate(paper_model, sc.kinematics, state, 0.1, 100, wind=[Wind()] * 3)


# -- the wind in the dynamics ------------------------------------------------------------------------

@pytest.mark.parametrize("variant", ["paper", "consistent"])
def test_accelerations_depend_on_the_velocity_through_the_air_only(variant, hover_abdomen, rng):
    """Galilean invariance: a body at x_dot in wind w accelerates as one at x_dot - w in still air (every
    term but the aerodynamics is independent of a uniform velocity), and a wind changes them."""
    model = make_model(variant)
    B = 8
    kin = hover_abdomen.kinematics
    jm = joint_motion(kin.repeat(1, B), rng.uniform(0.0, float(kin.T), B))
    R = expm_so3(rng.standard_normal((B, 3)))
    x_dot, Om, w = 0.5 * rng.standard_normal((B, 3)), 5.0 * rng.standard_normal((B, 3)), rng.standard_normal((B, 3))
    windy = reduced_dynamics(model.params, model.aero, model.quad, R, x_dot, Om, jm, wind_I=w)
    still = reduced_dynamics(model.params, model.aero, model.quad, R, x_dot - w, Om, jm)
    calm = reduced_dynamics(model.params, model.aero, model.quad, R, x_dot, Om, jm)
    for got, want, other in ((windy.x_ddot, still.x_ddot, calm.x_ddot), (windy.Omega_dot, still.Omega_dot,
                                                                          calm.Omega_dot)):
        assert np.abs(got - want).max() <= 1e-12 * np.abs(want).max()
        assert np.abs(got - other).max() > 1e-3 * np.abs(other).max()


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_hovering_in_a_headwind_is_the_forward_orbit_through_the_air(backend):
    """The shipped forward orbit at 0.5 m/s in still air, and the same start at x_dot - V in the steady
    wind -V (a 0.5 m/s headwind): the same flight shifted by -V t, to round-off, over one period."""
    sc = load_scenario("family/orbit_paper_varying_vx+0.50_vz+0.00")
    V = np.array([0.5, 0.0, 0.0])
    S = 100
    a = simulate(sc.model, sc.kinematics, sc.state0, 1, S, backend=backend)
    s0 = sc.state0._replace(x_dot=sc.state0.x_dot - V)
    b = simulate(sc.model, sc.kinematics, s0, 1, S, backend=backend, wind=Wind(steady_mps=tuple(-V)))
    assert a.n_valid[0] == b.n_valid[0] == S + 1
    shift = V[None, :] * (a.t[0] - a.t[0, 0])[:, None]
    for got, want in ((b.x[0], a.x[0] - shift), (b.x_dot[0], a.x_dot[0] - V), (b.R[0], a.R[0]),
                      (b.Omega[0], a.Omega[0])):
        assert np.abs(got - want).max() <= 1e-12 * max(np.abs(want).max(), 1.0)
    # and in still air the same start drifts back from it (the wind is not a no-op)
    c = simulate(sc.model, sc.kinematics, s0, 1, S, backend=backend)
    assert np.abs(c.x[0, -1] - b.x[0, -1]).max() > 1e-3


def test_a_headwind_pushes_the_uncontrolled_hover_back(hover_abdomen, paper_model):
    """Air moving south (-x, NED) past the hovering vehicle: after two periods it is south of its still-air
    flight, and further south in a stronger headwind."""
    sc = hover_abdomen
    x = [simulate(paper_model, sc.kinematics, sc.state0, 2, 100, wind=Wind(steady_mps=(-v, 0.0, 0.0))).x[0, -1, 0]
         for v in (0.0, 0.25, 0.5)]
    assert x[0] > x[1] > x[2]


def _windy_cases(sc):
    gust = Gust(0.5, (-1.0, 0.0, -1.0), onset_s=0.02, duration_s=0.05)
    return [Wind(steady_mps=(-0.5, 0.1, 0.05)), Wind(gusts=(gust,)), Wind(turbulence=LIGHT),
            Wind(steady_mps=(0.3, 0.0, 0.0), gusts=(gust,), turbulence=LIGHT)]


@pytest.mark.parametrize("variant", ["paper", "consistent"])
def test_one_windy_period_compiled_equals_numpy_batch_of_own_winds(variant, hover_abdomen):
    """Four trajectories, each in its own wind (steady, gust, turbulence, all three): the compiled kernel
    within REL of the numpy reference at the last row, and each equal to its own single run's bits."""
    sc = hover_abdomen
    model = make_model(variant)
    winds = _windy_cases(sc)
    B = len(winds)
    state = BodyState(*(np.repeat(a, B, axis=0) for a in sc.state0))
    a = simulate(model, sc.kinematics, state, 1, 100, wind=winds, backend="numba")
    b = simulate(model, sc.kinematics, state, 1, 100, wind=winds, backend="numpy")
    assert (a.n_valid == 101).all() and (b.n_valid == 101).all()
    for name in BodyState._fields:
        ref, got = getattr(b, name), getattr(a, name)
        assert np.abs(got[:, -1] - ref[:, -1]).max() <= REL * np.abs(ref).max(), name
    for i, w in enumerate(winds):
        one = simulate(model, sc.kinematics, sc.state0, 1, 100, wind=w, backend="numba")
        assert one.x[0].tobytes() == a.x[i].tobytes()
    assert len({a.x[i, -1].tobytes() for i in range(B)}) == B  # four winds, four flights


def test_windy_diagnostics_compiled_equal_numpy(hover_abdomen, paper_model):
    sc = hover_abdomen
    winds = _windy_cases(sc)
    state = BodyState(*(np.repeat(a, len(winds), axis=0) for a in sc.state0))
    tr = simulate(paper_model, sc.kinematics, state, 0.5, 100, wind=winds, diagnostics=True)
    ref = _all_diagnostics(paper_model, sc.kinematics, tr, None, winds=tuple(winds))
    for name, want in ref.items():
        got = tr.diagnostics[name]
        assert np.nanmax(np.abs(got - want)) <= 1e-12 * max(np.nanmax(np.abs(want)), 1e-300), name
    still = simulate(paper_model, sc.kinematics, state, 0.5, 100, diagnostics=True)
    assert np.abs(still.diagnostics["F_R"][0, 10] - tr.diagnostics["F_R"][0, 10]).max() > 1e-6


def test_a_wind_that_has_not_started_flies_the_still_air_bits(hover_abdomen, paper_model):
    """Through the wind tables (a gust after the flight: w = 0 at every stage) the same bits as still air."""
    sc = hover_abdomen
    later = Wind(gusts=(Gust(0.5, (1.0, 0.0, 0.0), onset_s=10.0, duration_s=1.0),))
    assert not later.calm
    a = simulate(paper_model, sc.kinematics, sc.state0, 1, 100, wind=later, diagnostics=True)
    b = simulate(paper_model, sc.kinematics, sc.state0, 1, 100, diagnostics=True)
    for name in BodyState._fields:
        assert getattr(a, name).tobytes() == getattr(b, name).tobytes(), name
    assert a.diagnostics["tau"].tobytes() == b.diagnostics["tau"].tobytes()


def test_a_turbulent_flight_is_the_same_bits_for_the_same_seed_and_another_for_another(hover_abdomen, paper_model):
    sc = hover_abdomen
    t = load_wind_file("turbulence_light")
    fly = lambda w: simulate(paper_model, sc.kinematics, sc.state0, 1, 100, wind=w)  # noqa: E731
    a, b = fly(t), fly(load_wind_file("turbulence_light"))
    assert a.x.tobytes() == b.x.tobytes() and a.Omega.tobytes() == b.Omega.tobytes()
    other = Wind(turbulence=Turbulence(t.turbulence.sigma_mps, t.turbulence.length_m, t.turbulence.speed_mps, seed=1))
    assert np.abs(fly(other).x[0, -1] - a.x[0, -1]).max() > 1e-9


def load_wind_file(name: str) -> Wind:
    from fwuav_sim.scenario import load_wind

    return load_wind(f"wind/{name}")


def test_the_grid_evaluation_is_the_pointwise_one_to_rounding():
    """The kernel's wind table (Wind.velocity_grid, cos(a + b) expanded) against Wind.velocity at the same
    stage times, for every kind."""
    T = 0.37 + np.arange(200) * 0.00085
    tau = np.array([0.0, 0.8177227988124852, 0.3859740639032449]) * 0.00085
    w = Wind(steady_mps=(0.1, 0.0, -0.2), gusts=(Gust(0.5, (1.0, 0.0, 0.0), 0.4, 0.1),), turbulence=LIGHT)
    np.testing.assert_allclose(w.velocity_grid(T, tau), w.velocity((T[:, None] + tau[None, :]).reshape(-1)),
                               rtol=0, atol=1e-14)


def test_calm_is_still_air_everywhere_a_wind_is_given():
    from fwuav_sim.scenario import load_wind

    assert load_wind("calm") == Wind() and load_wind(" calm ").calm
