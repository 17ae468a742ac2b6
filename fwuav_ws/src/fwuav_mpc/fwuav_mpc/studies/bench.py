"""``./fwuav bench`` (section mpc): the closed loop from the paper's initial state, in-process
(Session + solver, no DDS), with this solver and, in the same run, with the pre-#11 settings
(LEGACY_OPTIONS), so the speed-up is a ratio measured on one machine at one load. A measurement,
not a test."""
from __future__ import annotations

import numpy as np

from fwuav_sim.benchmark import load_average
from fwuav_sim.outputs import finite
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


def median_per_call(fn, repeats: int, n_calls: int) -> float:
    """Wall time [s] of one ``fn()``: the median over ``repeats`` timings of ``n_calls`` calls, after one
    untimed call (which loads the compiled kernel or warms the caches)."""
    import time

    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(n_calls):
            fn()
        times.append((time.perf_counter() - t0) / n_calls)
    return float(np.median(times))


def _realtime_run(periods: int) -> dict:
    """The real-time MPC (control/realtime.py) through the harness (control.loop.fly), the same
    closed loop as ``closed_loop``: errors at the boundaries and each solve's record."""
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.realtime import RealTimeMpc

    controller = RealTimeMpc(ControlSetup())
    flight = fly(controller, periods)
    t = flight.compute_s
    return {"errors": flight.padded_errors(periods), "status": flight.status, "options": repr(controller.options),
            "solves": [{"solve_time_s": dt, "iterations": c.iterations, "message": c.message}
                       for dt, c in zip(t, flight.commands)],
            "solve_time_median_s": float(np.median(t)), "solve_time_max_s": float(np.max(t))}


def mpc_section(args) -> dict:
    periods = int(getattr(args, "mpc_periods", 6))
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
    print(f"\nMPC closed loop, {periods} periods from the paper's initial state (100 substeps, in-process, "
          f"formulation {formulation}); T = {T * 1e3:.1f} ms\n  rt-mpc: the real-time MPC (one period on the "
          f"boundary map, 12 directions; control/realtime.py); the others: the two-period descent (108 variables)")
    runs, loads = {}, [_load()]
    if formulation == "paper":  # the real-time MPC puts the sixth control where the paper does
        print("  rt-mpc: RealTimeOptions()", flush=True)
        runs["rt-mpc"] = _realtime_run(periods)
        loads.append(_load())
    for name, (pb, opts) in cases.items():
        print(f"  {name}: weighting {pb.weighting}, {opts}", flush=True)
        runs[name] = closed_loop(pb, opts, periods)
        loads.append(_load())
    names = list(runs)
    print("\n  weighted error at the boundaries\n  " + f"{'boundary':>8}" + "".join(f" {n:>14}" for n in names))
    for p in range(periods + 1):
        print(f"  {str(p) + 'T':>8}" + "".join(f" {runs[n]['errors'][p]:>14.4f}" for n in names))
    print("\n  solve time per period [s]" + "".join(f" {n:>14}" for n in names))
    for p in range(periods):
        cells = [f"{runs[n]['solves'][p]['solve_time_s']:.3f}" + ("!" if runs[n]["solves"][p].get("wall_cap_bound") else "")
                 if p < len(runs[n]["solves"]) else "-" for n in names]
        print(f"  {p:>25}" + "".join(f" {c:>14}" for c in cells))
    print("  (! the wall-clock cap bound: the pre-#11 settings had a 10 s wall-time budget)")
    new, old = runs["this solver"], runs["pre-#11"]
    speedup_med = old["solve_time_median_s"] / new["solve_time_median_s"]
    speedup_max = old["solve_time_max_s"] / new["solve_time_max_s"]
    later = [s["solve_time_s"] for s in new["solves"][1:]]  # period 0's solve is waited for (docs/model.md §8.3)
    rtf = T / max(later) if later else None
    for n in names:
        r = runs[n]
        print(f"  {n}: solve time median {r['solve_time_median_s'] * 1e3:.1f} ms ({r['solve_time_median_s'] / T:.2f} T), "
              f"max {r['solve_time_max_s'] * 1e3:.1f} ms ({r['solve_time_max_s'] / T:.2f} T)")
    result = {"periods": periods, "formulation": formulation, "T_s": T, "loadavg": loads,
              "this_solver": new, "paper_weights": runs["paper weights"], "pre_11_settings": old,
              "speedup_median": speedup_med, "speedup_max": speedup_max,
              "realtime_factor_one_period_ahead_bound": rtf,
              "options": {n: f"weighting {pb.weighting}, {opts!r}" for n, (pb, opts) in cases.items()}}
    if "rt-mpc" in runs:
        rt = runs["rt-mpc"]
        ratio = new["solve_time_median_s"] / rt["solve_time_median_s"]
        print(f"  rt-mpc vs this solver: {ratio:.0f}x faster (median); rt-mpc within one period: median "
              f"{'yes' if rt['solve_time_median_s'] <= T else 'NO'}, max "
              f"{'yes' if rt['solve_time_max_s'] <= 2 * T else 'NO'} (floors: median <= T, max <= 2 T)")
        result.update({"rt_mpc": rt, "rt_mpc_speedup_median": ratio})
    print(f"  this solver vs pre-#11: {speedup_med:.1f}x (median), {speedup_max:.1f}x (max) faster")
    if rtf is not None:
        print(f"  free-running, one period ahead, this solver keeps up with a simulator at up to about "
              f"T / (longest solve after period 0) = {rtf:.3f}x real time; ./fwuav bench --only realtime "
              f"measures it over DDS")
    print(f"  load average before / after each run: {' | '.join(loads)}")
    for r in runs.values():  # strict JSON: null after a flight left the envelope
        r["errors"] = [finite(e) for e in r["errors"]]
    return result  # ./fwuav bench --json writes it


