"""Exact decisions on algebraic numbers: signs and comparisons that never guess."""

from __future__ import annotations

import sympy as sp

from .scalar import exact, one_surd, sign
from .vector import Vec3

__all__ = [
    "T",
    "compare",
    "exact",
    "is_unit",
    "is_zero",
    "sign",
    "simplest",
    "simplest_vec",
    "unit_vec",
]

T = sp.Symbol("t", real=True)


def simplest(value: sp.Expr) -> sp.Expr:
    """A canonical simplified form of an exact constant (radicals denested and rationalised)."""
    value = sp.nsimplify(value) if isinstance(value, sp.Float) else value
    if value.is_Rational or one_surd(value) is not None:
        return value  # p + q·√m is its own simplest form: denesting and radsimp keep it
    # expand + radsimp is enough for the sums and products of surds a ray problem makes, and
    # avoids sp.simplify, whose first call imports sympy.physics (a quarter of a second).
    value = sp.expand(value)
    if one_surd(value) is not None:
        return value
    return sp.radsimp(sp.sqrtdenest(value))


def discriminant(a: sp.Expr, b: sp.Expr, c: sp.Expr) -> sp.Expr:
    """b² − 4ac of a t² + b t + c, in its simplest form."""
    if all(getattr(v, "is_Rational", False) for v in (a, b, c)):  # in whole numbers: sympy's
        den = b.q * b.q * a.q * c.q  # Rational arithmetic gives this value, more slowly
        return sp.Rational(b.p * b.p * a.q * c.q - 4 * a.p * c.p * b.q * b.q, den)
    return simplest(b**2 - 4 * a * c)


def simplest_vec(v: Vec3) -> Vec3:
    """Each component of ``v`` in its simplest form."""
    return Vec3(*(simplest(c) for c in v))


def unit_vec(v: Vec3) -> Vec3:
    """v/‖v‖, each component in its simplest form (‖v‖² is simplified before its root)."""
    n = sp.sqrt(simplest(v.norm2()))
    return Vec3(*(simplest(c / n) for c in v))


def is_unit(v: Vec3) -> bool:
    """‖v‖ = 1, decided exactly."""
    return sign(v.norm2() - 1) == 0


def compare(a: sp.Expr, b: sp.Expr) -> int:
    """The sign of a − b."""
    return sign(a - b)


def is_zero(value: sp.Expr) -> bool:
    return sign(value) == 0
