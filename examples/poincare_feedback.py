"""A linear feedback on the Poincaré map of the hover orbit: a real baseline in ~40 lines.

At each period boundary u = -K dx, with dx the boundary's tangent error (x, log R, x_dot, Omega
against the orbit) and K = (B^T W^2 B + lam I)^-1 B^T W^2 A the one-period least-squares gain of
the map's Jacobians A, B (central differences of the batched model, computed once per process).
Its cost per period is one 54 x 12 product. Run it (docs/controllers.md):

    ./fwuav demo --controller examples/poincare_feedback.py:PoincareFeedback
    ./fwuav campaign --controller examples/poincare_feedback.py:PoincareFeedback --runs 60 -o runs/pf60
"""
from __future__ import annotations

import numpy as np

from fwuav_mpc.control.controller import Command, Controller, ControlSetup, setup_for
from fwuav_mpc.control.poincare import cached_jacobians, least_squares_gain, tangent_error


class PoincareFeedback(Controller):
    """u = -K dx at every boundary, |u| clipped to ``bound_rad``."""

    def __init__(self, setup: ControlSetup, lam: float = 1.0, bound_rad: float = 0.2) -> None:
        super().__init__(setup)
        self.lam, self.bound_rad, self.K = lam, min(bound_rad, setup.delta_bound_rad), {}

    def gain(self, setup: ControlSetup) -> np.ndarray:  # one per orbit, from its map's Jacobians
        if setup.reference not in self.K:
            self.K[setup.reference] = least_squares_gain(*cached_jacobians(setup), self.lam)
        return self.K[setup.reference]

    def prepare(self, orbits) -> None:  # before a path: every orbit's gain
        for orbit in orbits:
            self.gain(setup_for(self.setup, orbit))

    def compute(self, boundary) -> Command:
        setup = self.setup_of(boundary)  # the orbit this period tracks (on a path, the boundary names it)
        dx = tangent_error(setup, boundary.state)[0]
        u = np.clip(-self.gain(setup) @ dx, -self.bound_rad, self.bound_rad)
        return Command(self.setup.knots_from_interior(u), message=f"linear Poincare feedback, |dx| {np.linalg.norm(dx):.3g}")


if __name__ == "__main__":  # (a) offline, through the Python API
    from fwuav_mpc.control.loop import fly

    flight = fly(PoincareFeedback(ControlSetup()), periods=6)
    print("weighted error at the boundaries:", " ".join(f"{e:.4f}" for e in flight.errors))
