"""A stand-in controller process: answers each period boundary of the simulator.

usage: stand_in_controller.py MODE PERIODS [SIM_LOG]
  good    answer period p with known_delta.knots(p)
  bad     send four malformed commands for each period (wrong period, wrong length, NaN,
          beyond the bound), each once the simulator has refused the one before (its
          "command refused" lines in the log files SIM_LOG.out / SIM_LOG.err; the command
          topic keeps the last one only), and nothing valid
  silent  offer the command topic but never publish
Prints "answered P" per period and "ready" once subscribed.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np
import rclpy

from fwuav_sim.ros import messages as ros_io
from fwuav_sim.scenario import load_scenario

import known_delta


def refusals(logs: list[Path]) -> int:
    """How many commands the simulator has refused so far, by its log lines."""
    return sum(f.read_text().count("command refused: ") for f in logs if f.exists())


def main() -> int:
    mode, periods = sys.argv[1], int(sys.argv[2])
    if mode == "bad" and len(sys.argv) < 4:
        print("bad: SIM_LOG (the simulator's log files without .out / .err) is required", file=sys.stderr)
        return 2
    sim_log = [Path(sys.argv[3] + ext) for ext in (".out", ".err")] if len(sys.argv) > 3 else []
    T = float(load_scenario("hover_abdomen").kinematics.T)
    rclpy.init()
    node = rclpy.create_node("stand_in_controller")
    topic, msg_type = ros_io.TOPICS["command"]
    pub = node.create_publisher(msg_type, topic, ros_io.QOS["command"])
    boundaries: list[tuple[int, float]] = []

    flying: set[int] = set()  # periods the simulator has begun to fly (a state past the boundary)

    def on_state(msg) -> None:
        if msg.substep_index == 0 and msg.period_index < periods:
            boundaries.append((msg.period_index, msg.time_s))
        elif msg.substep_index > 0:
            flying.add(msg.period_index)

    b_topic, b_type = ros_io.TOPICS["body_state"]
    node.create_subscription(b_type, b_topic, on_state, ros_io.QOS["body_state"])
    print("ready", flush=True)
    answered: set[int] = set()
    refused = 0  # bad commands published so far
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(answered) < periods:
        rclpy.spin_once(node, timeout_sec=0.05)
        for p, t in list(boundaries):
            if p in answered or mode == "silent":
                continue
            if mode == "good":
                pub.publish(ros_io.command_message(p, t, T, known_delta.knots(p), 0.0, t))
            else:
                good = known_delta.knots(p)
                nan = good.copy()
                nan[2, 4] = math.nan
                big = good.copy()
                big[0, 5] = 0.9
                for i, cmd in enumerate([ros_io.command_message(p + 7, t, T, good, 0.0, t),
                                         ros_io.command_message(p, t, T, good[:, :-1], 0.0, t),
                                         ros_io.command_message(p, t, T, nan, 0.0, t),
                                         ros_io.command_message(p, t, T, big, 0.0, t)]):
                    if i == 1:  # right knot times, one knot column short
                        cmd.knot_times_s = (t + np.arange(known_delta.N_S + 1) * T / known_delta.N_S).tolist()
                    pub.publish(cmd)
                    refused += 1
                    end = time.monotonic() + 120  # a safety net: the wait is for the simulator's refusal
                    while refusals(sim_log) < refused and time.monotonic() < end:
                        rclpy.spin_once(node, timeout_sec=0.05)
            answered.add(p)
            print(f"answered {p}", flush=True)
    end = time.monotonic() + 120  # good: stay until the simulator flies the last answer (a safety net)
    while mode == "good" and not answered <= flying and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
    node.destroy_node()
    rclpy.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
