"""Fig. 4 of the paper from a demo run: errors of the controlled flight (left axes) and of the
uncontrolled one (right axes), the Delta inputs, and the weighted error. No ROS."""
from __future__ import annotations

from pathlib import Path

import numpy as np

NAMES = (r"\Delta\phi_{ms}", r"\Delta\theta_{0s}", r"\Delta\phi_{mk}", r"\Delta\phi_{0s}", r"\Delta\theta_{0k}",
         r"\Delta\psi_{0k}")


def attitude_error_deg(R: np.ndarray, R_d: np.ndarray) -> np.ndarray:
    """Rotation angle of R_d^T R [deg], (N,)."""
    c = (np.einsum("nji,nji->n", R_d, R) - 1.0) / 2.0
    return np.rad2deg(np.arccos(np.clip(c, -1.0, 1.0)))


def _errors(t, x, R, x_dot, Omega, X_ref, S):
    k = np.arange(len(t)) % S
    Xd = X_ref[k]
    R_d = np.swapaxes(Xd[:, 3:12].reshape(-1, 3, 3), 1, 2)
    return {"v": x_dot - Xd[:, 12:15], "w": Omega - Xd[:, 15:18], "x": (x - Xd[:, 0:3]) * 1e3,
            "R": attitude_error_deg(R, R_d)}


def _twin(ax, t_ms, ctrl, free_t, free, label, unit):
    for j in range(ctrl.shape[1] if ctrl.ndim > 1 else 1):
        c = ctrl[:, j] if ctrl.ndim > 1 else ctrl
        ax.plot(t_ms, c, color="C0", alpha=1.0 - 0.25 * j, lw=1.2)
    ax.set_ylabel(f"{label}, controlled [{unit}]", color="C0")
    ax2 = ax.twinx()
    for j in range(free.shape[1] if free.ndim > 1 else 1):
        f = free[:, j] if free.ndim > 1 else free
        ax2.plot(free_t, f, color="C3", ls="--", alpha=1.0 - 0.25 * j, lw=1.0)
    ax2.set_ylabel(f"uncontrolled [{unit}]", color="C3")
    ax.grid(alpha=0.3)


def figure_fig4(out: Path, ctrl: dict, err_c: np.ndarray, free: dict, err_u: np.ndarray, X_ref: np.ndarray,
                cmds: list, S: int) -> list[Path]:
    """ctrl, free: arrays t, x, R, x_dot, Omega of the controlled (recorded) and uncontrolled runs;
    err_c, err_u their weighted errors; X_ref (S, 18) the orbit; cmds the recorded commands."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ec = _errors(ctrl["t"], ctrl["x"], ctrl["R"], ctrl["x_dot"], ctrl["Omega"], X_ref, S)
    tf = free["t"]
    ef = _errors(tf, free["x"], free["R"], free["x_dot"], free["Omega"], X_ref, S)
    t_ms, tf_ms = ctrl["t"] * 1e3, tf * 1e3
    fig, ax = plt.subplots(2, 2, figsize=(13, 8.5))
    _twin(ax[0, 0], t_ms, ec["v"], tf_ms, ef["v"], r"$\dot x - \dot x_d$", "m/s")
    ax[0, 0].set_title("(a) linear velocity error")
    _twin(ax[0, 1], t_ms, ec["w"], tf_ms, ef["w"], r"$\Omega - \Omega_d$", "rad/s")
    ax[0, 1].set_title("(b) angular velocity error")
    _twin(ax[1, 0], t_ms, np.column_stack([ec["x"], ec["R"]]), tf_ms, np.column_stack([ef["x"], ef["R"]]),
          r"$x - x_d$ [mm] and attitude error", "mm | deg")
    ax[1, 0].set_title("(c) position (3 curves) and attitude (angle of $R_d^T R$) error")
    for c in cmds:
        knots = np.asarray(c.delta).reshape(6, -1)
        for j in range(6):
            ax[1, 1].plot(np.asarray(c.knot_times_s) * 1e3, np.rad2deg(knots[j]), color=f"C{j}",
                          label=f"${NAMES[j]}$" if c is cmds[0] else None)
    ax[1, 1].set_ylabel(r"$\Delta$ [deg]")
    ax[1, 1].set_title(r"(d) control inputs $\Delta$ (applied first periods)")
    ax[1, 1].grid(alpha=0.3)
    if cmds:
        ax[1, 1].legend(fontsize=8, ncol=3)
    for a in ax[1]:
        a.set_xlabel("t [ms]")
    ax[0, 0].set_xlabel("t [ms]")
    ax[0, 1].set_xlabel("t [ms]")
    fig.suptitle("Fig. 4: MPC from the paper's initial state (controlled: blue, left axes; uncontrolled: red "
                 "dashed, right axes)")
    fig.tight_layout()
    paths = [out / "fig4_mpc.png", out / "fig4_mpc.svg"]
    for p in paths:
        fig.savefig(p, dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.semilogy(t_ms, err_c, color="C0", label="controlled (MPC)")
    ax.semilogy(tf_ms, err_u, color="C3", ls="--", label="uncontrolled")
    bt = np.arange(0, len(err_c), S)
    ax.semilogy(t_ms[bt], err_c[bt], "o", color="C0")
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
