"""Many messages of one fixed-layout type serialized at once: CDR (XCDR1, little endian, as rmw_fastrtps
writes it) laid out as a numpy structured dtype, so a period's rows are filled column by column and cut
into ``bytes`` for ``Publisher.publish`` (which sends serialized messages as they are).

Why: ``publish(msg)`` serializes in rclpy's C layer per message (~10 us) after Python has filled the
message field by field (~3 us); the simulator publishes ~700 messages a period (docs/benchmarks.md, the
node section).
A layout is computed from the message class's own field table (``get_fields_and_field_types``), so it is
the message definition that decides the bytes; tests check them against ``rclpy.serialization`` both
ways.

A layout is fixed when every string (a frame id) and every sequence length is given as a constant:
``layout(Odometry, {"header.frame_id": "fwuav_ned", "child_frame_id": "fwuav_body"})``. Field paths are
'.'-joined names with ``[i]`` for the elements of a nested array or sequence.
"""
from __future__ import annotations

import importlib
import re
import struct
from typing import NamedTuple

import numpy as np

#: rosidl primitive type -> (numpy format, size = CDR alignment)
PRIMITIVES = {"boolean": "?", "octet": "u1", "byte": "u1", "char": "u1", "uint8": "u1", "int8": "i1",
              "uint16": "<u2", "int16": "<i2", "uint32": "<u4", "int32": "<i4", "uint64": "<u8",
              "int64": "<i8", "float": "<f4", "double": "<f8"}
CDR_LE_HEADER = b"\x00\x01\x00\x00"  #: encapsulation: plain CDR, little endian; offsets count after it
_ARRAY = re.compile(r"^(.*)\[(\d+)\]$")
_SEQUENCE = re.compile(r"^sequence<([^,>]+)(?:,\s*\d+)?>$")


class Layout(NamedTuple):
    """A message type at fixed constants: ``dtype`` (structured, one field per numeric leaf, offsets
    into the message including its 4-byte header; itemsize the message's length) and ``template``
    (the message with every numeric leaf zero and the constants written)."""

    type_name: str
    dtype: np.dtype
    template: bytes


class LayoutError(ValueError):
    pass


def _message_class(type_name: str):
    pkg, _, name = type_name.rpartition("/")
    return getattr(importlib.import_module(f"{pkg.split('/')[0]}.msg"), name)


class _Builder:
    def __init__(self, constants: dict) -> None:
        self.constants = dict(constants)
        self.used: set[str] = set()
        self.body = bytearray()
        self.fields: list[tuple[str, str, int, tuple]] = []  # path, format, offset (after header), shape

    def align(self, n: int) -> None:
        self.body += b"\x00" * (-len(self.body) % n)

    def constant(self, path: str):
        if path not in self.constants:
            raise LayoutError(f"{path}: a string or sequence needs a constant (give it in constants)")
        self.used.add(path)
        return self.constants[path]

    def primitive(self, path: str, kind: str, count: int | None = None) -> None:
        fmt = PRIMITIVES[kind]
        size = np.dtype(fmt).itemsize
        self.align(size)
        self.fields.append((path, fmt, len(self.body), () if count is None else (count,)))
        self.body += b"\x00" * (size * (count or 1))

    def string(self, path: str) -> None:
        text = self.constant(path)
        if not isinstance(text, str):
            raise LayoutError(f"{path}: a string field needs a str constant, got {text!r}")
        data = text.encode() + b"\x00"
        self.align(4)
        self.body += struct.pack("<I", len(data)) + data

    def sequence_length(self, path: str) -> int:
        n = self.constant(path)
        if not isinstance(n, int) or isinstance(n, bool) or n < 0:
            raise LayoutError(f"{path}: a sequence needs its length as a constant int >= 0, got {n!r}")
        self.align(4)
        self.body += struct.pack("<I", n)
        return n

    def element(self, path: str, kind: str) -> None:
        """One field of type ``kind`` (a rosidl field type string) at ``path``."""
        m = _ARRAY.match(kind)
        seq = _SEQUENCE.match(kind)
        if m or seq:
            inner = (m or seq).group(1)
            n = int(m.group(2)) if m else self.sequence_length(path)
            if inner in PRIMITIVES:
                if n:
                    self.primitive(path, inner, n)
                return
            for i in range(n):
                self.element(f"{path}[{i}]", inner)
        elif kind in PRIMITIVES:
            self.primitive(path, kind)
        elif kind == "string" or kind.startswith("string<"):
            self.string(path)
        elif "/" in kind:
            self.message(path, _message_class(kind))
        else:
            raise LayoutError(f"{path}: field type {kind} is not supported")

    def message(self, prefix: str, cls) -> None:
        for name, kind in cls.get_fields_and_field_types().items():
            self.element(f"{prefix}.{name}" if prefix else name, kind)


def layout(cls, constants: dict | None = None) -> Layout:
    """The fixed CDR layout of message class ``cls`` with the given string and sequence-length constants
    (path -> str | int); LayoutError if one is missing, unused or of the wrong kind."""
    b = _Builder(constants or {})
    b.message("", cls)
    unused = sorted(set(b.constants) - b.used)
    if unused:
        raise LayoutError(f"{unused[0]}: not a string or sequence field of {cls.__name__}")
    head = len(CDR_LE_HEADER)
    dtype = np.dtype({"names": [f[0] for f in b.fields], "formats": [(f[1], f[3]) if f[3] else f[1] for f in b.fields],
                      "offsets": [f[2] + head for f in b.fields], "itemsize": head + len(b.body)})
    module = cls.__module__.split(".")[0]
    return Layout(f"{module}/msg/{cls.__name__}", dtype, CDR_LE_HEADER + bytes(b.body))


def rows(lay: Layout, n: int) -> np.ndarray:
    """n messages of ``lay`` as a writable structured array (n,), each the template."""
    return np.frombuffer(bytearray(lay.template * n), dtype=lay.dtype)


def messages(table: np.ndarray) -> list[bytes]:
    """The rows of a structured array of one layout as serialized messages, one ``bytes`` each."""
    size = table.dtype.itemsize
    data = table.tobytes()
    return [data[i:i + size] for i in range(0, len(data), size)]


def stamp_columns(t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Times [s] (n,) as builtin_interfaces/Time (sec, nanosec), rounded to the nanosecond."""
    ns = np.rint(np.asarray(t_s, dtype=float) * 1e9).astype(np.int64)
    return ns // 1_000_000_000, ns % 1_000_000_000
