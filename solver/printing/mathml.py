"""MathML (presentation markup; the <math> element is added by to_mathml)."""

from __future__ import annotations

import html
import re
from typing import Any

import sympy as sp
from sympy.printing.mathml import MathMLPresentationPrinter

from .decimals import Digits
from .forms import _GREEK, _math, _split_name
from .working import _Working

MATHML_NS = "http://www.w3.org/1998/Math/MathML"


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

    def _decimal(self, parts: Digits) -> Any:
        """<mn>0.5</mn>, <mi>∞</mi>, or 1.667 × 10⁵ as <mn>1.667</mn><mo>×</mo><msup>…"""
        if parts.mantissa == "oo":
            piece = self._el("mi", text="∞")
        else:
            piece = self._el("mn", text=parts.mantissa)
        if parts.exponent is not None:
            power = self._el("msup", self._el("mn", text="10"), self._exponent(parts.exponent))
            piece = self._el("mrow", piece, self._el("mo", text="×"), power)
        return self._neg(piece) if parts.negative else piece

    def _exponent(self, e: int) -> Any:
        digits = self._el("mn", text=str(abs(e)))
        return self._neg(digits) if e < 0 else digits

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
