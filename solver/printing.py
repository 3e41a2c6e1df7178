"""The notes' way of writing exact values, once, for every output format.

One sympy Printer subclass per style ("unicode", "ascii", "latex", "mathml"). Each prints sympy
values the notes' way (5/3, 1/√6, 27/(19√14), 2t² − 6t + 4) and the working values of
:mod:`solver.core.working` through a few layout primitives (``_row``, ``_op``, ``_paren`` …), so the
terminal, Markdown, LaTeX, HTML and JSON outputs always agree.

Conventions: the unicode dot product is ``·`` and the ascii one ``.`` (``*`` is scalar
multiplication); a coefficient written with ``/`` is followed by a space (``2/√3 (1, 0, 0)``);
an interval end at ±∞ is open (``[0, ∞)``).
"""

from __future__ import annotations

import html
import re
from decimal import ROUND_HALF_UP, Decimal
from fractions import Fraction
from typing import Any

import sympy as sp
from sympy.printing.latex import LatexPrinter
from sympy.printing.mathml import MathMLPresentationPrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.str import StrPrinter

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

__all__ = [
    "STYLES",
    "decimal",
    "decimal_vec",
    "fmt",
    "to_ascii",
    "to_latex",
    "to_mathml",
    "to_sympy_str",
    "to_unicode",
]

STYLES = ("unicode", "ascii", "latex", "mathml")
MATHML_NS = "http://www.w3.org/1998/Math/MathML"

