"""``ros2 run fwuav_mpc mpc_node`` / ``./fwuav mpc``: the model-predictive controller as a node.

Wiring only: at each period boundary of the body state (substep 0) it solves the MPC problem
(control/problem.py, control/solver.py) from that state, warm-started with the previous solution shifted by one
period, and publishes the first period as a WingKinematicsCommand and a ControllerStatus. A failed
or over-budget solve still answers, with the best iterate or Delta = 0, and says so in the status.
The status message ends with the solve time as a multiple of the flapping period ("solve 0.9 s =
10.6 T"), the figure that says how far from real time the controller is. Prints one line per period:
``period P: ...``.

With ``ahead`` it answers period 0 from its boundary state (the simulator waits for that one,
sim_node ``wait_first_command``) and every later period one period early, from the next boundary
predicted with the command sent (schedule.AnswerSchedule decides what is solved from which state),
so a free-running simulator gets each command before its period starts as long as a solve takes
less than T / real_time_factor. Every measured boundary after the first is compared with its
prediction (``mpc: boundary P is ... from its prediction``; beyond PREDICTION_TOL the line says that
the period before it was not flown with its command).
"""
from __future__ import annotations

import sys
import time

import numpy as np
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

from fwuav_sim.ros import messages as ros_io
from fwuav_sim.ros import runtime as node_runtime
from fwuav_sim.model.state import BodyState
from fwuav_sim.ros.runtime import Param
from fwuav_sim.scenario import ScenarioError, load_scenario, with_variant

from fwuav_mpc.control.solver import MpcSolver, SolverOptions
from fwuav_mpc.control.problem import first_period_knots, problem_from, shifted
from fwuav_mpc.control.schedule import PREDICTION_TOL, AnswerSchedule
from fwuav_mpc.control.tracking import reference_rows, tracking_error

PARAMS = [
    Param("reference", "hover_abdomen", "hover-orbit scenario: reference X_d and hover kinematics"),
    Param("variant", "", "aerodynamic variant of the prediction model (paper | consistent); empty: the reference's"),
    Param("substeps_per_period", 100, "prediction integrator steps per period (as the simulator)", (10, 10_000)),
    Param("n_s", 10, "knot intervals per period", (2, 100)),
    Param("horizon_periods", 2, "prediction horizon [periods]", (1, 10)),
    Param("formulation", "paper", "MPC problem: paper (sixth control on psi_0, |Delta| <= 0.2) | authors (their code: "
          "sixth control on psi_m, Delta changes <= 0.05 rad per interval, |Delta| <= 0.25; fly it with sim_node "
          "sixth_control:=psi_m); docs/model.md §8"),
    Param("weighting", "boundaries", "knot weights W_i of the cost: boundaries (1 at the period boundaries, 3e-4 "
          "inside; meets the issue-#11 errors) | paper (10^linspace(-0.5, 1, N_p)); docs/model.md §8.2"),
    Param("delta_bound_rad", 0.0, "box bound on every Delta value [rad]; 0: the formulation's (0.2 paper, 0.25 authors)",
          (0.0, 1.5)),
    Param("time_budget_s", 600.0, "wall-clock safety cap of one solve [s]; flagged in the status when it binds",
          (0.01, 3600.0)),
    Param("max_iterations", 40, "work budget: Gauss-Newton iterations per descent (a solve is 1 + extra_starts descents)", (0, 10_000)),
    Param("max_jacobians", 2, "work budget: difference Jacobians per descent", (1, 1000)),
    Param("fd_step_rad", 1e-4, "forward-difference step of the Jacobian [rad]", (1e-9, 1e-2)),
    Param("extra_starts", 2, "work budget: descents besides the warm start (perturbed starts; the lowest J wins)",
          (0, 100)),
    Param("seed", 0, "seed of the perturbed starts (with the period index)", (0, 2**31 - 1)),
    Param("periods", 0, "answer periods 0 .. periods-1 only; 0 = every period", (0, 10_000_000)),
    Param("ahead", False, "solve one period ahead, from the next boundary state predicted with the command "
          "sent, so that a free-running simulator (sim_node lockstep:=false wait_first_command:=true) has each "
          "command before its period starts; docs/model.md §8.3"),
]


