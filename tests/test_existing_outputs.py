"""One policy for existing outputs (docs/commands.md, "Existing outputs"): every verb that writes
refuses, before any work and in one line, an output that exists already, unless --force; --force
replaces what the verb writes and nothing else. A campaign folder resumes (same settings), and a
bag is never replaced."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
CLI = ROOT / "cli" / "fwuav_cli.py"
OLD = b"an earlier output, not to be lost"
FORCE = "or --force to replace"


def fwuav(*args) -> list[str]:
    return [sys.executable, str(CLI), *map(str, args)]


def existing(path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(OLD)
    return path


# id -> (argv(tmp), the existing output (relative to tmp), message regex)
CASES = {
    "simulate_npz": (lambda t: fwuav("simulate", "hover_abdomen", "-o", t / "out.npz"), "out.npz",
                     r"-o/--output .*out\.npz: exists; give another name, " + FORCE),
    "simulate_csv": (lambda t: fwuav("simulate", "hover_abdomen", "-o", t / "new.npz", "--csv", t / "csv"), "csv/x.csv",
                     r"--csv .*csv: holds x\.csv from an earlier run; give another folder, " + FORCE),
    "plot": (lambda t: fwuav("plot", t, "-o", t / "figs"), "figs/fig2_flight.png",
             r"-o/--output .*figs: holds fig2_flight\.png from an earlier run; give another folder, " + FORCE),
    "hover": (lambda t: fwuav("hover", "--starts", 1, "-o", t / "orbit.yaml"), "orbit.yaml",
              r"-o/--output .*orbit\.yaml: exists; give another name, " + FORCE),
    "sensitivity_json": (lambda t: fwuav("sensitivity", "--json", t / "t2.json"), "t2.json",
                         r"--json .*t2\.json: exists; give another name, " + FORCE),
    "bench_json": (lambda t: fwuav("bench", "--only", "model", "--json", t / "b.json"), "b.json",
                   r"--json .*b\.json: exists; give another name, " + FORCE),
    "abdomen_study": (lambda t: fwuav("abdomen-study", "-o", t / "ab"), "ab/fig3_table1.svg",
                      r"-o/--output .*ab: holds fig3_table1\.svg from an earlier run; give another folder, " + FORCE),
    "demo": (lambda t: fwuav("demo", "-o", t / "d"), "d/scenario.yaml",
             r"-o/--output .*d: exists and is not empty; give a new or empty folder, or --force to replace an earlier "
             r"demo it holds"),
    "record": (lambda t: fwuav("record", "-o", t / "bag"), "bag/metadata.yaml", r"bag.*: exists and is not empty"),
    "campaign_other_files": (lambda t: fwuav("campaign", "-o", t / "c"), "c/notes.txt",
                             r"-o .*c: exists and is not a campaign directory"),
}


@pytest.mark.parametrize("case", CASES, ids=list(CASES))
def test_an_existing_output_is_refused_and_kept(case, tmp_path, ros_env):
    make_argv, rel, pattern = CASES[case]
    old = existing(tmp_path / rel)
    run = subprocess.run(make_argv(tmp_path), capture_output=True, text=True, env=ros_env, cwd=tmp_path, timeout=180)
    assert run.returncode == 2, run.stdout + run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in run.stderr, run.stderr
    assert re.search(pattern, lines[0]), f"{pattern!r} not in {lines[0]!r}"
    assert old.read_bytes() == OLD


def test_campaign_plot_redraws_its_own_folder_but_refuses_another_ones_outputs(tmp_path, ros_env):
    existing(tmp_path / "c" / "runs.parquet")  # checked before the table is read
    old = existing(tmp_path / "figs" / "summary.json")
    run = subprocess.run(fwuav("campaign-plot", tmp_path / "c", "-o", tmp_path / "figs"), capture_output=True, text=True,
                         env=ros_env, timeout=180)
    assert run.returncode == 2 and old.read_bytes() == OLD, run.stderr
    assert re.search(r"-o/--output .*figs: holds summary\.json from an earlier run; give another folder, " + FORCE,
                     run.stderr), run.stderr


def test_force_replaces_the_output_and_touches_nothing_else(tmp_path, ros_env):
    out, csv = existing(tmp_path / "out.npz"), tmp_path / "csv"
    mine = existing(csv / "mine.txt")
    existing(csv / "x.csv")
    run = subprocess.run(fwuav("simulate", "hover_abdomen", "-o", out, "--csv", csv, "--force"), capture_output=True,
                         text=True, env=ros_env, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    import numpy as np

    assert "t" in np.load(out) and (csv / "x.csv").read_bytes() != OLD
    assert mine.read_bytes() == OLD


def test_demo_force_removes_only_a_demos_outputs(tmp_path):
    from fwuav_mpc.ros.demo import check_demo_folder
    from fwuav_sim.outputs import OutputError

    d = tmp_path / "d"
    for rel in ("scenario.yaml", "summary.json", "bag/x.mcap", "logs/sim.log", "notes.txt"):
        existing(d / rel)
    check_demo_folder(d, force=True)
    assert sorted(p.name for p in d.iterdir()) == ["notes.txt"]
    (d / "scenario.yaml").unlink(missing_ok=True)
    with pytest.raises(OutputError, match="--force replaces only a demo's own outputs"):
        check_demo_folder(d, force=True)  # no demo there: the user's files are not touched
    assert (d / "notes.txt").read_bytes() == OLD
