"""The mutants of the sampled campaign (mutation/run --sample): evenly spaced over each module's
mutants in mutmut's order (mutants/**/*.meta), FRACTION of them, at least MINIMUM per module, so that
every module has a score; the real-time MPC's module at twice the fraction (issue #31). Deterministic:
the same code gives the same sample.

    python mutation/sample.py > mutation/sample.txt
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

FRACTION, MINIMUM = 0.10, 20
DOUBLE = ("src/fwuav_mpc/control/realtime.py.meta",)
HALF = ("src/fwuav_mpc/control/solver.py.meta",)  # the paper's MPC solver: 1,223 mutants of slow tests


def main() -> None:
    here = Path(__file__).resolve().parent / "mutants"
    for meta in sorted(here.glob("src/**/*.py.meta")):
        names = list(json.loads(meta.read_text())["exit_code_by_key"])
        rel = str(meta.relative_to(here))
        f = FRACTION * (2 if rel in DOUBLE else 0.5 if rel in HALF else 1)
        k = min(len(names), max(MINIMUM, round(f * len(names))))
        picks = sorted({round(i * (len(names) - 1) / max(1, k - 1)) for i in range(k)})
        for i in picks:
            print(names[i])
        print(f"{rel}: {len(picks)} of {len(names)}", file=sys.stderr)


if __name__ == "__main__":
    main()
