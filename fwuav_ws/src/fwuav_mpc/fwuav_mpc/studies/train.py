"""DAgger imitation of the MPC (``./fwuav train``): the learned controller's policy (control/learned.py)
fitted to the expert's answers on the states its own flights visit (docs/learned.md). No ROS.

Round 0 flies the expert itself on ``runs_per_round`` perturbed flights drawn like the campaign's
(studies/campaign.py: the preset's block sizes, scales round-robin by run id); round r >= 1 flies the
policy fitted after round r - 1 on new perturbed flights, and asks the expert for its answer at every
period boundary those flights reached (the label: that period's interior Delta knots). After each
round the policy is refitted, from the same initial weights, on every label so far (the aggregate).
Labelling is one pure task per flight on the project's Dask engine (fwuav_sim/engine.py); each
flight's labels are written as it finishes, so a Ctrl-C or a kill loses only the flights in flight.

Reproducible from ``seed``: flight r of round k draws its perturbation from
SeedSequence([TRAIN_STREAM, seed, k, r]) (never a campaign's stream, [seed, r]); the expert has no
random element; the fit (scikit-learn's MLPRegressor, L-BFGS, a budget of ``fit_iterations``
iterations, not time) starts from weights drawn from ``seed`` and runs on one BLAS thread, on the
aggregate sorted by (round, run). The only import of the learning library is in ``fit``.
"""
from __future__ import annotations

import json
import math
import os
import shlex
import subprocess
import sys
import time
import warnings
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

import numpy as np

from fwuav_mpc.control.learned import Policy, forward, load_policy, plant_of, save_policy
from fwuav_mpc.control.perturbation import MPC_STUDY_BLOCKS, draw, perturbed_state
from fwuav_mpc.studies.campaign import PRESETS, orbit_block_maxima, plant, solver_settings

#: The first entropy word of every training flight's random stream: never a campaign's ([seed, run]).
TRAIN_STREAM = 0x66777561
#: The experts a policy imitates (built-in controllers with their default settings).
EXPERTS = ("rt-mpc", "mpc")
#: What a training folder holds: its settings, the labels per round and flight, the policy after each
#: round, the final policy and the report.
CONFIG, LABELS, ROUNDS, POLICY, REPORT = "train.json", "labels", "rounds", "policy.npz", "training.json"
#: What the fit's loss compares: 'effect', the first-order effect of the knots on the next boundary,
#: W B u in the directions of the orbit's singular vectors, each weighted by max(s_i, EFFECT_FLOOR)
#: (fit_network); 'knots', the 54 knot values themselves.
TARGETS = ("effect", "knots")
#: The smallest weight of a direction in the 'effect' loss: s_1 / 25 of the orbit's W B (s_1 = 535).
EFFECT_FLOOR = 20.0
#: A flight is stabilised when its weighted error at the last boundary is at most this (the campaign's default).
TOLERANCE = 0.05


class TrainError(ValueError):
    """A training setting is refused before any work; the message names the flag."""


