"""The compiled kernel (model/fast.py) reproduces the numpy reference: its primitives, the joint
motion, the right-hand side, and whole periods through ``simulate``."""
from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from fwuav_sim.model import fast, formulas
from fwuav_sim.model.dynamics import reduced_dynamics
from fwuav_sim.model.kinematics import DeltaSchedule, FlappingKinematics, joint_motion
from fwuav_sim.model.lie import expm_so3
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState, Envelope, make_model

REL = 1e-13  #: final state within REL of the trajectory's scale (issue #10)


def _batch(scs):
    kin = FlappingKinematics.stack([s.kinematics for s in scs])
    return kin, BodyState(*(np.concatenate(p) for p in zip(*(s.state0 for s in scs))))


def _asymmetric(kin: FlappingKinematics) -> FlappingKinematics:
    """Left and right strokes made different (amplitude, pitch offset, deviation)."""
    left = replace(kin.left, phi_m=kin.left.phi_m - 0.04, theta_0=kin.left.theta_0 + 0.03,
                   psi_m=0.02, psi_a=0.7)
    right = replace(kin.right, phi_0=kin.right.phi_0 + 0.02, theta_a=kin.right.theta_a - 0.05)
    return replace(kin, right=right, left=left)


def _delta(kin: FlappingKinematics, rng, B: int = 1, sixth: str = "psi_0", rates: str = "with") -> DeltaSchedule:
    """A random Delta schedule over one period (N_s = 10, zero at the period boundaries)."""
    knots = np.zeros((B, 6, 11))
    knots[:, :, 1:-1] = 0.05 * rng.standard_normal((B, 6, 9))
    return DeltaSchedule(knots, 0.0, np.asarray(kin.T) / 10, sixth, rates)


def _scaled_error(a, b) -> dict[str, float]:
    """Per quantity: |fast - reference| at the last row over the largest |reference| along it."""
    out = {}
    for name in BodyState._fields:
        ref, got = getattr(b, name), getattr(a, name)
        out[name] = float(np.abs(got[:, -1] - ref[:, -1]).max() / np.abs(ref).max())
    return out


@pytest.mark.parametrize("coefficient", ["lift_coefficient", "drag_coefficient"])
def test_force_coefficients_compiled_as_numpy(coefficient):
    """The one definition of C_L, C_D (formulas.py), compiled with the polynomial sin/cos, equals
    its numpy evaluation on alpha in [0, pi/2]."""
    alpha = np.linspace(0.0, np.pi / 2, 2001)
    got = np.array([getattr(fast, coefficient)(a) for a in alpha])
    np.testing.assert_allclose(got, getattr(formulas, coefficient)(alpha), rtol=0, atol=2e-15)


@pytest.mark.parametrize("quarter, ref", [(0, np.sin), (1, np.cos)])
@pytest.mark.parametrize("span, atol", [(4.0, 4.5e-16), (50.0, 4e-15)])
def test_compiled_sin_cos_polynomial(quarter, ref, span, atol):
    """The branch-free sin/cos that formulas.sin/cos become in compiled code: ~1 ulp on the ranges
    of the force coefficients and the SO(3) exponential, a few ulp of the argument further out."""
    x = np.linspace(-span, span, 4001)
    got = np.array([fast._sin_quadrant(v, quarter) for v in x])
    np.testing.assert_allclose(got, ref(x), rtol=0, atol=atol)


def test_angle_of_attack_is_atan2_of_the_station_velocity(rng):
    a1 = np.abs(rng.standard_normal(2000)) * 10.0 ** rng.uniform(-4, 2, 2000)
    a3 = np.abs(rng.standard_normal(2000)) * 10.0 ** rng.uniform(-4, 2, 2000)
    a1[:3], a3[:3] = [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]
    got = np.array([fast.angle_of_attack(p, q) for p, q in zip(a1, a3)])
    np.testing.assert_allclose(got, np.arctan2(a3, a1), rtol=0, atol=4.5e-16)
    assert fast.angle_of_attack(0.0, 0.0) == 0.0  # alpha = 0 when u = 0 (model.md §4)


