"""Rollouts of the reduced dynamics with the Crouch-Grossman integrator, batched (docs/model.md §5-6)."""
from __future__ import annotations

from typing import NamedTuple, Sequence

import numpy as np

from .dynamics import hover_energy, joint_powers, reduced_dynamics
from .integrator import step
from .kinematics import DeltaSchedule, FlappingKinematics, joint_angles, joint_motion
from .limits import stored_rows_problem
from .params import ParameterError
from .state import BodyState, Envelope, FlightModel, Trajectory
from .wind import Wind, batch_winds, wind_at


def _pack(s: BodyState) -> tuple[np.ndarray, np.ndarray]:
    return np.concatenate([s.x, s.x_dot, s.Omega], axis=1), s.R[:, None]


def _unpack(y: np.ndarray, Rs: np.ndarray) -> BodyState:
    return BodyState(y[:, 0:3], Rs[:, 0], y[:, 3:6], y[:, 6:9])


def accelerations(model: FlightModel, kin: FlappingKinematics, t: np.ndarray, state: BodyState,
                  delta: DeltaSchedule | None = None, with_torques: bool = False,
                  winds: tuple[Wind, ...] | None = None):
    """Reduced dynamics at (t, state): returns (Reduced, JointMotion). winds: one per trajectory
    (wind.batch_winds) or None (still air)."""
    joints = joint_motion(kin, t, delta)
    red = reduced_dynamics(model.params, model.aero, model.quad, state.R, state.x_dot, state.Omega,
                           joints, with_torques=with_torques,
                           wind_I=None if winds is None else wind_at(winds, t))
    return red, joints


def body_step(model: FlightModel, kin: FlappingKinematics, t: np.ndarray, state: BodyState,
              h: np.ndarray, delta: DeltaSchedule | None = None,
              winds: tuple[Wind, ...] | None = None) -> BodyState:
    """One integrator step of the reduced dynamics. t, h (B,) [s]; winds as ``accelerations``."""

    def fun(t_s, y, Rs):
        s = _unpack(y, Rs)
        red, _ = accelerations(model, kin, t_s, s, delta, winds=winds)
        return np.concatenate([s.x_dot, red.x_ddot, red.Omega_dot], axis=1), s.Omega[:, None]

    y, Rs = _pack(state)
    y, Rs = step(fun, t, y, Rs, h, model.tableau)
    return _unpack(y, Rs)


def diagnostics_at(model: FlightModel, kin: FlappingKinematics, t: np.ndarray, state: BodyState,
                   delta: DeltaSchedule | None = None,
                   winds: tuple[Wind, ...] | None = None) -> dict[str, np.ndarray]:
    """Energy, joint torques and powers, wing loads and angles, and the joints' attitudes Q (B, 3, 3, 3)
    (Q_R, Q_L, Q_A: appendage frame -> body, paper §3.1) at (t, state), each (B, ...)."""
    red, joints = accelerations(model, kin, t, state, delta, with_torques=True, winds=winds)
    B = state.batch
    euler = lambda a: np.stack([a.phi.value, a.theta.value, a.psi.value], 1) * np.ones((B, 1))  # noqa: E731
    return {
        "E": hover_energy(model.params, state.x, state.x_dot),
        "tau": red.tau.reshape(B, 9),
        "power": joint_powers(joints, red.tau),
        "F_R": red.loads.F[:, 0], "F_L": red.loads.F[:, 1],
        "M_R": red.loads.M[:, 0], "M_L": red.loads.M[:, 1],
        "euler_R": euler(joints.right), "euler_L": euler(joints.left),
        "theta_A": joints.theta_A.value * np.ones(B),
        "Q": np.broadcast_to(joints.Q, (B, 3, 3, 3)),
    }


def _flat(kin: FlappingKinematics, delta: DeltaSchedule | None, B: int, M: int):
    """Kinematics and Delta repeated for M instants of each of B trajectories."""
    return kin.repeat(B, M), (delta.repeat(M) if delta is not None else None)


def _rollout_numpy(model, kin, state0, h, t0, n_steps, delta, envelope, out, n_valid, winds=None):
    """Reference rollout: fills rows 1..n_steps of ``out`` and counts valid rows in ``n_valid``."""
    state = state0
    alive = n_valid > 0
    for k in range(1, n_steps + 1):
        with np.errstate(all="ignore"):
            state = body_step(model, kin, t0 + (k - 1) * h, state, h, delta, winds)
        alive &= np.array([v is None for v in envelope.violation(state)])
        if not alive.any():
            break
        for name, a in zip(BodyState._fields, state):
            out[name][alive, k] = a[alive]
        n_valid[alive] = k + 1


def _rollout_numba(model, kin, state0, h, t0, n_steps, delta, envelope, out, n_valid, winds=None):
    """As _rollout_numpy, through the compiled kernel (model/fast.py)."""
    from . import fast

    fast.rollout(model, kin, h, t0, n_steps, delta, envelope, out, n_valid, winds)