@dataclass(frozen=True)
class TrainConfig:
    """What decides the policy (``rounds`` only says how far to go: a folder trained for fewer rounds
    is continued). Validated on construction; TrainError names the flag."""

    rounds: int = 6
    runs_per_round: int = 200
    seed: int = 0
    periods: int = 12
    preset: str = "small"
    scales: tuple[float, ...] = ()  #: () = the preset's
    variant: str = "paper"
    expert: str = "rt-mpc"
    expert_lam: float = 0.3  #: the rt-mpc expert's lam (RealTimeOptions.lam); its other settings are the defaults
    hidden: tuple[int, ...] = (64, 64)
    activation: str = "tanh"
    alpha: float = 0.1  #: L2 penalty of the fit (on the scaled problem)
    fit_iterations: int = 1500  #: L-BFGS iterations at most per fit: the fit's work budget
    targets: str = "effect"  #: what the fit's loss compares (TARGETS)
    label_max_error: float = 3.0  #: labels at states with ||W dx|| above this are left out of the fit (aggregate)

    def __post_init__(self) -> None:
        checks = [
            ("--rounds", isinstance(self.rounds, int) and 1 <= self.rounds <= 100, "an integer in [1, 100]"),
            ("--runs-per-round", isinstance(self.runs_per_round, int) and 1 <= self.runs_per_round <= 100_000,
             "an integer in [1, 100000]"),
            ("--seed", isinstance(self.seed, int) and 0 <= self.seed < 2**31, "an integer in [0, 2^31)"),
            ("--periods", isinstance(self.periods, int) and 1 <= self.periods <= 1000, "an integer in [1, 1000]"),
            ("--preset", self.preset in PRESETS, f"one of {', '.join(PRESETS)}"),
            ("--scales", all(math.isfinite(s) and s > 0 for s in self.scales), "finite numbers > 0"),
            ("--variant", self.variant in ("paper", "consistent"), "paper or consistent"),
            ("--expert", self.expert in EXPERTS, f"one of {', '.join(EXPERTS)}"),
            ("--expert-lam", math.isfinite(self.expert_lam) and 0 < self.expert_lam <= 100, "a number in (0, 100]"),
            ("--hidden", len(self.hidden) >= 1 and all(isinstance(h, int) and 1 <= h <= 1024 for h in self.hidden),
             "one or more layer widths in [1, 1024]"),
            ("--activation", self.activation in ("tanh", "relu"), "tanh or relu"),
            ("--alpha", math.isfinite(self.alpha) and 0 <= self.alpha <= 10, "a number in [0, 10]"),
            ("--targets", self.targets in TARGETS, f"one of {', '.join(TARGETS)}"),
            ("--label-max-error", math.isfinite(self.label_max_error) and self.label_max_error > 0, "a number > 0"),
            ("--fit-iterations", isinstance(self.fit_iterations, int) and 1 <= self.fit_iterations <= 100_000,
             "an integer in [1, 100000]"),
        ]
        for flag, ok, want in checks:
            if not ok:
                value = getattr(self, flag[2:].replace("-", "_"))
                raise TrainError(f"{flag} {value!r}: expected {want}")

    @property
    def scales_used(self) -> tuple[float, ...]:
        return tuple(self.scales) or PRESETS[self.preset].scales

    @property
    def block_sizes(self) -> tuple[float, ...]:
        return MPC_STUDY_BLOCKS if PRESETS[self.preset].blocks == "mpc-study" else orbit_block_maxima(self.variant)

    def to_json(self) -> dict:
        d = asdict(self)
        d["scales"], d["hidden"] = list(self.scales_used), list(self.hidden)
        d["expert_settings"] = self.expert_settings
        return d

    @property
    def expert_settings(self) -> str:
        """The expert's settings as sorted JSON (campaign.solver_settings, with expert_lam for rt-mpc)."""
        if self.expert != "rt-mpc":
            return solver_settings(self.expert, 40)
        from fwuav_mpc.control.realtime import RealTimeOptions

        return json.dumps(asdict(RealTimeOptions(lam=self.expert_lam)), sort_keys=True)


def config_from_json(d: dict) -> TrainConfig:
    d = {f.name: d[f.name] for f in fields(TrainConfig) if f.name in d}
    return TrainConfig(**{**d, "scales": tuple(d.get("scales", ())), "hidden": tuple(d.get("hidden", (64, 64)))})


# -- one flight (on a worker) -------------------------------------------------------------------------

def perturbation(cfg: TrainConfig, round_: int, run_id: int) -> np.ndarray:
    """(12,) the initial perturbation of flight ``run_id`` of round ``round_`` (module docstring)."""
    rng = np.random.default_rng(np.random.SeedSequence([TRAIN_STREAM, cfg.seed, round_, run_id]))
    scales = cfg.scales_used
    return draw(rng, cfg.block_sizes, scales[run_id % len(scales)])


