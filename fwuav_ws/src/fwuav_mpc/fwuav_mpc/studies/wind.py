"""The wind study (``./fwuav wind``, docs/wind.md): holding position in steady wind, 1 - cos gusts and
Dryden turbulence during hover, controlled and not, each case one in-process closed-loop flight
(control/loop.py, the plant the simulator node flies) fanned out on the Dask engine. No ROS.

- hold: the paper's model in a steady wind W from the paper's perturbation of the orbit held in it (or, start
  "paper", from the paper's initial state), the reference the family orbit whose air velocity is -W in the
  x-z plane, held in W (family.held_orbit: the controller is told W's x-z part); position error |x - x_d| at
  the last boundary and its largest from the half on (boundaries), median solve;
- gust: a 1 - cos gust (wind/gust_*_0.5: 0.5 m/s, from 0.3 s for 0.2 s) during hover, from the hover orbit
  itself, with the default controller, the two-period MPC, the linear example (examples/poincare_feedback.py)
  and none: the
  peak position deviation from the orbit (every substep) and the recovery (periods from the gust's onset
  until the weighted error is below RECOVERED at every later boundary);
- turbulence: wind/turbulence_{light,moderate} during hover for TURBULENCE_PERIODS periods: the RMS position
  error over every substep.
The controllers are told no gust and no turbulence.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fwuav_sim.scenario import REFERENCE, load_scenario, load_wind

INITIAL = "paper_initial"  #: the paper's initial state (as the demo's)

GUST_PERIODS_SPAN = (0.3 / 0.0850518, 0.5 / 0.0850518)  #: the shipped gusts (0.3-0.5 s) in hover periods
RECOVERED = 0.05  #: the weighted error below which a flight has recovered (the campaigns' tolerance)
HOLD_PERIODS = 12
GUST_PERIODS = 30
TURBULENCE_PERIODS = 30
#: The floors of the issue: |x - x_d| at 12T and after 6T in a 0.5 m/s head- and tailwind [m].
HOLD_FLOOR_M = 0.05
EXAMPLE = Path(__file__).resolve().parents[5] / "examples" / "poincare_feedback.py"  #: the source tree's
#: The controllers the gusts and the turbulence are flown with: the default, the two-period MPC (~0.8 s a
#: period), the linear example and none (Delta = 0); the holds fly the default.
CONTROLLERS = {"rt-mpc": "rt-mpc", "mpc": "mpc", "linear example": f"{EXAMPLE}:PoincareFeedback", "none": "open-loop"}


@dataclass(frozen=True)
class WindCase:
    """One flight: ``kind`` hold | gust | turbulence, its wind (scenario.load_wind's spec), the controller
    (a CONTROLLERS key), where it starts (hold: perturbed | paper) and for how many periods; ``scale`` and
    ``plane`` change the wind (wind_of)."""

    kind: str
    label: str
    wind: str
    controller: str = "rt-mpc"
    start: str = "perturbed"
    periods: int = HOLD_PERIODS
    scale: float = 1.0  #: the gusts' amplitudes and the turbulence's intensities times this
    plane: bool = False  #: without the wind's lateral part (the turbulence's v, a gust's east component)


def cases(quick: bool = False) -> list[WindCase]:
    """The study's flights (quick: the 0.5 m/s head- and tailwind holds and one gust only)."""
    holds = [("head", -1.0, 0.0, 0.0), ("tail", 1.0, 0.0, 0.0)]
    speeds = (0.5,) if quick else (0.25, 0.5, 1.0)
    out = [WindCase("hold", f"{name} {v:g} m/s", f"{sx * v:g},{sy * v:g},{sz * v:g}", start=start)
           for start in (("perturbed",) if quick else ("perturbed", "paper"))
           for name, sx, sy, sz in holds for v in speeds]
    if not quick:
        out += [WindCase("hold", f"{name} 0.25 m/s", w, start=start) for start in ("perturbed", "paper")
                for name, w in (("up", "0,0,-0.25"), ("down", "0,0,0.25"), ("cross", "0,0.25,0"))]
        out += [WindCase("hold", "cross 0.5 m/s", "0,0.5,0")]
    for d in (("head",) if quick else ("head", "up", "side")):
        out += [WindCase("gust", f"{d} {0.5 * k:g} m/s", f"wind/gust_{d}_0.5", c, periods=GUST_PERIODS, scale=k)
                for k in ((1.0,) if quick else (1.0, 0.5)) for c in _controllers(quick)]
    if not quick:
        out += [WindCase("turbulence", level + (" in the plane (sigma_v = 0)" if plane else ""),
                         f"wind/turbulence_{level}", c, periods=TURBULENCE_PERIODS, plane=plane)
                for level in ("light", "moderate") for plane in (False, True) for c in _controllers(quick)]
    return out


def wind_of(case: WindCase):
    """The case's Wind: its spec's, scaled (gust amplitudes, turbulence intensities; not the steady part) and
    without its lateral part if ``plane``."""
    from dataclasses import replace

    from fwuav_sim.model.wind import Gust, Wind

    w = load_wind(case.wind)
    lateral = np.array([1.0, 0.0, 1.0]) if case.plane else np.ones(3)
    gusts = tuple(Gust(g.amplitude_mps * case.scale * float(np.linalg.norm(np.asarray(g.direction) * lateral)),
                       tuple(np.asarray(g.direction) * lateral) if np.any(np.asarray(g.direction) * lateral)
                       else g.direction, g.onset_s, g.duration_s) for g in w.gusts)
    t = w.turbulence
    if t is not None:
        sigma = np.asarray(t.sigma_mps) * case.scale * (np.array([1.0, 0.0, 1.0]) if case.plane else 1.0)
        t = replace(t, sigma_mps=tuple(float(c) for c in sigma))
    steady = tuple(float(c) for c in np.asarray(w.steady_mps) * lateral)
    return Wind(steady, gusts, t)


def _controllers(quick: bool) -> list[str]:
    """The CONTROLLERS flown (the linear example only where the source tree has it; quick: no MPC)."""
    return [c for c in CONTROLLERS if (c != "linear example" or EXAMPLE.is_file()) and not (quick and c == "mpc")]


def fly_case(case: WindCase) -> dict:
    """One case's row (plain values). Pure in the case."""
    from dataclasses import replace

    from fwuav_sim.scenario import with_wind
    from fwuav_sim.tracking import reference_rows
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.poincare import perturbed, tangent_error
    from fwuav_mpc.control.registry import make_controller
    from fwuav_sim.studies.family import held_orbit, held_orbit_file

    from fwuav_sim.path import PathError

    wind = wind_of(case)
    try:
        held = held_orbit(wind, "paper", compute=False) if case.kind == "hold" else None  # shipped or cached only
    except PathError as exc:  # no orbit to hold (a 1 m/s tailwind): a row that says so
        return {**_row_head(case), "status": f"no orbit to hold: {exc}", "periods_flown": 0, "errors": [],
                "position_error_boundaries_m": [], "solve_time_median_s": None, "position_error_end_m": None,
                "position_error_max_from_half_m": None}
    setup = ControlSetup(reference=held_orbit_file(held) if held else REFERENCE["paper"])
    orbit = setup.orbit
    X_ref = reference_rows(orbit, setup.substeps_per_period)
    if case.kind != "hold":
        state0 = orbit.state0  # on the hover orbit: the gust or the turbulence is the disturbance
    elif case.start == "paper":
        state0 = load_scenario(INITIAL).state0
    else:
        state0 = perturbed(setup, tangent_error(ControlSetup(), load_scenario(INITIAL).state0))  # the demo's start
    plant = with_wind(replace(orbit, state0=state0, wind=None), wind)
    flight = fly(make_controller(CONTROLLERS[case.controller], setup), case.periods, plant, on_error="stop")
    S = setup.substeps_per_period
    x = flight.x_m
    rows = np.arange(len(x))
    pos = np.linalg.norm(x - X_ref[rows % S, 0:3], axis=1)  # the held orbits stay in place: no origin
    boundaries = pos[::S]
    errors = flight.padded_errors(case.periods)
    row = {**_row_head(case), "held_orbit": held[0] if held else None, "told_mps": list(held[1]) if held else None,
           "status": flight.status, "periods_flown": flight.periods_flown, "errors": [_num(e) for e in errors],
           "position_error_boundaries_m": [_num(v) for v in boundaries],
           "solve_time_median_s": float(np.median(flight.compute_s)) if flight.compute_s else None}
    complete = flight.status is None
    if case.kind == "hold":
        half = case.periods // 2
        row["position_error_end_m"] = _num(boundaries[-1]) if complete else None
        row["position_error_max_from_half_m"] = _num(boundaries[half:].max()) if complete else None
    elif case.kind == "gust":
        onset = min((g.onset_s for g in wind.gusts), default=0.0)
        first = int(math.floor(onset / float(orbit.kinematics.T)))
        row["peak_deviation_m"] = _num(pos.max()) if complete else None
        row["recovery_periods"] = _recovery(errors, first) if complete else None
    else:
        row["rms_position_error_m"] = _num(np.sqrt(np.mean(pos**2))) if complete else None
    return row


def _row_head(case: WindCase) -> dict:
    return {"kind": case.kind, "label": case.label, "wind": case.wind, "scale": case.scale, "plane": case.plane,
            "controller": case.controller, "start": case.start if case.kind == "hold" else "orbit",
            "periods": case.periods, "held_orbit": None, "told_mps": None}


def _recovery(errors: list[float], first: int) -> int | None:
    """Periods from the boundary before the gust until the weighted error stays below RECOVERED (None: never)."""
    for p in range(first, len(errors)):
        if all(e < RECOVERED for e in errors[p:]):
            return p - first
    return None


def _num(v) -> float | None:
    v = float(v)
    return v if math.isfinite(v) else None


def floor_failures(rows: list[dict]) -> list[str]:
    """The issue's floor: |x - x_d| <= 5 cm at 12T and from 6T on in a 0.5 m/s head- and tailwind, from the
    default start. (Its median solve <= 85 ms is wall time: measured, in the table and by ./fwuav demo, not a
    verdict of this command, whose flights share the cores with each other.)"""
    out = []
    for r in rows:
        if r["kind"] == "hold" and r["start"] == "perturbed" and r["label"] in ("head 0.5 m/s", "tail 0.5 m/s"):
            worst = r.get("position_error_max_from_half_m")
            if worst is None or r["position_error_end_m"] is None:
                out.append(f"{r['label']}: the flight did not end ({r['status']})")
            elif max(worst, r["position_error_end_m"]) > HOLD_FLOOR_M:
                out.append(f"{r['label']}: position error {worst * 100:.2f} cm > {HOLD_FLOOR_M * 100:g} cm")
    return out


def tables(rows: list[dict]) -> str:
    """The study's tables as Markdown (docs/wind.md reads them)."""
    cm = lambda v: "diverged" if v is None else f"{v * 100:.2f}"  # noqa: E731
    held = lambda r: "no orbit" if (r["status"] or "").startswith("no orbit") else (  # noqa: E731
        r["held_orbit"] or "hover").split("/")[-1]
    key = lambda r: (r["label"], r["controller"])  # noqa: E731
    out = ["| wind | start | held orbit | \\|x − x_d\\| at 12T [cm] | max from 6T [cm] | median solve [ms] |",
           "| --- | --- | --- | --- | --- | --- |"]
    for r in sorted((r for r in rows if r["kind"] == "hold"), key=lambda r: (r["start"], r["label"])):
        solve = "-" if r["solve_time_median_s"] is None else f"{r['solve_time_median_s'] * 1e3:.0f}"
        none = (r["status"] or "").startswith("no orbit")
        out.append(f"| {r['label']} ({r['wind']}) | {r['start']} | {held(r)} | "
                   + ("- | - | - |" if none else
                      f"{cm(r['position_error_end_m'])} | {cm(r['position_error_max_from_half_m'])} | {solve} |"))
    out += ["", "| gust (1 - cos, 0.3-0.5 s) | controller | peak deviation [cm] | recovery [periods] |",
            "| --- | --- | --- | --- |"]
    for r in sorted((r for r in rows if r["kind"] == "gust"), key=key):
        rec = "not recovered" if r["recovery_periods"] is None else str(r["recovery_periods"])
        out.append(f"| {r['label']} | {r['controller']} | {cm(r['peak_deviation_m'])} | "
                   f"{rec if r['status'] is None else 'diverged'} |")
    out += ["", f"| turbulence ({TURBULENCE_PERIODS} periods) | controller | RMS position error [cm] |", "| --- | --- | --- |"]
    for r in sorted((r for r in rows if r["kind"] == "turbulence"), key=key):
        out.append(f"| {r['label']} | {r['controller']} | {cm(r['rms_position_error_m'])} |")
    sections, part = [], []
    for line in out + [""]:  # a table without rows (a quick study's turbulence) is left out
        if line:
            part.append(line)
        else:
            if len(part) > 2:
                sections.append("\n".join(part))
            part = []
    return "\n\n".join(sections) + "\n"


def figure_gusts(rows: list[dict], path: Path) -> Path | None:
    """Position error |x - x_d| at the boundaries of each gust case, a panel per direction."""
    gusts = [r for r in rows if r["kind"] == "gust"]
    if not gusts:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directions = sorted({r["label"].split()[0] for r in gusts})
    fig, axes = plt.subplots(1, len(directions), figsize=(4.4 * len(directions), 3.6), squeeze=False)
    colours = {c: f"C{i}" for i, c in enumerate(CONTROLLERS)}
    for ax, d in zip(axes[0], directions):
        for r in sorted((r for r in gusts if r["label"].split()[0] == d), key=lambda r: (-r["scale"], r["controller"])):
            e = np.array([np.nan if v is None else v for v in r["position_error_boundaries_m"]]) * 100
            ax.semilogy(np.arange(len(e)), np.maximum(e, 1e-4), "-" if r["scale"] == 1.0 else "--", marker="o", ms=2,
                        color=colours.get(r["controller"], "k"), label=f"{r['controller']}, {r['label'].split()[1]} m/s")
        ax.axvspan(*GUST_PERIODS_SPAN, color="0.85", label="gust")
        ax.set_title(f"{d} gust, 1 - cos (solid 0.5 m/s, dashed 0.25 m/s)", fontsize=9)
        ax.set_xlabel("period boundary")
        ax.set_ylabel("|x - x_d| [cm] (ends where a flight diverged)")
        ax.set_ylim(1e-4, 100)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
