"""Topic names, message types, frames and QoS of the fwuav nodes, as plain data (no ROS).

The ROS adapters (``ros/messages.py``) turn these into message classes and ``QoSProfile``s; the
no-ROS readers of a bag (figures, demo summary, benchmarks, Foxglove layout) use the names from here.

QoS (see docs/nodes.md, "Topics and QoS"):
- state streams (body state, boundary state, odometry, wing state, diagnostics, tracking error, wind, /clock):
  reliable, volatile, keep-last 1000 (ten periods of substeps), so a recorder that falls briefly behind
  loses nothing. The boundary state is the body state at each period boundary only (substep 0), what a
  controller needs: one message per period instead of every substep (docs/nodes.md);
- command, controller status, markers, simulator info: reliable, transient-local, keep-last 1 (command,
  status and markers: 8), so no command is lost in the exchange (a controller ahead sends up to
  N + 1 at once) and a late joiner receives the last ones (a controller started after the simulator
  still gets its contract). A command publisher must be reliable and transient local: a volatile one
  never delivers to the simulator's reader.
"""
from __future__ import annotations

from typing import NamedTuple


class Topic(NamedTuple):
    name: str  #: as the nodes publish it: relative, so a namespace (``__ns:=``) moves it
    type_name: str  #: 'pkg/msg/Type'


class Qos(NamedTuple):
    reliable: bool
    transient_local: bool
    depth: int  #: keep-last depth


TOPICS: dict[str, Topic] = {
    "body_state": Topic("fwuav/body_state", "fwuav_msgs/msg/BodyState"),
    "boundary_state": Topic("fwuav/boundary_state", "fwuav_msgs/msg/BodyState"),
    "odometry": Topic("fwuav/odometry", "nav_msgs/msg/Odometry"),
    "wing_state": Topic("fwuav/wing_state", "fwuav_msgs/msg/WingState"),
    "diagnostics": Topic("fwuav/diagnostics", "fwuav_msgs/msg/Diagnostics"),
    "markers": Topic("fwuav/markers", "visualization_msgs/msg/MarkerArray"),
    "command": Topic("fwuav/command", "fwuav_msgs/msg/WingKinematicsCommand"),
    "controller_status": Topic("fwuav/controller_status", "fwuav_msgs/msg/ControllerStatus"),
    "tracking_error": Topic("fwuav/tracking_error", "fwuav_msgs/msg/TrackingError"),
    "clock": Topic("/clock", "rosgraph_msgs/msg/Clock"),
    "simulator_info": Topic("fwuav/simulator_info", "fwuav_msgs/msg/SimulatorInfo"),
    "path": Topic("fwuav/path", "nav_msgs/msg/Path"),  # a path's reference track (the controller node's plan)
    "tf": Topic("/tf", "tf2_msgs/msg/TFMessage"),  # every vehicle's moving frames (Frames)
    "tf_static": Topic("/tf_static", "tf2_msgs/msg/TFMessage"),  # and its fixed ones
    "wind": Topic("fwuav/wind", "geometry_msgs/msg/Vector3Stamped"),  # the air's velocity [m/s, NED], in wind only
    # the sensors (docs/sensing.md), with sensors on: the motion capture's pose, stamped at the instant it
    # measures and published its delay later; the IMU's rate and specific force in the body frame
    "mocap_pose": Topic("fwuav/mocap/pose", "geometry_msgs/msg/PoseStamped"),
    "imu": Topic("fwuav/imu", "sensor_msgs/msg/Imu"),
    # the estimator node's: the estimated state at every period boundary (what a controller remapped onto it
    # flies on) and as odometry with its covariance
    "estimate_boundary_state": Topic("fwuav/estimate/boundary_state", "fwuav_msgs/msg/BodyState"),
    "estimate_odometry": Topic("fwuav/estimate/odometry", "nav_msgs/msg/Odometry"),
    # and, for evaluation, the estimate's error against the simulator's true boundary state
    "estimate_error": Topic("fwuav/estimate/error", "fwuav_msgs/msg/TrackingError"),
}
#: The controller node's service for a new path (fwuav_msgs/srv/SetPath, docs/maneuvers.md).
SET_PATH_SERVICE = "fwuav/set_path"
INERTIAL_FRAME = "fwuav_ned"  #: north-east-down inertial frame I
BODY_FRAME = "fwuav_body"  #: the paper's body frame b: forward, right, down (FRD)
#: /tf and /tf_static (tf2_msgs/msg/TFMessage): absolute, one tree for every vehicle; a vehicle's frames
#: carry its frame prefix (docs/ros2.md, "Frames").
WORLD_FRAME = "world"  #: ENU (REP 103), shared by every vehicle: RViz's and Foxglove's fixed frame