def controllers_section(args) -> dict:
    """Every controller of ``--controller`` flown in-process from the paper's initial state (control.loop.fly:
    the same harness for all), side by side: the weighted error at every boundary and the compute
    time per period. A measurement, not a test."""
    import sys

    from fwuav_mpc.control.controller import ControllerError, ControlSetup
    from fwuav_mpc.control.registry import make_controller
    from fwuav_mpc.control.loop import fly

    periods = int(getattr(args, "controller_periods", 6))
    specs = list(getattr(args, "controllers", ["rt-mpc", "mpc", "open-loop"]))
    setup = ControlSetup()
    print(f"\nControllers in closed loop, {periods} periods from the paper's initial state (in-process, "
          f"{setup.substeps_per_period} substeps); T = {setup.T_s * 1e3:.1f} ms")
    runs, loads = {}, [_load()]
    for spec in specs:
        try:
            flight = fly(make_controller(spec, setup), periods)
        except ControllerError as exc:
            print(f"fwuav bench: --controller {exc}", file=sys.stderr)
            raise SystemExit(2) from None
        t = flight.compute_s
        runs[spec] = {"errors": flight.padded_errors(periods), "status": flight.status,  # NaN: left the envelope
                      "compute_median_s": float(np.median(t)) if t else None,
                      "compute_max_s": float(np.max(t)) if t else None}
        loads.append(_load())
    width = max(14, *(len(s) for s in specs))
    print("\n  weighted error at the boundaries\n  " + f"{'boundary':>8}" + "".join(f" {s:>{width}}" for s in specs))
    for p in range(periods + 1):
        print(f"  {str(p) + 'T':>8}" + "".join(f" {runs[s]['errors'][p]:>{width}.4f}" for s in specs))
    for s in specs:
        r = runs[s]
        med, mx = r["compute_median_s"], r["compute_max_s"]
        print(f"  {s}: compute per period median {med * 1e3:.3f} ms ({med / setup.T_s:.3g} T), max {mx * 1e3:.3f} ms"
              + (f"; stopped: {r['status']}" if r["status"] else ""))
    print(f"  load average before / after each flight: {' | '.join(loads)}")
    for r in runs.values():  # strict JSON: null after the flight left the envelope
        r["errors"] = [finite(e) for e in r["errors"]]
    return {"periods": periods, "T_s": setup.T_s, "controllers": runs, "loadavg": loads}


