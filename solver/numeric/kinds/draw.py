"""Random draws shared by the kinds' near-tie workloads (:mod:`solver.numeric.ties`)."""

from __future__ import annotations

import numpy as np


def eps(rng: np.random.Generator, n: int) -> np.ndarray:
    """Signed relative offsets, log-uniform from 10⁻¹⁸ to 10⁻⁶ (a quarter exactly zero)."""
    e = rng.choice([-1.0, 1.0], size=n) * 10.0 ** rng.uniform(-18, -6, size=n)
    return np.where(rng.random(n) < 0.25, 0.0, e)


def unit(a: np.ndarray) -> np.ndarray:
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def scale(rng: np.random.Generator) -> float:
    return float(10.0 ** rng.integers(-3, 4))
