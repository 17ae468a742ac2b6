"""A stand-in simulator that does not fly the commands: publishes the boundary of period 0 (the
hover orbit's initial state), waits for the MPC's commands for periods 0 and 1 (an MPC one period
ahead sends both), then publishes the boundary of period 1 as the same initial state, which is not
where period 0's command takes the body, and stays, serving it, until interrupted (the test reads the
node's verdict on boundary 1 first). Prints "commanded P" per command and "boundary 1 sent".
It publishes the boundaries on /fwuav/boundary_state, where a controller node reads them.

usage: stand_in_plant.py
"""
from __future__ import annotations

import sys
import time

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.qos import QoSProfile

from fwuav_msgs.msg import BodyState
from fwuav_sim.ros import messages as ros_io
from fwuav_sim.scenario import load_scenario


def boundary(period: int, t_s: float, state, substeps: int) -> BodyState:
    m = BodyState(substeps_per_period=substeps, period_index=period, substep_index=0, time_s=t_s)
    m.header.stamp = ros_io.stamp(t_s)
    m.position.x, m.position.y, m.position.z = state.x.reshape(3).tolist()
    m.attitude = state.R.reshape(3, 3).T.reshape(9).tolist()  # column-major, as the simulator
    m.velocity.x, m.velocity.y, m.velocity.z = state.x_dot.reshape(3).tolist()
    m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z = state.Omega.reshape(3).tolist()
    return m


def main() -> int:
    orbit = load_scenario("hover_abdomen")
    T, S = float(orbit.kinematics.T), orbit.substeps_per_period
    rclpy.init()
    node = rclpy.create_node("stand_in_plant")
    topic, msg_type = ros_io.TOPICS["boundary_state"]
    pub = node.create_publisher(msg_type, topic, ros_io.QOS["boundary_state"])
    commanded: set[int] = set()

    def on_command(msg) -> None:
        if msg.period_index not in commanded:
            commanded.add(msg.period_index)
            print(f"commanded {msg.period_index}", flush=True)

    c_topic, c_type = ros_io.TOPICS["command"]
    q = ros_io.QOS["command"]  # its reliability and durability, but every command kept, not the last only
    node.create_subscription(c_type, c_topic, on_command,
                             QoSProfile(depth=10, reliability=q.reliability, durability=q.durability))
    deadline = time.monotonic() + 120  # a safety net: every wait below is for a message
    while time.monotonic() < deadline and pub.get_subscription_count() < 1:
        rclpy.spin_once(node, timeout_sec=0.05)
    pub.publish(boundary(0, 0.0, orbit.state0, S))
    while time.monotonic() < deadline and not {0, 1} <= commanded:
        rclpy.spin_once(node, timeout_sec=0.05)
    pub.publish(boundary(1, T, orbit.state0, S))
    print("boundary 1 sent", flush=True)
    try:
        while time.monotonic() < deadline:  # until the test, which has the node's verdict, interrupts
            rclpy.spin_once(node, timeout_sec=0.05)
    except (KeyboardInterrupt, ExternalShutdownException):  # SIGINT: rclpy's handler or Python's
        pass
    node.destroy_node()
    rclpy.try_shutdown()
    return 0 if {0, 1} <= commanded else 1


if __name__ == "__main__":
    sys.exit(main())
