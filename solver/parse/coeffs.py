"""The coefficients of a polynomial, read off the sympy tree the grammar built.

``sp.Poly(expr, x, y, z)`` answers the same question, but builds its options, domain and
monomials every time: about nine tenths of parsing a plane went there (issue 14). The grammar
only ever builds sums, products and whole powers of x, y, z, t and exact constants, so a walk
over that tree gives the coefficients directly. Each coefficient is put in the form Poly gives
it (rationals as they are, any other constant expanded, as Poly expands the whole expression
first), so nothing changes for the callers. A node of any other kind, or a surd in a denominator
such as 1/(1 + √2) (whose written form Poly's domain arithmetic decides), falls back to Poly.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import lru_cache
from operator import itemgetter

import sympy as sp

from . import exact as E
from .values import SYMBOL_OF, Term

Monomial = tuple[int, ...]
Coefficients = dict[Monomial, sp.Expr]


class PolyTerms(dict):
    """The fallback: coefficients read through sympy's ``Poly``, which then answers every
    question itself (a coefficient, a degree, zero or not), exactly as before."""

    def __init__(self, poly: sp.Poly) -> None:
        super().__init__(poly.as_dict())
        self.poly = poly


def coefficients(expr: sp.Expr, gens: Sequence[sp.Symbol]) -> Coefficients:
    """{exponents: coefficient} of ``expr`` as a polynomial in ``gens``, zero terms left out:
    what ``sp.Poly(expr, *gens)`` says (read off the tree, or through Poly itself)."""
    read = _read(expr, gens)
    return read if read is not None else PolyTerms(sp.Poly(expr, *gens))


def sides(
    lhs: sp.Expr, rhs: sp.Expr, gens: Sequence[sp.Symbol]
) -> tuple[Coefficients, Coefficients, Coefficients]:
    """The coefficients of ``lhs``, of ``rhs`` and of lhs − rhs, as ``Poly(lhs) - Poly(rhs)``
    gives them. Without a surd in a denominator the difference is a plain subtraction (Poly's
    cancelling and expanding leaves such constants as they are); with one, it is Poly's."""
    left, right = _read(lhs, gens), _read(rhs, gens)
    if left is None or right is None:
        a, b = sp.Poly(lhs, *gens), sp.Poly(rhs, *gens)
        return PolyTerms(a), PolyTerms(b), PolyTerms(a - b)
    diff: Coefficients = {}
    for mono in (*left, *(m for m in right if m not in left)):
        value = left.get(mono, sp.S.Zero) - right.get(mono, sp.S.Zero)
        if value != 0:
            diff[mono] = value
    return left, right, diff


def of_term(value: Term | sp.Expr, gens: Sequence[sp.Symbol]) -> Coefficients:
    """:func:`coefficients` of a value of the grammar, read off its exact polynomial when it has
    one (no sympy tree is walked or made but each coefficient's)."""
    if isinstance(value, Term):
        read = from_poly(value.poly, gens) if value.poly is not None else None
        return read if read is not None else coefficients(value.expr, gens)
    return coefficients(value, gens)


def term_sides(
    lhs: Term, rhs: Term, gens: Sequence[sp.Symbol]
) -> tuple[Coefficients, Coefficients, Coefficients]:
    """:func:`sides` of two values of the grammar, read off their polynomials where they can be."""
    if lhs.poly is not None and rhs.poly is not None:
        left, right = from_poly(lhs.poly, gens), from_poly(rhs.poly, gens)
        diff = from_poly(E.add(lhs.poly, rhs.poly, -1), gens)
        if left is not None and right is not None and diff is not None:
            return left, right, diff
    return sides(lhs.expr, rhs.expr, gens)


def difference(lhs: Term, rhs: Term, gens: Sequence[sp.Symbol]) -> Coefficients:
    """:func:`coefficients` of lhs − rhs for two values of the grammar."""
    if lhs.poly is not None and rhs.poly is not None:
        read = from_poly(E.add(lhs.poly, rhs.poly, -1), gens)
        if read is not None:
            return read
    return coefficients(lhs.expr - rhs.expr, gens)


def from_poly(poly: E.Poly, gens: Sequence[sp.Symbol]) -> Coefficients | None:
    """The coefficients of an exact polynomial in ``gens``, in Poly's forms (each the sum of its
    terms, which is what expanding gives), or None when a variable outside ``gens`` is in it."""
    places = _places(tuple(gens))
    if places is None:
        return None
    at, others = places
    pick = _picker(at)
    parts: dict[Monomial, E.Poly] = {}
    for (mono, s), q in poly.items():
        for k in others:
            if mono[k]:
                return None
        key = pick(mono)
        part = parts.get(key)
        if part is None:
            parts[key] = {(E.ONE, s): q}
        else:
            part[(E.ONE, s)] = q
    return {key: E.build(part) for key, part in parts.items()}