@pytest.mark.parametrize("a2", [0.0, 1e-12, 0.99e-8, 1.01e-8, 1e-4, 0.3, 2.0, 9.0])
def test_exp_so3_compiled_as_numpy(a2, rng):
    v = rng.standard_normal(3)
    v *= np.sqrt(a2) / max(np.linalg.norm(v), 1e-300)
    np.testing.assert_allclose(np.array(fast.exp_so3(tuple(v))).reshape(3, 3), expm_so3(v[None])[0],
                               rtol=0, atol=2e-16 * 3)


@pytest.mark.parametrize("with_delta, sixth, rates", [(False, "psi_0", "with"), (True, "psi_0", "with"),
                                                     (True, "psi_m", "with"), (True, "psi_0", "without"),
                                                     (True, "psi_m", "without")])
def test_joint_motion_compiled_as_numpy(with_delta, sixth, rates, hover_abdomen, rng):
    """Both targets of the sixth control (psi_0: the paper, psi_m: the authors' code, §8), with
    and without the rates of Delta (§3.3)."""
    kin = _asymmetric(hover_abdomen.kinematics)
    t = rng.uniform(0.0, float(kin.T), 64)
    t[:2] = [0.0, float(kin.T) / 10]  # a knot
    delta = _delta(kin, rng, sixth=sixth, rates=rates) if with_delta else None
    jm = joint_motion(kin.repeat(1, t.size), t, delta.repeat(t.size) if delta else None)
    kp = fast.kinematics_rows(kin, 1)[0]
    knots = delta.knots[0] if delta else np.zeros((6, 2))
    tab = np.empty((t.size, fast.N_JOINT))
    for k, tk in enumerate(t):
        fast.joint_row(kp, knots, 0.0, float(kin.T) / 10 if delta else 1.0, tk, tab, k, sixth == "psi_m",
                       rates == "with")
    for a in range(3):
        got = tab[:, 15 * a:15 * a + 15]
        for name, ref, cols in (("Q", jm.Q[:, a].reshape(-1, 9), slice(0, 9)),
                                ("Omega", jm.Omega[:, a], slice(9, 12)),
                                ("dOmega", jm.dOmega[:, a], slice(12, 15))):
            err = np.abs(got[:, cols] - ref).max() / np.abs(ref).max()
            assert err <= 3e-15, (a, name, err)


@pytest.mark.parametrize("variant", ["paper", "consistent"])
@pytest.mark.parametrize("aero", [True, False])
def test_right_hand_side_compiled_as_numpy(variant, aero, hover_abdomen, rng):
    """Body-frame accelerations with the 3x3 Schur complement = dynamics.reduced_dynamics."""
    model = make_model(variant, aero_enabled=aero)
    B = 16
    kin = _asymmetric(hover_abdomen.kinematics)
    t = rng.uniform(0.0, float(kin.T), B)
    jm = joint_motion(kin.repeat(1, B), t)
    kp = fast.kinematics_rows(kin, 1)[0]
    tab = np.empty((B, fast.N_JOINT))
    for k in range(B):
        fast.joint_row(kp, np.zeros((6, 2)), 0.0, 1.0, t[k], tab, k)
    R = expm_so3(rng.standard_normal((B, 3)))
    x_dot, Om = 0.5 * rng.standard_normal((B, 3)), 5.0 * rng.standard_normal((B, 3))
    ref = reduced_dynamics(model.params, model.aero, model.quad, R, x_dot, Om, jm)
    body = fast.body_constants(model.params)
    for b in range(B):
        acc, dOm = fast.reduced_accel(tuple(R[b].ravel()), tuple(x_dot[b]), tuple(Om[b]), (0.0, 0.0, 0.0), tab, b, body,
                                      model.quad.r, model.quad.cw, variant == "paper", aero)
        for got, want in ((acc, ref.x_ddot[b]), (dOm, ref.Omega_dot[b])):
            assert np.abs(np.array(got) - want).max() <= 1e-13 * np.abs(want).max()


@pytest.mark.parametrize("variant", ["paper", "consistent"])
@pytest.mark.parametrize("orbit", ["hover_abdomen", "hover_no_abdomen"])
@pytest.mark.parametrize("case", ["published", "asymmetric_delta", "asymmetric_delta_psi_m",
                                  "asymmetric_delta_psi_m_without_rates"])
