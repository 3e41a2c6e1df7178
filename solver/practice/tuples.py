"""Exact little vectors as tuples of Fractions: cheap enough to test a draw before the engine
solves it (the engine is the judge; this only avoids drawing hopeless candidates)."""

from __future__ import annotations

import math
from fractions import Fraction

from .ids import Draw

V = tuple[Fraction, Fraction, Fraction]


def v3(*xs: int | Fraction) -> V:
    return tuple(Fraction(x) for x in xs)  # type: ignore[return-value]


def dot(a: V, b: V) -> Fraction:
    return sum((x * y for x, y in zip(a, b, strict=True)), Fraction(0))


def add(a: V, b: V) -> V:
    return tuple(x + y for x, y in zip(a, b, strict=True))  # type: ignore[return-value]


def scale(k: Fraction | int, a: V) -> V:
    return tuple(k * x for x in a)  # type: ignore[return-value]


def cross(a: V, b: V) -> V:
    return v3(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm2(a: V) -> Fraction:
    return dot(a, a)


def reduced(a: V) -> V:
    """A whole-number vector divided by the gcd of its components: (2, 4, -2) → (1, 2, -1)."""
    g = math.gcd(*(int(x) for x in a))
    return a if g in (0, 1) else scale(Fraction(1, g), a)


def is_zero(a: V) -> bool:
    return all(x == 0 for x in a)


def square(n: Fraction) -> bool:
    """True for the square of a whole number."""
    return n.denominator == 1 and n >= 0 and math.isqrt(int(n)) ** 2 == n


def ints(d: Draw, lo: int, hi: int, nonzero: bool = True) -> V:
    """A whole-number vector with components in lo..hi (not the zero vector if ``nonzero``)."""
    while True:
        a = v3(*(d.between(lo, hi) for _ in range(3)))
        if not (nonzero and is_zero(a)):
            return a


def pick(d: Draw, values: tuple[Fraction, ...]) -> V:
    """A vector with components drawn from ``values`` (non-zero)."""
    while True:
        a = v3(*(d.choice(values) for _ in range(3)))
        if not is_zero(a):
            return a


def sphere_points(max_r2: int, squares: bool | None = None) -> tuple[V, ...]:
    """Every whole-number point with 0 < |P|² ≤ max_r2 (only perfect-square |P|² if
    ``squares``, only others if False), in a fixed order."""
    out = []
    m = math.isqrt(max_r2)
    for x in range(-m, m + 1):
        for y in range(-m, m + 1):
            for z in range(-m, m + 1):
                r2 = x * x + y * y + z * z
                if 0 < r2 <= max_r2 and (squares is None or square(Fraction(r2)) == squares):
                    out.append(v3(x, y, z))
    return tuple(out)
