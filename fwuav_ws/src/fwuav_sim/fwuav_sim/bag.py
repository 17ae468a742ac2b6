"""rosbag2 bag directories in the MCAP ``ros2`` profile, written crash-safe (plain Python, no ROS).

Layout: ``DIR/metadata.yaml`` (rosbag2 format version 9) + ``DIR/<name>_0.mcap``. Messages are
CDR payloads on channels whose schema is the full ``ros2msg`` definition (the type's .msg text
followed by every dependency, as rosbag2 writes it) and whose metadata carries
``offered_qos_profiles``.

Crash safety: the file is written chunk by chunk, and after every chunk it ends with a valid
DataEnd + Footer (no summary), which the next chunk overwrites; metadata.yaml is replaced
atomically after every chunk. After ``kill -9`` the bag therefore holds every chunk completed
before the kill and opens in any MCAP reader (a summary-less file is read by a linear scan).
A clean close writes the full summary (schemas, channels, statistics, chunk indexes).
"""
from __future__ import annotations

import json
import os
import re
import sys
import time
import zlib
import struct
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Iterator, NamedTuple

import yaml
from mcap.data_stream import RecordBuilder
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.records import (Channel, Chunk, ChunkIndex, DataEnd, Footer, Header, Message, MessageIndex, Schema,
                          Statistics, SummaryOffset)
from mcap.stream_reader import StreamReader

MAGIC = b"\x89MCAP0\r\n"
PRIMITIVES = {"bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
              "uint32", "int64", "uint64", "string", "wstring"}
SEPARATOR = "=" * 80
BAG_VERSION = 9


class BagError(ValueError):
    """A bag cannot be written or read; the message says which file and why."""


# --------------------------------------------------------------------------------------------------
# Message definitions (the .msg files every ROS 2 install ships in share/<package>/msg)


def _share_dirs() -> list[Path]:
    prefixes = [p for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    return [Path(p) / "share" for p in prefixes] + [Path(sys.prefix) / "share"]  # + the venv of PyPI wheels


def _msg_file(type_name: str, suffix: str) -> Path:
    """The .msg (or .json) file of ``pkg/msg/Type`` or ``pkg/Type`` (the form fields use)."""
    parts = type_name.split("/")
    if len(parts) not in (2, 3) or (len(parts) == 3 and parts[1] != "msg"):
        raise BagError(f"{type_name}: not a message type name (pkg/msg/Type or pkg/Type)")
    pkg, name = parts[0], parts[-1]
    for share in _share_dirs():
        f = share / pkg / "msg" / f"{name}{suffix}"
        if f.exists():
            return f
    raise BagError(f"{type_name}: no {name}{suffix} in share/{pkg}/msg of AMENT_PREFIX_PATH")


#: A field line's type, as rosbag2's LocalMessageDefinitionSource matches it (MSG_FIELD_TYPE_REGEX).
_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")


def _dependencies(type_name: str, text: str) -> list[str]:
    """Non-primitive field types of a .msg text, named as the field names them (``pkg/Type``; a
    type without a package is in the message's own package), sorted: rosbag2's std::set."""
    pkg = type_name.split("/")[0]
    deps = set()
    for m in _FIELD_TYPE.finditer(text):
        base = m.group(1)
        if base in PRIMITIVES:
            continue
        deps.add(base if "/" in base else f"{pkg}/{base}")
    return sorted(deps)


def message_definition(type_name: str) -> str:
    """The ros2msg schema text exactly as rosbag2's writer builds it (LocalMessageDefinitionSource::
    get_full_text): the .msg file, then, depth first, each dependency not yet written after a line
    of 80 ``=`` and ``MSG: pkg/Type``. The label is the name the field uses, ``pkg/Type`` and not
    ``pkg/msg/Type``: parsers that resolve field types by exact name (Foxglove's @foxglove/rosmsg)
    find no definition for a field otherwise (issue #16)."""
    seen: set[str] = set()

    def visit(name: str) -> str:
        text = _msg_file(name, ".msg").read_text()
        out = text
        for dep in _dependencies(name, text):
            if dep not in seen:
                seen.add(dep)
                out += f"\n{SEPARATOR}\nMSG: {dep}\n" + visit(dep)
        return out

    return visit(type_name)


@lru_cache(maxsize=None)
def type_hash(type_name: str) -> str:
    """RIHS01 type-description hash from the type's generated .json (empty if not shipped)."""
    try:
        data = json.loads(_msg_file(type_name, ".json").read_text())
    except BagError:
        return ""
    return next((h["hash_string"] for h in data.get("type_hashes", []) if h["type_name"] == type_name), "")


# --------------------------------------------------------------------------------------------------
# QoS profiles as rosbag2 stores them (metadata version 9: lower-case policy names)

QOS_INFINITE = {"sec": 2147483647, "nsec": 4294967295}


def qos_dict(history: str, depth: int, reliability: str, durability: str) -> dict:
    """One offered QoS profile in rosbag2's layout (deadline, lifespan, liveliness left default)."""
    return {"history": history, "depth": int(depth), "reliability": reliability, "durability": durability,
            "deadline": dict(QOS_INFINITE), "lifespan": dict(QOS_INFINITE), "liveliness": "automatic",
            "liveliness_lease_duration": dict(QOS_INFINITE), "avoid_ros_namespace_conventions": False}


class _Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):
    """YAML without anchors/aliases (repeated QoS profiles are written out each time); libyaml's emitter where
    PyYAML has it: metadata.yaml is rewritten after every chunk, and the pure-Python emitter took ~16 ms a
    rewrite for a closed-loop bag's 13 topics (the recorder's largest cost; AMD EPYC). The same text: a test
    compares the two."""

    def ignore_aliases(self, data) -> bool:
        return True


