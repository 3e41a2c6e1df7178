"""Equations in t compared as the notes compare them: two equations are the same step when they
have the same solutions — proportional polynomials, or the same set of real roots."""

from __future__ import annotations

import sympy as sp

from ...core.exact import T, sign, simplest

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
    la, lb = pa.LC(), pb.LC()
    return _zero(pa.as_expr() * lb - pb.as_expr() * la)


def _zero(expr: sp.Expr) -> bool:
    p = sp.Poly(sp.expand(expr), T)
    return all(sign(simplest(c)) == 0 for c in p.all_coeffs())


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
    return tuple(sorted(real, key=lambda r: sp.N(r, 30)))


def equivalent(a: sp.Expr, b: sp.Expr) -> bool:
    """Same solutions: proportional, or the same non-empty set of real roots."""
    if proportional(a, b):
        return True
    ra, rb = real_roots(a), real_roots(b)
    if not ra or not rb or len(ra) != len(rb):
        return False
    return all(sign(simplest(x - y)) == 0 for x, y in zip(ra, rb, strict=True))


def degree(expr: sp.Expr) -> int | None:
    p = poly(expr)
    return None if p is None or p.is_zero else p.degree()


def coefficients(expr: sp.Expr) -> tuple[sp.Expr, ...]:
    """(a, b, c) of a t² + b t + c (or (a, b) of a linear one), highest power first."""
    p = poly(expr)
    return tuple(p.all_coeffs()) if p is not None else ()
