"""The reader's quick paths (issue 24) give exactly what its general rules give: the same
entity (compared by value and by repr, so the same sympy forms) or the same error (type, message
and column), on generated planes, spheres, boxes and rays.

The general reading is the same reader with every quick path switched off: the tokenizer's
quick lane, expression()'s number alone, a plane, a sphere or a box face read straight off the
exact polynomials, and a ray's a + b·t read off its polynomial.
"""

from __future__ import annotations

import contextlib
import inspect
import itertools
from collections.abc import Callable, Iterator
from fractions import Fraction
from unittest import mock

from hypothesis import given, settings
from hypothesis import strategies as st

from solver.errors import ParseError, RaysolveError
from solver.limits import check_expression
from solver.parse import cursor, exact, forms, objects, tokens
from solver.parse.cursor import _may_name_basis, _within_limits, _writes_basis
from solver.parse.expr import Parser
from solver.parse.tokens import tokenize

SETTINGS = settings(max_examples=150, deadline=None)


@contextlib.contextmanager
def general() -> Iterator[None]:
    """The reader with its quick paths off."""
    with contextlib.ExitStack() as stack:
        stack.enter_context(mock.patch.object(tokens, "quick_tokens", lambda text: None))
        stack.enter_context(mock.patch.object(Parser, "_quick", False))
        for name in ("_plane_of", "_sphere_of", "_face_of"):
            stack.enter_context(mock.patch.object(forms, name, lambda *args: None))
        stack.enter_context(mock.patch.object(objects, "linear_in_t", lambda value: None))
        stack.enter_context(mock.patch.object(cursor, "_may_name_basis", lambda text: True))
        stack.enter_context(mock.patch.object(cursor, "_within_limits", lambda text: False))
        yield


def _outcome(parse: Callable[[str], object], text: str) -> tuple[str, ...]:
    try:
        value = parse(text)
    except RaysolveError as err:
        column = err.column if isinstance(err, ParseError) else None
        return ("error", type(err).__name__, str(err), repr(column))
    return ("value", repr(value), str(value))


def _same(parse: Callable[[str], object], text: str) -> None:
    raw = inspect.unwrap(parse)  # past the cache: each reading is made afresh
    quick = _outcome(raw, text)
    with general():
        slow = _outcome(raw, text)
    assert quick == slow, text
    if quick[0] == "value":
        assert raw(text) == _with_general(raw, text)


def _with_general(raw: Callable[[str], object], text: str) -> object:
    with general():
        return raw(text)


# ----- generated text -----------------------------------------------------------------------

_NUMBER = st.one_of(
    st.integers(0, 30).map(str),
    st.tuples(st.integers(0, 30), st.integers(1, 12)).map(lambda p: f"{p[0]}/{p[1]}"),
    st.sampled_from(["0.5", "2.25", "16·5", "1e1", "√2", "sqrt(3)", "1/√6"]),
)
_MONOMIAL = st.sampled_from(
    ["", "x", "y", "z", "x", "y", "z", "x^2", "y²", "z^2", "xy", "t", "(x - 3)^2", "(y + 1/2)^2"]
    + ["(z - 1)^2", "2(x + 1)", "x√2"]
)


@st.composite
def _side(draw: st.DrawFn) -> str:
    terms = draw(st.lists(st.tuples(_NUMBER, _MONOMIAL, st.booleans()), min_size=1, max_size=5))
    out = []
    for k, (number, monomial, minus) in enumerate(terms):
        sign = ("- " if minus else "+ ") if k else ("-" if minus else "")
        coefficient = "" if monomial and number == "1" else number
        joined = f"{coefficient}*{monomial}" if coefficient and monomial[:1] == "(" else ""
        out.append(sign + (joined or f"{coefficient}{monomial}" or "0"))
    return " ".join(out)


_EQUATION = st.tuples(_side(), _side()).map(lambda sides: f"{sides[0]} = {sides[1]}")
_SIGNED = st.tuples(st.booleans(), _NUMBER).map(lambda p: ("-" if p[0] else "") + p[1])


