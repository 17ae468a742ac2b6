"""``./fwuav plot DIR -o FIGDIR``: the paper's Fig. 2 and Fig. 3 panels from a recording alone.

Reads the bag with mcap-ros2-support (the schemas inside the bag, no ROS needed), turns the
body-state, wing-state and diagnostics topics into arrays and draws PNG + SVG figures with units
on every axis. Downstrokes (the right wing's flapping angle increasing: the wing tip moves
towards +e3, down) are shaded.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from fwuav_sim.bag import BagError, decoded
from fwuav_sim.topics import topic

TOPIC_BODY, TOPIC_WING, TOPIC_DIAG = topic("body_state"), topic("wing_state"), topic("diagnostics")


def _v(m) -> list[float]:
    return [m.x, m.y, m.z]


def load_series(directory) -> dict[str, np.ndarray]:
    """Arrays by name from a bag: t [s], x, x_dot [m, m/s] (N,3), R (N,3,3), Omega (N,3) [rad/s],
    E [J]; wing t_w, euler_R, euler_L (M,3) [rad], theta_A [rad]; diagnostics t_d, tau (K,9) [N m],
    power (K,3) [W]. Rows sorted by time."""
    rows: dict[str, list] = {TOPIC_BODY: [], TOPIC_WING: [], TOPIC_DIAG: []}
    for m, msg in decoded(directory, set(rows)):
        if m.topic == TOPIC_BODY:
            rows[m.topic].append([msg.time_s, *_v(msg.position), *msg.attitude, *_v(msg.velocity),
                                  *_v(msg.angular_velocity), msg.energy])
        elif m.topic == TOPIC_WING:
            rows[m.topic].append([msg.time_s, msg.phi_r, msg.theta_r, msg.psi_r, msg.phi_l, msg.theta_l, msg.psi_l,
                                  msg.theta_a])
        else:
            rows[m.topic].append([msg.time_s, *_v(msg.torque_right), *_v(msg.torque_left), *_v(msg.torque_abdomen),
                                  msg.power_right, msg.power_left, msg.power_abdomen])
    if not rows[TOPIC_BODY]:
        raise BagError(f"{directory}: no {TOPIC_BODY} messages")
    b, w, d = (np.array(sorted(rows[k])) for k in (TOPIC_BODY, TOPIC_WING, TOPIC_DIAG))
    out = {"t": b[:, 0], "x": b[:, 1:4], "R": np.swapaxes(b[:, 4:13].reshape(-1, 3, 3), 1, 2),
           "x_dot": b[:, 13:16], "Omega": b[:, 16:19], "E": b[:, 19]}
    if len(w):
        out.update(t_w=w[:, 0], euler_R=w[:, 1:4], euler_L=w[:, 4:7], theta_A=w[:, 7])
    if len(d):
        out.update(t_d=d[:, 0], tau=d[:, 1:10], power=d[:, 10:13])
    return out


def body_pitch(R: np.ndarray) -> np.ndarray:
    """Pitch of the body [rad] (ZYX Euler angles: R = Rz Ry(theta) Rx; theta = asin(-R_31))."""
    return np.arcsin(np.clip(-R[:, 2, 0], -1.0, 1.0))


def downstrokes(t: np.ndarray, phi: np.ndarray) -> list[tuple[float, float]]:
    """Intervals [s] where the flapping angle increases (downstroke)."""
    down = np.diff(phi) > 0
    spans, start = [], None
    for k, d in enumerate(down):
        if d and start is None:
            start = t[k]
        elif not d and start is not None:
            spans.append((start, t[k]))
            start = None
    if start is not None:
        spans.append((start, t[-1]))
    return spans


def _shade(axes, spans) -> None:
    for ax in axes:
        for a, b in spans:
            ax.axvspan(a, b, color="0.9", zorder=0, lw=0)


def _save(fig, directory: Path, name: str) -> list[Path]:
    paths = [directory / f"{name}.png", directory / f"{name}.svg"]
    for p in paths:
        fig.savefig(p, dpi=130, bbox_inches="tight")
    return paths


def figure_flight(s: dict, directory: Path) -> list[Path]:
    """Fig. 2: position, velocity, body pitch and Omega_2, wing angles, abdomen angle."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 2, figsize=(11, 9), sharex=True)
    t_ms = s["t"] * 1e3
    for k, c in enumerate("123"):
        ax[0, 0].plot(t_ms, s["x"][:, k] * 1e3, label=f"$x_{c}$")
        ax[0, 1].plot(t_ms, s["x_dot"][:, k], label=rf"$\dot x_{c}$")
    ax[0, 0].set_ylabel("position [mm]")
    ax[0, 1].set_ylabel("velocity [m/s]")
    ax[1, 0].plot(t_ms, np.rad2deg(body_pitch(s["R"])), color="C3")
    ax[1, 0].set_ylabel(r"body pitch $\theta_B$ [deg]")
    ax[1, 1].plot(t_ms, s["Omega"][:, 1], color="C4")
    ax[1, 1].set_ylabel(r"$\Omega_2$ [rad/s]")
    spans = []
    if "t_w" in s:
        tw = s["t_w"] * 1e3
        for k, (name, sym) in enumerate((("phi", r"\phi"), ("theta", r"\theta"), ("psi", r"\psi"))):
            ax[2, 0].plot(tw, np.rad2deg(s["euler_R"][:, k]), label=f"${sym}_R$")
        ax[2, 1].plot(tw, np.rad2deg(s["theta_A"]), color="C5")
        spans = downstrokes(tw, s["euler_R"][:, 0])
    ax[2, 0].set_ylabel("right-wing angles [deg]")
    ax[2, 1].set_ylabel(r"abdomen $\theta_A$ [deg]")
    for a in ax.flat:
        a.grid(alpha=0.3)
        if a.get_legend_handles_labels()[0]:
            a.legend(loc="best", fontsize=8)
    for a in ax[-1]:
        a.set_xlabel("t [ms]")
    _shade(ax.flat, spans)
    fig.suptitle("Flight (Fig. 2 panels); downstrokes shaded")
    out = _save(fig, directory, "fig2_flight")
    plt.close(fig)
    return out


