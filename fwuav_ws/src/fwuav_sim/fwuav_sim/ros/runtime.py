"""What every fwuav node main() shares: rclpy start-up with our own SIGINT/SIGTERM handling, and
parameters declared once from a table (with description and range) into a validated dataclass."""
from __future__ import annotations

import re
import signal
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import rclpy
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions

from fwuav_sim.ros.launch import STOPPED_BY


class StopFlag:
    """Set by SIGINT or SIGTERM; nodes poll it in their loops and finish cleanly."""

    def __init__(self) -> None:
        self.requested = False
        self.signal_name = ""
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, self._handle)

    def _handle(self, signum, frame) -> None:
        self.requested = True
        self.signal_name = signal.Signals(signum).name
        _STOP_SIGNALS.append(signum)


#: How long a publisher that has counted its subscribers keeps serving before its first message [s]. The
#: count is the writer's side of DDS discovery; the subscriber matches the writer a little later, and a
#: volatile reader drops what arrives before (a recorder started after a replay lost the first 214 of
#: 301 samples of three topics with a 0.2 s grace, under pytest-xdist's load). ~100x the usual lag.
MATCH_GRACE_S = 1.0

_STOP_SIGNALS: list[int] = []  #: every SIGINT/SIGTERM a StopFlag of this process received


def stop_signal() -> int | None:
    """The first signal that asked a node of this process to stop (signal.SIGINT/SIGTERM), or None."""
    return _STOP_SIGNALS[0] if _STOP_SIGNALS else None


_PARAMS_FILES: list[str] = []  #: the --params-file arguments given to init()


def init(argv: list[str] | None) -> StopFlag:
    """rclpy.init without rclpy's signal handlers (a node decides itself how to stop). A params
    file that is missing, unreadable or malformed, or a malformed ROS argument, raises
    ParameterError with one line naming it (instead of rcl's RCLError traceback)."""
    from fwuav_sim.model.params import ParameterError

    argv = list(argv if argv is not None else sys.argv)
    problem = ros_arguments_problem(argv)
    if problem:
        raise ParameterError(problem)
    _PARAMS_FILES[:] = params_files(argv)
    try:
        rclpy.init(args=argv, signal_handler_options=SignalHandlerOptions.NO)
    except RuntimeError as exc:  # rclpy's RCLError: the first clause of rcl's message says what and where
        raise ParameterError(_rcl_reason(str(exc))) from None
    return StopFlag()


def params_files(argv: list[str]) -> list[str]:
    """The files given with --params-file inside the --ros-args sections of ``argv``."""
    out, in_ros = [], False
    for i, a in enumerate(argv):
        if a in ("--ros-args", "--"):
            in_ros = a == "--ros-args"
        elif in_ros and a == "--params-file" and i + 1 < len(argv):
            out.append(argv[i + 1])
    return out


def params_file_sections(path: str) -> list[str]:
    """The node names (paths to a ros__parameters mapping, '/'-joined) of a valid params file."""
    import yaml

    out: list[str] = []

    def walk(node, where: str) -> None:
        for key, value in (node or {}).items():
            if key == "ros__parameters":
                out.append(where)
            elif isinstance(value, dict):
                walk(value, f"{where}/{key}".lstrip("/") if where else str(key).lstrip("/"))

    walk(yaml.safe_load(Path(path).read_text()), "")
    return out


def wildcard_parameter_names() -> set[str]:
    """Parameter names that the params files give to every node (sections with a ``*``, such as
    ``/**:``): a file shared by several nodes carries other nodes' parameters, which rcl ignores."""
    import yaml

    names: set[str] = set()

    def flat(params: dict, prefix: str = "") -> None:
        for key, value in (params or {}).items():
            if isinstance(value, dict):
                flat(value, f"{prefix}{key}.")
            else:
                names.add(f"{prefix}{key}")

    def walk(node, where: str) -> None:
        for key, value in (node or {}).items():
            if key == "ros__parameters" and "*" in where:
                flat(value)
            elif isinstance(value, dict):
                walk(value, f"{where}/{key}")

    for path in _PARAMS_FILES:
        walk(yaml.safe_load(Path(path).read_text()), "")
    return names


