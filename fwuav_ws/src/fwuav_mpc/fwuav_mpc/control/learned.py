"""The learned controller: a small network distilled from the MPC by DAgger (``./fwuav train``,
studies/train.py), evaluated in plain numpy (docs/learned.md). No ROS, no training library.

At each period boundary it maps the tangent error dx (12,) against the reference X_d(0) (poincare.py:
x - x_d [m], log(R_d^T R) [rad], x_dot - x_dot_d [m/s], Omega - Omega_d [rad/s]) to the 6 (n_s - 1)
interior knots u of that period's Delta [rad] (ControlSetup.knots_from_interior):

    a_0 = (dx - x_mean) / x_scale,   a_l = tanh(a_{l-1} W_l + b_l) (hidden layers),
    u = clip(y_mean + y_scale * (a_{L-1} W_L + b_L), -bound_rad, bound_rad)

A policy file is one ``.npz`` (numpy's own format, read with allow_pickle=False): the arrays W_l,
b_l, the scalings, X_d(0) of the orbit it was trained on, and ``meta``, a JSON text with the plant
it was trained for (reference, variant, substeps per period, n_s, sixth control, delta_rates), the
expert and its settings, the training data's size and seed, the commit and the command that made it.
``LearnedController`` refuses a policy trained for another plant, naming the field that differs.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fwuav_sim.model.params import ParameterError

from fwuav_mpc.control.controller import Boundary, Command, Controller, ControllerError, ControlSetup
from fwuav_mpc.control.poincare import tangent_error

#: The format tag of a policy file (``meta["format"]``).
POLICY_FORMAT = "fwuav-policy/1"
#: The hidden layers' activation functions a policy may name.
ACTIVATIONS = {"tanh": np.tanh, "relu": lambda a: np.maximum(a, 0.0)}
#: The policy shipped with the package: trained for the paper's closed loop (docs/learned.md, provenance).
SHIPPED_POLICY = Path(__file__).resolve().parent.parent / "policies" / "paper.npz"
#: The plant fields a policy is trained for, as ``meta`` names them (each must equal the setup's).
PLANT_FIELDS = ("variant", "substeps_per_period", "n_s", "sixth_control", "delta_rates")
#: |X_d(0) - the policy's X_d(0)| accepted as the same orbit (the orbit file's digits, read twice).
ORBIT_TOL = 1e-12


@dataclass(frozen=True)
class Policy:
    """A trained policy (module docstring); validated on construction.

    weights: W_l (n_{l-1}, n_l) per layer, the last one linear; biases: b_l (n_l,);
    x_mean, x_scale: (12,) input scaling; y_mean, y_scale: (n_u,) output scaling;
    X_d0: (18,) the reference's boundary state it was trained on; bound_rad: |u| bound [rad];
    meta: the provenance (module docstring).
    """

    weights: tuple[np.ndarray, ...]
    biases: tuple[np.ndarray, ...]
    activation: str
    x_mean: np.ndarray
    x_scale: np.ndarray
    y_mean: np.ndarray
    y_scale: np.ndarray
    X_d0: np.ndarray
    bound_rad: float
    meta: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.activation not in ACTIVATIONS:
            raise ParameterError(f"activation: must be one of {', '.join(ACTIVATIONS)}, got {self.activation!r}")
        if not self.weights or len(self.weights) != len(self.biases):
            raise ParameterError(f"weights: {len(self.weights)} layers but {len(self.biases)} bias vectors")
        n = 12
        for i, (W, b) in enumerate(zip(self.weights, self.biases)):
            if W.ndim != 2 or W.shape[0] != n or b.shape != (W.shape[1],):
                raise ParameterError(f"layer {i}: W {W.shape} and b {b.shape} do not follow a layer of width {n}")
            n = W.shape[1]
        if self.x_mean.shape != (12,) or self.x_scale.shape != (12,) or np.any(self.x_scale <= 0):
            raise ParameterError("x_mean, x_scale: must be (12,) with x_scale > 0")
        if self.y_mean.shape != (n,) or self.y_scale.shape != (n,) or np.any(self.y_scale <= 0):
            raise ParameterError(f"y_mean, y_scale: must be ({n},) with y_scale > 0")
        if self.X_d0.shape != (18,):
            raise ParameterError(f"X_d0: must be (18,), got {self.X_d0.shape}")
        if not (0.0 < self.bound_rad <= 1.5):
            raise ParameterError(f"bound_rad: must be in (0, 1.5] rad, got {self.bound_rad!r}")
        arrays = (*self.weights, *self.biases, self.x_mean, self.x_scale, self.y_mean, self.y_scale, self.X_d0)
        if not all(np.all(np.isfinite(a)) for a in arrays):
            raise ParameterError("weights: a policy's arrays must be finite")

    @property
    def n_u(self) -> int:
        """Outputs: the interior knots of one period, 6 (n_s - 1)."""
        return int(self.y_mean.shape[0])

    @property
    def parameters(self) -> int:
        """Weights and biases in all."""
        return int(sum(W.size + b.size for W, b in zip(self.weights, self.biases)))


def network(policy: Policy, a: np.ndarray) -> np.ndarray:
    """The network on scaled inputs a (B, 12) -> scaled outputs (B, n_u): what the learning library fits."""
    act = ACTIVATIONS[policy.activation]
    for W, b in zip(policy.weights[:-1], policy.biases[:-1]):
        a = act(a @ W + b)
    return a @ policy.weights[-1] + policy.biases[-1]


def unclipped(policy: Policy, dx: np.ndarray) -> np.ndarray:
    """u (B, n_u) [rad] before the bound, from tangent errors dx (B, 12)."""
    return policy.y_mean + policy.y_scale * network(policy, (dx - policy.x_mean) / policy.x_scale)


def forward(policy: Policy, dx: np.ndarray) -> np.ndarray:
    """The policy: interior knots u (B, n_u) [rad], |u| <= bound_rad, of tangent errors dx (B, 12)."""
    return np.clip(unclipped(policy, dx), -policy.bound_rad, policy.bound_rad)


# -- the file -------------------------------------------------------------------------------------------

def save_policy(policy: Policy, path: Path) -> None:
    """Write ``policy`` to ``path`` (.npz), atomically."""
    path = Path(path)
    arrays = {f"W{i}": W for i, W in enumerate(policy.weights)} | {f"b{i}": b for i, b in enumerate(policy.biases)}
    meta = dict(policy.meta, format=POLICY_FORMAT, activation=policy.activation, bound_rad=policy.bound_rad,
                layers=len(policy.weights))
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.npz")
    np.savez(tmp, x_mean=policy.x_mean, x_scale=policy.x_scale, y_mean=policy.y_mean, y_scale=policy.y_scale,
             X_d0=policy.X_d0, meta=np.array(json.dumps(meta, sort_keys=True)), **arrays)
    os.replace(tmp, path)


def load_policy(path: str | Path) -> Policy:
    """The policy in ``path``; ControllerError (one line, naming the file) if it is not one."""
    path = Path(path).expanduser()
    if not path.is_file():
        raise ControllerError(f"learned: --policy {path}: no such file")
    try:
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            if meta.get("format") != POLICY_FORMAT:
                raise ValueError(f"format {meta.get('format')!r}, expected {POLICY_FORMAT!r}")
            n = int(meta["layers"])
            return Policy(tuple(z[f"W{i}"] for i in range(n)), tuple(z[f"b{i}"] for i in range(n)),
                          meta["activation"], z["x_mean"], z["x_scale"], z["y_mean"], z["y_scale"], z["X_d0"],
                          float(meta["bound_rad"]), meta)
    except ControllerError:
        raise
    except Exception as exc:  # not a policy file: whatever numpy or json raise, in one line
        raise ControllerError(f"learned: --policy {path}: not a policy file ({type(exc).__name__}: {exc})") from None


def plant_of(setup: ControlSetup) -> dict:
    """What a policy is trained for, of a setup (PLANT_FIELDS, the reference's name)."""
    return {"reference": setup.reference, "variant": setup.orbit.model.aero.variant,
            "substeps_per_period": setup.substeps_per_period, "n_s": setup.n_s,
            "sixth_control": setup.sixth_control, "delta_rates": setup.rates}


def mismatch(policy: Policy, setup: ControlSetup) -> str | None:
    """Why ``policy`` does not fit the plant of ``setup`` (the first field that differs), or None."""
    mine = plant_of(setup)
    for key in PLANT_FIELDS:
        if policy.meta.get(key) != mine[key]:
            return f"trained for {key} {policy.meta.get(key)!r}; the plant has {mine[key]!r}"
    if policy.n_u != 6 * (setup.n_s - 1):
        return f"made with {policy.n_u} outputs; the plant's period has {6 * (setup.n_s - 1)} interior knots"
    gap = float(np.abs(setup.X_ref[0] - policy.X_d0).max())
    if gap > ORBIT_TOL:
        return (f"trained on the orbit {policy.meta.get('reference')!r}; its X_d(0) differs from the plant's "
                f"reference {setup.reference!r} by {gap:.3g}")
    return None


class LearnedController(Controller):
    """The policy behind the controller interface: ``--controller learned [--policy FILE]``; the shipped
    policy (SHIPPED_POLICY) when no file is given. Keeps nothing between periods."""

    def __init__(self, setup: ControlSetup, policy: str | Path | Policy | None = None) -> None:
        super().__init__(setup)
        where = policy if isinstance(policy, Policy) else Path(policy or SHIPPED_POLICY)
        self.policy = policy if isinstance(policy, Policy) else load_policy(where)
        why = mismatch(self.policy, setup)
        if why:
            name = "the given policy" if isinstance(policy, Policy) else f"the policy {where}"
            raise ControllerError(f"learned: {name} was {why}")
        self.bound_rad = min(self.policy.bound_rad, setup.delta_bound_rad)

    def compute(self, boundary: Boundary) -> Command:
        if self.setup_of(boundary) is not self.setup:  # a path's period on another orbit than the training's
            raise ControllerError(f"learned: the policy flies its training reference {self.setup.reference} only, "
                                  f"not {boundary.reference.orbit} (train one for it: ./fwuav train)")
        dx = tangent_error(self.setup, boundary.state)
        u = np.clip(unclipped(self.policy, dx)[0], -self.bound_rad, self.bound_rad)
        return Command(self.setup.knots_from_interior(u), message=f"learned policy, |dx| {np.linalg.norm(dx):.3g}")
