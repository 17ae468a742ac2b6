"""The published Fig. 4 run replayed on this model (``./fwuav fig4-replay``; docs/mpc.md). No ROS.

The authors' MATLAB workspace of that run (``sim_QS_xR_hover_control_opt_single.mat`` in
fdcl-gwu/FWUAV, not shipped here: it carries no licence) holds the plant's states ``X`` (N, 18),
100 samples per period, the applied ``dang`` (6, N), piecewise linear over 10 knot intervals per
period and zero at the boundaries, the reference ``X_ref`` (N, 18) and the boundary errors it
recorded, ``cost`` (1 + 10 P,). Each period is flown here from their recorded state at its start
with their recorded Delta, the sixth control on psi_m as their code applies it (docs/model.md §8),
with the rates of Delta left out (their kinematics, ``delta_rates = "without"``) or kept (this
project's default), and its end compared with their state and their reference (docs/model.md §3.3).
"""
from __future__ import annotations

from dataclasses import fields
from pathlib import Path
from typing import NamedTuple

import numpy as np

from fwuav_sim.model.kinematics import (AbdomenStroke, DeltaSchedule, FlappingKinematics, WingStroke)
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState, make_model

from fwuav_sim.tracking import W_X

#: JSON name of each delta_rates choice (the issue's schema): their kinematics, this project's default.
KINEMATICS = {"authors": "without", "default": "with"}
SUBSTEPS = (100, 400)  #: substeps per period of the replay
SAMPLES_PER_PERIOD = 100  #: their N_single
KNOT_INTERVALS = 10  #: their N_iters: knot intervals per period (N_s)
LINEAR_TOL_RAD = 1e-12  #: |dang - its piecewise-linear interpolation| accepted
#: Their wing-kinematics type and abdomen type that the WingStroke / AbdomenStroke fields describe.
WAVEFORMS = {"type": "BermanWang", "ab_type": "varying"}


class ReplayError(ValueError):
    """The workspace lacks a variable or holds one of another shape; the message names it."""


class AuthorsRun(NamedTuple):
    """The variables of the authors' run that the replay reads: t (N,) [s], X and X_ref (N, 18)
    (x, R column-major, x_dot, Omega; docs/model.md §1), dang (6, N) [rad], cost (1 + 10 P,) and
    their kinematics (FlappingKinematics, from WK_R, WK_L, WK)."""

    t: np.ndarray
    X: np.ndarray
    X_ref: np.ndarray
    dang: np.ndarray
    cost: np.ndarray
    kinematics: FlappingKinematics

    @property
    def periods(self) -> int:
        return (len(self.t) - 1) // SAMPLES_PER_PERIOD


def _array(ws: dict, name: str, shape: tuple) -> np.ndarray:
    """Variable ``name`` as a float array of ``shape`` (-1: any length >= 1)."""
    if name not in ws:
        raise ReplayError(f"{name}: missing from the workspace (expected the Fig. 4 run's variables)")
    a = np.asarray(ws[name], dtype=float)
    if a.ndim != len(shape) or any(s not in (-1, n) for s, n in zip(shape, a.shape)):
        want = " x ".join("N" if s == -1 else str(s) for s in shape)
        raise ReplayError(f"{name}: expected shape {want}, got {' x '.join(map(str, a.shape))}")
    if not np.all(np.isfinite(a)):
        raise ReplayError(f"{name}: every value must be finite")
    return a


def _stroke(cls, struct, name: str):
    """A WingStroke or AbdomenStroke from the fields of their struct ``name`` of the same names."""
    values = {}
    for f in fields(cls):
        if f.name not in struct.dtype.names:
            raise ReplayError(f"{name}.{f.name}: missing from the workspace")
        values[f.name] = float(np.squeeze(struct[f.name]).item())
    try:
        return cls(**values)
    except ParameterError as exc:
        raise ReplayError(f"{name}.{exc}") from None


def _kinematics(ws: dict) -> FlappingKinematics:
    """Their wing and abdomen kinematics (WK_R, WK_L, WK of their workspace)."""
    for name in ("WK", "WK_R", "WK_L"):
        if name not in ws:
            raise ReplayError(f"{name}: missing from the workspace (their wing kinematics)")
    wk = ws["WK"][0, 0] if ws["WK"].ndim == 2 else ws["WK"]
    for key, expected in WAVEFORMS.items():
        got = str(np.squeeze(wk[key]).item()) if key in wk.dtype.names else None
        if got != expected:
            raise ReplayError(f"WK.{key}: the replay reads the {expected} waveform, got {got!r}")
    right = _stroke(WingStroke, ws["WK_R"][0, 0], "WK_R")
    left = _stroke(WingStroke, ws["WK_L"][0, 0], "WK_L")
    abdomen = _stroke(AbdomenStroke, wk, "WK")
    try:
        return FlappingKinematics(f=float(np.squeeze(wk["f"]).item()), beta=float(np.squeeze(wk["beta"]).item()),
                                  right=right, left=left, abdomen=abdomen)
    except ParameterError as exc:
        raise ReplayError(f"WK.{exc}") from None


