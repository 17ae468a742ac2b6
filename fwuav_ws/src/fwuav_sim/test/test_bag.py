"""The rosbag2 MCAP writer and reader, without ROS: schema texts, round trip through two
independent readers, crash safety of the tail, and a truncated file."""
from __future__ import annotations

import struct
from pathlib import Path

import pytest
import yaml

from fwuav_sim.bag import BagError, BagReader, BagWriter, message_definition, qos_dict

QOS = [qos_dict("keep_last", 10, "reliable", "volatile")]


def clock_cdr(ns: int) -> bytes:
    """A serialized rosgraph_msgs/Clock: CDR little-endian header, int32 sec, uint32 nanosec."""
    return b"\x00\x01\x00\x00" + struct.pack("<iI", ns // 1_000_000_000, ns % 1_000_000_000)


def write_clock_bag(directory: Path, n: int, close: bool = True, **kw) -> BagWriter:
    w = BagWriter(directory, **kw)
    cid = w.add_topic("/clock", "rosgraph_msgs/msg/Clock", QOS)
    for k in range(n):
        w.write(cid, k * 1_000_000, clock_cdr(k * 1_000_000))
    if close:
        w.close()
    return w


def test_definition_lists_every_dependency_once():
    text = message_definition("fwuav_msgs/msg/Diagnostics")
    deps = [line[5:] for line in text.splitlines() if line.startswith("MSG: ")]
    assert deps == ["std_msgs/msg/Header", "builtin_interfaces/msg/Time", "geometry_msgs/msg/Vector3"]
    assert text.count("=" * 80) == 3


def test_unknown_type_is_refused():
    with pytest.raises(BagError, match="fwuav_msgs/msg/Nope: no Nope.msg"):
        message_definition("fwuav_msgs/msg/Nope")


def test_round_trip_through_mcap_and_rosbags(tmp_path):
    from mcap.reader import make_reader
    from rosbags.highlevel import AnyReader

    bag = tmp_path / "bag"
    write_clock_bag(bag, 500, chunk_bytes=4096)
    with open(next(bag.glob("*.mcap")), "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary.statistics.message_count == 500 and len(summary.chunk_indexes) > 3
        times = [m.log_time for _, _, m in reader.iter_messages()]
    assert times == [k * 1_000_000 for k in range(500)]
    with AnyReader([bag]) as r:
        msgs = [r.deserialize(raw, c.msgtype) for c, _, raw in r.messages()]
        assert r.connections[0].ext.offered_qos_profiles[0].depth == 10
    assert [m.clock.nanosec for m in msgs[:3]] == [0, 1_000_000, 2_000_000]
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert meta["message_count"] == 500 and meta["duration"]["nanoseconds"] == 499_000_000


def test_unclosed_bag_reads_up_to_the_last_chunk(tmp_path):
    """What kill -9 leaves: every completed chunk, readable by rosbags, metadata counting them."""
    from rosbags.highlevel import AnyReader

    bag = tmp_path / "bag"
    w = write_clock_bag(bag, 500, close=False, chunk_bytes=4096)
    durable = sum(w.message_counts().values())
    assert 0 < durable < 500
    with AnyReader([bag]) as r:
        assert sum(1 for _ in r.messages()) == durable
    assert sum(1 for _ in BagReader(bag).messages()) == durable
    assert yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]["message_count"] == durable


def test_truncated_file_yields_the_complete_prefix(tmp_path):
    bag = tmp_path / "bag"
    write_clock_bag(bag, 500, chunk_bytes=4096)
    path = next(bag.glob("*.mcap"))
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    reader = BagReader(bag)
    n = sum(1 for _ in reader.messages())
    assert 0 < n < 500 and reader.truncated


def test_existing_bag_is_not_overwritten(tmp_path):
    bag = tmp_path / "bag"
    write_clock_bag(bag, 3)
    with pytest.raises(BagError, match="exists and is not empty"):
        BagWriter(bag)