class Frames(NamedTuple):
    """The TF frames of one vehicle (REP 103/105): ``odom`` (ENU, child of the world; the simulator's
    odometry is exact, so odom = world), the paper's NED inertial frame under it, the FRD body, the FLU
    ``base_link`` and the three appendages (their frames of Q_R, Q_L, Q_A at the joints mu_i)."""

    world: str
    odom: str
    ned: str
    body: str
    base_link: str
    wing_right: str
    wing_left: str
    abdomen: str


def frames(prefix: str = "") -> Frames:
    """The frames of a vehicle whose frame names start with ``prefix`` (e.g. 'uav1/'); the world is shared."""
    return Frames(WORLD_FRAME, *(prefix + n for n in ("odom", INERTIAL_FRAME, BODY_FRAME, "base_link", "wing_right",
                                                      "wing_left", "abdomen")))


def vehicle_frames(frame_prefix_param: str, namespace: str) -> Frames:
    """The frames of the vehicle of a node: its ``frame_prefix`` parameter, or with 'auto' the prefix of its
    namespace (frame_prefix)."""
    return frames(frame_prefix(namespace) if frame_prefix_param == "auto" else frame_prefix_param)


def frame_prefix(namespace: str) -> str:
    """A node namespace's frame prefix: '/uav1' -> 'uav1/', '/' -> '' (as robot_state_publisher's
    frame_prefix is set per robot)."""
    ns = namespace.strip("/")
    return f"{ns}/" if ns else ""

STREAM_QOS = Qos(reliable=True, transient_local=False, depth=1000)
LATCHED_QOS = Qos(reliable=True, transient_local=True, depth=1)
#: Commands and statuses: latched too, but a controller answering ahead publishes up to this many at once
#: (one boundary's answers: periods 0 .. N at the first one), and a reader keeping the last only would
#: lose all but one of them.
COMMAND_QOS = Qos(reliable=True, transient_local=True, depth=8)
LATCHED = ("markers", "command", "controller_status", "simulator_info", "path")
QOS: dict[str, Qos] = {key: (LATCHED_QOS if key in LATCHED else STREAM_QOS) for key in TOPICS}
QOS.update(command=COMMAND_QOS, controller_status=COMMAND_QOS,
           tf=STREAM_QOS,  # tf2_ros' broadcaster keeps 100; 1000 as the other streams, so a recorder that
           # falls a period behind loses none (measured: 1 of 1011 lost at 100, under load)
           tf_static=Qos(reliable=True, transient_local=True, depth=1),  # as its StaticTransformBroadcaster
           # latched, but a reliable keep-last-1 writer drops a sample not yet acknowledged when the next one
           # is written: a recorder a period behind lost one of 10 markers in 2 of 14 fast open-loop bags.
           # The message is the same every period, so a late joiner's 8 copies are one butterfly.
           markers=Qos(reliable=True, transient_local=True, depth=8))
#: The simulator's streams of one message per substep (the boundary state: per period), each stamped with
#: its substep's simulation time (header.stamp, the /clock published just before it): the recorder logs
#: them at that time at the latest (record_node, "log time").
SUBSTEP_STREAMS = ("body_state", "boundary_state", "odometry", "wing_state", "diagnostics", "tracking_error", "wind",
                   "imu")
#: What the recorder records by default: every topic under these prefixes.
RECORD_PREFIXES = ["fwuav/", "/clock", "/tf", "/tf_static"]


def topic(key: str) -> str:
    """The fully qualified name of topic ``key`` in the root namespace, as a bag records it
    (e.g. ``topic("body_state")`` = '/fwuav/body_state')."""
    name = TOPICS[key].name
    return name if name.startswith("/") else "/" + name
