"""``ros2 run fwuav_mpc controller_node --ros-args -p controller:=SPEC`` (``mpc_node``: the same node
with the MPC): any controller of the interface (control/controller.py) as a node.

Wiring only: at each period boundary (/fwuav/boundary_state, one message per period: the simulator
publishes the body state of every substep too, and its tracking error, which a controller does not
need) it asks the controller for that period's Delta (``compute``) and publishes it as a
WingKinematicsCommand and a ControllerStatus. A controller that raises or
returns an invalid schedule is answered with Delta = 0 and says so in the status (success false).
The status message ends with the compute time as a multiple of the flapping period ("compute 0.9 s
= 10.6 T"). Prints one line per period: ``period P: ...``.

With ``ahead`` it answers period 0 from its boundary state (the simulator waits for that one,
sim_node ``wait_first_command``) and every later period one period early, from the next boundary
predicted with the command sent (schedule.AnswerSchedule), so a free-running simulator gets each
command before its period starts as long as a computation takes less than T / real_time_factor.
Every measured boundary after the first, in lock-step as ahead, is compared with its prediction from
the boundary before and the command sent (``controller: boundary P is ... from its prediction``, also
at the end of the status message): beyond PREDICTION_TOL the period before was not flown with its
command (late, refused) or the simulator's model differs from the controller's setup. The simulator's contract on /fwuav/simulator_info is checked against
this node's setup; a difference is reported in one line.

Paths (docs/maneuvers.md): with ``path`` (a file) the node plans it at start; the service
fwuav/set_path (fwuav_msgs/srv/SetPath) takes a new one while it runs. Each period's command then
names its reference orbit and origin, each boundary is given to the controller against it, and the
plan's reference track is on fwuav/path (nav_msgs/Path, latched).
"""
from __future__ import annotations

import sys
import time
from dataclasses import replace

import numba
import numpy as np
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

from fwuav_msgs.srv import SetPath

from fwuav_sim import topics
from fwuav_sim.ros import messages as ros_io
from fwuav_sim.ros import runtime as node_runtime
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.state import BodyState
from fwuav_sim.ros.runtime import Param
from fwuav_sim.path import PathError, Plan, Reference, load_path, parse_path, plan_path, segment_periods
from fwuav_sim.scenario import ScenarioError
from fwuav_sim.topics import SET_PATH_SERVICE
from fwuav_sim.studies.family import Family

from fwuav_mpc.control.controller import Command, ControllerError, ControlSetup, compute_checked
from fwuav_mpc.control.learned import plant_of
from fwuav_mpc.control.realtime import RealTimeOptions
from fwuav_mpc.control.registry import BUILT_IN, DEFAULT, make_controller
from fwuav_mpc.control.problem import FORMULATIONS
from fwuav_mpc.control.schedule import MAX_AHEAD, PREDICTION_TOL, AnswerSchedule
from fwuav_mpc.control.solver import SolverOptions

