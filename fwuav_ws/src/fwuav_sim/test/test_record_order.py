"""The recorder takes its waiting queues one message each in turn, /clock first (record_node.round_robin,
Drain.take): a message's log time is the last /clock taken, so each substep's messages get that substep's
time even when the recorder is hundreds of messages behind (it once emptied one queue after the other, and a
whole flight's body states got the log time of its first /clock); and a simulator's stamped stream is never
logged before its own stamp (RecordNode.log_time_ns: DDS does not order two topics' deliveries). No DDS: fake
queues, messages serialized by rclpy."""
from __future__ import annotations

import pytest

pytest.importorskip("rclpy")

import time  # noqa: E402
from types import SimpleNamespace  # noqa: E402

from fwuav_sim.ros.record_node import RecordNode, round_robin  # noqa: E402


def _queue(items):
    items = list(items)
    return lambda: items.pop(0) if items else None


def _log_times(order):
    """The log time each non-clock message gets: the last clock taken before it (as RecordNode._on_message)."""
    last, out = None, []
    for topic, stamp in order:
        if topic == "/clock":
            last = stamp
        else:
            out.append((topic, stamp, last))
    return out


@pytest.mark.parametrize("extra_clocks", [0, 1, 3], ids=["aligned", "one clock ahead", "three ahead"])
def test_each_substep_gets_its_own_clock_however_far_behind(extra_clocks):
    n = 600  # a recorder most of a period behind
    clock = range(n + extra_clocks)  # /clock is published first each substep: it may hold more
    takers = [("/clock", _queue(clock)), ("/fwuav/body_state", _queue(range(n))), ("/fwuav/odometry", _queue(range(n)))]
    order = list(round_robin(takers))
    assert len(order) == 3 * n + extra_clocks  # every message once
    for topic, stamp, log in _log_times(order):
        assert log == stamp, (topic, stamp, log)  # not the first clock of the backlog


def test_a_queue_that_empties_is_left_alone_and_the_others_go_on():
    order = list(round_robin([("/clock", _queue([0, 1, 2, 3])), ("/a", _queue([0])), ("/b", _queue([]))]))
    assert order == [("/clock", 0), ("/a", 0), ("/clock", 1), ("/clock", 2), ("/clock", 3)]


def _cdr(msg_class, seconds: float) -> bytes:
    from builtin_interfaces.msg import Time
    from rclpy.serialization import serialize_message

    msg = msg_class()
    stamp = Time(sec=int(seconds), nanosec=round((seconds % 1) * 1e9))
    if hasattr(msg, "header"):
        msg.header.stamp = stamp
    else:
        msg.clock = stamp
    return serialize_message(msg)


def test_a_stamped_stream_is_never_logged_before_its_stamp_when_its_clock_comes_late():
    from fwuav_msgs.msg import BodyState, WingKinematicsCommand
    from rosgraph_msgs.msg import Clock

    rec = SimpleNamespace(sim_time=True, stamped={"/fwuav/body_state", "/uav1/fwuav/body_state"}, last_clock_ns=0,
                          last_log_ns=0)
    arrivals = [("/clock", _cdr(Clock, 0.062)), ("/fwuav/body_state", _cdr(BodyState, 0.147)),
                ("/fwuav/command", _cdr(WingKinematicsCommand, 9.0)),  # not a stamped stream: its stamp not used
                ("/clock", _cdr(Clock, 0.063)), ("/uav1/fwuav/body_state", _cdr(BodyState, 0.148)),
                ("/clock", _cdr(Clock, 0.2))]
    logged = [RecordNode.log_time_ns(rec, topic, data) for topic, data in arrivals]
    assert logged == [62_000_000, 147_000_000, 147_000_000, 147_000_000, 148_000_000, 200_000_000]
    rec.sim_time = False  # wall time: the stamp (2033-05-18) not read
    t0 = time.time_ns()
    assert t0 <= RecordNode.log_time_ns(rec, "/fwuav/body_state", _cdr(BodyState, 2e9)) < 2_000_000_000 * 10**9