@lru_cache(maxsize=64)
def _picker(at: tuple[int, ...]) -> Callable[[tuple[int, ...]], Monomial]:
    """The powers of a monomial at the places ``at``, as a tuple (itemgetter's own speed)."""
    if len(at) == 1:
        (k,) = at
        return lambda mono: (mono[k],)
    if not at:
        return lambda mono: ()
    return itemgetter(*at)  # type: ignore[return-value]


@lru_cache(maxsize=64)
def _places(gens: tuple[sp.Symbol, ...]) -> tuple[tuple[int, ...], tuple[int, ...]] | None:
    """Where each of ``gens`` is among x, y, z, t, and the places of the others."""
    index = {s: k for k, s in enumerate(SYMBOL_OF)}
    if any(g not in index for g in gens):
        return None
    at = tuple(index[g] for g in gens)
    return at, tuple(k for k in range(4) if k not in at)


def _read(expr: sp.Expr, gens: Sequence[sp.Symbol]) -> Coefficients | None:
    """The coefficients in Poly's forms, or None where the walk leaves the question to Poly."""
    index = {g: i for i, g in enumerate(gens)}
    raw = _walk(expr, index, len(gens))
    if raw is None:
        return None
    out: Coefficients = {}
    for mono, c in raw.items():
        value = c if c.is_Rational else sp.expand(c)
        if value != 0:
            out[mono] = value
    return out


def is_zero(coeffs: Coefficients) -> bool:
    """Whether it is the zero polynomial."""
    return coeffs.poly.is_zero if isinstance(coeffs, PolyTerms) else not coeffs


def total_degree(coeffs: Coefficients) -> int | float:
    """The largest total degree of a term (−∞ for the zero polynomial, as Poly says)."""
    if isinstance(coeffs, PolyTerms):
        return coeffs.poly.total_degree()
    return max((sum(m) for m in coeffs), default=float("-inf"))


def degree_in(coeffs: Coefficients, axis: int) -> int | float:
    """The largest power of generator ``axis`` (−∞ for the zero polynomial)."""
    if isinstance(coeffs, PolyTerms):
        return coeffs.poly.degree(coeffs.poly.gens[axis])
    return max((m[axis] for m in coeffs), default=float("-inf"))


def coeff(coeffs: Coefficients, *exponents: int) -> sp.Expr:
    """The coefficient of one monomial (zero when it is absent)."""
    if isinstance(coeffs, PolyTerms):
        return coeffs.poly.coeff_monomial(exponents)
    return coeffs.get(exponents, sp.S.Zero)


def _walk(expr: sp.Expr, index: dict[sp.Symbol, int], n: int) -> Coefficients | None:
    """Raw coefficients (not yet in Poly's forms), or None for a node the walk cannot read."""
    if expr.is_Symbol:
        at = index.get(expr)
        if at is None:
            return {(0,) * n: expr}
        return {tuple(1 if k == at else 0 for k in range(n)): sp.S.One}
    if expr.is_Number:
        return {(0,) * n: expr} if expr != 0 else {}
    if expr.is_Add:
        total: Coefficients = {}
        for arg in expr.args:
            part = _walk(arg, index, n)
            if part is None:
                return None
            for mono, c in part.items():
                total[mono] = total[mono] + c if mono in total else c
        return total
    if expr.is_Mul:
        product: Coefficients | None = {(0,) * n: sp.S.One}
        for arg in expr.args:
            part = _walk(arg, index, n)
            if part is None:
                return None
            product = _times(product, part)
        return product
    if expr.is_Pow:
        base, exp = expr.args
        if not (base.free_symbols & index.keys()):
            if exp.is_negative and not base.is_Number:
                return None  # 1/(1 + √2): Poly's domain arithmetic decides its written form
            return {(0,) * n: expr}  # a constant such as √2 or 1/√6
        if exp.is_Integer and exp > 0:
            part = _walk(base, index, n)
            if part is None:
                return None
            result: Coefficients = {(0,) * n: sp.S.One}
            for _ in range(int(exp)):
                result = _times(result, part)
            return result
        return None
    if not (expr.free_symbols & index.keys()):
        return {(0,) * n: expr}
    return None


def _times(a: Coefficients, b: Coefficients) -> Coefficients:
    out: Coefficients = {}
    for ma, ca in a.items():
        for mb, cb in b.items():
            mono = tuple(p + q for p, q in zip(ma, mb, strict=True))
            term = ca * cb
            out[mono] = out[mono] + term if mono in out else term
    return out
