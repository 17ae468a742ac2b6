"""``ros2 run fwuav_sim replay_node`` / ``./fwuav replay DIR``: republish a recorded bag.

Publishers are created for every selected topic before the first message, with the recorded
QoS (reliability, durability). Messages go out in file order, paced by their log times at
``rate`` x real time (0 = as fast as possible), with /clock: the recorded one if the bag has it
and it is selected, else one synthesized at each new log time.
"""
from __future__ import annotations

import sys
import time

from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rosgraph_msgs.msg import Clock

from fwuav_sim.ros import runtime as node_runtime
from fwuav_sim.bag import BagError, BagReader
from fwuav_sim.model.params import ParameterError
from fwuav_sim.ros.runtime import Param
from fwuav_sim.ros.messages import msg_class, qos_profile, stamp
from fwuav_sim.topics import LATCHED_QOS, STREAM_QOS, topic

CLOCK = topic("clock")

PARAMS = [
    Param("bag", "", "bag directory (or .mcap file) to replay"),
    Param("rate", 1.0, "replay speed, multiple of recorded time; 0 = as fast as possible", (0.0, 1e6)),
    Param("topics", [""], "topics to replay; empty = all"),
    Param("loop", 1, "replay the bag this many times", (1, 1_000_000)),
    Param("wait_for_subscribers", 0, "before the first message, wait until every replayed topic has this many "
          "subscribers (1: a recorder started after the replay gets every message); 0 = start at once", (0, 1000)),
    Param("startup_timeout_s", 10.0, "longest wait for those subscribers [s]", (0.0, 3600.0)),
]


def _qos(profiles: list[dict]) -> QoSProfile:
    """The recorded publishers' reliability and durability, with the nodes' depths (topics.py)."""
    latched = bool(profiles) and all(p.get("durability") == "transient_local" for p in profiles)
    best_effort = any(p.get("reliability") == "best_effort" for p in profiles)
    return qos_profile((LATCHED_QOS if latched else STREAM_QOS)._replace(reliable=not best_effort))


class ReplayNode(Node):
    def __init__(self) -> None:
        super().__init__("fwuav_replay")
        v = node_runtime.declare(self, PARAMS)
        if not v["bag"]:
            raise ParameterError("bag: the bag directory is required")
        self.reader = BagReader(v["bag"])
        self.rate, self.loops = v["rate"], v["loop"]
        recorded = self.reader.topic_list()
        wanted = [t for t in v["topics"] if t]
        unknown = [t for t in wanted if t not in recorded]
        if unknown:
            raise ParameterError(f"topics: {unknown[0]} is not in the bag (recorded: {', '.join(sorted(recorded))})")
        self.selected = set(wanted or recorded)
        self.pubs = {t: self.create_publisher(msg_class(recorded[t].type_name), t, _qos(recorded[t].qos))
                     for t in sorted(self.selected)}
        self.synth_clock = CLOCK not in self.selected
        if self.synth_clock:
            self.pubs[CLOCK] = self.create_publisher(Clock, CLOCK, _qos([]))
        self.wait_subscribers, self.startup_timeout_s = v["wait_for_subscribers"], v["startup_timeout_s"]
        self.executor_ = SingleThreadedExecutor()
        self.executor_.add_node(self)

    def _spin_for(self, seconds: float, done=None, stop=None) -> None:
        node_runtime.spin_for(self.executor_, seconds, done, stop)

    def _subscribers(self) -> int:
        """The fewest subscribers of any replayed topic (a recorder subscribes to each of them; a /clock
        synthesized here is not a recorded topic and is not counted)."""
        return min(p.get_subscription_count() for t, p in self.pubs.items() if not (t == CLOCK and self.synth_clock))

    def _play_once(self, stop) -> int:
        wall0 = t0 = last_clock = None
        n = 0
        for m in self.reader.messages(self.selected):
            if stop.requested:
                break
            if t0 is None:
                wall0, t0 = time.monotonic(), m.log_time_ns
            if self.rate > 0:
                delay = wall0 + (m.log_time_ns - t0) * 1e-9 / self.rate - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
            if self.synth_clock and m.log_time_ns != last_clock:
                self.pubs[CLOCK].publish(Clock(clock=stamp(m.log_time_ns * 1e-9)))
                last_clock = m.log_time_ns
            self.pubs[m.topic].publish(m.data)  # serialized CDR, republished as is
            n += 1
        return n

    def run(self, stop) -> int:
        if self.wait_subscribers:
            self.get_logger().info(f"waiting up to {self.startup_timeout_s:g} s for {self.wait_subscribers} "
                                   f"subscriber(s) on every replayed topic (wait_for_subscribers 0: start at once)")
            self._spin_for(self.startup_timeout_s, lambda: self._subscribers() >= self.wait_subscribers, stop)
            if self._subscribers() < self.wait_subscribers:
                self.get_logger().warning(f"only {self._subscribers()} of {self.wait_subscribers} subscribers on "
                                          f"every replayed topic after {self.startup_timeout_s:g} s: starting anyway")
            self._spin_for(node_runtime.MATCH_GRACE_S, stop=stop)  # the subscribers match this writer too
        n = 0
        for _ in range(self.loops):
            n += self._play_once(stop)
        if self.reader.truncated:
            self.get_logger().warning(f"{self.reader.path}: the file ends inside a record (a recording cut short); "
                                      "replayed everything before it")
        self.get_logger().info(f"replayed {n} messages on {len(self.selected)} topics")
        node_runtime.drain(self, self.pubs.values(), 5.0 if stop.requested else node_runtime.DRAIN_TIMEOUT_S)
        return 0


def main(argv: list[str] | None = None) -> int:
    return node_runtime.run_node(argv, "replay_node", ReplayNode, (BagError,))


if __name__ == "__main__":
    sys.exit(main())
