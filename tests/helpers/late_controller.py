"""A controller that answers late on purpose, for the free-running loop's late-command path.

``LateFromPeriod3``: the example's linear Poincare feedback (examples/poincare_feedback.py), except that
its answer for any period >= 3 waits until the file named by FWUAV_TEST_RELEASE (the simulator's log)
says ``done:``: that command arrives after the simulator has flown every period, whatever the speed
or load of the machine (no wall-clock margin to lose).
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))

from poincare_feedback import PoincareFeedback  # noqa: E402

LATE_FROM = 3


class LateFromPeriod3(PoincareFeedback):
    def compute(self, boundary):
        if boundary.period >= LATE_FROM:
            release = Path(os.environ["FWUAV_TEST_RELEASE"])
            end = time.monotonic() + 300  # a safety net: the wait is for the simulator's last line
            while time.monotonic() < end and not (release.is_file() and "done:" in release.read_text()):
                time.sleep(0.05)
        return super().compute(boundary)
