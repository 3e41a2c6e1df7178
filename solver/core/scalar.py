"""Exact scalars: turning Python numbers into sympy ones, and deciding a sign exactly."""

from __future__ import annotations

import sympy as sp

Scalar = sp.Expr


def exact(value: object) -> sp.Expr:
    """A sympy number from an int, Fraction, str-free value or sympy Expr (never parses text)."""
    if isinstance(value, sp.Basic):
        return value  # type: ignore[return-value]
    if isinstance(value, bool):
        raise TypeError("a truth value is not a coordinate")
    if isinstance(value, int):
        return sp.Integer(value)
    if isinstance(value, float):
        return sp.Rational(value)
    from fractions import Fraction

    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    raise TypeError(f"cannot use {type(value).__name__} as an exact number")


def sign(value: sp.Expr) -> int:
    """−1, 0 or 1, decided exactly (sympy's assumptions, then a proof of zero, then 60 digits)."""
    value = exact(value)
    if value.is_Rational:
        return (value.p > 0) - (value.p < 0)  # plain ints: a sympy relational costs an import
    if value.is_zero:
        return 0
    if value.is_positive:
        return 1
    if value.is_negative:
        return -1
    if value.equals(0):
        return 0
    approx = value.evalf(60)
    if approx.is_comparable:
        return 1 if approx > 0 else -1
    raise ValueError(f"cannot decide the sign of {value}")
