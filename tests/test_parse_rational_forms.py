"""A sphere's centre and r² and a box's faces, when every coefficient is rational, are worked
out in Python's fractions (issue 24): the same exact sympy values as sympy's arithmetic on the
coefficients, computed here from sympy Rationals that no text went into."""

from __future__ import annotations

import random
from fractions import Fraction

import pytest
import sympy as sp

from solver.core.vector import Vec3
from solver.parse import parse_box, parse_plane, parse_sphere


def _q(rng: random.Random, low: int = -9, high: int = 9) -> Fraction:
    return Fraction(rng.randint(low, high), rng.choice((1, 1, 2, 3, 4, 10)))


def _typed(q: Fraction) -> str:
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


def _sign(q: Fraction) -> str:
    return f"- {_typed(-q)}" if q < 0 else f"+ {_typed(q)}"


@pytest.mark.parametrize("seed", range(40))
def test_a_sphere_with_rational_coefficients(seed: int) -> None:
    rng = random.Random(seed)
    k = _q(rng, 1, 6)
    b, c, d, e = (_q(rng) for _ in range(4))
    f = e + rng.randint(1, 9) * k  # so that r² > 0
    text = (
        f"{_typed(k)}x^2 + {_typed(k)}y^2 + {_typed(k)}z^2 {_sign(b)}x {_sign(c)}y {_sign(d)}z"
        f" {_sign(e)} = {_typed(f)}"
    )
    K, B, C, D, E, F = (sp.Rational(q.numerator, q.denominator) for q in (k, b, c, d, e, f))
    sphere = parse_sphere(text)
    assert sphere.centre == Vec3(-B / (2 * K), -C / (2 * K), -D / (2 * K))
    assert sphere.r2 == (B**2 + C**2 + D**2) / (4 * K**2) - (E - F) / K
    assert all(v.is_Rational for v in (*sphere.centre, sphere.r2))


def test_a_sphere_in_the_notes_form_and_with_a_surd() -> None:
    sphere = parse_sphere("(x - 1/2)^2 + (y + 3)^2 + (z - 0.25)^2 = 16·5")
    assert sphere.centre == Vec3(sp.Rational(1, 2), -3, sp.Rational(1, 4))
    assert sphere.r2 == sp.Rational(33, 2)
    root = parse_sphere("x^2 + y^2 + z^2 - 2√2 x = 1")  # a root: sympy's arithmetic, as before
    assert root.centre == Vec3(sp.sqrt(2), 0, 0)
    assert root.r2 == 3


@pytest.mark.parametrize("seed", range(20))
def test_box_faces_with_rational_coefficients(seed: int) -> None:
    rng = random.Random(100 + seed)
    parts, lo, hi = [], [], []
    for axis in "xyz":
        a = _q(rng)
        w = Fraction(rng.randint(1, 9), rng.choice((1, 2, 5)))
        m = Fraction(rng.randint(1, 5), rng.choice((1, 3)))
        parts += [f"{axis} = {_typed(a)}", f"{_typed(m)}{axis} = {_typed(m * (a + w))}"]
        lo.append(sp.Rational(a.numerator, a.denominator))
        hi.append(sp.Rational((a + w).numerator, (a + w).denominator))
    box = parse_box(", ".join(parts))
    assert box.lo == Vec3(*lo)
    assert box.hi == Vec3(*hi)


def test_box_faces_written_the_other_way_round_and_with_a_surd() -> None:
    box = parse_box("5 = x, x = 0, -2 = 2y, y = 4, z = 0, 3z = -1/2")
    assert (box.lo, box.hi) == (Vec3(0, -1, sp.Rational(-1, 6)), Vec3(5, 4, 0))
    root = parse_box("x = 0, x = √2, y = 0, y = 1, z = 0, z = 1")
    assert root.hi == Vec3(sp.sqrt(2), 1, 1)


@pytest.mark.parametrize("seed", range(20))
def test_a_plane_with_rational_coefficients_either_way_round(seed: int) -> None:
    rng = random.Random(200 + seed)
    a, b, c, d, e = (_q(rng) for _ in range(5))
    if not (a or b or c):
        a = Fraction(1)
    left = f"{_typed(a)}x {_sign(b)}y {_sign(c)}z {_sign(d)}"
    A, B, C, D, E = (sp.Rational(q.numerator, q.denominator) for q in (a, b, c, d, e))
    plane = parse_plane(f"{left} = {_typed(e)}")
    assert (plane.normal, plane.constant, plane.rhs) == (Vec3(A, B, C), D, E)
    turned = parse_plane(f"{_typed(e)} = {left}")  # x, y, z only on the right: read as written
    assert (turned.normal, turned.constant, turned.rhs) == (Vec3(A, B, C), D, E)
