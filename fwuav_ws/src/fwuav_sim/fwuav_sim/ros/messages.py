"""Conversions between fwuav messages and the model (both ways), message classes and QoS profiles:
the only translation layer between ROS and the no-ROS core. Names, types and QoS as data: ``topics.py``.
"""
from __future__ import annotations

import importlib
from functools import lru_cache

import numpy as np
from builtin_interfaces.msg import Time
from fwuav_msgs.msg import (BodyState, ControllerStatus, Diagnostics, SimulatorInfo, TrackingError,
                            WingKinematicsCommand, WingState)
from geometry_msgs.msg import Point, PoseStamped, TransformStamped, Vector3, Vector3Stamped
from nav_msgs.msg import Odometry
from nav_msgs.msg import Path as NavPath
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu
from std_msgs.msg import ColorRGBA, Header
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from fwuav_sim import topics
from fwuav_sim.ros import cdr
from fwuav_sim.geometry import Butterfly, Ellipsoid
from fwuav_sim.model.lie import quaternion_xyzw, rotation_from_quaternion
from fwuav_sim.model.state import BodyState as ModelBodyState
from fwuav_sim.topics import BODY_FRAME, INERTIAL_FRAME
from fwuav_sim.tracking import tracking_error

_CLASSES = {"body_state": BodyState, "boundary_state": BodyState, "odometry": Odometry, "wing_state": WingState, "diagnostics": Diagnostics,
            "markers": MarkerArray, "command": WingKinematicsCommand, "controller_status": ControllerStatus,
            "tracking_error": TrackingError, "clock": Clock, "simulator_info": SimulatorInfo, "path": NavPath,
            "tf": TFMessage, "tf_static": TFMessage, "wind": Vector3Stamped, "mocap_pose": PoseStamped, "imu": Imu,
            "estimate_boundary_state": BodyState, "estimate_odometry": Odometry, "estimate_error": TrackingError}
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


def simulator_info_message(contract: dict, stamp_s: float, frame_id: str = INERTIAL_FRAME) -> SimulatorInfo:
    """/fwuav/simulator_info from the simulator's contract (session.contract), in the vehicle's NED frame."""
    msg = SimulatorInfo(header=Header(stamp=stamp(stamp_s), frame_id=frame_id), **contract)
    return msg


def _v3(a) -> Vector3:
    return Vector3(x=float(a[0]), y=float(a[1]), z=float(a[2]))


@lru_cache(maxsize=None)
def _layout(key: str, frame_id: str, child_frame_id: str = "", edges: tuple[tuple[str, str], ...] = ()) -> cdr.Layout:
    """The CDR layout of topic ``key``'s message with its frame ids (tf: one transform per (parent, child) edge)."""
    if key == "tf":
        constants = {"transforms": len(edges)}
        for i, (parent, child) in enumerate(edges):
            constants.update({f"transforms[{i}].header.frame_id": parent, f"transforms[{i}].child_frame_id": child})
        return cdr.layout(TFMessage, constants)
    constants = {} if key == "clock" else {"header.frame_id": frame_id}
    if key == "odometry":
        constants["child_frame_id"] = child_frame_id
    return cdr.layout(_CLASSES[key], constants)


def _vec(table: np.ndarray, field: str, a: np.ndarray, names: str = "xyz") -> None:
    """Columns field.x, field.y, field.z (or ``names``) of a table from the columns of ``a`` (n, len(names))."""
    for k, c in enumerate(names):
        table[f"{field}.{c}" if field else c] = a[:, k]


def _stamp(table: np.ndarray, field: str, t_s: np.ndarray) -> None:
    table[f"{field}.sec"], table[f"{field}.nanosec"] = cdr.stamp_columns(t_s)


