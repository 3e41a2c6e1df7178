"""The input grammar: numbers, vectors, rays, planes, boxes and spheres as the notes write them."""

from __future__ import annotations

import pathlib
import re

import pytest
import sympy as sp

from solver.core import Box, Plane, Ray, Sphere
from solver.core.vector import Vec3
from solver.errors import GeometryError, LimitError, ParseError, RaysolveError
from solver.parse import (
    SYMBOLS,
    Equation,
    Parser,
    Word,
    parse_box,
    parse_equation,
    parse_expression,
    parse_number,
    parse_plane,
    parse_ray,
    parse_sphere,
    parse_vector,
    tokenize,
)

R = sp.Rational
x, y, z, t = (SYMBOLS[n] for n in "xyzt")


def parse_error(func, text: str) -> ParseError:
    with pytest.raises(ParseError) as info:
        func(text)
    return info.value


# ----- numbers -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("2", sp.Integer(2)),
        ("1/2", R(1, 2)),
        ("0.5", R(1, 2)),
        (".5", R(1, 2)),
        ("16.5", R(33, 2)),
        ("16·5", R(33, 2)),
        ("0·5", R(1, 2)),
        ("4·85", R(97, 20)),
        ("2.5e-3", R(1, 400)),
        ("1E-7", R(1, 10**7)),
        ("1.5e2", sp.Integer(150)),
        ("-0.0", sp.Integer(0)),
        ("−3", sp.Integer(-3)),
        ("–3", sp.Integer(-3)),
        ("-1/2", R(-1, 2)),
        ("2×3", sp.Integer(6)),
        ("2*3", sp.Integer(6)),
        ("2 · 3.5", sp.Integer(7)),
        ("2^3", sp.Integer(8)),
        ("2**3", sp.Integer(8)),
        ("3²", sp.Integer(9)),
        ("2³", sp.Integer(8)),
        ("-2^2", sp.Integer(-4)),
        ("2(0)", sp.Integer(0)),
        ("(1 + 2)(3)", sp.Integer(9)),
        ("  7 ", sp.Integer(7)),
        ("0.1 + 0.2", R(3, 10)),
    ],
)
def test_parse_number_exact(text: str, value: sp.Expr) -> None:
    assert parse_number(text) == value


def test_decimals_are_built_from_digits_not_floats() -> None:
    value = parse_number("0.1")
    assert value == R(1, 10) and isinstance(value, sp.Rational)
    assert parse_number("123456789012345678901234567890.5") == R(
        1234567890123456789012345678905, 10
    )


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("sqrt(2)", sp.sqrt(2)),
        ("√2", sp.sqrt(2)),
        ("√(2)", sp.sqrt(2)),
        ("√ 2", sp.sqrt(2)),
        ("sqrt 2", sp.sqrt(2)),
        ("sqrt2", sp.sqrt(2)),
        ("1/√6", 1 / sp.sqrt(6)),
        ("-1/sqrt(2)", -1 / sp.sqrt(2)),
        ("2√3", 2 * sp.sqrt(3)),
        ("√8", 2 * sp.sqrt(2)),
        ("√(1/4)", R(1, 2)),
        ("√0.25", R(1, 2)),
        ("(√2)^2", sp.Integer(2)),
        ("√2·√3", sp.sqrt(6)),
        ("(1 + √2)^2", 3 + 2 * sp.sqrt(2)),
        ("12/(√14·√57)", 12 / (sp.sqrt(14) * sp.sqrt(57))),
    ],
)
def test_parse_number_surds(text: str, value: sp.Expr) -> None:
    assert sp.simplify(parse_number(text) - value) == 0
    assert parse_number(text) == value  # and in sympy's canonical form, not just equal


def test_number_errors_name_the_problem() -> None:
    err = parse_error(parse_number, "2x")
    assert err.message == "'x' is not allowed in a number" and err.column == 1
    err = parse_error(parse_number, "pi")
    assert err.message == (
        "'pi' is not supported: raysolve's numbers are exact fractions and square roots"
    )
    assert err.column == 0
    assert "1/2, 0.5" in err.hint


