"""``./fwuav bench`` (section mpc): the closed loop from the paper's initial state, in-process
(Session + solver, no DDS), with this solver and, in the same run, with the pre-#11 settings
(LEGACY_OPTIONS), so the speed-up is a ratio measured on one machine at one load. A measurement,
not a test."""
from __future__ import annotations

import numpy as np

from fwuav_sim.benchmark import load_average
from fwuav_sim.scenario import Scenario, load_scenario
from fwuav_sim.session import Session, SimSettings

from fwuav_mpc.control.solver import LEGACY_OPTIONS, MpcSolver, SolverOptions
from fwuav_mpc.control.problem import first_period_knots, problem_from, shifted, weighted_error


def closed_loop(problem, options: SolverOptions, periods: int, initial: str | Scenario = "paper_initial") -> dict:
    """Fly ``periods`` periods under MPC from ``initial`` (a scenario or its name); the error at every
    boundary and every solve's record. The flight applies Delta as the problem's formulation does
    (its sixth control, its delta_rates), with the problem's substeps per period."""
    solver = MpcSolver(problem, options)
    scenario = load_scenario(initial) if isinstance(initial, str) else initial
    session = Session(scenario, SimSettings(substeps_per_period=problem.substeps_per_period,
                                            sixth_control=problem.sixth, delta_rates=problem.delta_rates))
    errors = [float(weighted_error(problem, session.state, 0.0)[0])]
    solves, z = [], None
    for _ in range(periods):
        r = solver.solve(session.state, session.period_start_s, None if z is None else shifted(problem, z))
        z = r.z
        session.fly_period(first_period_knots(problem, r.z))
        errors.append(float(weighted_error(problem, session.state, session.period_start_s)[0]))
        solves.append({"solve_time_s": r.solve_time_s, "cpu_time_s": r.cpu_time_s, "iterations": r.iterations,
                       "jacobians": r.jacobians, "starts": r.starts,
                       "rollouts": r.rollouts, "wall_cap_bound": r.wall_cap_bound, "message": r.message,
                       "cost": r.cost, "cost_at_zero": r.cost_at_zero, "z": r.z.tolist()})
    t = [s["solve_time_s"] for s in solves]
    return {"errors": errors, "solves": solves, "solve_time_median_s": float(np.median(t)),
            "solve_time_max_s": float(np.max(t)),
            "cpu_time_median_s": float(np.median([s["cpu_time_s"] for s in solves]))}


def _load() -> str:
    return load_average() or "?"


def mpc_section(args) -> dict:
    periods = int(getattr(args, "mpc_periods", 3))
    formulation = str(getattr(args, "formulation", "paper"))
    orbit = load_scenario("hover_abdomen")
    problem = problem_from(orbit, formulation=formulation)  # the default weighting ('boundaries')
    paper_weights = problem_from(orbit, formulation=formulation, weighting="paper")
    T = problem.T_s
    legacy = dict(LEGACY_OPTIONS)
    if problem.delta_step_rad is not None:
        legacy["step_method"] = "cholesky"  # bvls takes a box only, not the per-interval limit
    cases = {  # name -> (problem, options); the pre-#11 settings on the problem they solved then
        "this solver": (problem, SolverOptions()),
        "paper weights": (paper_weights, SolverOptions()),
        "pre-#11": (paper_weights, SolverOptions(**legacy)),
    }
    print(f"\nMPC closed loop, {periods} periods from the paper's initial state (108 variables, 2-period horizon, "
          f"100 substeps, in-process, formulation {formulation}); T = {T * 1e3:.1f} ms")
    runs, loads = {}, [_load()]
    for name, (pb, opts) in cases.items():
        print(f"  {name}: weighting {pb.weighting}, {opts}", flush=True)
        runs[name] = closed_loop(pb, opts, periods)
        loads.append(_load())
    names = list(cases)
    print("\n  weighted error at the boundaries\n  " + f"{'boundary':>8}" + "".join(f" {n:>14}" for n in names))
    for p in range(periods + 1):
        print(f"  {str(p) + 'T':>8}" + "".join(f" {runs[n]['errors'][p]:>14.4f}" for n in names))
    print("\n  solve time per period [s] (CPU s, all threads; descents; Jacobians)")
    print(f"  {'period':>6}" + "".join(f" {n:>26}" for n in names))
    for p in range(periods):
        cells = []
        for n in names:
            s = runs[n]["solves"][p]
            cell = f"{s['solve_time_s']:.3f} ({s['cpu_time_s']:.3f}; {s['starts']}; {s['jacobians']})"
            cells.append(cell + ("!" if s["wall_cap_bound"] else ""))
        print(f"  {p:>6}" + "".join(f" {c:>26}" for c in cells))
    print("  (! the wall-clock cap bound: the pre-#11 settings had a 10 s wall-time budget)")
    new, old = runs["this solver"], runs["pre-#11"]
    speedup_med = old["solve_time_median_s"] / new["solve_time_median_s"]
    speedup_max = old["solve_time_max_s"] / new["solve_time_max_s"]
    later = [s["solve_time_s"] for s in new["solves"][1:]]  # period 0's solve is waited for (docs/model.md §8.3)
    rtf = T / max(later) if later else None
    for n in names:
        r = runs[n]
        print(f"  {n}: solve time median {r['solve_time_median_s']:.3f} s ({r['solve_time_median_s'] / T:.1f} T), "
              f"max {r['solve_time_max_s']:.3f} s, CPU median {r['cpu_time_median_s']:.3f} s")
    print(f"  this solver vs pre-#11: {speedup_med:.1f}x (median), {speedup_max:.1f}x (max) faster (floor: median <= 1 s)")
    if rtf is not None:
        print(f"  free-running real time: solving one period ahead (mpc_node ahead:=true), this solver keeps up with a "
              f"simulator at up to about T / (longest solve after period 0) = {rtf:.3f}x real time; ./fwuav bench "
              f"--only realtime measures it over DDS")
    print(f"  load average before / after each run: {' | '.join(loads)}")
    result = {"periods": periods, "formulation": formulation, "T_s": T, "loadavg": loads,
              "this_solver": new, "paper_weights": runs["paper weights"], "pre_11_settings": old,
              "speedup_median": speedup_med, "speedup_max": speedup_max,
              "realtime_factor_one_period_ahead_bound": rtf,
              "options": {n: f"weighting {pb.weighting}, {opts!r}" for n, (pb, opts) in cases.items()}}
    return result  # ./fwuav bench --json writes it
