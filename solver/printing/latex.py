"""LaTeX: \\frac, \\sqrt, \\vec and brackets stretched only around a fraction."""

from __future__ import annotations

from typing import Any

import sympy as sp
from sympy.printing.latex import LatexPrinter

from .decimals import Digits, written
from .forms import _GREEK, _split_name
from .working import _Working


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

    def _decimal(self, parts: Digits) -> str:
        return written(parts, "latex")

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

    def _add(self, expr: sp.Add, order: str | None) -> str:
        return LatexPrinter._print_Add(self, expr, order)

    def _mul(self, expr: sp.Mul) -> str:
        s = LatexPrinter._print_Mul(self, expr)
        return "-" + s[2:] if s.startswith("- ") else s
