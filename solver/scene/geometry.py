"""An object's shape from its value in a scene file: a plane, box or sphere written as the
solving commands take them, a triangle's three corners, or a cylinder (an equation in two of
x, y, z, or a table with its axis and radius).
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from ..core.cylinder import Cylinder
from ..core.exact import sign, simplest
from ..core.triangle import Triangle
from ..core.vector import Vec3
from ..errors import RaysolveError
from ..parse import parse_box, parse_equation, parse_plane, parse_sphere, parse_vector
from .reader import _make, _Reader
from .shapes import BoxShape, CylinderShape, PlaneShape, SphereShape, TriangleShape


def _shape(r: _Reader, kind: str, value: Any, i: int):
    where = ("object", i, kind)
    if kind == "plane":
        return PlaneShape(r.parsed(parse_plane, value, "the plane", *where))
    if kind == "box":
        return BoxShape(r.parsed(parse_box, value, "the box", *where))
    if kind == "sphere":
        return SphereShape(r.parsed(parse_sphere, value, "the sphere", *where))
    if kind == "triangle":
        if not (isinstance(value, list) and len(value) == 3):
            raise r.fail(
                'a triangle is three corners: ["(0, 0, 0)", "(1, 0, 0)", "(0, 1, 0)"]', *where
            )
        corners = [r.parsed(parse_vector, v, "a corner", *where) for v in value]
        return TriangleShape(_make(r, Triangle, corners, where))
    return CylinderShape(_cylinder(r, value, where))


_CYL_HINT = (
    'a cylinder is an equation in two of x, y, z such as "x^2 + z^2 = 1" (infinite), or a table '
    '{ from = "(0, 0, 0)", to = "(0, 2, 0)", radius = "1" } (capped)'
)


def _cylinder(r: _Reader, value: Any, where: tuple) -> Cylinder:
    if isinstance(value, str):
        lhs, rhs = r.parsed(
            lambda s: parse_equation(s, ("x", "y", "z")), value, "the cylinder", *where
        )
        return _make(r, _cylinder_from_equation, [sp.expand(lhs - rhs)], where)
    if not isinstance(value, dict):
        raise r.fail(_CYL_HINT, *where)
    unknown = set(value) - {"from", "to", "through", "axis", "radius", "r2", "capped"}
    if unknown:
        raise r.fail(f"the cylinder has no setting {sorted(unknown)[0]!r}; {_CYL_HINT}", *where)
    if ("radius" in value) == ("r2" in value):
        raise r.fail("give the cylinder's radius (or r2), once", *where)
    r2 = (
        r.number(value.get("r2"), "r2", *where)
        if "r2" in value
        else r.number(value["radius"], "the radius", *where) ** 2
    )
    if "radius" in value and sign(r.number(value["radius"], "the radius", *where)) <= 0:
        raise r.fail("the cylinder's radius must be positive", *where)
    if "from" in value and "to" in value:
        a = r.parsed(parse_vector, value["from"], "from", *where)
        b = r.parsed(parse_vector, value["to"], "to", *where)
        capped = value.get("capped", True)
        return _make(r, Cylinder, [a, b - a, r2, bool(capped)], where)
    if "through" in value and "axis" in value:
        a = r.parsed(parse_vector, value["through"], "through", *where)
        u = r.parsed(parse_vector, value["axis"], "axis", *where)
        return _make(r, Cylinder, [a, u, r2, False], where)
    raise r.fail(_CYL_HINT, *where)


def _cylinder_from_equation(expr: sp.Expr) -> Cylinder:
    """k(x² + z²) + bx + dz + e = 0 (no cross terms, one variable absent) → centre and r²."""
    syms = {str(s): s for s in expr.free_symbols}
    used = [a for a in ("x", "y", "z") if a in syms]
    if len(used) != 2:
        raise RaysolveError(
            "a cylinder's equation uses exactly two of x, y, z (the third is its axis)"
        )
    poly = sp.Poly(expr, *(syms[a] for a in used))
    p, q = (syms[a] for a in used)
    k = poly.coeff_monomial(p**2)
    if (
        poly.total_degree() != 2
        or k != poly.coeff_monomial(q**2)
        or sign(k) == 0
        or poly.coeff_monomial(p * q) != 0
    ):
        raise RaysolveError(
            "a cylinder's equation is (x − a)² + (z − c)² = r², with x² and z² alike"
        )
    centre = {
        used[0]: simplest(-poly.coeff_monomial(p) / (2 * k)),
        used[1]: simplest(-poly.coeff_monomial(q) / (2 * k)),
    }
    r2 = simplest(centre[used[0]] ** 2 + centre[used[1]] ** 2 - poly.coeff_monomial(1) / k)
    if sign(r2) <= 0:
        raise RaysolveError(f"this cylinder would have r² = {r2}, which is not positive")
    axis = next(a for a in ("x", "y", "z") if a not in used)
    point = Vec3(*(centre.get(a, 0) for a in ("x", "y", "z")))
    direction = Vec3(*(1 if a == axis else 0 for a in ("x", "y", "z")))
    return Cylinder(point, direction, r2, False)
