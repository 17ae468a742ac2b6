"""Offline simulation of a scenario, written to ``.npz`` (and CSV): the work of ``./fwuav simulate``. No ROS."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from fwuav_sim.model.limits import stored_rows_problem
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import Trajectory
from fwuav_sim.model.simulate import simulate
from fwuav_sim.outputs import OutputError, check_new_file, check_outputs
from fwuav_sim.scenario import Scenario, ScenarioError, load_scenario, load_wind, with_wind

#: CSV column names of each multi-column quantity.
COLUMNS = {
    "x": ["x1_m", "x2_m", "x3_m"],
    "R": [f"R{i}{j}" for i in range(3) for j in range(3)],
    "x_dot": ["x_dot1_mps", "x_dot2_mps", "x_dot3_mps"],
    "Omega": ["Omega1_radps", "Omega2_radps", "Omega3_radps"],
    "tau": [f"tau_{b}{i}_Nm" for b in "RLA" for i in (1, 2, 3)],
    "power": ["P_R_W", "P_L_W", "P_A_W"],
    "F_R": ["F_R1_N", "F_R2_N", "F_R3_N"], "F_L": ["F_L1_N", "F_L2_N", "F_L3_N"],
    "M_R": ["M_R1_Nm", "M_R2_Nm", "M_R3_Nm"], "M_L": ["M_L1_Nm", "M_L2_Nm", "M_L3_Nm"],
    "euler_R": ["phi_R_rad", "theta_R_rad", "psi_R_rad"],
    "euler_L": ["phi_L_rad", "theta_L_rad", "psi_L_rad"],
    "E": ["E_J"], "theta_A": ["theta_A_rad"],
    "wind": ["w1_mps", "w2_mps", "w3_mps"],  # the air's velocity at the sample [m/s, NED] (0: still air)
}


def check_size(sc: Scenario) -> None:
    """ScenarioError naming simulation.periods if the flight would store more samples than a flight may
    (model/limits.py): before anything is allocated."""
    rows = int(round(sc.periods * sc.substeps_per_period)) + 1
    too_many = stored_rows_problem(sc.state0.batch, rows)
    if too_many:
        raise ScenarioError(f"simulation.periods: {sc.periods:g} periods of {sc.substeps_per_period} substeps: "
                            f"{too_many}; fly fewer periods, or stream a long flight with ./fwuav sim")


def run_scenario(sc: Scenario) -> Trajectory:
    traj = simulate(sc.model, sc.kinematics, sc.state0, sc.periods, sc.substeps_per_period,
                    delta=sc.delta, envelope=sc.envelope, diagnostics=True, wind=sc.wind)
    t = traj.t.reshape(-1)
    w = (np.zeros((t.size, 3)) if sc.wind is None else sc.wind.velocity(t)).reshape(traj.t.shape + (3,))
    traj.diagnostics["wind"] = np.where((np.arange(t.size).reshape(traj.t.shape) < traj.n_valid[:, None])[..., None],
                                        w, np.nan)
    return traj


def trajectory_arrays(traj: Trajectory, b: int = 0) -> dict[str, np.ndarray]:
    """Trajectory b as the npz layout: rows up to the last valid one, batch axis dropped."""
    n = int(traj.n_valid[b])
    out = {"t": traj.t[b, :n], "x": traj.x[b, :n], "R": traj.R[b, :n], "x_dot": traj.x_dot[b, :n],
           "Omega": traj.Omega[b, :n]}
    out.update({k: v[b, :n] for k, v in traj.diagnostics.items()})
    return out


def write_csv(arrays: dict[str, np.ndarray], directory: Path) -> None:
    directory.mkdir(parents=True, exist_ok=True)
    t = arrays["t"]
    for name, cols in COLUMNS.items():
        data = arrays[name].reshape(len(t), -1)
        np.savetxt(directory / f"{name}.csv", np.column_stack([t, data]), delimiter=",",
                   header=",".join(["t_s", *cols]), comments="", fmt="%.17g")


def simulate_to_files(scenario: str, output: str, csv: str | None = None, force: bool = False,
                      wind: str | None = None) -> int:
    """Fly ``scenario`` and write ``output`` (.npz) and, if given, one CSV per quantity into ``csv``;
    ``wind`` (scenario.load_wind's spec) replaces the scenario's wind. Exit status: 0 done, 1 the flight
    stopped early (what it had is written), 2 invalid scenario."""
    try:
        sc = load_scenario(scenario)
        check_size(sc)
    except (ScenarioError, ParameterError) as exc:
        print(f"fwuav simulate: invalid scenario: {exc}", file=sys.stderr)
        return 2
    try:
        sc = sc if wind is None else with_wind(sc, load_wind(wind))
    except (ScenarioError, ParameterError) as exc:
        print(f"fwuav simulate: --{exc}", file=sys.stderr)
        return 2
    try:  # both outputs checked before any work
        out = check_new_file(output, "-o/--output", force, suffix=".npz")
        if csv:
            check_outputs(csv, "--csv", [f"{name}.csv" for name in COLUMNS], force)
    except OutputError as exc:
        print(f"fwuav simulate: {exc}", file=sys.stderr)
        return 2
    traj = run_scenario(sc)
    arrays = trajectory_arrays(traj)
    out.parent.mkdir(parents=True, exist_ok=True)
    partial = out.with_name(out.name + ".partial")
    with open(partial, "wb") as f:  # renamed once the CSV files are written too: no .npz of a failed write
        np.savez(f, scenario=np.array(sc.text), **arrays)
    try:
        if csv:
            write_csv(arrays, Path(csv))
    except BaseException:
        partial.unlink(missing_ok=True)
        raise
    partial.replace(out)
    n = len(arrays["t"])
    print(f"wrote {out}: {n} samples, t = {arrays['t'][0]:.6g} .. {arrays['t'][-1]:.6g} s"
          + (f"; CSV in {csv}" if csv else ""))
    if traj.status[0] is not None:
        print(f"fwuav simulate: stopped: {traj.status[0]}; wrote the {n} samples before it", file=sys.stderr)
        return 1
    return 0
