"""The figures the docs attribute to a command, where each comes from, and how to record the costly ones.

Every figure named in CLAIMS is either computed here (a deterministic in-process flight: the code the
demo flies over DDS, tests/test_demo.py checks the two equal) or read from the command's own output kept
in docs/ (a campaign's folder, docs/campaign/NAME: its table runs.parquet, summary.json and figures).
tests/test_docs_figures.py checks that each claim's page shows the figure as computed today, that each
recorded campaign is the documented command's output under today's settings (its summary is its table's,
sampled rows fly again to the same bits), so that a change to a result fails until every page that
states it is updated and the costly outputs are recorded again:

    ./fwuav exec -- python tests/docs_figures.py record rt-mpc-60 poincare-60   # re-run the documented campaigns
    ./fwuav exec -- python tests/docs_figures.py show                            # every claim with today's figures

Timing figures (solve times, real-time factors, runs per minute) are measurements of a machine, not
results: they are not claims here; the docs name the CPU and load beside each.
"""
from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CAMPAIGN_DIR = ROOT / "docs" / "campaign"
EXAMPLE = "examples/poincare_feedback.py:PoincareFeedback"

#: The recorded campaigns: NAME -> the documented ./fwuav campaign arguments (without -o).
CAMPAIGNS = {
    "rt-mpc-60": ["--runs", "60"],
    "mpc-60": ["--controller", "mpc", "--runs", "60"],
    "poincare-60": ["--controller", EXAMPLE, "--runs", "60"],
    "open-loop-200": ["--controller", "open-loop", "--runs", "200"],
    "learned-300": ["--controller", "learned", "--runs", "300", "--seed", "1"],
}
#: Campaigns whose sampled runs are flown again by the test (the two-period MPC takes ~30 s a run).
REFLOWN = ("rt-mpc-60", "poincare-60", "open-loop-200", "learned-300")


# -- figures computed here -------------------------------------------------------------------------

def _flight(controller: str, periods: int, variant: str = "paper", substeps: int = 100, reference: str | None = None,
            **options) -> list[float]:
    """The weighted error at every boundary of the demo's flight (the paper's initial state on the
    variant's reference orbit, or the paper's perturbation of ``reference``'s) under ``controller``, flown
    in-process."""
    from fwuav_sim.scenario import REFERENCE, load_scenario
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.registry import make_controller
    from fwuav_mpc.ros.demo import demo_scenario

    with tempfile.TemporaryDirectory() as tmp:
        scenario = load_scenario(str(demo_scenario(Path(tmp), variant, periods, reference=reference)))
    setup = ControlSetup(reference=reference or REFERENCE[variant], variant=variant, substeps_per_period=substeps)
    if controller == "example":
        sys.path.insert(0, str(ROOT / "examples"))
        from poincare_feedback import PoincareFeedback

        ctl = PoincareFeedback(setup)
    else:
        ctl = make_controller(controller, setup, **options)
    return fly(ctl, periods, scenario).errors


@lru_cache(maxsize=None)
def figure(name: str) -> list[float]:
    """The values of a figure by name (FIGURES)."""
    return FIGURES[name]()


def _campaign_fractions(name: str, outcome: str) -> list[float]:
    summary = json.loads((CAMPAIGN_DIR / name / "summary.json").read_text())
    return [s[f"fraction_{outcome}"] for s in summary["per_scale"]]


def _campaign_medians(name: str) -> list[float]:
    """The median final error per scale over the runs still inside the envelope (summary.json)."""
    summary = json.loads((CAMPAIGN_DIR / name / "summary.json").read_text())
    return [s["error_by_period"][-1]["median"] for s in summary["per_scale"]]


def _campaign_bound(name: str) -> list[float]:
    return [json.loads((CAMPAIGN_DIR / name / "summary.json").read_text())["ultimate_bound"]["value"]]


def _table1_J() -> list[float]:
    from fwuav_sim.scenario import load_scenario
    from fwuav_sim.studies.report import FINE_SUBSTEPS
    from fwuav_sim.studies.sensitivity import hover_cost

    return [hover_cost(load_scenario(n), FINE_SUBSTEPS) for n in ("hover_abdomen", "hover_no_abdomen")]