def test_number_a_vector_is_not_a_number() -> None:
    err = parse_error(parse_number, "(1, 2, 3)")
    assert err.message == "expected a number, but this is a vector"


def test_empty_input() -> None:
    for text in ("", "   "):
        err = parse_error(parse_number, text)
        assert err.message == "the input is empty: expected a number"
    assert "(1, 0, 0) + t(1, 0, -2)" in parse_error(parse_ray, "").hint


def test_unknown_name_x2_suggests_a_power() -> None:
    err = parse_error(parse_sphere, "x2 + y2 + z2 = 1")
    assert err.message == "unknown name 'x2'"
    assert err.column == 0
    assert err.hint == "write x^2 or x² for a power, or 2x for 2 times x"


def test_comma_as_decimal_point() -> None:
    err = parse_error(parse_number, "16,5")
    assert err.message == "a comma cannot be a decimal point: '16,5'"
    assert err.column == 2 and err.hint == "write 16.5 (or the notes' 16·5)"
    err = parse_error(parse_sphere, "x^2 + y^2 + z^2 = 16,5")
    assert err.message == "a comma cannot be a decimal point: '16,5'" and err.column == 20
    err = parse_error(parse_vector, "(0,5, 1, 2)")
    assert err.message == "a comma cannot be a decimal point: '0,5'" and err.column == 2


def test_comma_thousands_separator_hint() -> None:
    err = parse_error(parse_number, "1,000")
    assert err.hint == "write 1.000 (or the notes' 1·000) for a decimal, or 1000 for a whole number"


def test_inequality_is_not_an_equation() -> None:
    err = parse_error(parse_plane, "x ≥ 0")
    assert (err.message, err.column) == ("'≥' is an inequality", 2)


def test_sympy_factorisation_bug_becomes_a_limit_error() -> None:
    from solver.parse.values import sympy_guard

    with pytest.raises(LimitError, match="known sympy bug"), sympy_guard():
        raise ValueError("1499999999 is not a prime factor of 2249999999999999999")
    with pytest.raises(ValueError, match="unrelated"), sympy_guard():
        raise ValueError("unrelated")
    # sympy 1.14 raises a bare ValueError inside sqrt for this integer (sympy#28621)
    try:
        value = parse_number("√2249999999999999999")
    except LimitError:
        return
    assert value**2 == 2249999999999999999


def test_spaced_middle_dot_between_digits_is_ambiguous() -> None:
    err = parse_error(parse_number, "16 · 5")
    assert err.message == "'16 · 5' is ambiguous: a decimal or a product?"
    assert err.column == 3
    assert "16.5" in err.hint and "16 × 5" in err.hint


def test_two_numbers_side_by_side() -> None:
    err = parse_error(parse_number, "2 3")
    assert err.message == "a space inside a number, or a missing operator: '2 3'"
    assert err.column == 2
    assert err.hint == "write 23 (a number has no spaces in it), or 2*3 for a product"


def test_two_decimal_points() -> None:
    assert parse_error(parse_number, "1.2.3").message == "a number with two decimal points"


@pytest.mark.parametrize(
    ("text", "message", "column"),
    [
        ("(1 + 2", "unbalanced brackets: '(' is never closed", 0),
        ("1 + 2)", "unbalanced brackets: ')' has no matching '('", 5),
        ("(1, 2, 3]", "mismatched brackets: '(' at column 1 is closed by ']'", 8),
    ],
)
def test_unbalanced_brackets(text: str, message: str, column: int) -> None:
    err = parse_error(parse_vector if "," in text else parse_number, text)
    assert (err.message, err.column) == (message, column)


