"""Scenario files: a YAML description of one offline simulation, validated before any work.

Layout (every key is checked; unknown keys are refused)::

    model:        {variant: paper|consistent, n_stations: 50,             # optional
                   delta_rates: with|without}  # dDelta/dt in the joint motion (docs/model.md §3.3)
    kinematics:   {f, beta, right: {phi_m, phi_K, phi_0, theta_m, theta_C, theta_0, theta_a,
                   psi_m, psi_a, psi_0, psi_N}, left: {...} (defaults to right),
                   abdomen: {theta_A_m, theta_A_0, theta_A_a}}
    initial_state: {x: [3], R: {theta_B: float} | {matrix: [[3]x3] (rows), project_to_so3: bool},
                    x_dot: [3], Omega: [3]}
    simulation:   {periods, substeps_per_period: 100, envelope: {max_speed, max_rate}}
    delta:        {n_s: 10, periods: [6 x (n_s+1) knot values per period]}   # optional (§8)
    wind:         {steady_mps: [3], gusts: [{amplitude_mps, direction: [3], onset_s, duration_s}, ...],
                   turbulence: {sigma_mps: [3], length_m: [3], speed_mps: 1, heading_rad: 0, seed: 0,
                                n_modes: 256}}   # optional, every part optional: the air's velocity
                                                 # (model/wind.py, docs/model.md §4.4); none: still air
    sensors:      {mocap: {rate_hz, sigma_x_m, sigma_theta_rad, delay_s},
                   imu: {rate_hz, sigma_gyro_radps, sigma_accel_mps2, gyro_bias_radps: [3], accel_bias_mps2: [3],
                         gyro_walk_radps_rts, accel_walk_mps2_rts}, seed: 0}   # optional, every part optional:
                                                 # the simulator's sensors (model/sensors.py, docs/sensing.md);
                                                 # none: no sensors
    mean_velocity: [3]   # optional, m/s NED: an orbit's displacement per period over T (0: hover;
                         # written by ./fwuav orbit: x(t + T) = x(t) + v T on the orbit, docs/maneuvers.md)
    orbit:        {J, residuals, solver, ...}   # optional: written by ./fwuav hover and ./fwuav orbit, not read
"""
from __future__ import annotations

from dataclasses import MISSING, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from fwuav_sim import yamlfile
from fwuav_sim.model.kinematics import DELTA_RATES, AbdomenStroke, DeltaSchedule, FlappingKinematics, WingStroke
from fwuav_sim.model.lie import axis_rotation, project_to_so3, rotation_error
from fwuav_sim.model.limits import MAX_PERIODS, MAX_SUBSTEPS_PER_PERIOD
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState, Envelope, FlightModel, make_model
from fwuav_sim.model.sensors import ImuConfig, MocapConfig, SensorConfig
from fwuav_sim.model.wind import Gust, Turbulence, Wind, as_mapping

SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"
#: The reference hover orbit X_d (with abdomen undulation) of each model variant (docs/model.md §8):
#: Table 1 for the paper's model, the orbit of ./fwuav hover for the consistent one (Table 1 is not
#: periodic there). The simulator names it on /fwuav/simulator_info; the controllers track it.
REFERENCE = {"paper": "hover_abdomen", "consistent": "orbit_consistent_varying"}
ROTATION_TOL = 1e-6  #: ||R^T R - I|| accepted without projection
PROJECTION_TOL = 1e-2  #: ||R^T R - I|| up to which project_to_so3 projects (the paper's 4-digit R(0): ~1e-4)


class ScenarioError(ValueError):
    """A scenario is invalid; the message starts with the offending key."""


@dataclass(frozen=True)
class Scenario:
    model: FlightModel
    kinematics: FlappingKinematics
    state0: BodyState
    periods: float
    substeps_per_period: int
    envelope: Envelope
    delta: DeltaSchedule | None
    text: str
    delta_rates: str = DELTA_RATES[0]  #: whether the joint motion carries dDelta/dt (docs/model.md §3.3)
    mean_velocity: tuple = (0.0, 0.0, 0.0)  #: m/s, NED: an orbit's displacement per period / T (0: hover)
    wind: Wind | None = None  #: the air's velocity the plant flies in (None: still air)
    sensors: SensorConfig | None = None  #: the simulator's sensors (None: none; docs/sensing.md)

    @property
    def displacement_m(self) -> np.ndarray:
        """(3,) the orbit's displacement per period, mean_velocity x T [m, NED]."""
        return np.asarray(self.mean_velocity, dtype=float) * float(self.kinematics.T)


