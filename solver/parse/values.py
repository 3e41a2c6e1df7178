"""The values the expression grammar builds, and the arithmetic on them, with its limits.

A :class:`Term` is a sympy scalar together with two cheap bounds — its total degree in the
variables and how many terms it has when multiplied out — so a typed expression can never make
sympy expand something huge. A :class:`VecTerm` is three Terms. Every operation that could make a
value grow checks the limits first and raises :class:`~solver.errors.LimitError`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from math import comb

import sympy as sp

from ..core.vector import Vec3
from ..errors import LimitError
from . import exact as E
from .guard import PARSE_CACHE_SIZE, guarded, remembered, sympy_guard

__all__ = ["PARSE_CACHE_SIZE", "guarded", "remembered", "sympy_guard"]  # and the values below


MAX_POWER = 4  # the largest exponent
MAX_DEGREE = 4  # the largest total degree of a polynomial in x, y, z, t
MAX_TERMS = 1000  # the most terms an expression may have when multiplied out
MAX_BITS = 665  # about 200 decimal digits in any numerator or denominator
SYMBOL_OF = tuple(sp.Symbol(name, real=True) for name in ("x", "y", "z", "t"))
_SYMBOL_SETS = tuple(frozenset(SYMBOL_OF[k] for k in ks) for ks in E.INDEX_SETS)


class Term:
    """A scalar: ``expr`` with bounds on its ``degree`` and its expanded ``size`` (terms).

    A Term the grammar builds also holds ``poly``, the same value multiplied out in exact
    Python numbers (:mod:`.exact`), and, while ``flat``, the sympy value is just that polynomial
    summed (what sympy's own arithmetic gives while it keeps the value multiplied out), made
    only when ``expr`` is first asked for. Once an operation leaves sympy's value unexpanded,
    such as ``(x - 1)^2`` or ``√2·(x + 1)``, the result's ``expr`` is sympy's, computed as it
    always was (the same operation on the operands' sympy values, deferred until it is asked
    for while ``bits`` bounds every rational in it well inside the size limit), and ``poly``
    still gives its coefficients.
    """

    __slots__ = ("_expr", "_make", "bits", "degree", "flat", "names", "poly", "size")

    def __init__(
        self,
        expr: sp.Expr | None = None,
        degree: int = 0,
        size: int = 1,
        *,
        poly: E.Poly | None = None,
        flat: bool = False,
    ) -> None:
        self._expr = expr
        self.degree = degree
        self.size = size
        self.poly = poly
        self.flat = flat and poly is not None
        self._make: Callable[[], sp.Expr] | None = None
        self.bits = 0
        self.names: frozenset[int] = frozenset()  # a deferred value's variables (0 x … 3 t)

    @property
    def expr(self) -> sp.Expr:
        if self._expr is None:
            if self._make is not None:
                self._expr, self._make = self._make(), None
            else:
                self._expr = E.build(self.poly)  # type: ignore[arg-type]
        return self._expr

    @property
    def symbols(self) -> frozenset[sp.Symbol]:
        """The variables in ``expr`` (from the polynomial while it is flat)."""
        if self.flat:
            return _SYMBOL_SETS[E.variable_mask(self.poly)]  # type: ignore[arg-type]
        if self._make is not None and self.names == E.variables(self.poly):  # type: ignore[arg-type]
            return frozenset(SYMBOL_OF[k] for k in self.names)  # none of them cancelled
        return frozenset(self.expr.free_symbols)

    def uses(self, index: int) -> bool:
        """Whether the variable ``index`` (0 x … 3 t) is in ``expr``, as ``symbols`` says (read
        off the polynomial's bits while it is flat: no sympy symbol hashed)."""
        if self.flat:
            return bool(E.variable_mask(self.poly) >> index & 1)  # type: ignore[arg-type]
        return SYMBOL_OF[index] in self.symbols

    def rational(self) -> int | Fraction | None:
        """The rational number this is, read without sympy (None: not one, or not flat)."""
        return E.rational_value(self.poly) if self.flat else None  # type: ignore[arg-type]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Term):
            return NotImplemented
        return (self.expr, self.degree, self.size) == (other.expr, other.degree, other.size)

    def __hash__(self) -> int:
        return hash((self.expr, self.degree, self.size))

    def __repr__(self) -> str:
        return f"Term(expr={self.expr!r}, degree={self.degree}, size={self.size})"


_new = object.__new__
_NO_NAMES: frozenset[int] = frozenset()


def flat_term(poly: E.Poly, degree: int = 0, size: int = 1, expr: sp.Expr | None = None) -> Term:
    """``Term(expr, degree, size, poly=poly, flat=True)`` for a polynomial (never None), made
    without the keyword call (a value of the grammar is made at every operation)."""
    term = _new(Term)
    term._expr, term.degree, term.size, term.poly, term.flat = expr, degree, size, poly, True
    term._make, term.bits, term.names = None, 0, _NO_NAMES
    return term


def number(value: int | Fraction, expr: sp.Expr | None = None) -> Term:
    """A typed number (``expr``, when given, is its sympy value already made)."""
    return flat_term(E.constant(value), 0, 1, expr)


def variable(index: int) -> Term:
    """x, y, z or t (index 0 … 3)."""
    return flat_term(E.variable(index), 1, 1, SYMBOL_OF[index])


@dataclass(frozen=True)
class VecTerm:
    """A vector of three Terms."""

    items: tuple[Term, Term, Term]

    def vec3(self) -> Vec3:
        return Vec3(*(c.expr for c in self.items))


Value = Term | VecTerm


def unwrap(value: Value) -> sp.Expr | Vec3:
    """The sympy scalar or the :class:`Vec3` a value stands for."""
    return value.vec3() if isinstance(value, VecTerm) else value.expr


def check_size(expr: sp.Expr) -> None:
    """Refuse numbers with more than about 200 digits."""
    if _too_big(expr):
        _refuse_size()


def _refuse_size() -> None:
    raise LimitError(
        "a number in this calculation has more than 200 digits: raysolve refuses numbers that large"
    )


def _too_big(expr: sp.Expr) -> bool:
    """Whether any rational in the tree has more than MAX_BITS bits above or below the line
    (a walk over ``args``: ``expr.atoms(sp.Rational)`` does the same several times slower)."""
    if expr.is_Rational:
        return expr.p.bit_length() > MAX_BITS or expr.q.bit_length() > MAX_BITS
    return any(_too_big(arg) for arg in expr.args)


def _limits(degree: int, size: int) -> None:
    if degree > MAX_DEGREE:
        raise LimitError(
            f"this expression has degree {degree} in the variables: raysolve allows at most "
            f"degree {MAX_DEGREE}"
        )
    if size > MAX_TERMS:
        raise LimitError(
            f"this expression would have about {size} terms multiplied out: raysolve allows "
            f"at most {MAX_TERMS}"
        )


def _checked(expr: sp.Expr, degree: int, size: int) -> Term:
    _limits(degree, size)
    if not expr.is_Atom and not expr.is_Add and (degree == 0 or not expr.free_symbols):
        expr = sp.expand(expr)  # a constant: keep it in the canonical a + b√c form
        size = len(expr.args) if expr.is_Add else 1
    check_size(expr)
    return Term(expr, degree, size)


def _flat(poly: E.Poly, degree: int, size: int, recount: bool = False) -> Term:
    """The checks of :func:`_checked` on a value sympy keeps multiplied out. ``recount``: sympy's
    unexpanded value is a product or power that :func:`_checked` expands when it is constant
    (then its terms are counted, as there); a sum or a single number keeps ``size``."""
    _limits(degree, size)
    if recount and E.is_constant(poly):
        size = len(poly) if len(poly) > 1 else 1
    if E.too_big(poly, MAX_BITS):
        _refuse_size()
    return flat_term(poly, degree, size)


def _also(term: Term, poly: E.Poly | None) -> Term:
    """``term`` (sympy's value) with its multiplied-out polynomial, for reading coefficients."""
    term.poly = poly
    return term


def _bits(t: Term) -> int:
    """A bound on the bits of every rational in ``t``'s sympy value."""
    if t.flat:
        return E.bits(t.poly)  # type: ignore[arg-type]
    if t._make is not None:
        return t.bits
    return MAX_BITS + 1  # a value sympy has made: not deferred


def _names(t: Term) -> frozenset[int]:
    """The variables of a flat or deferred value's sympy value (its operands' together)."""
    return E.variables(t.poly) if t.flat else t.names  # type: ignore[arg-type]


def _later(
    make: Callable[[], sp.Expr],
    poly: E.Poly | None,
    degree: int,
    size: int,
    bits: int,
    *operands: Term,
) -> Term | None:
    """A non-constant result whose sympy value ``make`` makes when asked (None: make it now)."""
    if poly is None or E.is_constant(poly) or bits > MAX_BITS:
        return None
    _limits(degree, size)
    term = Term(None, degree, size, poly=poly)
    term._make, term.bits = make, bits
    term.names = frozenset().union(*(_names(t) for t in operands))
    return term


def _both(a: Term, b: Term) -> bool:
    return a.poly is not None and b.poly is not None


def _single(t: Term) -> bool:
    return len(t.poly) == 1  # type: ignore[arg-type]


def _recount(a: E.Poly, b: E.Poly, product: E.Poly) -> bool:
    """Whether sympy's a·b, for constants a and b, is a product :func:`_checked` expands: not
    a zero, not one number (two single terms collapse), not a sum (a rational distributes)."""
    if not a or not b:
        return False
    if len(a) == 1 and len(b) == 1:
        return E.rational_value(product) is None
    return E.rational_value(a) is None and E.rational_value(b) is None


def add(a: Term, b: Term, sign: int = 1) -> Term:
    """a + b (sign 1) or a − b (sign −1)."""
    if a.flat and b.flat:
        poly = E.add(a.poly, b.poly, sign)  # type: ignore[arg-type]
        size = a.size + b.size
        if a.degree == b.degree == 0 or E.is_constant(poly):
            size = len(poly) if len(poly) > 1 else 1
        degree = a.degree if a.degree >= b.degree else b.degree
        if degree > MAX_DEGREE or size > MAX_TERMS:  # what _flat checks, without its call
            _limits(degree, size)
        if E.too_big(poly, MAX_BITS):
            _refuse_size()
        return flat_term(poly, degree, size)
    if _both(a, b):
        later = _later(
            (lambda: a.expr + b.expr) if sign > 0 else (lambda: a.expr - b.expr),
            E.add(a.poly, b.poly, sign),  # type: ignore[arg-type]
            max(a.degree, b.degree),
            a.size + b.size,
            _bits(a) + _bits(b) + 1,
            a,
            b,
        )
        if later is not None:
            return later
    expr = a.expr + b.expr if sign > 0 else a.expr - b.expr
    size = a.size + b.size
    if a.degree == b.degree == 0 or not expr.free_symbols:  # degree 0: no variable in it
        size = len(expr.args) if expr.is_Add else 1
    term = _checked(expr, max(a.degree, b.degree), size)
    return _also(term, E.add(a.poly, b.poly, sign) if _both(a, b) else None)  # type: ignore[arg-type]


def mul(a: Term, b: Term) -> Term:
    """a·b."""
    degree, size = a.degree + b.degree, a.size * b.size
    if a.flat and b.flat and _keeps_flat(a, b):
        poly = E.mul(a.poly, b.poly)  # type: ignore[arg-type]
        if poly is not None:
            return _flat(poly, degree, size, _recount(a.poly, b.poly, poly))  # type: ignore[arg-type]
    poly = E.mul(a.poly, b.poly) if _both(a, b) else None  # type: ignore[arg-type]
    later = _later(lambda: a.expr * b.expr, poly, degree, size, _bits(a) + _bits(b) + 1, a, b)
    if later is not None:
        return later
    return _also(_checked(a.expr * b.expr, degree, size), poly)


def _keeps_flat(a: Term, b: Term) -> bool:
    """Whether sympy's a·b is multiplied out: a rational times anything (it distributes), two
    constants (expanded), or two single terms."""
    if a.rational() is not None or b.rational() is not None:
        return True
    if E.is_constant(a.poly) and E.is_constant(b.poly):  # type: ignore[arg-type]
        return True
    return _single(a) and _single(b)


def div(a: Term, b: Term) -> Term:
    """a / b, where b is a non-zero constant (the caller checks)."""
    inverse = E.inverse(b.poly) if b.flat else None  # type: ignore[arg-type]
    if a.flat and inverse is not None:
        one_over = flat_term(inverse)
        if _keeps_flat(a, one_over):
            poly = E.mul(a.poly, inverse)  # type: ignore[arg-type]
            if poly is not None:
                return _flat(poly, a.degree, a.size, _recount(a.poly, inverse, poly))  # type: ignore[arg-type]
    poly = E.mul(a.poly, inverse) if a.poly is not None and inverse is not None else None
    later = _later(lambda: a.expr / b.expr, poly, a.degree, a.size, _bits(a) + _bits(b) + 1, a)
    if later is not None:
        return later
    return _also(_checked(a.expr / b.expr, a.degree, a.size), poly)


def power(base: Term, n: int) -> Term:
    """base**n for a whole number 0 ≤ n ≤ MAX_POWER (the caller checks n)."""
    size = comb(base.size + n - 1, n) if base.size > 1 else 1
    if base.flat and (n <= 1 or _single(base) or E.is_constant(base.poly)):  # type: ignore[arg-type]
        poly = E.power(base.poly, n)  # type: ignore[arg-type]
        if poly is not None:
            if n == 0:
                recount = False  # 1
            elif n == 1:
                recount = len(base.poly) == 1 and E.rational_value(poly) is None  # type: ignore[arg-type]
            elif len(base.poly) == 1:  # type: ignore[arg-type]
                recount = E.rational_value(poly) is None
            else:
                recount = bool(base.poly)
            return _flat(poly, base.degree * n, size, recount)
    poly = E.power(base.poly, n) if base.poly is not None else None
    bits = n * (_bits(base) + 1)
    later = _later(lambda: base.expr**n, poly, base.degree * n, size, bits, base)
    if later is not None:
        return later
    return _also(_checked(base.expr**n, base.degree * n, size), poly)


def neg(a: Value) -> Value:
    """−a."""
    if isinstance(a, VecTerm):
        return VecTerm(tuple(neg(c) for c in a.items))  # type: ignore[arg-type]
    poly = E.neg(a.poly) if a.poly is not None else None
    if a.flat:
        return flat_term(poly, a.degree, a.size)  # type: ignore[arg-type]
    if a._make is not None:
        term = Term(None, a.degree, a.size, poly=poly)
        term._make, term.bits, term.names = (lambda: -a.expr), a.bits, a.names
        return term
    return Term(-a.expr, a.degree, a.size, poly=poly)


def root(value: int | Fraction) -> Term:
    """√value for a rational value ≥ 0, in sympy's form."""
    poly = E.root(value)
    if poly is not None:
        return flat_term(poly)
    return Term(sp.sqrt(E.sympy_rational(value)), poly=None)


def is_zero(expr: sp.Expr) -> bool:
    """Whether a constant is exactly zero (canonical after expansion and rationalising)."""
    if expr.is_Rational:
        return expr == 0
    if expr.is_zero is not None:
        return bool(expr.is_zero)
    return sp.expand(sp.radsimp(expr)) == 0
