"""Fig. 4 of the paper from a demo run: the error components of the controlled flight (left) and
of the uncontrolled one (right), the Delta inputs, and the weighted error. No ROS."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fwuav_sim.tracking import rotation_vector

NAMES = (r"\Delta\phi_{ms}", r"\Delta\theta_{0s}", r"\Delta\phi_{mk}", r"\Delta\phi_{0s}", r"\Delta\theta_{0k}",
         r"\Delta\psi_{0k}")


AXES = ("x", "y", "z")
ANGLES = ("roll", "pitch", "yaw")
COLORS = ("C0", "C1", "C2")  # one colour per component, the same in every panel
STYLES = ("-", "--", ":")


def attitude_error_deg(R: np.ndarray, R_d: np.ndarray) -> np.ndarray:
    """Rotation angle of R_d^T R [deg], (N,)."""
    c = (np.einsum("nji,nji->n", R_d, R) - 1.0) / 2.0
    return np.rad2deg(np.arccos(np.clip(c, -1.0, 1.0)))


def attitude_error_rpy_deg(R: np.ndarray, R_d: np.ndarray) -> np.ndarray:
    """The rotation vector of R_d^T R in the desired body frame [deg], (N, 3): its components about the
    body x, y, z axes are the roll, pitch and yaw errors for small errors (log map of SO(3))."""
    return np.rad2deg(rotation_vector(R, R_d))


def _errors(t, x, R, x_dot, Omega, X_ref, S):
    k = np.arange(len(t)) % S
    Xd = X_ref[k]
    R_d = np.swapaxes(Xd[:, 3:12].reshape(-1, 3, 3), 1, 2)
    return {"x": (x - Xd[:, 0:3]) * 1e3, "R": attitude_error_rpy_deg(R, R_d), "v": x_dot - Xd[:, 12:15],
            "w": Omega - Xd[:, 15:18]}


ROWS = (("x", "position error $x - x_d$", "mm", AXES),
        ("R", "attitude error, log$(R_d^T R)$", "deg", ANGLES),
        ("v", r"velocity error $\dot x - \dot x_d$", "m/s", AXES),
        ("w", r"angular velocity error $\Omega - \Omega_d$", "rad/s", AXES))


def _components(ax, t_ms, e, names, title, unit, boundaries_ms):
    for j, name in enumerate(names):
        ax.plot(t_ms, e[:, j], color=COLORS[j], ls=STYLES[j], lw=1.3, label=name)
    for b in boundaries_ms:
        ax.axvline(b, color="0.6", lw=0.6, zorder=0)
    ax.set_title(title, fontsize=10)
    ax.set_ylabel(f"[{unit}]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=3, loc="best")


def figure_fig4(out: Path, ctrl: dict, err_c: np.ndarray, free: dict, err_u: np.ndarray, X_ref: np.ndarray,
                cmds: list, S: int, controller: str = "MPC") -> list[Path]:
    """ctrl, free: arrays t, x, R, x_dot, Omega of the controlled (recorded) and uncontrolled runs;
    err_c, err_u their weighted errors; X_ref (S, 18) the orbit; cmds the recorded commands;
    controller: its name in the titles and legends.

    fig4: one row per error (position [mm], attitude [deg], velocity [m/s], angular velocity
    [rad/s]), the controlled flight on the left and the uncontrolled one on the right (own scales:
    it departs by orders of magnitude), each component its own colour and line style with a
    legend; the last row holds the inputs Delta and the weighted error of both flights."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ec = _errors(ctrl["t"], ctrl["x"], ctrl["R"], ctrl["x_dot"], ctrl["Omega"], X_ref, S)
    tf = free["t"]
    ef = _errors(tf, free["x"], free["R"], free["x_dot"], free["Omega"], X_ref, S)
    t_ms, tf_ms = ctrl["t"] * 1e3, tf * 1e3
    bounds_ms = t_ms[::S]
    fig, ax = plt.subplots(5, 2, figsize=(13, 17), sharex="col")
    for i, (key, label, unit, names) in enumerate(ROWS):
        _components(ax[i, 0], t_ms, ec[key], names, f"({'abcd'[i]}) {label}: controlled ({controller})", unit, bounds_ms)
        _components(ax[i, 1], tf_ms, ef[key], names, f"({'abcd'[i]}') {label}: uncontrolled", unit,
                    tf_ms[::S])
    a = ax[4, 0]
    for c in cmds:
        knots = np.asarray(c.delta).reshape(6, -1)
        for j in range(6):
            a.plot(np.asarray(c.knot_times_s) * 1e3, knots[j], color=f"C{j}", ls=("-", "--")[j % 2],
                   marker=".", ms=3, lw=1.1, label=f"${NAMES[j]}$" if c is cmds[0] else None)
    a.set_ylabel(r"$\Delta$ [rad]")  # the unit of every command, flag and status line
    a.set_title(r"(e) control inputs $\Delta$ (the applied first period of each solve)", fontsize=10)
    a.grid(alpha=0.3)
    if cmds:
        a.legend(fontsize=8, ncol=3)
    a = ax[4, 1]
    a.semilogy(t_ms, err_c, color="C0", label=f"controlled ({controller})")
    a.semilogy(tf_ms, err_u, color="C3", ls="--", label="uncontrolled")
    a.semilogy(bounds_ms, err_c[::S], "o", color="C0", ms=4, label="controlled, period boundaries")
    a.set_ylabel(r"$\|W_x \circ (X - X_d)\|$ [-]")
    a.set_title("(f) weighted state error", fontsize=10)
    a.grid(alpha=0.3, which="both")
    a.legend(fontsize=8)
    for a in ax[4]:
        a.set_xlabel("t [ms]")
    fig.suptitle(f"Fig. 4: {controller} from the paper's initial state; grey lines: period boundaries", y=0.995)
    fig.tight_layout()
    paths = [out / "fig4.png", out / "fig4.svg"]  # whichever controller flew: its name is in the titles
    for p in paths:
        fig.savefig(p, dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.semilogy(t_ms, err_c, color="C0", label=f"controlled ({controller})")
    ax.semilogy(tf_ms, err_u, color="C3", ls="--", label="uncontrolled")
    ax.semilogy(bounds_ms, err_c[::S], "o", color="C0")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel(r"$\|W_x \circ (X - X_d)\|$ [-]")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    ax.set_title("weighted state error (dots: period boundaries)")
    for p in (out / "error.png", out / "error.svg"):
        fig.savefig(p, dpi=120, bbox_inches="tight")
        paths.append(p)
    plt.close(fig)
    return paths


def figure_path(out: Path, ctrl: dict, err_c: np.ndarray, plan, spec, cmds: list, S: int,
                controller: str = "rt-mpc") -> list[Path]:
    """A flown path (docs/maneuvers.md), as Fig. 4 shows a hover: (a) the x-z track (altitude -z up) with the
    path's straight legs, its points and the reference track (where each period's orbit starts); (b) the
    speed along the flight and each period's reference speed; (c) the weighted error against each period's
    reference; (d) the inputs Delta. ctrl: arrays t, x, x_dot of the recorded flight; plan, spec: the path's
    Plan and PathSpec (fwuav_sim.path); cmds: the recorded commands."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t_ms, x = ctrl["t"] * 1e3, ctrl["x"]
    points = np.array([np.zeros(3)] + spec.points())
    origins = np.array([r.origin_m for r in plan.references] + [plan.end_m])
    fig, ax = plt.subplots(4, 1, figsize=(10, 15))
    a = ax[0]
    a.plot(points[:, 0] * 100, -points[:, 2] * 100, "k--", lw=1, label="path (straight legs)")
    a.plot(points[:, 0] * 100, -points[:, 2] * 100, "ks", ms=6, mfc="none", label="path points")
    a.plot(origins[:, 0] * 100, -origins[:, 2] * 100, "o", color="C1", ms=3, label="reference: start of each period")
    a.plot(x[:, 0] * 100, -x[:, 2] * 100, color="C0", lw=1.2, label=f"flown ({controller}), every substep")
    a.set_xlabel("x [cm] (forward)")
    a.set_ylabel("-z [cm] (up)")
    a.set_aspect("equal", adjustable="datalim")
    a.grid(alpha=0.3)
    a.legend(fontsize=8)
    a.set_title("(a) track in the x-z plane", fontsize=10)
    a = ax[1]
    a.plot(t_ms, np.linalg.norm(ctrl["x_dot"], axis=1), color="C0", lw=1, label="|x_dot| flown")
    T_ms = (t_ms[S] - t_ms[0]) if len(t_ms) > S else 1.0
    speeds = [float(np.linalg.norm(r.velocity_mps)) for r in plan.references]
    a.step(np.arange(len(speeds) + 1) * T_ms, speeds + speeds[-1:], where="post", color="C1",
           label="reference mean speed of each period")
    a.set_ylabel("speed [m/s]")
    a.grid(alpha=0.3)
    a.legend(fontsize=8)
    a.set_title("(b) speed", fontsize=10)
    a = ax[2]
    a.semilogy(t_ms, err_c, color="C0", label="every substep")
    a.semilogy(t_ms[::S], err_c[::S], "o", color="C0", ms=3, label="period boundaries")
    a.set_ylabel(r"$\|W_x \circ (X - X_d)\|$ [-]")
    a.grid(alpha=0.3, which="both")
    a.legend(fontsize=8)
    a.set_title("(c) weighted error against each period's reference orbit", fontsize=10)
    a = ax[3]
    for c in cmds:
        knots = np.asarray(c.delta).reshape(6, -1)
        for j in range(6):
            a.plot(np.asarray(c.knot_times_s) * 1e3, knots[j], color=f"C{j}", ls=("-", "--")[j % 2], lw=1,
                   label=f"${NAMES[j]}$" if c is cmds[0] else None)
    a.set_ylabel(r"$\Delta$ [rad]")
    a.set_xlabel("t [ms]")
    a.grid(alpha=0.3)
    if cmds:
        a.legend(fontsize=8, ncol=3)
    a.set_title(r"(d) control inputs $\Delta$", fontsize=10)
    fig.suptitle(f"A path flown by {controller} (docs/maneuvers.md)", y=0.995)
    fig.tight_layout()
    paths = [out / "path.png", out / "path.svg"]
    for p in paths:
        fig.savefig(p, dpi=110)
    plt.close(fig)
    return paths
