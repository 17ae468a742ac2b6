"""``./fwuav hover``: multistart SQP for a hover orbit (or --polish a given one), written as a
scenario file that ./fwuav simulate, the simulator and the MPC read directly."""
from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from fwuav_sim.studies.hover import (NEARLY_FEASIBLE, Abandonment, HoverProblem, StartResult, feasibility_statement, random_starts,
                                     solve_start, unpack, vector_from)
from fwuav_sim.engine import first_done, result_of
from fwuav_sim.model.params import ParameterError
from fwuav_sim.outputs import OutputError, check_new_file
from fwuav_sim.scenario import ScenarioError, load_scenario


def _run_start(problem: HoverProblem, v0: np.ndarray, index: int, max_iterations: int,
               abandon: Abandonment | None) -> StartResult:
    """The work of one start: a pure function of (problem, start vector, options), so any pool can run it."""
    import numba

    numba.set_num_threads(1)  # one worker process per core: no nested threads
    return solve_start(problem, v0, index, max_iterations=max_iterations, abandon=abandon)


@dataclass(frozen=True)
class SearchBudget:
    """The work of a multistart (docs/model.md §7), counted in SQP iterations; the wall-clock
    ``time_limit_s`` is only a safety net. No new start is submitted once the elapsed time plus the
    polish reserve (polish_iterations x the measured seconds per iteration x rounds of polish on the
    workers) reaches the time limit; the polish itself always runs, and any overrun is reported."""

    max_iterations: int = 150  #: per start
    abandon: Abandonment | None = Abandonment()
    polish_top: int = 2  #: nearly feasible results (violation < NEARLY_FEASIBLE) re-converged, lowest J first
    polish_iterations: int = 300
    time_limit_s: float = 270.0


@dataclass
class SearchOutcome:
    results: list  #: the finished starts, in start order
    polished: list  #: the polish runs, best candidate first
    cut: bool  #: the safety net stopped submitting starts
    skipped_starts: int
    wall_s: float
    overrun_s: float  #: wall time beyond time_limit_s (the polish is never dropped), 0 if none

    @property
    def all(self) -> list:
        return self.results + self.polished

    @property
    def genuine(self) -> list:
        return [r for r in self.all if r.orbit]

    @property
    def iterations(self) -> int:
        return sum(r.iterations for r in self.all)


def _found(results) -> str:
    """The progress line's verdict, by the one test of "found" (StartResult.orbit, refinement check)."""
    genuine = [r for r in results if r.orbit]
    near = [r for r in results if r.nearly_feasible and not r.orbit]
    s = (f"found {len(genuine)} genuine, best J {min(r.J for r in genuine):.6f}" if genuine
         else "no genuine orbit yet")
    if near:
        c = min(near, key=lambda r: r.J)
        s += f"; best candidate J {c.J:.6f} (violation {c.violation:.1e}, not yet genuine)"
    return s


def _progress(done: int, total: int, results, abandoned: int, t0: float) -> None:
    bar = "#" * int(30 * done / max(total, 1))
    end = "\r" if sys.stderr.isatty() else "\n"
    print(f"[{bar:<30}] starts {done}/{total} ({abandoned} abandoned)  {_found(results)}  "
          f"{time.perf_counter() - t0:5.0f} s", end=end, file=sys.stderr, flush=True)


def _verdict(r: StartResult) -> str:
    if r.orbit:
        return "genuine orbit (passes the refinement check)"
    if r.refinement:
        return "periodic only at its own substeps (fails the refinement check)"
    return "nearly feasible: polish candidate" if r.nearly_feasible else "not periodic"


def polish_candidates(results: list, n: int) -> list:
    """The n lowest-J nearly feasible results (scaled violation < NEARLY_FEASIBLE), ties by start index."""
    return sorted((r for r in results if r.nearly_feasible), key=lambda r: (r.J, r.start_index))[:n]


def engine(workers: int | None = None, scheduler: str | None = None):
    """The starts' pool: the project's Dask engine (fwuav_sim.engine, as ./fwuav campaign), an embedded
    local cluster of ``workers`` processes or an existing ``scheduler``; started."""
    from fwuav_sim.engine import Engine

    # one BLAS thread per worker process of the embedded cluster (SLSQP's least squares on shared
    # cores), inherited by the workers it starts; workers of an existing scheduler are the user's
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    eng = Engine(workers=workers, scheduler=scheduler)
    eng.start()
    return eng


