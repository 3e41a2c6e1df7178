"""A ray written in the forms besides P₀ + t·v: through two points (``through (1, 0, 0) and
(3, 1, 2)``, ``from A(1, 0, 0) towards B(3, 1, 2)``: it starts at the first and v is the second
minus the first) and the symmetric form of a line (``(x − 1)/2 = (y + 1)/3 = z/(−1)``: the point
(1, −1, 0), the direction (2, 3, −1)). :func:`other_form` reads either, or says it is neither."""

from __future__ import annotations

import re

import sympy as sp

from ..core.entities import Ray
from ..core.vector import AXES, Vec3
from ..errors import ParseError
from . import exact as E
from .coeffs import coeff, coefficients, total_degree
from .cursor import SYMBOLS
from .expr import Parser
from .values import Term

TWO_POINTS_HINT = "write a ray through two points as 'through (1, 0, 0) and (3, 1, 2)'"
SYMMETRIC_HINT = "write a line in symmetric form as (x - 1)/2 = (y + 1)/3 = z/(-1)"
_FIRST = ("through", "from", "between", "passes", "passing", "joining", "start", "starts")
_SECOND = ("and", "to", "towards", "toward", "through", "via")
#: a point's name written before it: A(1, 0, 0), P_1(…), Q₂(…)
_POINT_NAME = re.compile(r"(?<![^\W\d_])([A-Z][₀-₉0-9_]{0,2})\s*(?=\()")
_WORD = re.compile(r"[A-Za-z]+")
_AXIS_FRACTION = re.compile(r"[xyz][^=]*=[^=]*[xyz][^=]*=")


def is_symmetric(text: str) -> bool:
    """Whether ``text`` looks like a line's symmetric form: two '=' between x, y and z."""
    return text.count("=") == 2 and _AXIS_FRACTION.search(text) is not None and "t" not in text


def other_form(text: str) -> Ray | None:
    """The ray of ``text`` in a form besides P₀ + t·v, or None when it is not in one."""
    if is_symmetric(text):
        return _symmetric(text)
    words = {w.lower() for w in _WORD.findall(text)}
    if not words.isdisjoint(_FIRST) and not words.isdisjoint(_SECOND) and "t" not in words:
        return _two_points(text)
    return None


def _unnamed(text: str) -> str:
    """The text with point names before brackets blanked (A(1, 0, 0) → '  (1, 0, 0)')."""
    return _POINT_NAME.sub(lambda m: " " * len(m.group(1)), text)


def _two_points(text: str) -> Ray | None:
    p = Parser(_unnamed(text), (), words=_FIRST + _SECOND + ("the", "point", "points"))
    p.skip_label()
    if not p.accept_word(*_FIRST):
        return None
    p.accept_word("through")
    p.accept_word("the")
    p.accept_word("points", "point")
    first = p.vector()
    if not p.accept_word(*_SECOND) and not p.accept(","):
        return None
    p.accept_word("the")
    p.accept_word("point")
    second = p.vector()
    p.expect_end()
    direction = second - first
    if direction == Vec3(0, 0, 0):
        raise ParseError("the two points are the same, so they give no direction", text, 0)
    return Ray(first, direction)


def _symmetric(text: str) -> Ray:
    p = Parser(text, ("x", "y", "z"), what="a line", hint=SYMMETRIC_HINT)
    p.skip_label()
    point: dict[int, sp.Expr] = {}
    direction: dict[int, sp.Expr] = {}
    for n in range(3):
        start = p.peek()
        member = p.scalar()
        symbols = member.free_symbols
        axes = [k for k, name in enumerate(AXES) if SYMBOLS[name] in symbols]
        if len(axes) != 1:
            raise p.error("each part of the symmetric form has one of x, y, z", start)
        axis = axes[0]
        poly = coefficients(member, (SYMBOLS[AXES[axis]],))
        if axis in point or total_degree(poly) != 1:
            raise p.error(f"{AXES[axis]} is not read as (… − a)/b here", start)
        slope, constant = coeff(poly, 1), coeff(poly, 0)
        direction[axis], point[axis] = 1 / slope, -constant / slope
        if n < 2:
            p.expect("=")
    p.expect_end()
    return Ray(Vec3(*(point[k] for k in range(3))), Vec3(*(direction[k] for k in range(3))))


def with_t(p: Parser) -> str:
    """``(1, 0, 0) + (1, 0, -2)`` with the missing t put in: ``(1, 0, 0) + t(1, 0, -2)``."""
    depth = 0
    for k, tok in enumerate(p.tokens[:-1]):
        depth += {"(": 1, ")": -1}.get(tok.kind, 0)
        after = p.tokens[k + 1]
        if depth == 0 and tok.kind == "op" and tok.text in "+-" and after.kind == "(" and k:
            return (p.text[: after.pos] + "t" + p.text[after.pos :]).strip()
    return ""


def linear_in_t(value: Term) -> tuple[sp.Expr, sp.Expr] | None:
    """(a, b) of a flat value a + b·t, each built from its terms as :func:`~.coeffs.of_term` builds
    a coefficient (None: x, y, z or a power of t in it, for the lines that say so)."""
    parts: tuple[E.Poly, E.Poly] = ({}, {})
    for (mono, s), q in value.poly.items():  # type: ignore[union-attr]
        if mono[0] or mono[1] or mono[2] or mono[3] > 1:
            return None
        parts[mono[3]][(E.ONE, s)] = q
    return E.build(parts[0]), E.build(parts[1])
