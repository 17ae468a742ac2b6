"""``ros2 run fwuav_sim sim_node`` / ``./fwuav sim``: the flight model as a ROS 2 node.

Wiring only: parameters -> SimSettings and a Scenario, commands -> check_command, the Session
flies each period, and ros_io turns its samples into messages. At every period boundary the node
publishes the state, then (lock-step) waits for the command of that period, flies the period and
publishes every substep in simulation time. Exit status: 0 done or stopped by a signal,
1 diverged, 2 invalid parameters, 3 stopped on a command timeout.
"""
from __future__ import annotations

import sys
import time
from dataclasses import replace
from typing import NamedTuple

import numpy as np
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.serialization import serialize_message

from fwuav_sim import topics
from fwuav_sim.ros import messages as ros_io
from fwuav_sim.ros import runtime as node_runtime
from fwuav_sim.geometry import body_dimensions, local_bodies
from fwuav_sim.ros.runtime import Param
from fwuav_sim.model.params import ParameterError
from fwuav_sim.model.sensors import Sensors, true_specific_force
from fwuav_sim.scenario import (ScenarioError, load_scenario, load_sensors, load_wind, reference_of, with_variant,
                                with_wind)
from fwuav_sim.tracking import reference_rows
from fwuav_sim.session import (RANGES, CommandError, LockStep, Session, Verdict, boundary_samples, check_command,
                               command_slot, contract, settings_from, startup_line)

PARAMS = [
    Param("scenario", "hover_abdomen", "scenario YAML file or shipped name: initial state, hover kinematics, model"),
    Param("reference", "", "the reference hover orbit X_d named on /fwuav/simulator_info; empty: the shipped orbit "
          "whose variant and kinematics the scenario flies, if any"),
    Param("variant", "", "aerodynamic model variant (paper | consistent); empty: the scenario's"),
    Param("wind", "", "the air's velocity: VX,VY,VZ [m/s, NED] or a wind file (path or shipped name, e.g. "
          "wind/gust_head_0.5); empty: the scenario's wind (none: still air); docs/model.md §4.4"),
    Param("substeps_per_period", 100, "integrator steps per flapping period", RANGES["substeps_per_period"]),
    Param("periods", 0, "flapping periods to fly; 0 = until stopped", RANGES["periods"]),
    Param("lockstep", True, "wait at each period boundary for that period's command"),
    Param("real_time_factor", 1.0, "free-running pace, flight s per wall s; 0 = as fast as possible",
          RANGES["real_time_factor"]),
    Param("command_timeout_s", 30.0, "lock-step (or wait_first_command): longest wait for a period's command [s]", RANGES["command_timeout_s"]),
    Param("on_timeout", "hold", "on a command timeout: hold (fly Delta = 0, warn) | stop"),
    Param("wait_for_controller_s", 0.0, "lock-step (or wait_first_command): wait this long at start for a command publisher [s]",
          RANGES["wait_for_controller_s"]),
    Param("delta_bound_rad", 0.5, "largest |Delta| accepted in a command [rad]", RANGES["delta_bound_rad"]),
    Param("n_s", 10, "knot intervals per period in a command (docs/model.md §8)", RANGES["n_s"]),
    Param("sixth_control", "psi_0", "what a command's sixth Delta acts on: psi_0 (the paper) | psi_m (the authors' "
          "code; the MPC's formulation authors); docs/model.md §3.3"),
    Param("delta_rates", "", "whether the joint motion carries the rates of Delta: with | without (the "
          "authors' kinematics; the MPC's delta_rates); empty: the scenario's; docs/model.md §3.3"),
    Param("wait_first_command", False, "free-running: wait (up to command_timeout_s) for the first period's "
          "command, then run free (for mpc_node ahead:=true)"),
    Param("wait_for_subscribers", 0, "before the first period, wait for this many nodes subscribed to the body "
          "state or the boundary state "
          "(e.g. 1 for a recorder)", (0, 1000)),
    Param("startup_timeout_s", 10.0, "longest wait for those subscribers [s]", (0.0, 3600.0)),
    Param("frame_prefix", "auto", "prefix of this vehicle's TF frame names (e.g. uav1/); auto: the node's "
          "namespace (/uav1 -> uav1/, none at the root); docs/ros2.md, Frames"),
    Param("publish_clock", True, "publish /clock (simulation time); false for all but one simulator of a graph"),
    Param("sensors", "", "the sensors on fwuav/mocap/pose and fwuav/imu: flappy (Flappy's figures) or a sensors "
          "YAML file; empty: the scenario's sensors: (none: no sensor topics); docs/sensing.md"),
    Param("sensor_seed", -1, "seed of the sensors' noise; -1: the sensors' own seed:", (-1, 2**31 - 1)),
]
class Track(NamedTuple):
    """What a period flies and is measured against: the base kinematics (None: the scenario's), the
    reference's rows (S, 18) (None: no tracking error), its displacement per period and where its period
    starts (None: period index x displacement, the simulator's own reference)."""

    kinematics: object
    X_ref: np.ndarray | None
    displacement_m: np.ndarray | None
    origin_m: np.ndarray | None


