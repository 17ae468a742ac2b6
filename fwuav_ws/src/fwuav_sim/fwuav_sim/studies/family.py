"""The family of orbits a path flies (docs/maneuvers.md): the shipped orbits of scenarios/family/ and the
ones ./fwuav computed before (a cache folder), looked up by mean velocity, and the missing ones computed
on request by continuation (studies/orbits.py). No ROS.

Every orbit of a family flaps at its hover orbit's frequency (``./fwuav orbit --frequency start``), so a
path switches between them period by period with one period T.
"""
from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml

from fwuav_sim.path import PathError
from fwuav_sim.model.wind import Wind
from fwuav_sim.scenario import REFERENCE, SCENARIO_DIR, held_orbit_document, load_scenario
from fwuav_sim.studies.hover import HoverProblem, vector_from
from fwuav_sim.studies.orbits import Continuation, continuation, velocity_orbit_document

FAMILY_DIR = SCENARIO_DIR / "family"
#: Velocities of two orbits are the same when they differ by less than this [m/s].
SAME_VELOCITY = 1e-9
#: The continuation of a missing orbit: steps of a path's ramp, within the trust region of the family.
COMPUTE = Continuation(step=0.05, min_step=0.05 / 8, max_iterations=300, trust=0.1)


def shipped_dir() -> Path:
    """The shipped family's folder: scenarios/family/ of the source tree (or a symlink install), else that
    of share/fwuav_sim in an installed workspace (where scenario.resolve finds its orbits too)."""
    if FAMILY_DIR.is_dir():
        return FAMILY_DIR
    from fwuav_sim.scenario import _installed_candidates

    return next((c for c in _installed_candidates("family") if c.is_dir()), FAMILY_DIR)


def cache_dir() -> Path:
    """Where computed orbits are kept: $FWUAV_ORBIT_CACHE, else ~/.cache/fwuav/orbits."""
    return Path(os.environ.get("FWUAV_ORBIT_CACHE") or Path.home() / ".cache" / "fwuav" / "orbits")


def orbit_name(velocity) -> str:
    """The file name of an orbit of the paper's family by velocity (6 decimals of m/s)."""
    v = [0.0 if abs(c) < 5e-7 else c for c in velocity]
    return f"orbit_vx{v[0]:+.6f}_vy{v[1]:+.6f}_vz{v[2]:+.6f}.yaml"


