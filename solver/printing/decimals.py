"""Decimal twins of exact values: 2/3 → 0.6667, rounded half up, in any style's minus sign."""

from __future__ import annotations

from decimal import ROUND_HALF_UP, Decimal
from typing import Any

import sympy as sp

from .forms import _math

__all__ = ["decimal", "decimal_vec"]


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
