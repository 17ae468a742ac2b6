"""Per-module counts of a mutmut results listing (mutation/run writes it: mutmut results --all true).

    python mutation/scores.py results.txt [sample.txt]   -> a Markdown table (over the sample's mutants): module, mutants, killed,
    survived, timeout, no tests, other, score = (killed + timeout) / (mutants - no tests)
"""
from __future__ import annotations

import collections
import sys


def module_of(name: str) -> str:
    parts = name.split(".")
    for i, p in enumerate(parts):
        if p.startswith("x_") or p.startswith("x\u01c1"):
            return ".".join(parts[:i])
    return name.rsplit(".", 1)[0]


def main(path: str, sample: str | None = None) -> None:
    keep = set(open(sample, encoding="utf-8").read().split()) if sample else None
    counts: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    for line in open(path, encoding="utf-8"):
        name, sep, status = line.strip().rpartition(": ")
        if not sep or "__mutmut_" not in name or (keep is not None and name not in keep):
            continue
        counts[module_of(name)][status] += 1
    total = collections.Counter()
    print("| module | mutants | killed | survived | timeout | no tests | other | score |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for module in sorted(counts) + ["all"]:
        c = total if module == "all" else counts[module]
        if module != "all":
            total.update(c)
        n = sum(c.values())
        main4 = c["killed"] + c["survived"] + c["timeout"] + c["no tests"]
        tested = n - c["no tests"]
        score = 100.0 * (c["killed"] + c["timeout"]) / tested if tested else float("nan")
        print(f"| {module} | {n} | {c['killed']} | {c['survived']} | {c['timeout']} | {c['no tests']} | "
              f"{n - main4} | {score:.1f} % |")


if __name__ == "__main__":
    main(*(sys.argv[1:] or ["results.txt"]))
