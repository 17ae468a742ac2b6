"""Fill numba's cache of the compiled kernel (model/fast.py) in a process of its own, before any
other process of a run uses it (``./fwuav`` runs it after every build; docs/flight-model.md).

Why: the kernel is compiled with fastmath's ``reassoc``, and LLVM then orders the sums of a function
compiled in a process differently from the same function loaded from numba's cache, so the two
differ in the last bits (and, after the lift's sign jumps, up to ~1e-8 relative in a closed loop).
Every process that loads the kernel from one cache computes the same bits, whatever its thread
count or load; a process that compiled the kernel itself computes other bits. So the cache is
filled first, here, and every process afterwards (tests, nodes, Dask workers) loads it.
"""
from __future__ import annotations

import numpy as np


def warm_up() -> None:
    """One call of each kernel entry: one trajectory (the serial kernels) and a batch of distinct
    ones with Delta (the parallel ones, on a machine with more than one thread), each with the
    diagnostics (their kernel)."""
    from fwuav_sim.model.kinematics import DeltaSchedule, FlappingKinematics
    from fwuav_sim.model.simulate import simulate
    from fwuav_sim.model.state import BodyState
    from fwuav_sim.scenario import load_scenario

    sc = load_scenario("hover_abdomen")
    simulate(sc.model, sc.kinematics, sc.state0, 0.05, 100, diagnostics=True)
    B = 4
    kin = FlappingKinematics.stack([sc.kinematics] * B)
    state = BodyState(*(np.repeat(a, B, axis=0) for a in sc.state0))
    knots = np.zeros((B, 6, 11))
    knots[:, :, 1:-1] = 1e-3 * np.arange(B)[:, None, None]
    simulate(sc.model, kin, state, 0.05, 100, delta=DeltaSchedule(knots, 0.0, float(sc.kinematics.T) / 10),
             diagnostics=True)


if __name__ == "__main__":
    warm_up()
