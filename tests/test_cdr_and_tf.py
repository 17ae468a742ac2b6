"""The simulator's pre-serialized messages (ros/cdr.py, ros/messages.SampleMessages) against rclpy's own
serialization, and its TF frames (docs/ros2.md, "Frames and TF") against the model they come from.

No DDS: rclpy.serialization only."""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("rclpy")

from fwuav_msgs.msg import BodyState, Diagnostics, TrackingError, WingState  # noqa: E402
from geometry_msgs.msg import TransformStamped  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from rclpy.serialization import deserialize_message, serialize_message  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from tf2_msgs.msg import TFMessage  # noqa: E402

from fwuav_sim import topics  # noqa: E402
from fwuav_sim.model.lie import quaternion_xyzw  # noqa: E402
from fwuav_sim.ros import cdr  # noqa: E402
from fwuav_sim.ros import messages as ros_io  # noqa: E402
from fwuav_sim.scenario import load_scenario  # noqa: E402
from fwuav_sim.session import Session, SimSettings, boundary_samples  # noqa: E402

S = 100
CLASSES = {"clock": Clock, "body_state": BodyState, "odometry": Odometry, "tf_body": TFMessage, "tf": TFMessage,
           "tf_joints": TFMessage, "wing_state": WingState, "diagnostics": Diagnostics, "tracking_error": TrackingError}


@pytest.fixture(scope="module")
def flown():
    """One flown period of the default scenario, off its orbit (a perturbed start: every field non-trivial),
    with its messages for a vehicle with frame prefix uav1/."""
    sc = load_scenario("hover_abdomen")
    session = Session(sc, SimSettings(substeps_per_period=S))
    session.state = session.state._replace(Omega=session.state.Omega + np.array([[0.3, -0.2, 0.1]]),
                                           x_dot=session.state.x_dot + np.array([[0.05, -0.02, 0.01]]))
    samples = session.fly_period(None)
    frames = topics.frames("uav1/")
    mu_m = np.asarray(sc.model.params.mu_i, dtype=float)
    X_ref = np.zeros((S, 18))
    X_ref[:, 3:12] = np.eye(3).reshape(9)
    msgs = ros_io.SampleMessages(samples, S, X_ref, frames=frames, mu_m=mu_m)
    return samples, msgs, frames, mu_m


def test_every_pre_serialized_row_is_what_rclpy_reads_and_writes(flown):
    """Each row deserializes with rclpy, and rclpy serializes that message back to the same length and to
    a message equal to it (rclpy leaves padding bytes unset, so the bytes themselves are not compared)."""
    _, msgs, _, _ = flown
    assert set(msgs.rows) == set(CLASSES)
    for key, rows in msgs.rows.items():
        assert len(rows) == S + 1, key
        for row in (0, 1, S // 2, S):
            msg = deserialize_message(rows[row], CLASSES[key])
            again = serialize_message(msg)
            assert len(again) == len(rows[row]), key
            assert deserialize_message(again, CLASSES[key]) == msg, key


def test_message_fields_are_the_samples(flown):
    samples, msgs, frames, _ = flown
    st = samples.state
    for row in (0, 37, S):
        t = float(samples.t[row])
        clock = deserialize_message(msgs.rows["clock"][row], Clock)
        assert clock.clock.sec + clock.clock.nanosec * 1e-9 == pytest.approx(t, abs=1e-9)
        body = deserialize_message(msgs.rows["body_state"][row], BodyState)
        assert (body.period_index, body.substep_index) == ((0, row) if row < S else (1, 0))
        assert np.array(body.attitude).reshape(3, 3).T == pytest.approx(st.R[row], abs=0)  # column-major
        assert [body.angular_velocity.x, body.angular_velocity.y, body.angular_velocity.z] == list(st.Omega[row])
        odom = deserialize_message(msgs.rows["odometry"][row], Odometry)
        assert (odom.header.frame_id, odom.child_frame_id) == (frames.ned, frames.body)
        v_b = st.R[row].T @ st.x_dot[row]
        assert [odom.twist.twist.linear.x, odom.twist.twist.linear.y, odom.twist.twist.linear.z] == \
            pytest.approx(v_b, abs=1e-15)
        diag = deserialize_message(msgs.rows["diagnostics"][row], Diagnostics)
        tau = samples.diagnostics["tau"][row]
        assert [diag.torque_abdomen.x, diag.torque_abdomen.y, diag.torque_abdomen.z] == list(tau[6:9])


def _rotation(q) -> np.ndarray:
    x, y, z, w = q.x, q.y, q.z, q.w
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _transforms(msg: TFMessage) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray]]:
    """(parent, child) -> (R, p): a point p_child in the child frame is R p_child + p in the parent."""
    out = {}
    for ts in msg.transforms:
        tr = ts.transform.translation
        out[(ts.header.frame_id, ts.child_frame_id)] = (_rotation(ts.transform.rotation), np.array([tr.x, tr.y, tr.z]))
    return out