def test_one_period_fast_equals_numpy(case, orbit, variant, request, rng):
    """Final state of one period (100 substeps) within 1e-13 of the trajectory's scale, on the
    published orbits (with and without abdomen undulation) and on asymmetric wings with a Delta
    schedule (the sixth control on psi_0, and on psi_m as in the authors' code; with and without
    the rates of Delta, §3.3), both variants."""
    sc = request.getfixturevalue(orbit)
    kin, delta = sc.kinematics, None
    if case.startswith("asymmetric_delta"):
        kin = _asymmetric(kin)
        delta = _delta(kin, rng, sixth="psi_m" if "psi_m" in case else "psi_0",
                       rates="without" if case.endswith("without_rates") else "with")
    model = make_model(variant)
    a = simulate(model, kin, sc.state0, 1, 100, delta=delta, backend="numba")
    b = simulate(model, kin, sc.state0, 1, 100, delta=delta, backend="numpy")
    assert a.n_valid[0] == b.n_valid[0] == 101
    err = _scaled_error(a, b)
    assert max(err.values()) <= REL, err


def test_batch_shares_joint_motion_and_equals_single_runs(hover_abdomen, hover_no_abdomen, paper_model, rng):
    """A batch with repeated and distinct trajectories (one joint table per distinct kinematics,
    Delta and time, spread over the threads) gives each trajectory's own single run."""
    kin, s0 = _batch([hover_abdomen, hover_no_abdomen, hover_abdomen, hover_abdomen])
    knots = np.zeros((4, 6, 11))
    knots[3, :, 1:-1] = 0.05 * rng.standard_normal((6, 9))
    delta = DeltaSchedule(knots, 0.0, np.asarray(kin.T) / 10)
    batch = simulate(paper_model, kin, s0, 1, 50, delta=delta)
    for b in range(4):
        sel = np.array([b])
        one = simulate(paper_model, kin.take(4, sel), s0.index(b), 1, 50, delta=delta.take(sel))
        for name in BodyState._fields:
            np.testing.assert_array_equal(getattr(batch, name)[b], getattr(one, name)[0])


@pytest.mark.parametrize("kernels", ["serial", "parallel"])
def test_serial_and_parallel_kernels_give_the_same_bits(kernels, hover_abdomen, paper_model, rng, monkeypatch):
    """rollout picks the threaded kernels for batches of at least as many trajectories as threads
    and the one-thread kernels otherwise (and for every trajectory of a one-thread process): either
    pair of kernels alone flies a batch to the same bits, so a flight never depends on the thread
    count, the batch size or what else is in the batch (a campaign row, an MPC solve)."""
    kin, s0 = _batch([hover_abdomen] * 4)
    knots = np.zeros((4, 6, 11))
    knots[:, :, 1:-1] = 0.005 * rng.standard_normal((4, 6, 9))
    delta = DeltaSchedule(knots, 0.0, np.asarray(kin.T) / 10)
    chosen = simulate(paper_model, kin, s0, 2, 50, delta=delta)
    other = {"serial": "parallel", "parallel": "serial"}[kernels]
    for name in ("joint_table", "rollout"):
        monkeypatch.setattr(fast, f"{name}_{other}", getattr(fast, f"{name}_{kernels}"))
    forced = simulate(paper_model, kin, s0, 2, 50, delta=delta)
    assert np.all(chosen.n_valid == 101)
    for name in BodyState._fields:
        np.testing.assert_array_equal(getattr(forced, name), getattr(chosen, name))


def test_numba_and_numpy_stop_at_the_same_step(hover_abdomen, paper_model):
    sc = hover_abdomen
    env = Envelope(max_rate=3.0)
    a = simulate(paper_model, sc.kinematics, sc.state0, 1, 100, envelope=env, backend="numba")
    b = simulate(paper_model, sc.kinematics, sc.state0, 1, 100, envelope=env, backend="numpy")
    assert a.n_valid[0] == b.n_valid[0] < 101
    assert a.status == b.status


