"""The rosbag2 MCAP writer and reader, without ROS: schema texts, round trip through two
independent readers, crash safety of the tail, and a truncated file."""
from __future__ import annotations

import struct
from pathlib import Path

import pytest
import yaml

from fwuav_sim.bag import PRIMITIVES, BagError, BagReader, BagWriter, _msg_file, message_definition, qos_dict

QOS = [qos_dict("keep_last", 10, "reliable", "volatile")]


def text_file(pkg: str, name: str) -> Path:
    return _msg_file(f"{pkg}/msg/{name}", ".msg")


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


def labels(text: str) -> list[str]:
    return [line[5:] for line in text.splitlines() if line.startswith("MSG: ")]


def field_types(text: str, pkg: str) -> set[str]:
    """Every non-primitive field type written in a ros2msg text (any section), a bare name
    qualified with its section's package (``pkg``: the root's)."""
    types = set()
    for line in text.splitlines():
        if line.startswith("MSG: "):
            pkg = line[5:].split("/")[0]
            continue
        words = line.split("#", 1)[0].split()
        if len(words) >= 2 and "=" not in words[1]:
            base = words[0].split("[")[0]
            if base not in PRIMITIVES and not base.startswith("string<"):
                types.add(base if "/" in base else f"{pkg}/{base}")
    return types


def test_definition_lists_every_dependency_once_as_rosbag2_labels_it():
    """rosbag2's writer labels each section with the name the field uses (std::set order, depth
    first): ``MSG: std_msgs/Header``, never ``MSG: std_msgs/msg/Header`` (issue #16)."""
    text = message_definition("fwuav_msgs/msg/Diagnostics")
    assert labels(text) == ["geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"]
    assert text.count("=" * 80) == 3
    assert text.startswith(text_file("fwuav_msgs", "Diagnostics").read_text())
    assert "\n" + "=" * 80 + "\nMSG: std_msgs/Header\n" in text


@pytest.mark.parametrize("type_name", ["fwuav_msgs/msg/BodyState", "fwuav_msgs/msg/Diagnostics",
                                       "fwuav_msgs/msg/WingState", "fwuav_msgs/msg/WingKinematicsCommand",
                                       "fwuav_msgs/msg/ControllerStatus", "nav_msgs/msg/Odometry",
                                       "visualization_msgs/msg/MarkerArray", "rosgraph_msgs/msg/Clock"])
def test_every_field_type_has_a_section_of_exactly_its_name(type_name):
    """What a parser that resolves names exactly (Foxglove's) needs: the set of section labels is
    the set of field types, each once."""
    text = message_definition(type_name)
    assert len(labels(text)) == len(set(labels(text)))
    assert set(labels(text)) == field_types(text, type_name.split("/")[0])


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


def test_a_packed_message_record_is_the_mcap_librarys():
    """bag._message_record (struct, the recorder's hot path) gives the bytes of mcap's own Message record."""
    from mcap.records import Message

    from fwuav_sim.bag import _message_record, _record

    for channel, seq, log_ns, pub_ns, data in ((1, 0, 0, 0, b""), (7, 12345, 1_700_000_000_123_456_789,
                                                                    1_700_000_000_000_000_001, bytes(range(200)))):
        assert _message_record(channel, seq, log_ns, pub_ns, data) == _record(
            Message(channel_id=channel, sequence=seq, log_time=log_ns, publish_time=pub_ns, data=data))


def test_metadata_yaml_is_the_same_text_from_libyaml_and_the_python_emitter(tmp_path):
    """bag._Dumper uses libyaml's emitter for speed; its text is the pure-Python emitter's."""
    from fwuav_sim.bag import _dump

    class Python(yaml.SafeDumper):
        def ignore_aliases(self, data) -> bool:
            return True

    write_clock_bag(tmp_path / "bag", 50)
    meta = yaml.safe_load((tmp_path / "bag" / "metadata.yaml").read_text())
    assert _dump(meta) == yaml.dump(meta, Dumper=Python, sort_keys=False, default_flow_style=False)
