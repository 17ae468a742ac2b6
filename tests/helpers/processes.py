"""Start fwuav nodes and test helpers as separate processes, with output captured to files."""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from fwuav_sim.ros.launch import ros_argv


class Proc:
    """One child process; stdout and stderr go to files in ``logdir``. The waits' default timeouts are
    safety nets, >= 100x what the awaited event takes here (a node's start-up, a short flight)."""

    def __init__(self, name: str, argv: list[str], env: dict, logdir: Path) -> None:
        self.name = name
        self.out_path, self.err_path = logdir / f"{name}.out", logdir / f"{name}.err"
        self._out, self._err = open(self.out_path, "w"), open(self.err_path, "w")
        self.popen = subprocess.Popen(argv, env=env, stdout=self._out, stderr=self._err)

    @classmethod
    def node(cls, name: str, module: str, params: dict, env: dict, logdir: Path) -> "Proc":
        return cls(name, [sys.executable, "-m", module, *ros_argv(params)], env, logdir)

    @classmethod
    def helper(cls, name: str, script: Path, args: list[str], env: dict, logdir: Path) -> "Proc":
        return cls(name, [sys.executable, str(script), *args], env, logdir)

    def output(self) -> str:
        self._out.flush()
        self._err.flush()
        return self.out_path.read_text() + self.err_path.read_text()

    def wait_for(self, pattern: str, timeout: float = 300.0) -> str:
        """Block until ``pattern`` (regex) appears in the output; fail on exit or timeout."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            text = self.output()
            m = re.search(pattern, text)
            if m:
                return m.group(0)
            if self.popen.poll() is not None:
                raise AssertionError(f"{self.name} exited ({self.popen.returncode}) before {pattern!r}:\n{text}")
            time.sleep(0.05)
        raise AssertionError(f"{self.name}: no {pattern!r} within {timeout} s:\n{self.output()}")

    def wait(self, timeout: float = 600.0) -> int:
        try:
            return self.popen.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            raise AssertionError(f"{self.name} did not finish within {timeout} s:\n{self.output()}") from None

    def interrupt(self, timeout: float = 120.0) -> int:
        if self.popen.poll() is None:
            self.popen.send_signal(signal.SIGINT)
        return self.wait(timeout)

    def kill(self) -> None:
        if self.popen.poll() is None:
            self.popen.kill()
            self.popen.wait()


def start_in_own_group(argv: list[str], log: Path, env: dict | None = None,
                       sigint_ignored: bool = False) -> subprocess.Popen:
    """``argv`` in its own process group (``os.killpg(proc.pid, SIGINT)`` is then a terminal's Ctrl-C),
    stdout and stderr to ``log``, SIGINT at its default as under a terminal (a test run started in the
    background, e.g. ``./fwuav test &``, would otherwise pass SIG_IGN on to it); with ``sigint_ignored``
    SIGINT ignored, as a non-interactive shell starts a background job (``./fwuav demo &`` in a script)."""
    disposition = signal.SIG_IGN if sigint_ignored else signal.SIG_DFL
    return subprocess.Popen(argv, stdout=open(log, "w"), stderr=subprocess.STDOUT, start_new_session=True, env=env,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, disposition))


def stop_group(proc: subprocess.Popen) -> None:
    """SIGTERM to the process group of ``start_in_own_group``, SIGKILL if it is still there after 20 s."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