def test_error_one_line_and_caret() -> None:
    err = parse_error(parse_number, "1/0")
    assert str(err) == (
        "division by zero at column 2; write an exact number such as 2, -1/2, 0.5, 16·5 or 1/√6"
    )
    assert err.caret() == "  1/0\n   ^"


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("2^(1/2)", "is a fraction"),
        ("2^-1", "is negative"),
        ("2^x", "an exponent must be a number"),
        ("√x", "√ of an expression with x"),
        ("1/x", "cannot divide by an expression with x"),
        ("3 +", "the input ends too early"),
        ("()", "empty brackets"),
        ("2 $ 3", "unexpected character '$'"),
        ("∛8", "square roots only"),
    ],
)
def test_expression_errors(text: str, fragment: str) -> None:
    with pytest.raises(ParseError, match=re.escape(fragment)):
        parse_expression(text)


# ----- limits --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("1" * 1001, "1001 characters long; raysolve reads at most 1000"),
        ("1" * 41, "has 41 digits; raysolve allows at most 40"),
        ("1e400", "raysolve allows at most e±40"),
        ("9^9^9^9", "the exponent 9 (column 6) is too large"),
        ("10**10**10", "the exponent 10 (column 7) is too large"),
        ("2^5", "powers up to 4"),
        ("2⁵", "powers up to 4"),
        ("(" * 31 + "1" + ")" * 31, "nested more than 30 deep"),
        ("sqrt(sqrt(2))", "a surd inside a surd"),
        ("√√2", "a surd inside a surd"),
        ("√(1 + √2)", "a surd inside a surd"),
        ("sqrt(-2)", "√(-2) at column 1 is not a real number"),
        ("√-4", "is not a real number"),
        ("(1000000000000^4)^4 × 1000000000000", "more than 200 digits"),
    ],
)
def test_limits(text: str, fragment: str) -> None:
    with pytest.raises(LimitError, match=re.escape(fragment)):
        parse_number(text)


def test_degree_and_size_limits(monkeypatch) -> None:
    with pytest.raises(LimitError, match="degree 16"):
        parse_expression("((((x + y + z + t + 1)^4)^4)^4)^4")
    with pytest.raises(LimitError, match="degree 5"):
        parse_expression("(x+1)(x+2)(x+3)(x+4)(x+5)")
    surds = " + ".join(f"√{p}" for p in sp.primerange(2, 40))
    monkeypatch.setenv("RAYSOLVE_SURD_LIMIT", "0")  # past the limit on surds, to reach this one
    with pytest.raises(LimitError, match="terms multiplied out"):
        parse_number(f"({surds})^4")


def test_deep_signs_do_not_recurse() -> None:
    assert parse_number("-" * 998 + "1") == 1
    with pytest.raises(LimitError):
        parse_number("2" + "^2" * 499)


def test_limit_errors_are_raysolve_errors() -> None:
    assert issubclass(LimitError, RaysolveError) and issubclass(ParseError, RaysolveError)


# ----- expressions and equations ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("2y", 2 * y),
        ("2x - z", 2 * x - z),
        ("3t", 3 * t),
        ("(1 + t) + 2(0) - (-2t) - 3", 3 * t - 2),
        ("x² + y² + z²", x**2 + y**2 + z**2),
        ("x^2+y^2", x**2 + y**2),
        ("2xy", 2 * x * y),
        ("x/2", x / 2),
        ("(5 - t)^2", (5 - t) ** 2),
        ("t.x", t * x),
    ],
)
def test_parse_expression(text: str, value: sp.Expr) -> None:
    assert sp.expand(parse_expression(text) - value) == 0


def test_symbols_are_real() -> None:
    assert parse_expression("t") == sp.Symbol("t", real=True)


def test_parse_expression_variables_restricted() -> None:
    assert parse_expression("3t - 2", variables=("t",)) == 3 * t - 2
    err = parse_error(lambda s: parse_expression(s, variables=("t",)), "x + t")
    assert err.message == "'x' is not allowed in an expression"


