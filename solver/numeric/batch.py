"""The workloads of the accuracy study: rays against one object, as arrays of doubles.

Random problems use doubles as inputs, so every one of them is exactly known
(:mod:`.reference` works out the exact answers). What each kind draws is its entry's
(:mod:`.kinds`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .kinds import StudyKind, study_kind


@dataclass
class Batch:
    """N rays against one object of ``kind``: arrays of doubles."""

    kind: str
    O: np.ndarray  # noqa: E741
    D: np.ndarray
    obj: dict

    @cached_property
    def study(self) -> StudyKind:
        """The study's entry for this batch's kind (looked up once: the timed paths read it)."""
        return study_kind(self.kind)

    @cached_property
    def shape(self):
        """The object as an exact shape whose numbers are exactly these doubles (so its float
        forms compute on the very same doubles); None for a kind without one."""
        return self.study.exact_shape(self.obj)


def random_batches(kind: str, problems: int, rng: np.random.Generator) -> list[Batch]:
    """``problems`` problems as 100 objects × problems/100 rays, coordinates spread over decades."""
    per = max(1, problems // 100)
    draw = study_kind(kind).random

    def spread(shape) -> np.ndarray:
        return rng.normal(size=shape) * 10.0 ** rng.integers(-3, 4, size=shape)

    out = []
    for _ in range(problems // per):
        O, target, obj = draw(rng, per, spread)  # noqa: E741
        out.append(Batch(kind, O, target - O, obj))
    return out


def big_batch(kind: str, rays: int, rng: np.random.Generator) -> Batch:
    """One object and ``rays`` random rays, for rays-per-second figures."""
    b = random_batches(kind, 100, rng)[0]
    O = rng.normal(size=(rays, 3)) * 5  # noqa: E741
    target = rng.normal(size=(rays, 3))
    big_obj = study_kind(kind).big_obj
    return Batch(kind, O, target - O, big_obj() if big_obj else b.obj)
