"""One sample message of every fwuav_msgs type, with distinct non-default values in every field.

Used by the DDS round-trip test: one process publishes these, another records what it receives.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from builtin_interfaces.msg import Time
from fwuav_msgs import msg as fm
from geometry_msgs.msg import Vector3
from std_msgs.msg import Header


def _vec(a: float, b: float, c: float) -> Vector3:
    return Vector3(x=a, y=b, z=c)


def _header(sec: int, frame: str) -> Header:
    return Header(stamp=Time(sec=sec, nanosec=123456789 + sec), frame_id=frame)


def samples() -> dict[str, Any]:
    """Type name -> one message; every field differs from its default."""
    n_knots = 11
    return {
        "BodyState": fm.BodyState(
            header=_header(1, "fwuav_ned"), time_s=0.0851234567891, period_index=7, substep_index=42,
            substeps_per_period=100, position=_vec(-3.1e-4, 3.6e-4, -3.9e-4),
            attitude=np.arange(1.0, 10.0) / 7.0, velocity=_vec(-0.2412, 0.0100, -0.0787),
            angular_velocity=_vec(-0.0437, -2.2907, -0.0487), energy=-1.25e-7),
        "WingState": fm.WingState(
            header=_header(2, "fwuav_body"), time_s=1.5, period_index=3, substep_index=99,
            phi_r=0.5, theta_r=-0.6, psi_r=0.01, phi_l=0.51, theta_l=-0.61, psi_l=-0.02, theta_a=0.29),
        "Diagnostics": fm.Diagnostics(
            header=_header(3, "fwuav_body"), time_s=2.25, period_index=11, substep_index=5,
            torque_right=_vec(1e-6, 2e-6, 3e-6), torque_left=_vec(-1e-6, 2e-6, -3e-6),
            torque_abdomen=_vec(0.0, 4e-7, 0.0), power_right=1.5e-4, power_left=1.4e-4,
            power_abdomen=-2e-6, aero_force_right=_vec(1e-3, 2e-4, -3e-3),
            aero_force_left=_vec(1.1e-3, -2e-4, -3.1e-3), aero_moment_right=_vec(1e-5, 2e-5, 3e-5),
            aero_moment_left=_vec(-1e-5, 2.5e-5, -3e-5)),
        "WingKinematicsCommand": fm.WingKinematicsCommand(
            header=_header(4, "fwuav_body"), period_index=12, start_time_s=1.0206,
            knot_times_s=1.0206 + np.linspace(0.0, 0.085, n_knots),
            delta=np.sin(np.arange(6 * n_knots, dtype=float)) * 0.01, horizon_cost=0.0231),
        "ControllerStatus": fm.ControllerStatus(
            header=_header(5, "fwuav_body"), period_index=13, solve_time_s=3.25, iterations=17,
            cost=0.023, cost_at_zero=0.107, success=True, message="converged: gradient norm 1e-7"),
        "TrackingError": fm.TrackingError(
            header=_header(6, "fwuav_ned"), time_s=0.17, period_index=2, substep_index=3,
            position_error=_vec(1e-4, -2e-4, 3e-4), attitude_error=_vec(0.01, -0.02, 0.03),
            velocity_error=_vec(-0.1, 0.2, -0.3), angular_velocity_error=_vec(1.5, -2.5, 3.5), weighted_error=0.0338),
        "SimulatorInfo": fm.SimulatorInfo(
            header=_header(7, "fwuav_ned"), scenario="paper_initial", reference="hover_abdomen", variant="consistent",
            period_s=0.0850517, frequency_hz=11.7575390321, substeps_per_period=200, n_s=20, time_tolerance_s=1e-9,
            delta_bound_rad=0.45, sixth_control="psi_m", delta_rates="without", lockstep=True, real_time_factor=0.25, wait_first_command=True,
            command_timeout_s=12.5, on_timeout="stop", wait_for_controller_s=30.0),
    }


def to_plain(value: Any) -> Any:
    """A message as nested dicts and lists of Python scalars, field by field, for comparison."""
    if hasattr(value, "get_fields_and_field_types"):
        return {name: to_plain(getattr(value, name)) for name in value.get_fields_and_field_types()}
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (list, tuple)) or type(value).__name__ == "array":
        return [to_plain(v) for v in value]
    return value
