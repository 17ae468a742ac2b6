"""Conversions between fwuav messages and the model (both ways), message classes and QoS profiles:
the only translation layer between ROS and the no-ROS core. Names, types and QoS as data: ``topics.py``.
"""
from __future__ import annotations

import importlib

import numpy as np
from builtin_interfaces.msg import Time
from fwuav_msgs.msg import (BodyState, ControllerStatus, Diagnostics, SimulatorInfo, TrackingError,
                            WingKinematicsCommand, WingState)
from geometry_msgs.msg import Point, PoseStamped, Vector3
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as NavPath
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from fwuav_sim import topics
from fwuav_sim.geometry import Butterfly, Ellipsoid
from fwuav_sim.model.lie import quaternion_xyzw
from fwuav_sim.model.state import BodyState as ModelBodyState
from fwuav_sim.topics import BODY_FRAME, INERTIAL_FRAME
from fwuav_sim.tracking import tracking_error

_CLASSES = {"body_state": BodyState, "boundary_state": BodyState, "odometry": Odometry, "wing_state": WingState, "diagnostics": Diagnostics,
            "markers": MarkerArray, "command": WingKinematicsCommand, "controller_status": ControllerStatus,
            "tracking_error": TrackingError, "clock": Clock, "simulator_info": SimulatorInfo, "path": NavPath}
#: key -> (topic name, message class), from topics.TOPICS
TOPICS = {key: (t.name, _CLASSES[key]) for key, t in topics.TOPICS.items()}


def qos_profile(q: topics.Qos) -> QoSProfile:
    """A topics.Qos as an rclpy QoSProfile (keep-last)."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=q.depth,
                      reliability=ReliabilityPolicy.RELIABLE if q.reliable else ReliabilityPolicy.BEST_EFFORT,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL if q.transient_local else DurabilityPolicy.VOLATILE)


QOS = {key: qos_profile(q) for key, q in topics.QOS.items()}


def msg_class(type_name: str):
    """The Python message class of 'pkg/msg/Type'."""
    pkg, _, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


def stamp(t_s: float) -> Time:
    """Simulation time [s] as builtin_interfaces/Time (rounded to the nanosecond)."""
    ns = int(round(t_s * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def body_state_from_message(msg: BodyState) -> ModelBodyState:
    """A fwuav_msgs/BodyState message as the model's BodyState (batch 1); inverse of ``SampleMessages.body_state``."""
    v = lambda a: np.array([[a.x, a.y, a.z]])  # noqa: E731
    R = np.asarray(msg.attitude, dtype=float).reshape(3, 3).T[None]  # column-major in the message
    return ModelBodyState(v(msg.position), R, v(msg.velocity), v(msg.angular_velocity))


def status_message(period_index: int, stamp_s: float, solve_time_s: float, iterations: int, cost: float,
                   cost_at_zero: float, success: bool, message: str) -> ControllerStatus:
    """The controller's report of one period's solve."""
    status = ControllerStatus(period_index=period_index, solve_time_s=float(solve_time_s), iterations=int(iterations),
                              cost=float(cost), cost_at_zero=float(cost_at_zero), success=bool(success), message=message)
    status.header.stamp = stamp(stamp_s)
    return status


def simulator_info_message(contract: dict, stamp_s: float) -> SimulatorInfo:
    """/fwuav/simulator_info from the simulator's contract (session.contract)."""
    msg = SimulatorInfo(header=Header(stamp=stamp(stamp_s), frame_id=INERTIAL_FRAME), **contract)
    return msg


def _v3(a) -> Vector3:
    return Vector3(x=float(a[0]), y=float(a[1]), z=float(a[2]))


def _set3(v: Vector3 | Point, a) -> None:
    v.x, v.y, v.z = a