class MpcNode(Node):
    def __init__(self) -> None:
        super().__init__("fwuav_mpc")
        v = node_runtime.declare(self, PARAMS)
        try:
            orbit = load_scenario(v["reference"])
        except ScenarioError as exc:  # name the parameter too: "reference: orbit_x: no such file ..."
            raise ScenarioError(f"reference: {exc}") from None
        if v["variant"]:
            orbit = with_variant(orbit, v["variant"])
        self.problem = problem_from(orbit, n_s=v["n_s"], horizon_periods=v["horizon_periods"],
                                    substeps_per_period=v["substeps_per_period"], formulation=v["formulation"],
                                    weighting=v["weighting"], delta_bound_rad=v["delta_bound_rad"] or None)
        self.solver = MpcSolver(self.problem, SolverOptions(max_iterations=v["max_iterations"],
                                                            max_jacobians=v["max_jacobians"],
                                                            time_budget_s=v["time_budget_s"],
                                                            fd_step_rad=v["fd_step_rad"],
                                                            extra_starts=v["extra_starts"], seed=v["seed"]))
        self.schedule = AnswerSchedule(self.problem, v["periods"], v["ahead"])
        self.z_prev: np.ndarray | None = None
        topic, msg_type = ros_io.TOPICS["body_state"]
        self.create_subscription(msg_type, topic, self._on_state, ros_io.QOS["body_state"])
        self.pub_cmd = self.create_publisher(ros_io.TOPICS["command"][1], ros_io.TOPICS["command"][0],
                                             ros_io.QOS["command"])
        self.pub_status = self.create_publisher(ros_io.TOPICS["controller_status"][1],
                                                ros_io.TOPICS["controller_status"][0], ros_io.QOS["controller_status"])
        self.pub_error = self.create_publisher(ros_io.TOPICS["tracking_error"][1], ros_io.TOPICS["tracking_error"][0],
                                               ros_io.QOS["tracking_error"])
        self.orbit = orbit
        self.X_ref: dict[int, np.ndarray] = {}  # reference rows per substeps_per_period of the simulator
        self.executor_ = SingleThreadedExecutor()
        self.executor_.add_node(self)

    def _on_state(self, msg) -> None:
        state = ros_io.body_state_from_message(msg)
        self.publish_tracking_error(msg, state)
        if msg.substep_index == 0:
            gap = self.schedule.on_boundary(msg.period_index, msg.time_s, state)
            if gap is not None:
                print(f"mpc: boundary {msg.period_index} is {gap:.3g} (weighted) from its prediction"
                      + (self._why_off(msg.period_index - 1) if gap > PREDICTION_TOL else ""), flush=True)

    def _why_off(self, period: int) -> str:
        if period not in self.schedule.commands:
            return (f": period {period} (no command sent: predicted with Delta = 0) did not fly as predicted: the "
                    f"simulator's model differs from the MPC's")
        return (f": period {period} was not flown with the command sent for it (it came late: a solve took longer "
                f"than T / real-time factor) or the simulator's model differs from the MPC's")

    def publish_tracking_error(self, msg, s: BodyState) -> None:
        """The error of this body state (msg, as ``s``) against the reference orbit (tracking.tracking_error)."""
        S = int(msg.substeps_per_period) or self.problem.substeps_per_period
        if S not in self.X_ref:
            self.X_ref[S] = reference_rows(self.orbit, S)
        e = tracking_error(s.to_vector(), np.array([msg.substep_index]), self.X_ref[S])
        self.pub_error.publish(ros_io.tracking_error_message(msg, e.position_m[0], e.attitude_rad[0], e.velocity_mps[0],
                                                             e.angular_velocity_radps[0], e.weighted[0]))

    def answer(self, period: int, t0_s: float, state: BodyState) -> None:
        """Solve from the boundary state and publish the command and the status."""
        pb = self.problem
        z_init = None if self.z_prev is None else shifted(pb, self.z_prev)
        t_start = time.perf_counter()
        try:
            r = self.solver.solve(state, t0_s, z_init)
            z, J, J0, it, ok, why, wall = r.z, r.cost, r.cost_at_zero, r.iterations, r.success, r.message, r.solve_time_s
            why += f"; {r.jacobians} Jacobians, {r.rollouts} rollouts"
        except Exception as exc:  # never leave the simulator without an answer
            z, J, J0, it, ok, why, wall = np.zeros(pb.n_z), float("nan"), float("nan"), 0, False, \
                f"solver error ({type(exc).__name__}: {exc}): sending Delta = 0", time.perf_counter() - t_start
        why += f"; solve {wall:.3g} s = {wall / pb.T_s:.3g} T"  # solve time / flapping period (docs/model.md §8)
        self.z_prev = z
        knots = first_period_knots(pb, z)
        self.pub_cmd.publish(ros_io.command_message(period, t0_s, pb.T_s, knots, J, t0_s))
        self.pub_status.publish(ros_io.status_message(period, t0_s, wall, it, J, J0, ok, why))
        self.schedule.sent(period, knots)
        print(f"period {period}: J {J0:.4g} -> {J:.4g} in {wall:.2f} s, {it} iterations, "
              f"max|Delta| {np.abs(knots).max():.3f} rad applied (horizon of {pb.horizon_periods} periods: "
              f"{np.abs(z).max():.3f} rad), {'ok' if ok else 'FALLBACK'}: {why}", flush=True)

    def run(self, stop) -> int:
        print("mpc ready", flush=True)
        while not stop.requested:
            self.executor_.spin_once(timeout_sec=0.05)
            for job in self.schedule.jobs():
                if stop.requested:
                    break
                if job.state is None:
                    print(f"mpc: period {job.period} not answered ahead: {job.why}", flush=True)
                else:
                    self.answer(job.period, job.t0_s, job.state)
        return 0


def main(argv: list[str] | None = None) -> int:
    return node_runtime.run_node(argv, "mpc_node", MpcNode, (ScenarioError,))


if __name__ == "__main__":
    sys.exit(main())
