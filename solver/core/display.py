"""The notes' way of writing each entity, as working values (printed later by any format)."""

from __future__ import annotations

from typing import Any

import sympy as sp

from .entities import Box, Plane, Ray, Sphere
from .exact import T
from .vector import AXES
from .working import Eq, Implicit, Listing, Math, Relation, Squared, Sym, Terms, eq

X, Y, Z = sp.symbols("x y z")
_XYZ = (X, Y, Z)


def ray_math(ray: Ray) -> Eq:
    """P = (1, 0, 0) + t(1, 0, −2)."""
    return eq(Sym("P", vector=True), Terms((ray.origin, Implicit((T, ray.direction)))))


def plane_math(plane: Plane) -> Eq:
    """x + 2y − z − 3 = 0, as it was written."""
    lhs = sum((a * s for a, s in zip(plane.normal, _XYZ, strict=True)), sp.Integer(0))
    return eq(lhs + plane.constant, plane.rhs)


def sphere_math(sphere: Sphere) -> Eq:
    """x² + y² + z² = 16, or (x − 1)² + (y + 2)² + z² = 9."""
    if sphere.at_origin():
        return eq(X**2 + Y**2 + Z**2, sphere.r2)
    items = tuple(
        s**2 if c == 0 else Squared(Terms((s, -c)))
        for s, c in zip(_XYZ, sphere.centre, strict=True)
    )
    return eq(Terms(items), sphere.r2)


def box_math(box: Box) -> Listing:
    """0 ≤ x ≤ 5, 0 ≤ y ≤ 4, −2 ≤ z ≤ 0."""
    return Listing(
        tuple(
            Relation(lo, "≤", Relation(Sym(a), "≤", hi))
            for a, lo, hi in zip(AXES, box.lo, box.hi, strict=True)
        )
    )


def as_math(value: Any) -> Math:
    """An entity as the notes write it; any other value unchanged."""
    for kind, fn in ((Ray, ray_math), (Plane, plane_math), (Sphere, sphere_math), (Box, box_math)):
        if isinstance(value, kind):
            return fn(value)
    return value
