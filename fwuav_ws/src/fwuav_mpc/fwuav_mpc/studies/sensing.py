"""The sensing study (``./fwuav sensing``, docs/sensing.md): every built-in controller and the linear example
from the paper's initial state on the true state and on the estimate of noisy sensors (Flappy's figures,
several sensor seeds), and the default controller with one sensor improved at a time; each case one
in-process closed-loop flight (control/loop.py) fanned out on the Dask engine. No ROS.

The floor (issue #35): the default controller on the estimate of Flappy's sensors stabilises from the paper's
state, weighted error at 6T below 0.05 against the truth; judged here on the median over the sensor seeds
(a flight on noisy sensors is one draw), with how many seeds meet it.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from fwuav_mpc.studies.wind import EXAMPLE

INITIAL = "paper_initial"
PERIODS = 12
FLOOR_6T = 0.05
#: the controllers of the table: the default, the two-period MPC, the learned policy, the linear example, none
CONTROLLERS = {"rt-mpc": "rt-mpc", "mpc": "mpc", "learned": "learned", "linear example": f"{EXAMPLE}:PoincareFeedback",
               "none": "open-loop"}
#: the sensors of the sensitivity rows: Flappy's with one figure changed (fields of MocapConfig / ImuConfig)
VARIANTS = {"Flappy's figures": {}, "gyro 1 deg/s": {"imu.sigma_gyro_radps": math.radians(1.0)},
            "gyro 0.3 deg/s": {"imu.sigma_gyro_radps": math.radians(0.3)},
            "accelerometer 0.05 m/s^2": {"imu.sigma_accel_mps2": 0.05},
            "motion capture 1 kHz": {"mocap.rate_hz": 1000.0}, "motion capture without delay": {"mocap.delay_s": 0.0},
            "motion capture sigma / 10": {"mocap.sigma_x_m": 1e-5, "mocap.sigma_theta_rad": 5e-4}}


@dataclass(frozen=True)
class SensingCase:
    """One flight from the paper's state: ``controller`` (a CONTROLLERS key), on the true state (seed None) or
    on the estimate of the sensors ``variant`` (a VARIANTS key) drawn with ``seed``."""

    controller: str
    variant: str = ""
    seed: int | None = None


def cases(seeds: int = 10, quick: bool = False) -> list[SensingCase]:
    """Every controller on the true state and on Flappy's sensors (``seeds`` seeds); the default controller on
    every sensor variant (quick: the default controller only, Flappy's sensors and the 0.3 deg/s gyro)."""
    names = ("rt-mpc",) if quick else tuple(CONTROLLERS)
    out = [SensingCase(c) for c in names]
    out += [SensingCase(c, "Flappy's figures", s) for c in names for s in range(seeds)]
    variants = ("gyro 0.3 deg/s",) if quick else tuple(v for v in VARIANTS if v != "Flappy's figures")
    out += [SensingCase("rt-mpc", v, s) for v in variants for s in range(seeds)]
    return out


def sensors_of(variant: str, seed: int):
    from dataclasses import replace

    from fwuav_sim.model.sensors import SensorConfig

    config = SensorConfig(seed=seed)
    for key, value in VARIANTS[variant].items():
        part, field = key.split(".")
        config = replace(config, **{part: replace(getattr(config, part), **{field: value})})
    return config


_CONTROLLERS: dict = {}


def fly_case(case: SensingCase) -> dict:
    """One flight: its weighted errors (against the truth), at 3T, 6T, 12T, its status, the estimate's RMS
    errors per component and the controller's median compute per period [s]."""
    from fwuav_sim.estimation.onboard import Sensing, rms_by_component

    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.registry import make_controller

    if case.controller not in _CONTROLLERS:
        _CONTROLLERS[case.controller] = make_controller(CONTROLLERS[case.controller], ControlSetup())
    controller = _CONTROLLERS[case.controller]
    controller.reset()
    sensing = None if case.seed is None else Sensing(sensors_of(case.variant, case.seed))
    t0 = time.perf_counter()
    flight = fly(controller, PERIODS, INITIAL, on_error="stop", sensing=sensing)
    wall = time.perf_counter() - t0
    e = flight.padded_errors(PERIODS)
    rms = rms_by_component(flight.estimate_error) if sensing is not None else np.full(4, np.nan)
    return {"controller": case.controller, "variant": case.variant or "true state", "seed": case.seed,
            "e3": _finite(e[3]), "e6": _finite(e[6]), "e12": _finite(e[12]), "status": flight.status,
            "estimate_rms": [_finite(v) for v in rms],
            "compute_median_s": float(np.median(flight.compute_s)) if flight.compute_s else None,
            "wall_per_period_s": wall / max(1, flight.periods_flown)}


def _finite(v) -> float | None:
    return float(v) if v is not None and math.isfinite(v) else None


def _median(values) -> float | None:
    v = [x for x in values if x is not None]
    return float(np.median(v)) if len(v) == len(values) and v else None  # a lost flight makes the median undefined


def _cell(v: float | None) -> str:
    return "lost" if v is None else f"{v:.4f}"


def summary(rows: list[dict]) -> list[dict]:
    """Per (controller, sensors): the true state's errors, or the median over seeds of the errors (None: a seed's
    flight was lost before that boundary), seeds below the floor at 6T, median estimate RMS."""
    groups: dict = {}
    for r in rows:
        groups.setdefault((r["controller"], r["variant"]), []).append(r)
    out = []
    for (controller, variant), rs in groups.items():
        seeds = len(rs)
        below = sum(1 for r in rs if r["e6"] is not None and r["e6"] < FLOOR_6T)
        rms = np.array([[np.nan if v is None else v for v in r["estimate_rms"]] for r in rs], dtype=float)
        out.append({"controller": controller, "variant": variant, "flights": seeds,
                    "e3": _median([r["e3"] for r in rs]), "e6": _median([r["e6"] for r in rs]),
                    "e12": _median([r["e12"] for r in rs]), "below_floor_6T": below,
                    "estimate_rms_median": [None if np.all(np.isnan(c)) else float(np.nanmedian(c)) for c in rms.T],
                    "wall_per_period_s": float(np.median([r["wall_per_period_s"] for r in rs]))})
    order = {c: i for i, c in enumerate(CONTROLLERS)}
    vorder = {v: i for i, v in enumerate(["true state", *VARIANTS])}
    return sorted(out, key=lambda g: (order.get(g["controller"], 99), vorder.get(g["variant"], 99)))


def floor_failures(rows: list[dict]) -> list[str]:
    """The floor missed: the default controller on Flappy's sensors, median weighted error at 6T >= 0.05."""
    for g in summary(rows):
        if g["controller"] == "rt-mpc" and g["variant"] == "Flappy's figures":
            if g["e6"] is None or g["e6"] >= FLOOR_6T:
                return [f"floor missed: rt-mpc on the estimate of Flappy's sensors, median weighted error at 6T "
                        f"{_cell(g['e6'])} (floor < {FLOOR_6T}); {g['below_floor_6T']} of {g['flights']} seeds below it"]
            return []
    return ["floor not measured: no rt-mpc flight on Flappy's sensors"]


def tables(rows: list[dict]) -> str:
    """docs/sensing.md's two tables: controllers on true and estimated state; the default on better sensors."""
    groups = summary(rows)
    head = ("| controller | told | weighted error 3T / 6T / 12T | seeds with 6T < 0.05 | estimate RMS: x [mm], "
            "theta [mrad], x_dot [mm/s], Omega [mrad/s] | wall per period |\n|---|---|---|---|---|---|\n")

    def line(g, told):
        rms = g["estimate_rms_median"]
        est = "-" if rms[0] is None else " / ".join(f"{1e3 * v:.3g}" for v in rms)
        seeds = "-" if g["variant"] == "true state" else f"{g['below_floor_6T']} / {g['flights']}"
        return (f"| {g['controller']} | {told} | {_cell(g['e3'])} / {_cell(g['e6'])} / {_cell(g['e12'])} | {seeds} | "
                f"{est} | {1e3 * g['wall_per_period_s']:.0f} ms |\n")

    first = head + "".join(line(g, "true state" if g["variant"] == "true state" else "estimate (Flappy's sensors)")
                           for g in groups if g["variant"] in ("true state", "Flappy's figures"))
    second = head + "".join(line(g, f"estimate ({g['variant']})") for g in groups
                            if g["controller"] == "rt-mpc" and g["variant"] != "true state")
    return ("From the paper's initial state, 12 periods; on the estimate: medians over the sensor seeds "
            "(lost: a seed's flight left the envelope before that boundary).\n\n" + first +
            "\nThe default controller with one sensor figure improved at a time (the rest Flappy's):\n\n" + second)