def check_params_files_apply(node: Node) -> None:
    """A params file given to this node must have a section for it (its name, its full name, or
    a wildcard): rcl silently ignores a file whose sections name other nodes (``sim_node:`` for
    the node ``fwuav_sim``)."""
    from fwuav_sim.model.params import ParameterError

    full = node.get_fully_qualified_name().lstrip("/")
    for path in _PARAMS_FILES:
        sections = params_file_sections(path)
        if sections and not any("*" in s or s in (full, node.get_name()) for s in sections):
            raise ParameterError(f"params file {path}: no section for the node {node.get_name()} (it has: "
                                 f"{', '.join(sections)}); write '{node.get_name()}:' or '/**:' above ros__parameters")


def ros_arguments_problem(argv: list[str]) -> str:
    """The first malformed ``-p``/``--param`` or ``--params-file`` inside the --ros-args sections of
    ``argv`` (checked before rcl, whose own parser answers with a traceback), or ""."""
    in_ros = False
    for i, a in enumerate(argv):
        if a == "--ros-args":
            in_ros = True
        elif a == "--":
            in_ros = False
        elif in_ros and a in ("-p", "--param", "--params-file"):
            value = argv[i + 1] if i + 1 < len(argv) else None
            if a == "--params-file":
                if value is None:
                    return "--params-file: no file given"
                problem = params_file_problem(value)
                if problem:
                    return f"params file {problem if problem.startswith(f'{value}:') else f'{value}: {problem}'}"
            elif value is None or ":=" not in value or value.startswith(":="):
                return f"{a} {value}: expected {a} name:=value" if value else f"{a}: expected {a} name:=value"
    return ""


def params_file_problem(path: str) -> str:
    """Why ``path`` is not a ROS 2 parameters file (``NODE: {ros__parameters: {name: value}}``,
    node names possibly nested in namespaces or ``/**``), or "" if it looks like one."""
    from fwuav_sim import yamlfile

    p = Path(path)
    if not p.exists():
        return "no such file"
    if not p.is_file():
        return "not a file"
    try:
        text = p.read_bytes().decode("utf-8")
    except OSError as exc:
        return f"cannot be read ({exc.strerror})"
    except UnicodeDecodeError as exc:
        return f"not a UTF-8 text file (byte {exc.start} is 0x{exc.object[exc.start]:02x})"
    if "\x00" in text:
        return "not a text file (it contains NUL bytes)"
    try:  # a key given twice, or a key that is not a name, refused (rcl would read it silently)
        doc = yamlfile.load(text, path, yaml11_scalars=False)
    except yamlfile.YamlFileError as exc:
        return str(exc)  # "PATH:LINE:COLUMN: why"
    expected = "expected NODE_NAME: {ros__parameters: {name: value, ...}}"
    if doc is None:
        return ""  # an empty file sets nothing, as rcl reads it

    def walk(node, where: str) -> str:
        if not isinstance(node, dict):
            return f"{where or 'top level'}: {expected}, got {type(node).__name__}"
        for key, value in node.items():
            here = f"{where}/{key}" if where else str(key)
            if key == "ros__parameters":
                if not isinstance(value, dict):
                    return f"{here}: expected a mapping of parameter names to values"
            elif not isinstance(value, dict):
                return f"{here}: a value outside ros__parameters; {expected}"
            else:
                problem = walk(value, here)
                if problem:
                    return problem
        return ""

    return walk(doc, "")


def _rcl_reason(message: str) -> str:
    """rcl's 'failed to initialize rcl: Couldn't parse X. Error: Y, at file.c:N, ...' as 'X: Y'."""
    m = re.search(r"Couldn't parse (.*?)\. Error: (.*?)(?:, at [^,]*:\d+.*)?$", message, re.S)
    if m:
        what, why = m.group(1), m.group(2)
        hint = " (expected -p name:=value)" if "parameter override" in what else ""
        return f"{what}: {why}{hint}"
    return message.split(", at ")[0].strip()