#: The longest wait at a period's start for a command already on its way [s] (free-running).
COMMAND_INTAKE_S = 0.002
NODE_KEYS = ("scenario", "reference", "variant", "wind", "delta_rates", "wait_for_subscribers", "startup_timeout_s",
             "frame_prefix", "publish_clock", "sensors", "sensor_seed")  # resolved here
SENSOR_TOPICS = ("mocap_pose", "imu")
#: the estimator node's topics, and the controller's
NOT_PUBLISHED = ("command", "controller_status", "path", "estimate_boundary_state", "estimate_odometry", "estimate_error")


class SimNode(Node):
    def __init__(self) -> None:
        super().__init__("fwuav_sim")
        values = node_runtime.declare(self, PARAMS)
        self.settings = settings_from({k: v for k, v in values.items() if k not in NODE_KEYS})
        self.wait_subscribers, self.startup_timeout_s = values["wait_for_subscribers"], values["startup_timeout_s"]
        try:
            scenario = load_scenario(values["scenario"])
        except ScenarioError as exc:  # name the parameter too: "scenario: hover.yaml: ..."
            raise ScenarioError(f"scenario: {exc}") from None
        if values["variant"]:
            scenario = with_variant(scenario, values["variant"])
        if values["wind"]:
            scenario = with_wind(scenario, load_wind(values["wind"]))  # its errors start with "wind: "
        self.settings = replace(self.settings, delta_rates=values["delta_rates"] or scenario.delta_rates)
        sensors = load_sensors(values["sensors"]) if values["sensors"] else scenario.sensors  # errors: "sensors: "
        if sensors is not None and values["sensor_seed"] >= 0:
            sensors = replace(sensors, seed=values["sensor_seed"])
        T_s = float(scenario.kinematics.T)
        try:
            self.sensors = None if sensors is None else Sensors(sensors, T_s / self.settings.substeps_per_period, T_s)
        except ParameterError as exc:
            raise ScenarioError(f"sensors: {exc}") from None
        self.pending: list[tuple[float, str, object]] = []  # sensor messages to publish at their time
        self.session = Session(scenario, self.settings)
        self.session.warm_up()
        self.frames = topics.vehicle_frames(values["frame_prefix"], self.get_namespace())
        # the butterfly in its TF frames: the same message every period, serialized once
        self.markers = serialize_message(ros_io.marker_array(local_bodies(scenario.model.params, body_dimensions()),
                                                             self.frames))
        self.mu_m = np.asarray(scenario.model.params.mu_i, dtype=float)  # the appendages' joints [m, body]
        self.pub = {name: self.create_publisher(msg_type, topic, ros_io.QOS[name])
                    for name, (topic, msg_type) in ros_io.TOPICS.items()
                    if name not in NOT_PUBLISHED and (name not in SENSOR_TOPICS or self.sensors is not None)
                    and (name != "clock" or values["publish_clock"]) and (name != "wind" or scenario.wind)}
        topic, msg_type = ros_io.TOPICS["command"]
        self.command_topic = self.resolve_topic_name(topic)
        self.create_subscription(msg_type, topic, self._on_command, ros_io.QOS["command"])
        self.lockstep = LockStep(self.settings, self.command_topic)
        reference = values["reference"] or reference_of(scenario)
        self.contract = contract(self.settings, scenario, values["scenario"], reference)
        self.X_ref, self.displacement_m = self._reference_rows(reference, scenario)
        self.orbits: dict[str, Track] = {}  # a path's orbits, by the name the commands give
        self.references: dict[int, Track | None] = {}  # period -> the orbit its command named
        self.track = Track(None, self.X_ref, self.displacement_m, None)  # what the next boundary is measured against
        self.pub["simulator_info"].publish(ros_io.simulator_info_message(self.contract, 0.0, self.frames.ned))
        self.pub["tf_static"].publish(ros_io.static_transforms(self.frames))
        self.executor_ = SingleThreadedExecutor()
        self.executor_.add_node(self)

    def _reference_rows(self, reference: str, scenario) -> tuple[np.ndarray | None, np.ndarray | None]:
        """X_d at every substep of one period (tracking.reference_rows) of the reference orbit, flown by
        this node's variant, and how far it moves in a period (v T; docs/maneuvers.md); (None, None)
        without a reference (then no tracking error is published)."""
        if not reference:
            return None, None
        try:
            orbit = with_variant(load_scenario(reference), scenario.model.aero.variant)
        except ScenarioError as exc:
            raise ScenarioError(f"reference: {exc}") from None
        return reference_rows(orbit, self.settings.substeps_per_period), orbit.displacement_m

    # -- commands (the decisions are session.LockStep's) --------------------------------------
    def _on_command(self, msg) -> None:
        s = self.session
        period, start_s = command_slot(msg.period_index, s.period_index, s.period_start_s, s.T_s)
        try:
            knots = check_command(msg.period_index, msg.start_time_s, msg.knot_times_s, msg.delta,
                                  period, start_s, s.T_s, self.settings)
            reference = self._reference_of(msg)
        except CommandError as exc:
            self.lockstep.controller_seen = True
            self.get_logger().error(f"command refused: {exc}")
            return
        self.references[msg.period_index] = reference
        self.lockstep.receive(msg.period_index, knots)

    def _reference_of(self, msg) -> "Track | None":
        """The orbit a command names for its period (a path's), loaded once per name: None for the
        simulator's own; CommandError if it does not load, is of another variant or flaps at another
        frequency than the simulator's scenario."""
        if not msg.reference:
            return None
        if msg.reference not in self.orbits:
            try:
                orbit = load_scenario(msg.reference)
            except ScenarioError as exc:
                raise CommandError(f"reference: {exc}") from None
            sc = self.session.scenario
            if orbit.model.aero.variant != sc.model.aero.variant:
                raise CommandError(f"reference {msg.reference}: an orbit of the {orbit.model.aero.variant} variant, the "
                                   f"simulator flies {sc.model.aero.variant}")
            if float(orbit.kinematics.T) != float(sc.kinematics.T):
                raise CommandError(f"reference {msg.reference}: flaps at f = {orbit.kinematics.f:.9g} Hz, the simulator at "
                                   f"{sc.kinematics.f:.9g} Hz (a path's orbits keep the hover orbit's frequency)")
            self.orbits[msg.reference] = Track(orbit.kinematics, reference_rows(orbit, self.settings.substeps_per_period),
                                               orbit.displacement_m, None)
        o = msg.reference_origin
        return self.orbits[msg.reference]._replace(origin_m=np.array([o.x, o.y, o.z]))

    def _messages(self, samples, track: Track) -> ros_io.SampleMessages:
        wind = self.session.scenario.wind
        return ros_io.SampleMessages(samples, self.settings.substeps_per_period, *track[1:], frames=self.frames,
                                     mu_m=self.mu_m, wind_mps=None if wind is None else wind.velocity(samples.t))

    def _command_publishers(self) -> int:
        return self.count_publishers(self.command_topic)

    def _spin_for(self, seconds: float, done=None, stop=None) -> None:
        node_runtime.spin_for(self.executor_, seconds, done, stop)

    def _log(self, verdict: Verdict) -> bool:
        if verdict.level:
            getattr(self.get_logger(), verdict.level)(verdict.message)
        return verdict.go

    def state_subscribers(self) -> int:
        """The nodes subscribed to the body state or the boundary state (a recorder, a controller)."""
        return len({(i.node_namespace, i.node_name) for key in ("body_state", "boundary_state")
                    for i in self.get_subscriptions_info_by_topic(self.pub[key].topic_name)})

    def wait_for_subscribers(self, stop) -> None:
        """Hold the first sample until the wanted subscribers (a recorder, a controller) are matched."""
        if self.wait_subscribers == 0:
            return
        self._spin_for(self.startup_timeout_s, lambda: self.state_subscribers() >= self.wait_subscribers, stop)
        if self.state_subscribers() < self.wait_subscribers:
            names = f"{self.pub['body_state'].topic_name} or {self.pub['boundary_state'].topic_name}"
            self.get_logger().warning(f"only {self.state_subscribers()} of {self.wait_subscribers} subscribers on "
                                      f"{names} after {self.startup_timeout_s:g} s: starting anyway")
        self._spin_for(node_runtime.MATCH_GRACE_S, stop=stop)  # the subscribers match this writer too

    def wait_for_controller(self, stop) -> bool:
        """Lock-step start-up: wait for a command publisher; False if the run must stop."""
        if self.lockstep.waits() and self.settings.wait_for_controller_s > 0:
            self._spin_for(self.settings.wait_for_controller_s, lambda: self._command_publishers() > 0, stop)
        return stop.requested or self._log(self.lockstep.startup(self._command_publishers()))

    def command_for(self, period: int, stop) -> tuple[bool, np.ndarray | None]:
        """(go on?, knots or None for Delta = 0) for the period about to be flown. A command already
        delivered is taken first (COMMAND_INTAKE_S at most): behind its pace the node publishes the
        period's samples without serving callbacks in between, and one spin_once(0) does not always
        take a waiting message."""
        if self._command_publishers() > 0:  # none: no command can be on its way
            self._spin_for(COMMAND_INTAKE_S, lambda: self.lockstep.has(period), stop)
        if self.lockstep.must_wait(period, self._command_publishers()):
            self._spin_for(self.settings.command_timeout_s, lambda: self.lockstep.has(period), stop)
            if stop.requested:
                return True, None
        verdict = self.lockstep.decide(period, self._command_publishers())
        return self._log(verdict), verdict.knots

    # -- publishing --------------------------------------------------------------------------
    def measure(self, samples) -> None:
        """The sensors' samples of a flown period (rows 1..S, and row 0 in the first period), queued for their
        delivery: an IMU sample at its instant, a motion-capture sample its delay later (onboard.Onboard.flown
        measures the same rows)."""
        if self.sensors is None:
            return
        first = 0 if samples.period_index == 0 else 1
        sel = np.arange(first, samples.n_valid)
        if sel.size == 0:
            return
        sc = self.session.scenario
        part = samples.state.index(sel)
        delta = self.session.schedule_of_period(samples.period_index)
        f_b = true_specific_force(sc.model, self.flown_kinematics, samples.t[sel], part, delta, sc.wind)
        mocap, imu = self.sensors.measure(samples.period_index * self.settings.substeps_per_period + sel, part.R,
                                          part.x, part.Omega, f_b)
        c = self.sensors.config
        self.pending += [(t_av, "mocap_pose", ros_io.mocap_message(t, x, R, self.frames.ned))
                         for t, t_av, x, R in zip(mocap.t_s, mocap.available_s, mocap.x_m, mocap.R_wb)]
        self.pending += [(t, "imu", ros_io.imu_message(t, w, f, c.imu.sigma_gyro_radps, c.imu.sigma_accel_mps2,
                                                      self.frames.body)) for t, w, f in zip(imu.t_s, imu.omega_b, imu.f_b)]
        self.pending.sort(key=lambda item: item[0])

    def publish_sensors(self, t_s: float) -> None:
        """Every queued sensor message due at t_s [s] (a substep's time) or before."""
        due = 0
        while due < len(self.pending) and self.pending[due][0] <= t_s + 1e-9 * self.session.T_s:
            _, key, msg = self.pending[due]
            self.pub[key].publish(msg)
            due += 1
        del self.pending[:due]

    def publish_state(self, msgs: ros_io.SampleMessages, row: int, tf: bool = True) -> None:
        """The body's messages of a row (already serialized: SampleMessages); its transform on /tf if ``tf``
        (else publish_joints sends it with the appendages')."""
        rows, pub = msgs.rows, self.pub
        if "clock" in pub:
            pub["clock"].publish(rows["clock"][row])
        body = rows["body_state"][row]
        pub["body_state"].publish(body)
        if row % msgs.S == 0:  # a period boundary (row 0, or row S: the next one): what a controller subscribes to
            pub["boundary_state"].publish(body)
        pub["odometry"].publish(rows["odometry"][row])
        if tf:
            pub["tf"].publish(rows["tf_body"][row])
        if "tracking_error" in rows:
            pub["tracking_error"].publish(rows["tracking_error"][row])
        if "wind" in rows:
            pub["wind"].publish(rows["wind"][row])

    def publish_joints(self, msgs: ros_io.SampleMessages, row: int, with_body: bool = True) -> None:
        """The wings' and abdomen's messages of a row, with the body's transform in the same /tf message
        if ``with_body``."""
        rows, pub = msgs.rows, self.pub
        pub["wing_state"].publish(rows["wing_state"][row])
        pub["diagnostics"].publish(rows["diagnostics"][row])
        pub["tf"].publish(rows["tf" if with_body else "tf_joints"][row])

    def publish_markers(self) -> None:
        """The butterfly's markers, again every period (latched: a late viewer or a bag cut anywhere has them)."""
        self.pub["markers"].publish(self.markers)

    # -- the run -----------------------------------------------------------------------------
    def run(self, stop) -> int:
        S, periods = self.settings.substeps_per_period, self.settings.periods
        pace = self.settings.real_time_factor if not self.settings.lockstep else 0.0
        self.get_logger().info(startup_line(self.settings, self.session.T_s, self.command_topic))
        self.wait_for_subscribers(stop)
        if not self.wait_for_controller(stop):
            return 3
        wall0, t_start, p_start = time.monotonic(), self.session.period_start_s, self.session.period_index
        last = None
        while not stop.requested and (periods == 0 or self.session.period_index < periods):
            p = self.session.period_index
            if pace > 0 and p > p_start:  # the boundary at its time, as every other sample
                self._spin_for(wall0 + (self.session.period_start_s - t_start) / pace - time.monotonic(), stop=stop)
            self.publish_sensors(self.session.period_start_s)  # the last period's end, before its boundary
            self.publish_state(self._messages(boundary_samples(self.session), self.track), 0)
            self.publish_markers()
            go, knots = self.command_for(p, stop)
            if not go:
                return 3
            if p == p_start:
                wall0 = time.monotonic()  # pace from the first period's start (after any wait for its command)
            if stop.requested:
                break
            ref = self.references.pop(p, None)
            if ref is None and knots is None and self.track.origin_m is not None:
                ref = self.track  # on a path without this period's command: its reference flies on (Delta = 0)
            self.flown_kinematics = self.session.scenario.kinematics if ref is None else ref.kinematics
            samples = self.session.fly_period(knots, None if ref is None else ref.kinematics)
            self.measure(samples)
            track = Track(None, self.X_ref, self.displacement_m, None) if ref is None else ref
            msgs = self._messages(samples, track)
            self.track = track if track.origin_m is None else track._replace(origin_m=track.origin_m + track.displacement_m)
            last = (msgs, samples)
            self.publish_joints(msgs, 0, with_body=False)  # the body's transform went with the boundary
            for row in range(1, min(S, samples.n_valid)):
                if pace > 0:
                    self._spin_for(wall0 + (samples.t[row] - t_start) / pace - time.monotonic(), stop=stop)
                self.publish_state(msgs, row, tf=False)
                self.publish_joints(msgs, row)
                self.publish_sensors(samples.t[row])
            if samples.status is not None:
                self.get_logger().error(f"simulation stopped: {samples.status}")
                self._linger(stop)
                return 1
        if last is not None and self.session.period_index == last[1].period_index + 1:
            msgs = last[0]
            self.publish_sensors(self.session.period_start_s)
            self.publish_state(msgs, S, tf=False)  # the final boundary, with the last period's Delta
            self.publish_joints(msgs, S)
        flown, wall = self.session.period_index - p_start, time.monotonic() - wall0
        self.get_logger().info(f"done: {flown} periods, t = {self.session.period_start_s:.6g} s, in {wall:.3f} s wall "
                               f"({flown * self.session.T_s / max(wall, 1e-9):.2f}x real time)"
                               + self.lockstep.held_note())
        self._linger(stop)
        if self.lockstep.never_commanded():  # waited for commands and flew none: not a success
            self.get_logger().error(f"no period flew a command: all {len(self.lockstep.held)} waited for one in vain "
                                    f"and flew Delta = 0 (on_timeout = hold); exiting 3")
            return 3
        return 0

    def _linger(self, stop) -> None:
        """Before exiting: every sample acknowledged by the subscribers (node_runtime.drain; a few seconds at
        most after a stop request), then a last short spin for the latched topics' late joiners."""
        node_runtime.drain(self, self.pub.values(), 5.0 if stop.requested else node_runtime.DRAIN_TIMEOUT_S)
        self._spin_for(0.2, stop=stop)


def main(argv: list[str] | None = None) -> int:
    return node_runtime.run_node(argv, "sim_node", SimNode, (ScenarioError,))


if __name__ == "__main__":
    sys.exit(main())