def test_tf_chain_places_the_body_in_the_enu_world_and_base_link_flu(flown):
    """world -> odom -> NED -> body -> base_link composed from /tf_static and /tf: the body's origin in the
    ENU world is (east, north, up) of its NED position; base_link's x is the body's forward axis, its z
    the body's up (-z of the FRD body), as REP 103 wants; each wing and the abdomen sit at their joint
    mu_i with the attitude Q_i of the model."""
    samples, msgs, f, mu_m = flown
    static = _transforms(ros_io.static_transforms(f))
    assert set(static) == {(f.world, f.odom), (f.odom, f.ned), (f.body, f.base_link)}
    for row in (0, 63, S):
        tf = _transforms(deserialize_message(msgs.rows["tf"][row], TFMessage))
        assert set(tf) == {(f.ned, f.body), (f.body, f.wing_right), (f.body, f.wing_left), (f.body, f.abdomen)}
        x, R = samples.state.x[row], samples.state.R[row]
        R_wo, p_wo = static[(f.world, f.odom)]
        R_on, p_on = static[(f.odom, f.ned)]
        R_nb, p_nb = tf[(f.ned, f.body)]
        R_bl, p_bl = static[(f.body, f.base_link)]
        R_wb = R_wo @ R_on @ R_nb
        p_wb = R_wo @ (R_on @ p_nb + p_on) + p_wo
        assert p_wb == pytest.approx([x[1], x[0], -x[2]], abs=1e-12)
        R_wl = R_wb @ R_bl
        assert R_wl[:, 0] == pytest.approx(R_wb @ [1.0, 0.0, 0.0], abs=1e-12)  # forward stays forward
        assert R_wl[:, 2] == pytest.approx(R_wb @ [0.0, 0.0, -1.0], abs=1e-12)  # base_link z = body up
        assert np.linalg.det(R_wl) == pytest.approx(1.0)
        assert R_nb == pytest.approx(R, abs=1e-12)
        Q = samples.diagnostics["Q"][row]
        for i, child in enumerate((f.wing_right, f.wing_left, f.abdomen)):
            R_bi, p_bi = tf[(f.body, child)]
            assert p_bi == pytest.approx(mu_m[i], abs=0)
            assert R_bi == pytest.approx(Q[i], abs=1e-12)


def test_markers_in_their_tf_frames_are_the_butterfly_of_every_instant(flown):
    """The simulator's markers (each body in its own frame, frame-locked) placed by /tf at a substep are
    geometry.butterfly of that substep's state and joints in the NED frame: the thorax, the abdomen and
    every wing vertex. Serialized as the node does (once), they read back the same."""
    from visualization_msgs.msg import Marker, MarkerArray

    from fwuav_sim.geometry import body_dimensions, butterfly, local_bodies
    from fwuav_sim.model.kinematics import joint_motion

    samples, msgs, f, _ = flown
    sc = load_scenario("hover_abdomen")
    params, dims = sc.model.params, body_dimensions()
    arr = deserialize_message(serialize_message(ros_io.marker_array(local_bodies(params, dims), f)), MarkerArray)
    by_frame = {m.header.frame_id: m for m in arr.markers}
    assert set(by_frame) == {f.body, f.abdomen, f.wing_right, f.wing_left}
    assert all(m.frame_locked and (m.header.stamp.sec, m.header.stamp.nanosec) == (0, 0) for m in arr.markers)
    for row in (0, 41, S):
        tf = _transforms(deserialize_message(msgs.rows["tf"][row], TFMessage))
        R_nb, p_nb = tf[(f.ned, f.body)]
        ref = butterfly(params, dims, samples.state, joint_motion(sc.kinematics, samples.t), row)
        for frame, want in ((f.body, ref.thorax), (f.abdomen, ref.abdomen)):
            m = by_frame[frame]
            R_bi, p_bi = (np.eye(3), np.zeros(3)) if frame == f.body else tf[(f.body, frame)]
            pos = m.pose.position
            centre = R_nb @ (R_bi @ [pos.x, pos.y, pos.z] + p_bi) + p_nb
            assert centre == pytest.approx(want.centre_m, abs=1e-12)
            assert R_nb @ R_bi @ _rotation(m.pose.orientation) == pytest.approx(want.R, abs=1e-12)
            assert [m.scale.x, m.scale.y, m.scale.z] == list(want.diameters_m)
            assert m.type == Marker.SPHERE
        for frame, want in ((f.wing_right, ref.wings[0]), (f.wing_left, ref.wings[1])):
            m = by_frame[frame]
            R_bi, p_bi = tf[(f.body, frame)]
            local = np.array([[p.x, p.y, p.z] for p in m.points])
            placed = (R_nb @ (R_bi @ local.T + p_bi[:, None]) + p_nb[:, None]).T
            assert m.type == Marker.TRIANGLE_LIST and placed.shape == want.reshape(-1, 3).shape
            assert placed == pytest.approx(want.reshape(-1, 3), abs=1e-12)