@dataclass(frozen=True)
class Param:
    """One ROS parameter: default (its type fixes the parameter type), description, range.
    A decimal (double) parameter also takes a whole number (``-p time_budget_s:=20``), as a ROS
    user types it; the node reads it as 20.0."""

    name: str
    default: Any
    description: str
    range: tuple[float, float] | None = None

    @property
    def decimal(self) -> bool:
        return isinstance(self.default, float)

    def kind(self) -> str:
        d = self.default
        kind = ("true or false" if isinstance(d, bool) else "an integer" if isinstance(d, int)
                else "a number" if isinstance(d, float) else "a string" if isinstance(d, str)
                else "a list of strings" if isinstance(d, list) and all(isinstance(v, str) for v in d)
                else "a list")
        if self.range is not None and not isinstance(d, bool):
            lo, hi = (int(v) for v in self.range) if isinstance(d, int) else self.range
            kind += f" in [{lo:g}, {hi:g}]" if isinstance(d, float) else f" in [{lo}, {hi}]"
        return kind

    def check(self, value: Any) -> Any:
        """The value as the node uses it (a whole number for a decimal parameter becomes a float);
        ParameterError naming the parameter and the allowed values otherwise."""
        from fwuav_sim.model.params import ParameterError

        if self.decimal and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        ok = isinstance(value, bool) if isinstance(self.default, bool) else (
            isinstance(value, type(self.default)) and not isinstance(value, bool))
        if ok and self.range is not None and not isinstance(value, bool):
            ok = self.range[0] <= value <= self.range[1]
        if not ok:
            raise ParameterError(f"{self.name}: must be {self.kind()}, got {value!r}")
        return value


def _descriptor(p: Param, with_range: bool = True) -> ParameterDescriptor:
    """The parameter's descriptor; the full one (``with_range``) is also read-only: every node reads its
    parameters once, at start, so ``ros2 param set`` is refused with a reason instead of reporting a
    success that changes nothing."""
    d = ParameterDescriptor(description=p.description, type=Parameter.Type.from_parameter_value(p.default).value,
                            read_only=with_range)
    if with_range and p.range is not None:
        lo, hi = p.range
        if isinstance(p.default, bool):
            pass
        elif isinstance(p.default, int):
            d.integer_range = [IntegerRange(from_value=int(lo), to_value=int(hi), step=1)]
        else:
            d.floating_point_range = [FloatingPointRange(from_value=float(lo), to_value=float(hi), step=0.0)]
    return d


