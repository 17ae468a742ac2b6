"""``./fwuav demo [--periods N]``: the paper's closed-loop result, end to end.

Starts the recorder, the MPC node and the simulator as separate processes (DDS on loopback),
flies the paper's initial state in lock-step for N periods, flies the same state without control
(offline, the same flight model), and writes into ``runs/<timestamp>/``: the bag, the Fig. 4
figures (errors controlled vs uncontrolled, the Delta inputs), ``summary.json`` and the logs; a
summary table goes to stdout.
"""
from __future__ import annotations

import json
import os
import sys
import time
from datetime import datetime, timezone
from functools import lru_cache
from pathlib import Path
from typing import NamedTuple

import numpy as np
import yaml

from fwuav_sim.bag import decoded
from fwuav_sim.benchmark import load_average
from fwuav_sim.ros.launch import NodeProcess, log_messages, loopback_env, own_domain, stop_all
from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.simulate import simulate
from fwuav_sim.model.state import BodyState
from fwuav_sim.outputs import OutputError, check_dir, finite
from fwuav_sim.path import Plan, PathError, floor_failures, load_path, path_report, plan_path
from fwuav_sim.figures import load_series
from fwuav_sim.foxglove import LAYOUT_FILE, write_layout
from fwuav_sim.model.wind import Wind, as_mapping
from fwuav_sim import topics
from fwuav_sim.scenario import FLAPPY, REFERENCE, ScenarioError, load_scenario, load_wind, resolve
from fwuav_sim.studies.family import held_orbit
from fwuav_sim.topics import topic

from fwuav_mpc.control.controller import ControllerError, ControlSetup
from fwuav_mpc.control.registry import DEFAULT, dry_run
from fwuav_mpc.control.problem import FORMULATIONS
from fwuav_sim.tracking import reference_rows, tracking_error

#: The plant's sixth control for each MPC formulation (docs/model.md §8): the simulator flies what the MPC predicts.
SIXTH_CONTROL = {name: sixth for name, (sixth, _, _) in FORMULATIONS.items()}

INITIAL = "paper_initial"


#: Free-running, how many periods ahead the controller node answers (controller_node ahead_periods): a
#: command then has that many periods of wall time, so one slow solve is still in time.
FREE_RUNNING_LEAD = 2


def _domain() -> int | None:
    return None if os.environ.get("ROS_DOMAIN_ID") else own_domain("demo")


def demo_scenario(out: Path, variant: str, periods: int, delta_rates: str = "with", reference: str | None = None,
                  on_orbit: bool = False, wind: Wind | None = None, wind_start: str = "perturbed") -> Path:
    """The flown scenario: the reference orbit's model and kinematics (so the simulator's period is
    the controller's) with the paper's initial state and ``delta_rates`` (docs/model.md §3.3); with
    another ``reference`` than the variant's hover orbit (a forward orbit, say), its initial state moved
    by the paper's perturbation (the tangent offset of the paper's initial state from the hover orbit:
    the same weighted error); ``on_orbit``: from the orbit's own initial state (a path starts hovering on
    it); ``wind``: flown in it, from the paper's perturbation of the orbit held in its steady part (held_wind:
    ``reference``) or, ``wind_start`` "paper", from the paper's initial state itself (a hover trim that
    the wind meets at t = 0); written next to the results."""
    name = reference or REFERENCE[variant]
    doc = yaml.safe_load(resolve(name).read_text())
    for key in ("orbit", "wind", "mean_velocity"):
        doc.pop(key, None)
    doc.setdefault("model", {})["delta_rates"] = delta_rates
    if wind is not None:
        literal = wind_start == "paper" or name == REFERENCE[variant]
        doc["initial_state"] = (yaml.safe_load(resolve(INITIAL).read_text())["initial_state"] if literal
                                else perturbed_like_the_paper(name, variant))
        doc["wind"] = as_mapping(wind)
        what = (f"{INITIAL} initial state" if literal else f"the paper's perturbation of {REFERENCE[variant]} "
                f"applied to the held orbit's initial state") + f", in the wind {doc['wind']}"
    elif on_orbit:
        what = f"the {name} orbit's own initial state"
    elif name == REFERENCE[variant]:
        doc["initial_state"] = yaml.safe_load(resolve(INITIAL).read_text())["initial_state"]
        what = f"{INITIAL} initial state"
    else:
        doc["initial_state"] = perturbed_like_the_paper(name, variant)
        what = f"the paper's perturbation of {REFERENCE[variant]} applied to its initial state"
    doc["simulation"] = {"periods": periods, "substeps_per_period": 100}
    path = out / "scenario.yaml"
    path.write_text(f"# ./fwuav demo: {what} on the {name} kinematics\n" + yaml.safe_dump(doc, sort_keys=False))
    return path


def perturbed_like_the_paper(reference: str, variant: str) -> dict:
    """The initial_state block of ``reference``'s initial state moved by the paper's perturbation: the
    tangent offset (x, log R, x_dot, Omega) of paper_initial from the variant's hover orbit."""
    from fwuav_mpc.control.poincare import perturbed, tangent_error

    hover = ControlSetup(reference=REFERENCE[variant], variant=variant)
    dx = tangent_error(hover, load_scenario(INITIAL).state0)
    s = perturbed(ControlSetup(reference=reference, variant=variant), dx)
    return {"x": s.x[0].tolist(), "R": {"matrix": s.R[0].tolist(), "project_to_so3": True},
            "x_dot": s.x_dot[0].tolist(), "Omega": s.Omega[0].tolist()}