def _dump(data) -> str:
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, default_flow_style=False)


def qos_yaml(profiles: list[dict]) -> str:
    return _dump(profiles)


# --------------------------------------------------------------------------------------------------
# Writer


@dataclass
class _Topic:
    channel_id: int
    name: str
    type_name: str
    qos: list[dict]
    count: int = 0


@dataclass
class _ChunkBuffer:
    data: bytearray = field(default_factory=bytearray)
    index: dict[int, list[tuple[int, int]]] = field(default_factory=dict)
    start_ns: int = 0
    end_ns: int = 0
    opened_wall: float = 0.0
    messages: int = 0


def _record(rec) -> bytes:
    b = RecordBuilder()
    rec.write(b)
    return b.end()


#: A Message record's opcode, length and fixed fields (MCAP spec, "Message": channel_id uint16, sequence
#: uint32, log_time and publish_time uint64, then the data): packed here in 0.8 us, where building a
#: mcap.records.Message took 6.7 us (AMD EPYC; the recorder writes ~8,000 a second at 1x); a test checks
#: both give the same bytes.
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")
_MESSAGE_FIELDS_BYTES = 2 + 4 + 8 + 8


def _message_record(channel_id: int, sequence: int, log_time_ns: int, publish_time_ns: int, data: bytes) -> bytes:
    return _MESSAGE_HEAD.pack(Opcode.MESSAGE, _MESSAGE_FIELDS_BYTES + len(data), channel_id, sequence, log_time_ns,
                              publish_time_ns) + data