#: The controller's setup (ControlSetup) and the node's own behaviour: every controller.
COMMON = [
    Param("controller", "rt-mpc", "the controller: rt-mpc | mpc | learned | open-loop | MODULE:CLASS | "
          "path/to/file.py:CLASS (docs/controllers.md)"),
    Param("reference", "hover_abdomen", "hover-orbit scenario: reference X_d and hover kinematics"),
    Param("variant", "", "aerodynamic variant of the plant (paper | consistent); empty: the reference's"),
    Param("substeps_per_period", 100, "the simulator's integrator steps per period (the prediction model's)",
          (10, 10_000)),
    Param("n_s", 10, "knot intervals per period", (2, 100)),
    Param("sixth_control", "", "what the sixth Delta acts on: psi_0 | psi_m, as the simulator's sixth_control; "
          "empty: the MPC formulation's (psi_0 for paper, psi_m for authors)"),
    Param("delta_rates", "", "whether the plant's joint motion carries dDelta/dt: with | without (the authors' "
          "kinematics; fly it with sim_node delta_rates:=without); empty: the reference's; docs/model.md §3.3"),
    Param("periods", 0, "answer periods 0 .. periods-1, then exit once boundary `periods` arrives (the last "
          "command was flown); 0 = every period, until stopped", (0, 10_000_000)),
    Param("ahead", False, "answer one period ahead, from the next boundary state predicted with the command "
          "sent, so that a free-running simulator (sim_node lockstep:=false wait_first_command:=true) has each "
          "command before its period starts; docs/model.md §8.3"),
    Param("ahead_periods", 1, "with ahead: answer this many periods ahead (2: a command has two periods of wall "
          "time, so one slow solve is still in time; the demo's free-running choice)", (1, MAX_AHEAD)),
    Param("path", "", "a path file to fly from period 0 (docs/maneuvers.md: hover / to segments, NED metres relative "
          "to the start); every orbit it needs must be in the family or the orbit cache (./fwuav demo --path computes "
          "them first). Empty: hover the reference; a path can also be given later, service fwuav/set_path"),
    Param("kernel_threads", 0, "threads of the compiled flight model in this process; 0: numba's default (one per "
          "core); 1 leaves the other cores to the simulator and the recorder in a free-running loop", (0, 256)),
    Param("frame_prefix", "auto", "prefix of this vehicle's TF frame names (e.g. uav1/), for the path's frame; "
          "auto: the node's namespace (/uav1 -> uav1/, none at the root), as the simulator's; docs/ros2.md, Frames"),
]
#: The real-time MPC's settings (controller rt-mpc only; control/realtime.py, docs/mpc.md).
RT_MPC = [
    Param("rt_iterations", 3, "work budget: Gauss-Newton steps per period at most (a solve flies at most 3 + 3 x "
          "this one-period rollouts)", (0, 100)),
    Param("rt_lam", 0.03, "weight of ||Delta||^2 in the one-period cost [1/rad^2]", (1e-6, 100.0)),
    Param("rt_jacobian", "orbit", "first Jacobian of a solve: orbit (the map's at the orbit, no rollouts) | "
          "difference (forward differences, 12 rollouts more)"),
]
#: The learned controller's policy (controller learned only; control/learned.py, docs/learned.md).
LEARNED = [
    Param("policy", "", "the policy file (.npz, made by ./fwuav train); empty: the shipped policy for the paper's "
          "closed loop. A policy trained for another plant is refused, naming the difference"),
]
#: The MPC's own settings (controller mpc only; the other controllers ignore them).
MPC = [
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
]
PARAMS = COMMON + MPC + RT_MPC + LEARNED
#: The simulator contract's fields (SimulatorInfo) that must equal this node's setup.
CONTRACT = ("reference", "variant", "substeps_per_period", "n_s", "sixth_control", "delta_rates")


def setup_of(v: dict) -> ControlSetup:
    """The ControlSetup the node's parameters describe."""
    sixth = v["sixth_control"] or FORMULATIONS[v["formulation"]][0]
    return ControlSetup(reference=v["reference"], variant=v["variant"], substeps_per_period=v["substeps_per_period"],
                        n_s=v["n_s"], sixth_control=sixth, delta_rates=v["delta_rates"])


def options_of(v: dict) -> dict:
    """The constructor options of the controller named by the parameters (the MPC's or the real-time MPC's
    settings, the learned controller's policy; none for any other controller)."""
    if v["controller"] == "rt-mpc":
        return {"options": RealTimeOptions(iterations=v["rt_iterations"], lam=v["rt_lam"], jacobian=v["rt_jacobian"])}
    if v["controller"] == "learned":
        return {"policy": v["policy"] or None}
    if v["controller"] != "mpc":
        return {}
    return {"formulation": v["formulation"], "weighting": v["weighting"], "horizon_periods": v["horizon_periods"],
            "delta_bound_rad": v["delta_bound_rad"] or None,
            "options": SolverOptions(max_iterations=v["max_iterations"], max_jacobians=v["max_jacobians"],
                                     time_budget_s=v["time_budget_s"], fd_step_rad=v["fd_step_rad"],
                                     extra_starts=v["extra_starts"], seed=v["seed"])}


