"""./fwuav hover as a user runs it from a terminal: Ctrl-C during the multistart stops it cleanly."""
from __future__ import annotations

import os
import signal
import time
from pathlib import Path

from processes import start_in_own_group, stop_group

ROOT = Path(__file__).resolve().parent.parent
FWUAV = str(ROOT / "fwuav")


def test_ctrl_c_during_the_multistart_exits_130_and_writes_no_orbit(tmp_path):
    orbit, log = tmp_path / "orbit.yaml", tmp_path / "hover.log"
    # 400 starts of tens of seconds each: hours of work beside the 1 s wait below
    proc = start_in_own_group([FWUAV, "hover", "--starts", "400", "--workers", "2", "--screen", "16", "-o", str(orbit)],
                              log)
    try:
        end = time.monotonic() + 120
        while time.monotonic() < end and proc.poll() is None and "engine:" not in log.read_text():
            time.sleep(0.05)
        assert proc.poll() is None, log.read_text()
        time.sleep(1.0)  # the first starts are running on the workers now
        os.killpg(proc.pid, signal.SIGINT)
        rc = proc.wait(timeout=60)
    finally:
        stop_group(proc)
    text = log.read_text()
    assert rc == 130, text
    assert "fwuav hover: interrupted after" in text and "no orbit written" in text, text
    assert "Traceback" not in text, text
    assert not orbit.exists()