def fly_closed_loop(out: Path, scenario: Path, periods: int, variant: str, mpc_params: dict,
                    real_time_factor: float = 0.0, reference: str | None = None, sensor_seed: int | None = None) -> dict:
    """Recorder, controller node and simulator processes; returns the exit code and log of the
    simulator. ``mpc_params``: the controller node's parameters (``controller``: the MPC by default).
    real_time_factor 0: lock-step; > 0: the simulator runs free at that pace after the first period's
    command and the controller answers FREE_RUNNING_LEAD periods ahead (docs/model.md §8.3). sensor_seed: on
    estimated state (--sensing noisy, lock-step): the simulator's sensors with Flappy's figures and this seed, the
    estimator node, and the controller's boundary state remapped onto the estimate's (docs/sensing.md)."""
    env = loopback_env(_domain())
    logs = out / "logs"
    logs.mkdir(parents=True)
    rec = NodeProcess("fwuav_sim.ros.record_node", {"output": str(out / "bag")}, env, logs / "record.log")
    free = real_time_factor > 0
    log = "mpc.log" if mpc_params.get("controller", "mpc") == "mpc" else "controller.log"
    # free-running, the controller answers two periods ahead (one slow solve is still in time) and its
    # compiled model keeps to one thread: the simulator and the recorder need the other core to hold the
    # pace (docs/mpc.md#the-real-time-mpc-rt-mpc)
    reference = reference or REFERENCE[variant]
    mpc = NodeProcess("fwuav_mpc.ros.controller_node", {"periods": periods, "reference": reference,
                                                        "variant": variant, "ahead": free,
                                                        "ahead_periods": FREE_RUNNING_LEAD if free else 1,
                                                        "kernel_threads": 1 if free else 0, **mpc_params},
                      env, logs / log, remaps=None if sensor_seed is None else {
                          topics.TOPICS["boundary_state"].name: topics.TOPICS["estimate_boundary_state"].name})
    procs = [rec, mpc]
    if sensor_seed is not None:
        procs.append(NodeProcess("fwuav_sim.ros.estimator_node", {"seed": sensor_seed, "periods": periods,
                                                                  "wait_for_subscribers": 2},  # controller, recorder
                                 env, logs / "estimator.log"))
    try:
        rec.wait_for("recording to")
        mpc.wait_for(" ready (")
        budget = float(mpc_params.get("time_budget_s", 600.0))
        sim = NodeProcess("fwuav_sim.ros.sim_node", {
            "scenario": str(scenario), "reference": reference, "variant": variant, "periods": periods,
            "lockstep": not free,
            "real_time_factor": real_time_factor if free else 1.0, "wait_first_command": free, "wait_for_subscribers": 2,
            "wait_for_controller_s": 60.0, "command_timeout_s": budget + 60.0, "on_timeout": "hold",
            "sixth_control": SIXTH_CONTROL[mpc_params.get("formulation", "paper")],
            **({} if sensor_seed is None else {"sensors": FLAPPY, "sensor_seed": sensor_seed})},
            env, logs / "sim.log")
        procs.append(sim)
        shown, progress = 0, None
        tty = sys.stdout.isatty()
        while sim.running() and not any(ended(p) for p in procs[1:] if p is not sim) and not ended(rec):
            lines = [ln for ln in log_messages(mpc.text()) if ln.startswith("period ")]
            for ln in lines[shown:]:
                print(("\r" if tty else "") + f"  {ln}", flush=True)
            shown = len(lines)
            now = (f"  period {shown} ({shown + 1} of {periods}): solving, then flying ..." if not free else
                   f"  {shown} of {periods} periods solved; the simulator runs free at {real_time_factor:g}x ...")
            if shown < periods and now != progress:
                print(now, end="\r" if tty else "\n", flush=True)
                progress = now
            time.sleep(0.25)
        ended_early = [p for p in procs if p is not sim and ended(p)]  # before stop_all stops them as it should
        if ended_early and sim.running():
            why = [f"{p.name} exited with {p.popen.returncode}" for p in ended_early]
            stopped = [p for p in ended_early if p.stopped_by()]
            raise NodesEnded("; ".join(why), [p.name for p in stopped], ended_early[0].text(),
                             stopped[0].stopped_by() if stopped else "")
        sim_rc = sim.popen.wait()
        if sim.stopped_by():  # a signal to the simulator alone, not to this process: not a failed flight
            raise NodesEnded(f"sim_node was stopped by {sim.stopped_by()}", ["sim_node"], "", sim.stopped_by())
    finally:
        stop_all(procs)
    mpc_lines = [ln for ln in log_messages(mpc.text()) if ln.startswith("period ")]
    for ln in mpc_lines[shown:]:
        print(f"  {ln}")
    return {"sim_rc": sim_rc, "sim_log": (logs / "sim.log").read_text()}


