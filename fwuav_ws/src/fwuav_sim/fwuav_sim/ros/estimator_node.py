"""``ros2 run fwuav_sim estimator_node``: the state estimator as a ROS 2 node
(docs/sensing.md).

Wiring only: the simulator's contract (/fwuav/simulator_info) and the first true boundary state (the initial
fix, estimation/onboard.initial_fix) set up the EKF (estimation/ekf.py); the motion capture and the IMU are its
measurements, each period's command its process input. Once a period's measurements are all delivered (the
sensors' sample schedule says how many), it publishes the estimate at the next boundary on
fwuav/estimate/boundary_state (a BodyState: remap a controller's fwuav/boundary_state onto it and the
controller flies on the estimate) and fwuav/estimate/odometry (with covariance), and, for evaluation, its
error against the simulator's true boundary state on fwuav/estimate/error (a TrackingError; the estimate
never uses the truth after its initial fix). Lock-step flights. Exit
status: 0 done or stopped by a signal, 1 the estimator lost the vehicle or waited in vain (wait_timeout_s), 2
invalid parameters.
"""
from __future__ import annotations

import sys

import numpy as np
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

from fwuav_sim import topics
from fwuav_sim.estimation.ekf import EstimatorConfig, Ekf
from fwuav_sim.estimation.onboard import initial_fix
from fwuav_sim.model.kinematics import DeltaSchedule
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.sensors import ImuSamples, MocapSamples, sample_substeps
from fwuav_sim.ros import messages as ros_io
from fwuav_sim.ros import runtime as node_runtime
from fwuav_sim.ros.runtime import Param
from fwuav_sim.scenario import ScenarioError, load_scenario, load_sensors, with_variant

PARAMS = [
    Param("sensors", "flappy", "the sensors' data sheet the estimator assumes: flappy (Flappy's figures) or a sensors "
          "YAML file (docs/sensing.md)"),
    Param("seed", 0, "seed of the initial fix's draw (onboard.initial_fix; the simulator's sensor_seed in-process)",
          (0, 2**31 - 1)),
    Param("periods", 0, "publish the estimates of boundaries 0 .. periods, then exit; 0: until stopped", (0, 100_000)),
    Param("wait_timeout_s", 600.0, "longest wait for the contract, a command or a period's measurements [s]",
          (0.1, 86_400.0)),
    Param("wait_for_subscribers", 1, "before the first estimate, wait for this many nodes subscribed to it (a "
          "controller remapped onto it, a recorder): a volatile topic's first message is lost to a reader not yet "
          "matched", (0, 1000)),
    Param("startup_timeout_s", 10.0, "longest wait for those subscribers [s]; then it starts anyway, with a warning",
          (0.0, 3600.0)),
    Param("frame_prefix", "auto", "prefix of this vehicle's TF frame names (e.g. uav1/); auto: the node's namespace"),
]


#: How long the estimate's error waits for the true boundary state it is measured against (the simulator publishes
#: it before it waits for the period's command: it is there, or on its way) [s].
TRUTH_WAIT_S = 5.0


