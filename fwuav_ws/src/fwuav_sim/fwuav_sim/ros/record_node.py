"""``ros2 run fwuav_sim record_node`` / ``./fwuav record -o DIR``: record fwuav topics to a bag.

Subscribes (serialized, no deserialization) to every fwuav topic and /clock from start-up, and to
any other topic under the recorded prefixes as it appears; writes a rosbag2 MCAP bag with
``bag.BagWriter``. SIGINT/SIGTERM close the bag (summary, index, metadata.yaml). Log and
publish times are simulation time (the last /clock received, as ``ros2 bag record
--use-sim-time``, and for the simulator's stamped streams their own stamp if later: see
``RecordNode.log_time_ns``) or wall time. Messages are taken in batches after one wait (``Drain``), not one per
executor callback.
"""
from __future__ import annotations

import struct
import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from fwuav_sim.ros import messages as ros_io
from fwuav_sim.ros import runtime as node_runtime
from fwuav_sim import topics
from fwuav_sim.bag import BagError, BagWriter, qos_dict
from fwuav_sim.model.params import ParameterError
from fwuav_sim.ros.runtime import Param

PARAMS = [
    Param("output", "", "bag directory to create (must not exist or be empty)"),
    Param("prefixes", topics.RECORD_PREFIXES, "record every topic whose name starts with one of these; a "
          "prefix without a leading / is in the recorder's namespace (fwuav/ under __ns:=/uav1 is /uav1/fwuav/)"),
    Param("time_source", "clock", "log time of each message: clock (simulation time: the last /clock, or a "
          "simulator stream's stamp if later) | wall"),
    Param("chunk_bytes", 262144, "close an MCAP chunk at this uncompressed size [bytes]", (1024, 1 << 30)),
    Param("chunk_seconds", 1.0, "close an MCAP chunk at the latest this long after its first message [s]",
          (0.01, 3600.0)),
    Param("compression", "lz4", "chunk compression: lz4 | none"),
    Param("discovery_period_s", 0.5, "how often to look for new topics [s]", (0.05, 60.0)),
]
#: rmw policy values as rosbag2 writes them. A remote writer's history and depth are not part of DDS
#: discovery (Fast DDS reports history unknown, depth 0): recorded as such, as rosbag2's own bags do.
_POLICY = {"history": {0: "system_default", 1: "keep_last", 2: "keep_all", 3: "unknown"},
           "reliability": {1: "reliable", 2: "best_effort"}, "durability": {1: "transient_local", 2: "volatile"}}


def _leading_time_ns(cdr: bytes) -> int:
    """The builtin_interfaces/Time that starts a serialized message: a rosgraph_msgs/Clock's clock, a
    std_msgs/Header's stamp (4-byte CDR encapsulation header, then int32 sec, uint32 nanosec)."""
    sec, nanosec = struct.unpack_from("<iI" if cdr[1] == 1 else ">iI", cdr, 4)
    return sec * 1_000_000_000 + nanosec


def _offered(node: Node, topic: str) -> list[dict]:
    out = []
    for info in node.get_publishers_info_by_topic(topic):
        q = info.qos_profile
        out.append(qos_dict(_POLICY["history"].get(int(q.history), "unknown"), q.depth,
                            _POLICY["reliability"].get(int(q.reliability), "reliable"),
                            _POLICY["durability"].get(int(q.durability), "volatile")))
    return out


#: Every subscription of the recorder keeps this many samples, whatever the publisher's depth: a
#: latched topic (markers, command: keep last 1) published every period would otherwise lose a sample
#: whenever the recorder takes it later than the next one arrives (a busy recorder lost 1-3 of 10
#: markers of a fast open-loop flight).
READER_DEPTH = 1000


def reader_qos(reliability: ReliabilityPolicy, durability: DurabilityPolicy) -> QoSProfile:
    """The recorder's subscription QoS: the publishers' reliability and durability, its own depth."""
    return QoSProfile(depth=READER_DEPTH, reliability=reliability, durability=durability)