def estimate_report(bag: Path, sensors: str, seed: int) -> dict:
    """The estimator's errors against the truth at the boundaries of a demo on estimated state (its bag): RMS per
    component over the boundaries the estimator published (estimation/onboard.rms_by_component)."""
    from fwuav_sim.estimation.ekf import ominus
    from fwuav_sim.estimation.onboard import rms_by_component
    from fwuav_sim.ros.messages import body_state_from_message

    truth = {m.period_index: body_state_from_message(m) for _, m in decoded(bag, {topic("boundary_state")})}
    est = {m.period_index: body_state_from_message(m) for _, m in decoded(bag, {topic("estimate_boundary_state")})}
    common = sorted(set(truth) & set(est))
    err = np.array([ominus(est[p], truth[p])[0] for p in common]).reshape(-1, 12)
    rms = rms_by_component(err)
    return {"sensors": sensors, "sensor_seed": seed, "boundaries": len(common),
            "estimate_rms": {"x_m": finite(rms[0]), "theta_rad": finite(rms[1]), "x_dot_mps": finite(rms[2]),
                             "Omega_radps": finite(rms[3])},
            "estimate_error_by_period": [{"period": p, "x_m": finite(np.linalg.norm(e[0:3])),
                                          "theta_rad": finite(np.linalg.norm(e[3:6])),
                                          "x_dot_mps": finite(np.linalg.norm(e[6:9])),
                                          "Omega_radps": finite(np.linalg.norm(e[9:12]))} for p, e in zip(common, err)]}


def ended(node: NodeProcess) -> bool:
    """The node exited by itself before the simulator: failed, or stopped by a signal from outside (the
    controller node exits 0 by itself once it has answered every period, which is no failure)."""
    return not node.running() and (node.popen.returncode != 0 or node.stopped_by() is not None)


class NodesEnded(RuntimeError):
    """A node of the closed loop ended before the flight did: ``interrupted`` names the nodes a signal
    stopped (from outside the demo), ``log`` is the log of the first one that ended."""

    def __init__(self, message: str, interrupted: list[str], log: str, signal_name: str = "") -> None:
        super().__init__(message)
        self.interrupted, self.log, self.signal_name = interrupted, log, signal_name


def commands_and_status(bag: Path) -> tuple[list, list]:
    cmds = [msg for _, msg in decoded(bag, {topic("command")})]
    status = [msg for _, msg in decoded(bag, {topic("controller_status")})]
    return cmds, status


#: Orbits by name, each read once per process (a path's analysis asks for one per period and sample row).
orbit_named = lru_cache(maxsize=256)(load_scenario)


def not_flown_as_commanded(sc, X: np.ndarray, cmds: list, periods: int, sixth: str, plan: Plan | None = None) -> list[int]:
    """The periods whose recorded flight (18-vectors X (N, 18), one per substep) is not the flight of
    their command: the command came too late (free-running) and the simulator flew Delta = 0. Each
    recorded period is flown again offline from its recorded boundary state with its recorded
    command (docs/model.md §8.3), on its base kinematics (a path's orbit, with ``plan``)."""
    S, T = sc.substeps_per_period, float(sc.kinematics.T)
    by_period = {c.period_index: np.asarray(c.delta, dtype=float).reshape(6, -1) for c in cmds}
    late = []
    for p in range(periods):
        if (p + 1) * S >= len(X):
            break  # the recorded flight ended before this period did
        if p not in by_period:
            continue  # outcome() reports a period without a command
        s0 = BodyState.from_vector(X[p * S])
        knots = by_period[p]
        delta = DeltaSchedule(knots[None], t0_s=p * T, dt_s=T / (knots.shape[1] - 1), sixth=sixth,
                              rates=sc.delta_rates)
        kin = sc.kinematics if plan is None else orbit_named(plan.at(p).orbit).kinematics
        tr = simulate(sc.model, kin, s0, 1, S, delta=delta, t0_s=p * T, wind=sc.wind)
        end = tr.state_at(S).to_vector()[0]
        if np.abs(end - X[(p + 1) * S]).max() > 1e-9 * (1.0 + np.abs(end).max()):
            late.append(p)
    return late


#: A weighted error at or below this is on the orbit (the campaigns' stabilised tolerance): Delta = 0 there is
#: an answer, not a fallback (outcome).
SETTLED = 0.05


def outcome(boundaries: list[dict], solves: list[dict], cmds: list, periods: int, sim_rc: int,
            late: list[int] = (), path: dict | None = None) -> tuple[bool, list[str]]:
    """Stabilised, and the reasons if not: the error at the last boundary exceeds the initial one,
    a boundary was not reached, a period got no command, flew without it (``late``) or fell back
    to Delta = 0, or the simulator failed. A path (``path``: path_report's) is judged by its floors
    (path.floor_failures) instead of the last error against the first (it starts on its orbit), and a
    period fell back only where its status says the controller failed (Delta = 0 may be its answer)."""
    why = [f"{periods_text(late)}: {'its command' if len(late) == 1 else 'their commands'} arrived after the "
           f"period began (flown with Delta = 0)"] if late else []
    e0, eN = boundaries[0]["error_controlled"], boundaries[-1]["error_controlled"]
    if e0 is None or eN is None:
        why.append(f"period boundary {periods} not reached" if eN is None else "no initial state")
    elif path is not None:
        why += floor_failures(path)
    elif eN > e0:
        why.append(f"error at the last boundary {eN:.4f} exceeds the initial {e0:.4f}")
    answered = {c.period_index: c for c in cmds}
    missing = [p for p in range(periods) if p not in answered]
    if path is None:  # hovering, Delta = 0 is the uncontrolled flight: a controller that sends it away from the
        # orbit does nothing (on it, within the campaigns' tolerance, no correction may be the answer: a held orbit
        # in wind, whose real-time MPC found no step that lowers J); a failed solve always counts
        failed = {v["period"] for v in solves if not v["success"]}
        off = {i for i, b in enumerate(boundaries) if b["error_controlled"] is None or b["error_controlled"] > SETTLED}
        zero = [p for p in range(periods) if p in answered and not np.any(np.asarray(answered[p].delta))
                and (p in failed or p in off)]
    else:  # on a path the orbit itself may need no correction: only the controller's own failures count
        zero = sorted({v["period"] for v in solves if not v["success"]})
    if missing:
        why.append(f"{periods_text(missing)}: no command")
    if zero:
        why.append(f"{periods_text(zero)}: fell back to Delta = 0")
    if sim_rc != 0:
        why.append(f"simulator exited with {sim_rc}")
    return not why, why