_RELATIONS = {"<": "<", ">": ">", "=": "=", "≤": "≤", "<=": "≤", "≥": "≥", ">=": "≥"}
_RELATIONS |= {"≠": "≠", "!=": "≠", "∈": "∈", "in": "∈"}
_GREEK = {"alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "theta": "θ", "lambda": "λ"}
_GREEK |= {"mu": "μ", "pi": "π", "phi": "φ", "omega": "ω", "Omega": "Ω", "Pi": "Π", "Delta": "Δ"}
_SUPER = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


# What a value is, for choosing brackets.


def _math(x: Any) -> Any:
    """ints, Fractions and floats as sympy numbers, lists as tuples; everything else as is."""
    if isinstance(x, bool):
        raise TypeError("a truth value is not a number")
    if isinstance(x, int):
        return sp.Integer(x)
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    if isinstance(x, float):
        return sp.Float(x)
    if isinstance(x, list):
        return tuple(x)
    return x


def _is_vector(x: Any) -> bool:
    return isinstance(x, (Vec3, tuple, list))


def _sumlike(x: Any) -> bool:
    """Prints with an operator looser than a product, so needs brackets inside one."""
    return isinstance(x, (sp.Add, Terms, PlusMinus, Eq, Relation, Approx))


def _letter(x: Any) -> bool:
    """Prints as one name: t, t², v, ‖v‖, P(1); juxtaposes after a coefficient (2t, 2v)."""
    if isinstance(x, sp.Pow):
        return x.base.is_Symbol and x.exp.is_Integer and x.exp > 0
    return isinstance(x, (sp.Symbol, Sym, Norm, Applied))


def _simple(x: Any) -> bool:
    """Needs no brackets as a denominator: a name, a vector, a whole number, √k."""
    x = _math(x)
    if _letter(x) or _is_vector(x) or (isinstance(x, sp.Integer) and x >= 0):
        return True
    return isinstance(x, sp.Pow) and x.exp == sp.S.Half and _simple(x.base)


def _split_sign(x: Any) -> tuple[bool, Any]:
    """(True, −x) when the sympy value x prints with a leading minus, else (False, x)."""
    x = _math(x)
    if isinstance(x, sp.Expr) and not x.is_Add and x.could_extract_minus_sign():
        return True, -x
    if isinstance(x, Scaled):  # −4(2)(4): the sign of the innermost coefficient
        neg, coef = _split_sign(x.coef)
        if neg:
            return True, Scaled(coef, x.expr)
    return False, x


def _surd(expr: sp.Expr) -> tuple[int, int, int] | None:
    """(p, q, k) when expr = c·√k, c a rational non-integer and c·k = p/q: the notes' p/(q√k)."""
    if not isinstance(expr, sp.Mul):
        return None
    c, r = expr.as_coeff_Mul()
    if not (c.is_Rational and not c.is_Integer and r.is_Pow and r.exp == sp.S.Half):
        return None
    if not (r.base.is_Integer and r.base > 1):
        return None
    ck = c * r.base
    if ck.q != 1 and ck.p % int(r.base) == 0:
        return None  # √3/2 stays √3/2 rather than 3/(2√3); −5√14/133 becomes −10/(19√14)
    return int(ck.p), int(ck.q), int(r.base)


def _linear_first(expr: sp.Expr, terms: list) -> list:
    """A line in one variable keeps the notes' order, constant first: 1 + t, 5 − t, 10 − 3t."""
    free = expr.free_symbols
    if len(free) != 1:
        return terms
    (x,) = free
    if not expr.is_polynomial(x) or sp.degree(expr, x) != 1:
        return terms
    return [a for a in terms if not a.has(x)] + [a for a in terms if a.has(x)]


def _split_name(name: str) -> tuple[str, str]:
    """'P0' → ('P', '0'), 'L_par' → ('L', 'par'), 'theta' → ('theta', '')."""
    m = re.fullmatch(r"([^\W\d_]+)_?([0-9]+|(?<=_)\w+)?", name)
    return (m.group(1), m.group(2) or "") if m else (name, "")


# The working values, printed once for every style through the layout primitives.


class _Working:
    """Vec3, tuples and the working classes; each style supplies the layout primitives."""

    STYLE = "ascii"
    OPS: dict[str, str] = {}
    _in_add = 0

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
        parts = []
        for i, x in enumerate(items):
            if i:
                parts.append(self._op("comma"))
            parts.append(self._print(x))
        return self._paren(self._row(*parts))

    # sympy values: the surd form at the top level only, sympy's own form inside a sum.

    def _print_Mul(self, expr: sp.Mul) -> Any:
        form = None if self._in_add else _surd(expr)
        return self._surd_piece(*form) if form else self._mul(expr)

    def _print_Add(self, expr: sp.Add, order: str | None = None) -> Any:
        self._in_add += 1
        try:
            return self._add(expr, order)
        finally:
            self._in_add -= 1

    def _as_ordered_terms(self, expr: sp.Expr, order: str | None = None) -> list:
        return _linear_first(expr, super()._as_ordered_terms(expr, order=order))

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
        neg, piece = self._scaled(s)
        return self._neg(piece) if neg else piece

    def _scaled(self, s: Scaled) -> tuple[bool, Any]:
        """(negative, the rest) of coef·expr the notes' way: 2(0), −(−2t), 1(1, 1, 0), 2t."""
        neg, coef = _split_sign(s.coef)
        e = _math(s.expr)
        if isinstance(coef, sp.Expr) and coef == 1:
            if _is_vector(e):  # P0 + 1(1, 1, 0) keeps the 1 the notes substitute
                return neg, self._print(e) if neg else self._row(self._print(1), self._print(e))
            bare = _letter(e) or (isinstance(e, sp.Number) and e >= 0)
            return neg, self._print(e) if bare else self._paren(self._print(e))
        c = self._print(coef)
        if _sumlike(coef) or isinstance(coef, (Dot, Over, Product)):
            c = self._paren(c)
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
            if isinstance(x, sp.Add):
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
            parts = [self._decimal_piece(decimal(c, style=self.STYLE)) for c in v]
            value = self._vector_of(parts)
        else:
            value = self._decimal_piece(decimal(v, style=self.STYLE))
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


# Plain text: ascii, and unicode on top of it.


class _AsciiPrinter(_Working, StrPrinter):
    """sqrt(6), 2*t^2 - 6*t + 4, 1/sqrt(6), |v|, (1, 2, -1).(1, 0, -2)."""

    STYLE = "ascii"
    MINUS = "-"
    OPS = {"plus": " + ", "minus": " - ", "=": " = ", "dot": ".", "times": "*", "pm": " +/- "}
    OPS |= {
        "approx": "~ ",
        "comma": ", ",
        "then": " ",
        "<": " < ",
        ">": " > ",
        "≤": " <= ",
        "≥": " >= ",
    }
    OPS |= {"≠": " != ", "∈": " in "}

    def doprint(self, expr: Any) -> str:
        return self._print(_math(expr))

    # layout primitives
    def _row(self, *parts: str) -> str:
        return "".join(p for p in parts if p)

    def _op(self, key: str) -> str:
        return self.OPS[key]

    def _paren(self, s: str, left: str = "(", right: str = ")") -> str:
        return left + s + right

    def _neg(self, s: str) -> str:
        return self.MINUS + s

    def _sup2(self, s: str) -> str:
        return s + self._exponent(sp.Integer(2))

    def _bars(self, s: str) -> str:
        return "|" + s + "|"

    def _gap(self, coef: str, body: str) -> str:
        """2*t and 2(0); a fraction keeps its distance: 2/sqrt(3) (1, 0, 0)."""
        if not body.startswith("("):
            return "*"
        return " " if "/" in coef and not (coef.startswith("(") and coef.endswith(")")) else ""

    def _decimal_piece(self, s: str) -> str:
        return s

    def _sym(self, name: str, vector: bool) -> str:
        return name

    def _frac(self, num: Any, den: Any) -> str:
        n, d = self._print(num), self._print(den)
        fraction = isinstance(num, sp.Expr) and num.as_numer_denom()[1] != 1
        if fraction or _sumlike(num) or isinstance(num, (Dot, Over)):
            n = self._paren(n)
        return n + "/" + (d if _simple(den) else self._paren(d))

    def _surd_piece(self, p: int, q: int, k: int) -> str:
        den = self._root(sp.Integer(k))
        if q != 1:
            den = self._paren(self._join(str(q), den))
        return (self.MINUS if p < 0 else "") + f"{abs(p)}/{den}"

    # sympy values
    def _root(self, base: sp.Expr) -> str:
        return f"sqrt({self._print(base)})"

    def _exponent(self, e: sp.Expr) -> str:
        s = self._print(e)
        return "^" + (s if e.is_Atom and not e.is_negative else self._paren(s))

    def _join(self, a: str, b: str) -> str:
        return a + "*" + b

    def _print_Integer(self, n: sp.Integer) -> str:
        return str(n).replace("-", self.MINUS)

    def _print_Rational(self, r: sp.Rational) -> str:
        if r.q == 1:
            return self._print_Integer(r)
        return (self.MINUS if r.p < 0 else "") + f"{abs(r.p)}/{r.q}"

    def _print_Float(self, x: sp.Float) -> str:
        return repr(float(x)).replace("-", self.MINUS)

    def _print_Symbol(self, s: sp.Symbol) -> str:
        return self._sym(s.name, False)

    def _print_Infinity(self, _: Any) -> str:
        return "oo"

    def _print_NegativeInfinity(self, _: Any) -> str:
        return self.MINUS + self._print(sp.oo)

    def _print_Abs(self, a: sp.Abs) -> str:
        return "|" + self._print(a.args[0]) + "|"

    def _print_Pow(self, expr: sp.Pow, rational: bool = False) -> str:
        b, e = expr.base, expr.exp
        if e == sp.S.Half:
            return self._root(b)
        if e.is_negative:
            den = sp.Pow(b, -e)
            return "1/" + self.parenthesize(den, PRECEDENCE["Mul"], strict=False)
        return self.parenthesize(b, PRECEDENCE["Pow"], strict=False) + self._exponent(e)

    def _add(self, expr: sp.Add, order: str | None) -> str:
        out = []
        for i, term in enumerate(self._as_ordered_terms(expr, order=order)):
            neg = term.could_extract_minus_sign()
            s = self._print(-term if neg else term)
            if i == 0:
                out.append(self._neg(s) if neg else s)
            else:
                out.append(self._op("minus" if neg else "plus") + s)
        return "".join(out)

    def _mul(self, expr: sp.Mul) -> str:
        c, rest = expr.as_coeff_Mul()
        if c.is_negative:
            return self._neg(self._print(-expr))
        numer: list[sp.Expr] = []
        denom: list[sp.Expr] = []
        if c.is_Rational:
            numer += [sp.Integer(c.p)] if c.p != 1 else []
            denom += [sp.Integer(c.q)] if c.q != 1 else []
        elif c != 1:
            numer.append(c)
        for f in rest.as_ordered_factors():
            if f.is_Pow and f.exp.is_Rational and f.exp.is_negative:
                denom.append(sp.Pow(f.base, -f.exp))
            else:
                numer.append(f)
        num = self._factors(numer) if numer else "1"
        if not denom:
            return num
        den = self._factors(denom)
        return num + "/" + (self._paren(den) if len(denom) > 1 else den)

    def _factors(self, factors: list[sp.Expr]) -> str:
        pieces = [self.parenthesize(f, PRECEDENCE["Mul"], strict=False) for f in factors]
        out = pieces[0]
        for p in pieces[1:]:
            out = self._join(out, p)
        return out


class _UnicodePrinter(_AsciiPrinter):
    """√6, 2t² − 6t + 4, 1/√6, ‖v‖, P₀, (1, 2, −1)·(1, 0, −2)."""

    STYLE = "unicode"
    MINUS = "−"
    OPS = {"plus": " + ", "minus": " − ", "=": " = ", "dot": "·", "times": "·", "pm": " ± "}
    OPS |= {
        "approx": "≈ ",
        "comma": ", ",
        "then": " ",
        "<": " < ",
        ">": " > ",
        "≤": " ≤ ",
        "≥": " ≥ ",
    }
    OPS |= {"≠": " ≠ ", "∈": " ∈ "}

    def _bars(self, s: str) -> str:
        return "‖" + s + "‖"

    def _gap(self, coef: str, body: str) -> str:
        """2t and 2(0); a fraction keeps its distance: 2/√3 (1, 0, 0), 2/3 t."""
        bracketed = coef.startswith("(") and coef.endswith(")")
        return " " if "/" in coef and not bracketed else ""

    def _sym(self, name: str, vector: bool) -> str:
        base, sub = _split_name(name)
        base = _GREEK.get(base, base)
        if not sub:
            return base
        return base + (sub.translate(_SUB) if sub.isdigit() else "_" + sub)

    def _root(self, base: sp.Expr) -> str:
        s = self._print(base)
        simple = base.is_Symbol or (base.is_Integer and base > 0)
        return "√" + (s if simple else self._paren(s))

    def _exponent(self, e: sp.Expr) -> str:
        if e.is_Integer:
            return str(e).translate(_SUPER)
        return super()._exponent(e)

    def _join(self, a: str, b: str) -> str:
        """2t, 2√3, 3t², but √3·t and 2·3: juxtapose unless that would misread."""
        root_first = a.startswith("√") and not a.endswith(")")
        return a + ("·" if root_first or (a[-1].isdigit() and b[0].isdigit()) else "") + b

    def _print_Infinity(self, _: Any) -> str:
        return "∞"

    def _print_Pi(self, _: Any) -> str:
        return "π"


# LaTeX.


class _LatexPrinter(_Working, LatexPrinter):
    r"""\frac{1}{\sqrt{6}}, -\frac{4}{3}, \vec{P}_0, \|\vec{v}\|, \left(\frac{5}{3}, 0\right)."""

    STYLE = "latex"
    OPS = {"plus": " + ", "minus": " - ", "=": " = ", "dot": r" \cdot ", "times": r" \cdot "}
    OPS |= {
        "pm": r" \pm ",
        "approx": r"\approx ",
        "comma": ", ",
        "then": " ",
        "<": " < ",
        ">": " > ",
    }
    OPS |= {"≤": r" \leq ", "≥": r" \geq ", "≠": r" \neq ", "∈": r" \in "}

    def _row(self, *parts: str) -> str:
        return "".join(p for p in parts if p)

    def _op(self, key: str) -> str:
        return self.OPS[key]

    def _paren(self, s: str, left: str = "(", right: str = ")") -> str:
        """Plain brackets, stretched with \\left/\\right only around a fraction."""
        return rf"\left{left}{s}\right{right}" if r"\frac" in s else left + s + right

    def _neg(self, s: str) -> str:
        return "-" + s

    def _sup2(self, s: str) -> str:
        return s + "^{2}"

    def _bars(self, s: str) -> str:
        return rf"\left\|{s}\right\|" if r"\frac" in s else rf"\|{s}\|"

    def _gap(self, coef: str, body: str) -> str:
        return " " if coef[-1].isalpha() and body[0].isalpha() else ""

    def _decimal_piece(self, s: str) -> str:
        return s

    def _sym(self, name: str, vector: bool) -> str:
        base, sub = _split_name(name)
        if base in _GREEK:
            base = "\\" + base
        elif len(base) > 1:
            base = rf"\mathrm{{{base}}}"
        if vector:
            base = rf"\vec{{{base}}}"
        if not sub:
            return base
        if not sub.isdigit():
            sub = rf"\mathrm{{{sub}}}"
        return base + "_" + (sub if len(sub) == 1 else "{" + sub + "}")

    def _frac(self, num: Any, den: Any) -> str:
        return rf"\frac{{{self._print(num)}}}{{{self._print(den)}}}"

    def _surd_piece(self, p: int, q: int, k: int) -> str:
        den = rf"\sqrt{{{k}}}" if q == 1 else rf"{q}\sqrt{{{k}}}"
        return ("-" if p < 0 else "") + rf"\frac{{{abs(p)}}}{{{den}}}"

    def _print_Rational(self, r: sp.Rational) -> str:
        if r.q == 1:
            return str(r.p)
        return ("-" if r.p < 0 else "") + rf"\frac{{{abs(r.p)}}}{{{r.q}}}"

    def _print_Float(self, x: sp.Float) -> str:
        return repr(float(x))

    def _add(self, expr: sp.Add, order: str | None) -> str:
        return LatexPrinter._print_Add(self, expr, order)

    def _mul(self, expr: sp.Mul) -> str:
        s = LatexPrinter._print_Mul(self, expr)
        return "-" + s[2:] if s.startswith("- ") else s


# MathML (presentation markup; the <math> element is added by to_mathml).


class _MathMLPrinter(_Working, MathMLPresentationPrinter):
    """<mfrac>, <msqrt>, <mover><mi>n</mi><mo>→</mo></mover>, brackets as <mo> in an <mrow>."""

    STYLE = "mathml"
    OPS = {"plus": "+", "minus": "−", "=": "=", "dot": "·", "times": "·", "pm": "±"}
    OPS |= {"approx": "≈", "comma": ",", "<": "&lt;", ">": "&gt;", "≤": "≤", "≥": "≥"}
    OPS |= {"≠": "≠", "∈": "∈"}

    _print_int = MathMLPresentationPrinter._print_int  # sympy's Integer printing calls it

    def doprint(self, expr: Any) -> str:
        """The markup, with sympy's entities (&InvisibleTimes;, &#x221E;) as characters, so that
        it is well-formed XML as well as HTML."""
        xml = self._print(_math(expr)).toxml()
        xml = re.sub(r"&(?!lt;|gt;|amp;|quot;|apos;)#?\w+;", lambda m: html.unescape(m[0]), xml)
        # a real minus sign (U+2212), never a hyphen: sympy writes <mo>-</mo> and <mn>-3</mn>
        xml = xml.replace("<mo>-</mo>", "<mo>−</mo>")
        return re.sub(r"<mn>-([^<]*)</mn>", r"<mrow><mo>−</mo><mn>\1</mn></mrow>", xml)

    def _el(self, tag: str, *children: Any, text: str | None = None) -> Any:
        el = self.dom.createElement(tag)
        if text is not None:
            el.appendChild(self.dom.createTextNode(text))
        for c in children:
            el.appendChild(c)
        return el

    def _row(self, *parts: Any) -> Any:
        parts = tuple(p for p in parts if p is not None)
        return parts[0] if len(parts) == 1 else self._el("mrow", *parts)

    def _op(self, key: str) -> Any:
        return None if key == "then" else self._el("mo", text=self.OPS[key])

    def _paren(self, x: Any, left: str = "(", right: str = ")") -> Any:
        return self._el("mrow", self._el("mo", text=left), x, self._el("mo", text=right))

    def _neg(self, x: Any) -> Any:
        return self._el("mrow", self._el("mo", text="−"), x)

    def _sup2(self, x: Any) -> Any:
        return self._el("msup", x, self._el("mn", text="2"))

    def _bars(self, x: Any) -> Any:
        return self._paren(x, "‖", "‖")

    def _gap(self, coef: Any, body: Any) -> None:
        return None

    def _decimal_piece(self, s: str) -> Any:
        if s.startswith("-"):
            return self._neg(self._decimal_piece(s[1:]))
        return self._el("mi", text="∞") if s == "oo" else self._el("mn", text=s)

    def _sym(self, name: str, vector: bool) -> Any:
        base, sub = _split_name(name)
        el = self._el("mi", text=_GREEK.get(base, base))
        if vector:
            el = self._el("mover", el, self._el("mo", text="→"))
        if not sub:
            return el
        return self._el("msub", el, self._el("mn" if sub.isdigit() else "mi", text=sub))

    def _frac(self, num: Any, den: Any) -> Any:
        return self._el("mfrac", self._print(num), self._print(den))

    def _surd_piece(self, p: int, q: int, k: int) -> Any:
        den = self._el("msqrt", self._el("mn", text=str(k)))
        if q != 1:
            den = self._el("mrow", self._el("mn", text=str(q)), self._el("mo", text="⁢"), den)
        frac = self._el("mfrac", self._el("mn", text=str(abs(p))), den)
        return self._neg(frac) if p < 0 else frac

    def _add(self, expr: sp.Add, order: str | None) -> Any:
        return MathMLPresentationPrinter._print_Add(self, expr, order)

    def _mul(self, expr: sp.Mul) -> Any:
        return MathMLPresentationPrinter._print_Mul(self, expr)


_PRINTERS = {
    "unicode": _UnicodePrinter,
    "ascii": _AsciiPrinter,
    "latex": _LatexPrinter,
    "mathml": _MathMLPrinter,
}


# The public API.


def fmt(value: Any, style: str = "unicode") -> str:
    """value (sympy, int, Vec3, tuple or a working value) printed in style (see STYLES)."""
    if style not in _PRINTERS:
        raise ValueError(f"unknown style {style!r}; use one of {', '.join(STYLES)}")
    if isinstance(value, str):
        raise TypeError("printing takes values, not pre-formatted strings")
    return _PRINTERS[style]().doprint(value)


def to_unicode(value: Any) -> str:
    return fmt(value, "unicode")


def to_ascii(value: Any) -> str:
    return fmt(value, "ascii")


def to_latex(value: Any) -> str:
    return fmt(value, "latex")


def to_mathml(value: Any, display: bool = False) -> str:
    """A whole <math> element; display=True makes it a block."""
    block = ' display="block"' if display else ""
    return f'<math xmlns="{MATHML_NS}"{block}>{fmt(value, "mathml")}</math>'


def to_sympy_str(value: Any) -> str | list[str]:
    """Standard sympy syntax, for JSON ("5/3", "-sqrt(2)/2"); a list of them for a vector."""
    x = _math(value)
    if _is_vector(x):
        return [sp.sstr(_math(c)) for c in x]
    if isinstance(x, sp.Basic):
        return sp.sstr(x)
    raise TypeError(f"cannot write {type(value).__name__} in sympy syntax")


def decimal(value: Any, digits: int = 4, style: str = "ascii") -> str:
    """value to `digits` significant figures, rounded half up: 2/3 → 0.6667, 0 → 0, 10⁷ → 1e+07.

    The minus sign is "-" except in style="unicode" (−); ±∞ prints as oo / ∞ / \\infty.
    """
    x = _math(value)
    if not isinstance(x, sp.Expr):
        raise TypeError(f"cannot write {type(value).__name__} as a decimal")
    minus = "−" if style == "unicode" else "-"
    if x.is_infinite and x.is_extended_real:
        inf = {"unicode": "∞", "latex": r"\infty"}.get(style, "oo")
        return (minus if x.is_negative else "") + inf
    v = sp.N(x, digits + 15)
    if not (v.is_Number and v.is_real):
        raise ValueError(f"{sp.sstr(x)} has no real decimal value")
    if v == 0:
        return "0"
    d = Decimal(str(v))
    d = d.quantize(Decimal(1).scaleb(d.adjusted() - digits + 1), rounding=ROUND_HALF_UP)
    mantissa, _, exponent = format(d, f".{digits}g").partition("e")
    if "." in mantissa:
        mantissa = mantissa.rstrip("0").rstrip(".")
    s = mantissa + (f"e{int(exponent):+03d}" if exponent else "")
    return minus + s[1:] if s.startswith("-") else s


def decimal_vec(vec: Any, digits: int = 4, style: str = "ascii") -> str:
    """(0.4082, -0.4082, 0.8165): each component to `digits` significant figures."""
    return "(" + ", ".join(decimal(c, digits, style) for c in _math(vec)) + ")"