class RecordNode(Node):
    def __init__(self) -> None:
        super().__init__("fwuav_recorder")
        v = node_runtime.declare(self, PARAMS)
        if not v["output"]:
            raise ParameterError("output: the bag directory is required")
        if v["time_source"] not in ("clock", "wall"):
            raise ParameterError(f"time_source: must be clock or wall, got {v['time_source']!r}")
        if v["compression"] not in ("lz4", "none"):
            raise ParameterError(f"compression: must be lz4 or none, got {v['compression']!r}")
        self.prefixes = [absolute_prefix(p, self.get_namespace()) for p in v["prefixes"]]
        self.sim_time = v["time_source"] == "clock"
        self.bag = BagWriter(v["output"], chunk_bytes=v["chunk_bytes"], chunk_seconds=v["chunk_seconds"],
                             compression="" if v["compression"] == "none" else v["compression"])
        self.last_clock_ns = 0
        self.last_log_ns = 0
        self.stamped: set[str] = set()  # recorded topics that are a simulator's SUBSTEP_STREAMS
        self.channels: dict[str, int] = {}
        self.types: dict[str, str] = {}
        self.subs = {}
        for name, (topic, msg_type) in ros_io.TOPICS.items():  # known topics: subscribed before any publisher
            full = self.resolve_topic_name(topic)
            if self._wanted(full):
                q = ros_io.QOS[name]
                self._subscribe(full, _type_name(msg_type), reader_qos(q.reliability, q.durability))
        self.create_timer(v["discovery_period_s"], self._discover)

    def _wanted(self, topic: str) -> bool:
        return any(topic.startswith(p) for p in self.prefixes)

    def _subscribe(self, topic: str, type_name: str, qos: QoSProfile) -> None:
        self.types[topic] = type_name
        if any(topic.endswith("/" + topics.TOPICS[k].name) and type_name == topics.TOPICS[k].type_name
               for k in topics.SUBSTEP_STREAMS):  # any vehicle's (/uav1/fwuav/body_state too)
            self.stamped.add(topic)
        cb = (lambda data, t=topic: self._on_message(t, data))  # Drain takes most; the executor, any between
        self.subs[topic] = self.create_subscription(ros_io.msg_class(type_name), topic, cb, qos, raw=True)

    def _discover(self) -> None:
        for topic, types in self.get_topic_names_and_types():
            if topic in self.subs or not self._wanted(topic) or len(types) != 1:
                continue
            offered = self.get_publishers_info_by_topic(topic)
            if not offered:
                continue
            latched = all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in offered)
            reliable = all(i.qos_profile.reliability == ReliabilityPolicy.RELIABLE for i in offered)
            qos = reader_qos(ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
                             DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)
            try:
                self._subscribe(topic, types[0], qos)
            except (ImportError, AttributeError) as exc:
                self.get_logger().warning(f"{topic}: type {types[0]} not importable, not recorded ({exc})")
                self.subs[topic] = None

    def log_time_ns(self, topic: str, data: bytes) -> int:
        """The log (and publish) time of a message just taken [ns]: with time_source clock, the simulation
        time the recorder knows to have been reached, the last /clock taken or, for a simulator's stamped
        stream (topics.SUBSTEP_STREAMS), the message's own stamp if later; never earlier than the previous
        message's. DDS does not order two topics' deliveries: a /clock can arrive a period or more after the
        body state published just after it (a fresh machine's CI: a body state of 0.147 s logged at 0.062 s;
        a three-process demo: 328 of 401 body states at one log time), and with the last /clock alone such
        messages were logged before they were published."""
        if topic == topics.topic("clock"):
            self.last_clock_ns = _leading_time_ns(data)
        if not self.sim_time:
            now = time.time_ns()
        elif topic in self.stamped:
            now = max(self.last_clock_ns, _leading_time_ns(data))
        else:
            now = self.last_clock_ns
        self.last_log_ns = max(self.last_log_ns, now)
        return self.last_log_ns

    def _on_message(self, topic: str, data: bytes) -> None:
        self.log_time_ns(topic, data)
        cid = self.channels.get(topic)
        if cid is None:
            cid = self.channels[topic] = self.bag.add_topic(topic, self.types[topic], _offered(self, topic))
        self.bag.write(cid, self.last_log_ns, data)  # publish time = log time (same clock)

    def close(self) -> None:
        self.bag.close()


def absolute_prefix(prefix: str, namespace: str) -> str:
    """A topic-name prefix in a node's namespace: 'fwuav/' in '/uav1' is '/uav1/fwuav/'; '/clock' stays."""
    if prefix.startswith("/"):
        return prefix
    return f"{namespace.rstrip('/')}/{prefix}"


def _type_name(msg_type) -> str:
    return f"{msg_type.__module__.split('.')[0]}/msg/{msg_type.__name__}"


