"""Every example and exercise question of the notes, pasted exactly as the notes' Markdown/LaTeX
has it (tests/data/notes/questions.toml, cut from ../shared/notes/ray-tracing-notes.md), is read
and solved as the catalogue solves it; the notes' ``\\cdot`` between digits is their decimal point
and the reading says so; the notes' L is the direction towards the light."""

import tomllib
from pathlib import Path

import pytest
import sympy as sp

from solver.api import solve_text
from solver.catalogue import catalogue
from solver.core.vector import Vec3
from solver.parse.question import read_question
from solver.render.reading import reading_line

NOTES = tomllib.loads((Path(__file__).parent / "data/notes/questions.toml").read_text("utf-8"))
CATALOGUE = catalogue()


def test_every_question_of_the_catalogue_is_there_verbatim():
    assert set(NOTES) == {e.id for e in CATALOGUE.values() if e.question}
    here = Path(__file__).resolve()
    for up in here.parents[1:4]:  # the notes as the course gives them, beside the project
        notes = up / "shared/notes/ray-tracing-notes.md"
        if notes.exists():
            text = notes.read_text("utf-8")
            assert [k for k, question in NOTES.items() if question not in text] == []


@pytest.mark.parametrize("exercise_id", sorted(NOTES))
def test_the_notes_question_is_solved_as_the_catalogue_solves_it(exercise_id):
    exercise = CATALOGUE[exercise_id]
    reading = read_question(NOTES[exercise_id])
    assert reading.key == exercise.kind
    solution = solve_text(reading.kind, **reading.inputs)
    expected = exercise.solve()
    assert (solution.problem, solution.result) == (expected.problem, expected.result)


@pytest.mark.parametrize(
    ("question", "r2", "said"),
    [
        (
            r"Find where the ray P = (0, 0, -3) + t(1, 1, 2) intersects the sphere"
            r" x^2 + y^2 + z^2 = 16 \cdot 5",
            sp.Rational(33, 2),
            r"16 \cdot 5 is the notes' decimal point: 16.5.",
        ),
        (
            r"Where does $\vec{P} = (0, 0, 0) + t \cdot (1, 0, 0)$ meet the sphere"
            r" $x^2 + y^2 + z^2 = 0 \cdot 25$?",
            sp.Rational(1, 4),
            r"0 \cdot 25 is the notes' decimal point: 0.25.",
        ),
    ],
)
def test_cdot_between_digits_is_a_decimal_point_and_the_reading_says_so(question, r2, said):
    reading = read_question(question)
    assert reading.values["sphere"].r2 == r2
    assert reading_line(reading).endswith(" " + said)


def test_cdot_between_a_letter_and_a_bracket_is_a_product_and_nothing_is_said():
    reading = read_question(
        r"Find where the ray $\vec{P} = (1, 0, 0) + t \cdot (2, 0, 0)$ meets the sphere"
        r" $x^2 + y^2 + z^2 = 9$."
    )
    assert reading.values["ray"].direction == Vec3(2, 0, 0)
    assert reading.notes == ()


MIRROR = "A mirror is the plane y = 0. {light} Find the direction of the reflected light."
TOWARDS = (
    "The light source lies in the direction (0, 3/5, 4/5).",
    "L = (0, 3/5, 4/5).",
    "The direction towards the light is (0, 3/5, 4/5).",
    "The unit vector pointing towards the light source is (0, 3/5, 4/5).",
    r"$\vec{L} = \left(0, \frac{3}{5}, \frac{4}{5}\right)$.",
)
TRAVELS = (
    "Light travelling in the direction (0, 3/5, 4/5) hits it.",
    "The light is coming from the direction v = (0, 3/5, 4/5).",
    "A beam moving along (0, 3/5, 4/5) hits it.",
)


@pytest.mark.parametrize("light", TOWARDS)
def test_a_direction_towards_the_light_is_the_notes_L(light):
    reading = read_question(MIRROR.format(light=light))
    assert reading.values["direction"] == Vec3(0, sp.Rational(-3, 5), sp.Rational(-4, 5))
    solution = solve_text(reading.kind, **reading.inputs)
    # R = 2(n·L)n − L with n = (0, 1, 0), L = (0, 3/5, 4/5): (0, 3/5, −4/5)
    assert solution.result.reflected == Vec3(0, sp.Rational(3, 5), sp.Rational(-4, 5))
    assert reading_line(reading).endswith(
        "L = (0, 3/5, 4/5) points towards the light (the notes' L), so the light travels"
        " along v = −L = (0, −3/5, −4/5)."
    )


@pytest.mark.parametrize("light", TRAVELS)
def test_a_direction_the_light_travels_is_v(light):
    reading = read_question(MIRROR.format(light=light))
    assert reading.values["direction"] == Vec3(0, sp.Rational(3, 5), sp.Rational(4, 5))
    assert reading.notes == ()
    assert "travelling along v = (0, 3/5, 4/5)" in reading_line(reading)


def test_a_question_starting_with_a_list_bullet_is_the_question_not_an_option():
    from typer.testing import CliRunner

    from solver.cli.app import app

    runner = CliRunner()
    bulleted = runner.invoke(app, ["solve", NOTES["sphere-exercise-ii"], "--plain"])
    after = runner.invoke(app, ["solve", "--plain", NOTES["sphere-exercise-i"]])
    typed = runner.invoke(
        app, ["sphere", "--ray", "(0,0,-3)+t(1,1,2)", "--sphere", "x^2+y^2+z^2=16.5", "--plain"]
    )
    assert (bulleted.exit_code, after.exit_code) == (0, 0)
    assert NOTES["sphere-exercise-ii"].startswith("- ii ")
    assert after.stdout.split("\n", 2)[2] == typed.stdout


@pytest.mark.parametrize(
    ("question", "said"),
    [
        (
            "Find where the ray r = (1, 0, 0) + λ(1, 0, −2) meets the plane z = 2.",
            "The parameter λ is read as t.",
        ),
        (
            "A ray passes through A(1, 0, 0) and B(3, 1, 2). Where does it meet the plane z = 4?",
            "The ray starts at (1, 0, 0) and goes through (3, 1, 2), so v = (3, 1, 2) − (1, 0, 0)"
            " = (2, 1, 2).",
        ),
        (
            "Where does the line (x − 1)/2 = (y + 1)/3 = z/(−1) meet the plane z = -2?",
            "The line in symmetric form is read as the ray from (1, −1, 0) along its denominators,"
            " v = (2, 3, −1).",
        ),
    ],
)
def test_a_reading_that_could_go_another_way_is_said(question, said):
    assert reading_line(read_question(question)).endswith(" " + said)


def test_a_plain_question_has_nothing_more_to_say():
    reading = read_question(CATALOGUE["plane-example"].question)
    assert reading.notes == ()