class Family:
    """The orbits of one variant's family (abdomen undulating, the hover orbit's frequency), by velocity."""

    def __init__(self, variant: str = "paper", dirs: tuple | None = None, compute: bool = True, report=None) -> None:
        self.variant, self.compute, self.report = variant, compute, report
        self.hover = REFERENCE[variant]
        self.shipped = shipped_dir()
        self.dirs = tuple(Path(d) for d in (dirs if dirs is not None else (self.shipped, cache_dir())))
        self.known: dict[tuple, str] = {}
        for d in self.dirs:
            for f in sorted(d.glob("*.yaml")) if d.is_dir() else []:
                doc = yaml.safe_load(f.read_text())
                if (doc or {}).get("model", {}).get("variant", "paper") == variant and "mean_velocity" in doc:
                    self.known.setdefault(tuple(float(c) for c in doc["mean_velocity"]), self._name(f, self.shipped))
        self.T_s = float(load_scenario(self.hover).kinematics.T)

    @staticmethod
    def _name(f: Path, shipped: Path) -> str:
        """How a command names an orbit file: family/<stem> for a shipped one (any simulator finds it among
        its shipped scenarios), the file's path for one of the cache."""
        return f"family/{f.stem}" if f.parent.resolve() == shipped.resolve() else str(f)

    def lookup(self, velocity) -> str | None:
        v = np.asarray(velocity, dtype=float)
        if not np.any(v):
            return self.hover
        for k, path in self.known.items():
            if np.abs(np.asarray(k) - v).max() < SAME_VELOCITY:
                return path
        return None

    def orbit_for(self, velocity) -> str:
        """The orbit of mean velocity ``velocity`` [m/s, NED]: a known one, or computed (and kept in the
        cache) by continuation from the known orbit nearest it on its own ray (or hover). PathError if
        there is none to be found (or ``compute`` is off)."""
        found = self.lookup(velocity)
        if found:
            return found
        v = np.asarray(velocity, dtype=float)
        if not self.compute:
            raise PathError(f"no orbit of mean velocity {v.tolist()} m/s in the family ({', '.join(map(str, self.dirs))})")
        start, start_v = self._nearest_on_ray(v)
        problem = self._problem()
        base = replace(problem, velocity_mps=tuple(start_v))
        if self.report:
            self.report(f"computing the orbit of {v.round(6).tolist()} m/s from {Path(start).stem} "
                        f"(continuation, steps of {COMPUTE.step:g} m/s) ...")
        steps = continuation(base, vector_from(base, load_scenario(start)), start_v, v, COMPUTE)
        if not steps or not steps[-1].genuine:
            raise PathError(f"no orbit of mean velocity {v.round(6).tolist()} m/s: the continuation from "
                            f"{Path(start).stem} stopped at "
                            f"{[s.velocity_mps for s in steps if s.genuine][-1:] or start_v.tolist()} m/s")
        r = steps[-1].result
        final = replace(problem, velocity_mps=tuple(float(c) for c in v))
        doc, _ = velocity_orbit_document(final, r, {"continuation_from": Path(start).stem, "fixed": dict(problem.fixed)})
        out = cache_dir() / orbit_name(v)
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(f".{out.name}.{os.getpid()}.tmp")
        tmp.write_text(f"# Orbit of the path family (./fwuav, docs/maneuvers.md), mean velocity {v.tolist()} m/s\n"
                       + yaml.safe_dump(doc, sort_keys=False))
        os.replace(tmp, out)
        self.known[tuple(float(c) for c in v)] = str(out)
        return str(out)

    def _problem(self) -> HoverProblem:
        return HoverProblem(variant=self.variant, abdomen="varying",
                            fixed={"f": float(load_scenario(self.hover).kinematics.f)})

    def _nearest_on_ray(self, v: np.ndarray) -> tuple[str, np.ndarray]:
        """The known orbit on the ray of v (same direction) with the largest speed below |v|, else hover."""
        d, speed = v / np.linalg.norm(v), float(np.linalg.norm(v))
        best, best_v = self.hover, np.zeros(3)
        for k, path in self.known.items():
            k = np.asarray(k)
            s = float(np.linalg.norm(k))
            if 0 < s < speed and np.abs(k / s - d).max() < 1e-9 and s > np.linalg.norm(best_v):
                best, best_v = path, k
        return best, best_v


def held_orbit(wind: Wind, variant: str = "paper", report=None, compute: bool = True) -> tuple[str, tuple, str] | None:
    """The orbit a controller holds its place on in ``wind`` (docs/wind.md): the family orbit whose velocity
    through the air is minus the wind's steady part in the x-z plane (a headwind of 0.5 m/s: the 0.5 m/s
    forward orbit), found or computed (the orbit cache), and held in that steady wind. The lateral part is not
    held (the vehicle is symmetric: no orbit of this model flies sideways); gusts and turbulence are not told.
    Returns (orbit name, the held wind (3,) [m/s], its scenario.held_orbit_document) or None when the wind has
    no steady part in the plane (the reference is then the hover orbit, in still air). PathError if no orbit
    is found (``compute`` False: if it is neither shipped nor in the cache)."""
    w = np.asarray(wind.steady_mps, dtype=float) * np.array([1.0, 0.0, 1.0])
    if not np.any(w):
        return None
    name = Family(variant, compute=compute, report=report).orbit_for(tuple(-w))
    held = tuple(float(c) for c in w)
    return name, held, held_orbit_document(load_scenario(name), name, held)


def held_orbit_file(held: tuple[str, tuple, str]) -> str:
    """The document of a held_orbit result as a file of the orbit cache (held/, named by its content), for a
    process that needs a reference by name (a campaign's workers, the wind study)."""
    import hashlib

    out = cache_dir() / "held" / f"held_{hashlib.sha256(held[2].encode()).hexdigest()[:16]}.yaml"
    if not out.is_file():
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(f".{out.name}.{os.getpid()}.tmp")
        tmp.write_text(held[2])
        os.replace(tmp, out)
    return str(out)
