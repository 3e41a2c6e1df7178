"""Adaptive's middle rungs for one shape: a ray's crossings in mpmath intervals at 106, 212 and
424 bits (:mod:`solver.core.intervals`), tried when float64's bounds cannot decide and before
the exact engine. Only the shapes with an interval form (spheres, planes, uncapped cylinders)
are tried; every decision must be certain, as in bounded floats."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import sympy as sp

from .core import Ray
from .core import intervals as ci
from .core.crossings import Crossing, Crossings, Event, Line, where

_F = 17


def _F_(x) -> sp.Float:
    return sp.Float(ci.mid(x), _F)


def crossings(shape, ray: Ray, part_of, start_of) -> tuple[Crossings, float, int] | None:
    """(crossings, largest bound, bits) at the first precision that decides every one of the
    ray's decisions, or None (no interval form, or no rung decides); ``part_of`` and
    ``start_of`` are :mod:`solver.modes`' (a part code as the exact part, the ray's start)."""
    for prec in ci.PRECISIONS:
        with ci.at(prec):
            form = ci.form(shape)
            if form is None or not getattr(shape, "solid", False):
                return None  # (a plane's lying-in and parallel cases: the exact engine's)
            try:
                got = _found(shape, form, ray, part_of, start_of)
            except ci.Unsure:
                continue
        return (*got, prec)
    return None


def _found(shape, form, ray: Ray, part_of, start_of) -> tuple[Crossings, float]:
    o, d = ci.vec(ray.origin), ci.vec(ray.direction)
    roots = form.hits(o, d, False, 0)
    if any(ci.sign(t) == 2 for t, _ in roots):
        raise ci.Unsure("ahead")
    events = [Event.TOUCH] if len(roots) == 1 else [Event.ENTER, Event.LEAVE]
    items, worst = [], 0.0
    for (t, code), event in zip(roots, events, strict=False):
        p = ci.add(o, ci.scale(d, t))
        worst = max(worst, ci.width(t), *(ci.width(c) for c in p))
        point = type(ray.origin)(*(_F_(c) for c in p))
        items.append(Crossing(_F_(t), point, event, part_of(shape, code), where(_F_(t))))
    line = Line.MEETS if items else Line.MISSES
    return Crossings(shape.kind, line, tuple(items), start_of(shape, line, items), None), worst
