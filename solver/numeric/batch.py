"""The workloads of the accuracy study: rays against one object, as arrays of doubles.

Random problems use doubles as inputs, so every one of them is exactly known
(:mod:`.reference` works out the exact answers).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import sympy as sp


@dataclass
class Batch:
    """N rays against one object of ``kind``: arrays of doubles."""

    kind: str
    O: np.ndarray  # noqa: E741
    D: np.ndarray
    obj: dict

    @cached_property
    def shape(self):
        """The object as an exact shape whose numbers are exactly these doubles (so its float
        forms compute on the very same doubles)."""
        from ..core import Box, Plane, Sphere

        def exact(values) -> tuple:
            return tuple(sp.Rational(float(x)) for x in np.asarray(values).reshape(-1))

        o = self.obj
        if self.kind == "plane":
            return Plane(exact(o["normal"]), 0, sp.Rational(float(o["offset"])))
        if self.kind == "box":
            return Box(exact(o["lo"]), exact(o["hi"]))
        if self.kind in ("sphere", "reflect-sphere"):
            return Sphere(exact(o["centre"]), sp.Rational(float(o["r2"])))
        return None


def random_batches(kind: str, problems: int, rng: np.random.Generator) -> list[Batch]:
    """``problems`` problems as 100 objects × problems/100 rays, coordinates spread over decades."""
    per = max(1, problems // 100)

    def spread(shape) -> np.ndarray:
        return rng.normal(size=shape) * 10.0 ** rng.integers(-3, 4, size=shape)

    out = []
    for _ in range(problems // per):
        if kind in ("sphere", "reflect-sphere"):
            centre = spread(3)
            r = abs(spread(())) + 1e-3
            target = centre + rng.normal(size=(per, 3)) * r
            O = centre + spread((per, 3)) * 10  # noqa: E741
            obj = {"centre": centre, "r2": r * r}
        elif kind == "box":
            lo = spread(3)
            hi = lo + np.abs(spread(3)) + 1e-3
            target = lo + rng.random((per, 3)) * 1.4 * (hi - lo) - 0.2 * (hi - lo)
            O = lo + spread((per, 3)) * 10  # noqa: E741
            obj = {"lo": lo, "hi": hi}
        elif kind == "plane":
            n = rng.normal(size=3)
            O = spread((per, 3))  # noqa: E741
            target = spread((per, 3))
            obj = {"normal": n, "offset": float(spread(()))}
        else:
            n = rng.normal(size=3)
            O = np.zeros((per, 3))  # noqa: E741
            target = rng.normal(size=(per, 3))
            obj = {"normal": n / np.sqrt(n @ n)}
        out.append(Batch(kind, O, target - O, obj))
    return out


def big_batch(kind: str, rays: int, rng: np.random.Generator) -> Batch:
    """One object and ``rays`` random rays, for rays-per-second figures."""
    b = random_batches(kind, 100, rng)[0]
    O = rng.normal(size=(rays, 3)) * 5  # noqa: E741
    target = rng.normal(size=(rays, 3))
    if kind in ("sphere", "reflect-sphere"):
        b.obj = {"centre": np.zeros(3), "r2": 1.0}
    if kind == "box":
        b.obj = {"lo": -np.ones(3), "hi": np.ones(3)}
    return Batch(kind, O, target - O, b.obj)
