"""A controller that raises on the hard runs, for the campaign's accounting of runs a controller lost.

``RaisesWhenFar``: the example's linear Poincare feedback (examples/poincare_feedback.py), except that at
any boundary after the first whose weighted error exceeds FAR it raises ValueError: the runs it cannot
hold are lost to the exception, the others fly as the example flies them.
"""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "examples"))

from poincare_feedback import PoincareFeedback  # noqa: E402

FAR = 0.3


class RaisesWhenFar(PoincareFeedback):
    def compute(self, boundary):
        error = self.setup.weighted_error(boundary.state)
        if boundary.period >= 1 and error > FAR:
            raise ValueError(f"too far to act: weighted error {error:.3g} > {FAR}")
        return super().compute(boundary)
