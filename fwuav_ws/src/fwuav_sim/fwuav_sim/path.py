"""Paths (docs/maneuvers.md): a path file, validated before anything flies, and its plan: the orbit each
period flies and tracks, and where that period starts. No ROS.

A path file (NED metres relative to the start, speeds in m/s)::

    path:
      - hover: 3                  # periods
      - to: [1.0, 0.0, -0.3]      # fly to this point ...
        speed: 0.5                # ... at this mean speed along the leg
      - hover: 5

The plan. A hover segment tracks the hover orbit with its period starting at the segment's point. A
leg from A to B at speed s flies, along d = (B - A)/|B - A|, the orbits of mean velocity u d for u =
Delta, 2 Delta, ... (the ramp, ``ramp_mps`` a step, each step ``dwell`` periods, up and down) up to s, s for as many
periods as the length allows, and the ramp down again, with one more period at the ramp speed that brings the travel closest to
L: each period's origin is the last one moved by that period's orbit's displacement u d T, so the
references form a continuous track along the leg. What is left (at most Delta T / 2, 2 mm at the
default) is what the next hover segment's reference, at B itself, takes up. Symmetric wings fly planar orbits: a leg must stay in
the x-z plane (y = 0), and the orbits it needs must exist (``orbit_for``; the shipped family and the
cache of ./fwuav orbit, docs/maneuvers.md).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path as FilePath
from typing import Callable, NamedTuple

import numpy as np

from fwuav_sim import yamlfile
from fwuav_sim.model.limits import MAX_PERIODS

#: The speed steps of a leg's ramp [m/s], and how many periods each is flown, speeding up and slowing down
#: (plan_path's defaults): a step from one orbit of the family to the next moves the reference by a
#: weighted error of 0.3-1.1 (their pitch rates at t = 0 differ by up to 1 rad/s), ten times the paper's
#: initial perturbation (0.107). rt-mpc takes a step up in two periods (1.04 -> 0.016 -> 0.003) but a
#: step down more slowly (0.51 -> 0.44 -> 0.31 -> 0.32): one period a step diverged on a two-leg path,
#: three on the way down diverged at 0.55 m/s, four did not (docs/maneuvers.md).
RAMP_MPS, DWELL_PERIODS = 0.05, (2, 4)
#: The largest leg speed and the largest |z| speed a path may ask for [m/s] (the shipped family's reach).
MAX_SPEED_MPS, MAX_VERTICAL_MPS = 1.5, 0.25
#: The largest distance of a path point from the start [m] (the flight envelope of a path).
MAX_DISTANCE_M = 100.0


class PathError(ValueError):
    """A path is refused before anything flies; the message names the entry."""


class Hover(NamedTuple):
    periods: int


class Leg(NamedTuple):
    to_m: tuple  #: (3,) the leg's end point [m, NED, relative to the start]
    speed_mps: float


@dataclass(frozen=True)
class PathSpec:
    """A validated path: its segments, in order."""

    segments: tuple
    text: str = ""

    def points(self) -> list[np.ndarray]:
        """The point each segment ends at, (3,) [m]: a hover segment ends where it started."""
        here, out = np.zeros(3), []
        for seg in self.segments:
            if isinstance(seg, Leg):
                here = np.asarray(seg.to_m, dtype=float)
            out.append(here.copy())
        return out


def parse_path(text: str, source: str = "path", T_s: float | None = None) -> PathSpec:
    """A path document, validated: PathError naming the entry on any problem. With the flapping period
    ``T_s`` [s] a leg shorter than one period of travel is refused too."""
    try:
        doc = yamlfile.load(text, source)
    except yamlfile.YamlFileError as exc:
        raise PathError(str(exc)) from None
    if not isinstance(doc, dict) or set(doc) != {"path"}:
        raise PathError(f"{source}: expected one key, path: [segments ...]")
    entries = doc["path"]
    if not isinstance(entries, list) or not entries:
        raise PathError(f"{source}: path: expected a non-empty list of segments (hover: N, or to: [x, y, z] with speed: S)")
    segments, here = [], np.zeros(3)
    for i, e in enumerate(entries):
        where = f"{source}: path[{i}]"
        if not isinstance(e, dict):
            raise PathError(f"{where}: expected hover: N or to: [x, y, z] with speed: S, got {e!r}")
        if set(e) == {"hover"}:
            n = e["hover"]
            if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MAX_PERIODS:
                raise PathError(f"{where}.hover: expected a number of periods in [1, {MAX_PERIODS}], got {n!r}")
            segments.append(Hover(n))
            continue
        if set(e) != {"to", "speed"}:
            raise PathError(f"{where}: expected hover: N or to: [x, y, z] with speed: S, got keys {sorted(e)}")
        to = e["to"]
        if not (isinstance(to, list) and len(to) == 3 and all(isinstance(c, (int, float)) and not isinstance(c, bool)
                                                               and math.isfinite(c) for c in to)):
            raise PathError(f"{where}.to: expected [x, y, z], three finite numbers [m, NED], got {to!r}")
        to = np.asarray(to, dtype=float)
        speed = e["speed"]
        if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not 0 < speed <= MAX_SPEED_MPS:
            raise PathError(f"{where}.speed: expected a speed in (0, {MAX_SPEED_MPS:g}] m/s, got {speed!r}")
        if np.linalg.norm(to) > MAX_DISTANCE_M:
            raise PathError(f"{where}.to: {to.tolist()} is {np.linalg.norm(to):.1f} m from the start, outside the "
                            f"path envelope ({MAX_DISTANCE_M:g} m)")
        if to[1] != here[1]:
            raise PathError(f"{where}.to: y {to[1]:g} m differs from the leg's start ({here[1]:g} m): symmetric wings "
                            f"fly planar orbits, a leg stays in the x-z plane (docs/maneuvers.md)")
        step = to - here
        length = float(np.linalg.norm(step))
        if length == 0.0:
            raise PathError(f"{where}.to: the leg starts there already (a zero-length leg; use hover)")
        v = float(speed) * step / length
        if abs(v[2]) > MAX_VERTICAL_MPS + 1e-12:
            raise PathError(f"{where}: a vertical speed of {abs(v[2]):.3g} m/s ({'climbing' if v[2] < 0 else 'descending'}"
                            f"), beyond the family's {MAX_VERTICAL_MPS:g} m/s: a lower speed or a flatter leg")
        if v[0] < -1e-12:
            raise PathError(f"{where}.to: backward (x decreases by {-step[0]:.3g} m): the family has no orbit of backward "
                            f"flight (docs/maneuvers.md, the flight envelope)")
        if T_s is not None and length < float(speed) * T_s:
            raise PathError(f"{where}: the leg is {length * 100:.1f} cm, shorter than one period of travel at "
                            f"{speed:g} m/s ({float(speed) * T_s * 100:.1f} cm)")
        segments.append(Leg(tuple(to.tolist()), float(speed)))
        here = to
    return PathSpec(tuple(segments), text)


def load_path(path: str, T_s: float | None = None) -> PathSpec:
    """A path file, read and validated (PathError naming the file and the entry; parse_path)."""
    p = FilePath(path)
    try:
        text = p.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise PathError(f"{path}: cannot be read ({exc})") from None
    return parse_path(text, p.name, T_s)


class Reference(NamedTuple):
    """What one period flies and tracks: the orbit (a shipped name or an orbit file: its kinematics are the
    period's base kinematics, its states X_d), where its period starts, origin_m (3,) [m, NED], and on a
    path the segment it belongs to and the orbit's mean velocity [m/s]."""

    orbit: str
    origin_m: np.ndarray
    segment: int = -1
    velocity_mps: tuple = (0.0, 0.0, 0.0)


class Plan(NamedTuple):
    """A path's references, one per period, and the point the vehicle holds after them (hover orbit)."""

    references: list
    hover_orbit: str
    end_m: np.ndarray

    def at(self, period: int) -> Reference:
        """The reference of ``period``: the plan's, and hover at the path's end after it."""
        if 0 <= period < len(self.references):
            return self.references[period]
        return Reference(self.hover_orbit, self.end_m, len(self.references) and self.references[-1].segment + 1)

    def orbits(self) -> list[str]:
        """Every orbit the plan flies, each once, in order of first use."""
        return list(dict.fromkeys([r.orbit for r in self.references] + [self.hover_orbit]))

    def shifted(self, by_m: np.ndarray, first_period: int, before: "Callable[[int], Reference] | None" = None) -> "Plan":
        """The plan moved by ``by_m`` [m] and started at ``first_period`` (a path given to a running stack:
        from the point it holds, at the next period not yet answered); the periods before keep
        ``before(period)``'s references (those already commanded; default: hover at ``by_m``)."""
        hold = Reference(self.hover_orbit, np.asarray(by_m, dtype=float), -1)
        refs = [before(p) if before else hold for p in range(first_period)]
        refs += [r._replace(origin_m=r.origin_m + by_m) for r in self.references]
        return Plan(refs, self.hover_orbit, self.end_m + by_m)


def ramp_speeds(speed: float, ramp: float) -> list[float]:
    """The speeds of a leg's ramp below ``speed``: ramp, 2 ramp, ... (< speed)."""
    n = int(math.ceil(speed / ramp - 1e-9))
    return [k * ramp for k in range(1, n) if k * ramp < speed - 1e-12]


def leg_speeds(length: float, speed: float, ramp: float, T: float, dwell: tuple = (1, 1)) -> list[float]:
    """The speed of each period of a leg: up the ramp (each step ``dwell[0]`` periods), at ``speed``, down
    the ramp (each step ``dwell[1]`` periods), travelling at most ``length`` (the longest such profile; if
    the ramps alone are too long, a lower top speed), then one more period in the ramp down at the ramp
    speed that brings the travel within ramp T / 2 of the length."""
    up = ramp_speeds(speed, ramp)
    for top in [speed] + up[::-1]:
        below = [u for u in up if u < top - 1e-12]
        rise = [u for u in below for _ in range(dwell[0])]
        fall = [u for u in below[::-1] for _ in range(dwell[1])]
        ramps = (sum(rise) + sum(fall)) * T
        if ramps + top * T <= length + 1e-12:
            cruise = int((length - ramps) / (top * T) + 1e-9)
            speeds = rise + [top] * cruise + fall
            break
    else:
        speeds = [up[0] if up else speed]
    rest = length - sum(speeds) * T
    extra = round(rest / T / ramp) * ramp
    if extra > 1e-12:  # the rest in one period of a ramp speed, where it belongs in the ramp down
        extra = min(extra, max(speeds))
        at = next((k for k in range(len(speeds) - 1, -1, -1) if speeds[k] >= extra - 1e-12), 0) + 1
        speeds.insert(at, extra)
    return speeds


def plan_path(spec: PathSpec, hover_orbit: str, T_s: float, orbit_for: Callable[[tuple], str],
              ramp_mps: float = RAMP_MPS, dwell: int = DWELL_PERIODS) -> Plan:
    """The plan of a path: one Reference per period, in order. ``orbit_for(velocity)`` names the orbit of
    a mean velocity (m/s, NED; (0, 0, 0): ``hover_orbit``), PathError if there is none."""
    refs, here = [], np.zeros(3)
    for i, seg in enumerate(spec.segments):
        if isinstance(seg, Hover):
            refs += [Reference(hover_orbit, here.copy(), i) for _ in range(seg.periods)]
            continue
        to = np.asarray(seg.to_m, dtype=float)
        length = float(np.linalg.norm(to - here))
        d = (to - here) / length
        origin = here.copy()
        for u in leg_speeds(length, seg.speed_mps, ramp_mps, T_s, dwell):
            v = tuple(float(c) for c in np.round(u * d, 12) + 0.0)
            try:
                orbit = orbit_for(v)
            except PathError as exc:
                raise PathError(f"path[{i}]: {exc}") from None
            refs.append(Reference(orbit, origin.copy(), i, v))
            origin = origin + u * d * T_s
        here = to
    return Plan(refs, hover_orbit, here.copy())


def cross_track_m(x: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N,) distance [m] of positions x (N, 3) from the straight line through a and b."""
    d = (b - a) / np.linalg.norm(b - a)
    r = x - a
    return np.linalg.norm(r - np.outer(r @ d, d), axis=1)


#: The floors of a flown path (issue #32, docs/maneuvers.md): position error at every hover segment's end,
#: and the largest cross-track distance on legs at most FLOOR_LEG_SPEED_MPS fast [m].
FLOOR_HOVER_END_M, FLOOR_CROSS_TRACK_M, FLOOR_LEG_SPEED_MPS = 0.05, 0.10, 0.5


def segment_periods(plan: Plan) -> dict[int, tuple[int, int]]:
    """segment index -> (first period, last period + 1) of the plan."""
    out: dict[int, tuple[int, int]] = {}
    for p, r in enumerate(plan.references):
        first, _ = out.get(r.segment, (p, p))
        out[r.segment] = (first, p + 1)
    return out


def path_report(spec: PathSpec, plan: Plan, x_m: np.ndarray, S: int) -> dict:
    """How a flight followed a path: positions x_m (N, 3) [m, NED] of every substep from period 0's start
    (row p S is boundary p; N may stop short where the flight did). One entry per segment: ``kind``
    (hover | to), ``target_m`` (the segment's end point), ``position_error_m`` (|x - target| at the
    boundary after its last period; None if not reached), ``max_cross_track_m`` (a leg's largest distance
    from its straight line over every substep of its periods; None for hover) and the leg's speed;
    ``final_position_error_m``: |x - end| at the last boundary of the plan."""
    x_m = np.asarray(x_m, dtype=float)
    spans, here, segments = segment_periods(plan), np.zeros(3), []
    for i, (seg, target) in enumerate(zip(spec.segments, spec.points())):
        first, end = spans[i]
        reached = end * S < len(x_m)
        entry = {"kind": "hover" if isinstance(seg, Hover) else "to", "target_m": target.tolist(),
                 "first_period": first, "periods": end - first,
                 "position_error_m": float(np.linalg.norm(x_m[end * S] - target)) if reached else None,
                 "max_cross_track_m": None}
        if isinstance(seg, Leg):
            rows = x_m[first * S:min(end * S + 1, len(x_m))]
            entry["speed_mps"] = seg.speed_mps
            entry["max_cross_track_m"] = float(cross_track_m(rows, here, target).max()) if len(rows) else None
        segments.append(entry)
        here = target
    last = len(plan.references) * S
    return {"segments": segments,
            "final_position_error_m": float(np.linalg.norm(x_m[last] - plan.end_m)) if last < len(x_m) else None}


def floor_failures(report: dict) -> list[str]:
    """The floors a flown path missed (docs/maneuvers.md), one line each; [] if it met them all."""
    out = []
    for i, s in enumerate(report["segments"]):
        if s["position_error_m"] is None:
            out.append(f"path[{i}]: not reached (the flight stopped before its end)")
        elif s["kind"] == "hover" and s["position_error_m"] > FLOOR_HOVER_END_M:
            out.append(f"path[{i}]: hover end {s['position_error_m'] * 100:.2f} cm from its point (floor "
                       f"{FLOOR_HOVER_END_M * 100:g} cm)")
        if (s["kind"] == "to" and s["speed_mps"] <= FLOOR_LEG_SPEED_MPS and s["max_cross_track_m"] is not None
                and s["max_cross_track_m"] > FLOOR_CROSS_TRACK_M):
            out.append(f"path[{i}]: cross-track {s['max_cross_track_m'] * 100:.2f} cm (floor "
                       f"{FLOOR_CROSS_TRACK_M * 100:g} cm at <= {FLOOR_LEG_SPEED_MPS:g} m/s)")
    return out
