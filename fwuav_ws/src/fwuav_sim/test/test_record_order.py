"""The recorder takes its waiting queues one message each in turn, /clock first (record_node.round_robin,
Drain.take): a message's log time is the last /clock taken, so each substep's messages get that substep's
time even when the recorder is hundreds of messages behind (it once emptied one queue after the other, and a
whole flight's body states got the log time of its first /clock). No DDS: fake queues."""
from __future__ import annotations

import pytest

pytest.importorskip("rclpy")

from fwuav_sim.ros.record_node import round_robin  # noqa: E402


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