def load_authors_run(path: str | Path) -> AuthorsRun:
    """The Fig. 4 run's variables from their MATLAB workspace (.mat, v5), checked (ReplayError)."""
    from scipy.io import loadmat
    from scipy.io.matlab import MatReadError

    try:
        ws = loadmat(str(path))
    except (OSError, ValueError, TypeError, MatReadError, NotImplementedError) as exc:  # not a v5 .mat (v7.3: HDF5)
        raise ReplayError(f"{path}: not a readable MATLAB .mat file ({exc})") from None
    t = _array(ws, "t", (1, -1))[0]
    N = t.size
    if N < SAMPLES_PER_PERIOD + 1 or (N - 1) % SAMPLES_PER_PERIOD:
        raise ReplayError(f"t: expected 1 + {SAMPLES_PER_PERIOD} P samples (P >= 1 periods), got {N}")
    run = AuthorsRun(t, _array(ws, "X", (N, 18)), _array(ws, "X_ref", (-1, 18))[:N], _array(ws, "dang", (6, N)),
                     _array(ws, "cost", (1, -1))[0], _kinematics(ws))
    if run.X_ref.shape[0] < N:
        raise ReplayError(f"X_ref: expected at least {N} rows (one per sample of t), got {run.X_ref.shape[0]}")
    if run.cost.size < 1 + KNOT_INTERVALS * run.periods:
        raise ReplayError(f"cost: expected {1 + KNOT_INTERVALS * run.periods} values (one per knot), got {run.cost.size}")
    T = float(run.kinematics.T)
    if np.abs(t - t[0] - np.arange(N) * T / SAMPLES_PER_PERIOD).max() > 1e-9 * T:
        raise ReplayError(f"t: expected {SAMPLES_PER_PERIOD} equal steps per period of WK.f = {1 / T:g} Hz")
    return run


def period_knots(run: AuthorsRun, p: int) -> np.ndarray:
    """Their Delta of period p as knots (6, N_s + 1), checked to be that piecewise-linear function."""
    S, n = SAMPLES_PER_PERIOD, KNOT_INTERVALS
    samples = run.dang[:, p * S:(p + 1) * S + 1]
    knots = samples[:, ::S // n]
    s = np.arange(S + 1) / (S // n)
    fit = np.stack([np.interp(s, np.arange(n + 1), k) for k in knots])
    off = float(np.abs(fit - samples).max())
    if off > LINEAR_TOL_RAD:
        raise ReplayError(f"dang: period {p} is not piecewise linear over {n} intervals (off by {off:.2e} rad)")
    return knots


def weighted(a: np.ndarray, b: np.ndarray) -> float:
    """||W_x o (a - b)|| of two 18-vectors (docs/model.md §8; their Weights.OutputVariables)."""
    return float(np.linalg.norm(W_X * (np.asarray(a) - np.asarray(b))))


def replay_period(run: AuthorsRun, p: int, delta_rates: str, substeps: int) -> np.ndarray:
    """The 18-vector at the end of period p flown from their state at its start with their Delta
    (sixth control on psi_m, docs/model.md §8) and ``delta_rates`` (§3.3), ``substeps`` per period."""
    S, T = SAMPLES_PER_PERIOD, float(run.kinematics.T)
    t0 = float(run.t[p * S])
    delta = DeltaSchedule(period_knots(run, p)[None], t0, T / KNOT_INTERVALS, sixth="psi_m", rates=delta_rates)
    traj = simulate(make_model("paper"), run.kinematics, BodyState.from_vector(run.X[p * S]), 1, substeps,
                    delta=delta, t0_s=t0)
    if traj.status[0] is not None:
        raise ReplayError(f"period {p} ({delta_rates} the rates of Delta, {substeps} substeps): {traj.status[0]}")
    return traj.state_at(substeps).to_vector()[0]


def replay(run: AuthorsRun, substeps: tuple[int, ...] = SUBSTEPS) -> list[dict]:
    """Every period of the run, both kinematics, each number of substeps: one row per boundary as
    the JSON of ``./fwuav fig4-replay`` (kinematics, substeps, boundary, error, published_error,
    state_difference; errors weighted as docs/model.md §8, against their X_ref at the boundary)."""
    S = SAMPLES_PER_PERIOD
    rows = []
    for name, rates in KINEMATICS.items():
        for n in substeps:
            for p in range(run.periods):
                end = replay_period(run, p, rates, n)
                k = (p + 1) * S
                rows.append({"kinematics": name, "substeps": int(n), "boundary": p + 1,
                             "error": weighted(end, run.X_ref[k]),
                             "published_error": float(run.cost[(p + 1) * KNOT_INTERVALS]),
                             "state_difference": weighted(end, run.X[k])})
    return rows
