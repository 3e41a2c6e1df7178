"""What each solver finds: small frozen records, one shape per kind whatever the case."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ..record import frozen
from .crossings import Crossing, Crossings, Event, Line
from .derivation import Derivation
from .exact import sign
from .vector import AXES, Vec3


@frozen
class Hit:
    """A parameter value and the point P(t) of the ray there."""

    t: sp.Expr
    point: Vec3

    @property
    def ahead(self) -> bool:
        """True when the point is on the ray itself (t ≥ 0), not behind its start."""
        return sign(self.t) >= 0


@frozen
class PlaneResult:
    """The plane's crossings, and n·v. ``status`` is the line's: 'hit', 'parallel' (it misses)
    or 'contained' (it lies in the plane); ``crossings`` says what the ray itself does."""

    crossings: Crossings
    n_dot_v: sp.Expr

    @property
    def status(self) -> str:
        return {Line.MEETS: "hit", Line.LIES_IN: "contained"}.get(self.crossings.line, "parallel")

    @property
    def hit(self) -> Crossing | None:
        """Where the line crosses the plane (t may be negative: see ``hit.ahead``)."""
        return self.crossings.items[0] if self.crossings.items else None

    @property
    def side(self) -> str | None:
        """'front' when n·v < 0, 'behind' when n·v > 0, None when parallel."""
        if self.hit is None:
            return None
        return "front" if self.hit.event is Event.FRONT else "behind"


@frozen
class Face:
    """A face of a box: the plane x_axis = value (axis 0, 1, 2 for x, y, z)."""

    axis: int
    value: sp.Expr

    @property
    def name(self) -> str:
        return AXES[self.axis]


@frozen
class BoxEvent:
    """Where the line enters or leaves the box, and through which face(s)."""

    t: sp.Expr
    point: Vec3
    faces: tuple[Face, ...]

    @property
    def ahead(self) -> bool:
        """True when the event is on the ray itself (t ≥ 0), as for :class:`Hit`."""
        return sign(self.t) >= 0


@frozen
class BoxResult:
    """``status`` is the line's: 'hit', 'touch' (a single point) or 'miss'; ``entry`` and
    ``exit`` are where the line enters and leaves the box over all real t (each with the faces
    whose slab gives that t); ``crossings`` says what the ray itself does."""

    crossings: Crossings
    entry: BoxEvent | None = None
    exit: BoxEvent | None = None

    @property
    def status(self) -> str:
        if self.entry is None:
            return "miss"
        # one crossing (a float mode's too: two crossings decided apart whose doubles are
        # equal are still two)
        return "touch" if len(self.crossings.items) == 1 else "hit"

    @property
    def first_hit(self) -> Crossing | None:
        """The first point of the box the ray itself reaches (t ≥ 0): the exit when it starts
        inside, None when the ray never meets the box."""
        return self.crossings.first_hit


@frozen
class SphereResult:
    """``status`` is the line's: 'two', 'tangent' or 'miss'; ``roots`` every crossing, by t."""

    crossings: Crossings

    @property
    def status(self) -> str:
        return ("miss", "tangent", "two")[len(self.crossings.items)]

    @property
    def roots(self) -> tuple[Crossing, ...]:
        return self.crossings.items

    @property
    def first_hit(self) -> Crossing | None:
        """The first root with t ≥ 0: where the ray (not the line) meets the sphere first."""
        return self.crossings.first_hit


@frozen
class ReflectResult:
    """Unit normal n, L towards the light, n·L, R = 2(n·L)n − L; and, off a shape, the hit and
    the shape's own :class:`Crossings` for the ray (so nothing solves the shape again)."""

    status: str  # 'reflected', or 'miss' when a ray never reaches the shape
    normal: Vec3 | None = None
    light: Vec3 | None = None
    n_dot_l: sp.Expr | None = None
    reflected: Vec3 | None = None
    hit: Hit | None = None
    crossings: Crossings | None = None  # off a shape: every crossing of the line and the shape

    @property
    def grazing(self) -> bool:
        """n·L = 0: the ray runs along the mirror, and R is the incoming direction."""
        return self.n_dot_l is not None and sign(self.n_dot_l) == 0


@frozen
class NormalResult:
    """The outward normal P − C at a point of a sphere, and that over r."""

    point: Vec3
    normal: Vec3
    unit_normal: Vec3


@frozen
class Solution:
    """A solved problem: its ``kind``, its inputs, what was found, and the working."""

    kind: str
    problem: dict[str, Any]
    result: Any
    derivation: Derivation
