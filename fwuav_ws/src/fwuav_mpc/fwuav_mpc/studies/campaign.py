"""The robustness campaign (``./fwuav campaign``): many closed-loop flights from perturbed initial
states, on Dask (fwuav_sim/engine.py), one Parquet row per run. No ROS.

Each run starts on the reference hover orbit (docs/model.md §7) perturbed as the authors drew it:
for each block (position, attitude, velocity, angular velocity) a direction with components
uniform in [-1, 1], normalised, times a magnitude uniform in [0, 1], times the block's size and
the run's scale; the attitude as R_d exp(dtheta^). The random stream of a run derives from
(seed, run id) only (numpy SeedSequence), so the table does not depend on the number of workers
or on the order runs finish. Then it flies ``periods`` periods with the MPC (in process: Session +
MpcSolver, the loop of studies/bench.py) or open loop (Delta = 0), recording the weighted error
||W_x o (X - X_d)|| at every period boundary.

The MPC solver's budget is work (iterations ``mpc_iterations`` and its default difference-Jacobian
limit), so a run's result does not depend on machine load; its wall-clock cap is made huge so that
it can never bind in a campaign (docs/model.md §8.1).
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

import numpy as np

from fwuav_sim.estimation.onboard import Sensing, rms_by_component
from fwuav_sim.model.sensors import SensorConfig
from fwuav_sim.scenario import REFERENCE, ScenarioError, load_wind, with_wind
from fwuav_sim.path import PathError
from fwuav_sim.studies.family import held_orbit, held_orbit_file

from fwuav_mpc.control.perturbation import MPC_STUDY_BLOCKS, draw, perturbed_state
from fwuav_mpc.control.problem import WEIGHTINGS
from fwuav_mpc.studies.campaign_figures import write_outputs

BLOCKS = ("x", "theta", "x_dot", "Omega")
PERTURBATION_COLUMNS = [f"d{b}_{i}" for b in BLOCKS for i in range(3)]
WALL_COLUMNS = ("solve_time_median_s", "solve_time_max_s")  #: wall-clock measurements: not compared
TABLE, PARTS, CONFIG = "runs.parquet", "parts", "campaign.json"
HUGE_BUDGET_S = 1e9


class CampaignError(ValueError):
    """A campaign setting is refused before any work; the message names it."""


@dataclass(frozen=True)
class Preset:
    description: str
    blocks: str  #: 'mpc-study' (fixed sizes) or 'orbit' (fractions of the orbit's maxima)
    scales: tuple[float, ...]


PRESETS = {
    "small": Preset("the MPC study's block sizes at scales 0.25, 0.5, 1 (default; minutes here)", "mpc-study",
                    (0.25, 0.5, 1.0)),
    "mpc-study": Preset("the authors' MPC Monte Carlo: 0.025 m, 0.25 rad, 0.1 m/s, 1 rad/s", "mpc-study", (1.0,)),
    "learned-study": Preset("the authors' later study: 0.2 max|x_d|, 2.86 deg, 0.05 max|x_dot_d|, 0.05 max|Omega_d| "
                            "over the orbit, times logspace(1, -2, 13)", "orbit",
                            tuple(float(s) for s in np.logspace(1, -2, 13))),
}


@dataclass(frozen=True)
class CampaignConfig:
    """Everything that decides the table (``runs`` only says how many rows are wanted)."""

    preset: str
    block_sizes: tuple[float, float, float, float]  #: x [m], theta [rad], x_dot [m/s], Omega [rad/s]
    scales: tuple[float, ...]
    periods: int
    controller: str
    variant: str
    seed: int
    tolerance: float  #: stabilised: weighted error at the last boundary <= tolerance
    mpc_iterations: int
    weighting: str = WEIGHTINGS[0]  #: the MPC cost's knot weights (problem.py)
    mpc_solver: str = ""  #: the MPC's SolverOptions or the real-time MPC's RealTimeOptions as sorted JSON (solver_settings)
    controller_source: str = ""  #: sha256 of a MODULE:CLASS / file.py:CLASS controller's file or of the learned policy ("" built in)
    policy: str = ""  #: the learned controller's policy file ("" the shipped one, or another controller)
    #: The wind axis (docs/wind.md): run r flies in winds[(r // len(scales)) % len(winds)] (scenario.load_wind's
    #: specs; "" still air), from the perturbed orbit held in its steady x-z part (family.held_orbit; the
    #: controller is told that part). ("",): still air only, and the table has no wind column.
    winds: tuple[str, ...] = ("",)
    #: what the controller is told (docs/sensing.md): "true", the true state; "noisy", the estimate of the
    #: default sensors (Flappy's figures), run r's noise from sensor_seed(seed, r)
    sensing: str = "true"

    def to_json(self) -> dict:
        d = asdict(self)
        d["block_sizes"], d["scales"], d["winds"] = list(self.block_sizes), list(self.scales), list(self.winds)
        if self.winds == ("",):
            del d["winds"]  # a still-air campaign's config reads as before the axis
        if self.sensing == "true":
            del d["sensing"]  # and one on the true state as before sensing
        return d

    @staticmethod
    def from_json(d: dict) -> "CampaignConfig":
        d = dict(d)
        d["block_sizes"], d["scales"] = tuple(d["block_sizes"]), tuple(d["scales"])
        d["winds"] = tuple(d.get("winds", ("",)))
        d.setdefault("sensing", "true")
        d.setdefault("weighting", "paper")  # a campaign written before the weighting was a setting used the paper's
        d.setdefault("mpc_solver", NOT_RECORDED if d["controller"] == "mpc" else "")
        return CampaignConfig(**d)


#: mpc_solver of a campaign written before the solver's settings were recorded: never resumed.
NOT_RECORDED = "not recorded (written before the solver settings were part of a campaign)"


def solver_settings(controller: str, mpc_iterations: int) -> str:
    """The MPC's SolverOptions of a campaign as sorted JSON: the controller's defaults with
    ``mpc_iterations`` and a wall-clock cap so large that it never binds (HUGE_BUDGET_S); the
    real-time MPC's RealTimeOptions (its defaults); "" for any other controller."""
    if controller == "rt-mpc":
        from fwuav_mpc.control.realtime import RealTimeOptions

        return json.dumps(asdict(RealTimeOptions()), sort_keys=True)
    if controller != "mpc":
        return ""
    from fwuav_mpc.control.solver import SolverOptions

    return json.dumps(asdict(SolverOptions(max_iterations=mpc_iterations, time_budget_s=HUGE_BUDGET_S)),
                      sort_keys=True)


