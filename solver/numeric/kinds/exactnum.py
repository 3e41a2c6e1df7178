"""Exact and 60-digit arithmetic on doubles for the study's reference and its mpmath peer."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np
import sympy as sp

from ...core import Vec3
from ...modes import floats

mpmath.mp.dps = 60


def fr(x) -> Fraction:
    return Fraction(float(x))


def fdot(a, b) -> Fraction:
    return sum((fr(x) * fr(y) for x, y in zip(a, b, strict=True)), Fraction(0))


def sign(x) -> int:
    """The sign of a Fraction or an mpf."""
    return (x > 0) - (x < 0)


def mp(x: Fraction) -> mpmath.mpf:
    return mpmath.mpf(x.numerator) / x.denominator


def munit(v: list) -> list:
    norm = mpmath.sqrt(sum(x * x for x in v))
    return [x / norm for x in v]


def mirror(n: list, light: list) -> list:
    """R = 2(n·L)n − L, component by component."""
    k = 2 * sum(x * y for x, y in zip(n, light, strict=True))
    return [k * x - y for x, y in zip(n, light, strict=True)]


def vec(a) -> Vec3:
    """Doubles as an exact vector (the doubles, exactly)."""
    return Vec3(*(sp.Rational(float(x)) for x in a))


def exact_tuple(values) -> tuple:
    return tuple(sp.Rational(float(x)) for x in np.asarray(values).reshape(-1))


def ray_doubles(problem: dict) -> tuple[np.ndarray, np.ndarray]:
    """A problem's ray as the doubles nearest its origin and direction."""
    return floats(problem["ray"].origin), floats(problem["ray"].direction)