class BagWriter:
    """Writes one bag directory; ``with BagWriter(dir) as bag:`` closes it (full summary) on exit.

    chunk_bytes / chunk_seconds: a chunk is closed (and made durable) when its uncompressed size
    reaches chunk_bytes or chunk_seconds of wall time after its first message, whichever is first.
    compression: 'lz4' or '' (none).
    """

    def __init__(self, directory: str | Path, chunk_bytes: int = 256 * 1024, chunk_seconds: float = 1.0,
                 compression: str = "lz4") -> None:
        if compression not in ("lz4", ""):
            raise BagError(f"compression: must be 'lz4' or '' (none), got {compression!r}")
        self.dir = Path(directory)
        if self.dir.exists() and any(self.dir.iterdir()):
            raise BagError(f"{self.dir}: exists and is not empty (choose a new output directory)")
        self.dir.mkdir(parents=True, exist_ok=True)
        self.mcap_path = self.dir / f"{self.dir.name}_0.mcap"
        self.chunk_bytes, self.chunk_seconds, self.compression = chunk_bytes, chunk_seconds, compression
        self._fd = os.open(self.mcap_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        self._schemas: dict[str, Schema] = {}
        self._channels: dict[int, Channel] = {}
        self._topics: dict[str, _Topic] = {}
        self._chunk_indexes: list[ChunkIndex] = []
        self._chunk = _ChunkBuffer()
        self._start_ns: int | None = None
        self._end_ns = 0
        head = MAGIC + _record(Header(profile="ros2", library="fwuav"))
        os.write(self._fd, head)
        self._offset = len(head)  # where the next chunk goes (the current tail starts here)
        self._write_tail()
        self._write_metadata()
        self.closed = False

    # -- registration ------------------------------------------------------------------------
    def add_topic(self, topic: str, type_name: str, qos: list[dict], definition: str | None = None) -> int:
        """Register a topic (type 'pkg/msg/Type'); returns its channel id."""
        if topic in self._topics:
            return self._topics[topic].channel_id
        schema = self._schemas.get(type_name)
        if schema is None:
            text = definition if definition is not None else message_definition(type_name)
            schema = Schema(id=len(self._schemas) + 1, name=type_name, encoding="ros2msg", data=text.encode())
            self._schemas[type_name] = schema
            self._chunk.data += _record(schema)
        cid = len(self._channels) + 1
        channel = Channel(id=cid, topic=topic, message_encoding="cdr", schema_id=schema.id,
                          metadata={"offered_qos_profiles": qos_yaml(qos)})
        self._channels[cid] = channel
        self._topics[topic] = _Topic(cid, topic, type_name, qos)
        self._chunk.data += _record(channel)
        return cid

    # -- messages ----------------------------------------------------------------------------
    def write(self, channel_id: int, log_time_ns: int, data: bytes, publish_time_ns: int | None = None) -> None:
        """Append one serialized (CDR) message."""
        c = self._chunk
        if c.messages == 0:
            c.start_ns, c.end_ns, c.opened_wall = log_time_ns, log_time_ns, time.monotonic()
        c.index.setdefault(channel_id, []).append((log_time_ns, len(c.data)))
        topic = self._topics[self._channels[channel_id].topic]
        c.data += _message_record(channel_id, topic.count, log_time_ns,
                                  log_time_ns if publish_time_ns is None else publish_time_ns, bytes(data))
        topic.count += 1
        c.messages += 1
        c.start_ns, c.end_ns = min(c.start_ns, log_time_ns), max(c.end_ns, log_time_ns)
        if len(c.data) >= self.chunk_bytes or time.monotonic() - c.opened_wall >= self.chunk_seconds:
            self.flush()

    def flush(self) -> None:
        """Close the chunk in progress (if it has messages) and make it durable."""
        c = self._chunk
        if not c.data:
            return
        raw = bytes(c.data)
        data = raw
        if self.compression == "lz4":
            import lz4.frame

            data = lz4.frame.compress(raw)
        chunk = _record(Chunk(compression=self.compression, data=data, message_start_time=c.start_ns,
                              message_end_time=c.end_ns, uncompressed_crc=zlib.crc32(raw),
                              uncompressed_size=len(raw)))
        offsets, indexes = {}, bytearray()
        for cid, entries in c.index.items():
            offsets[cid] = self._offset + len(chunk) + len(indexes)
            indexes += _record(MessageIndex(channel_id=cid, records=entries))
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=c.start_ns, message_end_time=c.end_ns, chunk_start_offset=self._offset,
            chunk_length=len(chunk), message_index_offsets=offsets, message_index_length=len(indexes),
            compression=self.compression, compressed_size=len(data), uncompressed_size=len(raw)))
        self._start_ns = c.start_ns if self._start_ns is None else min(self._start_ns, c.start_ns)
        self._end_ns = max(self._end_ns, c.end_ns)
        block = chunk + bytes(indexes)
        os.pwrite(self._fd, block + self._tail(), self._offset)  # one write: chunk, indexes, new tail
        self._offset += len(block)
        self._chunk = _ChunkBuffer()
        self._write_metadata()

    # -- tail, summary, metadata ---------------------------------------------------------------
    @staticmethod
    def _tail() -> bytes:
        return _record(DataEnd(data_section_crc=0)) + _record(Footer(0, 0, 0)) + MAGIC

    def _write_tail(self) -> None:
        os.pwrite(self._fd, self._tail(), self._offset)

    def close(self) -> None:
        """Flush, write the summary section and the final metadata.yaml."""
        if self.closed:
            return
        self.flush()
        summary = bytearray()
        data_end = _record(DataEnd(data_section_crc=0))
        summary_start = self._offset + len(data_end)
        groups = []
        for opcode, records in ((Opcode.SCHEMA, self._schemas.values()), (Opcode.CHANNEL, self._channels.values()),
                                (Opcode.STATISTICS, [self._statistics()]), (Opcode.CHUNK_INDEX, self._chunk_indexes)):
            start = summary_start + len(summary)
            for r in records:
                summary += _record(r)
            groups.append((opcode, start, summary_start + len(summary) - start))
        offsets_start = summary_start + len(summary)
        for opcode, start, length in groups:
            if length:
                summary += _record(SummaryOffset(group_opcode=opcode, group_start=start, group_length=length))
        footer = _record(Footer(summary_start=summary_start, summary_offset_start=offsets_start, summary_crc=0))
        os.pwrite(self._fd, data_end + bytes(summary) + footer + MAGIC, self._offset)
        os.ftruncate(self._fd, self._offset + len(data_end) + len(summary) + len(footer) + len(MAGIC))
        os.fsync(self._fd)
        os.close(self._fd)
        self._write_metadata()
        self.closed = True

    def _statistics(self) -> Statistics:
        counts = {t.channel_id: t.count for t in self._topics.values()}
        return Statistics(message_count=sum(counts.values()), schema_count=len(self._schemas),
                          channel_count=len(self._channels), attachment_count=0, metadata_count=0,
                          chunk_count=len(self._chunk_indexes), message_start_time=self._start_ns or 0,
                          message_end_time=self._end_ns, channel_message_counts=counts)

    def _write_metadata(self) -> None:
        """metadata.yaml for what is durable so far (messages in completed chunks), atomically."""
        durable = self.message_counts()
        start = self._start_ns or 0
        duration = max(0, self._end_ns - start) if self._start_ns is not None else 0
        total = sum(durable.values())
        info = {
            "version": BAG_VERSION, "storage_identifier": "mcap",
            "duration": {"nanoseconds": duration}, "starting_time": {"nanoseconds_since_epoch": start},
            "message_count": total,
            "topics_with_message_count": [
                {"topic_metadata": {"name": t.name, "type": t.type_name, "serialization_format": "cdr",
                                    "offered_qos_profiles": t.qos, "type_description_hash": type_hash(t.type_name)},
                 "message_count": durable.get(t.name, 0)}
                for t in self._topics.values()],
            "compression_format": "", "compression_mode": "",
            "relative_file_paths": [self.mcap_path.name],
            "files": [{"path": self.mcap_path.name, "starting_time": {"nanoseconds_since_epoch": start},
                       "duration": {"nanoseconds": duration}, "message_count": total}],
            "custom_data": {}, "ros_distro": "kilted",
        }
        tmp = self.dir / "metadata.yaml.tmp"
        tmp.write_text(_dump({"rosbag2_bagfile_information": info}))
        os.replace(tmp, self.dir / "metadata.yaml")

    def message_counts(self) -> dict[str, int]:
        """Messages per topic in completed (durable) chunks."""
        pending: dict[int, int] = {cid: len(e) for cid, e in self._chunk.index.items()}
        return {t.name: t.count - pending.get(t.channel_id, 0) for t in self._topics.values()}

    def __enter__(self) -> "BagWriter":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# --------------------------------------------------------------------------------------------------