_EXPERT: dict = {}


def _expert(cfg: TrainConfig):
    """(orbit, setup, expert controller) per worker process, built once."""
    key = (cfg.variant, cfg.expert, cfg.expert_settings)
    if key not in _EXPERT:
        from fwuav_mpc.control.realtime import RealTimeOptions
        from fwuav_mpc.control.registry import make_controller

        orbit, setup = plant(cfg.variant)
        options = {"options": RealTimeOptions(**json.loads(cfg.expert_settings))} if cfg.expert == "rt-mpc" else {}
        _EXPERT[key] = (orbit, setup, make_controller(cfg.expert, setup, **options))
    return _EXPERT[key]


def interior(command) -> np.ndarray:
    """The 6 (n_s - 1) interior knots of a command, in knots_from_interior's order."""
    return np.asarray(command.delta, dtype=float)[:, 1:-1].reshape(-1)


def label_flight(item: tuple[TrainConfig, int, int, Policy | None]) -> dict:
    """One flight of a round and its labels: the pilot (the expert in round 0, else ``policy``) flies
    ``periods`` periods from the flight's perturbed state; every boundary it answered is labelled with
    the expert's answer there. Pure in the item. Returns the tangent errors dx (n, 12), the expert's
    knots u (n, n_u), the pilot's u_pilot (n, n_u), the flight's errors and status; a boundary the
    expert answers with success false (every start left the envelope) is left out."""
    from fwuav_mpc.control.controller import compute_checked
    from fwuav_mpc.control.learned import LearnedController
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.poincare import tangent_error

    cfg, round_, run_id, policy = item
    orbit, setup, expert = _expert(cfg)
    expert.reset()
    pilot = expert if policy is None else LearnedController(setup, policy)
    d = perturbation(cfg, round_, run_id)
    flight = fly(pilot, cfg.periods, replace(orbit, state0=perturbed_state(orbit.state0, d)))
    n_u = 6 * (setup.n_s - 1)
    dx, u, u_pilot, refused = [], [], [], 0
    for b, flown in zip(flight.boundaries, flight.commands):
        if policy is None:
            label = flown
        else:
            expert.reset()
            label = compute_checked(expert, b, cfg.expert)
        if not label.success:
            refused += 1
            continue
        dx.append(tangent_error(setup, b.state)[0])
        u.append(interior(label))
        u_pilot.append(interior(flown))
    as_array = lambda rows, n: np.array(rows, dtype=float).reshape(-1, n)  # noqa: E731
    return {"round": round_, "run_id": run_id, "dx": as_array(dx, 12), "u": as_array(u, n_u),
            "u_pilot": as_array(u_pilot, n_u), "errors": np.array(flight.padded_errors(cfg.periods)),
            "status": flight.status or "", "refused": refused}


# -- the folder ---------------------------------------------------------------------------------------------

def label_path(out: Path, round_: int, run_id: int) -> Path:
    return out / LABELS / f"round-{round_:02d}" / f"run-{run_id:06d}.npz"


def round_policy_path(out: Path, round_: int) -> Path:
    return out / ROUNDS / f"round-{round_:02d}.npz"


def write_labels(out: Path, result: dict) -> None:
    path = label_path(out, result["round"], result["run_id"])
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.npz")
    np.savez(tmp, dx=result["dx"], u=result["u"], u_pilot=result["u_pilot"], errors=result["errors"],
             status=np.array(result["status"]), refused=np.array(result["refused"]))
    os.replace(tmp, path)