#: name -> values. Flights: the weighted error at boundaries 0, 1, ... (index k = kT).
FIGURES = {
    "rt-mpc": lambda: _flight("rt-mpc", 10),
    "rt-mpc 200 substeps": lambda: _flight("rt-mpc", 10, substeps=200),
    "rt-mpc 400 substeps": lambda: _flight("rt-mpc", 10, substeps=400),
    "rt-mpc consistent": lambda: _flight("rt-mpc", 10, "consistent"),
    "rt-mpc 5 iterations": lambda: _rt_mpc(iterations=5),
    "rt-mpc 2 iterations": lambda: _rt_mpc(iterations=2),
    "rt-mpc lam 0.1": lambda: _rt_mpc(lam=0.1),
    "rt-mpc lam 0.01": lambda: _rt_mpc(lam=0.01),
    "rt-mpc difference Jacobian": lambda: _rt_mpc(jacobian="difference"),
    "rt-mpc 8 directions": lambda: _rt_mpc(directions=8),
    "mpc": lambda: _flight("mpc", 6),
    "mpc consistent": lambda: _flight("mpc", 6, "consistent"),
    "example": lambda: _flight("example", 6),
    "learned": lambda: _flight("learned", 6),
    "open-loop": lambda: _flight("open-loop", 2),
    "Table 1 J": _table1_J,
    **{f"rt-mpc forward {v:g}": (lambda v=v: _forward(v)) for v in (0.1, 0.3, 0.5, 0.8, 1.0)},
    "mpc forward 0.1": lambda: _forward(0.1, "mpc"),
    "example forward 0.1": lambda: _forward(0.1, "example"),
    "path test": lambda: _path_test(),
    **{f"{name} {outcome}": (lambda n=name, o=outcome: _campaign_fractions(n, o))
       for name in CAMPAIGNS for outcome in ("stabilised", "left_envelope")},
    **{f"{name} median": (lambda n=name: _campaign_medians(n)) for name in CAMPAIGNS},
    **{f"{name} bound": (lambda n=name: _campaign_bound(n)) for name in CAMPAIGNS},
}


def _forward(v_mps: float, controller: str = "rt-mpc") -> list[float]:
    """A controller's weighted errors from the paper's perturbation of the shipped family's orbit of v_mps
    forward, as ``./fwuav demo --reference`` flies it (6 periods, in-process)."""
    return _flight(controller, 6, reference=f"family/orbit_paper_varying_vx+{v_mps:.2f}_vz+0.00")


PATH_TEST = ("path:\n  - hover: 2\n  - to: [0.2, 0.0, 0.0]\n    speed: 0.3\n  - hover: 2\n"
             "  - to: [0.2, 0.0, -0.1]\n    speed: 0.1\n  - hover: 3\n")


def _path_test() -> list[float]:
    """rt-mpc on the in-process test's path (fwuav_mpc/test/test_path_tracking.py), on the shipped family only: the
    hover ends' position errors, then the legs' largest cross-track distances [cm]."""
    from fwuav_sim.path import parse_path, path_report, plan_path
    from fwuav_sim.studies.family import Family
    from fwuav_mpc.control.controller import ControlSetup
    from fwuav_mpc.control.loop import fly
    from fwuav_mpc.control.registry import make_controller

    family = Family(dirs=(Family(compute=False).shipped,), compute=False)
    spec = parse_path(PATH_TEST, "test", family.T_s)
    plan = plan_path(spec, family.hover, family.T_s, family.orbit_for)
    flight = fly(make_controller("rt-mpc", ControlSetup()), len(plan.references), family.hover, plan=plan)
    segments = path_report(spec, plan, flight.x_m, 100)["segments"]
    return ([100 * s["position_error_m"] for s in segments if s["kind"] == "hover"]
            + [100 * s["max_cross_track_m"] for s in segments if s["kind"] == "to"])


def _rt_mpc(**options) -> list[float]:
    from fwuav_mpc.control.realtime import RealTimeOptions

    return _flight("rt-mpc", 10, options=RealTimeOptions(**options))