class SampleMessages:
    """The per-substep messages of one PeriodSamples, every row of every topic serialized at once
    (ros/cdr.py): ``rows[key][row]`` is the CDR of topic ``key``'s message at that row, ready for
    ``Publisher.publish``. Keys: clock, body_state, odometry, tf_body (the body's transform), and with
    the full diagnostics of a flown period wing_state, diagnostics, tf_joints (the appendages' transforms)
    and tf (the body's and the appendages' in one /tf message: one message a substep), and
    tracking_error with a reference. Row S (the next boundary) is substep 0 of the next period.
    """

    def __init__(self, samples, substeps_per_period: int, X_ref: np.ndarray | None = None,
                 displacement_m: np.ndarray | None = None, origin_m: np.ndarray | None = None,
                 frames: topics.Frames = topics.frames(), mu_m: np.ndarray | None = None,
                 wind_mps: np.ndarray | None = None) -> None:
        """X_ref (S, 18): the reference's rows, if any; displacement_m (3,): how far it moves in a period
        (v T of an orbit of mean velocity v; None: hover); origin_m (3,): where its period starts (a path's;
        None: period_index x displacement_m). Row S, the next boundary, is measured against the reference's
        end (origin + displacement). frames: the vehicle's TF frames; mu_m (3, 3): the joints mu_R, mu_L,
        mu_A in the body frame [m] (the appendages' frame origins; needed for tf_joints); wind_mps (n, 3): the
        air's velocity at each row [m/s, NED] (the wind topic; None: still air, no wind messages)."""
        self.s, self.S = samples, substeps_per_period
        st, d = samples.state, samples.diagnostics
        t = np.asarray(samples.t, dtype=float)
        n = len(t)
        rows = np.arange(n)
        period = np.where(rows < self.S, samples.period_index, samples.period_index + 1)
        substep = np.where(rows < self.S, rows, 0)
        self.rows: dict[str, list[bytes]] = {}

        def table(key: str, frame_id: str = frames.ned, **kw) -> np.ndarray:  # kw: _layout's
            tab = cdr.rows(_layout(key, frame_id, **kw), n)
            if key != "clock" and key != "tf":
                _stamp(tab, "header.stamp", t)
            if "time_s" in tab.dtype.names:
                tab["time_s"], tab["period_index"], tab["substep_index"] = t, period, substep
            return tab

        clock = table("clock")
        _stamp(clock, "clock", t)
        self.rows["clock"] = cdr.messages(clock)

        body = table("body_state")
        body["substeps_per_period"] = self.S
        _vec(body, "position", st.x)
        body["attitude"] = np.swapaxes(st.R, -1, -2).reshape(n, 9)  # column-major
        _vec(body, "velocity", st.x_dot)
        _vec(body, "angular_velocity", st.Omega)
        body["energy"] = d["E"]
        self.rows["body_state"] = cdr.messages(body)

        q = quaternion_xyzw(st.R)
        odom = table("odometry", child_frame_id=frames.body)  # pose in I, twist in the body frame (nav_msgs)
        _vec(odom, "pose.pose.position", st.x)
        _vec(odom, "pose.pose.orientation", q, "xyzw")
        _vec(odom, "twist.twist.linear", np.einsum("nji,nj->ni", st.R, st.x_dot))  # R^T x_dot
        _vec(odom, "twist.twist.angular", st.Omega)
        self.rows["odometry"] = cdr.messages(odom)

        if wind_mps is not None:
            wind = table("wind")
            _vec(wind, "vector", np.asarray(wind_mps, dtype=float))
            self.rows["wind"] = cdr.messages(wind)

        body_edge = ((frames.ned, frames.body),)
        tf = table("tf", edges=body_edge)
        self._body_transform(tf, 0, t, st.x, q)
        self.rows["tf_body"] = cdr.messages(tf)

        if X_ref is not None:
            disp = np.zeros(3) if displacement_m is None else np.asarray(displacement_m, dtype=float)
            start = samples.period_index * disp if origin_m is None else np.asarray(origin_m, dtype=float)
            origin = start[None] + (rows // self.S)[:, None] * disp[None] if np.any(start) or np.any(disp) else None
            pos, att, vel, omega, weighted = tracking_error(st.to_vector(), rows % self.S, X_ref, origin)
            err = table("tracking_error")
            for field, a in (("position_error", pos), ("attitude_error", att), ("velocity_error", vel),
                             ("angular_velocity_error", omega)):
                _vec(err, field, a)
            err["weighted_error"] = weighted
            self.rows["tracking_error"] = cdr.messages(err)

        if "euler_R" not in d:  # a boundary's samples: the state and energy only
            return
        wing = table("wing_state", frame_id=frames.body)
        _vec(wing, "", d["euler_R"], ("phi_r", "theta_r", "psi_r"))
        _vec(wing, "", d["euler_L"], ("phi_l", "theta_l", "psi_l"))
        wing["theta_a"] = d["theta_A"]
        self.rows["wing_state"] = cdr.messages(wing)

        diag = table("diagnostics", frame_id=frames.body)
        tau = np.asarray(d["tau"])
        for k, field in enumerate(("torque_right", "torque_left", "torque_abdomen")):
            _vec(diag, field, tau[:, 3 * k:3 * k + 3])
        _vec(diag, "", d["power"], ("power_right", "power_left", "power_abdomen"))
        for field, key in (("aero_force_right", "F_R"), ("aero_force_left", "F_L"), ("aero_moment_right", "M_R"),
                           ("aero_moment_left", "M_L")):
            _vec(diag, field, d[key])
        self.rows["diagnostics"] = cdr.messages(diag)

        if mu_m is not None:  # the appendages' transforms alone (row 0: after the boundary's body) and with the body's
            joint_edges = tuple((frames.body, c) for c in (frames.wing_right, frames.wing_left, frames.abdomen))
            Q = np.asarray(d["Q"])
            for key, edges in (("tf_joints", joint_edges), ("tf", body_edge + joint_edges)):
                tab = table("tf", edges=edges)
                first = len(edges) - 3
                if first:
                    self._body_transform(tab, 0, t, st.x, q)
                for i in range(3):
                    f = f"transforms[{first + i}]"
                    _stamp(tab, f"{f}.header.stamp", t)
                    _vec(tab, f"{f}.transform.translation", np.broadcast_to(mu_m[i], (n, 3)))
                    _vec(tab, f"{f}.transform.rotation", quaternion_xyzw(Q[:, i]), "xyzw")
                self.rows[key] = cdr.messages(tab)

    @staticmethod
    def _body_transform(tab: np.ndarray, i: int, t: np.ndarray, x_m: np.ndarray, q_xyzw: np.ndarray) -> None:
        """Transform i of a tf table: the body in the NED frame (position x [m], attitude R as a quaternion)."""
        f = f"transforms[{i}]"
        _stamp(tab, f"{f}.header.stamp", t)
        _vec(tab, f"{f}.transform.translation", x_m)
        _vec(tab, f"{f}.transform.rotation", q_xyzw, "xyzw")


def static_transforms(frames: topics.Frames, stamp_s: float = 0.0) -> TFMessage:
    """/tf_static of one vehicle: world -> odom (identity: the simulator's odometry is exact), odom (ENU)
    -> the NED inertial frame, and the FRD body -> base_link (FLU), REP 103/105."""
    ned_in_enu = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # x_enu = R x_ned
    flu_in_frd = np.diag([1.0, -1.0, -1.0])  # x_frd = R x_flu
    out = TFMessage()
    for parent, child, R in ((frames.world, frames.odom, np.eye(3)), (frames.odom, frames.ned, ned_in_enu),
                             (frames.body, frames.base_link, flu_in_frd)):
        ts = TransformStamped(header=Header(stamp=stamp(stamp_s), frame_id=parent), child_frame_id=child)
        r = ts.transform.rotation
        r.x, r.y, r.z, r.w = (float(v) for v in quaternion_xyzw(R[None])[0])
        out.transforms.append(ts)
    return out


def path_message(origins_m: np.ndarray, stamp_s: float, frame_id: str = INERTIAL_FRAME) -> NavPath:
    """A path's reference track as nav_msgs/Path in the vehicle's inertial frame ``frame_id`` (its frame
    prefix: topics.Frames.ned): one pose per period, at the point where its reference orbit's period starts
    (origins (N, 3) [m, NED]); identity orientations."""
    out = NavPath()
    out.header.stamp, out.header.frame_id = stamp(stamp_s), frame_id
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
    m = Marker(header=header, ns=ns, id=ident, type=Marker.SPHERE, action=Marker.ADD, frame_locked=True)
    m.pose.position = Point(x=float(e.centre_m[0]), y=float(e.centre_m[1]), z=float(e.centre_m[2]))
    q = quaternion_xyzw(e.R)
    m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w = map(float, q)
    m.scale = _v3(e.diameters_m)
    m.color = ColorRGBA(r=_COLOURS[ns][0], g=_COLOURS[ns][1], b=_COLOURS[ns][2], a=1.0)
    return m


def marker_array(local: Butterfly, frames: topics.Frames) -> MarkerArray:
    """Thorax and abdomen (ellipsoids) and both wings (triangle lists), each in its own TF frame
    (geometry.local_bodies: the body, the abdomen's, each wing's), frame-locked with stamp 0: RViz and
    Foxglove place them by the latest /tf (the simulator publishes it every substep), so the butterfly
    flaps in a viewer, and the message never changes (the simulator serializes it once)."""
    def header(frame_id: str) -> Header:
        return Header(frame_id=frame_id)  # stamp 0: the latest transform (REP 105 viewers' convention)

    markers = [_ellipsoid_marker(local.thorax, 0, "thorax", header(frames.body)),
               _ellipsoid_marker(local.abdomen, 1, "abdomen", header(frames.abdomen))]
    for ident, tris, frame_id in ((2, local.wings[0], frames.wing_right), (3, local.wings[1], frames.wing_left)):
        m = Marker(header=header(frame_id), ns="wing", id=ident, type=Marker.TRIANGLE_LIST, action=Marker.ADD,
                   frame_locked=True)
        m.pose.orientation.w = 1.0
        m.scale = Vector3(x=1.0, y=1.0, z=1.0)
        m.color = ColorRGBA(r=_COLOURS["wing"][0], g=_COLOURS["wing"][1], b=_COLOURS["wing"][2], a=0.8)
        m.points = [Point(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in tris.reshape(-1, 3)]
        markers.append(m)
    return MarkerArray(markers=markers)


# -- sensors and the estimate (docs/sensing.md) ---------------------------------------------------------------

def _xyz(v) -> np.ndarray:
    return np.array([v.x, v.y, v.z], dtype=float)


def mocap_message(t_s: float, x_m: np.ndarray, R_wb: np.ndarray, frame_id: str) -> PoseStamped:
    """A motion-capture sample: the body's pose in the NED frame ``frame_id``, stamped at the instant measured."""
    msg = PoseStamped(header=Header(stamp=stamp(t_s), frame_id=frame_id))
    msg.pose.position = Point(x=float(x_m[0]), y=float(x_m[1]), z=float(x_m[2]))
    q = quaternion_xyzw(R_wb)
    msg.pose.orientation.x, msg.pose.orientation.y, msg.pose.orientation.z, msg.pose.orientation.w = map(float, q)
    return msg


def mocap_from_message(msg: PoseStamped) -> tuple[float, np.ndarray, np.ndarray]:
    """(t [s], x (3,) [m], R_wb (3, 3)) of a motion-capture sample."""
    o = msg.pose.orientation
    t = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
    return t, _xyz(msg.pose.position), rotation_from_quaternion(np.array([o.x, o.y, o.z, o.w]))


def imu_message(t_s: float, omega_b: np.ndarray, f_b: np.ndarray, sigma_gyro_radps: float, sigma_accel_mps2: float,
                frame_id: str) -> Imu:
    """An IMU sample in the body frame ``frame_id`` (FRD): rate [rad/s], specific force [m/s^2], with their white
    noise as covariance; no orientation (orientation_covariance[0] = -1, as sensor_msgs/Imu says)."""
    msg = Imu(header=Header(stamp=stamp(t_s), frame_id=frame_id))
    msg.angular_velocity = _v3(omega_b)
    msg.linear_acceleration = _v3(f_b)
    msg.orientation_covariance[0] = -1.0
    msg.angular_velocity_covariance = (np.eye(3) * sigma_gyro_radps ** 2).reshape(-1).tolist()
    msg.linear_acceleration_covariance = (np.eye(3) * sigma_accel_mps2 ** 2).reshape(-1).tolist()
    return msg


def imu_from_message(msg: Imu) -> tuple[float, np.ndarray, np.ndarray]:
    """(t [s], omega_b (3,) [rad/s], f_b (3,) [m/s^2]) of an IMU sample."""
    t = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
    return t, _xyz(msg.angular_velocity), _xyz(msg.linear_acceleration)


def body_state_message(t_s: float, state: ModelBodyState, period: int, S: int, frame_id: str) -> BodyState:
    """A fwuav_msgs/BodyState of a boundary state (batch 1) at t_s (what the estimator publishes)."""
    msg = BodyState(header=Header(stamp=stamp(t_s), frame_id=frame_id), time_s=float(t_s), period_index=int(period),
                    substep_index=0, substeps_per_period=int(S))
    msg.position, msg.velocity, msg.angular_velocity = _v3(state.x[0]), _v3(state.x_dot[0]), _v3(state.Omega[0])
    msg.attitude = np.asarray(state.R[0], dtype=float).T.reshape(-1).tolist()  # column-major
    msg.energy = float("nan")  # not estimated
    return msg


def estimate_odometry_message(t_s: float, state: ModelBodyState, P: np.ndarray, frame_id: str,
                              child_frame_id: str) -> Odometry:
    """nav_msgs/Odometry of an estimate: pose in the NED frame, twist in the body frame (as the simulator's
    odometry), covariances from the estimator's P (error state x, theta, x_dot, Omega: the twist's linear part
    is x_dot's covariance rotated into the body frame)."""
    msg = Odometry(header=Header(stamp=stamp(t_s), frame_id=frame_id), child_frame_id=child_frame_id)
    R = state.R[0]
    msg.pose.pose.position = Point(x=float(state.x[0, 0]), y=float(state.x[0, 1]), z=float(state.x[0, 2]))
    q = quaternion_xyzw(R)
    o = msg.pose.pose.orientation
    o.x, o.y, o.z, o.w = map(float, q)
    msg.twist.twist.linear = _v3(R.T @ state.x_dot[0])
    msg.twist.twist.angular = _v3(state.Omega[0])
    pose = np.zeros((6, 6))
    pose[:3, :3], pose[3:, 3:], pose[:3, 3:], pose[3:, :3] = P[0:3, 0:3], P[3:6, 3:6], P[0:3, 3:6], P[3:6, 0:3]
    twist = np.zeros((6, 6))
    twist[:3, :3] = R.T @ P[6:9, 6:9] @ R
    twist[3:, 3:] = P[9:12, 9:12]
    msg.pose.covariance = pose.reshape(-1).tolist()
    msg.twist.covariance = twist.reshape(-1).tolist()
    return msg


def estimate_error_message(t_s: float, period: int, estimate: ModelBodyState, truth: ModelBodyState,
                           frame_id: str) -> TrackingError:
    """The estimate's error against the truth at a boundary, as a TrackingError: x^ - x, log(R^T R^) (the
    estimate's attitude in the true body frame), x_dot^ - x_dot, Omega^ - Omega, ||W_x o (X^ - X)||."""
    from fwuav_sim.estimation.ekf import ominus
    from fwuav_sim.tracking import W_X

    e = ominus(estimate, truth)[0]
    weighted = float(np.linalg.norm(W_X * (estimate.to_vector()[0] - truth.to_vector()[0])))
    return TrackingError(header=Header(stamp=stamp(t_s), frame_id=frame_id), time_s=float(t_s),
                         period_index=int(period), substep_index=0, position_error=_v3(e[0:3]),
                         attitude_error=_v3(e[3:6]), velocity_error=_v3(e[6:9]), angular_velocity_error=_v3(e[9:12]),
                         weighted_error=weighted)
