"""./fwuav exec -- CMD (the project's environment without a shell, for scripts and batch jobs) and a
verb's own usage on its own bad flags."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FWUAV = str(ROOT / "fwuav")


def fwuav(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([FWUAV, *args], capture_output=True, text=True, timeout=300, env=env)


def test_exec_runs_a_command_in_the_project_environment_from_a_bare_one(tmp_path):
    """From an environment without the workspace (no PYTHONPATH, no venv on PATH), the command sees
    the venv's python first on PATH, imports both packages, and DDS stays on this host."""
    bare = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "AMENT_PREFIX_PATH", "VIRTUAL_ENV")}
    bare["PATH"] = "/usr/bin:/bin"
    run = fwuav("exec", "--", "python", "-c", "import fwuav_sim, fwuav_mpc, os, sys; "
                "print(sys.executable); print(os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'])", env=bare)
    assert run.returncode == 0, run.stdout + run.stderr
    exe, dds = run.stdout.split()
    assert Path(exe).parent == ROOT / ".venv" / "bin" and dds == "LOCALHOST"


@pytest.mark.parametrize("argv, rc, err", [
    (["exec", "--", "bash", "-c", "exit 7"], 7, ""),  # the command's own exit status
    (["exec", "--", "no-such-command-fwuav"], 127, "fwuav exec: no-such-command-fwuav: command not found"),
    (["exec"], 2, "fwuav exec: no command given; usage: ./fwuav exec -- CMD [ARGS...]"),
])
def test_exec_exit_status(argv, rc, err):
    run = fwuav(*argv)
    assert run.returncode == rc, run.stdout + run.stderr
    assert err in run.stderr and "Traceback" not in run.stderr


@pytest.mark.parametrize("verb, required, meant", [("demo", [], " (did you mean --periods?)"),
                                                   ("simulate", ["hover_abdomen", "-o", "x.npz"], ""),
                                                   ("campaign", ["-o", "c"], " (did you mean --periods?)"),
                                                   ("sim", [], " (did you mean --periods?)")])
def test_a_misspelled_flag_is_refused_in_one_line_naming_the_option_meant(verb, required, meant):
    """A usage error is one line (no usage block): the verb, what is wrong, the nearest option if one is
    near (simulate has no --periods), where to read the rest; before any set-up."""
    run = fwuav(verb, *required, "--perods", "3")
    assert run.returncode == 2
    assert run.stderr == (f"fwuav {verb}: error: unrecognized arguments: --perods 3{meant}; "
                          f"./fwuav {verb} --help lists the options\n"), run.stderr


@pytest.mark.parametrize("argv, said", [
    (["demoo"], "fwuav: error: argument COMMAND: invalid choice: 'demoo' (choose from "),
    (["bench", "--only", "modle"], "fwuav bench: error: argument --only: invalid choice: 'modle' (choose from "),
    (["demo", "--periods", "0"], "fwuav demo: error: argument --periods: must be in [1, 1000], got 0; "),
    (["campaign", "-o", "c", "--xyzzy"], "fwuav campaign: error: unrecognized arguments: --xyzzy; ")])
def test_a_usage_error_is_one_line_with_the_nearest_choice(argv, said):
    run = fwuav(*argv)
    assert run.returncode == 2 and run.stderr.count("\n") == 1 and run.stderr.startswith(said), run.stderr
    meant = {"demoo": "demo", "modle": "model"}.get(argv[-1])
    assert (f"(did you mean {meant}?)" in run.stderr) == bool(meant), run.stderr
    assert "building" not in run.stderr