def _sum(parts: list[tuple[str, str]]) -> str:
    """Signed numbers times monomials, as a student writes the sum."""
    out = " + ".join(f"{n}{m}" if m[:1] != "(" else f"{n}*{m}" for n, m in parts) or "0"
    return out.replace("+ -", "- ")


@st.composite
def _plane(draw: st.DrawFn) -> str:
    parts = [(draw(_SIGNED), m) for m in ("x", "y", "z", "") if draw(st.booleans())]
    other = [(draw(_SIGNED), m) for m in ("", "x") if draw(st.integers(0, 3)) == 0]
    sides = [_sum(parts), _sum(other)]
    return " = ".join(sides[::-1] if draw(st.booleans()) else sides)


@st.composite
def _sphere(draw: st.DrawFn) -> str:
    k = draw(st.sampled_from(["", "2", "1/2", "3", "-1"]))
    squares = ["x^2", "y²", "z^2"]
    if draw(st.booleans()):  # (x − a)² + …
        parts = [
            f"(x - {draw(_NUMBER)})^2",
            f"(y + {draw(_NUMBER)})^2",
            draw(st.sampled_from(["z^2", "(z - 1)^2", "(z + 1/2)²"])),
        ]
        return f"{' + '.join(parts)} = {draw(_NUMBER)}"
    else:
        odd = draw(st.integers(0, 14))  # now and then a slip: another k, a lost square, xy
        terms = [(k if n != odd else "5", m) for n, m in enumerate(squares) if n != odd - 3]
        terms += [(draw(_SIGNED), m) for m in ("x", "y", "z", "") if draw(st.booleans())]
        if odd == 6:
            terms.append(("", "xy"))
        left = _sum(terms)
    return f"{left} = {draw(_SIGNED)}"


@st.composite
def _box(draw: st.DrawFn) -> str:
    faces = [f"{a} = {draw(_SIGNED)}" for a in "xxyyzz"]
    if draw(st.integers(0, 3)) == 0:  # a slip: a face with two variables, or one lost
        faces[draw(st.integers(0, 5))] = draw(st.sampled_from(["x + y = 1", "2x = 4", "z^2 = 1"]))
    return ", ".join(draw(st.permutations(faces)))


@SETTINGS
@given(st.one_of(_EQUATION, _plane()))
def test_a_plane_reads_as_the_general_rules_read_it(text: str) -> None:
    _same(objects.parse_plane, text)


@SETTINGS
@given(st.one_of(_EQUATION, _sphere()))
def test_a_sphere_reads_as_the_general_rules_read_it(text: str) -> None:
    _same(objects.parse_sphere, text)


_FACE = st.one_of(
    st.tuples(st.sampled_from("xyz"), _NUMBER).map(lambda p: f"{p[0]} = {p[1]}"),
    st.tuples(_NUMBER, st.sampled_from("xyz"), _NUMBER).map(lambda p: f"{p[0]}{p[1]} = {p[2]}"),
    _EQUATION,
)


@SETTINGS
@given(st.one_of(st.lists(_FACE, min_size=1, max_size=7).map(", ".join), _box()))
def test_a_box_reads_as_the_general_rules_read_it(text: str) -> None:
    _same(objects.parse_box, text)


_COMPONENT = st.one_of(
    _SIGNED,
    st.tuples(_SIGNED, _SIGNED).map(lambda p: f"{p[0]} + {p[1]}t"),
    st.sampled_from(["t", "-t", "2t^2", "x", "1 - t", "t/2", "(1 + t)^2 - t^2"]),
)


