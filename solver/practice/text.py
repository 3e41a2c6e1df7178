"""A problem as the text a student types: numbers, vectors, rays, planes, boxes and spheres
written so that :mod:`solver.parse` reads them back exactly (``1/2``, ``-1/sqrt(6)``,
``(1, 0, 0) + t(1, 0, -2)``, ``x + 2y - z - 3 = 0``). Written here, not by the printer, so the
typed form of a practice problem never changes when the printer's display does."""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

import sympy as sp

from ..core.vector import AXES, exact


def number(value: sp.Expr, decimal: bool = False) -> str:
    """``3``, ``-1/2`` (``-0.5`` with ``decimal``), ``1/sqrt(6)``, ``-2*sqrt(3)``, ``sqrt(2)/3``."""
    if isinstance(value, int | Fraction):
        value = sp.Rational(value.numerator, value.denominator)
    value = exact(value)
    if value.is_Rational:
        return _rational(value, decimal)
    q, rest = value.as_coeff_Mul()
    if not (q.is_Rational and rest.is_Pow and rest.exp == sp.S.Half and rest.base.is_Integer):
        raise ValueError(f"cannot write {value} as typed text")
    k = int(rest.base)
    top = q * k  # q√k = (qk)/√k
    sign = "-" if q < 0 else ""
    if q.is_Integer:
        return f"{sign}{abs(int(q))}*sqrt({k})" if abs(q) != 1 else f"{sign}sqrt({k})"
    if top.is_Integer:
        return f"{sign}{abs(int(top))}/sqrt({k})"
    size = "" if abs(q.p) == 1 else f"{abs(q.p)}*"
    return f"{sign}{size}sqrt({k})/{q.q}"


def _rational(value: sp.Rational, decimal: bool) -> str:
    if value.q == 1:
        return str(value.p)
    if decimal and value.q in (2, 4, 5, 10):
        text = f"{float(value):g}"
        if sp.Rational(text) == value:
            return text
    return f"{value.p}/{value.q}"


def vector(values: Sequence[sp.Expr], decimal: bool = False) -> str:
    return "(" + ", ".join(number(v, decimal) for v in values) + ")"


def ray(origin: Sequence[sp.Expr], direction: Sequence[sp.Expr], decimal: bool = False) -> str:
    return f"{vector(origin, decimal)} + t{vector(direction, decimal)}"


def linear(coefficients: Sequence[sp.Expr], names: Sequence[str] = AXES) -> str:
    """``x + 2y - z``: integer coefficients, zero terms left out."""
    out = ""
    for a, name in zip(coefficients, names, strict=True):
        a = sp.Integer(int(a))
        if a == 0:
            continue
        size = "" if abs(a) == 1 else str(abs(a))
        if not out:
            out = ("-" if a < 0 else "") + size + name
        else:
            out += (" - " if a < 0 else " + ") + size + name
    return out


def plane(normal: Sequence[int], offset: sp.Expr, zero_form: bool = False) -> str:
    """n·P = k as ``2x - z = -2``, or with ``zero_form`` as ``x + 2y - z - 3 = 0``."""
    lhs = linear(normal)
    offset = (
        sp.Rational(offset.numerator, offset.denominator)
        if isinstance(offset, Fraction)
        else offset
    )
    if zero_form and offset != 0:
        return f"{lhs} {'-' if offset > 0 else '+'} {number(abs(offset))} = 0"
    return f"{lhs} = {number(offset)}"


def box(corner: Sequence[int], far: Sequence[int]) -> str:
    """``x = 0, x = 5, y = 0, y = 4, z = 0, z = -2`` (the notes' way of giving a box)."""
    return ", ".join(
        f"{a} = {number(v)}" for a, lo, hi in zip(AXES, corner, far, strict=True) for v in (lo, hi)
    )


def sphere(centre: Sequence[int], r2: sp.Expr, decimal: bool = False) -> str:
    """``x^2 + y^2 + z^2 = 5`` or ``(x - 1)^2 + (y + 2)^2 + z^2 = 9``."""
    parts = []
    for a, c in zip(AXES, centre, strict=True):
        c = sp.Integer(int(c))
        parts.append(f"{a}^2" if c == 0 else f"({a} {'-' if c > 0 else '+'} {abs(c)})^2")
    return f"{' + '.join(parts)} = {number(r2, decimal)}"