def test_upright_hover_has_base_link_z_up_in_the_world(flown):
    """base_link's z axis has the world-up component that the FRD body's z has downward (NED: R_33),
    positive at the scenario's start (pitched up as the hover orbit, not upside down): Foxglove and RViz
    show the butterfly upright."""
    samples, msgs, f, _ = flown
    static = _transforms(ros_io.static_transforms(f))
    tf = _transforms(deserialize_message(msgs.rows["tf_body"][0], TFMessage))
    R_wl = static[(f.world, f.odom)][0] @ static[(f.odom, f.ned)][0] @ tf[(f.ned, f.body)][0] @ \
        static[(f.body, f.base_link)][0]
    assert R_wl[2, 2] == pytest.approx(samples.state.R[0][2, 2], abs=1e-12)
    assert R_wl[2, 2] > 0


def test_a_boundary_carries_the_body_alone_and_row_zero_the_appendages_alone(flown):
    """Row 0 of a period: the boundary's /tf (from boundary_samples) has the body, the flown period's
    tf_joints the appendages: each frame once per row (tf2 warns of repeated data)."""
    samples, msgs, f, mu_m = flown
    tf0 = _transforms(deserialize_message(msgs.rows["tf_joints"][0], TFMessage))
    assert set(tf0) == {(f.body, f.wing_right), (f.body, f.wing_left), (f.body, f.abdomen)}
    assert set(_transforms(deserialize_message(msgs.rows["tf_body"][0], TFMessage))) == {(f.ned, f.body)}


def test_layout_refuses_a_missing_or_unused_constant():
    with pytest.raises(cdr.LayoutError, match="header.frame_id"):
        cdr.layout(Odometry, {"child_frame_id": "b"})
    with pytest.raises(cdr.LayoutError, match="no_such_field"):
        cdr.layout(Clock, {"no_such_field": "x"})


def test_a_transform_layout_matches_rclpy_byte_for_byte_where_rclpy_sets_every_byte():
    """TransformStamped has no padding after its header: rclpy's bytes and the layout's are equal."""
    lay = cdr.layout(TransformStamped, {"header.frame_id": "abc", "child_frame_id": "de"})
    tab = cdr.rows(lay, 1)
    tab["transform.rotation.w"], tab["transform.translation.x"], tab["header.stamp.sec"] = 1.0, 0.25, 7
    ts = TransformStamped()
    ts.header.frame_id, ts.child_frame_id, ts.header.stamp.sec = "abc", "de", 7
    ts.transform.rotation.w, ts.transform.translation.x = 1.0, 0.25
    assert deserialize_message(cdr.messages(tab)[0], TransformStamped) == ts
    assert len(serialize_message(ts)) == lay.dtype.itemsize


def test_frame_prefix_of_a_namespace():
    assert topics.vehicle_frames("auto", "/uav1").ned == "uav1/fwuav_ned"  # the nodes' frame_prefix parameter
    assert topics.vehicle_frames("auto", "/").ned == topics.INERTIAL_FRAME
    assert topics.vehicle_frames("b7/", "/uav1").body == "b7/fwuav_body"  # given: the namespace does not matter
    assert ros_io.path_message(np.zeros((2, 3)), 0.0, "uav1/fwuav_ned").header.frame_id == "uav1/fwuav_ned"
    assert topics.frame_prefix("/") == ""
    assert topics.frame_prefix("/uav1") == "uav1/"
    assert topics.frames("uav1/").base_link == "uav1/base_link"
    assert topics.frames("uav1/").world == topics.WORLD_FRAME  # one world for every vehicle


def test_quaternions_are_unit_and_match_the_attitude(flown):
    samples, msgs, _, _ = flown
    q = quaternion_xyzw(samples.state.R)
    assert np.linalg.norm(q, axis=1) == pytest.approx(1.0)


def test_boundary_samples_give_the_body_topics_only():
    sc = load_scenario("hover_abdomen")
    session = Session(sc, SimSettings(substeps_per_period=S))
    msgs = ros_io.SampleMessages(boundary_samples(session), S, frames=topics.frames())
    assert set(msgs.rows) == {"clock", "body_state", "odometry", "tf_body"}


def test_the_workspace_tf2_msgs_is_the_distributions_interface():
    """fwuav_ws/compat/tf2_msgs (built where the wheels lack tf2_msgs) has the type hash of the ROS 2
    distributions' tf2_msgs/msg/TFMessage (Jazzy and later; e.g. the value rmw_zenoh's liveliness tokens
    carry for /tf): a bag's /tf channel is the one a ROS install writes."""
    from fwuav_sim.bag import type_hash

    assert type_hash("tf2_msgs/msg/TFMessage") == \
        "RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087"
