"""What a question says of t, of a radius squared and of a vector with no role: read as meant,
or refused in one line (exit 2), never dropped while another problem is solved."""

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

runner = CliRunner()
RAY = "Where does the ray (1,2,3) + t(1,0,0) meet "
RESTRICT = "raysolve cannot restrict t, and solving without it would answer another question"


def refused(question: str) -> str:
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 2, result.output
    assert result.stdout == ""
    return result.stderr


def read_as(question: str) -> str:
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 0, result.output
    return result.stdout.splitlines()[0]


@pytest.mark.parametrize(
    ("question", "words"),
    [
        (RAY + "the plane x + 2y - z = 3 for t between 0 and 1?", "for t between 0 and 1"),
        ("Does the ray (0,0,5)+t(1,0,-1) meet the plane z = 0 before t = 1?", "before t = 1"),
        (RAY + "the sphere of radius 2 centred at (0,0,0) for 0 <= t <= 5?", "for 0 <= t <= 5"),
        (RAY + "the sphere x^2+y^2+z^2=4 for t in [0, 5]?", "for t in [0, 5]"),
        (RAY + "the sphere x^2+y^2+z^2=4 when t < 3?", "when t < 3"),
        (RAY + "the box [0,1]x[0,1]x[0,1] for t up to 2?", "for t up to 2"),
        (RAY + "the plane z = 0 for t less than 2?", "for t less than 2"),
        (RAY + "the triangle (0,0,0), (4,0,0), (0,4,0) after t = 1?", "after t = 1"),
    ],
)
def test_a_bound_on_t_away_from_the_ray_is_refused_as_one_beside_it_is(question, words):
    assert refused(question) == f"raysolve: error: cannot read '{words}': {RESTRICT}\n"


@pytest.mark.parametrize(
    "question",
    [
        RAY + "the plane x = 5, t ≥ 0?",  # the notes' own domain of a ray changes nothing
        "Where does the ray (1,2,3) + t(1,0,0), t ∈ ℝ, meet the plane x = 5?",
        "Where does the ray (1,2,3) + t(1,0,0) (t > 0) meet the plane x = 5?",
    ],
)
def test_the_notes_domain_of_a_ray_is_read(question):
    assert read_as(question).startswith("Read as: a ray and a plane: P = (1, 2, 3) + t(1, 0, 0)")


@pytest.mark.parametrize(
    ("words", "sphere"),
    [
        ("with radius squared 5 centred at the origin", "x² + y² + z² = 5"),
        ("centred at the origin whose radius squared is 8", "x² + y² + z² = 8"),
        ("centred at (1,0,0) with the square of the radius 3", "(x − 1)² + y² + z² = 3"),
        ("centred at the origin of radius 3", "x² + y² + z² = 9"),
    ],
)
def test_a_radius_squared_is_the_square_of_the_radius(words, sphere):
    line = read_as(f"The ray (0,0,0)+t(1,1,1) meets the sphere {words} where?")
    assert line.startswith(f"Read as: a ray and a sphere: P = (0, 0, 0) + t(1, 1, 1) and {sphere};")


def test_a_vector_with_no_role_is_refused_not_dropped():
    question = (
        "The plane x + 2y − z − 3 = 0 has its front on the side that (−1, −2, 1) points to. "
        "Where does the ray (1,0,0)+t(1,0,-2) hit it, front or back?"
    )
    assert refused(question) == (
        "raysolve: error: found the vector (-1, -2, 1) in 'the plane … has its front on the side "
        "that … points …' but not what it is for: say it as the ray's start or direction, or the "
        "normal (n = …), or leave it out\n"
    )


def test_a_vector_with_no_role_that_restates_a_normal_is_read():
    question = (
        "The plane x + 2y − z − 3 = 0 has its front on the side that (2, 4, -2) points to. "
        "Where does the ray (1,0,0)+t(1,0,-2) hit it, front or back?"
    )
    assert read_as(question).startswith("Read as: a ray and a plane: P = (1, 0, 0) + t(1, 0, −2)")


def test_a_bound_on_a_shape_from_words_names_no_empty_equation():
    question = (
        "Where does the ray (0,0,0)+t(1,1,1) meet the upper half of the sphere of radius 2 "
        "centred at the origin?"
    )
    assert refused(question) == (
        "raysolve: error: cannot read 'the upper half of the sphere of radius … …': it bounds the "
        "sphere, and raysolve solves only the whole sphere\n"
    )
