"""A Foxglove layout for fwuav bags (plain Python, no ROS): ``write_layout(bag, path)``.

Import the JSON in Foxglove (Layouts > Import from file) with the bag open. Panels, in the layout
JSON format Foxglove exports (``configById`` + a ``layout`` split tree + ``globalVariables`` ...):

- 3D: the butterfly (``/fwuav/markers``, each body in its own TF frame, frame-locked: it flaps) seen in the ENU
  ``world`` frame of the simulator's TF (docs/ros2.md, "Frames and TF": upright, +z up), with a grid in
  that frame, and a path's reference track (``/fwuav/path``,
  nav_msgs/Path) in a bag that has one (docs/maneuvers.md);
- Plot: position error x - x_d [m] in ``fwuav_ned`` against the MPC's reference orbit
  (``/fwuav/tracking_error.position_error``, published by the simulator for every sample);
- Plot: attitude error log(R_d^T R) [rad] as roll, pitch, yaw (``/fwuav/tracking_error.attitude_error``)
  and the weighted error;
- Plot: the MPC's predicted horizon cost J (a weighted tracking error over the horizon) and
  J(Delta = 0), one point per period (``/fwuav/controller_status``);
- Plot: the six Delta of the current period against knot time (``/fwuav/command``; Delta is
  piecewise linear between the knots, so the plotted polyline is Delta(t) for that period);
- RawMessages: the last ``/fwuav/controller_status`` (solve time, iterations, outcome);
- Plot, in a bag flown in wind: the air's velocity w [m/s] in ``fwuav_ned`` (``/fwuav/wind``);
- Plot, in a bag flown on estimated state (docs/sensing.md): the pitch rate Omega_2 [rad/s] as the gyro
  measures it (``/fwuav/imu``), as the estimator has it at each boundary (``/fwuav/estimate/boundary_state``)
  and as it is (``/fwuav/body_state``).

A bag recorded without the MPC node has no tracking error: those two plots stay empty there.
"""
from __future__ import annotations

import json
from pathlib import Path

from fwuav_sim.model.kinematics import DELTA_NAMES  # the order of WingKinematicsCommand.delta's rows
from fwuav_sim.topics import WORLD_FRAME, topic

DEFAULT_KNOTS = 11  # the MPC node's default n_s = 10 intervals
COLOURS = ("#4e98e2", "#f5774d", "#f7df71", "#61cbff", "#a395e2", "#6bd46b")
LAYOUT_FILE = "foxglove_layout.json"


def _series(path: str, label: str, colour: str) -> dict:
    return {"value": path, "enabled": True, "timestampMethod": "receiveTime", "label": label, "color": colour}


def _plot(title: str, series: list[dict], y_label: str, **extra) -> dict:
    return {"foxglovePanelTitle": title, "paths": series, "showLegend": True, "legendDisplay": "floating",
            "showPlotValuesInLegend": True, "showXAxisLabels": True, "showYAxisLabels": True, "isSynced": True,
            "xAxisVal": "timestamp", "yAxisLabel": y_label, "sidebarDimension": 240, **extra}


