"""Plain text: ascii, and unicode on top of it."""

from __future__ import annotations

import re
from typing import Any

import sympy as sp
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.str import StrPrinter

from solver.core.working import Dot, Over

from .decimals import Digits, written
from .forms import _GREEK, _math, _simple, _split_name, _sumlike
from .working import _Working

_BARE_ROOT = re.compile(r"√[^\W_]+$")  # a root with no bracket at the end: √3, 2√2, √x
_SUPER = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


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
        """2*t and 2(0), (1/2)*t and (2/sqrt(3))(1, 0, 0)."""
        return "" if body.startswith("(") else "*"

    def _coefficient(self, coef: str) -> str:
        """A fraction before what it multiplies is bracketed, so that (1/2)(3/2) and
        (2/√3)(1, 0, 0) never read as 1/(2(3/2)): on a line, / binds no tighter than a product."""
        return self._paren(coef) if _top_level(coef, "/") else coef

    def _decimal(self, parts: Digits) -> str:
        return written(parts, self.STYLE)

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
        """2t, 2(0), (2/√3)(1, 0, 0), (2/3)t: nothing between a coefficient and its factor."""
        return ""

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
        """2t, 2√3, 3t², but √3·t, 2√2·t and 2·3: juxtapose unless that would misread (2√2t
        reads as 2√(2t))."""
        after_root = _BARE_ROOT.search(a) is not None and (b[0].isalnum() or b[0] == "√")
        return a + ("·" if after_root or (a[-1].isdigit() and b[0].isdigit()) else "") + b

    def _print_Infinity(self, _: Any) -> str:
        return "∞"

    def _print_Pi(self, _: Any) -> str:
        return "π"


def _top_level(s: str, ch: str) -> bool:
    """True when ch occurs in s outside every bracket."""
    depth = 0
    for c in s:
        depth += c in "([{"
        depth -= c in ")]}"
        if c == ch and depth == 0:
            return True
    return False