def declare(node: Node, table: list[Param]) -> dict[str, Any]:
    """Declare every parameter of ``table`` once; returns name -> value. A mistyped or out-of-range
    value (from --ros-args or a params file), or a parameter the node does not have, raises
    ParameterError naming the parameter and what it accepts.

    Each parameter is declared with its type but without range (a decimal one with dynamic typing,
    so that an integer is accepted), checked here, then given its full descriptor (static type,
    range) for ``ros2 param describe``. Later ``ros2 param set`` of an integer on a decimal
    parameter is converted too."""
    from fwuav_sim.model.params import ParameterError

    values = {}
    for p in table:
        loose = ParameterDescriptor(description=p.description, dynamic_typing=True) if p.decimal \
            else _descriptor(p, with_range=False)
        try:
            raw = node.declare_parameter(p.name, p.default, loose).value
        except ParameterException:  # a value of another type
            override = getattr(node, "_parameter_overrides", {}).get(p.name)
            got = f", got {override.value!r}" if override is not None else ""
            raise ParameterError(f"{p.name}: must be {p.kind()}{got}") from None
        except TypeError as exc:  # e.g. a list of mixed types in a params file
            raise ParameterError(f"{p.name}: must be {p.kind()}: {exc}") from None
        value = p.check(raw)
        if value is not raw:
            node.set_parameters([Parameter(p.name, value=value)])
        node.set_descriptor(p.name, _descriptor(p))
        values[p.name] = value
    check_params_files_apply(node)
    decimal = {p.name for p in table if p.decimal}
    node.add_pre_set_parameters_callback(lambda params: [_as_double(q) if q.name in decimal else q for q in params])
    unknown = sorted(n for n in getattr(node, "_parameter_overrides", {}) if not node.has_parameter(n)
                     and not n.startswith("qos_overrides."))
    shared = [n for n in unknown if n in wildcard_parameter_names()]
    if shared:  # a '/**:' section for several nodes: not this node's, ignored as rcl does
        node.get_logger().warning(f"ignoring parameters this node does not have, from a shared (wildcard) params section: {', '.join(shared)}")
    unknown = [n for n in unknown if n not in shared]
    if unknown:  # a typo given to this node (-p or its own section): refused, not silently ignored
        raise ParameterError(f"{unknown[0]}: no such parameter of {node.get_name()} "
                             f"(its parameters: {', '.join(p.name for p in table)})")
    return values


def _as_double(q: Parameter) -> Parameter:
    if q.type_ == Parameter.Type.INTEGER:
        return Parameter(q.name, Parameter.Type.DOUBLE, float(q.value))
    return q


def fail(node_name: str, message: str, code: int = 2) -> int:
    print(f"{node_name}: {message}", file=sys.stderr, flush=True)
    return code


def spin_for(executor, seconds: float, done=None, stop: StopFlag | None = None) -> None:
    """Serve callbacks for up to ``seconds``, returning early once ``done()`` or a stop request."""
    import time

    end = time.monotonic() + seconds
    while not (done and done()) and not (stop and stop.requested):
        left = end - time.monotonic()
        if left <= 0:
            break
        executor.spin_once(timeout_sec=min(left, 0.05))


#: The longest wait at exit for the subscribers to acknowledge every reliable sample [s] (drain): a safety
#: net; a recorder on this host acknowledges a few thousand samples in well under a second.
DRAIN_TIMEOUT_S = 60.0


def drain(node: Node, publishers, timeout_s: float = DRAIN_TIMEOUT_S) -> list[str]:
    """Wait until every reliable publisher's samples are acknowledged by its subscribers (DDS, no spinning
    needed), up to ``timeout_s`` in all; the topics still unacknowledged then, said in one warning. Before
    exiting a node that published what a recorder must keep: a fixed linger of 0.5 s lost the last 158 of
    301 samples of one topic of a replay to a recorder on a busy machine."""
    import time

    from rclpy.duration import Duration

    end, late = time.monotonic() + timeout_s, []
    for pub in publishers:
        left = max(0.0, end - time.monotonic())
        if not pub.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9))):
            late.append(pub.topic_name)
    if late:
        node.get_logger().warning(f"not every sample was acknowledged within {timeout_s:g} s on {', '.join(late)}")
    return late


def run_node(argv: list[str] | None, name: str, factory, errors: tuple = ()) -> int:
    """The main() of a node with ``run(stop) -> int``: start rclpy, build the node (invalid
    parameters -> exit 2 with the message), run it, always shut down."""
    from fwuav_sim.model.params import ParameterError

    try:
        stop = init(argv)
    except ParameterError as exc:
        return fail(name, f"invalid ROS arguments: {exc}")
    try:
        node = factory()
    except (ParameterError, *errors) as exc:
        rclpy.try_shutdown()
        return fail(name, f"invalid parameter: {exc}")
    try:
        return node.run(stop)
    finally:
        if stop.requested:  # said in the node's log: a launcher tells a node stopped from outside from a failure
            node.get_logger().info(f"{STOPPED_BY}{stop.signal_name}")
        node.destroy_node()
        rclpy.try_shutdown()