def simulate(model: FlightModel, kin: FlappingKinematics, state0: BodyState, n_periods: float,
             substeps_per_period: int = 100, delta: DeltaSchedule | None = None, t0_s: float = 0.0,
             envelope: Envelope | None = None, diagnostics: bool = False,
             backend: str = "numba", wind: Wind | Sequence[Wind] | None = None) -> Trajectory:
    """Integrate B trajectories for n_periods flapping periods at fixed steps h = T / substeps.

    wind: the air's velocity (model/wind.py; docs/model.md §4.4), one for the batch or one per
    trajectory; None or calm: still air.
    backend: 'numba' (compiled hot path, model/fast.py) or 'numpy' (the reference, this package's
    numpy modules); both give the same trajectories (test_fast.py).
    A trajectory that leaves the envelope (or becomes non-finite) is stopped: its rows from the
    offending one on are NaN, n_valid counts the rows before it and status says what and when.
    """
    if int(substeps_per_period) != substeps_per_period or substeps_per_period < 1:
        raise ParameterError(f"substeps_per_period: must be an integer >= 1, got {substeps_per_period!r}")
    n_steps = int(round(n_periods * substeps_per_period))
    if n_steps < 1:
        raise ParameterError(f"n_periods: must give at least one step, got {n_periods!r}")
    if backend not in ("numba", "numpy"):
        raise ParameterError(f"backend: must be 'numba' or 'numpy', got {backend!r}")
    envelope = envelope or Envelope()
    B = state0.batch
    winds = batch_winds(wind, B)
    too_many = stored_rows_problem(B, n_steps + 1)
    if too_many:  # before any allocation
        raise ParameterError(f"n_periods: {n_periods!r} periods of {substeps_per_period} substeps: {too_many}")
    h = np.broadcast_to(np.asarray(kin.T, dtype=float) / substeps_per_period, (B,)).copy()
    t0 = np.broadcast_to(np.asarray(t0_s, dtype=float), (B,)).copy()
    N = n_steps + 1
    out = {name: np.full((B, N) + a.shape[1:], np.nan) for name, a in zip(BodyState._fields, state0)}
    ok0 = np.array([v is None for v in envelope.violation(state0)])
    for name, a in zip(BodyState._fields, state0):
        out[name][ok0, 0] = a[ok0]
    n_valid = ok0.astype(int)
    rollout = _rollout_numba if backend == "numba" else _rollout_numpy
    rollout(model, kin, state0, h, t0, n_steps, delta, envelope, out, n_valid, winds)
    t_all = t0[:, None] + np.arange(N)[None, :] * h[:, None]
    traj = Trajectory(t=t_all, n_valid=n_valid, status=[None] * B, **out)
    stopped = np.flatnonzero(n_valid < N)
    for b, message in zip(stopped, _divergence_messages(model, kin, traj, stopped, h, delta, envelope, winds)):
        traj.status[b] = message
    if diagnostics:
        traj.diagnostics = (_all_diagnostics(model, kin, traj, delta, winds=winds) if backend == "numpy"
                            else _compiled_diagnostics(model, kin, traj, h, t0, delta, out, winds))
    return traj


def _divergence_messages(model, kin, traj: Trajectory, stopped: np.ndarray, h, delta,
                         envelope: Envelope, winds=None) -> list[str]:
    """What left the envelope, and when, for each stopped trajectory: re-takes every offending step with
    the numpy reference, all of them in one batched step (a Gymnasium batch of 128 perturbed flights
    stops dozens a period; one numpy step each cost ~9 ms)."""
    B = traj.t.shape[0]
    k = traj.n_valid[stopped]
    out: dict[int, str] = {}
    for b in stopped[k == 0]:
        bad = envelope.violation(BodyState(*(getattr(traj, n)[[b], 0] for n in BodyState._fields)))[0]
        out[int(b)] = f"diverged at t = {traj.t[b, 0]:.6g} s (step 0): {bad}"
    rest = stopped[k > 0]
    if rest.size:
        k_r = traj.n_valid[rest]
        last = BodyState(*(getattr(traj, n)[rest, k_r - 1] for n in BodyState._fields))
        with np.errstate(all="ignore"):
            nxt = body_step(model, kin.take(B, rest), traj.t[rest, k_r - 1], last, h[rest],
                            delta.take(rest) if delta is not None else None,
                            None if winds is None else tuple(winds[b] for b in rest))
        for b, kb, bad in zip(rest, k_r, envelope.violation(nxt)):
            out[int(b)] = f"diverged at t = {traj.t[b, kb]:.6g} s (step {kb}): {bad or 'left the envelope'}"
    return [out[int(b)] for b in stopped]