class SampleMessages:
    """The per-substep messages of one PeriodSamples, built by row.

    One message object per type is filled in place for each row: publish() serializes at once, so
    reuse is safe, and it avoids building every nested default message anew (the hot path of the
    simulator node: five messages per substep). Arrays are turned into lists once per period.
    """

    def __init__(self, samples, substeps_per_period: int, X_ref: np.ndarray | None = None,
                 displacement_m: np.ndarray | None = None, origin_m: np.ndarray | None = None) -> None:
        """X_ref (S, 18): the reference's rows, if any; displacement_m (3,): how far it moves in a period
        (v T of an orbit of mean velocity v; None: hover); origin_m (3,): where its period starts (a path's;
        None: period_index x displacement_m). Row S, the next boundary, is measured against the reference's
        end (origin + displacement)."""
        self.s = samples
        self.S = substeps_per_period
        self.tracking = None  # the rows' tracking errors against X_ref (S, 18), if given
        if X_ref is not None:
            rows = np.arange(len(samples.t))
            disp = np.zeros(3) if displacement_m is None else np.asarray(displacement_m, dtype=float)
            start = samples.period_index * disp if origin_m is None else np.asarray(origin_m, dtype=float)
            origin = start[None] + (rows // substeps_per_period)[:, None] * disp[None] if np.any(start) or np.any(disp) \
                else None
            e = tracking_error(samples.state.to_vector(), rows % substeps_per_period, X_ref, origin)
            self.tracking = [a.tolist() for a in e]
            self._error = TrackingError()
            self._error.header.frame_id = INERTIAL_FRAME
        st, d = samples.state, samples.diagnostics
        self.t = samples.t.tolist()
        self.stamps = [stamp(t) for t in self.t]
        self.x, self.x_dot, self.Omega = st.x.tolist(), st.x_dot.tolist(), st.Omega.tolist()
        self.R_flat = np.swapaxes(st.R, -1, -2).reshape(-1, 9).tolist()  # column-major
        self.v_body = np.einsum("nji,nj->ni", st.R, st.x_dot).tolist()  # R^T x_dot
        self.q = quaternion_xyzw(st.R).tolist()
        self.d = {k: np.asarray(v).tolist() for k, v in d.items()}
        self._clock = Clock()
        self._body = BodyState(substeps_per_period=self.S)
        self._body.header.frame_id = INERTIAL_FRAME
        self._odom = Odometry(child_frame_id=BODY_FRAME)
        self._odom.header.frame_id = INERTIAL_FRAME
        self._wing = WingState()
        self._wing.header.frame_id = BODY_FRAME
        self._diag = Diagnostics()
        self._diag.header.frame_id = BODY_FRAME

    def indices(self, row: int) -> tuple[int, int]:
        """(period_index, substep_index) of a row; row S is substep 0 of the next period."""
        return (self.s.period_index, row) if row < self.S else (self.s.period_index + 1, 0)

    def clock(self, row: int) -> Clock:
        self._clock.clock = self.stamps[row]
        return self._clock

    def body_state(self, row: int) -> BodyState:
        m = self._body
        m.header.stamp, m.time_s = self.stamps[row], self.t[row]
        m.period_index, m.substep_index = self.indices(row)
        _set3(m.position, self.x[row])
        m.attitude = self.R_flat[row]
        _set3(m.velocity, self.x_dot[row])
        _set3(m.angular_velocity, self.Omega[row])
        m.energy = self.d["E"][row]
        return m

    def tracking_error(self, row: int) -> TrackingError | None:
        """The tracking error of a row against the reference (None without one)."""
        if self.tracking is None:
            return None
        m, (pos, att, vel, omega, weighted) = self._error, (a[row] for a in self.tracking)
        m.header.stamp, m.time_s = self.stamps[row], self.t[row]
        m.period_index, m.substep_index = self.indices(row)
        _set3(m.position_error, pos)
        _set3(m.attitude_error, att)
        _set3(m.velocity_error, vel)
        _set3(m.angular_velocity_error, omega)
        m.weighted_error = weighted
        return m

    def odometry(self, row: int) -> Odometry:
        """Pose of the body in I; twist in the body frame (child frame), as nav_msgs specifies."""
        m = self._odom
        m.header.stamp = self.stamps[row]
        _set3(m.pose.pose.position, self.x[row])
        o = m.pose.pose.orientation
        o.x, o.y, o.z, o.w = self.q[row]
        _set3(m.twist.twist.linear, self.v_body[row])
        _set3(m.twist.twist.angular, self.Omega[row])
        return m

    def wing_state(self, row: int) -> WingState:
        m, d = self._wing, self.d
        m.header.stamp, m.time_s = self.stamps[row], self.t[row]
        m.period_index, m.substep_index = self.indices(row)
        m.phi_r, m.theta_r, m.psi_r = d["euler_R"][row]
        m.phi_l, m.theta_l, m.psi_l = d["euler_L"][row]
        m.theta_a = d["theta_A"][row]
        return m

    def diagnostics(self, row: int) -> Diagnostics:
        m, d = self._diag, self.d
        m.header.stamp, m.time_s = self.stamps[row], self.t[row]
        m.period_index, m.substep_index = self.indices(row)
        tau = d["tau"][row]
        _set3(m.torque_right, tau[0:3])
        _set3(m.torque_left, tau[3:6])
        _set3(m.torque_abdomen, tau[6:9])
        m.power_right, m.power_left, m.power_abdomen = d["power"][row]
        _set3(m.aero_force_right, d["F_R"][row])
        _set3(m.aero_force_left, d["F_L"][row])
        _set3(m.aero_moment_right, d["M_R"][row])
        _set3(m.aero_moment_left, d["M_L"][row])
        return m


def path_message(origins_m: np.ndarray, stamp_s: float) -> NavPath:
    """A path's reference track as nav_msgs/Path in the inertial frame: one pose per period, at the point
    where its reference orbit's period starts (origins (N, 3) [m, NED]); identity orientations."""
    out = NavPath()
    out.header.stamp, out.header.frame_id = stamp(stamp_s), INERTIAL_FRAME
    for o in np.asarray(origins_m, dtype=float):
        ps = PoseStamped()
        ps.header = out.header
        ps.pose.position = Point(x=float(o[0]), y=float(o[1]), z=float(o[2]))
        ps.pose.orientation.w = 1.0
        out.poses.append(ps)
    return out


def command_message(period_index: int, start_time_s: float, T_s: float, knots: np.ndarray,
                    horizon_cost: float, stamp_s: float, reference: str = "",
                    reference_origin_m=(0.0, 0.0, 0.0)) -> WingKinematicsCommand:
    """A command for one period from knots (6, n_s+1) [rad] (row-major in the message); ``reference``: the
    orbit the period flies and tracks, its period starting at ``reference_origin_m`` (a path's; "": the
    simulator's own)."""
    n_s = knots.shape[1] - 1
    o = np.asarray(reference_origin_m, dtype=float)
    return WingKinematicsCommand(
        header=Header(stamp=stamp(stamp_s), frame_id=BODY_FRAME), period_index=period_index,
        start_time_s=start_time_s, knot_times_s=(start_time_s + np.arange(n_s + 1) * (T_s / n_s)).tolist(),
        delta=np.asarray(knots, dtype=float).reshape(-1).tolist(), horizon_cost=float(horizon_cost),
        reference=reference, reference_origin=Point(x=float(o[0]), y=float(o[1]), z=float(o[2])))


_COLOURS = {"thorax": (0.25, 0.18, 0.12), "abdomen": (0.35, 0.25, 0.15), "wing": (0.95, 0.5, 0.05)}


def _ellipsoid_marker(e: Ellipsoid, ident: int, ns: str, header: Header) -> Marker:
    m = Marker(header=header, ns=ns, id=ident, type=Marker.SPHERE, action=Marker.ADD)
    m.pose.position = Point(x=float(e.centre_m[0]), y=float(e.centre_m[1]), z=float(e.centre_m[2]))
    q = quaternion_xyzw(e.R)
    m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w = map(float, q)
    m.scale = _v3(e.diameters_m)
    m.color = ColorRGBA(r=_COLOURS[ns][0], g=_COLOURS[ns][1], b=_COLOURS[ns][2], a=1.0)
    return m


def marker_array(b: Butterfly, t_s: float) -> MarkerArray:
    """Thorax and abdomen (ellipsoids) and both wings (triangle lists), in the inertial frame."""
    header = Header(stamp=stamp(t_s), frame_id=INERTIAL_FRAME)
    markers = [_ellipsoid_marker(b.thorax, 0, "thorax", header), _ellipsoid_marker(b.abdomen, 1, "abdomen", header)]
    for ident, tris in ((2, b.wings[0]), (3, b.wings[1])):
        m = Marker(header=header, ns="wing", id=ident, type=Marker.TRIANGLE_LIST, action=Marker.ADD)
        m.pose.orientation.w = 1.0
        m.scale = Vector3(x=1.0, y=1.0, z=1.0)
        m.color = ColorRGBA(r=_COLOURS["wing"][0], g=_COLOURS["wing"][1], b=_COLOURS["wing"][2], a=0.8)
        m.points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in tris.reshape(-1, 3)]
        markers.append(m)
    return MarkerArray(markers=markers)
