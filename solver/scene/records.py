"""What the tracer keeps of a traced path: its segments and shadow rays (the records the
working and the JSON are written from), the batches of rays it moves, and the decision the
bounded arithmetic could not make."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass
class Segment:
    """One straight piece of a traced path, and what was found and done there."""

    index: int
    parent: int | None
    depth: int
    origin: Any
    direction: Any
    weight: Any
    candidates: list = field(default_factory=list)  # exact: (primitive, crossings), in order
    hit: Any = None  # the Primitive met
    t: Any = None
    point: Any = None
    normal: Any = None  # the outward normal there
    part: Any = None
    effect: str = "leaves-scene"
    flipped: bool = False  # the normal facing the ray is −normal
    shadows: list = field(default_factory=list)
    colour: Any = None  # the light found here, before the weight
    fresnel: Any = None  # (R, T)
    working: dict = field(default_factory=dict)  # exact: the core's Solutions of each step
    point_bound: float | None = None  # bounded: |exact − point| ≤ this in every coordinate

    @property
    def ray(self):
        """The segment as a ray (exact records)."""
        from ..core import Ray

        return Ray(self.origin, self.direction)


@dataclass
class Shadow:
    light: Any
    cos: Any
    blocker: Any = None
    s: Any = None
    cast: bool = True  # False when the light is behind the surface or at the point itself
    rows: list = field(default_factory=list)  # exact: (primitive, crossings) of the shadow ray
    at_point: bool = False


@dataclass
class Batch:
    """Rays of one bounce: where they start and go, the weight they carry, which pixel they
    belong to, the primitive (and part) they start on, and their records."""

    O: Any
    D: Any
    W: np.ndarray
    pix: np.ndarray
    left: np.ndarray
    part: Any
    seg: np.ndarray
    depth: int = 0

    def __len__(self) -> int:
        return len(self.pix)

    def __getitem__(self, m) -> Batch:
        return Batch(
            self.O[m],
            self.D[m],
            self.W[m],
            self.pix[m],
            self.left[m],
            self.part[m],
            self.seg[m],
            self.depth,
        )


def by_object(k: np.ndarray, keep: np.ndarray) -> list[tuple[int, np.ndarray]]:
    """(object, the indices of its rays, ascending) for each object ``k`` names among the rays
    ``keep`` marks, objects in ascending order: one sort of the batch, not a pass over the
    whole batch for each object (nor ``np.unique``, which loads numpy.ma)."""
    rays = np.flatnonzero(keep)
    rays = rays[np.argsort(k[rays], kind="stable")]
    objects = k[rays]
    cuts = np.flatnonzero(objects[1:] != objects[:-1]) + 1
    starts = [0, *cuts.tolist()] if len(rays) else []
    return [(int(objects[a]), r) for a, r in zip(starts, np.split(rays, cuts), strict=False)]


class Unsure(Exception):  # noqa: N818 - a decision, not a failure
    """The first decision the bounds could not make on a traced ray: ``code`` names it
    (``[decisions]`` in templates/steps-scene.toml), ``decision`` says it in words."""

    def __init__(self, segment: int, code: str):
        self.segment, self.code = segment, code
        super().__init__(self.decision)

    @property
    def decision(self) -> str:
        from ..words import fill, wording

        key, _, kind = self.code.partition(":")
        return fill(wording()["decisions"][key], {"kind": kind}, str)