def test_parse_equation() -> None:
    assert parse_equation("3t = 2") == (3 * t, sp.Integer(2))
    lhs, rhs = parse_equation("2t^2 - 6t + 4 = 0", variables=("t",))
    assert (lhs, rhs) == (2 * t**2 - 6 * t + 4, 0)
    assert parse_error(parse_equation, "1 = 2 = 3").message == "two '=' signs in one equation"


def test_parser_sequence_for_answers() -> None:
    p = Parser("front, t = 2/3, (5/3, 0, -4/3)", words={"front", "back"})
    items = [item.value for item in p.sequence()]
    p.expect_end()
    assert items == [
        Word("front", 0),
        Equation(t, R(2, 3), 7, 14),
        Vec3(R(5, 3), 0, R(-4, 3)),
    ]


def test_parser_sequence_newlines_and_semicolons() -> None:
    p = Parser("t = 1\nt = 2; t = 3 and t = 4")
    assert [item.value.rhs for item in p.sequence(p.equation)] == [1, 2, 3, 4]


def test_tokenizer_columns_and_middle_dots() -> None:
    tokens = tokenize("t·(1, 0·5)")
    assert [(tok.kind, tok.text, tok.pos) for tok in tokens[:4]] == [
        ("name", "t", 0),
        ("op", "*", 1),
        ("(", "(", 2),
        ("num", "1", 3),
    ]
    assert tokens[5].value == R(1, 2) and tokens[5].pos == 6


# ----- vectors -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "vec"),
    [
        ("(1/√6, 1/√6, 2/√6)", Vec3(1 / sp.sqrt(6), 1 / sp.sqrt(6), 2 / sp.sqrt(6))),
        ("(1/2, -1/sqrt(2), 1/2)", Vec3(R(1, 2), -1 / sp.sqrt(2), R(1, 2))),
        ("(0, 0·6, 0·8)", Vec3(0, R(3, 5), R(4, 5))),
        ("(-0·5, -0·5, -4)", Vec3(R(-1, 2), R(-1, 2), -4)),
        ("[1, 2, 3]", Vec3(1, 2, 3)),
        ("(1, 1, 1)/√3", Vec3(*(1 / sp.sqrt(3),) * 3)),
        ("(1/√14)(1, 3, 2)", Vec3(1 / sp.sqrt(14), 3 / sp.sqrt(14), 2 / sp.sqrt(14))),
        ("v = (−1, −3, −2)", Vec3(-1, -3, -2)),
        ("P(11/3) = (4/3, -8/3, -8/3)", Vec3(R(4, 3), R(-8, 3), R(-8, 3))),
        ("2(1, 0, 0) - (0, 1, 0)", Vec3(2, -1, 0)),
    ],
)
def test_parse_vector(text: str, vec: Vec3) -> None:
    assert parse_vector(text) == vec


def test_vector_wrong_number_of_components() -> None:
    err = parse_error(parse_vector, "(1, 2)")
    assert err.message == "a vector has 3 components (x, y, z), but this one has 2"
    assert err.column == 0 and err.hint == "write a vector as (1, 0, -2)"
    err = parse_error(parse_vector, "(1, 2, 3, 4)")
    assert err.message.endswith("but this one has 4")


def test_vector_type_errors() -> None:
    assert parse_error(parse_vector, "3").message.startswith("expected a vector")
    assert parse_error(parse_vector, "(1,0,0)(0,1,0)").message == "cannot multiply two vectors"
    assert parse_error(parse_vector, "(1,0,0) + 1").message == "cannot add a number and a vector"
    assert parse_error(parse_vector, "(t, 0, 0)").message == "'t' is not allowed in a vector"


# ----- rays ----------------------------------------------------------------------------------

RAY = Ray(Vec3(1, 0, 0), Vec3(1, 0, -2))