#: How a YAML value that is not a mapping reads to its writer.
_KINDS = {type(None): "nothing (an empty file or value)", str: "text", list: "a list", int: "a number", float: "a number",
          bool: "true/false"}


def _mapping(value: Any, path: str, required: set[str], optional: set[str] = frozenset()) -> dict:
    if not isinstance(value, dict):
        got = _KINDS.get(type(value), type(value).__name__)
        raise ScenarioError(f"{path}: expected a mapping (key: value lines), got {got}")
    unknown = set(value) - required - set(optional)
    if unknown:
        raise ScenarioError(f"{path}.{sorted(unknown)[0]}: unknown key (allowed: "
                            f"{', '.join(sorted(required | set(optional)))})")
    missing = required - set(value)
    if missing:
        raise ScenarioError(f"{path}.{sorted(missing)[0]}: missing key")
    return value


def _number(value: Any, path: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(f"{path}: expected a number, got {value!r}")
    if not np.isfinite(value):
        raise ScenarioError(f"{path}: must be finite, got {value!r}")
    return float(value)


def _vector(value: Any, path: str, shape: tuple[int, ...]) -> np.ndarray:
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ScenarioError(f"{path}: expected numbers of shape {shape}, got {value!r}") from None
    if arr.shape != shape:
        raise ScenarioError(f"{path}: expected shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ScenarioError(f"{path}: every value must be finite")
    return arr


def _dataclass(cls, value: Any, path: str):
    """A validated dataclass from a mapping of numbers; errors carry the key path."""
    names = {f.name for f in fields(cls)}
    optional = {f.name for f in fields(cls) if f.default is not MISSING}
    data = _mapping(value, path, names - optional, optional)
    kwargs = {k: _number(v, f"{path}.{k}") for k, v in data.items()}
    try:
        return cls(**kwargs)
    except ParameterError as exc:
        raise ScenarioError(f"{path}.{exc}") from None


def _kind(cls, value: Any, path: str, vectors: set[str]):
    """A wind kind (Gust, Turbulence) from a mapping: vectors of 3 and numbers; errors carry the key path."""
    names = {f.name for f in fields(cls)}
    optional = {f.name for f in fields(cls) if f.default is not MISSING}
    data = _mapping(value, path, names - optional, optional)
    kwargs = {k: (tuple(_vector(v, f"{path}.{k}", (3,))) if k in vectors else _number(v, f"{path}.{k}"))
              for k, v in data.items()}
    for k in ("seed", "n_modes"):
        if k in kwargs and kwargs[k] != int(kwargs[k]):
            raise ScenarioError(f"{path}.{k}: expected an integer, got {data[k]!r}")
        if k in kwargs:
            kwargs[k] = int(kwargs[k])
    try:
        return cls(**kwargs)
    except ParameterError as exc:
        raise ScenarioError(f"{path}.{exc}") from None


def parse_wind(value: Any, path: str = "wind") -> Wind:
    """A Wind from its mapping (the scenario's ``wind:``, a wind file): ScenarioError naming the key."""
    data = _mapping(value, path, set(), {"steady_mps", "gusts", "turbulence"})
    steady = tuple(_vector(data.get("steady_mps", [0.0, 0.0, 0.0]), f"{path}.steady_mps", (3,)))
    gusts = data.get("gusts", [])
    if not isinstance(gusts, list):
        raise ScenarioError(f"{path}.gusts: expected a list of gusts, got {_KINDS.get(type(gusts), type(gusts).__name__)}")
    gusts = tuple(_kind(Gust, g, f"{path}.gusts[{i}]", {"direction"}) for i, g in enumerate(gusts))
    turbulence = (_kind(Turbulence, data["turbulence"], f"{path}.turbulence", {"sigma_mps", "length_m"})
                  if "turbulence" in data else None)
    return Wind(steady, gusts, turbulence)


def parse_sensors(value: Any, path: str = "sensors") -> SensorConfig:
    """A SensorConfig from its mapping (a scenario's ``sensors:``, a sensors file): ScenarioError naming the key."""
    data = _mapping(value, path, set(), {"mocap", "imu", "seed"})
    mocap = _kind(MocapConfig, data.get("mocap", {}), f"{path}.mocap", set())
    imu = _kind(ImuConfig, data.get("imu", {}), f"{path}.imu", {"gyro_bias_radps", "accel_bias_mps2"})
    seed = data.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise ScenarioError(f"{path}.seed: expected an integer >= 0, got {seed!r}")
    try:
        return SensorConfig(mocap, imu, seed)
    except ParameterError as exc:
        raise ScenarioError(f"{path}.{exc}") from None


#: --sensors / the nodes' ``sensors``: Flappy's figures (the defaults of model/sensors.py)
FLAPPY = "flappy"


def load_sensors(spec: str) -> SensorConfig:
    """The sensors of a command-line or parameter ``spec``: 'flappy' (Flappy's figures, SensorConfig()) or a
    YAML file of a sensors mapping (as a scenario's ``sensors:``), by path."""
    if spec == FLAPPY:
        return SensorConfig()
    path = Path(spec)
    if not path.exists():
        raise ScenarioError(f"sensors: {spec!r} is neither {FLAPPY} nor a sensors file") from None
    try:
        text = read_text(path)
    except ScenarioError as exc:
        raise ScenarioError(f"sensors: {exc}") from None
    try:
        doc = yamlfile.load(text, str(path))
    except yamlfile.YamlFileError as exc:
        raise ScenarioError(f"sensors: {exc}") from None
    return parse_sensors(doc, f"sensors[{path.name}]")


def load_wind(spec: str) -> Wind:
    """The wind of a command-line or parameter ``spec``: 'VX,VY,VZ' (steady, m/s NED: the air's velocity,
    e.g. -0.5,0,0 a 0.5 m/s headwind for a vehicle facing north), 'calm' (still air), or a YAML file of a
    wind mapping (as a scenario's ``wind:``), by path or shipped name (scenarios/wind/NAME.yaml).
    ScenarioError in one line."""
    text = spec.strip()
    if text == "calm":
        return Wind()
    parts = text.split(",")
    if len(parts) == 3:
        try:
            values = [float(p) for p in parts]
        except ValueError:
            values = None
        if values is not None:
            if not all(np.isfinite(values)):
                raise ScenarioError(f"wind: every component must be finite, got {spec!r}")
            return Wind(steady_mps=tuple(values))
    try:
        path = resolve(text if text.startswith(("wind/", "/", ".")) or text.endswith((".yaml", ".yml"))
                       else f"wind/{text}")
    except ScenarioError:
        raise ScenarioError(f"wind: {spec!r} is neither VX,VY,VZ [m/s], calm, nor a wind file (shipped: "
                            f"{', '.join(shipped_winds())})") from None
    try:
        doc = yamlfile.load(read_text(path), str(path))
    except yamlfile.YamlFileError as exc:
        raise ScenarioError(f"wind: {exc}") from None
    return parse_wind(doc, f"wind[{path.name}]")


def shipped_winds() -> list[str]:
    """The names of the wind files shipped in scenarios/wind/ (without .yaml)."""
    return sorted(p.stem for p in (SCENARIO_DIR / "wind").glob("*.yaml"))


def with_wind(scenario: Scenario, wind: Wind | None) -> Scenario:
    """The scenario flown in ``wind`` (None or calm: still air)."""
    from dataclasses import replace

    return replace(scenario, wind=None if wind is None or wind.calm else wind)


def orbit_in_wind(orbit: Scenario, wind_mps) -> Scenario:
    """The same flight through the air in a steady wind w [m/s, NED] (Galilean invariance, docs/model.md
    §4.4): the start's velocity and the mean velocity plus w, flown in w. The orbit of air speed v seen in the
    wind -v holds its place: hovering in a headwind of 0.5 m/s is the 0.5 m/s forward orbit in -0.5 m/s."""
    from dataclasses import replace

    w = np.asarray(_vector(list(wind_mps), "wind_mps", (3,)))
    if not np.any(w):
        return orbit
    steady = w + (np.asarray(orbit.wind.steady_mps) if orbit.wind else 0.0)
    wind = Wind(tuple(steady), orbit.wind.gusts, orbit.wind.turbulence) if orbit.wind else Wind(tuple(steady))
    return replace(orbit, state0=orbit.state0._replace(x_dot=orbit.state0.x_dot + w[None]),
                   mean_velocity=tuple(float(c) for c in np.asarray(orbit.mean_velocity) + w), wind=wind)


def held_orbit_document(orbit: Scenario, name: str, wind_mps) -> str:
    """A scenario file of ``orbit`` (named ``name``) held in the steady wind ``wind_mps`` [m/s, NED]: the same
    flight through the air, seen from the ground (orbit_in_wind), with that wind in its ``wind:`` (what a
    controller that names it as its reference is told, and predicts in)."""
    import yaml

    held = orbit_in_wind(orbit, wind_mps)
    doc = yamlfile.load(orbit.text, name)
    doc["initial_state"]["x_dot"] = [float(c) for c in held.state0.x_dot[0]]
    doc["mean_velocity"] = list(held.mean_velocity)
    doc["wind"] = as_mapping(held.wind) if held.wind else {}
    if isinstance(doc.get("orbit"), dict):
        doc["orbit"]["held_in_wind"] = {"orbit": name, "wind_mps": [float(c) for c in wind_mps]}
    return (f"# {name} held in the steady wind {[float(c) for c in wind_mps]} m/s (NED): the same flight through the "
            f"air, seen from the ground (docs/wind.md)\n" + yaml.safe_dump(doc, sort_keys=False))


def plant_document(initial: Scenario, kinematics_of: Scenario, wind: Wind | None) -> str:
    """A scenario file that starts from ``initial``'s state and settings, flaps with ``kinematics_of``'s
    hover kinematics and flies in ``wind`` (None: still air): the plant of a demo in wind."""
    import yaml

    doc = yamlfile.load(initial.text, "initial")
    doc["kinematics"] = yamlfile.load(kinematics_of.text, "kinematics")["kinematics"]
    doc.pop("wind", None)
    if wind is not None and not wind.calm:
        doc["wind"] = as_mapping(wind)
    return yaml.safe_dump(doc, sort_keys=False)


def _rotation(value: Any, path: str) -> np.ndarray:
    if isinstance(value, dict) and "theta_B" in value:
        _mapping(value, path, {"theta_B"})
        return axis_rotation(1, _number(value["theta_B"], f"{path}.theta_B"))  # R = exp(theta_B e2^)
    data = _mapping(value, path, {"matrix"}, {"project_to_so3"})
    R = _vector(data["matrix"], f"{path}.matrix", (3, 3))
    project = data.get("project_to_so3", False)
    if not isinstance(project, bool):
        raise ScenarioError(f"{path}.project_to_so3: expected true or false, got {project!r}")
    det, err = float(np.linalg.det(R)), float(rotation_error(R))
    if det <= 0.0:  # a reflection (det = -1) or singular: no rotation is near it, never projected
        kind = "a reflection" if abs(det + 1.0) <= PROJECTION_TOL else "not a rotation"
        raise ScenarioError(f"{path}.matrix: {kind}: det R = {det:.6g}, a rotation has det R = +1 "
                            "(project_to_so3 does not turn a reflection into a rotation)")
    if project:
        if err > PROJECTION_TOL:
            raise ScenarioError(f"{path}.matrix: too far from a rotation to project: ||R^T R - I|| = {err:.2e}, "
                                f"project_to_so3 accepts up to {PROJECTION_TOL:g}")
        return project_to_so3(R)
    if err > ROTATION_TOL:
        raise ScenarioError(f"{path}.matrix: not a rotation: ||R^T R - I|| = {err:.2e}, must be <= {ROTATION_TOL:g}; "
                            f"set project_to_so3: true to project a near-rotation (up to {PROJECTION_TOL:g}) onto SO(3)")
    return R


def _delta(value: Any, path: str, T: float, rates: str) -> DeltaSchedule:
    data = _mapping(value, path, {"periods"}, {"n_s"})
    n_s = data.get("n_s", 10)
    if isinstance(n_s, bool) or not isinstance(n_s, int) or n_s < 1:
        raise ScenarioError(f"{path}.n_s: expected an integer >= 1, got {n_s!r}")
    if not isinstance(data["periods"], list) or not data["periods"]:
        raise ScenarioError(f"{path}.periods: expected a non-empty list of 6 x (n_s+1) knot arrays")
    blocks = []
    for p, block in enumerate(data["periods"]):
        knots = _vector(block, f"{path}.periods[{p}]", (6, n_s + 1))
        if np.any(knots[:, [0, -1]] != 0.0):
            raise ScenarioError(f"{path}.periods[{p}]: Delta must be 0 at both period boundaries (docs/model.md §8)")
        blocks.append(knots[:, :-1])
    knots = np.concatenate(blocks + [np.zeros((6, 1))], axis=1)[None]
    return DeltaSchedule(knots=knots, t0_s=0.0, dt_s=T / n_s, rates=rates)


def parse_scenario(text: str, source: str = "scenario", file: str | None = None) -> Scenario:
    """Validate a scenario document; raises ScenarioError naming the key on any problem (a YAML
    problem as ``FILE:LINE:COLUMN: why``, fwuav_sim.yamlfile)."""
    try:
        doc = yamlfile.load(text, file or source)
    except yamlfile.YamlFileError as exc:
        raise ScenarioError(str(exc)) from None
    doc = _mapping(doc, source, {"kinematics", "initial_state", "simulation"},
                   {"model", "delta", "orbit", "mean_velocity", "wind", "sensors"})
    if "orbit" in doc and not isinstance(doc["orbit"], dict):
        raise ScenarioError("orbit: expected a mapping (the hover optimizer's record; not used by simulations)")

    m = _mapping(doc.get("model", {}), "model", set(), {"variant", "n_stations", "delta_rates"})
    delta_rates = m.get("delta_rates", DELTA_RATES[0])
    if delta_rates not in DELTA_RATES:
        raise ScenarioError(f"model.delta_rates: must be one of {', '.join(DELTA_RATES)}, got {delta_rates!r}")
    try:
        model = make_model(variant=m.get("variant", "paper"), n_stations=m.get("n_stations"))
    except ParameterError as exc:
        raise ScenarioError(f"model.{exc}") from None

    k = _mapping(doc["kinematics"], "kinematics", {"f", "beta", "right", "abdomen"}, {"left"})
    right = _dataclass(WingStroke, k["right"], "kinematics.right")
    left = _dataclass(WingStroke, k["left"], "kinematics.left") if "left" in k else right
    abdomen = _dataclass(AbdomenStroke, k["abdomen"], "kinematics.abdomen")
    try:
        kin = FlappingKinematics(f=_number(k["f"], "kinematics.f"), beta=_number(k["beta"], "kinematics.beta"),
                                 right=right, left=left, abdomen=abdomen)
    except ParameterError as exc:
        raise ScenarioError(f"kinematics.{exc}") from None

    s = _mapping(doc["initial_state"], "initial_state", {"x", "R", "x_dot", "Omega"})
    state0 = BodyState(
        _vector(s["x"], "initial_state.x", (3,))[None],
        _rotation(s["R"], "initial_state.R")[None],
        _vector(s["x_dot"], "initial_state.x_dot", (3,))[None],
        _vector(s["Omega"], "initial_state.Omega", (3,))[None],
    )

    sim = _mapping(doc["simulation"], "simulation", {"periods"}, {"substeps_per_period", "envelope"})
    periods = _number(sim["periods"], "simulation.periods")
    if not 0 < periods <= MAX_PERIODS:
        raise ScenarioError(f"simulation.periods: must be in (0, {MAX_PERIODS:g}], got {periods!r}")
    substeps = sim.get("substeps_per_period", 100)
    if isinstance(substeps, bool) or not isinstance(substeps, int) or not 1 <= substeps <= MAX_SUBSTEPS_PER_PERIOD:
        raise ScenarioError(f"simulation.substeps_per_period: expected an integer in [1, {MAX_SUBSTEPS_PER_PERIOD}], "
                            f"got {substeps!r}")
    envelope = _dataclass(Envelope, sim.get("envelope", {}), "simulation.envelope")
    delta = _delta(doc["delta"], "delta", 1.0 / kin.f, delta_rates) if "delta" in doc else None
    mean_velocity = tuple(float(v) for v in _vector(doc.get("mean_velocity", [0.0, 0.0, 0.0]), "mean_velocity", (3,)))
    wind = parse_wind(doc["wind"]) if "wind" in doc else None
    sensors = parse_sensors(doc["sensors"]) if "sensors" in doc else None
    if sensors is not None:
        try:
            sensors.check_timing(float(kin.T) / substeps, float(kin.T))
        except ParameterError as exc:
            raise ScenarioError(f"sensors.{exc}") from None
    return Scenario(model, kin, state0, periods, substeps, envelope, delta, text, delta_rates, mean_velocity,
                    None if wind is None or wind.calm else wind, sensors)


def with_variant(scenario: Scenario, variant: str) -> Scenario:
    """The scenario flown with another aerodynamic variant (same number of span stations)."""
    from dataclasses import replace

    try:
        model = make_model(variant, scenario.model.aero.n_stations)
    except ParameterError as exc:
        raise ScenarioError(f"model.{exc}") from None
    return replace(scenario, model=model)


def resolve(name_or_path: str) -> Path:
    """A scenario file path, or the name of one shipped in the package's scenarios/."""
    p = Path(name_or_path)
    if p.exists():
        return p
    for candidate in (SCENARIO_DIR / name_or_path, SCENARIO_DIR / f"{name_or_path}.yaml",
                      *_installed_candidates(name_or_path)):
        if candidate.exists():
            return candidate
    raise ScenarioError(f"{name_or_path}: no such file or shipped scenario (shipped: {', '.join(shipped_names())})")


def shipped_names() -> list[str]:
    """The names of the scenarios and orbits shipped in the package's scenarios/ (without .yaml)."""
    return sorted(p.stem for p in SCENARIO_DIR.glob("*.yaml"))


def _installed_candidates(name: str) -> list[Path]:
    """Where a shipped scenario lies in an installed (non-symlink) workspace: share/fwuav_sim."""
    try:
        from ament_index_python.packages import get_package_share_directory
    except ImportError:
        return []
    try:
        share = Path(get_package_share_directory("fwuav_sim")) / "scenarios"
    except Exception:  # package not installed: only the source tree
        return []
    return [share / name, share / f"{name}.yaml"]


def read_text(path: Path) -> str:
    """The text of a scenario file; ScenarioError (one line, naming the file) if it is a folder,
    unreadable, or not UTF-8 text (a binary file)."""
    if path.is_dir():
        raise ScenarioError(f"{path}: is a folder, not a scenario file")
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read ({exc.strerror})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{path}: not a UTF-8 text file (byte {exc.start} is 0x{data[exc.start]:02x}); "
                            "a scenario is a YAML file") from None
    if "\x00" in text:
        raise ScenarioError(f"{path}: not a text file (byte {text.index(chr(0))} is 0x00); a scenario is a YAML file")
    return text


def load_scenario(name_or_path: str) -> Scenario:
    path = resolve(name_or_path)
    return parse_scenario(read_text(path), source=path.name, file=str(path))


def reference_of(scenario: Scenario) -> str:
    """The shipped reference orbit (REFERENCE) whose model variant and hover kinematics the scenario
    flies, or "" if none: what the simulator names as X_d on /fwuav/simulator_info."""
    name = REFERENCE.get(scenario.model.aero.variant)
    if name is None:
        return ""
    try:
        orbit = load_scenario(name)
    except ScenarioError:
        return ""
    return name if orbit.kinematics == scenario.kinematics else ""