# Reader (tolerant of a truncated tail, as after kill -9)


class BagMessage(NamedTuple):
    topic: str
    type_name: str
    log_time_ns: int
    publish_time_ns: int
    data: bytes


class BagTopic(NamedTuple):
    name: str
    type_name: str
    definition: str
    qos: list


def mcap_file(directory: str | Path) -> Path:
    """The MCAP file of a bag directory (from metadata.yaml, else the only *.mcap)."""
    d = Path(directory)
    if d.is_file():
        return d
    meta = d / "metadata.yaml"
    if meta.exists():
        info = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
        return d / info["relative_file_paths"][0]
    files = sorted(d.glob("*.mcap"))
    if len(files) != 1:
        raise BagError(f"{d}: expected a rosbag2 directory with one .mcap file, found {len(files)}")
    return files[0]


class BagReader:
    """Reads a bag's messages in file order. ``truncated`` tells, after iteration, whether the
    file ended inside a record (the part written after a crash); everything before it is read."""

    def __init__(self, directory: str | Path) -> None:
        self.path = mcap_file(directory)
        if not self.path.exists():
            raise BagError(f"{self.path}: no such file")
        self.topics: dict[str, BagTopic] = {}
        self.truncated = False

    def topic_list(self) -> dict[str, BagTopic]:
        """Every recorded topic: from the summary of a closed bag, else by a scan of the file."""
        from mcap.reader import make_reader

        with open(self.path, "rb") as f:
            try:
                summary = make_reader(f).get_summary()
            except Exception:  # no summary (a bag cut short): scan
                summary = None
        if summary is None:
            for _ in self.messages(set()):
                pass
            return dict(self.topics)
        for ch in summary.channels.values():
            s = summary.schemas[ch.schema_id]
            qos = yaml.safe_load(ch.metadata.get("offered_qos_profiles", "")) or []
            self.topics.setdefault(ch.topic, BagTopic(ch.topic, s.name, s.data.decode(), qos))
        return dict(self.topics)

    def messages(self, topics: set[str] | None = None) -> Iterator[BagMessage]:
        schemas: dict[int, Schema] = {}
        channels: dict[int, Channel] = {}
        with open(self.path, "rb") as f:
            try:
                for rec in StreamReader(f, skip_magic=False).records:
                    if isinstance(rec, Schema):
                        schemas[rec.id] = rec
                    elif isinstance(rec, Channel):
                        channels[rec.id] = rec
                        s = schemas[rec.schema_id]
                        qos = yaml.safe_load(rec.metadata.get("offered_qos_profiles", "")) or []
                        self.topics.setdefault(rec.topic, BagTopic(rec.topic, s.name, s.data.decode(), qos))
                    elif isinstance(rec, Message):
                        ch = channels[rec.channel_id]
                        if topics is None or ch.topic in topics:
                            yield BagMessage(ch.topic, schemas[ch.schema_id].name, rec.log_time,
                                             rec.publish_time, rec.data)
                    elif isinstance(rec, Footer):
                        return
            except (McapError, EOFError, ValueError, KeyError, OSError, RuntimeError) as exc:
                self.truncated = True
                self.error = f"{type(exc).__name__}: {exc}"
            except Exception as exc:  # struct.error and friends from a partial record
                self.truncated = True
                self.error = f"{type(exc).__name__}: {exc}"


def decoded(directory: str | Path, topics: set[str] | None = None):
    """(BagMessage, decoded message object) pairs, decoded with mcap-ros2-support from the bag's
    own schemas (no ROS installation needed)."""
    from mcap_ros2.decoder import DecoderFactory

    factory = DecoderFactory()
    reader = BagReader(directory)
    decoders: dict[str, object] = {}
    for m in reader.messages(topics):
        if m.topic not in decoders:
            t = reader.topics[m.topic]
            schema = Schema(id=len(decoders) + 1, name=t.type_name, encoding="ros2msg",  # the factory caches by id
                            data=t.definition.encode())
            decoders[m.topic] = factory.decoder_for("cdr", schema)
        yield m, decoders[m.topic](m.data)