def orbit_block_maxima(variant: str) -> tuple[float, float, float, float]:
    """The later study's block sizes: 0.2 max|x_d|, 2.86 deg, 0.05 max|x_dot_d|, 0.05 max|Omega_d|
    over one period of the reference orbit (norms at every substep)."""
    from fwuav_sim.model.simulate import simulate
    from fwuav_sim.scenario import load_scenario

    orbit = load_scenario(REFERENCE[variant])
    tr = simulate(orbit.model, orbit.kinematics, orbit.state0, 1, orbit.substeps_per_period)
    mx = lambda a: float(np.linalg.norm(a[0], axis=-1).max())  # noqa: E731
    return (0.2 * mx(tr.x), float(np.deg2rad(2.86)), 0.05 * mx(tr.x_dot), 0.05 * mx(tr.Omega))


def controller_spec(spec: str) -> tuple[str, str]:
    """(spec with a file path made absolute, sha256 of the controller's source file or "" for a
    built-in one); CampaignError if it does not load (controller.load_controller)."""
    from fwuav_mpc.control.controller import ControllerError
    from fwuav_mpc.control.registry import BUILT_IN, load_controller

    if spec in BUILT_IN:
        return spec, ""
    where, _, name = spec.rpartition(":")
    if where.endswith(".py") or "/" in where:
        spec = f"{Path(where).expanduser().resolve()}:{name}"
    try:
        cls = load_controller(spec)
    except ControllerError as exc:
        raise CampaignError(f"--controller {exc}") from None
    source = sys.modules[cls.__module__].__file__
    return spec, hashlib.sha256(Path(source).read_bytes()).hexdigest() if source else ""


def policy_source(controller: str, policy: str | None) -> tuple[str, str]:
    """(the policy file made absolute or "", sha256 of the policy the learned controller flies, the shipped
    one when none is given); CampaignError for --policy with another controller or a missing file."""
    if controller != "learned":
        if policy:
            raise CampaignError(f"--policy: the learned controller's policy, for --controller learned only "
                                f"(the controller is {controller})")
        return "", ""
    from fwuav_mpc.control.learned import SHIPPED_POLICY

    path = Path(policy).expanduser().resolve() if policy else SHIPPED_POLICY
    if not path.is_file():
        raise CampaignError(f"--policy {policy}: no such file")
    return (str(path) if policy else ""), hashlib.sha256(path.read_bytes()).hexdigest()