def test_sixth_control_target_changes_the_flight(hover_abdomen, paper_model, rng):
    """The same knots flown with the sixth control on psi_0 and on psi_m give different flights
    (the choice reaches the kernel), and with the sixth knots zero the same flight bit for bit."""
    kin = hover_abdomen.kinematics
    d0 = _delta(kin, rng, sixth="psi_0")
    dm = DeltaSchedule(d0.knots, d0.t0_s, d0.dt_s, "psi_m")
    a = simulate(paper_model, kin, hover_abdomen.state0, 1, 100, delta=d0)
    b = simulate(paper_model, kin, hover_abdomen.state0, 1, 100, delta=dm)
    assert np.abs(a.Omega[0, -1] - b.Omega[0, -1]).max() > 1e-3 * np.abs(a.Omega[0]).max()
    knots = d0.knots.copy()
    knots[:, 5] = 0.0
    a = simulate(paper_model, kin, hover_abdomen.state0, 1, 100, delta=DeltaSchedule(knots, 0.0, d0.dt_s))
    b = simulate(paper_model, kin, hover_abdomen.state0, 1, 100, delta=DeltaSchedule(knots, 0.0, d0.dt_s, "psi_m"))
    for name in BodyState._fields:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


def test_delta_rates_choice_reaches_the_kernel(hover_abdomen, paper_model, rng):
    """The same knots flown with and without the rates of Delta give different flights through the
    compiled kernel, each equal to the numpy reference of its own choice (docs/model.md §3.3)."""
    kin = hover_abdomen.kinematics
    d_with = _delta(kin, rng)
    d_without = DeltaSchedule(d_with.knots, d_with.t0_s, d_with.dt_s, rates="without")
    a = simulate(paper_model, kin, hover_abdomen.state0, 1, 100, delta=d_with)
    b = simulate(paper_model, kin, hover_abdomen.state0, 1, 100, delta=d_without)
    assert np.abs(a.Omega[0, -1] - b.Omega[0, -1]).max() > 1e-3 * np.abs(a.Omega[0]).max()
    ref = simulate(paper_model, kin, hover_abdomen.state0, 1, 100, delta=d_without, backend="numpy")
    assert max(_scaled_error(b, ref).values()) <= REL


REL_DIAG = 1e-12  #: compiled diagnostics within REL_DIAG of each quantity's scale (sums of ~100 terms)


def _diagnostics_error(model, kin, tr, delta) -> dict[str, float]:
    """Per diagnostic of simulate(..., diagnostics=True) (the compiled kernel): |compiled - numpy
    reference at the same states| over the largest |reference|; the NaN rows must be the same."""
    from fwuav_sim.model.simulate import _all_diagnostics

    ref = _all_diagnostics(model, kin, tr, delta)
    assert sorted(ref) == sorted(tr.diagnostics)
    out = {}
    for name, want in ref.items():
        got = tr.diagnostics[name]
        assert got.shape == want.shape, name
        np.testing.assert_array_equal(np.isnan(got), np.isnan(want), err_msg=name)
        out[name] = float(np.nanmax(np.abs(got - want)) / max(np.nanmax(np.abs(want)), 1e-300))
    return out


@pytest.mark.parametrize("variant", ["paper", "consistent"])
@pytest.mark.parametrize("aero", [True, False])
@pytest.mark.parametrize("case", ["published", "asymmetric_delta", "asymmetric_delta_psi_m_without_rates",
                                  "batch_of_distinct"])
def test_diagnostics_compiled_as_numpy(case, aero, variant, hover_abdomen, rng):
    """Joint torques, powers, wing loads, angles, attitudes and energy of the compiled diagnostics equal
    the numpy reference (dynamics.reduced_dynamics with_torques) at every row of the same flight."""
    model = make_model(variant, aero_enabled=aero)
    kin, s0, delta = hover_abdomen.kinematics, hover_abdomen.state0, None
    if case != "published":
        kin = _asymmetric(kin)
        delta = _delta(kin, rng, sixth="psi_m" if "psi_m" in case else "psi_0",
                       rates="without" if case.endswith("without_rates") else "with")
    if case == "batch_of_distinct":  # four trajectories, two sharing their joint motion
        kin, s0 = _batch([replace(hover_abdomen, kinematics=kin)] * 4)
        s0 = BodyState(s0.x, s0.R, s0.x_dot, s0.Omega + 0.3 * rng.standard_normal((4, 3)))
        delta = _delta(kin, rng, B=4)
        delta = DeltaSchedule(delta.knots[[0, 0, 1, 2]], delta.t0_s, delta.dt_s)
    tr = simulate(model, kin, s0, 1, 100, delta=delta, diagnostics=True)
    assert np.all(tr.n_valid == 101)
    err = _diagnostics_error(model, kin, tr, delta)
    assert max(err.values()) <= REL_DIAG, err
    if not aero:
        assert not np.any(tr.diagnostics["F_R"]) and not np.any(tr.diagnostics["M_L"])


