"""The parser's fast paths give what the slow ones gave: coefficients as sympy's Poly gives them,
and the same value (the same object) for the same text from the cache."""

from __future__ import annotations

import random

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.errors import ParseError
from solver.parse import (
    Parser,
    parse_box,
    parse_equation,
    parse_expression,
    parse_plane,
    parse_ray,
    parse_sphere,
)
from solver.parse.coeffs import coefficients, sides
from solver.parse.expr import T, X, Y, Z

GENS = (X, Y, Z)
CONSTANTS = ["0", "1", "-3", "1/2", "0.5", "16·5", "√2", "1/√6", "2√3", "(1 + √2)", "√2·√3"]
CONSTANTS += ["(√2 + √3)(√6 - 1)", "(1 + √2)^2", "(3 - √5)/4", "1/(1 + √2)", "(2 + √2)/(1 + √2)"]


def _srepr(coeffs: dict) -> dict:
    return {m: sp.srepr(c) for m, c in coeffs.items()}


def _poly(expr: sp.Expr, gens: tuple) -> dict:
    return _srepr(dict(sp.Poly(expr, *gens).as_dict()))


def _random_side(rng: random.Random) -> str:
    parts = []
    for name in rng.sample(["x", "y", "z", "x^2", "y²", "(x - 1)^2", "xy", "(y + 2)(z - 1)"], 3):
        parts.append(f"{rng.choice(CONSTANTS)}{name}")
    parts.append(rng.choice(CONSTANTS))
    if rng.random() < 0.3:
        parts.append(f"{rng.choice(CONSTANTS)}({rng.choice('xyz')} - {rng.choice(CONSTANTS)})")
    return " + ".join(parts)


def test_coefficients_are_polys_on_many_random_equations():
    rng = random.Random(14)
    for _ in range(150):
        text = f"{_random_side(rng)} = {_random_side(rng)}"
        eq = Parser(text, "xyz").equation()
        assert _srepr(coefficients(eq.lhs, GENS)) == _poly(eq.lhs, GENS), text
        left, right, diff = sides(eq.lhs, eq.rhs, GENS)
        a, b = sp.Poly(eq.lhs, *GENS), sp.Poly(eq.rhs, *GENS)
        assert (_srepr(left), _srepr(right)) == (_poly(eq.lhs, GENS), _poly(eq.rhs, GENS)), text
        assert _srepr(diff) == _srepr(dict((a - b).as_dict())), text


@pytest.mark.parametrize(
    "text",
    ["1 + 2t", "(1 + √2)t - √3", "t(1/√6)", "1/(1 + √2) + t", "(√2t + 1)^2", "0", "t - t", "5"],
)
def test_coefficients_in_t_are_polys(text):
    expr = parse_expression(text, ("t",))
    assert _srepr(coefficients(expr, (T,))) == _poly(expr, (T,))


def test_the_zero_polynomial_has_no_terms():
    assert coefficients(parse_expression("x - x + 0y"), GENS) == {}
    assert sides(X + 1, X + 1, GENS)[2] == {}


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.integers(-20, 20), min_size=4, max_size=4),
    st.lists(st.integers(-20, 20), min_size=4, max_size=4),
)
def test_plane_coefficients_read_from_the_text(left, right):
    a, b, c, d = left
    e, f, g, h = right
    text = f"{a}x + {b}y + {c}z + {d} = {e}x + {f}y + {g}z + {h}"
    if (a - e, b - f, c - g) == (0, 0, 0):
        with pytest.raises(ParseError, match="no x, y or z in it"):
            parse_plane(text)
        return
    plane = parse_plane(text)
    if (a, b, c) == (0, 0, 0):  # k = n·P is read the notes' way round, as n·P = k
        assert tuple(plane.normal) == (e, f, g)
        assert (plane.constant, plane.rhs) == (h, d)
        return
    assert tuple(plane.normal) == (a - e, b - f, c - g)
    assert (plane.constant, plane.rhs) == (d, h)


def test_the_same_text_gives_the_same_value_from_the_cache():
    text = "x + 2y - z - 3 = 0"
    first = parse_plane(text)
    assert parse_plane(text) is first
    assert parse_plane(" " + text) == first  # another text, parsed again: an equal value
    ray = "(1, 0, 0) + t(1, 0, -2)"
    assert parse_ray(ray) is parse_ray(ray)
    assert parse_box("x=0, x=5, y=0, y=4, z=0, z=-2") is parse_box("x=0, x=5, y=0, y=4, z=0, z=-2")
    assert parse_sphere("x^2 + y^2 + z^2 = 5") is parse_sphere("x^2 + y^2 + z^2 = 5")


def test_the_cache_keys_on_the_variables_too():
    assert parse_expression("2t", ["t"]) == 2 * T
    assert parse_expression("2t", ("t",)) is parse_expression("2t", ["t"])
    with pytest.raises(ParseError, match="'t' is not allowed"):
        parse_expression("2t", variables=("x",))
    assert parse_equation("3t = 2", variables=["t"]) == (3 * T, sp.Integer(2))


def test_a_failing_text_fails_every_time():
    for _ in range(2):
        with pytest.raises(ParseError, match="degree 2, so it is not a plane"):
            parse_plane("x^2 + y = 1")