# -- claims -----------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Claim:
    """The page shows ``figure``'s values at ``pick`` (formatted with ``fmt``) as the numbers after
    ``anchor`` (the first ``skip`` of them left to other claims; text compared with line breaks as spaces
    and ``**`` bold marks dropped)."""

    page: str
    anchor: str
    figure: str
    pick: tuple[int, ...]
    fmt: str = ".4f"
    skip: int = 0  #: numbers after the anchor that belong to other claims

    def expected(self) -> list[str]:
        values = figure(self.figure)
        return [format(values[i], self.fmt) for i in self.pick]


def flat(text: str) -> str:
    """A page's text as claims read it: one line, single spaces, no bold marks."""
    return re.sub(r"\s+", " ", text.replace("**", ""))


#: A number as the pages write them (a decimal or a whole number; not a part of a word, a date or a version).
NUMBER = re.compile(r"(?<![\w.\-])\d+(?:\.\d+)?(?![\w.\-])")


def agrees(page: list[str], expected: list[str]) -> bool:
    """The page's numbers are the expected ones as values: "0" and "0.00", "0.107" and "0.1070" agree."""
    return len(page) == len(expected) and all(float(a) == float(b) for a, b in zip(page, expected))


def shown(claim: Claim) -> list[str]:
    """The numbers the page shows after the claim's anchor (as many as the claim picks)."""
    text = flat((ROOT / claim.page).read_text())
    at = text.find(claim.anchor)
    if at < 0:
        return []
    numbers = NUMBER.findall(text[at + len(claim.anchor): at + len(claim.anchor) + 800])
    return numbers[claim.skip: claim.skip + len(claim.pick)]