def figure_energy(s: dict, directory: Path) -> list[Path]:
    """Fig. 3: energy, joint powers P_R and P_A, torque magnitudes |tau_R| and |tau_A|."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(s["t"] * 1e3, s["E"] * 1e3, color="C0")
    ax[0].set_ylabel("energy E [mJ]")
    spans = downstrokes(s["t_w"] * 1e3, s["euler_R"][:, 0]) if "t_w" in s else []
    if "t_d" in s:
        td = s["t_d"] * 1e3
        ax[1].plot(td, s["power"][:, 0] * 1e3, label="$P_R$")
        ax[1].plot(td, s["power"][:, 2] * 1e3, label="$P_A$")
        ax[2].plot(td, np.linalg.norm(s["tau"][:, 0:3], axis=1) * 1e6, label=r"$|\tau_R|$")
        ax[2].plot(td, np.linalg.norm(s["tau"][:, 6:9], axis=1) * 1e6, label=r"$|\tau_A|$")
    ax[1].set_ylabel("joint power [mW]")
    ax[2].set_ylabel(r"torque magnitude [$\mu$N m]")
    ax[2].set_xlabel("t [ms]")
    for a in ax:
        a.grid(alpha=0.3)
        if a.get_legend_handles_labels()[0]:
            a.legend(loc="best", fontsize=8)
    _shade(ax, spans)
    fig.suptitle("Energy, power and torque (Fig. 3 panels); downstrokes shaded")
    out = _save(fig, directory, "fig3_energy")
    plt.close(fig)
    return out


#: What ``plot_bag`` writes into its folder.
PLOT_OUTPUTS = tuple(f"{stem}.{ext}" for stem in ("fig2_flight", "fig3_energy") for ext in ("png", "svg"))


def plot_bag(bag: str, output: str, force: bool = False) -> int:
    """Fig. 2 and Fig. 3 panels of the flight in ``bag`` into ``output`` (the work of ``./fwuav plot``)."""
    import matplotlib

    from fwuav_sim.outputs import OutputError, check_outputs

    matplotlib.use("Agg")
    try:
        out = check_outputs(output, "-o/--output", PLOT_OUTPUTS, force)
        s = load_series(bag)
    except (BagError, OSError, OutputError) as exc:
        print(f"fwuav plot: {exc}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    paths = figure_flight(s, out) + figure_energy(s, out)
    print(f"{len(s['t'])} body states, t = {s['t'][0]:.6g} .. {s['t'][-1]:.6g} s; wrote " +
          ", ".join(str(p) for p in paths))
    return 0