@pytest.mark.parametrize(
    "text",
    [
        "(1, 0, 0) + t(1, 0, -2)",
        "(1,0,0)+t*(1,0,-2)",
        "P = (1, 0, 0) + t·(1, 0, −2)",
        "P(t) = (1, 0, 0) + t⋅(1, 0, -2)",
        "(1, 0, 0) + t (1,0,-2)",
        "t(1, 0, -2) + (1, 0, 0)",
        "(1 + t, 0, -2t)",
        "x = 1 + t, y = 0, z = -2t",
        "x = 1 + t; y = 0; z = -2t",
        "z = -2t, x = 1 + t, y = 0",
        "x = 1 + t\ny = 0\nz = -2t",
        "origin (1,0,0) direction (1,0,-2)",
        "direction (1, 0, -2), origin = (1, 0, 0)",
        "(1, 0, 0) + t.(1, 0, -2)",
    ],
)
def test_parse_ray_forms(text: str) -> None:
    assert parse_ray(text) == RAY


def test_parse_ray_notes_box_example() -> None:
    ray = Ray(Vec3(9, 0, 0), Vec3(-1, R(1, 2), R(-1, 2)))
    assert parse_ray("(9, 0, 0) + t · (-1, 0·5, -0·5)") == ray
    assert parse_ray("(9 - t, 0·5t, -0·5t)") == ray
    assert parse_ray("(1, 3, 5) + t · (0.5, 1, -1)") == Ray(Vec3(1, 3, 5), Vec3(R(1, 2), 1, -1))


def test_ray_errors() -> None:
    err = parse_error(parse_ray, "(1, 0, 0)")
    assert err.message == "this has no t in it, so it is a point, not a ray"
    err = parse_error(parse_ray, "x = 1 + t^2, y = 0, z = t")
    assert err.message == "the ray's x-coordinate t**2 + 1 is not linear in t"
    err = parse_error(parse_ray, "x = 1 + t, y = 0")
    assert err.message == "the parametric equations have no z = …"
    err = parse_error(parse_ray, "x = 1 + t, x = 0, z = t")
    assert (err.message, err.column) == ("x is given twice", 11)
    err = parse_error(parse_ray, "x = y, y = 0, z = t")
    assert err.message == "the ray's x-coordinate contains y: it may only contain t"
    assert parse_error(parse_ray, "3 + t").message.startswith("expected a ray")


@pytest.mark.parametrize(
    "text",
    [
        "(1, 0, 0) + t(1, 0, -2), t ∈ ℝ",
        "(1, 0, 0) + t(1, 0, -2) where t in R",
        "(1, 0, 0) + t(1, 0, -2), t ≥ 0",
        "x = 1 + t, y = 0, z = -2t, t ∈ ℝ",
        "P0 = (1, 0, 0), v = (1, 0, -2)",
        "P₀ = (1, 0, 0) v = (1, 0, -2)",
        "P⃗ = (1, 0, 0) + t·(1, 0, −2)",
        "x=1+t y=0 z=-2t",
    ],
)
def test_parse_ray_annotations_and_named_parts(text: str) -> None:
    assert parse_ray(text) == RAY


def test_ray_refuses_other_ranges_of_t() -> None:
    err = parse_error(parse_ray, "(1, 0, 0) + t(1, 0, -2), t ≥ 1")
    assert err.message == "raysolve cannot restrict t with 't ≥ 1'" and err.column == 27


def test_ray_zero_direction_is_a_geometry_error() -> None:
    with pytest.raises(GeometryError, match="zero vector"):
        parse_ray("(1, 0, 0) + t(0, 0, 0)")