def sensing_section(args) -> dict:
    """The cost per period of sensing (docs/sensing.md) beside the kernel's: the sensors measuring a flown
    period (the plant's specific force at its rows, numpy, and the draws), and the estimator's boundary and
    command (its nominal flown with 12 perturbed flights in one batch, the mean flown again after each motion
    capture, ~100 propagations and ~100 updates), replaying the default controller's commands of a flight from
    the paper's state on Flappy's sensors. A measurement, not a test."""
    import time

    from fwuav_sim.estimation.onboard import Sensing
    from fwuav_sim.model.sensors import SensorConfig
    from fwuav_sim.model.simulate import simulate

    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.registry import make_controller

    periods = int(getattr(args, "controller_periods", 6))
    setup = ControlSetup()
    commands = [c.delta for c in fly(make_controller("rt-mpc", setup), periods).commands]
    sc = load_scenario("paper_initial")
    kernel = median_per_call(lambda: simulate(sc.model, sc.kinematics, sc.state0, 1, setup.substeps_per_period),
                             5, 20)
    load0 = _load()
    measure, estimate = [], []
    for repeat in range(3):
        session = Session(sc, SimSettings())
        onboard = Sensing(SensorConfig(seed=repeat)).onboard(sc.model, session.T_s, setup.substeps_per_period,
                                                             session.state, None)
        for knots in commands:
            t0 = time.perf_counter()
            onboard.boundary()
            delta = session.schedule(knots)
            onboard.command(sc.kinematics, delta)
            t1 = time.perf_counter()
            out = session.fly_period(knots)
            t2 = time.perf_counter()
            onboard.flown(out.period_index, out.t, out.state, out.n_valid, sc.model, sc.kinematics, delta, None)
            t3 = time.perf_counter()
            estimate.append(t1 - t0)
            measure.append(t3 - t2)
    est, mea = float(np.median(estimate[1:])), float(np.median(measure))
    print(f"\nSensing per period ({periods} periods x 3 seeds, in-process; T = {setup.T_s * 1e3:.1f} ms): the "
          f"kernel flies one period in {kernel * 1e3:.2f} ms; the sensors measure it in {mea * 1e3:.2f} ms "
          f"({mea / kernel:.1f}x the kernel); the estimator's boundary and command take {est * 1e3:.1f} ms median "
          f"({est / kernel:.1f}x), max {max(estimate) * 1e3:.1f} ms; load average {load0} | {_load()}")
    return {"periods": periods, "kernel_period_s": kernel, "measure_median_s": mea, "estimator_median_s": est,
            "estimator_max_s": float(max(estimate)), "loadavg": [load0, _load()]}


def gym_section(args) -> dict:
    """Steps per second of the Gymnasium environment (one step = one flapping period): the single
    environment and the vector one with ``--env-batch`` flights, Delta = 0 actions, the flight
    seconds per wall second that implies; the flights start on the orbit and are reset every 8 periods,
    then from the environment's perturbed starts (many leave the envelope), beside the kernel flying the
    same states in one simulate() call. A measurement, not a test."""

    import gymnasium as gym

    from fwuav_mpc.envs import ENV_ID  # importing the package registers it

    repeats, N = int(getattr(args, "repeats", 7)), int(getattr(args, "env_batch", 128))
    env = gym.make(ENV_ID, max_periods=8, scale=0.0)
    T = env.unwrapped.task.setup.T_s
    print(f"\nGymnasium environment {ENV_ID}: one step = one period (T = {T * 1e3:.1f} ms, "
          f"{env.unwrapped.task.setup.substeps_per_period} substeps), Delta = 0, median of {repeats}")
    loads = [_load()]

    timed = lambda step, n_steps: median_per_call(step, repeats, n_steps)  # noqa: E731

    env.reset(seed=0)  # scale 0: the orbit itself, which Delta = 0 follows for ~16 periods
    a = np.zeros(env.action_space.shape)

    def step_single() -> None:
        if any(env.step(a)[2:4]):
            env.reset()

    single = timed(step_single, 5)
    venv = gym.make_vec(ENV_ID, num_envs=N, vectorization_mode="vector_entry_point", max_periods=8, scale=0.0)
    venv.reset(seed=0)  # the vector env resets a flight by itself after its 8 periods
    A = np.zeros((N,) + env.action_space.shape)
    batch = timed(lambda: venv.step(A), 2)
    perturbed, kernel, scale = _perturbed_vector(ENV_ID, N, repeats)
    loads.append(_load())
    out = {"T_s": T, "single_steps_per_s": 1.0 / single, "single_realtime_factor": T / single,
           f"batch{N}_steps_per_s": N / batch, f"batch{N}_realtime_factor": N * T / batch, "batch": N,
           f"perturbed_batch{N}_steps_per_s": N / perturbed, f"kernel_perturbed_batch{N}_periods_per_s": N / kernel,
           "perturbed_over_kernel": kernel / perturbed, "perturbed_scale": scale, "loadavg": loads}
    print(f"  single: {1.0 / single:.0f} steps/s ({single * 1e3:.2f} ms per period, {T / single:.1f} s of flight per s)")
    print(f"  vector, {N} flights from the orbit: {N / batch:.0f} steps/s ({batch * 1e3:.1f} ms per batched step, "
          f"{N * T / batch:.1f} s of flight per s)")
    print(f"  vector, {N} flights from perturbed starts (scale {scale:g}, reset after 8 periods or on leaving the "
          f"envelope): {N / perturbed:.0f} steps/s ({perturbed * 1e3:.1f} ms per batched step)")
    print(f"  kernel, the same {N} states one period through simulate(): {N / kernel:.0f} periods/s "
          f"({kernel * 1e3:.1f} ms); the vector env reaches {kernel / perturbed:.0%} of it")
    print(f"  load average before / after: {' | '.join(loads)}")
    return out


