"""Decimal twins of exact values (2/3 → 0.6667) and the way every style writes a decimal.

A decimal reads as a student writes one: four significant figures, rounded half up; a whole
number in full (1000000, never 1e+06); a number below 10⁻⁴ or of five or more digits before
the point in scientific notation, 1.667 × 10⁵ and 1.0 × 10⁻¹² (``1.667*10^5`` in ascii,
``1.667 \\times 10^{5}`` in LaTeX), never as 1.667e+05.
"""

from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal
from typing import Any, NamedTuple

import sympy as sp

from .forms import _math

__all__ = ["Digits", "decimal", "decimal_digits", "decimal_vec", "float_digits", "written"]

_SUPER = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


class Digits(NamedTuple):
    """A decimal as its parts: −1.667 × 10⁵ is (True, '1.667', 5); 0.5 is (False, '0.5', None);
    ±∞ is (negative, 'oo', None)."""

    negative: bool
    mantissa: str
    exponent: int | None


def decimal_digits(value: Any, digits: int = 4) -> Digits:
    """The parts of value's decimal to ``digits`` significant figures (whole numbers in full)."""
    x = _math(value)
    if not isinstance(x, sp.Expr):
        raise TypeError(f"cannot write {type(value).__name__} as a decimal")
    if x.is_infinite and x.is_extended_real:
        return Digits(bool(x.is_negative), "oo", None)
    if x.is_Integer:
        return Digits(x < 0, str(abs(int(x))), None)
    v = sp.N(x, digits + 15)
    if not (v.is_Number and v.is_real):
        raise ValueError(f"{sp.sstr(x)} has no real decimal value")
    if v == 0:
        return Digits(False, "0", None)
    d = abs(Decimal(str(v)))
    d = d.quantize(Decimal(1).scaleb(d.adjusted() - digits + 1), rounding=ROUND_HALF_UP)
    return _parts(v < 0, format(d, f".{digits}g"))


def float_digits(x: float) -> Digits:
    """A double's parts, with the shortest digits that read back to it (Python's repr, so a
    float keeps its point: 0.0, 1.0, 3.4 × 10⁻¹⁵)."""
    return _parts(x < 0, repr(abs(x)), strip=False)


def _parts(negative: bool, text: str, strip: bool = True) -> Digits:
    """Digits from a positive number written by Python: '0.6667', '1.667e+05', '1e-12'."""
    if text in ("inf", "nan"):
        return Digits(negative, "oo" if text == "inf" else "nan", None)
    mantissa, _, exponent = text.partition("e")
    if strip and "." in mantissa:
        mantissa = mantissa.rstrip("0").rstrip(".")
    if exponent:
        return Digits(negative, mantissa if "." in mantissa else mantissa + ".0", int(exponent))
    return Digits(negative, mantissa, None)


def written(parts: Digits, style: str = "ascii") -> str:
    """The decimal in a text style: '1.0 × 10⁶' (unicode), '1.0*10^6' (ascii),
    '1.0 \\times 10^{6}' (latex); the minus sign is − in unicode only."""
    minus = "−" if style == "unicode" else "-"
    sign = minus if parts.negative else ""
    if parts.mantissa == "oo":
        return sign + {"unicode": "∞", "latex": r"\infty"}.get(style, "oo")
    if parts.exponent is None:
        return sign + parts.mantissa
    e = parts.exponent
    if style == "unicode":
        return f"{sign}{parts.mantissa} × 10{str(e).translate(_SUPER)}"
    if style == "latex":
        return rf"{sign}{parts.mantissa} \times 10^{{{e}}}"
    return f"{sign}{parts.mantissa}*10^{e}"


def decimal(value: Any, digits: int = 4, style: str = "ascii") -> str:
    """value to `digits` significant figures, rounded half up: 2/3 → 0.6667, 0 → 0,
    10⁶ → 1000000, 10⁷ + 1/3 → 1.0*10^7 (1.0 × 10⁷ in unicode); ±∞ prints as oo / ∞ / \\infty."""
    return written(decimal_digits(value, digits), style)


def decimal_vec(vec: Any, digits: int = 4, style: str = "ascii") -> str:
    """(0.4082, -0.4082, 0.8165): each component to `digits` significant figures."""
    return "(" + ", ".join(decimal(c, digits, style) for c in _math(vec)) + ")"