def _close(pool) -> None:
    (pool.close if hasattr(pool, "close") else pool.shutdown)()


def multistart(problem: HoverProblem, starts: np.ndarray, workers: int, budget: SearchBudget,
               pool=None, t0: float | None = None) -> SearchOutcome:
    """Every start through SLSQP (with early abandonment) on ``workers`` processes, then the polish of
    the ``budget.polish_top`` best nearly feasible results on the same workers. The set of results
    depends only on the starts and the budget unless the time-limit safety net binds (counted from
    ``t0``, time.perf_counter(), default now; the first ``workers`` starts always run)."""
    t0 = time.perf_counter() if t0 is None else t0
    results: list[StartResult] = []
    pending, nxt, cut, skipped = set(), 0, False, 0
    own = pool is None
    pool = engine(workers) if own else pool
    try:
        while nxt < len(starts) or pending:
            while nxt < len(starts) and len(pending) < workers:
                if results and time.perf_counter() - t0 + _polish_reserve(results, budget, workers) > budget.time_limit_s:
                    cut, skipped = True, len(starts) - nxt
                    print(f"  time limit (safety net): {skipped} start(s) not run, polish reserved",
                          file=sys.stderr, flush=True)
                    nxt = len(starts)
                    break
                pending.add(pool.submit(_run_start, problem, starts[nxt], nxt, budget.max_iterations,
                                        budget.abandon))
                nxt += 1
            if not pending:
                break
            done, pending = first_done(pending)
            for f in done:
                r = result_of(f)
                results.append(r)
                print(f"  start {r.start_index}: J {r.J:.6f}, violation {r.violation:.1e}, {r.iterations} iterations, "
                      f"{r.wall_s:.0f} s, {r.message}; {_verdict(r)}", file=sys.stderr, flush=True)
            _progress(len(results), len(starts), results, sum(r.abandoned for r in results), t0)
        print(file=sys.stderr)
        results.sort(key=lambda r: r.start_index)
        polished = polish_best(problem, results, budget, workers, pool)
    finally:
        if own:
            _close(pool)
    wall = time.perf_counter() - t0
    return SearchOutcome(results, polished, cut, skipped, wall, max(0.0, wall - budget.time_limit_s))