def make_config(preset: str, scales=None, periods: int = 12, controller: str = "rt-mpc", variant: str = "paper",
                seed: int = 0, tolerance: float = 0.05, mpc_iterations: int = 40,
                weighting: str = WEIGHTINGS[0], policy: str | None = None, winds=None,
                sensing: str = "true") -> CampaignConfig:
    """A validated config; CampaignError names the first bad setting."""
    if preset not in PRESETS:
        raise CampaignError(f"--preset {preset!r}: unknown (known: {', '.join(PRESETS)})")
    controller, source = controller_spec(controller)
    policy, policy_sha = policy_source(controller, policy)
    source = source or policy_sha
    if variant not in REFERENCE:
        raise CampaignError(f"--variant {variant!r}: expected one of {', '.join(REFERENCE)}")
    scales = tuple(float(s) for s in (PRESETS[preset].scales if not scales else scales))
    for s in scales:
        if not (math.isfinite(s) and s > 0):
            raise CampaignError(f"--scales {s!r}: every scale must be a finite number > 0")
    if len(set(scales)) != len(scales):
        raise CampaignError(f"--scales {' '.join(f'{s:g}' for s in scales)}: repeated scale")
    if not isinstance(periods, int) or periods < 1:
        raise CampaignError(f"--periods {periods!r}: expected an integer >= 1")
    if not isinstance(seed, int) or seed < 0:
        raise CampaignError(f"--seed {seed!r}: expected an integer >= 0")
    if not (math.isfinite(tolerance) and tolerance > 0):
        raise CampaignError(f"--tolerance {tolerance!r}: expected a finite number > 0")
    if not isinstance(mpc_iterations, int) or mpc_iterations < 1:
        raise CampaignError(f"--mpc-iterations {mpc_iterations!r}: expected an integer >= 1")
    if weighting not in WEIGHTINGS:
        raise CampaignError(f"--weighting {weighting!r}: expected one of {', '.join(WEIGHTINGS)}")
    winds = tuple("" if w in ("", "calm") else w for w in (winds or ("",)))
    if len(set(winds)) != len(winds):
        raise CampaignError(f"--wind {' '.join(w or 'calm' for w in winds)}: repeated wind")
    for w in winds:
        if w:
            try:
                wind = load_wind(w)
            except ScenarioError as exc:
                raise CampaignError(f"--{exc}") from None
            try:  # every worker would try (and fail) to compute it, run after run
                held_orbit(wind, variant, compute=False)
            except PathError as exc:
                raise CampaignError(f"--wind {w}: {exc}; compute it first (./fwuav demo --wind {w} does, into the "
                                    f"orbit cache)") from None
    if sensing not in SENSING:
        raise CampaignError(f"--sensing {sensing!r}: expected one of {', '.join(SENSING)}")
    blocks = MPC_STUDY_BLOCKS if PRESETS[preset].blocks == "mpc-study" else orbit_block_maxima(variant)
    return CampaignConfig(preset, tuple(float(b) for b in blocks), scales, periods, controller, variant, seed,
                          float(tolerance), mpc_iterations, weighting, solver_settings(controller, mpc_iterations),
                          source, policy, winds, sensing)


#: --sensing: the true state, or the estimate of noisy sensors (docs/sensing.md)
SENSING = ("true", "noisy")
#: the columns of a campaign on estimated state: the estimate's RMS error over the boundaries a command answered
ESTIMATE_COLUMNS = ("estimate_rms_x_m", "estimate_rms_theta_rad", "estimate_rms_v_mps", "estimate_rms_omega_radps")


def sensor_seed(seed: int, run_id: int) -> int:
    """The sensors' seed of run ``run_id`` of a campaign of ``seed`` (independent of the perturbation's draws)."""
    return int(np.random.SeedSequence([seed, run_id, 35]).generate_state(1)[0])


# -- one run (on a worker) ------------------------------------------------------------------------------

def perturbation(seed: int, run_id: int, block_sizes, scale: float) -> np.ndarray:
    """(12,) dx [m], dtheta [rad], dx_dot [m/s], dOmega [rad/s] of one run, from (seed, run id) only."""
    return draw(np.random.default_rng(np.random.SeedSequence([seed, run_id])), block_sizes, scale)


_CACHE: dict = {}