def periods_text(periods: list[int]) -> str:
    """Periods as a reader counts them: "period 3", "periods 3-148", "periods 0, 2, 5-7"."""
    runs: list[list[int]] = []
    for p in sorted(periods):
        if runs and p == runs[-1][1] + 1:
            runs[-1][1] = p
        else:
            runs.append([p, p])
    parts = [f"{a}" if a == b else f"{a}-{b}" for a, b in runs]
    return ("period " if len(periods) == 1 else "periods ") + ", ".join(parts)


class Flight(NamedTuple):
    """A recorded closed-loop flight beside the uncontrolled one from the same state, as the demo
    reports it: the recorded series (figures.load_series), the uncontrolled rows and status, the
    reference rows X_ref (S, 18), the weighted errors of every sample, the recorded commands, the
    boundary and solve records of summary.json, the periods flown without their command, S and T [s]."""

    ctrl: dict
    free_rows: dict
    free_status: str | None
    X_ref: np.ndarray
    err_c: np.ndarray
    err_u: np.ndarray
    cmds: list
    boundaries: list
    solves: list
    late: list
    S: int
    T: float


def path_errors(X: np.ndarray, S: int, plan: Plan) -> np.ndarray:
    """(N,) weighted errors of the 18-vectors X (N, 18), row p S + k substep k of period p, each against its
    period's reference on a path (the orbit's row k moved to where its period starts). As the simulator's
    TrackingError at every row but the boundaries: there (row 0 of a period) this measures against the
    period that starts, as the controller sees it, the simulator against the end of the period before."""
    rows: dict[str, np.ndarray] = {}
    out = np.empty(len(X))
    for p in range((len(X) + S - 1) // S):
        ref = plan.at(p)
        if ref.orbit not in rows:
            rows[ref.orbit] = reference_rows(orbit_named(ref.orbit), S)
        sl = slice(p * S, min((p + 1) * S, len(X)))
        out[sl] = tracking_error(X[sl], np.arange(sl.stop - sl.start), rows[ref.orbit], ref.origin_m).weighted
    return out


def analyse(out: Path, scenario: Path, periods: int, variant: str, formulation: str,
            reference: str | None = None, plan: Plan | None = None) -> Flight:
    """The flight recorded in out/bag from ``scenario`` (the demo's and ``./fwuav bench --only realtime``'s),
    against ``reference`` (default: the variant's hover orbit), or against each period's on a path."""
    ctrl = load_series(out / "bag")
    sc = load_scenario(str(scenario))
    S = sc.substeps_per_period
    T = float(sc.kinematics.T)
    free = simulate(sc.model, sc.kinematics, sc.state0, periods, S, envelope=sc.envelope, wind=sc.wind)
    n_free = int(free.n_valid[0])
    free_rows = {k: getattr(free, k)[0, :n_free] for k in ("t", "x", "R", "x_dot", "Omega")}
    orbit = load_scenario(reference or REFERENCE[variant])
    X_ref = reference_rows(orbit, S)
    Xc = BodyState(ctrl["x"], ctrl["R"], ctrl["x_dot"], ctrl["Omega"]).to_vector()
    Xu = BodyState(free_rows["x"], free_rows["R"], free_rows["x_dot"], free_rows["Omega"]).to_vector()
    origin = lambda n: (np.arange(n) // S)[:, None] * orbit.displacement_m[None]  # noqa: E731 (p v T)
    pos_c = np.full(len(Xc), np.nan)
    if plan is None:
        track_c = tracking_error(Xc, np.arange(len(Xc)), X_ref, origin(len(Xc)))  # the simulator's TrackingError
        err_c, pos_c = track_c.weighted, np.linalg.norm(track_c.position_m, axis=-1)
        err_u = tracking_error(Xu, np.arange(len(Xu)), X_ref, origin(len(Xu))).weighted
    else:
        err_c, err_u = path_errors(Xc, S, plan), path_errors(Xu, S, plan)
    cmds, status = commands_and_status(out / "bag")
    boundaries = []
    for p in range(periods + 1):
        b = {"period": p, "t_s": p * T,
             "error_controlled": finite(err_c[p * S]) if p * S < len(err_c) else None,
             "error_uncontrolled": finite(err_u[p * S]) if p * S < len(err_u) else None,
             "position_error_m": finite(pos_c[p * S]) if p * S < len(pos_c) else None}
        if b["error_controlled"] is None:
            b["error_controlled_reason"] = "not recorded (the controlled flight did not reach this boundary)"
        if b["error_uncontrolled"] is None:
            b["error_uncontrolled_reason"] = f"diverged: {free.status[0]}"
        boundaries.append(b)
    solves = []
    for s in status:
        v = {"period": s.period_index, "solve_time_s": s.solve_time_s, "solve_time_over_T": s.solve_time_s / T,
             "iterations": s.iterations, "cost_at_zero": finite(s.cost_at_zero), "cost": finite(s.cost),
             "success": s.success, "wall_cap_bound": "WALL-CLOCK CAP" in s.message, "message": s.message}
        for k in ("cost", "cost_at_zero"):
            if v[k] is None:
                v[f"{k}_reason"] = f"not finite ({getattr(s, k)!r}): the prediction diverged or the solver failed"
        solves.append(v)
    late = not_flown_as_commanded(sc, Xc, cmds, periods, SIXTH_CONTROL[formulation], plan)
    return Flight(ctrl, free_rows, free.status[0], X_ref, err_c, err_u, cmds, boundaries, solves, late, S, T)


def check_controller(spec: str, variant: str, formulation: str, delta_rates: str = "", policy: str | None = None,
                     reference: str | None = None) -> str:
    """The controller spec as the node gets it (a file path made absolute), after a dry run of a
    controller of the user's in this process (controller.dry_run; the learned controller is built with
    ``policy``, so a policy for another plant is refused here): ControllerError in one line."""
    where, sep, name = spec.rpartition(":")
    if sep and (where.endswith(".py") or "/" in where):
        spec = f"{Path(where).expanduser().resolve()}:{name}"
    dry_run(spec, ControlSetup(reference=reference or REFERENCE[variant], variant=variant,
                               sixth_control=SIXTH_CONTROL[formulation],
                               delta_rates=delta_rates), **({"policy": policy} if spec == "learned" else {}))
    return spec


#: The demo's options that set the two-period MPC's solver (flag, attribute): refused with another controller.
MPC_ONLY = (("--max-iterations", "max_iterations"), ("--max-jacobians", "max_jacobians"),
            ("--time-budget", "time_budget"), ("--weighting", "weighting"), ("--extra-starts", "extra_starts"),
            ("--seed", "seed"))


def plan_of(path_file: str, variant: str) -> tuple:
    """The path file read and planned on the variant's family (PathError in one line, naming the entry):
    every orbit the plan flies is found before anything starts, computed into the orbit cache if it is not
    there yet (docs/maneuvers.md). Returns (spec, plan)."""
    from fwuav_sim.studies.family import Family

    family = Family(variant, compute=True, report=lambda line: print(f"fwuav demo: {line}", flush=True))
    spec = load_path(path_file, family.T_s)
    return spec, plan_path(spec, family.hover, family.T_s, family.orbit_for)


HELD_ORBIT = "held_orbit.yaml"  #: the orbit held in the demo's steady wind (--wind), in its folder


def main(args) -> int:
    path_file = getattr(args, "path", None)
    wind_spec = getattr(args, "wind", None)
    if getattr(args, "wind_start", None) is not None and wind_spec is None:
        print("fwuav demo: --wind-start: where a demo in wind starts, for --wind only", file=sys.stderr)
        return 2
    if getattr(args, "sensing", "true") == "noisy" and float(getattr(args, "real_time_factor", 0.0) or 0.0) > 0:
        print("fwuav demo: --sensing noisy: lock-step only (without --real-time-factor)", file=sys.stderr)
        return 2
    if getattr(args, "sensor_seed", None) is not None and getattr(args, "sensing", "true") != "noisy":
        print("fwuav demo: --sensor-seed: the sensors' seed, for --sensing noisy only", file=sys.stderr)
        return 2
    if wind_spec is not None and (path_file or getattr(args, "reference", None)):
        print(f"fwuav demo: --wind: the demo in wind holds the paper's position on the orbit it picks for the wind "
              f"(without {'--path' if path_file else '--reference'})", file=sys.stderr)
        return 2
    if path_file and (getattr(args, "reference", None) or args.periods is not None):
        print(f"fwuav demo: --path: a path starts on the hover orbit and takes the periods its segments need "
              f"(without {'--reference' if getattr(args, 'reference', None) else '--periods'})", file=sys.stderr)
        return 2
    periods = int(args.periods if args.periods is not None else 3)
    stamp = datetime.now(timezone.utc).strftime("%Y%m%d-%H%M%S")
    out = Path(args.output or Path.cwd() / "runs" / stamp)
    formulation = getattr(args, "formulation", None) or "paper"
    spec = getattr(args, "controller", None) or DEFAULT
    given = [flag for flag, name in MPC_ONLY if getattr(args, name, None) is not None]
    if given and spec != "mpc":  # they would be ignored: say so instead
        print(f"fwuav demo: {', '.join(given)}: the two-period MPC's settings, for --controller mpc only "
              f"(the controller is {spec})", file=sys.stderr)
        return 2
    policy = getattr(args, "policy", None)
    if policy is not None and spec != "learned":
        print(f"fwuav demo: --policy: the learned controller's policy, for --controller learned only (the controller "
              f"is {spec})", file=sys.stderr)
        return 2
    policy = str(Path(policy).expanduser().resolve()) if policy else None
    reference = getattr(args, "reference", None)
    wind, held = None, None
    try:  # a new or empty folder; a non-empty one is refused before any work (docs/commands.md, outputs), as a
        check_demo_folder(out, bool(getattr(args, "force", False)))  # controller that fails its first period
        if wind_spec is not None:
            try:
                wind = load_wind(wind_spec)
                held = held_orbit(wind, args.variant, report=lambda line: print(f"fwuav demo: {line}", flush=True))
            except (ScenarioError, PathError) as exc:
                print(f"fwuav demo: --{exc}" if str(exc).startswith("wind") else f"fwuav demo: --wind: {exc}",
                      file=sys.stderr)
                return 2
            reference = held[0] if held else None
        reference = check_reference(reference, args.variant)
        controller = check_controller(spec, args.variant, formulation,
                                      getattr(args, "delta_rates", None) or "", policy, reference)
    except OutputError as exc:
        print(f"fwuav demo: {exc}", file=sys.stderr)
        return 2
    except ScenarioError as exc:
        print(f"fwuav demo: --reference {exc}", file=sys.stderr)
        return 2
    except ControllerError as exc:
        print(f"fwuav demo: --controller {exc}", file=sys.stderr)
        return 2
    path = None
    if path_file:
        try:
            path = (str(Path(path_file).expanduser().resolve()), *plan_of(path_file, args.variant))
        except PathError as exc:
            print(f"fwuav demo: --path {exc}", file=sys.stderr)
            return 2
        periods = len(path[2].references)
    out.mkdir(parents=True, exist_ok=True)
    if held:
        (out / HELD_ORBIT).write_text(held[2])
        reference = str((out / HELD_ORBIT).resolve())
    phase = ["flying"]  # where an interrupt lands: flying, analysing (the nodes are stopped by then)
    try:
        return _run(args, out, periods, controller, policy, phase, reference, path, wind, held)
    except KeyboardInterrupt:  # the nodes are stopped (stop_all); the bag is closed by the recorder
        return interrupted(out, periods, phase[0])
    except NodesEnded as exc:
        if exc.interrupted:  # a signal reached the nodes but not this process: say so, end as interrupted
            print(f"fwuav demo: {exc}: the nodes were interrupted from outside the demo "
                  f"({', '.join(exc.interrupted)})", file=sys.stderr)
            interrupted(out, periods, "the nodes were interrupted")
            return 143 if exc.signal_name == "SIGTERM" else 130
        print(f"fwuav demo: {exc} before the flight ended:\n{exc.log}", file=sys.stderr)
        return 1


def check_reference(reference: str | None, variant: str) -> str | None:
    """The reference orbit of --reference made absolute if it is a file (None: the variant's hover orbit);
    ScenarioError if it does not load or is an orbit of the other variant."""
    if reference is None:
        return None
    orbit = load_scenario(reference)
    if orbit.model.aero.variant != variant:
        raise ScenarioError(f"{reference}: an orbit of the {orbit.model.aero.variant} variant; give --variant "
                            f"{orbit.model.aero.variant}")
    path = Path(reference).expanduser()
    return str(path.resolve()) if path.exists() else reference


def _run(args, out: Path, periods: int, controller: str, policy: str | None = None, phase: list | None = None,
         reference: str | None = None, path: tuple | None = None, wind: Wind | None = None,
         held: tuple | None = None) -> int:
    """The demo's flight; ``path``: (path file, PathSpec, Plan) of --path; ``wind``: the plant's (--wind),
    ``held``: family.held_orbit's (the orbit held in its steady part; the reference file is ``reference``)."""
    variant = args.variant
    rtf = float(getattr(args, "real_time_factor", 0.0) or 0.0)
    who = {"mpc": "MPC", "rt-mpc": "real-time MPC", "learned": "learned controller"}.get(controller,
                                                                                       f"controller {controller}")
    mode = (f"simulator free-running at {rtf:g}x real time, {who} {FREE_RUNNING_LEAD} periods ahead" if rtf > 0
            else f"{who} in lock-step")
    start = (f"a path of {len(path[1].segments)} segments from the hover orbit" if path else
             "the paper's initial state")
    if wind is not None:
        if held and (getattr(args, "wind_start", None) or "perturbed") == "perturbed":
            start = "the paper's perturbation of the held orbit"
        start += (f" in the wind {as_mapping(wind)} m/s, holding its place on {held[0]} (told the wind "
                  f"{list(held[1])} m/s)" if held else f" in the wind {as_mapping(wind)} m/s (not told)")
    print(f"fwuav demo: {periods} periods from {start}, {variant} model, {mode}; output {out}", flush=True)
    mpc_params = {k: v for k, v in (("controller", controller), ("time_budget_s", args.time_budget),
                                    ("max_iterations", args.max_iterations),
                                    ("max_jacobians", args.max_jacobians),
                                    ("formulation", getattr(args, "formulation", None)),
                                    ("weighting", getattr(args, "weighting", None)),
                                    ("extra_starts", getattr(args, "extra_starts", None)),
                                    ("seed", getattr(args, "seed", None)),
                                    ("delta_rates", getattr(args, "delta_rates", None)),
                                    ("policy", policy), ("path", path and path[0])) if v is not None}
    t0 = time.perf_counter()
    scenario = demo_scenario(out, variant, periods, mpc_params.get("delta_rates", "with"), reference, bool(path), wind,
                             getattr(args, "wind_start", None) or "perturbed")
    noisy = getattr(args, "sensing", "true") == "noisy"
    sensor_seed = args.sensor_seed if getattr(args, "sensor_seed", None) is not None else 0
    run = fly_closed_loop(out, scenario, periods, variant, mpc_params, rtf, reference,
                          sensor_seed if noisy else None)
    if phase is not None:
        phase[0] = "analysing"
    wall = time.perf_counter() - t0
    write_layout(out / "bag", out / LAYOUT_FILE)  # Foxglove: open bag/, import this layout (docs/nodes.md, Foxglove)
    if run["sim_rc"] != 0:
        print(f"fwuav demo: the simulator exited with {run['sim_rc']}:\n{run['sim_log']}", file=sys.stderr)
    plan = path[2] if path else None
    flight = analyse(out, scenario, periods, variant, mpc_params.get("formulation", "paper"), reference, plan)
    np.savez(out / "uncontrolled.npz", **flight.free_rows)
    T, solves = flight.T, flight.solves
    followed = path_report(path[1], plan, flight.ctrl["x"], flight.S) if path else None
    ok, why = outcome(flight.boundaries, solves, flight.cmds, periods, run["sim_rc"], flight.late, followed)
    times = [v["solve_time_s"] for v in solves]
    summary = {
        "periods": periods, "variant": variant,
        "outcome": ("flown" if ok else "not flown") if path else ("stabilised" if ok else "not stabilised"),
        "controller": controller, "mode": mode, "reference": reference or REFERENCE[variant],
        "real_time_factor": rtf if rtf > 0 else None,
        "periods_flown_without_their_command": flight.late,
        "outcome_reasons": why, "wall_time_s": wall, "output": str(out), "flapping_period_s": T,
        "solver": mpc_params or "the node's defaults",
        "solve_time_median_s": finite(np.median(times)) if times else None,
        "solve_time_max_s": finite(np.max(times)) if times else None,
        "solve_time_median_over_T": finite(np.median(times) / T) if times else None,
        "wall_cap_bound_periods": [v["period"] for v in solves if v["wall_cap_bound"]],
        "loadavg_at_end": load_average(),
        "boundaries": flight.boundaries,
        "solves": solves,
        "uncontrolled_status": flight.free_status,
        "error_uncontrolled_max": finite(np.nanmax(flight.err_u)) if len(flight.err_u) else None,
        "position_error_at_end_m": flight.boundaries[-1]["position_error_m"],
        "position_error_max_from_half_m": max((b["position_error_m"] for b in flight.boundaries[periods // 2:]
                                               if b["position_error_m"] is not None), default=None),
    }
    for key in ("position_error_at_end_m", "position_error_max_from_half_m"):
        if summary[key] is None:
            summary[key.removesuffix("_m") + "_reason"] = ("not recorded (the controlled flight did not reach "
                                                          "these boundaries)" if not path else "a path: see path")
    if wind is not None:
        summary["wind"] = {"plant": as_mapping(wind), "held_orbit": held[0] if held else None,
                           "start": ("perturbed" if held and (getattr(args, "wind_start", None) or "perturbed")
                                     == "perturbed" else "paper"),  # no held orbit: the paper's state itself
                           "told_mps": list(held[1]) if held else None,
                           "reference_file": reference if held else None}
    if noisy:
        summary["sensing"] = estimate_report(out / "bag", FLAPPY, sensor_seed)
    if path:
        summary.update(path_file=path[0], path=followed["segments"],
                       final_position_error_m=followed["final_position_error_m"])
    (out / "summary.json").write_text(json.dumps(summary, indent=1, allow_nan=False))
    from fwuav_mpc.studies.figures import figure_fig4

    name = "MPC" if controller == "mpc" else controller.rpartition(":")[2]
    figs = [] if path else figure_fig4(out, flight.ctrl, flight.err_c, flight.free_rows, flight.err_u, flight.X_ref,
                                       flight.cmds, flight.S, name)
    if path:
        from fwuav_mpc.studies.figures import figure_path

        figs += figure_path(out, flight.ctrl, flight.err_c, plan, path[1], flight.cmds, flight.S, name)
    print_summary(summary)
    print(f"bag: {out / 'bag'}\nfigures: {', '.join(str(f) for f in figs)}\nsummary: {out / 'summary.json'}")
    if not ok:
        print(f"fwuav demo: {summary['outcome'].upper()} ({len(why)} reason{'' if len(why) == 1 else 's'}, in the outcome line "
              f"above and in summary.json)", file=sys.stderr)
    return 0 if ok else 1


#: What ./fwuav demo writes into its folder (``--force`` removes these and nothing else).
DEMO_OUTPUTS = ("bag", "logs", "scenario.yaml", HELD_ORBIT, "summary.json", "uncontrolled.npz", "fig4.png", "fig4.svg",
                "error.png", "error.svg", "path.png", "path.svg", LAYOUT_FILE,
                "fig4_mpc.png", "fig4_mpc.svg")  # the figure's name before 2026-12-22, in older demo folders


def check_demo_folder(out: Path, force: bool) -> None:
    """-o: a new or empty folder; with ``force`` also a folder of an earlier demo (its outputs are
    removed first, nothing else is touched). OutputError in one line otherwise."""
    import shutil

    if out.is_dir() and any(out.iterdir()):
        names = {p.name for p in out.iterdir()}
        marker = out / "summary.json"
        what = "an earlier demo" if "scenario.yaml" in names else "other files"
        if marker.is_file() and '"outcome": "interrupted"' in marker.read_text():
            what = "an interrupted demo"
        if not force or what == "other files":
            fix = f", or --force to replace {what} it holds" if what != "other files" else \
                " (--force replaces only a demo's own outputs, and this folder holds other files)"
            raise OutputError(f"-o/--output {out}: exists and is not empty; give a new or empty folder{fix}")
        check_dir(out, "-o/--output")
        for name in sorted(names & set(DEMO_OUTPUTS)):
            path = out / name
            shutil.rmtree(path) if path.is_dir() and not path.is_symlink() else path.unlink()
    check_dir(out, "-o/--output", empty=not force)


def interrupted(out: Path, periods: int, phase: str = "flying") -> int:
    """Ctrl-C/SIGTERM during the demo (``phase``: flying, analysing, or the nodes were interrupted): say
    in one line what is kept, and mark the folder as an interrupted demo (summary.json), so that a later
    ``-o`` on it says what it holds."""
    logs = [out / "logs" / name for name in ("mpc.log", "controller.log")]  # the controller node's (fly_closed_loop)
    answered = sum(ln.startswith("period ") for log in logs if log.is_file() for ln in log_messages(log.read_text()))
    bag = out / "bag"
    (out / "summary.json").write_text(json.dumps({
        "periods": periods, "outcome": "interrupted", "interrupted_while": phase, "periods_answered": answered,
        "bag": str(bag) if bag.is_dir() else None}, indent=1))
    kept = f"the bag {bag} (readable, the flight so far)" if bag.is_dir() else "no bag (the recorder had not started)"
    where = {"flying": "", "analysing": " (the flight was over; while analysing it: no figures)"}.get(phase, f" ({phase})")
    print(f"\nfwuav demo: interrupted after {answered} of {periods} periods answered{where}; kept {kept} and the logs; "
          f"rerun with a new -o, or with -o {out} --force to replace it", file=sys.stderr, flush=True)
    return 130


def print_summary(s: dict) -> None:
    print("\nweighted error ||W_x o (X - X_d)|| at the period boundaries")
    print(f"{'period':>6} {'t [ms]':>8} {'controlled':>11} {'uncontrolled':>13}")
    for b in s["boundaries"]:
        c = f"{b['error_controlled']:.4f}" if b["error_controlled"] is not None else "-"
        u = f"{b['error_uncontrolled']:.4f}" if b["error_uncontrolled"] is not None else "diverged"
        print(f"{b['period']:>6} {b['t_s'] * 1e3:>8.1f} {c:>11} {u:>13}")
    print(f"\n{'period':>6} {'solve [s]':>10} {'solve/T':>8} {'iterations':>11} {'J(Delta=0)':>11} {'J':>10}  status")
    num = lambda x, f: format(x, f) if x is not None else "-"  # noqa: E731
    for v in s["solves"]:
        print(f"{v['period']:>6} {v['solve_time_s']:>10.2f} {v['solve_time_over_T']:>8.1f} {v['iterations']:>11d} "
              f"{num(v['cost_at_zero'], '>11.4g')} {num(v['cost'], '>10.4g')}  "
              f"{'ok' if v['success'] else 'fallback'}: {v['message']}")
    if s["solve_time_median_s"] is not None:
        print(f"solve time median {s['solve_time_median_s']:.2f} s ({s['solve_time_median_over_T']:.1f} T), "
              f"max {s['solve_time_max_s']:.2f} s (load average {s['loadavg_at_end']})")
    if s["controller"] == "mpc":
        print("(iterations: summed over the descents of a solve; max_iterations is per descent)")
    if s["real_time_factor"] is not None:
        late = s["periods_flown_without_their_command"]
        print(f"free-running at {s['real_time_factor']:g}x real time (a period every "
              f"{s['flapping_period_s'] / s['real_time_factor']:.3f} s of wall time): "
              + (f"periods {', '.join(map(str, late))} flew without their command (it came too late)" if late else
                 "every period flew its own command (each period re-flown offline from the bag)"))
    if s["uncontrolled_status"]:
        print(f"uncontrolled: {s['uncontrolled_status']}")
    if s["error_uncontrolled_max"] is not None:
        print(f"uncontrolled error reaches {s['error_uncontrolled_max']:.1f}; demo wall time {s['wall_time_s']:.1f} s")
    if "wind" in s:
        end, most = s["position_error_at_end_m"], s["position_error_max_from_half_m"]
        cm = lambda v: "-" if v is None else f"{v * 100:.2f} cm"  # noqa: E731
        held = (f"holding its place on {s['wind']['held_orbit']} (told {s['wind']['told_mps']} m/s)"
                if s["wind"]["held_orbit"] else "on the hover orbit (not told)")
        print(f"wind {s['wind']['plant']} m/s, {held}: position error at the end {cm(end)}, largest from period "
              f"{s['periods'] // 2} on {cm(most)}")
    if "sensing" in s:
        r = s["sensing"]["estimate_rms"]
        mm = lambda v: "-" if v is None else f"{v * 1e3:.3g}"  # noqa: E731
        print(f"on estimated state ({s['sensing']['sensors']} sensors, seed {s['sensing']['sensor_seed']}): the "
              f"estimate's RMS error over {s['sensing']['boundaries']} boundaries: x {mm(r['x_m'])} mm, theta "
              f"{mm(r['theta_rad'])} mrad, x_dot {mm(r['x_dot_mps'])} mm/s, Omega {mm(r['Omega_radps'])} mrad/s "
              f"(the errors above are the truth's)")
    if "path" in s:
        print(f"\n{'segment':>7} {'kind':>5} {'target [m]':>22} {'periods':>7} {'error [cm]':>10} {'cross-track [cm]':>16}")
        for i, g in enumerate(s["path"]):
            err = "-" if g["position_error_m"] is None else f"{g['position_error_m'] * 100:.2f}"
            xt = "-" if g["max_cross_track_m"] is None else f"{g['max_cross_track_m'] * 100:.2f}"
            target = ", ".join(f"{c:g}" for c in g["target_m"])
            print(f"{i:>7} {g['kind']:>5} {'[' + target + ']':>22} {g['periods']:>7} {err:>10} {xt:>16}")
        fin = s["final_position_error_m"]
        print(f"final position error {'-' if fin is None else format(fin * 100, '.2f') + ' cm'}")
    print(f"outcome: {s['outcome'].upper()}" + (f" ({'; '.join(s['outcome_reasons'])})" if s["outcome_reasons"] else ""))
