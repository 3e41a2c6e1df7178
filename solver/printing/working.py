"""The working values, printed once for every style through the layout primitives.

:class:`_Working` prints Vec3, tuples and the classes of :mod:`solver.core.working`; each style's
printer supplies the primitives (``_row``, ``_op``, ``_paren``, ``_neg``, ``_frac`` …).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import sympy as sp

from solver.core.vector import Vec3
from solver.core.working import (
    Applied,
    Approx,
    Dot,
    Eq,
    Implicit,
    Listing,
    Norm,
    Over,
    PlusMinus,
    Product,
    Range,
    Relation,
    Scaled,
    Squared,
    Sym,
    Terms,
)

from .decimals import Digits, decimal_digits, float_digits
from .forms import (
    _common_surds,
    _is_vector,
    _letter,
    _linear_first,
    _math,
    _number_order,
    _over_one_denominator,
    _split_sign,
    _sumlike,
    _surd,
)

_RELATIONS = {"<": "<", ">": ">", "=": "=", "≤": "≤", "<=": "≤", "≥": "≥", ">=": "≥"}
_RELATIONS |= {"≠": "≠", "!=": "≠", "∈": "∈", "in": "∈"}


class _Working:
    """Vec3, tuples and the working classes; each style supplies the layout primitives."""

    STYLE = "ascii"
    OPS: dict[str, str] = {}
    _in_add = 0
    _forced: frozenset[int] = frozenset()  # radicands a vector writes over √k (see _vector)
    _line: frozenset[int] = frozenset()  # … and every vector of the line being printed

    def emptyPrinter(self, expr: Any) -> Any:
        if isinstance(expr, (str, sp.Basic)):
            return super().emptyPrinter(expr)
        raise TypeError(f"cannot print {type(expr).__name__}")

    def _print_int(self, n: int) -> Any:
        return self._print(sp.Integer(n))

    def _print_Fraction(self, f: Fraction) -> Any:
        return self._print(sp.Rational(f.numerator, f.denominator))

    def _print_float(self, x: float) -> Any:
        return self._print(sp.Float(x))

    def _print_tuple(self, items: tuple) -> Any:
        return self._vector(items)

    _print_list = _print_tuple

    def _print_Vec3(self, v: Vec3) -> Any:
        return self._vector(v.as_tuple())

    def _vector(self, items: tuple) -> Any:
        """(a, b, c); components that are fractions of the same √k share the p/(q√k) form."""
        outer, self._forced = self._forced, self._line | _common_surds(items)
        try:
            parts = []
            for i, x in enumerate(items):
                if i:
                    parts.append(self._op("comma"))
                parts.append(self._print(x))
        finally:
            self._forced = outer
        return self._paren(self._row(*parts))

    def _print_Float(self, x: sp.Float) -> Any:
        """A double as its shortest digits, in the style's scientific notation if it has one."""
        return self._decimal(float_digits(float(x)))

    def _decimal(self, parts: Digits) -> Any:
        raise NotImplementedError  # each style writes decimals its own way

    def _coefficient(self, coef: Any) -> Any:
        """A coefficient before the factor it multiplies (text styles bracket a fraction)."""
        return coef

    # sympy values: the surd form at the top level only, sympy's own form inside a sum; a
    # number that is a sum over one denominator, its rational part first: (3 − √5)/2.

    def _print_Mul(self, expr: sp.Mul) -> Any:
        form = None if self._in_add else _surd(expr, self._forced)
        return self._surd_piece(*form) if form else self._mul(expr)

    def _print_Add(self, expr: sp.Add, order: str | None = None) -> Any:
        over = _over_one_denominator(expr)
        if over is not None:
            return self._frac(*over)
        if expr.is_number:  # each term as it prints alone: 1/10 + 5/√41
            return self._add(expr, order)
        self._in_add += 1
        try:
            return self._add(expr, order)
        finally:
            self._in_add -= 1

    def _as_ordered_terms(self, expr: sp.Expr, order: str | None = None) -> list:
        terms = super()._as_ordered_terms(expr, order=order)
        return _number_order(expr, _linear_first(expr, terms))

    # The working classes.

    def _print_Sym(self, s: Sym) -> Any:
        return self._sym(s.name, s.vector)

    def _print_Norm(self, n: Norm) -> Any:
        piece = self._bars(self._print(n.expr))
        return self._sup2(piece) if n.squared else piece

    def _print_Squared(self, s: Squared) -> Any:
        e = _math(s.expr)
        piece = self._print(e)
        bare = isinstance(e, sp.Symbol) or (isinstance(e, Sym) and not e.vector)
        if not (bare or (isinstance(e, sp.Integer) and e >= 0)):
            piece = self._paren(piece)
        return self._sup2(piece)

    def _print_Scaled(self, s: Scaled) -> Any:
        neg, piece = self._scaled(s, alone=True)
        return self._neg(piece) if neg else piece

    def _scaled(self, s: Scaled, alone: bool = False) -> tuple[bool, Any]:
        """(negative, the rest) of coef·expr the notes' way: 2(0), −(−2t), 1(1, 1, 0), 2t.

        A number negated on its own keeps its brackets, so that y = −(1/2) = −1/2 does not
        read as −1/2 = −1/2; in a sum it is plain subtraction (9 − 1/2).
        """
        neg, coef = _split_sign(s.coef)
        e = _math(s.expr)
        if isinstance(coef, sp.Expr) and coef == 1:
            if _is_vector(e):  # P0 + 1(1, 1, 0) keeps the 1 the notes substitute
                return neg, self._print(e) if neg else self._row(self._print(1), self._print(e))
            number = isinstance(e, sp.Number) and e >= 0 and not (neg and alone)
            bare = _letter(e) or number
            return neg, self._print(e) if bare else self._paren(self._print(e))
        c = self._print(coef)
        if _sumlike(coef) or isinstance(coef, (Dot, Over, Product)):
            c = self._paren(c)
        c = self._coefficient(c)
        body = self._print(e)
        if not (_is_vector(e) or _letter(e)):
            body = self._paren(body)
        return neg, self._row(c, self._gap(c, body), body)

    def _signed(self, x: Any, in_add: bool = False) -> tuple[bool, Any]:
        """(negative, the rest) of one item of a sum, so that it joins with − instead of + −."""
        if isinstance(x, Scaled):
            return self._scaled(x)
        if isinstance(x, Over):
            neg, num = _split_sign(x.numerator)
            if neg:
                return True, self._print(Over(num, x.denominator))
        if isinstance(x, Implicit) and x.items:
            neg, first = self._signed(_math(x.items[0]))
            return neg, self._implicit(first, x.items[1:])
        neg, x = _split_sign(x)
        self._in_add += in_add
        try:
            piece = self._print(x)
        finally:
            self._in_add -= in_add
        return neg, self._paren(piece) if _sumlike(x) and not x.is_Add else piece

    def _print_Terms(self, t: Terms) -> Any:
        items: list[tuple[Any, bool]] = []
        for x in map(_math, t.items):
            if isinstance(x, sp.Add) and _over_one_denominator(x) is None:
                items += [(a, True) for a in self._as_ordered_terms(x)]
            elif isinstance(x, Terms):
                items += [(a, False) for a in x.items]
            else:
                items.append((x, False))
        if not items:
            return self._print(0)
        parts = []
        for i, (x, in_add) in enumerate(items):
            neg, piece = self._signed(x, in_add)
            if i == 0:
                parts.append(self._neg(piece) if neg else piece)
            else:
                parts += [self._op("minus" if neg else "plus"), piece]
        return self._row(*parts)

    def _operand(self, x: Any, first: bool = False) -> Any:
        """x beside · or ±: bracketed when it is a sum, a quotient, or negative after the sign."""
        x = _math(x)
        piece = self._print(x)
        if _sumlike(x) or isinstance(x, (Dot, Over)) or (not first and _split_sign(x)[0]):
            return self._paren(piece)
        return piece

    def _print_Dot(self, d: Dot) -> Any:
        return self._row(self._operand(d.left, True), self._op("dot"), self._operand(d.right))

    def _print_Product(self, p: Product) -> Any:
        parts = []
        for i, x in enumerate(p.items):
            if i:
                parts.append(self._op("times"))
            parts.append(self._operand(x, i == 0))
        return self._row(*parts)

    def _print_Over(self, o: Over) -> Any:
        return self._frac(_math(o.numerator), _math(o.denominator))

    def _print_Applied(self, a: Applied) -> Any:
        arg = self._print(a.arg)
        return self._row(self._print(a.name), arg if _is_vector(a.arg) else self._paren(arg))

    def _print_Eq(self, e: Eq) -> Any:
        """a = b = c; an Approx item follows without "=": t = 2/3 ≈ 0.6667."""
        parts = []
        for i, x in enumerate(e.items):
            if i:
                parts.append(self._op("then" if isinstance(x, Approx) else "="))
            parts.append(self._print(x))
        return self._row(*parts)

    def _print_Relation(self, r: Relation) -> Any:
        if r.op not in _RELATIONS:
            raise ValueError(f"unknown relation {r.op!r}; use one of {' '.join(_RELATIONS)}")
        op = self._op(_RELATIONS[r.op])
        return self._row(self._print(r.left), op, self._print(r.right))

    def _print_Range(self, r: Range) -> Any:
        lo, hi = _math(r.lo), _math(r.hi)
        left = "(" if lo == -sp.oo else "["
        right = ")" if hi == sp.oo else "]"
        inner = self._row(self._print(lo), self._op("comma"), self._print(hi))
        return self._paren(inner, left, right)

    def _print_Approx(self, a: Approx) -> Any:
        v = _math(a.value)
        if _is_vector(v):
            parts = [self._decimal(decimal_digits(c)) for c in v]
            value = self._vector_of(parts)
        else:
            value = self._decimal(decimal_digits(v))
        return self._row(self._op("approx"), value)

    def _vector_of(self, pieces: list) -> Any:
        parts = []
        for i, p in enumerate(pieces):
            if i:
                parts.append(self._op("comma"))
            parts.append(p)
        return self._paren(self._row(*parts))

    def _print_PlusMinus(self, p: PlusMinus) -> Any:
        return self._row(self._print(p.left), self._op("pm"), self._operand(p.right))

    def _print_Implicit(self, m: Implicit) -> Any:
        if not m.items:
            return self._print(1)
        return self._implicit(self._operand(m.items[0], True), m.items[1:])

    def _implicit(self, piece: Any, rest: tuple) -> Any:
        """Juxtapose: ‖v‖²t², 2(−3)t, t(1, 0, −2); a number after the first is bracketed."""
        piece = self._coefficient(piece) if rest else piece
        for x in map(_math, rest):
            body = self._operand(x)
            if isinstance(x, sp.Expr) and x.is_number and not self._is_paren(x):
                body = self._paren(body)
            piece = self._row(piece, self._gap(piece, body), body)
        return piece

    def _is_paren(self, x: Any) -> bool:
        """Already bracketed by _operand (a sum, or negative)."""
        return _sumlike(x) or _split_sign(x)[0]

    def _print_Listing(self, li: Listing) -> Any:
        parts = []
        for i, x in enumerate(li.items):
            if i:
                parts.append(self._op("comma"))
            parts.append(self._print(x))
        return self._row(*parts)