def plant(variant: str):
    """(reference orbit, the controllers' setup) of a campaign or a training (studies/train.py): the
    variant's reference orbit at its own substeps."""
    from fwuav_sim.scenario import load_scenario

    from fwuav_mpc.control.controller import ControlSetup

    orbit = load_scenario(REFERENCE[variant])
    return orbit, ControlSetup(reference=REFERENCE[variant], variant=variant,
                               substeps_per_period=orbit.substeps_per_period)


def _controller(cfg: CampaignConfig, wind: str = ""):
    """(reference orbit, controller) per worker process, built once per campaign setting and wind; the MPC
    from the campaign's recorded solver settings (solver_settings). Reset before every run. In a wind with a
    steady x-z part the reference is the orbit held in it (family.held_orbit_file)."""
    key = (cfg.controller, cfg.variant, cfg.weighting, cfg.mpc_solver, cfg.policy, cfg.controller_source, wind)
    if key not in _CACHE:
        from fwuav_mpc.control.registry import make_controller
        from fwuav_mpc.control.solver import SolverOptions

        orbit, setup = plant(cfg.variant)
        held = held_orbit(load_wind(wind), cfg.variant, compute=False) if wind else None  # make_config checked it
        if held:
            setup = replace(setup, reference=held_orbit_file(held))
            orbit = setup.orbit
        options = {}
        if cfg.controller == "mpc":
            options = {"weighting": cfg.weighting,
                       "options": SolverOptions(**json.loads(cfg.mpc_solver)) if cfg.mpc_solver else SolverOptions()}
        elif cfg.controller == "rt-mpc" and cfg.mpc_solver:
            from fwuav_mpc.control.realtime import RealTimeOptions

            options = {"options": RealTimeOptions(**json.loads(cfg.mpc_solver))}
        elif cfg.controller == "learned":
            options = {"policy": cfg.policy or None}
        _CACHE[key] = (orbit, make_controller(cfg.controller, setup, **options))
    return _CACHE[key]


def check_controller(cfg: CampaignConfig) -> None:
    """A controller of the user's is built and asked for one period here, before any worker starts
    (controller.dry_run); CampaignError in one line if it fails."""
    from fwuav_mpc.control.controller import ControllerError
    from fwuav_mpc.control.registry import dry_run

    try:
        dry_run(cfg.controller, plant(cfg.variant)[1], **({"policy": cfg.policy or None} if cfg.controller == "learned" else {}))
    except ControllerError as exc:
        raise CampaignError(f"--controller {exc}") from None


