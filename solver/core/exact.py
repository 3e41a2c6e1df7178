"""Exact decisions on algebraic numbers: signs and comparisons that never guess; and equations in t
compared as the notes compare them (the same step when they have the same solutions)."""

from __future__ import annotations

import sympy as sp

from .scalar import exact, one_surd, sign
from .vector import Vec3

__all__ = [
    "MAX_DEGREE",
    "T",
    "coefficients",
    "compare",
    "degree",
    "equivalent",
    "exact",
    "is_unit",
    "is_zero",
    "order_key",
    "poly",
    "proportional",
    "real_roots",
    "same",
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


def order_key(value: sp.Expr) -> sp.Float:
    """A sort key for exact reals (t values, roots): the value to 30 digits."""
    return sp.N(value, 30)


def is_zero(value: sp.Expr) -> bool:
    return sign(value) == 0


def same(a: sp.Expr | Vec3, b: sp.Expr | Vec3) -> bool:
    """Exact equality of two numbers, two vectors or two expressions in t."""
    if isinstance(a, Vec3) != isinstance(b, Vec3):
        return False
    if isinstance(a, Vec3):
        return all(same(p, q) for p, q in zip(a, b, strict=True))  # type: ignore[arg-type]
    diff = sp.expand(a - b)
    return not diff.free_symbols and is_zero(diff)


# ----- polynomials in t ---------------------------------------------------------------------

MAX_DEGREE = 4


def poly(expr: sp.Expr) -> sp.Poly | None:
    """``expr`` as a polynomial in t (None when it is not one, or is of degree above 4)."""
    if expr.free_symbols - {T}:
        return None
    p = sp.Poly(sp.expand(expr), T)
    return p if p.degree() <= MAX_DEGREE else None


def proportional(a: sp.Expr, b: sp.Expr) -> bool:
    """a = k·b for a constant k ≠ 0 (as polynomials in t)."""
    pa, pb = poly(a), poly(b)
    if pa is None or pb is None or pa.is_zero or pb.is_zero or pa.degree() != pb.degree():
        return False
    cross = sp.Poly(sp.expand(pa.as_expr() * pb.LC() - pb.as_expr() * pa.LC()), T)
    return all(is_zero(simplest(c)) for c in cross.all_coeffs())


def real_roots(expr: sp.Expr) -> tuple[sp.Expr, ...] | None:
    """The real solutions of expr = 0, smallest first (None: not a polynomial in t, or 0 = 0)."""
    p = poly(expr)
    if p is None or p.is_zero:
        return None
    if p.degree() == 0:
        return ()
    found = sp.roots(p, T)
    if sum(found.values()) != p.degree():  # a quartic sympy cannot solve in radicals
        return None
    real = {simplest(r) for r in found if r.is_real}
    return tuple(sorted(real, key=order_key))


def equivalent(a: sp.Expr, b: sp.Expr) -> bool:
    """Same solutions: proportional, or the same non-empty set of real roots."""
    if proportional(a, b):
        return True
    ra, rb = real_roots(a), real_roots(b)
    if not ra or not rb or len(ra) != len(rb):
        return False
    return all(is_zero(simplest(x - y)) for x, y in zip(ra, rb, strict=True))


def degree(expr: sp.Expr) -> int | None:
    """The degree in t of a polynomial (None: not one, or zero)."""
    p = poly(expr)
    return None if p is None or p.is_zero else p.degree()


def coefficients(expr: sp.Expr) -> tuple[sp.Expr, ...]:
    """(a, b, c) of a t² + b t + c (or (a, b) of a linear one), highest power first."""
    p = poly(expr)
    return tuple(p.all_coeffs()) if p is not None else ()
