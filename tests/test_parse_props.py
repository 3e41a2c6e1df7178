"""Property tests of the input grammar: exact round trips, and no crash on arbitrary text."""

from __future__ import annotations

import contextlib
from fractions import Fraction

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.core import Plane, Ray, Sphere
from solver.core.vector import Vec3
from solver.errors import RaysolveError
from solver.parse import (
    parse_box,
    parse_expression,
    parse_number,
    parse_plane,
    parse_ray,
    parse_sphere,
    parse_vector,
)

FAST = settings(max_examples=60, deadline=None)
small = st.integers(-50, 50)


@FAST
@given(st.integers(-(10**12), 10**12), st.integers(0, 8), st.sampled_from([".", "·"]))
def test_decimals_are_exact(mantissa: int, places: int, point: str) -> None:
    digits = str(abs(mantissa)).rjust(places + 1, "0")
    whole, frac = digits[: len(digits) - places], digits[len(digits) - places :]
    text = ("-" if mantissa < 0 else "") + whole + (point + frac if places else "")
    assert parse_number(text) == sp.Rational(mantissa, 10**places)


@FAST
@given(st.fractions(max_denominator=10**6))
def test_fractions_are_exact(value: Fraction) -> None:
    text = f"{value.numerator}/{value.denominator}".replace("-", "−")
    assert parse_number(text) == sp.Rational(value.numerator, value.denominator)


@FAST
@given(st.tuples(small, small, small), st.sampled_from([", ", ",", " , "]))
def test_vectors_round_trip(components: tuple[int, int, int], sep: str) -> None:
    assert parse_vector("(" + sep.join(map(str, components)) + ")") == Vec3(*components)


nonzero = st.tuples(small, small, small).filter(any)


@FAST
@given(st.tuples(small, small, small), nonzero)
def test_rays_round_trip(origin: tuple[int, int, int], direction: tuple[int, int, int]) -> None:
    ray = Ray(Vec3(*origin), Vec3(*direction))
    o, d = ", ".join(map(str, origin)), ", ".join(map(str, direction))
    assert parse_ray(f"({o}) + t({d})") == ray
    parametric = ", ".join(
        f"{axis} = {p} + {v}t" for axis, p, v in zip("xyz", origin, direction, strict=True)
    )
    assert parse_ray(parametric) == ray


@FAST
@given(nonzero, small, small)
def test_planes_round_trip(normal: tuple[int, int, int], constant: int, rhs: int) -> None:
    a, b, c = normal
    assert parse_plane(f"{a}x + {b}y + {c}z + {constant} = {rhs}") == Plane(
        Vec3(a, b, c), constant, rhs
    )


@FAST
@given(st.tuples(small, small, small), st.integers(1, 10**6))
def test_spheres_round_trip(centre: tuple[int, int, int], r2: int) -> None:
    a, b, c = centre
    text = f"(x - {a})^2 + (y - {b})^2 + (z - {c})^2 = {r2}"
    assert parse_sphere(text) == Sphere(Vec3(a, b, c), r2)
    expanded = parse_expression(text.split("=")[0]) - r2
    assert parse_sphere(f"{sp.expand(expanded)} = 0".replace("**", "^")) == Sphere(
        Vec3(a, b, c), r2
    )


ALPHABET = list("0123456789xyzt+-*/^().,;=√²· ") + ["sqrt", "−", "×", "[", "]", "e"]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(ALPHABET), max_size=40).map("".join))
def test_arbitrary_text_only_raises_raysolve_errors(text: str) -> None:
    for parse in (parse_number, parse_vector, parse_ray, parse_plane, parse_box, parse_sphere):
        with contextlib.suppress(RaysolveError):
            parse(text)