@SETTINGS
@given(
    st.lists(_SIGNED, min_size=3, max_size=3),
    st.lists(_SIGNED, min_size=2, max_size=4),
    st.lists(_COMPONENT, min_size=3, max_size=3),
)
def test_a_ray_reads_as_the_general_rules_read_it(
    origin: list[str], direction: list[str], parametric: list[str]
) -> None:
    _same(objects.parse_ray, f"({', '.join(origin)}) + t({', '.join(direction)})")
    _same(objects.parse_ray, f"({', '.join(parametric)})")
    equations = (f"{a} = {c}" for a, c in zip("xyz", parametric, strict=True))
    _same(objects.parse_ray, ", ".join(equations))


def test_the_quick_paths_are_taken_for_the_commonest_text() -> None:
    """So the comparisons above compare two paths: each quick one reads the notes' forms."""
    assert tokens.quick_tokens("(1, 0, 0) + t(1, 0, -2)") is not None
    assert Parser("1")._quick and not _quick_under_general()
    plane = Parser("x + 2y - z - 3 = 0").equation()
    assert forms._plane_of(*plane.terms) == objects.parse_plane("x + 2y - z - 3 = 0")
    sphere = Parser("(x - 1)^2 + (y + 2)^2 + z^2 = 9").equation()
    exact_sides = forms._rational_coefficients(*sphere.terms)
    assert forms._sphere_of(exact_sides) == objects.parse_sphere("(x - 1)^2 + (y + 2)^2 + z^2 = 9")
    face = Parser("x = -2").equation()
    assert forms._face_of(*face.terms) == (0, -2)
    ray = Parser("(1, 0, 0) + t(1, 0, -2)").expression()
    assert [objects.linear_in_t(c) for c in ray.items] == [(1, 1), (0, 0), (0, -2)]


def _quick_under_general() -> bool:
    with general():
        return Parser("1")._quick


_RATIONAL = st.one_of(st.integers(-(10**6), 10**6), st.fractions(max_denominator=10**4))


@settings(max_examples=300, deadline=None)
@given(_RATIONAL, _RATIONAL)
def test_exact_products_and_sums_are_pythons(p: int | Fraction, q: int | Fraction) -> None:
    for ours, python in ((exact.times, p * q), (exact.plus, p + q)):
        got = ours(p, q)
        assert (got, type(got)) == (python, type(python))
        assert (got.numerator, got.denominator) == (python.numerator, python.denominator)


def test_table_of_exact_products_and_sums() -> None:
    values = [0, 1, -1, 7, Fraction(1, 2), Fraction(-3, 4), Fraction(5, 1), Fraction(0)]
    for p, q in itertools.product(values, values):
        assert type(exact.times(p, q)) is type(p * q) and exact.times(p, q) == p * q
        assert type(exact.plus(p, q)) is type(p + q) and exact.plus(p, q) == p + q


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="0123456789sqrtSQRT√xyz+-*/^(),.= $<>\\", max_size=170))
def test_text_within_the_limits_passes_check_expression(text: str) -> None:
    """The Cursor skips check_expression only where it cannot refuse."""
    if not _within_limits(text):
        return
    try:
        found = tokenize(text)
    except RaysolveError:
        return
    check_expression(found)  # raises nothing


def test_text_with_a_root_or_too_long_is_checked() -> None:
    assert _within_limits("(1, 0, 0) + t(1, 0, -2)")
    assert not _within_limits("SQRT(2)") and not _within_limits("√2")
    assert not _within_limits("\\sqrt{2}") and not _within_limits("1" * 161)


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet="ijkIJKxyz0123456789 +-*/^()$<>\\λ⃗", max_size=40))
def test_text_that_cannot_name_i_j_or_k_writes_no_basis(text: str) -> None:
    """The Cursor looks for 3i − j + 2k only where an i, j or k can be."""
    try:
        found = tokenize(text)
    except RaysolveError:
        return
    assert _may_name_basis(text) or not _writes_basis(found)


def test_the_basis_is_looked_for_where_it_may_be() -> None:
    assert not _may_name_basis("(1, 0, 0) + t(1, 0, -2)")
    assert _may_name_basis("3i - j + 2k") and _may_name_basis("\\hat{\\imath}")
    assert _may_name_basis("λ(1, 0, 0)")
