"""Text → the shapes beyond the notes' three: a cylinder and a triangle (the scene files' forms).

A cylinder is an equation in two of x, y, z (``x^2 + z^2 = 1``: infinite, along the third
axis), ``from (0, 0, 0) to (0, 2, 0) radius 1`` (capped, from one end to the other), or
``through (0, 0, 0) axis (0, 1, 0) radius 1`` (infinite); ``r^2 = …`` in place of the radius.
A triangle is its three corners, ``(0, 0, 0), (1, 0, 0), (0, 1, 0)`` (or ``A = …, B = …, C = …``),
anticlockwise seen from its front.
"""

from __future__ import annotations

import sympy as sp

from ..core.exact import sign, simplest
from ..core.shapes import Cylinder, Triangle
from ..core.vector import AXES, Vec3
from ..errors import GeometryError
from .expr import VARIABLES, Parser
from .objects import _constant_scalar, _constant_vector, _skip_colon_label, _skip_separator
from .values import guarded

CYLINDER_HINT = (
    "write a cylinder as x^2 + z^2 = 1 (infinite, along y), "
    "from (0, 0, 0) to (0, 2, 0) radius 1 (capped) or through (0, 0, 0) axis (0, 1, 0) radius 1"
)
TRIANGLE_HINT = "write a triangle as its three corners: (0, 0, 0), (1, 0, 0), (0, 1, 0)"
_WORDS = ("from", "to", "through", "axis", "radius", "r")


@guarded
def parse_cylinder(text: str) -> Cylinder:
    """A cylinder, in any of the module's forms."""
    p = Parser(text, VARIABLES, words=set(_WORDS), what="a cylinder", hint=CYLINDER_HINT)
    _skip_colon_label(p)
    if p.at_word(*_WORDS):
        return _keywords(p)
    eq = p.equation()
    p.expect_end()
    if isinstance(eq.lhs, Vec3) or isinstance(eq.rhs, Vec3):
        raise p.error("expected an equation in x, y, z", 0, CYLINDER_HINT)
    return cylinder_from_equation(sp.expand(eq.lhs - eq.rhs))


def _keywords(p: Parser) -> Cylinder:
    got: dict[str, object] = {}
    while not p.at_end():
        tok = p.peek()
        word = p.accept_word(*_WORDS)
        if word is None:
            raise p.error(f"expected from, to, through, axis or radius but found {tok}")
        name = word.text.lower()
        squared = False
        if name == "r" and (p.at("sup") or p.at("op", "^")):
            p.advance()
            if p.at("num"):
                p.advance()
            squared = True
        p.accept("=") or p.accept(":")
        key = "r2" if squared else "radius" if name in ("radius", "r") else name
        if key in got or (key in ("r2", "radius") and ("r2" in got or "radius" in got)):
            raise p.error(f"the cylinder's {name} is given twice", tok)
        if key in ("r2", "radius"):
            got[key] = _constant_scalar(p, "the cylinder's radius")
        else:
            got[key] = _constant_vector(p, f"the cylinder's '{name}' point")
        _skip_separator(p)
    if "r2" not in got and "radius" not in got:
        raise p.error("the cylinder has no radius", len(p.text.rstrip()), CYLINDER_HINT)
    if "radius" in got and sign(got["radius"]) <= 0:
        raise p.error("the cylinder's radius must be positive", 0)
    r2 = got["r2"] if "r2" in got else got["radius"] ** 2
    if "from" in got and "to" in got and not {"through", "axis"} & set(got):
        return Cylinder(got["from"], got["to"] - got["from"], r2, True)
    if "through" in got and "axis" in got and not {"from", "to"} & set(got):
        return Cylinder(got["through"], got["axis"], r2, False)
    raise p.error("give from … to … (capped) or through … axis … (infinite)", 0, CYLINDER_HINT)


def cylinder_from_equation(expr: sp.Expr) -> Cylinder:
    """k(x² + z²) + bx + dz + e = 0 (no cross terms, one variable absent) → centre and r²."""
    syms = {str(s): s for s in expr.free_symbols}
    used = [a for a in AXES if a in syms]
    if len(used) != 2 or set(syms) - set(AXES):
        raise GeometryError(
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
        raise GeometryError(
            "a cylinder's equation is (x − a)² + (z − c)² = r², with x² and z² alike"
        )
    centre = {
        used[0]: simplest(-poly.coeff_monomial(p) / (2 * k)),
        used[1]: simplest(-poly.coeff_monomial(q) / (2 * k)),
    }
    r2 = simplest(centre[used[0]] ** 2 + centre[used[1]] ** 2 - poly.coeff_monomial(1) / k)
    if sign(r2) <= 0:
        raise GeometryError(f"this cylinder would have r² = {r2}, which is not positive")
    axis = next(a for a in AXES if a not in used)
    point = Vec3(*(centre.get(a, 0) for a in AXES))
    direction = Vec3(*(1 if a == axis else 0 for a in AXES))
    return Cylinder(point, direction, r2, False)


@guarded
def parse_triangle(text: str) -> Triangle:
    """A triangle: three corners, optionally named A, B and C."""
    p = Parser(text, (), what="a triangle", hint=TRIANGLE_HINT)
    corners = []
    while not p.at_end():
        if p.peek().kind == "name" and p.peek(1).kind in ("=", ":"):
            p.advance(), p.advance()
        corners.append(_constant_vector(p, "a corner of the triangle"))
        _skip_separator(p)
    if len(corners) != 3:
        raise p.error(
            f"a triangle has three corners, not {len(corners)}", len(p.text.rstrip()), TRIANGLE_HINT
        )
    return Triangle(*corners)