class EstimatorNode(Node):
    def __init__(self) -> None:
        super().__init__("fwuav_estimator")
        v = node_runtime.declare(self, PARAMS)
        self.sheet = load_sensors(v["sensors"])  # its errors start with "sensors: "
        self.seed, self.periods, self.wait_s = v["seed"], v["periods"], v["wait_timeout_s"]
        self.subscribers, self.startup_timeout_s = v["wait_for_subscribers"], v["startup_timeout_s"]
        self.frames = topics.vehicle_frames(v["frame_prefix"], self.get_namespace())
        self.info = None
        self.truth0 = None
        self.truth: dict[int, object] = {}  # period -> the true boundary state (evaluation only)
        self.commands: dict[int, object] = {}
        self.mocap: list[tuple[int, float, np.ndarray, np.ndarray]] = []  # (k, t, x, R) not yet given to the EKF
        self.imu: list[tuple[int, float, np.ndarray, np.ndarray]] = []
        self.counts = {"mocap": 0, "imu": 0}  # received in all
        for key, cb in (("simulator_info", self._on_info), ("boundary_state", self._on_truth),
                        ("command", self._on_command), ("mocap_pose", self._on_mocap), ("imu", self._on_imu)):
            topic, msg_type = ros_io.TOPICS[key]
            self.create_subscription(msg_type, topic, cb, ros_io.QOS[key])
        self.pub = {key: self.create_publisher(ros_io.TOPICS[key][1], ros_io.TOPICS[key][0], ros_io.QOS[key])
                    for key in ("estimate_boundary_state", "estimate_odometry", "estimate_error")}
        self.executor_ = SingleThreadedExecutor()
        self.executor_.add_node(self)

    # -- callbacks ------------------------------------------------------------------------------
    def _on_info(self, msg) -> None:
        self.info = msg

    def _on_truth(self, msg) -> None:
        if msg.substep_index != 0:
            return
        state = ros_io.body_state_from_message(msg)
        self.truth[int(msg.period_index)] = state
        if self.truth0 is None and msg.period_index == 0:
            self.truth0 = state

    def _on_command(self, msg) -> None:
        self.commands[msg.period_index] = msg

    def _k(self, t_s: float) -> int:
        return int(round(t_s / self.h))

    def _on_mocap(self, msg) -> None:
        t, x, R = ros_io.mocap_from_message(msg)
        self.mocap.append((self._k(t), t, x, R))
        self.counts["mocap"] += 1

    def _on_imu(self, msg) -> None:
        t, w, f = ros_io.imu_from_message(msg)
        self.imu.append((self._k(t), t, w, f))
        self.counts["imu"] += 1

    # -- the run --------------------------------------------------------------------------------
    def _wait(self, what: str, done, stop) -> bool:
        node_runtime.spin_for(self.executor_, self.wait_s, done, stop)
        if not done() and not stop.requested:
            self.get_logger().error(f"no {what} within {self.wait_s:g} s")
        return done()

    def _wait_for_subscribers(self, stop) -> None:
        """Hold the first estimate until the wanted subscribers are matched (then MATCH_GRACE_S for their side)."""
        if self.subscribers == 0:
            return
        pub = self.pub["estimate_boundary_state"]
        node_runtime.spin_for(self.executor_, self.startup_timeout_s,
                              lambda: pub.get_subscription_count() >= self.subscribers, stop)
        if pub.get_subscription_count() < self.subscribers:
            self.get_logger().warning(f"only {pub.get_subscription_count()} of {self.subscribers} subscribers on "
                                      f"{pub.topic_name} after {self.startup_timeout_s:g} s: starting anyway")
        node_runtime.spin_for(self.executor_, node_runtime.MATCH_GRACE_S, stop=stop)

    def _setup(self) -> None:
        info = self.info
        self.S, self.T_s, self.n_s = int(info.substeps_per_period), float(info.period_s), int(info.n_s)
        self.h = self.T_s / self.S
        scenario = load_scenario(info.scenario)
        orbit = with_variant(load_scenario(info.reference), info.variant) if info.reference else scenario
        self.kinematics, self.sixth, self.rates = scenario.kinematics, info.sixth_control, info.delta_rates
        try:
            self.sheet.check_timing(self.h, self.T_s)
        except ParameterError as exc:
            raise ParameterError(f"sensors: {exc}") from None
        self.ekf = Ekf(orbit.model, self.T_s, self.S, self.sheet, EstimatorConfig(),
                       initial_fix(self.truth0, EstimatorConfig(), self.seed), orbit.wind)
        self.orbits: dict[str, object] = {}

    def _expected(self, p: int) -> tuple[int, int]:
        """How many (motion-capture, IMU) samples have been delivered once period p is flown."""
        k_end = (p + 1) * self.S
        k_mocap = int(np.floor((k_end * self.h - self.sheet.mocap.delay_s) / self.h + 1e-9))
        n_mocap = len(sample_substeps(self.sheet.mocap.rate_hz, self.h, 0, k_mocap)) if k_mocap >= 0 else 0
        return n_mocap, len(sample_substeps(self.sheet.imu.rate_hz, self.h, 0, k_end))

    def _delta(self, msg, p: int) -> tuple:
        """(kinematics, DeltaSchedule) of a period's command."""
        knots = np.asarray(msg.delta, dtype=float).reshape(6, self.n_s + 1)
        kin = self.kinematics
        if msg.reference:
            if msg.reference not in self.orbits:
                self.orbits[msg.reference] = load_scenario(msg.reference).kinematics
            kin = self.orbits[msg.reference]
        return kin, DeltaSchedule(knots[None], p * self.T_s, self.T_s / self.n_s, self.sixth, self.rates)

    def _give(self) -> None:
        """The measurements received so far, to the EKF (it applies them in time order when delivered)."""
        for name, rows in (("mocap", self.mocap), ("imu", self.imu)):
            if not rows:
                continue
            k = np.array([r[0] for r in rows])
            t = np.array([r[1] for r in rows])
            a, b = np.array([r[2] for r in rows]), np.array([r[3] for r in rows])
            if name == "mocap":
                self.ekf.receive(MocapSamples(k, t, t + self.sheet.mocap.delay_s, a, b), _no_imu())
            else:
                self.ekf.receive(_no_mocap(), ImuSamples(k, t, a, b, np.zeros_like(a), np.zeros_like(b)))
            rows.clear()

    def _publish(self, p: int, stop) -> None:
        e = self.ekf.boundary()
        self.pub["estimate_boundary_state"].publish(ros_io.body_state_message(e.t_s, e.state, p, self.S, self.frames.ned))
        self.pub["estimate_odometry"].publish(ros_io.estimate_odometry_message(e.t_s, e.state, e.P, self.frames.ned,
                                                                               self.frames.body))
        node_runtime.spin_for(self.executor_, TRUTH_WAIT_S, lambda: p in self.truth, stop)  # published before
        if p in self.truth:
            self.pub["estimate_error"].publish(ros_io.estimate_error_message(e.t_s, p, e.state, self.truth.pop(p),
                                                                             self.frames.ned))

    def run(self, stop) -> int:
        if not self._wait("simulator_info and the first boundary state",
                          lambda: self.info is not None and self.truth0 is not None, stop):
            return 0 if stop.requested else 1
        try:
            self._setup()
        except (ParameterError, ScenarioError) as exc:  # the data sheet against the simulator's timing, its files
            self.get_logger().error(f"invalid parameter: {exc}")
            return 2
        self._wait_for_subscribers(stop)
        self._publish(0, stop)
        self.get_logger().info(f"estimating: T = {self.T_s * 1e3:.6g} ms, {self.S} substeps; sensors "
                               f"{'flappy' if self.sheet == load_sensors('flappy') else 'from a file'}")
        p, timed_out = 0, False
        while not stop.requested and (self.periods == 0 or p < self.periods):
            if not self._wait(f"command of period {p}", lambda: p in self.commands, stop):
                timed_out = not stop.requested
                break
            try:
                self.ekf.command(*self._delta(self.commands.pop(p), p))
            except ParameterError as exc:
                self.get_logger().error(f"the estimator lost the vehicle: {exc}")
                return 1
            n_mocap, n_imu = self._expected(p)
            if not self._wait(f"measurements of period {p}",
                              lambda: self.counts["mocap"] >= n_mocap and self.counts["imu"] >= n_imu, stop):
                timed_out = not stop.requested
                break
            self._give()
            try:
                self._publish(p + 1, stop)
            except ParameterError as exc:
                self.get_logger().error(f"the estimator lost the vehicle: {exc}")
                return 1
            p += 1
        node_runtime.drain(self, self.pub.values(), 5.0 if stop.requested else node_runtime.DRAIN_TIMEOUT_S)
        self.get_logger().info(f"done: {p} periods estimated")
        return 1 if timed_out else 0


def _no_mocap() -> MocapSamples:
    e = np.zeros(0)
    return MocapSamples(e.astype(int), e, e, np.zeros((0, 3)), np.zeros((0, 3, 3)))


def _no_imu() -> ImuSamples:
    e = np.zeros(0)
    return ImuSamples(e.astype(int), e, np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)))


def main(argv: list[str] | None = None) -> int:
    return node_runtime.run_node(argv, "estimator_node", EstimatorNode, (ScenarioError,))


if __name__ == "__main__":
    sys.exit(main())
