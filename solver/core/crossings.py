"""Where a line meets a shape, and what that means for the ray: decided once, read by everyone.

Every shape's intersection returns a :class:`Crossings`: each real t at which the line
P0 + t·v meets the surface, in order, each classified once against the ray (behind its start,
at its start, ahead of it) and named for what the line does there (enters or leaves a solid,
touches it, crosses a surface from the front or from behind), with the part of the shape met
(a box's face, or the faces of an edge or corner; a cylinder's side or cap). Every sentence of
the working, every JSON field, the checker and the tracers read ray-versus-line facts from here
and decide nothing again.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Any

import sympy as sp

from ..record import frozen
from .scalar import sign
from .vector import Vec3


class Where(StrEnum):
    """A crossing against the ray: the line meets the shape there, and the ray…"""

    BEHIND = "behind"  # t < 0: …does not (the point is behind its start)
    START = "start"  # t = 0: …starts there
    AHEAD = "ahead"  # t > 0: …reaches it


def where(t: Any) -> Where:
    """The class of the parameter ``t``, by its exact sign (a float's own sign in float mode)."""
    s = sign(t)
    return Where.AHEAD if s > 0 else Where.START if s == 0 else Where.BEHIND


class Event(StrEnum):
    """What the line does at a crossing, going the way of v."""

    ENTER = "enter"  # into a solid
    LEAVE = "leave"  # out of a solid
    TOUCH = "touch"  # meets a solid's surface without going in (a tangent, an edge, a corner)
    FRONT = "front"  # through a surface from its front (n·v < 0)
    BACK = "back"  # through a surface from behind (n·v > 0)


class Line(StrEnum):
    """How the whole line meets the shape (the ``status`` of the JSON, as the notes ask it)."""

    MEETS = "meets"  # at the crossings listed
    MISSES = "misses"  # nowhere
    PARALLEL = "parallel"  # a plane's: parallel to it, so nowhere
    LIES_IN = "lies-in"  # a plane's: every point of the line is on it
    ALONG = "along"  # a solid's: runs along its surface (in a face) for a stretch


class Start(StrEnum):
    """Where the ray starts, for a solid (None for a surface such as a plane)."""

    OUTSIDE = "outside"
    ON = "on"
    INSIDE = "inside"


@frozen
class Crossing:
    """One point where the line meets the shape: t, P(t), its class and the part met."""

    t: Any
    point: Vec3
    event: Event
    part: tuple = ()  # a box's faces (two on an edge, three at a corner); ('side',) …
    where: Where = Where.AHEAD

    @property
    def ahead(self) -> bool:
        """On the ray itself (t ≥ 0), not behind its start."""
        return self.where is not Where.BEHIND


def crossing(t: Any, point: Vec3, event: Event, part: tuple = ()) -> Crossing:
    """A crossing with its class decided from t."""
    return Crossing(t, point, event, tuple(part), where(t))


@frozen
class Crossings:
    """Every point where the line meets one shape, in order of t, and what the ray does.

    ``line`` says how the line meets it; ``start`` where the ray starts (for solids); ``along``
    the t-range where the line runs in the surface (``Line.ALONG``), as (t_from, t_to).
    """

    shape: str
    line: Line
    items: tuple[Crossing, ...] = ()
    start: Start | None = None
    along: tuple[Any, Any] | None = None

    def __iter__(self):
        return iter(self.items)

    def __len__(self) -> int:
        return len(self.items)

    @property
    def ahead(self) -> tuple[Crossing, ...]:
        """The crossings the ray itself reaches after leaving its start (t > 0)."""
        return tuple(c for c in self.items if c.where is Where.AHEAD)

    @property
    def at_start(self) -> Crossing | None:
        return next((c for c in self.items if c.where is Where.START), None)

    @property
    def first_hit(self) -> Crossing | None:
        """The first point of the shape the ray itself reaches (t ≥ 0), or None."""
        return next((c for c in self.items if c.ahead), None)

    @property
    def next(self) -> Crossing | None:
        """The first crossing strictly ahead of the start (t > 0), or None."""
        return next((c for c in self.items if c.where is Where.AHEAD), None)

    def fate(self) -> str:
        """What the ray does, in one word, for the sentences and the JSON:

        'misses' (the line misses), 'parallel', 'lies-in', 'behind' (the line meets the shape
        only behind the start), 'hits' (from outside, first at ``first_hit``), 'starts-on'
        (the start is on the surface), 'starts-inside' (and leaves at ``next``).
        """
        if self.line in (Line.MISSES, Line.PARALLEL, Line.LIES_IN):
            return self.line.value
        if self.line is Line.ALONG and self.along is not None:  # on the surface from lo to hi
            lo, hi = (_sign(x) for x in self.along)
            return "behind" if hi < 0 else "starts-on" if lo <= 0 else "hits"
        if self.start is Start.INSIDE:
            return "starts-inside"
        if self.at_start is not None or self.start is Start.ON:
            return "starts-on"
        return "hits" if self.first_hit is not None else "behind"


def lying(shape: str, ends: tuple[tuple[Any, Vec3, tuple], ...], solid: bool = True) -> Crossings:
    """A line that lies in the surface from the first of ``ends`` to the last (each a
    (t, point, part)): touches at its ends, the stretch of t between them, and (for a solid)
    the ray starting on the surface when the stretch holds t = 0. One end: the stretch is that
    point (a line that runs in a face plane and only reaches the shape there)."""
    items = tuple(crossing(t, point, Event.TOUCH, part) for t, point, part in ends)
    lo, hi = ends[0][0], ends[-1][0]
    start = (Start.ON if sign(lo) <= 0 <= sign(hi) else Start.OUTSIDE) if solid else None
    return Crossings(shape, Line.ALONG, items, start, (lo, hi))


def _sign(x: Any) -> int:
    """The sign of an end of a stretch: ±oo as ±1, a number by its exact sign."""
    if x in (sp.oo, -sp.oo):
        return 1 if x == sp.oo else -1
    return sign(x)