def fly_run(item: tuple[CampaignConfig, int]) -> dict:
    """One run: the table row (a dict of plain Python values). Pure in (config, run id)."""
    from fwuav_mpc.control.loop import fly

    cfg, run_id = item
    k = run_id % len(cfg.scales)
    wind = cfg.winds[(run_id // len(cfg.scales)) % len(cfg.winds)]
    orbit, controller = _controller(cfg, wind)
    controller.reset()
    scale = cfg.scales[k]
    d = perturbation(cfg.seed, run_id, cfg.block_sizes, scale)
    start = replace(orbit, state0=perturbed_state(orbit.state0, d))
    sensing = Sensing(SensorConfig(seed=sensor_seed(cfg.seed, run_id))) if cfg.sensing == "noisy" else None
    flight = fly(controller, cfg.periods, with_wind(start, load_wind(wind)) if wind else start, on_error="stop",
                 sensing=sensing)
    errors = flight.padded_errors(cfg.periods)
    deltas = [c.delta for c in flight.commands]
    outcome = ("controller_error" if flight.controller_failed else "left_envelope" if flight.status is not None
               else "stabilised" if errors[-1] <= cfg.tolerance else "not_stabilised")
    times = flight.compute_s
    row = {"run_id": run_id, "seed": cfg.seed, "scale_index": k, "scale": scale}
    row.update({c: float(v) for c, v in zip(PERTURBATION_COLUMNS, d)})
    row.update({"error": errors, "initial_error": errors[0], "final_error": errors[-1], "outcome": outcome,
                "periods_flown": flight.periods_flown, "status": flight.status,
                "solve_time_median_s": float(np.median(times)) if times else math.nan,
                "solve_time_max_s": float(np.max(times)) if times else math.nan,
                "solver_iterations": sum(int(c.iterations) for c in flight.commands),
                "solver_unsuccessful": sum(int(not c.success) for c in flight.commands),
                "delta_min_rad": min([0.0] + [float(x.min()) for x in deltas]),
                "delta_max_rad": max([0.0] + [float(x.max()) for x in deltas])})
    if cfg.winds != ("",):
        row["wind"] = wind or "calm"
    if sensing is not None:
        row.update(zip(ESTIMATE_COLUMNS, (float(v) for v in rms_by_component(flight.estimate_error))))
    return row


# -- the table ---------------------------------------------------------------------------------------------

def schema(cfg: CampaignConfig | None = None):
    import pyarrow as pa

    f64 = pa.float64()
    cols = [("run_id", pa.int64()), ("seed", pa.int64()), ("scale_index", pa.int32()), ("scale", f64)]
    cols += [(c, f64) for c in PERTURBATION_COLUMNS]
    cols += [("error", pa.list_(f64)), ("initial_error", f64), ("final_error", f64), ("outcome", pa.string()),
             ("periods_flown", pa.int32()), ("status", pa.string()), ("solve_time_median_s", f64),
             ("solve_time_max_s", f64), ("solver_iterations", pa.int64()), ("solver_unsuccessful", pa.int32()),
             ("delta_min_rad", f64), ("delta_max_rad", f64)]
    if cfg is not None and cfg.winds != ("",):
        cols.append(("wind", pa.string()))
    if cfg is not None and cfg.sensing != "true":
        cols += [(c, f64) for c in ESTIMATE_COLUMNS]
    meta = {"fwuav.campaign": json.dumps(cfg.to_json(), sort_keys=True)} if cfg else None
    return pa.schema(cols, metadata=meta)


def _write_atomic(table, path: Path) -> None:
    import pyarrow.parquet as pq

    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def write_part(out: Path, cfg: CampaignConfig, row: dict) -> None:
    import pyarrow as pa

    _write_atomic(pa.Table.from_pylist([row], schema=schema(cfg)), out / PARTS / f"run-{row['run_id']:07d}.parquet")


def _part_paths(out: Path) -> list[Path]:
    return sorted((out / PARTS).glob("run-*.parquet")) if (out / PARTS).is_dir() else []


def done_ids(out: Path) -> set[int]:
    import pyarrow.parquet as pq

    ids = {int(p.stem.split("-")[1]) for p in _part_paths(out)}
    if (out / TABLE).exists():
        ids |= set(pq.read_table(out / TABLE, columns=["run_id"]).column("run_id").to_pylist())
    return ids


def consolidate(out: Path, cfg: CampaignConfig) -> int:
    """Merge the part files into runs.parquet (sorted by run id, one row per run), atomically, then
    remove the merged parts. Returns the number of rows."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    parts = _part_paths(out)
    tables = [pq.read_table(out / TABLE)] if (out / TABLE).exists() else []
    tables += [pq.read_table(p) for p in parts]
    if not tables:
        return 0
    table = pa.concat_tables([t.cast(schema(cfg)) for t in tables])
    ids = table.column("run_id").to_numpy()
    _, first = np.unique(ids, return_index=True)  # sorted unique run ids, first occurrence
    table = table.take(pa.array(first)).replace_schema_metadata(schema(cfg).metadata)
    _write_atomic(table, out / TABLE)
    for p in parts:
        p.unlink()
    return table.num_rows


def read_table(path: Path):
    """runs.parquet of a campaign directory (or the file itself)."""
    import pyarrow.parquet as pq

    path = Path(path)
    return pq.read_table(path / TABLE if path.is_dir() else path)


# -- the campaign (client side) -----------------------------------------------------------------------------

def check_dir(out: Path, cfg: CampaignConfig) -> None:
    """Refuse (CampaignError) a DIR that holds a campaign with other settings, or other files. Reads only.
    A campaign folder without a single finished run (every run failed, or it was interrupted at once)
    holds nothing to keep: any settings may take it over."""
    config = out / CONFIG
    if config.exists() and done_ids(out):
        old = CampaignConfig.from_json(json.loads(config.read_text())["config"])
        for f in fields(CampaignConfig):
            if getattr(old, f.name) != getattr(cfg, f.name):
                raise CampaignError(f"{out}: holds a campaign with {f.name} = {getattr(old, f.name)!r}, not "
                                    f"{getattr(cfg, f.name)!r}; use another -o DIR or the same settings")
    elif not config.exists() and out.exists() and any(out.iterdir()):
        raise CampaignError(f"-o {out}: exists and is not a campaign directory (no {CONFIG})")


def prepare_dir(out: Path, cfg: CampaignConfig, runs: int) -> set[int]:
    """Create or reopen DIR (after ``check_dir``). Returns the finished run ids."""
    check_dir(out, cfg)
    config = out / CONFIG
    (out / PARTS).mkdir(parents=True, exist_ok=True)
    tmp = config.with_name(f".{CONFIG}.tmp")
    tmp.write_text(json.dumps({"config": cfg.to_json(), "runs": runs}, indent=2) + "\n")
    os.replace(tmp, config)
    return done_ids(out)


def _loadavg() -> list[float] | None:
    from fwuav_sim.benchmark import load_average

    text = load_average()
    return [float(v) for v in text.split()] if text else None


def run_campaign(cfg: CampaignConfig, runs: int, out: Path, engine, resume_hint: str) -> int:
    """Fly the missing runs of 0..runs-1 on an started Engine; parts written as runs finish. Exit code."""
    from fwuav_sim.engine import Progress

    done = done_ids(out)  # once: it reads the table and lists the parts
    todo = [r for r in range(runs) if r not in done]
    already = runs - len(todo)
    print(f"fwuav campaign: {runs} runs ({already} already in {out}, {len(todo)} to fly), controller "
          f"{cfg.controller}, {cfg.periods} periods, preset {cfg.preset}, scales "
          f"{' '.join(f'{s:g}' for s in cfg.scales)}; {engine.describe()}", flush=True)
    t0, load0 = time.perf_counter(), _loadavg()
    progress = Progress(runs, "runs", already=already)
    progress.show(force=True)
    errors: list[str] = []
    memory = {}
    try:
        for done in engine.map_unordered(fly_run, [(cfg, r) for r in todo], key_prefix="fwuav-run"):
            if done.error is None:
                write_part(out, cfg, done.result)
            else:
                errors.append(f"run {done.item[1]}: {done.error}")
            progress.update(failed=done.error is not None)
            if progress.done == min(len(todo), max(1, engine.n_workers)):
                memory = engine.worker_memory_mb()
        if todo:
            memory = engine.worker_memory_mb() or memory
    except KeyboardInterrupt:
        progress.close()
        n = consolidate(out, cfg)
        print(f"\nfwuav campaign: interrupted; {n} of {runs} runs are kept in {out / TABLE}. "
              f"Resume with:\n  {resume_hint}", file=sys.stderr, flush=True)
        return 130
    progress.close()
    wall = time.perf_counter() - t0
    n = consolidate(out, cfg)
    flown = len(todo) - len(errors)
    lost = controller_errors(out)
    timing = {"wall_s": wall, "runs_flown": flown, "runs_per_min": flown / wall * 60.0 if wall > 0 and flown else None,
              "workers": engine.n_workers, "engine": engine.describe(), "controller": cfg.controller,
              "periods": cfg.periods, "loadavg_start": load0, "loadavg_end": _loadavg(), "cpu_count": os.cpu_count(),
              "worker_rss_mb": sorted(memory.values())}
    (out / "timing.json").write_text(json.dumps(timing, indent=2) + "\n")
    if n == 0:  # nothing to summarise: say why, once
        first = errors[0].splitlines()[0] if errors else "no run was flown"
        print(f"fwuav campaign: all {len(errors)} runs failed, the table is empty; the first: {first}",
              file=sys.stderr, flush=True)
        return 1
    write_outputs(read_table(out), out)
    rate = f"{timing['runs_per_min']:.2f} runs/min" if timing["runs_per_min"] else "no runs flown"
    print(f"fwuav campaign: {n} runs in {out / TABLE}; this session {flown} in {wall:.0f} s ({rate}); "
          f"summary.json and figures written", flush=True)
    if lost:
        print(f"fwuav campaign: {len(lost)} of the {n} runs were lost to the controller raising (outcome "
              f"controller_error, in the table and in every fraction), e.g. run {lost[0][0]}: {lost[0][1]}",
              flush=True)
    if errors:
        print(f"fwuav campaign: {len(errors)} runs failed outside the controller (kept out of the table), e.g. "
              f"{errors[0]}\nRerun to retry them:\n  {resume_hint}", file=sys.stderr)
        return 1
    return 0


def controller_errors(out: Path) -> list[tuple[int, str]]:
    """(run id, status) of the table's runs whose controller raised (outcome controller_error)."""
    cols = read_table(out).select(["run_id", "outcome", "status"]).to_pydict() if (out / TABLE).exists() else {}
    return [(r, st) for r, o, st in zip(cols.get("run_id", []), cols.get("outcome", []), cols.get("status", []))
            if o == "controller_error"]