E36 = (3, 6)  # the errors at 3T and 6T, the paper's figures
T1_10 = tuple(range(1, 11))  # the errors at 1T .. 10T
S3 = (0, 1, 2)  # the three scales of the small preset
EXCERPT = "period t [ms] controlled uncontrolled 0 0.0"  # the demo's table, as it prints it
CLAIMS = [
    # the README: headline table, the demo's excerpt, the Python example
    Claim("README.md", "Table 1 orbits, J evaluated by this model (3201 samples) |", "Table 1 J", (0, 1), ".6f"),
    Claim("README.md", "weighted error at 3T / 6T from the paper's initial state |", "rt-mpc", E36),
    Claim("README.md", "the paper's two-period MPC (`mpc`): 3T / 6T; under refinement |", "mpc", E36),
    Claim("README.md", "stabilised at scales 0.25 / 0.5 / 1 | `rt-mpc`", "rt-mpc-60 stabilised", S3, ".2f"),
    Claim("README.md", "0.35; `mpc`", "mpc-60 stabilised", S3, ".2f"),
    Claim("README.md", "the default MPC on the same runs); compute per period |", "learned", E36),
    Claim("README.md", "the default MPC on the same runs); compute per period |", "learned-300 stabilised", S3, ".2f",
          skip=2),
    Claim("README.md", "campaign; compute per period |", "example", E36),
    Claim("README.md", "campaign; compute per period |", "poincare-60 stabilised", S3, ".2f", skip=2),
    Claim("README.md", EXCERPT, "rt-mpc", (0,)),
    Claim("README.md", EXCERPT, "open-loop", (0,), skip=1),
    *[Claim("README.md", f" {k} {t}", name, (k,), skip=skip) for k, t in ((1, "85.1"), (2, "170.1"))
      for name, skip in (("rt-mpc", 0), ("open-loop", 1))],
    Claim("README.md", " 3 255.2", "rt-mpc", (3,)),
    Claim("README.md", " 6 510.3", "rt-mpc", (6,)),
    Claim("README.md", "reaches", "example", (3,)),
    Claim("README.md", "print(flight.errors) # weighted error at each boundary:", "rt-mpc", (0,), ".3f"),
    Claim("README.md", "print(flight.errors) # weighted error at each boundary: 0.107 ...", "rt-mpc", (3,)),
    # the demo page: its excerpt and the ten-period table
    Claim("docs/demo.md", EXCERPT, "rt-mpc", (0,)),
    *[Claim("docs/demo.md", f" {k} {t}", "rt-mpc", (k,)) for k, t in ((1, "85.1"), (2, "170.1"), (3, "255.2"))],
    Claim("docs/demo.md", "| paper (Table 1), `rt-mpc` (the default; 2026-12-21, AMD EPYC) | 0.107 |", "rt-mpc", T1_10),
    Claim("docs/demo.md", "| paper (Table 1), `--controller mpc` | 0.107 |", "mpc", (1, 2, 3, 4, 5, 6)),
    Claim("docs/demo.md", "| consistent (`orbit_consistent_varying`), `rt-mpc` | 0.946 |", "rt-mpc consistent", T1_10),
    Claim("docs/demo.md", "| consistent (`orbit_consistent_varying`), `--controller mpc` | 0.946 |", "mpc consistent",
          (1, 2, 3, 4, 5, 6)),
    Claim("docs/demo.md", "the default controller reaches", "rt-mpc", E36),
    # the real-time MPC's table (docs/mpc.md) and its robustness rows
    *[Claim("docs/mpc.md", f"| {row} |", figure, T1_10) for row, figure in (
        ("default (orbit Jacobian, λ = 0.03, 3 iterations)", "rt-mpc"),
        ("default, 200 substeps", "rt-mpc 200 substeps"), ("default, 400 substeps", "rt-mpc 400 substeps"),
        ("5 iterations", "rt-mpc 5 iterations"), ("2 iterations", "rt-mpc 2 iterations"),
        ("λ = 0.1", "rt-mpc lam 0.1"), ("λ = 0.01", "rt-mpc lam 0.01"),
        ("a difference Jacobian every period (`jacobian=\"difference\"`, +12 rollouts)", "rt-mpc difference Jacobian"),
        ("8 directions", "rt-mpc 8 directions"))],
    Claim("docs/mpc.md", "| `rt-mpc` (default) |", "rt-mpc-60 stabilised", S3, ".2f"),
    Claim("docs/mpc.md", "| `rt-mpc` (default) |", "rt-mpc-60 left_envelope", S3, ".2f", skip=3),
    Claim("docs/mpc.md", "| `mpc` (two-period descent) |", "mpc-60 stabilised", S3, ".2f"),
    Claim("docs/benchmarks.md", "| `rt-mpc` |", "rt-mpc", (0, 1, 2, 3, 4, 5, 6)),
    # controllers: the example beside the built-in ones, and their campaigns
    Claim("docs/controllers.md", "| linear Poincaré feedback (the example) |", "example", (0, 1, 2, 3, 4, 5, 6)),
    Claim("docs/controllers.md", "| the real-time MPC (`rt-mpc`, the default) |", "rt-mpc", (0, 1, 2, 3, 4, 5, 6)),
    Claim("docs/controllers.md", "| the paper's two-period MPC (`mpc`) |", "mpc", (0, 1, 2, 3, 4, 5, 6)),
    Claim("docs/controllers.md", "| the learned controller (`learned`, [learned.md](learned.md)) |", "learned",
          (0, 1, 2, 3, 4, 5, 6)),
    *[c for name, anchor in (
        ("rt-mpc-60", "| the real-time MPC (`rt-mpc`, the default; [campaign/rt-mpc-60](campaign/rt-mpc-60/summary.json)) |"),
        ("mpc-60", "| the two-period MPC (`mpc`; [campaign/mpc-60](campaign/mpc-60/summary.json)) |"),
        ("poincare-60", "| linear Poincaré feedback ([campaign/poincare-60](campaign/poincare-60/summary.json)) |"))
      for c in (Claim("docs/controllers.md", anchor, f"{name} stabilised", S3, ".2f"),
                Claim("docs/controllers.md", anchor, f"{name} left_envelope", S3, ".2f", skip=3))],
    Claim("docs/controllers.md", "| the real-time MPC (`rt-mpc`, the default; [campaign/rt-mpc-60]"
          "(campaign/rt-mpc-60/summary.json)) |", "rt-mpc-60 median", S3, ".4f", skip=6),
    Claim("docs/controllers.md", "| the real-time MPC (`rt-mpc`, the default; [campaign/rt-mpc-60]"
          "(campaign/rt-mpc-60/summary.json)) |", "rt-mpc-60 bound", (0,), ".1f", skip=9),
    Claim("docs/controllers.md", "| the two-period MPC (`mpc`; [campaign/mpc-60](campaign/mpc-60/summary.json)) |",
          "mpc-60 bound", (0,), ".2f", skip=9),
    # the maneuvers page
    Claim("docs/maneuvers.md", "| hover (the README's headline) |", "rt-mpc", E36),
    *[Claim("docs/maneuvers.md", f"| {v:.1f} m/s |", f"rt-mpc forward {v:g}", E36) for v in (0.1, 0.3, 0.5, 0.8, 1.0)],
    Claim("docs/maneuvers.md", "| 0.1 m/s, `mpc` (hover: 0.0117 / 0.0083) |", "mpc forward 0.1", E36),
    Claim("docs/maneuvers.md", "| 0.1 m/s, the example (hover: 0.0170 / 0.0142) |", "example forward 0.1", E36),
    Claim("docs/maneuvers.md", "climb to [0.2, 0, −0.1] at 0.1, hover 3 (the test's, in-process) |", "path test",
          (0, 1, 2, 3, 4), ".2f"),
    # the campaigns page
    Claim("docs/campaigns.md", "same perturbations: stabilised", "rt-mpc-60 stabilised", S3, ".2f"),
    Claim("docs/campaigns.md", "at scales 0.25 / 0.5 / 1 (`mpc`:", "mpc-60 stabilised", S3, ".2f"),
    Claim("docs/campaigns.md", "runs that started below 1) is", "mpc-60 bound", (0,), ".2f"),
    # the learned controller's page
    Claim("docs/learned.md", "| learned (the shipped policy) |", "learned-300 stabilised", S3, ".2f"),
    Claim("docs/learned.md", "| learned (the shipped policy) |", "learned-300 left_envelope", S3, ".2f", skip=3),
    Claim("docs/learned.md", "Poincaré feedback:", "example", E36),
    # the model as implemented
    Claim("docs/model.md", "| J with E on 3201 points |", "Table 1 J", (0, 1), ".6f"),
    Claim("docs/model.md", "the default controller `rt-mpc`): the weighted error at the period boundaries goes",
          "rt-mpc", tuple(range(11)), ".4f", skip=0),
]


