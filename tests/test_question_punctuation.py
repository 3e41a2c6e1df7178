"""What students type around and inside the maths of a question: punctuation and words after an
equation ('z = −2 — front or back?', 'z = −2...'), the ray's own domain as an interval
('t ∈ [0, ∞)', read as the t ≥ 0 a ray is, and said), vulgar fractions (½ is exactly 1/2; 2½
could be a mixed number or a product and is refused), and vectors parted by semicolons with
decimal commas ('(9; 0; 0) + t(−1; 0,5; −0,5)': read, and said) — while a comma that could be a
decimal point or a separator ('z = 2,5', '(0,6, 0,8, 0)') stays refused in one line."""

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.cli.app import app
from solver.core.vector import Vec3
from solver.parse.objects import parse_ray
from solver.parse.question import QuestionError, read_question
from solver.render.reading import reading_line

RAY = "Where does the ray P = (1,0,0) + t(1,0,−2) meet the plane "
HALF = sp.Rational(1, 2)


@pytest.mark.parametrize(
    ("question", "side"),
    [
        (RAY + "z = -2 — front or back?", True),
        (RAY + "z = -2 – front or back?", True),
        (RAY + "z = -2...", False),
        (RAY + "z = -2…", False),
    ],
)
def test_words_and_dots_after_an_equation_are_not_its_maths(question, side):
    reading = read_question(question)
    assert reading.inputs["plane"] == "z = -2"
    assert reading.values["ray"].direction == Vec3(1, 0, -2)
    assert reading.only_where is not side
    assert reading.notes == ()


def test_a_spaced_dash_between_numbers_is_still_a_minus():
    reading = read_question(RAY + "z = 3 — 2?")
    assert reading.values["plane"].rhs == 1


@pytest.mark.parametrize(
    ("domain", "said"),
    [
        (", t ∈ [0, ∞),", "t ∈ [0, ∞)"),
        (" for t in [0, infinity)", "t ∈ [0, infinity)"),
    ],
)
def test_the_rays_own_domain_as_an_interval_is_read_and_said(domain, said):
    reading = read_question(f"Where does the ray (0,0,10)+t(1,1,-1){domain} meet the plane z = 0?")
    assert reading.values["ray"].origin == Vec3(0, 0, 10)
    assert reading_line(reading).endswith(
        f" {said} is the ray's own t ≥ 0: the ray is read as given."
    )


@pytest.mark.parametrize(
    ("plane", "rhs"),
    [("z = ½", HALF), ("z = ⅓", sp.Rational(1, 3)), ("z = −¾", sp.Rational(-3, 4))],
)
def test_a_vulgar_fraction_is_its_exact_fraction(plane, rhs):
    reading = read_question(
        f"Where does the ray P = (0, 0, 10) + t(0, 0, −1) meet the plane {plane}?"
    )
    assert reading.values["plane"].rhs == rhs
    assert reading.values["plane"].normal == Vec3(0, 0, 1)


def test_a_vulgar_fraction_in_a_vector_is_its_exact_fraction():
    reading = read_question("Where does the ray (0, 0, 10) + t(⅔, 0, −1) meet the plane z = 0?")
    assert reading.values["ray"].direction == Vec3(sp.Rational(2, 3), 0, -1)


@pytest.mark.parametrize("plane", ["z = 2½", "z = 2 ½", "z = ½2"])
def test_a_vulgar_fraction_beside_a_number_is_refused(plane):
    with pytest.raises(QuestionError) as refused:
        read_question(f"Where does the ray P = (0, 0, 10) + t(0, 0, −1) meet the plane {plane}?")
    assert str(refused.value) == (
        f"found a ray (P = (0, 0, 10) + t(0, 0, -1)) but cannot read the plane '{plane}': "
        "'½' is a single fraction character (= 0.5)"
    )


def test_semicolons_with_decimal_commas_are_read_and_said():
    reading = read_question(
        "Determine if the ray P = (9; 0; 0) + t(−1; 0,5; −0,5) intersects with the box defined"
        " by the planes x = 0; x = 5; y = 0; y = 4; z = 0; z = −2"
    )
    assert reading.values["ray"].origin == Vec3(9, 0, 0)
    assert reading.values["ray"].direction == Vec3(-1, HALF, -HALF)
    assert reading_line(reading).endswith(
        "; asked whether the ray meets the box, and where it enters and leaves."
        " 0,5 in a vector parted by semicolons is a decimal comma: 0.5."
    )


def test_every_field_reads_semicolons_with_decimal_commas():
    ray = parse_ray("(0,5; 1,5; 2) + t(1; 0; -0,5)")
    assert (ray.origin, ray.direction) == (Vec3(HALF, sp.Rational(3, 2), 2), Vec3(1, 0, -HALF))
    result = CliRunner().invoke(
        app, ["plane", "--ray", "(9; 0; 0) + t(−1; 0,5; −0,5)", "--plane", "z = -1", "--plain"]
    )
    assert result.exit_code == 0
    assert result.stdout.startswith(
        "Where does the ray P = (9, 0, 0) + t(-1, 1/2, -1/2) meet the plane z = -1?"
    )


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["plane", "--ray", "(1,0,0)+t(1,0,-2)", "--plane", "z = 2,5"],
            "raysolve: error: --plane: a comma cannot be a decimal point: '2,5' at column 6;"
            " write 2.5 (or the notes' 2·5)",
        ),
        (  # no decimal comma: nothing says the ';' is a separator rather than a slip
            ["plane", "--ray", "(1;0;0)+t(1;0;-2)", "--plane", "z = -1"],
            "raysolve: error: --ray: expected ',' or ')' but found ';' at column 3; separate the"
            " components of a vector with commas, as in (1, 0, -2)",
        ),
        (
            ["normal", "--sphere", "x^2+y^2+z^2=1", "--point", "(0,6, 0,8, 0)"],
            "raysolve: error: --point: a comma cannot be a decimal point: '0,6' at column 3;"
            " write 0.6 (or the notes' 0·6)",
        ),
    ],
)
def test_a_comma_that_could_be_either_is_refused_in_one_line(argv, message):
    result = CliRunner().invoke(app, argv)
    assert result.exit_code == 2
    assert result.stderr.splitlines()[0] == message


def test_a_question_with_an_unreadable_point_names_it():
    with pytest.raises(QuestionError) as refused:
        read_question("Find the normal to the sphere x²+y²+z²=1 at (0,6, 0,8, 0).")
    assert str(refused.value) == (
        "found a sphere (x²+y²+z²=1) but cannot read the vector '(0,6, 0,8, 0)': a comma cannot"
        " be a decimal point: '0,6'"
    )