def read_labels(out: Path, round_: int, run_id: int) -> dict:
    with np.load(label_path(out, round_, run_id), allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


def done_runs(out: Path, round_: int, runs: int) -> set[int]:
    return {r for r in range(runs) if label_path(out, round_, r).is_file()}


def check_dir(out: Path, cfg: TrainConfig) -> None:
    """Refuse (TrainError) a POLICY_DIR that holds a training with other settings (any but ``rounds``),
    or other files. Reads only."""
    config = out / CONFIG
    if config.exists():
        old = json.loads(config.read_text())["config"]
        new = cfg.to_json()
        for key in new:
            if key != "rounds" and old.get(key) != new[key]:
                raise TrainError(f"-o {out}: holds a training with {key} = {old.get(key)!r}, not {new[key]!r}; "
                                 f"use another -o POLICY_DIR or the same settings")
    elif out.exists() and any(out.iterdir()):
        raise TrainError(f"-o {out}: exists and is not a training folder (no {CONFIG})")


def prepare_dir(out: Path, cfg: TrainConfig) -> None:
    check_dir(out, cfg)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / f".{CONFIG}.tmp"
    tmp.write_text(json.dumps({"config": cfg.to_json()}, indent=2) + "\n")
    os.replace(tmp, out / CONFIG)


# -- the fit ------------------------------------------------------------------------------------------------

def aggregate(out: Path, rounds: int, runs: int, label_max_error: float = math.inf) -> tuple[np.ndarray, np.ndarray]:
    """(dx (N, 12), u (N, n_u)): the labels of rounds 0..rounds-1, sorted by (round, run), at states whose
    weighted tangent error ||W dx|| (poincare.TANGENT_WEIGHTS) is at most ``label_max_error``: beyond it a
    flight is diverging (the campaign's initial errors are below ~2), the expert's answers there are its
    clipped last attempts, and their spread would set the input scaling for the states that matter."""
    from fwuav_mpc.control.poincare import TANGENT_WEIGHTS

    parts = [read_labels(out, k, r) for k in range(rounds) for r in range(runs)]
    dx, u = np.concatenate([p["dx"] for p in parts]), np.concatenate([p["u"] for p in parts])
    keep = np.linalg.norm(TANGENT_WEIGHTS * dx, axis=1) <= label_max_error
    return dx[keep], u[keep]


def target_rms(policy: Policy, dx: np.ndarray, u: np.ndarray, cfg: TrainConfig) -> float:
    """RMS of the fit's targets (targets_of) of policy(dx) against those of u: the loss the fit lowers
    (without its penalty), in the targets' own units (the 'effect' targets: weighted error)."""
    return float(np.sqrt(np.mean((targets_of(forward(policy, dx), cfg)[0] - targets_of(u, cfg)[0]) ** 2)))


def imitation_rms(policy: Policy, dx: np.ndarray, u: np.ndarray) -> float:
    """RMS [rad] over samples and knots of policy(dx) - u: the imitation loss as it is reported."""
    return float(np.sqrt(np.mean((forward(policy, dx) - u) ** 2)))


def effect_basis(cfg: TrainConfig) -> tuple[np.ndarray, np.ndarray]:
    """(V (n_u, 12), w (12,)): the right singular vectors of W B at the orbit (poincare.cached_jacobians)
    and the weights max(s_i, EFFECT_FLOOR) of the 'effect' targets y = w o (V^T u)."""
    from fwuav_mpc.control.poincare import TANGENT_WEIGHTS, cached_jacobians

    _, setup = plant(cfg.variant)
    _, B = cached_jacobians(setup)
    _, s, Vt = np.linalg.svd(TANGENT_WEIGHTS[:, None] * B, full_matrices=False)
    return Vt.T.copy(), np.maximum(s, EFFECT_FLOOR)


def targets_of(u: np.ndarray, cfg: TrainConfig) -> tuple[np.ndarray, np.ndarray]:
    """(y (N, m), Q (m, n_u)): the fit's targets of the knots u (N, n_u) and the linear map back, u = y Q."""
    if cfg.targets == "knots":
        return u, np.eye(u.shape[1])
    V, w = effect_basis(cfg)
    return (u @ V) * w, (V / w).T


def fit_network(dx: np.ndarray, u: np.ndarray, cfg: TrainConfig, fit_iterations: int | None = None):
    """(the fitted scikit-learn MLPRegressor, (x_mean, x_scale), (y_mean, y_scale, Q)): inputs scaled to
    zero mean and unit variance per coordinate; targets y (targets_of) to zero mean and one common scale,
    so that the loss is the mean squared target error rescaled; L2 penalty ``alpha``; L-BFGS for at most
    ``fit_iterations`` iterations (default cfg's) from weights drawn from ``seed``, on one BLAS thread.
    The knots are u = (y_mean + y_scale * prediction) Q."""
    from sklearn.exceptions import ConvergenceWarning
    from sklearn.neural_network import MLPRegressor
    from threadpoolctl import threadpool_limits

    y, Q = targets_of(u, cfg)
    x_mean, x_std = dx.mean(0), dx.std(0)
    x_scale = np.where(x_std > 1e-12, x_std, 1.0)
    y_mean = y.mean(0)
    y_std = float((y - y_mean).std())
    y_scale = y_std if y_std > 1e-12 else 1.0
    iterations = fit_iterations or cfg.fit_iterations
    mlp = MLPRegressor(hidden_layer_sizes=cfg.hidden, activation=cfg.activation, solver="lbfgs", alpha=cfg.alpha,
                       max_iter=iterations, max_fun=10 * iterations, tol=0.0, random_state=cfg.seed)
    with threadpool_limits(limits=1), warnings.catch_warnings():
        warnings.simplefilter("ignore", ConvergenceWarning)  # the budget is iterations: reaching it is the plan
        mlp.fit((dx - x_mean) / x_scale, (y - y_mean) / y_scale)
    return mlp, (x_mean, x_scale), (y_mean, y_scale, Q)


def policy_of(mlp, x_scaling, y_map, cfg: TrainConfig, meta: dict) -> Policy:
    """The Policy of a fitted MLPRegressor: its layers, with the map back to the knots,
    u = (y_mean + y_scale * (a W_L + b_L)) Q, folded into the last layer (W_L y_scale Q, (y_mean +
    y_scale b_L) Q), so that the file holds plain layers and a unit output scaling."""
    import sklearn

    _, setup = plant(cfg.variant)
    y_mean, y_scale, Q = y_map
    W = [np.asarray(a, dtype=float) for a in mlp.coefs_]
    b = [np.asarray(a, dtype=float) for a in mlp.intercepts_]
    W[-1], b[-1] = (W[-1] * y_scale) @ Q, (y_mean + y_scale * b[-1]) @ Q
    n_u = Q.shape[1]
    meta = dict(meta, fit_iterations_done=int(mlp.n_iter_), learning_library=f"scikit-learn {sklearn.__version__}")
    return Policy(tuple(W), tuple(b), cfg.activation, *x_scaling, np.zeros(n_u), np.ones(n_u),
                  setup.X_ref[0].copy(), 0.2, meta)


def fit(dx: np.ndarray, u: np.ndarray, cfg: TrainConfig, meta: dict, fit_iterations: int | None = None) -> Policy:
    """The policy fitted to the labels dx (N, 12) -> u (N, n_u) (fit_network, policy_of)."""
    mlp, x_scaling, y_map = fit_network(dx, u, cfg, fit_iterations)
    return policy_of(mlp, x_scaling, y_map, cfg, meta)


def commit() -> str:
    """The git commit of the checkout (FWUAV_ROOT), with ``+changes`` if the tree differs from it."""
    root = os.environ.get("FWUAV_ROOT") or str(Path(__file__).resolve().parents[5])
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"
    return head + ("+changes" if dirty else "")


def provenance(cfg: TrainConfig, rounds: int, samples: int, command: str) -> dict:
    """The policy file's meta: the plant it is for, the expert, the data and how it was made."""
    _, setup = plant(cfg.variant)
    return {**plant_of(setup), "expert": cfg.expert, "expert_settings": cfg.expert_settings,
            "training": {**cfg.to_json(), "rounds": rounds}, "samples": samples, "flights": rounds * cfg.runs_per_round,
            "seed": cfg.seed, "commit": commit(), "command": command}


# -- the training (client side) -----------------------------------------------------------------------------

def _round_report(out: Path, round_: int, runs: int) -> dict:
    """What the pilot of a round did: its flights' outcomes and how far its answers were from the expert's."""
    parts = [read_labels(out, round_, r) for r in range(runs)]
    final = np.array([p["errors"][-1] for p in parts])
    left = np.array([bool(str(p["status"])) for p in parts])
    u = np.concatenate([p["u"] for p in parts])
    u_pilot = np.concatenate([p["u_pilot"] for p in parts])
    return {"round": round_, "pilot": "expert" if round_ == 0 else f"policy of round {round_ - 1}", "flights": runs,
            "labels": int(len(u)), "refused_labels": int(sum(int(p["refused"]) for p in parts)),
            "fraction_stabilised": float(np.mean(np.isfinite(final) & (final <= TOLERANCE))),
            "fraction_left_envelope": float(np.mean(left)),
            "pilot_vs_expert_rms_rad": float(np.sqrt(np.mean((u_pilot - u) ** 2))) if len(u) else None}


def fly_round(cfg: TrainConfig, out: Path, engine, round_: int, policy: Policy | None, hint: str) -> int | None:
    """The missing flights of one round, labelled on the engine; None when all are in, else an exit code."""
    from fwuav_sim.engine import Progress

    done = done_runs(out, round_, cfg.runs_per_round)  # once: it looks at every label file
    todo = [r for r in range(cfg.runs_per_round) if r not in done]
    already = cfg.runs_per_round - len(todo)
    pilot = f"the expert ({cfg.expert})" if policy is None else f"the policy of round {round_ - 1}"
    print(f"fwuav train: round {round_}: {cfg.runs_per_round} flights of {cfg.periods} periods flown by {pilot}"
          f"{', labelled by the expert' if policy is not None else ''} ({already} already in {out / LABELS}, "
          f"{len(todo)} to fly)", flush=True)
    progress = Progress(cfg.runs_per_round, "flights", already=already)
    progress.show(force=True)
    errors = []
    try:
        for done in engine.map_unordered(label_flight, [(cfg, round_, r, policy) for r in todo],
                                         key_prefix=f"fwuav-label-{round_}"):
            if done.error is None:
                write_labels(out, done.result)
            else:
                errors.append(f"round {round_} flight {done.item[2]}: {done.error}")
            progress.update(failed=done.error is not None)
    except KeyboardInterrupt:
        progress.close()
        print(f"\nfwuav train: interrupted in round {round_}; the labels of "
              f"{len(done_runs(out, round_, cfg.runs_per_round))} of its {cfg.runs_per_round} flights are kept in "
              f"{out / LABELS}. Resume with:\n  {hint}", file=sys.stderr, flush=True)
        return 130
    progress.close()
    if errors:
        print(f"fwuav train: {len(errors)} flights failed (their labels are missing), e.g. {errors[0]}\n"
              f"Rerun to retry them:\n  {hint}", file=sys.stderr, flush=True)
        return 1
    return None


def run_training(cfg: TrainConfig, out: Path, engine, hint: str, command: str) -> int:
    """Every round of ``cfg`` into ``out`` on a started Engine (module docstring). Exit code."""
    print(f"fwuav train: DAgger, {cfg.rounds} rounds x {cfg.runs_per_round} flights, expert {cfg.expert}, preset "
          f"{cfg.preset} (scales {' '.join(f'{s:g}' for s in cfg.scales_used)}), seed {cfg.seed}, network 12 -> "
          f"{' -> '.join(map(str, cfg.hidden))} -> 54 ({cfg.activation}); {engine.describe()}", flush=True)
    t_start = time.perf_counter()
    policy, report = None, []
    for k in range(cfg.rounds):
        t0 = time.perf_counter()
        code = fly_round(cfg, out, engine, k, policy, hint)
        if code is not None:
            return code
        t_label = time.perf_counter() - t0
        row = _round_report(out, k, cfg.runs_per_round)
        dx, u = aggregate(out, k + 1, cfg.runs_per_round, cfg.label_max_error)
        path = round_policy_path(out, k)
        t0 = time.perf_counter()
        if path.is_file():  # fitted before an interruption: the same data, the same fit
            policy = load_policy(path)
        else:
            print(f"fwuav train: round {k}: fitting on {len(u)} labels (L-BFGS, at most {cfg.fit_iterations} "
                  f"iterations) ...", flush=True)
            try:
                policy = fit(dx, u, cfg, provenance(cfg, k + 1, len(u), command))
            except KeyboardInterrupt:
                print(f"\nfwuav train: interrupted while fitting round {k}; its labels are kept. Resume with:\n"
                      f"  {hint}", file=sys.stderr, flush=True)
                return 130
            path.parent.mkdir(parents=True, exist_ok=True)
            save_policy(policy, path)
        rms, spread = imitation_rms(policy, dx, u), float(np.sqrt(np.mean((u - u.mean(0)) ** 2)))
        row.update({"aggregate_labels": int(len(u)), "imitation_rms_rad": rms, "label_spread_rms_rad": spread,
                    f"target_rms_{cfg.targets}": target_rms(policy, dx, u, cfg),
                    "fit_iterations_done": policy.meta.get("fit_iterations_done"), "label_wall_s": t_label,
                    "fit_wall_s": time.perf_counter() - t0})
        report.append(row)
        pvse = row["pilot_vs_expert_rms_rad"]
        print(f"fwuav train: round {k}: pilot stabilised {row['fraction_stabilised']:.2f} of its flights "
              f"(left the envelope {row['fraction_left_envelope']:.2f}), pilot vs expert {pvse:.4f} rad RMS; "
              f"fit on {len(u)} labels: imitation {rms:.4f} rad RMS (labels spread {spread:.4f}), "
              f"{row['fit_iterations_done']} iterations", flush=True)
    save_policy(policy, out / POLICY)
    paper = paper_flight(policy, cfg)
    doc = {"config": cfg.to_json(), "rounds": report, "policy": str(out / POLICY), "parameters": policy.parameters,
           "samples": policy.meta["samples"], "commit": policy.meta["commit"], "command": command,
           "paper_initial_errors": paper, "wall_s_this_session": time.perf_counter() - t_start}
    (out / REPORT).write_text(json.dumps(doc, indent=2, allow_nan=False) + "\n")
    shown = " ".join(f"{e:.4f}" if e is not None else "left-the-envelope" for e in paper)
    print(f"fwuav train: policy {out / POLICY} ({policy.parameters} parameters, {policy.meta['samples']} labels); "
          f"from the paper's initial state the weighted error at 0T..6T: {shown}; report {out / REPORT}", flush=True)
    return 0


def paper_flight(policy: Policy, cfg: TrainConfig, periods: int = 6) -> list[float | None]:
    """The weighted error at the boundaries of the paper's closed loop flown by ``policy``."""
    from fwuav_mpc.control.learned import LearnedController
    from fwuav_mpc.control.loop import fly

    _, setup = plant(cfg.variant)
    errors = fly(LearnedController(setup, policy), periods).padded_errors(periods)
    return [e if math.isfinite(e) else None for e in errors]


def command_line() -> str:
    """The command that made the policy, as a user would type it again."""
    args = sys.argv[1:] if sys.argv[1:2] == ["train"] else sys.argv
    return "./fwuav " + " ".join(shlex.quote(a) for a in args)