# -- recording the campaigns --------------------------------------------------------------------------

KEPT = ("runs.parquet", "campaign.json", "summary.json", "error_vs_period.png", "stabilised_vs_scale.png",
        "initial_vs_final.png")


def record(name: str) -> None:
    """Run the documented campaign NAME from scratch and keep its outputs in docs/campaign/NAME."""
    with tempfile.TemporaryDirectory(prefix=f"fwuav-{name}-") as tmp:
        out = Path(tmp) / name
        cmd = [str(ROOT / "fwuav"), "campaign", *CAMPAIGNS[name], "-o", str(out)]
        print("running:", " ".join(cmd[1:]), flush=True)
        subprocess.run(cmd, check=True, cwd=ROOT)
        target = CAMPAIGN_DIR / name
        shutil.rmtree(target, ignore_errors=True)
        target.mkdir(parents=True)
        for f in KEPT:
            shutil.copy(out / f, target / f)
    print(f"recorded {target}")


def main(argv: list[str]) -> int:
    if argv[:1] == ["record"] and all(n in CAMPAIGNS for n in argv[1:]) and argv[1:]:
        for name in argv[1:]:
            record(name)
        return 0
    if argv == ["show"]:
        for c in CLAIMS:
            ok = "ok" if agrees(shown(c), c.expected()) else "DIFFERS"
            print(f"{ok}: {c.page}: {c.anchor!r} -> {' / '.join(c.expected())} (page: {' / '.join(shown(c)) or 'none'})")
        return 0
    print(f"usage: docs_figures.py record NAME... ({', '.join(CAMPAIGNS)}) | show", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
