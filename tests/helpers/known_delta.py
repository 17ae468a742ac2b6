"""A fixed, non-trivial Delta schedule for the lock-step tests (zero at both period boundaries)."""
from __future__ import annotations

import numpy as np

N_S = 10


def knots(period: int, amplitude_rad: float = 0.03) -> np.ndarray:
    """(6, N_S + 1) knot values [rad] for one period; different in every parameter and period."""
    k = np.arange(N_S + 1)
    out = np.array([amplitude_rad * np.sin(np.pi * k * (j % 3 + 1) / N_S) * (-1) ** (period + j) / (j + 1)
                    for j in range(6)])
    out[:, [0, -1]] = 0.0
    return out
