"""Topic names, QoS profiles and message conversions of the fwuav nodes (the only ROS-aware
translation layer; the model and the session stay free of ROS).

QoS (see README "Topics and QoS"):
- state streams (body state, odometry, wing state, diagnostics, /clock): reliable, volatile,
  keep-last 1000 (ten periods of substeps), so a recorder that falls briefly behind loses nothing;
- command, controller status, markers: reliable, transient-local, keep-last 1, so no command is
  lost in the lock-step exchange (one command in flight per period) and a late joiner receives
  the last one.
"""
from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time
from fwuav_msgs.msg import BodyState, ControllerStatus, Diagnostics, WingKinematicsCommand, WingState
from geometry_msgs.msg import Point, Vector3
from nav_msgs.msg import Odometry
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from .geometry import Butterfly, Ellipsoid
from .model.lie import quaternion_xyzw

TOPICS = {
    "body_state": ("fwuav/body_state", BodyState),
    "odometry": ("fwuav/odometry", Odometry),
    "wing_state": ("fwuav/wing_state", WingState),
    "diagnostics": ("fwuav/diagnostics", Diagnostics),
    "markers": ("fwuav/markers", MarkerArray),
    "command": ("fwuav/command", WingKinematicsCommand),
    "controller_status": ("fwuav/controller_status", ControllerStatus),
    "clock": ("/clock", Clock),
}
INERTIAL_FRAME = "fwuav_ned"  #: north-east-down inertial frame I
BODY_FRAME = "fwuav_body"

STREAM_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                        durability=DurabilityPolicy.VOLATILE)
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
QOS = {name: (LATCHED_QOS if name in ("markers", "command", "controller_status") else STREAM_QOS)
       for name in TOPICS}


def stamp(t_s: float) -> Time:
    """Simulation time [s] as builtin_interfaces/Time (rounded to the nanosecond)."""
    ns = int(round(t_s * 1e9))
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def _v3(a) -> Vector3:
    return Vector3(x=float(a[0]), y=float(a[1]), z=float(a[2]))


class SampleMessages:
    """Builds the per-substep messages of one PeriodSamples row; ``row`` indexes its rows."""

    def __init__(self, samples, substeps_per_period: int) -> None:
        self.s = samples
        self.S = substeps_per_period
        self.R_flat = np.swapaxes(samples.state.R, -1, -2).reshape(-1, 9)  # column-major
        self.v_body = np.einsum("nji,nj->ni", samples.state.R, samples.state.x_dot)  # R^T x_dot
        self.q = quaternion_xyzw(samples.state.R)

    def indices(self, row: int) -> tuple[int, int]:
        """(period_index, substep_index) of a row; row S is substep 0 of the next period."""
        return (self.s.period_index, row) if row < self.S else (self.s.period_index + 1, 0)

    def header(self, row: int, frame: str) -> Header:
        return Header(stamp=stamp(float(self.s.t[row])), frame_id=frame)

    def clock(self, row: int) -> Clock:
        return Clock(clock=stamp(float(self.s.t[row])))

    def body_state(self, row: int) -> BodyState:
        st, (p, k) = self.s.state, self.indices(row)
        return BodyState(header=self.header(row, INERTIAL_FRAME), time_s=float(self.s.t[row]), period_index=p,
                         substep_index=k, substeps_per_period=self.S, position=_v3(st.x[row]),
                         attitude=self.R_flat[row].tolist(), velocity=_v3(st.x_dot[row]),
                         angular_velocity=_v3(st.Omega[row]), energy=float(self.s.diagnostics["E"][row]))

    def odometry(self, row: int) -> Odometry:
        """Pose of the body in I; twist in the body frame (child frame), as nav_msgs specifies."""
        st = self.s.state
        msg = Odometry(header=self.header(row, INERTIAL_FRAME), child_frame_id=BODY_FRAME)
        msg.pose.pose.position = Point(x=float(st.x[row, 0]), y=float(st.x[row, 1]), z=float(st.x[row, 2]))
        q = self.q[row]
        msg.pose.pose.orientation.x, msg.pose.pose.orientation.y = float(q[0]), float(q[1])
        msg.pose.pose.orientation.z, msg.pose.pose.orientation.w = float(q[2]), float(q[3])
        msg.twist.twist.linear = _v3(self.v_body[row])
        msg.twist.twist.angular = _v3(st.Omega[row])
        return msg

    def wing_state(self, row: int) -> WingState:
        d, (p, k) = self.s.diagnostics, self.indices(row)
        eR, eL = d["euler_R"][row], d["euler_L"][row]
        return WingState(header=self.header(row, BODY_FRAME), time_s=float(self.s.t[row]), period_index=p,
                         substep_index=k, phi_r=float(eR[0]), theta_r=float(eR[1]), psi_r=float(eR[2]),
                         phi_l=float(eL[0]), theta_l=float(eL[1]), psi_l=float(eL[2]),
                         theta_a=float(d["theta_A"][row]))

    def diagnostics(self, row: int) -> Diagnostics:
        d, (p, k) = self.s.diagnostics, self.indices(row)
        tau, power = d["tau"][row], d["power"][row]
        return Diagnostics(header=self.header(row, BODY_FRAME), time_s=float(self.s.t[row]), period_index=p,
                           substep_index=k, torque_right=_v3(tau[0:3]), torque_left=_v3(tau[3:6]),
                           torque_abdomen=_v3(tau[6:9]), power_right=float(power[0]),
                           power_left=float(power[1]), power_abdomen=float(power[2]),
                           aero_force_right=_v3(d["F_R"][row]), aero_force_left=_v3(d["F_L"][row]),
                           aero_moment_right=_v3(d["M_R"][row]), aero_moment_left=_v3(d["M_L"][row]))


def command_message(period_index: int, start_time_s: float, T_s: float, knots: np.ndarray,
                    horizon_cost: float, stamp_s: float) -> WingKinematicsCommand:
    """A command for one period from knots (6, n_s+1) [rad] (row-major in the message)."""
    n_s = knots.shape[1] - 1
    return WingKinematicsCommand(
        header=Header(stamp=stamp(stamp_s), frame_id=BODY_FRAME), period_index=period_index,
        start_time_s=start_time_s, knot_times_s=(start_time_s + np.arange(n_s + 1) * (T_s / n_s)).tolist(),
        delta=np.asarray(knots, dtype=float).reshape(-1).tolist(), horizon_cost=float(horizon_cost))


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
