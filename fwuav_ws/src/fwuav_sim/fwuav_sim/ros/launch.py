"""Start fwuav nodes as separate processes (no launch system on PyPI): loopback-only DDS, one log
file per process, waiting for a line in a log. Used by ``./fwuav demo`` and ``./fwuav bench``."""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path


#: The ROS_DOMAIN_IDs fwuav's own runs take when the user set none, one range per kind of run so that
#: concurrent runs on a host do not meet (a run takes range[pid % len(range)]). All below 102: from
#: there on Fast DDS's ports (7400 + 250 d + ...) lie in Linux's ephemeral range 32768-60999, where
#: any other socket may hold them (the ROS 2 docs advise 0-101 on Linux). tests/conftest.py takes the
#: tests' range from here (movable with FWUAV_TEST_DOMAIN_BASE / _COUNT).
DOMAINS = {"demo": range(20, 50), "bench": range(50, 60), "tests": range(60, 102)}


def own_domain(kind: str, pid: int | None = None) -> int:
    """A domain of ``DOMAINS[kind]`` for this process."""
    r = DOMAINS[kind]
    return r[(os.getpid() if pid is None else pid) % len(r)]


def loopback_env(domain_id: int | None = None) -> dict:
    """os.environ with DDS discovery on this host only, and a ROS_DOMAIN_ID if given."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = env.get("ROS_AUTOMATIC_DISCOVERY_RANGE") or "LOCALHOST"
    if domain_id is not None:
        env["ROS_DOMAIN_ID"] = str(domain_id)
    env["PYTHONUNBUFFERED"] = "1"
    return env


def param_value(value) -> str:
    """A Python value as a ROS 2 command-line parameter value (``-p name:=VALUE``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(param_value(v) for v in value) + "]"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def ros_argv(params: dict, params_file: str | None = None) -> list[str]:
    """``--ros-args [--params-file F] -p k:=v ...`` for the parameters that are not None."""
    argv = ["--ros-args"] + (["--params-file", str(params_file)] if params_file else [])
    for name, value in params.items():
        if value is not None:
            argv += ["-p", f"{name}:={param_value(value)}"]
    return argv


#: A line of a node's console log (rcutils' default format: [SEVERITY] [time] [logger]: message).
_LOG_LINE = re.compile(r"^\[(?:DEBUG|INFO|WARN|ERROR|FATAL)\] \[[0-9.]+\] \[[^\]]*\]: (.*)$")


def log_messages(text: str) -> list[str]:
    """The messages of a node's console log (what it logged through its logger), in order; continuation
    lines of a multi-line message are left out."""
    return [m.group(1) for m in map(_LOG_LINE.match, text.splitlines()) if m]


#: What a node logs when a signal stopped it, before the signal's name (ros/runtime.run_node).
STOPPED_BY = "stopped by "


class NodeProcess:
    """One node (``python -m module --ros-args -p k:=v ...``), stdout+stderr into ``log``."""

    def __init__(self, module: str, params: dict, env: dict, log: Path, cpus: set[int] | None = None,
                 remaps: dict[str, str] | None = None) -> None:
        """cpus: the CPUs the process (every thread it starts) may run on; None: any. remaps: topic remappings
        (``-r FROM:=TO``)."""
        argv = [sys.executable, "-m", module, *ros_argv(params)]
        for a, b in (remaps or {}).items():
            argv += ["-r", f"{a}:={b}"]
        self.log = Path(log)
        self._file = open(self.log, "w")
        pin = (lambda: os.sched_setaffinity(0, cpus)) if cpus else None
        self.popen = subprocess.Popen(argv, env=env, stdout=self._file, stderr=subprocess.STDOUT, preexec_fn=pin)
        self.name = module.rsplit(".", 1)[-1]

    def text(self) -> str:
        return self.log.read_text()

    def wait_for(self, needle: str, timeout: float = 180.0) -> None:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if needle in self.text():
                return
            if self.popen.poll() is not None:
                raise RuntimeError(f"{self.name} exited ({self.popen.returncode}):\n{self.text()}")
            time.sleep(0.05)
        raise RuntimeError(f"{self.name}: no {needle!r} within {timeout:g} s")

    def running(self) -> bool:
        return self.popen.poll() is None

    def stopped_by(self) -> str | None:
        """The signal that stopped the node ("SIGINT"), as its log says, or as its exit status says when it
        came before the node could say it (while Python was still importing: killed by the signal); or None."""
        m = re.search(rf"\]: {STOPPED_BY}(SIG[A-Z]+)$", self.text(), re.M)
        if m:
            return m.group(1)
        rc = self.popen.poll()
        return signal.Signals(-rc).name if rc is not None and -rc in (signal.SIGINT, signal.SIGTERM) else None

    def stop(self, timeout: float = 60.0) -> int:
        """SIGINT (the nodes finish cleanly on it), then wait; SIGKILL if it hangs."""
        if self.popen.poll() is None:
            self.popen.send_signal(signal.SIGINT)
        try:
            return self.popen.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.popen.kill()
            return self.popen.wait()
        finally:
            self._file.close()


class HeldSignals:
    """SIGINT and SIGTERM recorded, not acted on, inside the block; at its end the first one recorded is
    acted on by the handler that was in place before (KeyboardInterrupt, the verb's SIGTERM path): a
    second Ctrl-C cannot cut a clean-up short, and none is lost. Main thread only (signal handlers)."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __enter__(self) -> "HeldSignals":
        self.got: list[int] = []
        self.old = {sig: signal.signal(sig, self._record) for sig in self.SIGNALS}
        return self

    def _record(self, signum, frame) -> None:
        self.got.append(signum)

    def __exit__(self, *exc) -> None:
        for sig, handler in self.old.items():
            signal.signal(sig, handler)
        if not self.got:
            return
        sig, handler = self.got[0], self.old[self.got[0]]
        if callable(handler):
            handler(sig, None)  # raises KeyboardInterrupt, for Python's handler and the verb's
        elif handler == signal.SIG_DFL:
            os.kill(os.getpid(), sig)


def stop_all(procs: list[NodeProcess]) -> None:
    """Stop ``procs`` in reverse order of start with SIGINT and SIGTERM held meanwhile (HeldSignals):
    a second Ctrl-C (a terminal's goes to the whole group, ``timeout`` sends its own) must not cut the
    clean-up short, leaving a node running or a bag unclosed; one that came during it is raised after."""
    with HeldSignals():
        for p in reversed(procs):
            p.stop()
