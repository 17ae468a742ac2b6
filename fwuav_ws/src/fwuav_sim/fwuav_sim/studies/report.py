"""The reports of `./fwuav sensitivity` (paper Table 2) and `./fwuav abdomen-study` (paper Fig. 3, §4.4). No ROS."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from fwuav_sim.scenario import ScenarioError, load_scenario
from fwuav_sim.model.kinematics import DELTA_NAMES
from fwuav_sim.studies.sensitivity import (ANTISYMMETRIC, CLEAN_EPS, PAPER_TABLE2, ROW_NAMES, SYMMETRIC,
                                           energy_and_power, hover_cost, published_zeros, table2)

HEADERS = {
    "clean": "clean derivative: central difference (+-{eps:g} rad) of the plain period mean of the aerodynamic "
             "force ({frame} frame, x 1e4 N/rad) and moment (body frame, about the body origin, x 1e5 N m/rad), "
             "each along its own perturbed one-period flight (docs/model.md §9)",
    "published": "published recipe (docs/model.md §9): least-squares slopes over eps in linspace(-0.1, 0.1, 50) of "
                 "positive/negative-part means over 501 samples of the perturbed flight, inertial force (x 1e4 "
                 "N/rad), body moment (x 1e5 N m/rad), the paper's zeros set by hand (computed value in [])",
}


def format_table2(values: np.ndarray, computed: np.ndarray | None = None) -> str:
    """Table 2 (paper units) with the paper's number beside each entry in (); with ``computed``, the
    value behind each hand-set zero in []."""
    zeros = published_zeros() if computed is not None else np.zeros((6, 6), bool)
    width = 24 if computed is not None else 16
    head = f"{'':>6}" + "".join(f"{n:>{width}}" for n in DELTA_NAMES)
    lines = [head]
    for i, name in enumerate(ROW_NAMES):
        cells = []
        for j in range(6):
            cell = f"{values[i, j]:.1f} ({PAPER_TABLE2[i, j]:.0f})"
            if zeros[i, j]:
                cell += f" [{computed[i, j]:+.1f}]"
            cells.append(f"{cell:>{width}}")
        lines.append(f"{'d' + name:>6}" + "".join(cells))
    return "\n".join(lines)


def sensitivity(args) -> int:
    import json

    from fwuav_sim.model.params import ParameterError

    from fwuav_sim.outputs import OutputError, check_new_file

    try:
        if args.json:
            check_new_file(args.json, "--json", bool(getattr(args, "force", False)))
        try:
            orbit = load_scenario(args.orbit)
        except ScenarioError as exc:
            raise ScenarioError(f"--orbit {exc}") from None
        values, computed = table2(orbit, args.recipe, args.frame)
    except (ScenarioError, ParameterError, OutputError) as exc:
        print(f"fwuav sensitivity: {exc}", file=sys.stderr)
        return 2
    print(f"Table 2 by the {HEADERS[args.recipe].format(eps=CLEAN_EPS, frame=args.frame)}")
    print(f"orbit {args.orbit} ({orbit.model.aero.variant} model, {orbit.substeps_per_period} substeps per period); "
          f"paper's value in ()")
    print(format_table2(values, computed if args.recipe == "published" else None))
    nz = PAPER_TABLE2 != 0
    print(f"largest deviation from the paper's non-zero entries: {np.abs(values - PAPER_TABLE2)[nz].max():.2f}")
    if args.recipe == "clean":
        sym, anti = values[:, list(SYMMETRIC)], values[:, list(ANTISYMMETRIC)]
        print(f"structural zeros: symmetric parameters -> |f2|, |M1|, |M3| <= {np.abs(sym[[1, 3, 5]]).max():.1e}; "
              f"antisymmetric -> |f1|, |f3|, |M2| <= {np.abs(anti[[0, 2, 4]]).max():.1e}")
    if args.json:
        doc = {"recipe": args.recipe, "orbit": str(args.orbit), "frame": args.frame,
               "rows": [f"d{n}" for n in ROW_NAMES], "columns": list(DELTA_NAMES),
               "units": ["1e4 N/rad"] * 3 + ["1e5 N m/rad"] * 3,
               "values": values.tolist(), "paper": PAPER_TABLE2.tolist()}
        if args.recipe == "published":
            doc["computed"] = computed.tolist()
        out = Path(args.json)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(doc, indent=1) + "\n")
        print(f"wrote {out}")
    return 0


PAPER_UNDULATION_CHANGE = -0.12  #: paper §4.4: "J is decreased by about 12 %" with undulation


def fig3(with_name: str, without_name: str, path_stem: Path) -> tuple[list[Path], float]:
    """Paper Fig. 3 panels (energy, joint power, torques) of two orbits; (files, relative change of J)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cases = {"with undulation": with_name, "without undulation": without_name}
    data, J = {}, {}
    for label, name in cases.items():
        orbit = load_scenario(name)
        data[label], J[label] = energy_and_power(orbit), hover_cost(orbit)
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for k, (label, d) in enumerate(data.items()):
        tn = d["t"] / (d["t"][-1] - d["t"][0])
        ls = "-" if k == 0 else "--"
        ax[0, 0].plot(tn, d["E"] * 1e3, ls, label=label)
        ax[0, 1].plot(tn, d["power"][:, 0] * 1e3, ls, label=f"$P_R$, {label}")
        ax[0, 1].plot(tn, d["power"][:, 2] * 1e3, ls, label=f"$P_A$, {label}")
        ax[1, 0].plot(tn, np.linalg.norm(d["tau"][:, 0], axis=1) * 1e6, ls, label=label)
        ax[1, 1].plot(tn, np.linalg.norm(d["tau"][:, 2], axis=1) * 1e6, ls, label=label)
    labels = (("energy E [mJ]", "joint power [mW]"), (r"$|\tau_R|$ [$\mu$N m]", r"$|\tau_A|$ [$\mu$N m]"))
    for i in range(2):
        for j in range(2):
            ax[i, j].set_ylabel(labels[i][j])
            ax[i, j].grid(alpha=0.3)
            ax[i, j].legend(fontsize=7)
    for a in ax[1]:
        a.set_xlabel("t / T [-]")
    change = (J["with undulation"] - J["without undulation"]) / J["without undulation"]
    fig.suptitle(f"Abdomen undulation (Fig. 3 panels), {with_name} vs {without_name}: J {J['with undulation']:.5f} "
                 f"with, {J['without undulation']:.5f} without ({change:+.1%})")
    paths = [path_stem.with_suffix(".png"), path_stem.with_suffix(".svg")]
    for p in paths:
        fig.savefig(p, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return paths, change


#: What ``abdomen_study`` writes into its folder.
ABDOMEN_OUTPUTS = tuple(f"{stem}.{ext}" for stem in ("fig3_table1", "fig3_optimized") for ext in ("png", "svg"))


def abdomen_study(args) -> int:
    """Paper Fig. 3 and Table 1 beside the paper: the figure of Table 1 (what the paper plots) and of
    the chosen optimized orbits, then Table 1's J as evaluated here and the optimized orbits' J."""
    from fwuav_sim.outputs import OutputError, check_outputs

    try:
        for flag, name in (("--with-orbit", args.with_orbit), ("--without-orbit", args.without_orbit)):
            try:
                load_scenario(name)
            except ScenarioError as exc:
                raise ScenarioError(f"{flag} {exc}") from None
        out = check_outputs(args.output, "-o/--output", ABDOMEN_OUTPUTS, bool(getattr(args, "force", False)))
    except (ScenarioError, OutputError) as exc:
        print(f"fwuav abdomen-study: {exc}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    print("Fig. 3 (paper §4.4; the paper: undulation lowers J by about 12 %):")
    for stem, (w, wo) in (("fig3_table1", ("hover_abdomen", "hover_no_abdomen")),
                          ("fig3_optimized", (args.with_orbit, args.without_orbit))):
        paths, change = fig3(w, wo, out / stem)
        print(f"  {w} vs {wo}: undulation changes J by {change:+.1%} ({'lowers' if change < 0 else 'raises'} "
              f"it); {', '.join(map(str, paths))}")
    print()
    print(table1_report())
    return 0


#: (scenario, published J) of paper Table 1 (docs/model.md §7)
TABLE1 = (("hover_abdomen", "with undulation", 0.078708), ("hover_no_abdomen", "abdomen fixed", 0.088974))
#: the optimized orbits shipped with fwuav (docs/model.md §7), by variant and abdomen
OPTIMIZED = (("paper", "orbit_paper_varying", "orbit_paper_fixed"),
             ("consistent", "orbit_consistent_varying", "orbit_consistent_fixed"))
FINE_SUBSTEPS = 3200  #: E sampled 16x finer than the published 201 points: J's |dE/dt| term converged


def table1_report() -> str:
    """Table 1 beside the paper, as evaluated here (the published 201-point J and J with E sampled
    finely), then the optimized genuine orbits of both variants with their refinement check."""
    from fwuav_sim.studies.hover import refinement_check

    lines = ["Table 1 (paper §4.3), the published orbits as evaluated here:",
             f"  {'orbit':<18}{'':<17}{'J (201 points)':>19}{f'J ({FINE_SUBSTEPS + 1} points)':>21}{'published':>11}"]
    for name, label, J_pub in TABLE1:
        orbit = load_scenario(name)
        J, J_fine = hover_cost(orbit, 200), hover_cost(orbit, FINE_SUBSTEPS)
        lines.append(f"  {name:<18}{label:<17}{J:>11.6f} {J / J_pub - 1:>+7.3%}{J_fine:>13.6f} "
                     f"{J_fine / J_pub - 1:>+7.3%}{J_pub:>11.6f}")
    lines += ["  Where the gap comes from: the flight is converged at 200 substeps (J on 201 samples of a",
              "  3200-step flight moves by <= 3e-6, 0.004 %); the 1e4 int|E| term is the same on 201 or 3201",
              "  points. It is the 1e3 sum|E_k+1 - E_k| term: on 201 points it misses the extrema of E between",
              "  samples (a sampled total variation is a lower bound). With E sampled finely J is the published",
              "  value to 2e-6 / 1e-6 (2 and 1 units of the published last digit).", "",
              "Optimized orbits (./fwuav hover, phi_K <= 0.95; each passes the refinement check at 1x/2x/4x):",
              f"  {'variant':<12}{'with undulation':>26}{'abdomen fixed':>26}{'undulation':>12}"]
    for variant, with_name, without_name in OPTIMIZED:
        cells, Js = [], []
        for name in (with_name, without_name):
            orbit = load_scenario(name)
            r = refinement_check(orbit.model, orbit.kinematics, orbit.state0, orbit.substeps_per_period)
            Js.append(r.J[0])
            cells.append(f"{r.J[0]:.6f} ({'genuine' if r.passed else 'NOT GENUINE'})")
        lines.append(f"  {variant:<12}{cells[0]:>26}{cells[1]:>26}{(Js[0] - Js[1]) / Js[1]:>+12.1%}")
    J_pub = [j for _, _, j in TABLE1]
    lines.append(f"  {'published':<12}{J_pub[0]:>26.6f}{J_pub[1]:>26.6f}{(J_pub[0] - J_pub[1]) / J_pub[1]:>+12.1%}"
                 f"  (paper: 'about {PAPER_UNDULATION_CHANGE:.0%}')")
    return "\n".join(lines)
