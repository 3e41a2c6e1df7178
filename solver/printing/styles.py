"""The four styles and the functions that print a value in one of them."""

from __future__ import annotations

from typing import Any

import sympy as sp

from .forms import _is_vector, _line_surds, _math
from .latex import _LatexPrinter
from .mathml import MATHML_NS, _MathMLPrinter
from .text import _AsciiPrinter, _UnicodePrinter

__all__ = ["STYLES", "fmt", "to_ascii", "to_latex", "to_mathml", "to_sympy_str", "to_unicode"]

STYLES = ("unicode", "ascii", "latex", "mathml")

_PRINTERS = {
    "unicode": _UnicodePrinter,
    "ascii": _AsciiPrinter,
    "latex": _LatexPrinter,
    "mathml": _MathMLPrinter,
}


def fmt(value: Any, style: str = "unicode") -> str:
    """value (sympy, int, Vec3, tuple or a working value) printed in style (see STYLES)."""
    if style not in _PRINTERS:
        raise ValueError(f"unknown style {style!r}; use one of {', '.join(STYLES)}")
    if isinstance(value, str):
        raise TypeError("printing takes values, not pre-formatted strings")
    printer = _PRINTERS[style]()
    printer._line = _line_surds(_math(value))
    return printer.doprint(value)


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
