"""./fwuav demo in this process (the command line's own main), with a SIGINT sent to this process at a
chosen point, so that a test lands a Ctrl-C exactly there instead of at a random moment:

  demo_signal_at.py analyse DEMO_ARGS...   at the start of the analysis after the flight (the nodes are stopped)
  demo_signal_at.py stop DEMO_ARGS...      while the nodes are being stopped after the flight (signals held)

Run it with ./fwuav exec -- python demo_signal_at.py ... (the project's environment; FWUAV_ROOT set).
"""
from __future__ import annotations

import os
import signal
import sys
from pathlib import Path

sys.path.insert(0, str(Path(os.environ["FWUAV_ROOT"]) / "cli"))

import fwuav_cli  # noqa: E402
from fwuav_mpc.ros import demo  # noqa: E402
from fwuav_sim.ros import launch  # noqa: E402


def signal_first(owner, name: str) -> None:
    """Replace owner.name by a function that sends SIGINT to this process on its first call, then calls it."""
    real, sent = getattr(owner, name), []

    def patched(*args, **kwargs):
        if not sent:
            sent.append(True)
            os.kill(os.getpid(), signal.SIGINT)
        return real(*args, **kwargs)

    setattr(owner, name, patched)


if __name__ == "__main__":
    where = sys.argv[1]
    signal_first(*{"analyse": (demo, "analyse"), "stop": (launch.NodeProcess, "stop")}[where])
    sys.exit(fwuav_cli.main(["demo", *sys.argv[2:]]))