def _polish_reserve(results: list, budget: SearchBudget, workers: int) -> float:
    """Wall seconds to keep for the polish: its iterations at the measured seconds per iteration."""
    its = sum(r.iterations for r in results)
    if not budget.polish_top or not its:
        return 0.0
    rounds = -(-budget.polish_top // workers)
    return rounds * budget.polish_iterations * sum(r.wall_s for r in results) / its


def polish_best(problem: HoverProblem, results: list, budget: SearchBudget, workers: int, pool=None) -> list:
    """Second phase: re-run SLSQP (no abandonment, budget.polish_iterations) from the polish_top
    lowest-J nearly feasible results, in parallel; the first phase stops at its iteration limit or by
    abandonment. Never dropped for time: the caller reports any overrun of the time limit."""
    near = polish_candidates(results, budget.polish_top)
    if not near:
        return []
    own = pool is None
    pool = engine(workers) if own else pool
    try:
        futures = [pool.submit(_run_start, problem, r.v, r.start_index, budget.polish_iterations, None) for r in near]
        out = []
        for r, f in zip(near, futures):
            p = result_of(f)
            p.message = f"polished: {p.message}"
            print(f"  polish of start {r.start_index}: J {r.J:.6f} -> {p.J:.6f}, violation {p.violation:.1e}, "
                  f"{p.iterations} iterations, {p.wall_s:.0f} s; {_verdict(p)}", file=sys.stderr, flush=True)
            out.append(p)
    finally:
        if own:
            _close(pool)
    return out


def orbit_document(problem: HoverProblem, r: StartResult, record: dict) -> dict:
    """The orbit as a scenario document (docs/model.md §7 layout) with its J, residuals and record."""
    kin, s0 = unpack(problem, r.v[None])
    w, a = kin.right, kin.abdomen
    f = lambda x: float(np.asarray(x).reshape(-1)[0])  # noqa: E731
    return {
        "model": {"variant": problem.variant},
        "kinematics": {"f": f(kin.f), "beta": f(kin.beta),
                       "right": {k: f(getattr(w, k)) for k in w.__dataclass_fields__},
                       "abdomen": {k: f(getattr(a, k)) for k in a.__dataclass_fields__}},
        "initial_state": {"x": [0.0, 0.0, 0.0], "R": {"theta_B": f(r.v[problem.names.index("theta_B")])},
                          "x_dot": s0.x_dot[0].tolist(), "Omega": s0.Omega[0].tolist()},
        "simulation": {"periods": 1, "substeps_per_period": problem.substeps_per_period},
        "orbit": {"J": r.J, "abdomen": problem.abdomen, "substeps_per_period": problem.substeps_per_period,
                  "residuals": {"x_m": r.residual_x_m, "x_dot_mps": r.residual_x_dot_mps,
                                "max_scaled_violation": r.violation},
                  "refinement": r.refinement.as_record(),
                  "solver": {"method": "SLSQP (scipy), batched forward differences", "iterations": r.iterations,
                             "wall_s": round(r.wall_s, 2), "message": r.message, **record}},
    }


def budget_from(args) -> SearchBudget:
    abandon = None if args.no_abandon else Abandonment(patience=args.patience)
    return SearchBudget(max_iterations=args.max_iterations, abandon=abandon, polish_top=args.polish_top,
                        polish_iterations=args.polish_iterations, time_limit_s=args.time_limit * 60.0)


def main(args) -> int:
    try:
        problem = HoverProblem(variant=args.variant, abdomen=args.abdomen)
        budget = budget_from(args)
        if args.polish:
            try:
                orbit = load_scenario(args.polish)
            except ScenarioError as exc:
                raise ScenarioError(f"--polish {exc}") from None
            start = vector_from(problem, orbit)
            problem.check_start(start)
            starts, record = start[None], {"polished_from": str(args.polish)}
        else:
            if args.starts < 1 or args.workers < 1:
                raise ParameterError("starts, workers: must be >= 1")
            starts = None  # drawn and screened by _search
            record = {"starts": args.starts, "seed": args.seed, "workers": args.workers, "screened": args.screen,
                      "max_iterations": budget.max_iterations, "polished_best": budget.polish_top,
                      "polish_iterations": budget.polish_iterations,
                      "abandonment": None if budget.abandon is None else vars(budget.abandon).copy(),
                      "time_limit_s": budget.time_limit_s}
    except (ParameterError, ScenarioError) as exc:
        print(f"fwuav hover: {exc}", file=sys.stderr)
        return 2
    out = Path(args.output or f"runs/hover/orbit_{problem.variant}_{problem.abdomen}"
               + ("_polished" if args.polish else f"_seed{args.seed}") + ".yaml")
    try:  # before the search: an orbit file is not replaced without --force
        check_new_file(out, "-o/--output", bool(getattr(args, "force", False)))
    except OutputError as exc:
        print(f"fwuav hover: {exc}", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    print(f"hover orbit: variant {problem.variant}, abdomen {problem.abdomen}, {problem.n} variables, "
          + (f"polish of {args.polish}" if args.polish else
             f"{args.starts} start(s) from {args.screen} screened (seed {args.seed}) on {args.workers} worker(s), "
             f"<= {budget.max_iterations} SQP iterations each"
             + (f" (abandoned when the merit gains < {budget.abandon.min_progress:.0%} in {budget.abandon.patience}"
                f" iterations or stays > {budget.abandon.hopeless_merit:g} after {budget.abandon.hopeless_after})"
                if budget.abandon else "")
             + f", polish of the best {budget.polish_top} nearly feasible (violation < {NEARLY_FEASIBLE:g}) "
             f"<= {budget.polish_iterations} iterations; safety net {budget.time_limit_s:.0f} s"), flush=True)
    print(feasibility_statement(), flush=True)
    try:
        outcome = _search(problem, starts, budget, args, t0)
    except KeyboardInterrupt:
        print(f"\nfwuav hover: interrupted after {time.perf_counter() - t0:.0f} s; no orbit written (the starts "
              f"that finished are listed above)", file=sys.stderr)
        return 130
    if outcome is None:
        return 2
    return _report(problem, outcome, budget, args, record, out, t0)


def _search(problem: HoverProblem, given: np.ndarray | None, budget: SearchBudget, args,
            t0: float) -> SearchOutcome | None:
    """The polish of the ``given`` start (shape (1, n)), or else the multistart on the engine; None if the
    engine cannot start."""
    if given is not None:
        return SearchOutcome([solve_start(problem, given[0], 0, max_iterations=args.max_iterations)], [],
                             False, 0, 0.0, 0.0)
    starts = random_starts(problem, args.starts, args.seed, screen=args.screen)
    print(f"  screened {max(args.screen, args.starts)} candidates in {time.perf_counter() - t0:.0f} s",
          file=sys.stderr, flush=True)
    scheduler = getattr(args, "scheduler", None)
    try:
        pool = engine(None if scheduler else args.workers, scheduler)
    except Exception as exc:  # EngineError: an unreachable scheduler, refused before any start
        print(f"fwuav hover: {exc}", file=sys.stderr)
        return None
    with pool:  # closed on the way out; a Ctrl-C while it closes is raised then (Engine.__exit__): no orbit written
        print(f"  engine: {pool.describe()}", file=sys.stderr, flush=True)
        return multistart(problem, starts, pool.n_workers if scheduler else args.workers, budget, pool=pool, t0=t0)


def _report(problem: HoverProblem, outcome: SearchOutcome, budget: SearchBudget, args, record: dict, out: Path,
            t0: float) -> int:
    """Print the outcome; write the best genuine orbit to ``out`` (exit 0), or say none was found (exit 1)."""
    results = outcome.all
    feasible = outcome.genuine
    wall = time.perf_counter() - t0
    overrun = max(0.0, wall - budget.time_limit_s) if not args.polish else 0.0
    summary = (f"{len(results)} runs ({len(outcome.results)} starts, {sum(r.abandoned for r in results)} abandoned, "
               f"{len(outcome.polished)} polished), {outcome.iterations} SQP iterations, "
               f"{sum(r.evaluations for r in results)} trajectories, {wall:.0f} s"
               + (f"; safety net: {outcome.skipped_starts} start(s) not run" if outcome.cut else "")
               + (f"; the polish overran the time limit by {overrun:.0f} s" if overrun > 0 else ""))
    if not feasible:
        unrefined = [r for r in results if r.refinement is not None]
        for r in unrefined:
            print(f"  start {r.start_index} is periodic at {problem.substeps_per_period} substeps but not under "
                  f"refinement:\n{r.refinement.describe()}", file=sys.stderr)
        print(f"fwuav hover: NOT FOUND: no run converged to a genuine orbit ({_found(results)}; "
              f"{len(unrefined)} periodic only at their own substeps); {summary}", file=sys.stderr)
        return 1
    best = min(feasible, key=lambda r: (r.J, r.start_index))
    record.update({"best_start": best.start_index, "finished_starts": len(outcome.results),
                   "abandoned_starts": sum(r.abandoned for r in outcome.results), "feasible_runs": len(feasible),
                   "total_iterations": outcome.iterations, "total_wall_s": round(wall, 1),
                   "time_limit_reached": outcome.cut, "overrun_s": round(overrun, 1)})
    out.parent.mkdir(parents=True, exist_ok=True)
    header = (f"# Hover orbit from ./fwuav hover (variant {problem.variant}, abdomen {problem.abdomen}); "
              f"J = {best.J:.6f}\n")
    out.write_text(header + yaml.safe_dump(orbit_document(problem, best, record), sort_keys=False))
    print(f"FOUND J = {best.J:.6f}  |x(T)-x(0)| = {best.residual_x_m:.2e} m  |x_dot(T)-x_dot(0)| = "
          f"{best.residual_x_dot_mps:.2e} m/s  ({len(feasible)} genuine of {summary})")
    print(best.refinement.describe())
    print(f"wrote {out}")
    return 0
