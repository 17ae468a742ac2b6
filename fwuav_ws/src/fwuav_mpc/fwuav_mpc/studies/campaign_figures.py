"""The campaign's figures and summary.json, from runs.parquet alone (``./fwuav campaign-plot``)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fwuav_mpc.studies.campaign_summary import OUTCOMES, strict_json, summarize

FIGURES = ("error_vs_period.png", "stabilised_vs_scale.png", "initial_vs_final.png")


def write_outputs(table, out: Path) -> dict:
    """summary.json and the three figures into ``out``; returns the summary."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    summary = summarize(table)
    (out / "summary.json").write_text(strict_json(summary))
    per_scale = summary["per_scale"]
    colors = plt.cm.viridis(np.linspace(0, 0.9, max(1, len(per_scale))))
    bound = summary["ultimate_bound"]["value"]

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for c, s in zip(colors, per_scale):
        band = [b for b in s["error_by_period"] if b["median"] is not None]
        if not band:
            continue
        k = [b["period"] for b in band]
        ax.plot(k, [b["median"] for b in band], color=c, label=f"scale {s['scale']:g} ({s['runs']} runs)")
        ax.fill_between(k, [b["p10"] for b in band], [b["p90"] for b in band], color=c, alpha=0.2, lw=0)
    if bound is not None:
        ax.axhline(bound, color="k", ls=":", lw=1, label=f"ultimate bound {bound:.3g}")
    ax.set_yscale("log")
    ax.set_xlabel("period k")
    ax.set_ylabel(r"$\|W_x \circ (X - X_d)\|$ at $t = kT$")
    ax.set_title("weighted error: median and 10-90 % band (runs inside the envelope)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / FIGURES[0], dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    x = [s["scale"] for s in per_scale]
    if "per_wind" in summary:  # the wind axis: the stabilised fraction against the scale, a line per wind
        for w in summary["per_wind"]:
            ax.plot([s["scale"] for s in w["per_scale"]], [s["fraction_stabilised"] for s in w["per_scale"]], "o-",
                    label=f"stabilised, wind {w['wind']}")
        ax.set_title("stabilised fraction against scale, per wind")
    else:
        for o, style in zip(OUTCOMES, ("o-", "s--", "^:", "d-.")):
            ax.plot(x, [s[f"fraction_{o}"] for s in per_scale], style, label=o.replace("_", " "))
    ax.set_xscale("log")
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel("perturbation scale")
    ax.set_ylabel("fraction of runs")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / FIGURES[1], dpi=120)
    plt.close(fig)

    cols = table.to_pydict()
    e0, ef = np.array(cols["initial_error"], float), np.array(cols["final_error"], float)
    outcome = np.array(cols["outcome"], dtype=object)
    fig, ax = plt.subplots(figsize=(5.5, 5))
    for o, mk in zip(OUTCOMES, ("o", "s", "x", "d")):
        m = (outcome == o) & np.isfinite(ef)
        if m.any():
            ax.scatter(e0[m], ef[m], s=12, marker=mk, label=o.replace("_", " "))
    left = outcome == "left_envelope"
    if left.any():
        ax.scatter(e0[left], np.full(left.sum(), np.nanmax(np.r_[ef[np.isfinite(ef)], e0]) * 2), s=12, marker="x",
                   color="r", label="left the envelope (drawn at the top)")
    lim = [np.nanmin(np.r_[e0, ef[np.isfinite(ef)]]) / 2, np.nanmax(np.r_[e0, ef[np.isfinite(ef)]]) * 4]
    ax.plot(lim, lim, "k:", lw=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("initial weighted error")
    ax.set_ylabel(f"weighted error after {summary['periods']} periods")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / FIGURES[2], dpi=120)
    plt.close(fig)
    return summary
