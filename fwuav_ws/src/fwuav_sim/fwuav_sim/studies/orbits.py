"""Orbits of a commanded mean velocity (docs/maneuvers.md): forward, climbing and descending flight.

The hover problem of studies/hover.py with x(T) - x(0) = v T (HoverProblem.velocity_mps), solved by
continuation: from a genuine orbit at v_0 (the shipped hover orbit by default), SLSQP from the previous
orbit at velocities stepped towards the target (at most ``step`` m/s apart; a step that does not give a
genuine orbit is halved, down to ``min_step``). The budget is work: SQP iterations per step and the
number of halvings, never time. Each orbit found is refinement-checked as a hover orbit is (2x and 4x
the substeps), and the file records its one-period map's eigenvalues (the Floquet multipliers, in the
12 tangent coordinates of the boundary state) and its mechanical power. No ROS.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from fwuav_sim.model.kinematics import FlappingKinematics
from fwuav_sim.model.lie import expm_so3
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState, Envelope
from fwuav_sim.studies.hover import HoverProblem, StartResult, _values, solve_start, unpack
from fwuav_sim.tracking import rotation_vector

#: Central-difference step of the monodromy matrix in tangent coordinates (m, rad, m/s, rad/s).
MONODROMY_STEP = 1e-6
#: A decision variable within this fraction of its range of a bound is reported as at the bound.
AT_BOUND = 1e-4


@dataclass(frozen=True)
class Continuation:
    """The work of one orbit search: velocity steps of at most ``step`` m/s, halved down to ``min_step``
    where SLSQP does not reach a genuine orbit, each with at most ``max_iterations`` SQP iterations, each
    within ``trust`` (a fraction of every variable's range) of the orbit before it: the branch is
    followed, and neighbouring orbits of the family stay close (a step without this jumped from
    theta_B = 44 to 0 deg between 0.5 and 0.6 m/s, to a J within 0.2 %); 1 lifts it (the published box)."""

    step: float = 0.1
    min_step: float = 0.0125
    max_iterations: int = 300
    trust: float = 0.1

    def __post_init__(self) -> None:
        if not (0.0 < self.min_step <= self.step <= 1.0):
            raise ParameterError(f"step: need 0 < min_step <= step <= 1 m/s, got step {self.step!r}, "
                                 f"min_step {self.min_step!r}")
        if not (0.0 < self.trust <= 1.0):
            raise ParameterError(f"trust: must be in (0, 1] (a fraction of each variable's range), got {self.trust!r}")

    def around(self, problem: HoverProblem, x: np.ndarray) -> HoverProblem:
        """``problem`` with its bounds narrowed to ``trust`` x range around ``x`` (within the published box)."""
        if self.trust >= 1.0:
            return problem
        r = self.trust * (problem.ub - problem.lb)
        lo, hi = np.maximum(problem.lb, x - r), np.minimum(problem.ub, x + r)
        return replace(problem, lower=dict(zip(problem.names, lo)), upper=dict(zip(problem.names, hi)))
        if not (isinstance(self.max_iterations, int) and 1 <= self.max_iterations <= 100_000):
            raise ParameterError(f"max_iterations: must be an integer in [1, 100000], got {self.max_iterations!r}")


@dataclass
class Step:
    """One velocity of the continuation: the problem solved there and its result."""

    velocity_mps: tuple
    result: StartResult

    @property
    def genuine(self) -> bool:
        return self.result.orbit


def continuation(base: HoverProblem, v0: np.ndarray, start_velocity, target_velocity, budget: Continuation,
                 report=None) -> list[Step]:
    """Genuine orbits from ``v0`` (a decision vector of a genuine orbit at ``start_velocity``) towards
    ``target_velocity`` [m/s, NED], each step from the last genuine orbit; stops at the target or where a
    step of ``budget.min_step`` fails (the last step is then not genuine). ``report(step)`` is called after
    every attempt."""
    here, target = np.asarray(start_velocity, float), np.asarray(target_velocity, float)
    x, step, steps = np.asarray(v0, float), budget.step, []
    while np.linalg.norm(target - here) > 1e-12:
        gap = target - here
        nxt = target if np.linalg.norm(gap) <= step else here + gap / np.linalg.norm(gap) * step
        problem = budget.around(replace(base, velocity_mps=tuple(float(c) for c in nxt)), x)
        t0 = time.perf_counter()
        r = solve_start(problem, np.clip(x, problem.lb, problem.ub), len(steps), max_iterations=budget.max_iterations)
        r.wall_s = time.perf_counter() - t0
        attempt = Step(problem.velocity_mps, r)
        steps.append(attempt)
        if report:
            report(attempt)
        if attempt.genuine:
            here, x = nxt, r.v
            step = min(budget.step, step * 2.0)
        elif step / 2.0 >= budget.min_step - 1e-15:
            step /= 2.0
        else:
            break
    return steps


def active_bounds(problem: HoverProblem, v: np.ndarray) -> list[str]:
    """The decision variables of ``v`` at (within AT_BOUND of the range of) a bound, e.g. ['f (upper)']."""
    out = []
    for name, x, lo, hi in zip(problem.names, v, problem.lb, problem.ub):
        tol = AT_BOUND * (hi - lo)
        if x <= lo + tol:
            out.append(f"{name} (lower)")
        elif x >= hi - tol:
            out.append(f"{name} (upper)")
    return out


def tangent(reference: BodyState, state: BodyState) -> np.ndarray:
    """(B, 12) tangent coordinates of states against one reference state: x, log(R_d^T R), x_dot, Omega."""
    R_d = np.broadcast_to(reference.R[0], state.R.shape)
    return np.concatenate([state.x - reference.x, rotation_vector(state.R, R_d), state.x_dot - reference.x_dot,
                           state.Omega - reference.Omega], axis=1)


def floquet_multipliers(problem: HoverProblem, v: np.ndarray) -> np.ndarray:
    """The eigenvalues (12,) of the orbit's one-period map in tangent coordinates (central differences,
    one batch of 24 flights at the problem's substeps), largest modulus first. Translations are neutral
    (three multipliers 1); the others say whether the uncontrolled orbit is stable (all |lambda| < 1)."""
    kin, s0 = unpack(problem, np.asarray(v, float)[None])
    S = problem.substeps_per_period
    displacement = np.asarray(problem.velocity_mps) * float(kin.T)
    E = np.concatenate([np.eye(12), -np.eye(12)]) * MONODROMY_STEP
    starts = BodyState(s0.x + E[:, 0:3], s0.R @ expm_so3(E[:, 3:6]), s0.x_dot + E[:, 6:9], s0.Omega + E[:, 9:12])
    tr = simulate(problem.model, FlappingKinematics.stack([kin] * 24), starts, 1, S,
                  envelope=Envelope(max_speed=50.0, max_rate=5000.0))
    end = tr.state_at(S)
    target = BodyState(s0.x + displacement, s0.R, s0.x_dot, s0.Omega)
    Y = tangent(target, end)
    M = (Y[:12] - Y[12:]).T / (2.0 * MONODROMY_STEP)
    lam = np.linalg.eigvals(M)
    return lam[np.argsort(-np.abs(lam))]


def mechanical_power(problem: HoverProblem, v: np.ndarray) -> dict:
    """The joint power over one period [W]: its mean (the work the actuators do per second, negative work
    counted as recovered) and the mean of its positive part (none recovered), total and per joint."""
    kin, s0 = unpack(problem, np.asarray(v, float)[None])
    S = problem.substeps_per_period
    tr = simulate(problem.model, kin, s0, 1, S, diagnostics=True)
    t, P = tr.t[0], tr.diagnostics["power"][0]  # (S + 1,), (S + 1, 3): right wing, left wing, abdomen
    T = float(t[-1] - t[0])
    mean = np.trapezoid(P, t, axis=0) / T
    positive = np.trapezoid(np.maximum(P, 0.0), t, axis=0) / T
    return {"mean_W": float(mean.sum()), "mean_positive_W": float(positive.sum()),
            "mean_positive_W_per_kg": float(positive.sum()) / float(problem.model.params.m),
            "mean_W_by_joint": {"right_wing": float(mean[0]), "left_wing": float(mean[1]), "abdomen": float(mean[2])}}


# -- ./fwuav orbit -----------------------------------------------------------------------------------------

#: The default start of a continuation: each variant's and abdomen choice's genuine hover orbit.
HOVER = {("paper", "varying"): "hover_abdomen", ("paper", "fixed"): "hover_no_abdomen",
         ("consistent", "varying"): "orbit_consistent_varying", ("consistent", "fixed"): "orbit_consistent_fixed"}
FAMILY_TABLE, FAMILY_FIGURE = "family.json", "family.png"


def orbit_file_name(variant: str, abdomen: str, v) -> str:
    """orbit_paper_varying_vx+0.50_vz-0.10.yaml: the file of an orbit in a family folder."""
    return f"orbit_{variant}_{abdomen}_vx{v[0]:+.2f}_vz{v[2]:+.2f}.yaml"


def velocity_orbit_document(problem: HoverProblem, r: StartResult, provenance: dict) -> tuple[dict, dict]:
    """The scenario document of an orbit found for ``problem`` (orbit_document, with ``mean_velocity`` when
    it moves and the orbit_record fields in its orbit block) and that record: what ./fwuav orbit and the
    path family write."""
    from fwuav_sim.studies.multistart import orbit_document

    record = orbit_record(problem, r)
    doc = orbit_document(problem, r, provenance)
    if any(problem.velocity_mps):
        doc = {**doc, "mean_velocity": [float(c) for c in problem.velocity_mps]}
    doc["orbit"].update(record)
    return doc, record


def orbit_record(problem: HoverProblem, r: StartResult) -> dict:
    """What an orbit file records besides the optimizer's fields: mean velocity, displacement per period,
    Floquet multipliers (moduli and the complex values), mechanical power, the bounds that are active."""
    kin, _ = unpack(problem, r.v[None])
    lam = floquet_multipliers(problem, r.v)
    return {"mean_velocity_mps": list(problem.velocity_mps),
            "displacement_per_period_m": (np.asarray(problem.velocity_mps) * float(kin.T)).tolist(),
            "floquet_multipliers": {"modulus": [float(abs(x)) for x in lam], "real": [float(x.real) for x in lam],
                                    "imag": [float(x.imag) for x in lam],
                                    "largest_modulus": float(abs(lam[0]))},
            "power": mechanical_power(problem, r.v), "active_bounds": active_bounds(problem, r.v)}


def family_row(problem: HoverProblem, r: StartResult, record: dict) -> dict:
    """One orbit of a family as the table and figure show it."""
    d = {k: float(a[0]) for k, a in _values(problem, np.asarray(r.v)[None]).items()}
    return {"velocity_mps": list(problem.velocity_mps), "speed_mps": float(np.linalg.norm(problem.velocity_mps)),
            "J": r.J, "f_Hz": float(d["f"]), "beta_deg": float(np.degrees(d["beta"])),
            "theta_B_deg": float(np.degrees(d["theta_B"])), "power_W": record["power"]["mean_positive_W"],
            "largest_floquet_modulus": record["floquet_multipliers"]["largest_modulus"],
            "active_bounds": record["active_bounds"], "refinement_J_change": r.refinement.J_change}


def write_family(rows: list[dict], out) -> None:
    """family.json and family.png (J, frequency, pitch and power against the speed of each orbit)."""
    import json

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    (out / FAMILY_TABLE).write_text(json.dumps({"orbits": rows}, indent=1) + "\n")
    fig, ax = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    fwd = [r for r in rows if r["velocity_mps"][2] == 0.0]
    other = [r for r in rows if r["velocity_mps"][2] != 0.0]
    for a, key, label in zip(ax.flat, ("J", "f_Hz", "theta_B_deg", "power_W"),
                             ("J (paper's objective)", "flapping frequency f [Hz]", "body pitch θ_B(0) [deg]",
                              "mean positive joint power [W]")):
        for group, style, name in ((fwd, "o-", "level (v_z = 0)"), (other, "s", "climbing / descending")):
            if group:
                a.plot([r["velocity_mps"][0] for r in group], [r[key] for r in group], style, label=name)
        a.set_ylabel(label)
        a.grid(alpha=0.3)
    for a in ax[1]:
        a.set_xlabel("forward speed v_x [m/s]")
    ax[0, 0].legend(fontsize=8)
    fig.suptitle("Orbits of a commanded mean velocity (./fwuav orbit)")
    fig.tight_layout()
    fig.savefig(out / FAMILY_FIGURE, dpi=110)
    plt.close(fig)


def main(args) -> int:
    import sys
    from pathlib import Path

    import yaml

    from fwuav_sim.outputs import OutputError, check_new_file, check_outputs
    from fwuav_sim.scenario import ScenarioError, load_scenario
    from fwuav_sim.studies.hover import vector_from

    targets = [tuple(float(c) for c in v) for v in args.velocity]
    try:
        budget = Continuation(step=args.step, min_step=args.step / 8, max_iterations=args.max_iterations,
                              trust=args.trust)
        base = HoverProblem(variant=args.variant, abdomen=args.abdomen)
        name = args.start or HOVER[(args.variant, args.abdomen)]
        try:
            start = load_scenario(name)
        except ScenarioError as exc:
            raise ScenarioError(f"--from {exc}") from None
        if args.frequency == "start":  # every orbit flies the start's period: a path switches between them
            base = replace(base, fixed={"f": float(start.kinematics.f)})
        for v in targets:  # each refused in one line before any work (a lateral component, say)
            replace(base, velocity_mps=v)
        if start.model.aero.variant != base.variant:
            raise ScenarioError(f"--from {name}: a {start.model.aero.variant} orbit, not {base.variant}")
        x = vector_from(base, start)
        base.check_start(x)
        here = start.mean_velocity
    except (ParameterError, ScenarioError) as exc:
        print(f"fwuav orbit: {exc}", file=sys.stderr)
        return 2
    single = len(targets) == 1
    try:
        if single:
            files = [check_new_file(args.output, "-o/--output", args.force, suffix=".yaml")]
        else:
            out = check_outputs(args.output, "-o/--output", [orbit_file_name(base.variant, base.abdomen, v)
                                                             for v in targets] + [FAMILY_TABLE, FAMILY_FIGURE],
                                args.force)
            files = [out / orbit_file_name(base.variant, base.abdomen, v) for v in targets]
    except OutputError as exc:
        print(f"fwuav orbit: {exc}", file=sys.stderr)
        return 2

    def report(step: Step) -> None:
        r = step.result
        v = ", ".join(f"{c:g}" for c in step.velocity_mps)
        print(f"  v = ({v}) m/s: J {r.J:.6f}, violation {r.violation:.1e}, {r.iterations} iterations, "
              f"{r.wall_s:.0f} s; {'genuine' if r.orbit else 'not genuine: ' + r.message}", flush=True)

    print(f"fwuav orbit: {len(targets)} orbit(s), variant {base.variant}, abdomen {base.abdomen}, frequency "
          f"{'fixed at the start orbit' + chr(39) + 's ' + format(base.fixed['f'], '.6g') + ' Hz' if base.fixed else 'free'}, from {name} "
          f"(v = {', '.join(f'{c:g}' for c in here)} m/s); steps of at most {budget.step:g} m/s (halved down to "
          f"{budget.min_step:g}), <= {budget.max_iterations} SQP iterations each, within {budget.trust:g} of each "
          f"variable's range of the orbit before", flush=True)
    rows, t0 = [], time.perf_counter()
    try:
        for v, path in zip(targets, files):
            steps = continuation(base, x, here, v, budget, report)
            last = steps[-1] if steps else None
            if steps and not last.genuine:
                problem = replace(base, velocity_mps=last.velocity_mps)
                reached = [s for s in steps if s.genuine]
                print(f"fwuav orbit: NOT FOUND at v = {v}: the continuation reached "
                      f"{reached[-1].velocity_mps if reached else here} m/s; the step to {last.velocity_mps} "
                      f"ends with violation {last.result.violation:.1e} (J {last.result.J:.4g}); bounds active "
                      f"there: {', '.join(active_bounds(problem, last.result.v)) or 'none'}", file=sys.stderr)
                if rows and not single:
                    write_family(rows, Path(args.output))
                return 1
            problem = replace(base, velocity_mps=v)
            if steps:
                r = last.result
            else:  # the start is the target itself: its refinement check and record
                r = solve_start(problem, x, 0, max_iterations=1)
            doc, record = velocity_orbit_document(problem, r, {"continuation_from": name, "steps": len(steps),
                                                               "step_mps": budget.step, "trust": budget.trust,
                                                               "fixed": dict(base.fixed)})
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(f"# Orbit from ./fwuav orbit (variant {base.variant}, abdomen {base.abdomen}, mean "
                            f"velocity {list(v)} m/s NED); J = {r.J:.6f}\n" + yaml.safe_dump(doc, sort_keys=False))
            rows.append(family_row(problem, r, record))
            lam = record["floquet_multipliers"]["modulus"]
            print(f"FOUND v = {list(v)} m/s: J = {r.J:.6f}, f = {rows[-1]['f_Hz']:.4f} Hz, theta_B = "
                  f"{rows[-1]['theta_B_deg']:.2f} deg, power {record['power']['mean_positive_W'] * 1e3:.3f} mW; Floquet "
                  f"moduli {' '.join(f'{m:.3g}' for m in lam)}; active bounds: "
                  f"{', '.join(record['active_bounds']) or 'none'}\n{r.refinement.describe()}\nwrote {path}", flush=True)
            x, here = r.v, v
    except KeyboardInterrupt:
        print(f"\nfwuav orbit: interrupted after {time.perf_counter() - t0:.0f} s; {len(rows)} orbit(s) written",
              file=sys.stderr)
        return 130
    if not single:
        write_family(rows, Path(args.output))
        print(f"wrote {Path(args.output) / FAMILY_TABLE} and {FAMILY_FIGURE}")
    return 0