def layout(knots: int = DEFAULT_KNOTS, path: bool = False, wind: bool = False, sensing: bool = False) -> dict:
    """The layout document; ``knots`` = N_s + 1 values per Delta parameter in a command; ``path``: the 3D
    panel draws /fwuav/path too; ``wind``: a plot of /fwuav/wind beside the position error; ``sensing``: a plot
    of the pitch rate measured, estimated and true beside it."""
    three_d = {
        "foxglovePanelTitle": "butterfly in the world frame (ENU, +z up; TF from the simulator)",
        "followTf": WORLD_FRAME, "followMode": "follow-position",
        "scene": {"enableStats": False},
        "cameraState": {"distance": 0.35, "perspective": True, "phi": 60, "thetaOffset": 45,
                        "target": [0, 0, 0], "targetOffset": [0, 0, 0], "targetOrientation": [0, 0, 0, 1],
                        "fovy": 45, "near": 0.001, "far": 100},
        "transforms": {},
        "topics": {topic("markers"): {"visible": True},
                   **({topic("path"): {"visible": True, "lineWidth": 0.004, "gradient": ["#f5774d", "#f5774d"]}}
                      if path else {})},
        "layers": {"grid": {"layerId": "foxglove.Grid", "instanceId": "grid", "label": "Grid", "visible": True,
                            "frameId": WORLD_FRAME, "size": 0.5, "divisions": 10, "lineWidth": 1,
                            "color": "#248eff", "position": [0, 0, 0], "rotation": [0, 0, 0]}},
    }
    position = _plot("position error x - x_d in fwuav_ned [m]", [
        _series(f"{topic('tracking_error')}.position_error.{a}", f"{a} ({d})", c)
        for a, d, c in zip("xyz", ("north", "east", "down"), COLOURS)], "position error [m]")
    attitude = _plot("attitude error log(R_d^T R) [rad] and the weighted error [-]", [
        _series(f"{topic('tracking_error')}.attitude_error.{a}", name, c)
        for a, name, c in zip("xyz", ("roll", "pitch", "yaw"), COLOURS)]
        + [_series(f"{topic('tracking_error')}.weighted_error", "weighted ||W_x o (X - X_d)||", COLOURS[3])],
        "error [rad], [-]")
    cost = _plot("MPC predicted horizon cost (weighted tracking error)", [
        _series(f"{topic('controller_status')}.cost", "J", COLOURS[0]),
        _series(f"{topic('controller_status')}.cost_at_zero", "J(Delta = 0)", COLOURS[1])], "J [-]")
    delta = _plot("Delta of the current period [rad] against knot time [s]", [
        _series(f"{topic('command')}.delta[{p * knots}:{(p + 1) * knots - 1}]", name, c)
        for p, (name, c) in enumerate(zip(DELTA_NAMES, COLOURS))], "Delta [rad]",
        xAxisVal="currentCustom", xAxisPath={"value": f"{topic('command')}.knot_times_s", "enabled": True},
        xAxisLabel="t [s]")
    status = {"foxglovePanelTitle": "controller status", "topicPath": topic("controller_status"),
              "diffEnabled": False, "diffMethod": "custom", "diffTopicPath": "", "showFullMessageForDiff": False,
              "expansion": "all"}
    ids = {"3D!fwuav": three_d, "Plot!position": position, "Plot!attitude": attitude, "Plot!delta": delta,
           "Plot!cost": cost, "RawMessages!status": status}
    errors = {"direction": "row", "first": "Plot!position", "second": "Plot!attitude"}
    if wind:
        ids["Plot!wind"] = _plot("wind: the air's velocity in fwuav_ned [m/s]", [
            _series(f"{topic('wind')}.vector.{a}", f"w {a} ({d})", c)
            for a, d, c in zip("xyz", ("north", "east", "down"), COLOURS)], "w [m/s]")
        errors = {"direction": "row", "first": "Plot!position",
                  "second": {"direction": "row", "first": "Plot!wind", "second": "Plot!attitude"}}
    if sensing:
        ids["Plot!sensing"] = _plot("pitch rate Omega_2: gyro, estimate at the boundaries, truth [rad/s]", [
            _series(f"{topic('imu')}.angular_velocity.y", "gyro", COLOURS[4]),
            _series(f"{topic('estimate_boundary_state')}.angular_velocity.y", "estimate", COLOURS[1]),
            _series(f"{topic('body_state')}.angular_velocity.y", "truth", COLOURS[0])], "Omega_2 [rad/s]")
        errors = {"direction": "row", "first": errors, "second": "Plot!sensing"}
    tree = {"direction": "row", "splitPercentage": 40, "first": "3D!fwuav",
            "second": {"direction": "column", "splitPercentage": 50,
                       "first": errors,
                       "second": {"direction": "row", "first": "Plot!delta",
                                  "second": {"direction": "column", "first": "Plot!cost",
                                             "second": "RawMessages!status"}}}}
    return {"configById": ids, "globalVariables": {}, "userNodes": {}, "playbackConfig": {"speed": 1},
            "layout": tree}


def knots_in_bag(bag: str | Path) -> int:
    """Delta knots per parameter of the first command in a bag (DEFAULT_KNOTS if it has none)."""
    from fwuav_sim.bag import decoded

    for _, msg in decoded(bag, {topic("command")}):
        return len(msg.knot_times_s)
    return DEFAULT_KNOTS


def has_path(bag: str | Path) -> bool:
    """Whether a bag holds a path's reference track (/fwuav/path)."""
    from fwuav_sim.bag import decoded

    return any(True for _ in decoded(bag, {topic("path")}))


def has_wind(bag: str | Path) -> bool:
    """Whether a bag was flown in wind (holds /fwuav/wind)."""
    from fwuav_sim.bag import BagReader

    return any(True for _ in BagReader(bag).messages({topic("wind")}))


def has_estimate(bag: str | Path) -> bool:
    """Whether a bag was flown on estimated state (holds /fwuav/estimate/boundary_state)."""
    from fwuav_sim.bag import BagReader

    return any(True for _ in BagReader(bag).messages({topic("estimate_boundary_state")}))


def write_layout(bag: str | Path, path: str | Path) -> Path:
    """Write the layout for a bag (its command size sets the Delta slices; a path's track if it has one; the
    wind if it was flown in wind; the pitch rate measured and estimated if it flew on the estimate) to ``path``."""
    path = Path(path)
    path.write_text(json.dumps(layout(knots_in_bag(bag), has_path(bag), has_wind(bag), has_estimate(bag)),
                               indent=1) + "\n")
    return path