#: Longest wait for a message before the recorder looks for a stop request (SIGINT/SIGTERM) [s].
STOP_POLL_S = 0.1
#: How often the executor serves the node's timer (topic discovery) and parameter services [s]: the
#: messages themselves are taken by Drain, not the executor.
SERVICE_PERIOD_S = 0.05
#: Longest final drain at a stop [s] (a safety net: the queues hold at most READER_DEPTH each).
FINAL_DRAIN_S = 5.0


class Drain:
    """Takes every waiting message of the recorder's subscriptions after one wait: one rcl wait set over the
    subscriptions, then ``take_message`` until each is empty. An executor takes one message per wait and
    runs Python around each (measured here, AMD EPYC: ~30 us of recorder CPU per message with rclpy's
    EventsExecutor, ~3 us this way), and the simulator publishes ~700 messages a period (docs/benchmarks.md,
    the node section). Uses rclpy's wait set binding (``_rclpy.WaitSet``, as rclpy's own executors do)."""

    def __init__(self, node: "RecordNode") -> None:
        from rclpy.impl.implementation_singleton import rclpy_implementation

        self.node, self._rclpy = node, rclpy_implementation
        self.subs: list = []
        self.wait_set = None

    def _refresh(self) -> None:
        subs = [(topic, sub) for topic, sub in self.node.subs.items() if sub is not None]
        if len(subs) != len(self.subs) or self.wait_set is None:
            clock = topics.topic("clock")
            self.subs = sorted(subs, key=lambda ts: ts[0] != clock)  # /clock first: see take
            self.wait_set = self._rclpy.WaitSet(len(subs), 0, 0, 0, 0, 0, self.node.context.handle)

    def take(self, timeout_s: float) -> int:
        """Wait up to ``timeout_s`` for a message, then record every waiting one; returns how many. The
        queues are taken one message each in turn, /clock first (round_robin): a message's log time is the
        last /clock taken, and a recorder behind by hundreds of messages that emptied one queue after the
        other gave the body states of a whole flight the log time of its first /clock (found by a user's
        Ctrl-C in the demo: 520 of 601 body states at one log time)."""
        self._refresh()
        ws, taken = self.wait_set, 0
        with self.node.context.handle:
            ws.clear_entities()
            for _, sub in self.subs:
                ws.add_subscription(sub.handle)
            ws.wait(int(timeout_s * 1e9))
            ready = set(ws.get_ready_entities("subscription"))
            takers = [(topic, self._taker(sub)) for topic, sub in self.subs if sub.handle.pointer in ready]
            for topic, data in round_robin(takers):
                self.node._on_message(topic, data)
                taken += 1
        return taken

    @staticmethod
    def _taker(sub):
        def take_one():
            with sub.handle:
                got = sub.handle.take_message(sub.msg_type, True)
            return None if got is None else got[0]
        return take_one

    def take_all(self, limit_s: float = FINAL_DRAIN_S) -> int:
        """Record what is still waiting (at a stop: the publishers may be gone, their samples are here), up
        to ``limit_s`` (a safety net); returns how many."""
        end, total = time.monotonic() + limit_s, 0
        while time.monotonic() < end:
            n = self.take(0.0)
            if n == 0:
                break
            total += n
        return total


def round_robin(takers):
    """(topic, message) from ``takers`` [(topic, take_one)], one message of each queue in turn until every
    ``take_one()`` has returned None (that queue is then left alone)."""
    while takers:
        still = []
        for topic, take_one in takers:
            data = take_one()
            if data is not None:
                yield topic, data
                still.append((topic, take_one))
        takers = still


def main(argv: list[str] | None = None) -> int:
    try:
        stop = node_runtime.init(argv)
    except ParameterError as exc:
        return node_runtime.fail("record_node", f"invalid ROS arguments: {exc}")
    try:
        node = RecordNode()
    except (ParameterError, BagError) as exc:
        rclpy.try_shutdown()
        return node_runtime.fail("record_node", f"invalid parameter: {exc}")
    executor = rclpy.executors.SingleThreadedExecutor()  # the discovery timer and the parameter services
    executor.add_node(node)
    node.get_logger().info(f"recording to {node.bag.dir}")
    drain = Drain(node)
    served = 0.0
    try:
        while not stop.requested:
            drain.take(STOP_POLL_S)
            if time.monotonic() - served >= SERVICE_PERIOD_S:
                executor.spin_once(timeout_sec=0)
                served = time.monotonic()
    finally:
        drain.take_all()  # what arrived before the stop and is not taken yet (a recorder behind its publishers)
        node.close()
        counts = node.bag.message_counts()
        node.get_logger().info(f"closed {node.bag.mcap_path}: {sum(counts.values())} messages on {len(counts)} topics")
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