def _all_diagnostics(model, kin, traj: Trajectory, delta, chunk_rows: int = 4096,
                     winds=None) -> dict[str, np.ndarray]:
    """Diagnostics at every valid row of every trajectory, batched ``chunk_rows`` rows at a time (the
    aerodynamics of one row holds ~10 kB of temporaries: a long flight in one call would need far more
    memory than its result)."""
    B, N = traj.t.shape
    k_flat, d_flat = _flat(kin, delta, B, N)
    flat = traj.states_at(slice(None))
    valid = (np.arange(N)[None, :] < traj.n_valid[:, None]).reshape(-1)
    w_flat = None if winds is None else tuple(w for w in winds for _ in range(N))
    out: dict[str, np.ndarray] = {}
    for lo in range(0, B * N, chunk_rows):
        rows = np.arange(lo, min(lo + chunk_rows, B * N))
        ok = valid[rows]
        safe = BodyState(*(np.where(ok.reshape((-1,) + (1,) * (a.ndim - 1)), a[rows],
                                    np.eye(3) if a.ndim == 3 else 0.0) for a in flat))
        with np.errstate(all="ignore"):
            part = diagnostics_at(model, k_flat.take(B * N, rows), traj.t.reshape(-1)[rows], safe,
                                  d_flat.take(rows) if d_flat is not None else None,
                                  None if w_flat is None else tuple(w_flat[r] for r in rows))
        for name, a in part.items():
            if name not in out:
                out[name] = np.empty((B * N,) + a.shape[1:])
            out[name][rows] = np.where(ok.reshape((-1,) + (1,) * (a.ndim - 1)), a, np.nan)
    return {name: a.reshape((B, N) + a.shape[1:]) for name, a in out.items()}


def _compiled_diagnostics(model, kin, traj: Trajectory, h, t0, delta, out, winds=None) -> dict[str, np.ndarray]:
    """As _all_diagnostics, the torques, loads, powers and joint attitudes through the compiled kernel
    (model/fast.py; test_fast.py checks them against the numpy reference), the angles and the energy
    in numpy (a few vectorized calls)."""
    from . import fast

    B, N = traj.t.shape
    res = fast.diagnostics(model, kin, h, t0, delta, out, traj.n_valid, winds)
    k_flat, d_flat = (kin, delta) if B == 1 else _flat(kin, delta, B, N)  # one trajectory: fields broadcast
    with np.errstate(all="ignore"):
        right, left, theta_A = joint_angles(k_flat, traj.t.reshape(-1), d_flat)
    invalid = ~(np.arange(N)[None, :] < traj.n_valid[:, None])
    euler = lambda a: np.where(invalid[..., None], np.nan, np.stack(  # noqa: E731
        [np.broadcast_to(v.value, (B * N,)) for v in a], 1).reshape(B, N, 3))
    return {
        "E": hover_energy(model.params, traj.x, traj.x_dot),
        "tau": res["tau"].reshape(B, N, 9),
        "power": res["power"],
        "F_R": res["F"][:, :, 0], "F_L": res["F"][:, :, 1],
        "M_R": res["M"][:, :, 0], "M_L": res["M"][:, :, 1],
        "euler_R": euler(right), "euler_L": euler(left),
        "theta_A": np.where(invalid, np.nan, np.broadcast_to(theta_A.value, (B * N,)).reshape(B, N)),
        "Q": res["Q"],
    }


# --------------------------------------------------------------------------------------------------
# The full 15-DOF articulated system (paper eq. EL), for checks of the reduced equations


class FullState(NamedTuple):
    """Configuration g = (x, R, Q_R, Q_L, Q_A) and velocity xi (B,15) of the full system."""

    x: np.ndarray
    R: np.ndarray
    Q: np.ndarray
    xi: np.ndarray


def full_step(model: FlightModel, t: np.ndarray, state: FullState, h: np.ndarray, force_fn) -> FullState:
    """One Crouch-Grossman step of the full system; ``force_fn(t, state) -> f (B,15)`` gives the
    total generalized force (aerodynamic + gravity + joint torques, as wanted)."""
    from .dynamics import Config, full_accelerations

    B = state.x.shape[0]

    def fun(t_s, y, Rs):
        s = FullState(y[:, 0:3], Rs[:, 0], Rs[:, 1:4], y[:, 3:18])
        xi_dot = full_accelerations(model.params, Config(s.x, s.R, s.Q), s.xi, force_fn(t_s, s))
        return np.concatenate([s.xi[:, 0:3], xi_dot], axis=1), s.xi[:, 3:15].reshape(B, 4, 3)

    y = np.concatenate([state.x, state.xi], axis=1)
    Rs = np.concatenate([state.R[:, None], state.Q], axis=1)
    y, Rs = step(fun, t, y, Rs, h, model.tableau)
    return FullState(y[:, 0:3], Rs[:, 0], Rs[:, 1:4], y[:, 3:18])