class ControllerNode(Node):
    def __init__(self, name: str = "fwuav_controller", default_controller: str = DEFAULT) -> None:
        super().__init__(name)
        table = [replace(p, default=default_controller) if p.name == "controller" else p for p in PARAMS]
        v = node_runtime.declare(self, table)
        self.spec = v["controller"]
        self.frames = topics.vehicle_frames(v["frame_prefix"], self.get_namespace())
        if v["kernel_threads"]:
            numba.set_num_threads(min(v["kernel_threads"], numba.config.NUMBA_NUM_THREADS))
        self.setup = setup_of(v)
        try:
            self.setup.orbit  # noqa: B018 (loaded here, so that a bad reference names its parameter)
        except ScenarioError as exc:
            raise ScenarioError(f"reference: {exc}") from None
        try:
            self.controller = make_controller(self.spec, self.setup, **options_of(v))
            if self.spec not in BUILT_IN:  # a user's class: refused at start if its first answer is not valid
                compute_checked(self.controller, self.setup.boundary(0, 0.0, self.setup.orbit.state0), self.spec)
                self.controller.reset()
        except ControllerError as exc:
            raise ParameterError(f"controller: {exc}") from None
        except Exception as exc:
            raise ParameterError(f"controller: {self.spec}: compute raised {type(exc).__name__}: {exc}") from None
        self.label = "mpc" if self.spec == "mpc" else "controller"
        self.plan: Plan | None = None  # a path's references, one per period (None: hover the reference)
        self._family: Family | None = None
        self.path_first = 0  # the first period of the plan's path (one given over the service: later)
        if v["path"]:
            self.plan = self._plan(load_path(v["path"], self.setup.T_s), "path")
        self.schedule = AnswerSchedule(self.setup, v["periods"], v["ahead_periods"] if v["ahead"] else 0,
                                       self.reference)
        topic, msg_type = ros_io.TOPICS["boundary_state"]  # one message per period, not every substep
        self.create_subscription(msg_type, topic, self._on_boundary, ros_io.QOS["boundary_state"])
        topic, msg_type = ros_io.TOPICS["simulator_info"]
        self.create_subscription(msg_type, topic, self._on_info, ros_io.QOS["simulator_info"])
        self.pub = {key: self.create_publisher(ros_io.TOPICS[key][1], ros_io.TOPICS[key][0], ros_io.QOS[key])
                    for key in ("command", "controller_status", "path")}
        self.create_service(SetPath, SET_PATH_SERVICE, self._on_set_path)
        if self.plan is not None:
            self._publish_path()
        self.gaps: dict[int, float] = {}  #: period -> weighted distance of its boundary to its prediction
        self.executor_ = SingleThreadedExecutor()
        self.executor_.add_node(self)

    def _plan(self, spec, what: str, by_m=None, first_period: int = 0) -> Plan:
        """The plan of a path (fwuav_sim.path.plan_path) on the family of this node's variant: orbits known
        only (shipped or in the cache); PathError naming ``what`` and the entry otherwise."""
        if self._family is None:  # read once: the shipped family and the cache as they are at the first path
            self._family = Family(self.setup.orbit.model.aero.variant, compute=False)
        family = self._family
        if self.setup.reference != family.hover:
            raise PathError(f"{what}: a path starts from the hover orbit {family.hover}; the node's reference is "
                            f"{self.setup.reference}")
        try:
            plan = plan_path(spec, family.hover, self.setup.T_s, family.orbit_for)
        except PathError as exc:
            raise PathError(f"{what}: {exc}") from None
        if by_m is not None:  # the periods before keep the references they were commanded with
            hold = Reference(family.hover, np.asarray(by_m, dtype=float), -1)
            plan = plan.shifted(by_m, first_period, lambda p: self.reference(p) or hold)
        self.controller.prepare(plan.orbits())
        return plan

    def reference(self, period: int) -> "Reference | None":
        """The reference ``period`` flies and tracks: the path's (after its end: hover at its end point), or
        None (the reference orbit: no path given)."""
        return None if self.plan is None else self.plan.at(period)

    def _publish_path(self) -> None:
        """The plan's reference track on fwuav/path (latched): one pose per period start, and its end."""
        origins = np.array([r.origin_m for r in self.plan.references[self.path_first:]] + [self.plan.end_m])
        self.pub["path"].publish(ros_io.path_message(origins, 0.0, self.frames.ned))

    def _on_set_path(self, request, response):
        """fwuav/set_path: a new path (its text) from the next period not yet answered, starting where the
        vehicle's reference holds then (the periods already commanded keep their references; a path given
        while the current one hovers between legs replaces the rest of it); refused if that period is on a
        leg of the current path, or if the path is invalid."""
        first = self.schedule.next_unanswered()
        here = self.reference(first)
        try:
            if here is not None and here.orbit != self.plan.hover_orbit:
                leg_end = segment_periods(self.plan)[here.segment][1]
                raise PathError(f"period {first} is on a leg of the current path (until period {leg_end}); give a "
                                f"new path once it hovers")
            spec = parse_path(request.path, "path", self.setup.T_s)
            plan = self._plan(spec, "path", np.zeros(3) if here is None else here.origin_m, first)
        except PathError as exc:
            response.accepted, response.message = False, str(exc)
            self.get_logger().warning(f"{self.label}: path refused: {exc}")
            return response
        self.plan, self.path_first = plan, first
        self._publish_path()
        response.accepted, response.first_period = True, first
        response.periods = len(plan.references) - first
        response.message = f"flying {len(spec.segments)} segments from period {first} ({response.periods} periods)"
        self.get_logger().info(f"{self.label}: path accepted: {response.message}")
        return response

    def _on_info(self, msg) -> None:
        """Compare the simulator's contract with this node's setup; one line per difference."""
        mine = plant_of(self.setup)
        for key in CONTRACT:
            theirs = getattr(msg, key)
            if theirs != mine[key] and not (key == "reference" and theirs == ""):
                self.get_logger().warning(f"{self.label}: the simulator's {key} is {theirs!r}, this controller's "
                                          f"{mine[key]!r} (set the parameter {key} to match)")
        if abs(msg.period_s - self.setup.T_s) > 1e-12 * self.setup.T_s:
            self.get_logger().warning(f"{self.label}: the simulator's period is {msg.period_s!r} s, the reference's "
                                      f"{self.setup.T_s!r} s: its knot times will be refused")

    def _on_boundary(self, msg) -> None:
        state = ros_io.body_state_from_message(msg)
        gap = self.schedule.on_boundary(msg.period_index, msg.time_s, state)
        if gap is not None:
            self.gaps[msg.period_index] = gap
            line = f"{self.label}: boundary {msg.period_index} is {gap:.3g} (weighted) from its prediction"
            if gap > PREDICTION_TOL:  # one call site per severity (rclpy's loggers require it)
                self.get_logger().warning(line + self._why_off(msg.period_index - 1))
            else:
                self.get_logger().info(line + f": as predicted, period {msg.period_index - 1} flew its command")

    def _why_off(self, period: int) -> str:
        if period not in self.schedule.commands:
            return (f": period {period} (no command sent: predicted with Delta = 0) did not fly as predicted: the "
                    f"simulator's model differs from the controller's setup")
        return (f": period {period} was not flown with the command sent for it (it came late: a computation took "
                f"longer than T / real-time factor; or the simulator refused it, see its log) or the simulator's "
                f"model differs from the controller's setup")

    def compute(self, period: int, t0_s: float, state: BodyState) -> tuple[Command, float]:
        """The controller's checked answer, or Delta = 0 with the reason; and the wall time [s]."""
        t_start = time.perf_counter()
        try:
            cmd = compute_checked(self.controller, self.setup.boundary(period, t0_s, state, self.reference(period)),
                                  self.spec)
        except Exception as exc:  # never leave the simulator without an answer
            cmd = Command(self.setup.zero_knots(), success=False,
                          message=f"controller error ({type(exc).__name__}: {exc}): sending Delta = 0")
        return cmd, time.perf_counter() - t_start

    def answer(self, period: int, t0_s: float, state: BodyState) -> tuple:
        """Compute from the boundary state; the messages to publish (``publish``) and the log line."""
        cmd, wall = self.compute(period, t0_s, state)
        T = self.setup.T_s
        why = f"{cmd.message}; compute {wall:.3g} s = {wall / T:.3g} T"  # compute time / flapping period
        if period in self.gaps:  # was the previous command flown? (schedule.AnswerSchedule.on_boundary)
            gap = self.gaps[period]
            why += (f"; boundary {period} as predicted (weighted distance {gap:.2g}: period {period - 1} flew its "
                    f"command)" if gap <= PREDICTION_TOL else
                    f"; boundary {period} is {gap:.3g} (weighted) from its prediction: period {period - 1} did not "
                    f"fly as predicted")
        self.schedule.sent(period, cmd.delta)
        cost = f"J {cmd.cost_at_zero:.4g} -> {cmd.cost:.4g} " if np.isfinite(cmd.cost) else ""
        horizon = f" ({cmd.horizon})" if cmd.horizon else ""
        line = (f"period {period}: {cost}in {wall:.2f} s, {cmd.iterations} iterations, max|Delta| "
                f"{np.abs(cmd.delta).max():.3f} rad applied{horizon}, {'ok' if cmd.success else 'FALLBACK'}: {why}")
        ref = self.reference(period)
        return (ros_io.command_message(period, t0_s, T, cmd.delta, cmd.cost, t0_s, *((ref.orbit, ref.origin_m) if ref
                                                                                   else ())),
                ros_io.status_message(period, t0_s, wall, cmd.iterations, cmd.cost, cmd.cost_at_zero, cmd.success,
                                      why), line)

    def publish(self, answers: list[tuple]) -> None:
        for command, status, line in answers:
            self.pub["command"].publish(command)
            self.pub["controller_status"].publish(status)
            self.get_logger().info(line)

    def run(self, stop) -> int:
        self.get_logger().info(f"{self.label} ready ({self.spec}"
                               f"{'' if self.spec in BUILT_IN else ', ' + type(self.controller).__name__})")
        while not stop.requested:
            self.executor_.spin_once(timeout_sec=0.05)
            answers = []  # one boundary's answers, published together: at the first boundary ahead the
            for job in self.schedule.jobs():  # simulator starts on period 0's, and the others must be there
                if stop.requested:
                    break
                if job.state is None:
                    self.get_logger().warning(f"{self.label}: period {job.period} not answered ahead: {job.why}")
                else:
                    answers.append(self.answer(job.period, job.t0_s, job.state))
            self.publish(answers)
            if self.schedule.done():  # -p periods:=N: the last command was flown (boundary N arrived)
                node_runtime.drain(self, self.pub.values())  # a recorder keeps the last command and status too
                self.get_logger().info(f"{self.label}: done: answered periods 0-{self.schedule.periods - 1}, "
                                       f"and boundary {self.schedule.periods} arrived")
                return 0
        return 0


def main(argv: list[str] | None = None, name: str = "controller_node", node_name: str = "fwuav_controller",
         default_controller: str = DEFAULT) -> int:
    return node_runtime.run_node(argv, name, lambda: ControllerNode(node_name, default_controller),
                                 (ScenarioError, ControllerError, PathError))


if __name__ == "__main__":
    sys.exit(main())
