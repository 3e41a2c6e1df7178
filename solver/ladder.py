"""Adaptive's middle rungs for one shape: a ray's crossings in mpmath intervals at 106, 212 and
424 bits (:mod:`solver.core.intervals`), tried when float64's bounds cannot decide and before
the exact engine. Every shape with an interval form is tried (spheres, planes, cylinders capped
or not, boxes, triangles); every decision must be certain, as in bounded floats, and a line
lying in a surface (a stretch, or a plane's every point) goes to the exact engine at once."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import sympy as sp

from .core import Ray
from .core import intervals as ci
from .core.crossings import Crossing, Crossings, where
from .core.shapes.cases import Lying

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
            if form is None:
                return None  # (a shape with no interval form: the exact engine's)
            try:
                got = _found(shape, form, ray, part_of, start_of)
            except Lying:
                return None  # a stretch in the surface, decided: the exact engine's to give
            except ci.Unsure:
                continue
        return (*got, prec)
    return None


def _found(shape, form, ray: Ray, part_of, start_of) -> tuple[Crossings, float]:
    o, d = ci.vec(ray.origin), ci.vec(ray.direction)
    line, found = form.line(o, d)
    if any(ci.sign(t) == 2 for t, _, _ in found):
        raise ci.Unsure("ahead")
    items, worst = [], 0.0
    for t, code, event in found:
        p = ci.add(o, ci.scale(d, t))
        worst = max(worst, ci.width(t), *(ci.width(c) for c in p))
        point = type(ray.origin)(*(_F_(c) for c in p))
        items.append(Crossing(_F_(t), point, event, part_of(shape, code), where(_F_(t))))
    return Crossings(shape.kind, line, tuple(items), start_of(shape, line, items), None), worst