# ----- planes --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "plane"),
    [
        ("x + 2y - z - 3 = 0", Plane(Vec3(1, 2, -1), -3, 0)),
        ("z = 0", Plane(Vec3(0, 0, 1), 0, 0)),
        ("2x - z = -2", Plane(Vec3(2, 0, -1), 0, -2)),
        ("x + y = 0", Plane(Vec3(1, 1, 0), 0, 0)),
        ("y = 4", Plane(Vec3(0, 1, 0), 0, 4)),
        ("2x − z = −2", Plane(Vec3(2, 0, -1), 0, -2)),
        ("x = y + 1", Plane(Vec3(1, -1, 0), 0, 1)),
        ("x + 1 = 2 - z", Plane(Vec3(1, 0, 1), 1, 2)),
        ("0.5x + y/2 = 1", Plane(Vec3(R(1, 2), R(1, 2), 0), 0, 1)),
        ("Π: x + y = 0", Plane(Vec3(1, 1, 0), 0, 0)),
        ("point (0,0,0) normal (0,0,1)", Plane(Vec3(0, 0, 1), 0, 0)),
        ("normal (1, 2, -1), point (1, 1, 0)", Plane(Vec3(1, 2, -1), 0, 3)),
        # x, y and z only on the right: read as written there, n = (1, 2, -1), not its negative
        ("0 = x + 2y - z - 3", Plane(Vec3(1, 2, -1), -3, 0)),
        ("3 = x + 2y - z", Plane(Vec3(1, 2, -1), 0, 3)),
        ("-2 = 2x - z", Plane(Vec3(2, 0, -1), 0, -2)),
        ("4 = y", Plane(Vec3(0, 1, 0), 0, 4)),
    ],
)
def test_parse_plane(text: str, plane: Plane) -> None:
    result = parse_plane(text)
    assert result == plane
    assert (result.normal, result.constant, result.rhs) == (plane.normal, plane.constant, plane.rhs)


@pytest.mark.parametrize(
    ("text", "fragment", "column"),
    [
        ("x^2 + y = 1", "'x^2 + y = 1' has degree 2, so it is not a plane", 1),
        ("x + t = 1", "an equation with t in it is not a plane", 4),
        ("3 = 4", "'3 = 4' has no x, y or z in it, so it is not a plane", 0),
        ("x - x = 1", "has no x, y or z in it", 0),
        ("x + 2y", "'x + 2y' has no '=' sign, so it is not an equation", 6),
        ("xy = 1", "has degree 2", 0),
    ],
)
def test_plane_errors(text: str, fragment: str, column: int) -> None:
    err = parse_error(parse_plane, text)
    assert fragment in err.message and err.column == column


# ----- boxes ---------------------------------------------------------------------------------

BOX = Box(Vec3(0, 0, -2), Vec3(5, 4, 0))


@pytest.mark.parametrize(
    "text",
    [
        "x=0, x=5, y=0, y=4, z=0, z=-2",
        "x = 0 , x = 5 , y = 0 , y = 4 , z = 0 , z = −2",
        "z = -2, y = 4, x = 5, x = 0, y = 0, z = 0",
        "x = 0; x = 5; y = 0; y = 4; z = 0; z = -2",
        "(0,0,-2) to (5,4,0)",
        "from (0, 0, -2) to (5, 4, 0)",
        "(5, 4, 0) to (0, 0, -2)",
        "x = 0, 2x = 10, y = 0, y = 4, z = 0, -2 = z",
        "x=0 x=5 y=0 y=4 z=0 z=-2",
        "x = 0 and x = 5, y = 0 and y = 4, z = 0 and z = -2",
    ],
)
def test_parse_box(text: str) -> None:
    assert parse_box(text) == BOX


def test_box_errors() -> None:
    err = parse_error(parse_box, "x=0, x=5, y=0, y=4")
    assert err.message == "the box has no z-faces: it needs z = a and z = b"
    err = parse_error(parse_box, "x=0, x=5, y=0, y=4, z=0")
    assert err.message == "the box has only one z-face (z = 0): it needs two"
    err = parse_error(parse_box, "x=0, x=5, x=6, y=0, y=4, z=0, z=1")
    assert (err.message, err.column) == ("x is given 3 times: a box has exactly two x-faces", 10)
    err = parse_error(parse_box, "x=0, x+y=5, y=0, y=4, z=0, z=1")
    assert (err.message, err.column) == ("'x+y=5' is not a face of an axis-aligned box", 5)
    with pytest.raises(GeometryError, match="zero thickness in x"):
        parse_box("x=0, x=0, y=0, y=4, z=0, z=1")