def _perturbed_vector(env_id: str, N: int, repeats: int) -> tuple[float, float, float]:
    """(median s per step of the vector env from perturbed starts, median s of simulate() flying the states
    it held before one of those steps, the perturbation scale): the env against its kernel, side by side."""
    import gymnasium as gym

    from fwuav_mpc.envs.hover import _stack
    from fwuav_sim.model.kinematics import FlappingKinematics
    from fwuav_sim.model.simulate import simulate

    venv = gym.make_vec(env_id, num_envs=N, vectorization_mode="vector_entry_point", max_periods=8)
    venv.reset(seed=0)
    inner = venv.unwrapped
    task = inner.task
    A = np.zeros((N,) + venv.single_action_space.shape)
    venv.step(A)
    states = _stack(inner.states)  # a mix of flights in their episodes, some about to leave the envelope
    env_s = median_per_call(lambda: venv.step(A), repeats, 2)
    setup = task.setup
    kin = FlappingKinematics.stack([setup.orbit.kinematics] * N)
    kernel_s = median_per_call(lambda: simulate(setup.orbit.model, kin, states, 1, setup.substeps_per_period,
                                                envelope=setup.orbit.envelope), repeats, 2)
    return env_s, kernel_s, task.scale


def learned_section(args) -> dict:
    """The learned controller's inference (control/learned.py): the network alone (``forward`` on one
    boundary, plain numpy), one whole ``compute`` (tangent error, network, knots) and the network on a
    batch of boundaries, each the median over ``--repeats`` timings of many calls. A measurement, not a test."""

    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.learned import LearnedController, forward
    from fwuav_mpc.control.poincare import tangent_error

    repeats, n_calls, N = int(getattr(args, "repeats", 7)), 2000, int(getattr(args, "batch", 128))
    setup = ControlSetup()
    controller = LearnedController(setup, getattr(args, "policy", None))
    policy = controller.policy
    boundary = setup.boundary(0, 0.0, load_scenario("paper_initial").state0)
    dx = tangent_error(setup, boundary.state)
    DX = np.repeat(dx, N, axis=0) * np.linspace(0.0, 1.0, N)[:, None]
    widths = " -> ".join(str(W.shape[1]) for W in policy.weights)
    print(f"\nLearned controller: policy {policy.meta.get('command', '?')!r} ({policy.parameters} parameters, "
          f"12 -> {widths}, {policy.activation}); T = {setup.T_s * 1e3:.1f} ms; median of {repeats} x {n_calls} calls")
    loads = [_load()]

    per_call = lambda fn: median_per_call(fn, repeats, n_calls)  # noqa: E731

    net = per_call(lambda: forward(policy, dx))
    whole = per_call(lambda: controller.compute(boundary))
    batch = per_call(lambda: forward(policy, DX)) / N
    loads.append(_load())
    print(f"  the network on one boundary (numpy): {net * 1e6:.1f} us ({setup.T_s / net:.0f}x faster than a period)")
    print(f"  compute() per period (tangent error + network + knots): {whole * 1e6:.1f} us "
          f"({setup.T_s / whole:.0f}x faster than a period; floor 1 ms, goal 20 us)")
    print(f"  the network on a batch of {N} boundaries: {batch * 1e6:.2f} us per boundary")
    print(f"  load average before / after: {' | '.join(loads)}")
    return {"T_s": setup.T_s, "parameters": policy.parameters, "network_s": net, "compute_s": whole,
            f"batch{N}_network_s_per_boundary": batch, "loadavg": loads}