def test_diagnostics_compiled_stop_where_the_flight_stops(hover_abdomen, paper_model, monkeypatch):
    """A batch in which one flight leaves the envelope: NaN from its stopping row on, as the reference;
    and joint tables of a few rows at a time (fast.TABLE_ROWS) give the same bits as one table."""
    s0 = hover_abdomen.state0
    three = BodyState(np.repeat(s0.x, 3, 0), np.repeat(s0.R, 3, 0), np.repeat(s0.x_dot, 3, 0),
                      np.repeat(s0.Omega, 3, 0) * np.array([[1.0], [3.0], [300.0]]))
    tr = simulate(paper_model, hover_abdomen.kinematics, three, 2, 100, diagnostics=True)
    assert tr.n_valid.min() < 201 == tr.n_valid.max()
    err = _diagnostics_error(paper_model, hover_abdomen.kinematics, tr, None)
    assert max(err.values()) <= REL_DIAG, err
    monkeypatch.setattr(fast, "TABLE_ROWS", 7)
    chunked = simulate(paper_model, hover_abdomen.kinematics, three, 2, 100, diagnostics=True)
    for name, value in tr.diagnostics.items():
        np.testing.assert_array_equal(chunked.diagnostics[name], value, err_msg=name)


ORDER_SCRIPT = """
import sys, hashlib
import numpy as np
from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState
from fwuav_sim.scenario import load_scenario
sc = load_scenario("paper_initial"); s = sc.state0; T = float(sc.kinematics.T)
if sys.argv[1] == "batch-first":  # the threaded kernel runs before any single flight in this process
    simulate(sc.model, sc.kinematics, BodyState(*(np.repeat(a, 8, 0) for a in s)), 0.1, 100)
rng, digest = np.random.default_rng(0), hashlib.sha256()
for p in range(12):
    knots = np.zeros((1, 6, 11)); knots[0, :, 1:-1] = 0.1 * rng.standard_normal((6, 9))
    tr = simulate(sc.model, sc.kinematics, s, 1, 100, delta=DeltaSchedule(knots, p * T, T / 10), t0_s=p * T)
    digest.update(tr.x.tobytes() + tr.R.tobytes() + tr.x_dot.tobytes() + tr.Omega.tobytes())
print(digest.hexdigest())
"""


def test_a_flight_is_the_same_bits_whatever_the_process_flew_before():
    """numba links a cached kernel's callees by name and the serial and parallel variants' callees differ
    (fastmath), so the variant loaded first used to supply them to the other: these 12 commanded periods
    flown in a fresh process and in one that flew a batch first differed in the last bits in 4 of 12
    (fast.py _load_in_order fixes the order). Each process here is new, as a campaign's worker or a node is."""
    import subprocess
    import sys

    runs = {how: subprocess.run([sys.executable, "-c", ORDER_SCRIPT, how], capture_output=True, text=True,
                                timeout=600, check=True).stdout for how in ("single-only", "batch-first")}
    assert runs["single-only"] == runs["batch-first"] and len(runs["single-only"]) == 65, runs


def test_the_cheap_key_of_the_kernels_arguments_is_equal_only_where_numbas_types_are():
    """_load_in_order skips numba's typeof (~1 ms a rollout) for argument lists whose _cheap_key it has seen:
    two lists of one cheap key must have one list of numba types."""
    from numba import typeof

    from fwuav_sim.model.fast import _cheap_key

    a = np.zeros((4, 3))
    ro = a.copy()
    ro.flags.writeable = False
    candidates = [a, a.copy(), a.T, a[:, :2], a[::2], ro, np.zeros((4, 3), dtype=np.float32), np.zeros(3),
                  np.zeros((4, 3, 1)), np.zeros(3, dtype=np.int64), 1.0, 2.5, True, False, 3, -7, 2**40]
    for x in candidates:
        for y in candidates:
            kx, ky = _cheap_key([x]), _cheap_key([y])
            assert kx is not None and ky is not None
            if kx == ky:
                assert typeof(x) == typeof(y), (x, y)
    assert _cheap_key([(1, 2)]) is None and _cheap_key([2**70]) is None  # typeof decides these