# ----- spheres -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "sphere"),
    [
        ("x^2 + y^2 + z^2 = 16.5", Sphere(Vec3(0, 0, 0), R(33, 2))),
        ("x² + y² + z² = 57", Sphere(Vec3(0, 0, 0), 57)),
        ("x^2+y^2+z^2=16·5", Sphere(Vec3(0, 0, 0), R(33, 2))),
        ("x**2 + y**2 + z**2 = 25", Sphere(Vec3(0, 0, 0), 25)),
        ("(x - 1)^2 + (y + 2)^2 + z^2 = 9", Sphere(Vec3(1, -2, 0), 9)),
        ("x^2 + y^2 + z^2 - 2x + 4y = 4", Sphere(Vec3(1, -2, 0), 9)),
        ("2x^2+2y^2+2z^2 = 8", Sphere(Vec3(0, 0, 0), 4)),
        ("-x^2 - y^2 - z^2 + 4 = 0", Sphere(Vec3(0, 0, 0), 4)),
        ("x^2 + y^2 + z^2 = 2x + 3", Sphere(Vec3(1, 0, 0), 4)),
        ("centre (1,-2,0) radius 3", Sphere(Vec3(1, -2, 0), 9)),
        ("center (1,-2,0) radius 3", Sphere(Vec3(1, -2, 0), 9)),
        ("centre (1, -2, 0), radius = √2", Sphere(Vec3(1, -2, 0), 2)),
        ("centre (1,-2,0) r^2 = 9", Sphere(Vec3(1, -2, 0), 9)),
        ("centre (1,-2,0) r² = 16.5", Sphere(Vec3(1, -2, 0), R(33, 2))),
        ("radius 3 centre (1,-2,0)", Sphere(Vec3(1, -2, 0), 9)),
        ("x^2 + y^2 + z^2 - 2x + 4 y = 4", Sphere(Vec3(1, -2, 0), 9)),
    ],
)
def test_parse_sphere(text: str, sphere: Sphere) -> None:
    assert parse_sphere(text) == sphere


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "x^2 + 2y^2 + z^2 = 1",
            "x², y² and z² have different coefficients (1, 2, 1): that is an ellipsoid, "
            "not a sphere",
        ),
        ("x^2 + y^2 + z^2 + xy = 1", "the equation has a term in xy: a sphere has no cross terms"),
        (
            "x^2 + y^2 = 1",
            "z² is missing: a sphere has x², y² and z², all with the same coefficient",
        ),
        ("x + y = 1", "'x + y = 1' has no squares, so it is a plane, not a sphere"),
        (
            "x^2 + y^2 + z^2 = t",
            "an equation with t in it is not a sphere: t is the ray's parameter",
        ),
        ("centre (1, 2, 3)", "the sphere has no radius"),
    ],
)
def test_sphere_errors(text: str, message: str) -> None:
    assert parse_error(parse_sphere, text).message == message


def test_sphere_impossible_radius_is_geometry_error() -> None:
    with pytest.raises(GeometryError):
        parse_sphere("x^2 + y^2 + z^2 = -1")
    with pytest.raises(GeometryError):
        parse_sphere("centre (0, 0, 0) radius 0")


# ----- safety --------------------------------------------------------------------------------


def test_no_evaluation_of_text_anywhere_in_the_parser() -> None:
    package = pathlib.Path(__file__).resolve().parents[1] / "solver" / "parse"
    sources = sorted(package.glob("*.py"))
    assert sources
    for source in sources:
        text = source.read_text(encoding="utf-8")
        for banned in ("eval(", "exec(", "sympify(", "parse_expr(", "__import__"):
            assert banned not in text, f"{source.name} contains {banned}"
        assert not re.search(r"\b(sp\.)?S\(", text), f"{source.name} calls sympy's S()"
