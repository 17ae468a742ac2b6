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


@pytest.mark.parametrize("verb, required", [("demo", []), ("simulate", ["hover_abdomen", "-o", "x.npz"]),
                                             ("campaign", ["-o", "c"]), ("sim", [])])
def test_a_misspelled_flag_prints_the_verbs_own_usage(verb, required):
    run = fwuav(verb, *required, "--perods", "3")
    assert run.returncode == 2
    assert run.stderr.startswith(f"usage: fwuav {verb} "), run.stderr
    assert f"fwuav {verb}: error: unrecognized arguments: --perods 3" in run.stderr, run.stderr
