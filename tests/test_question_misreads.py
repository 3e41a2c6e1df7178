"""Questions the reader once misread silently (the wrong problem solved, with no word): each
class is now read right, or refused in one line (exit 2) saying what could not be read."""

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.api import solve_text
from solver.cli.app import app
from solver.core.vector import Vec3
from solver.parse.question import read_question
from solver.render.reading import reading_line

runner = CliRunner()
WHERE_PLANE = "asked where the ray meets the plane (the working says which side it hits, too)."


def read_as(question: str) -> str:
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 0, result.output
    return result.stdout.splitlines()[0]


# 1. role words after a vector bind to that vector
@pytest.mark.parametrize(
    ("question", "ray"),
    [
        (
            "The ray's start is (0, 0, 5) and (0, 1, -1) is its direction. Where does it meet the "
            "plane z = 0?",
            "P = (0, 0, 5) + t(0, 1, −1)",
        ),
        (
            "(0, 0, 5) is where the ray starts and (0, 1, -1) is its direction. Where does it meet "
            "the plane z = 0?",
            "P = (0, 0, 5) + t(0, 1, −1)",
        ),
        (
            "(0, 0, 5) is the starting point of the ray and (0, 1, -1) is the direction of the "
            "ray. Where does it meet the plane z = 0?",
            "P = (0, 0, 5) + t(0, 1, −1)",
        ),
        (
            "(0, 1, -1) is the ray's direction and (0, 0, 5) is where it starts. Where does the "
            "ray meet the plane z = 0?",
            "P = (0, 0, 5) + t(0, 1, −1)",
        ),
    ],
)
def test_role_words_after_a_vector_name_that_vector(question, ray):
    assert read_as(question) == f"Read as: a ray and a plane: {ray} and z = 0; {WHERE_PLANE}"


def test_the_start_and_the_direction_after_their_vectors():
    question = (
        "The point (0, 0, 0) is the start, (1, 1, 1) is the direction, where does the ray meet "
        "the plane z = 3?"
    )
    reading = read_question(question)
    assert reading.values["ray"].origin == Vec3(0, 0, 0)
    assert reading.values["ray"].direction == Vec3(1, 1, 1)
    assert solve_text(reading.kind, **reading.inputs).result.hit.point == Vec3(3, 3, 3)


def test_a_radius_named_after_its_number():
    question = (
        "The sphere has centre (0, 0, 0), and 2 is its radius. Find where the ray "
        "(0,0,-9)+t(0,0,1) meets it."
    )
    assert read_question(question).values["sphere"].r2 == 4


# 2. a normal stated beside a plane's equation orients the plane
def test_a_stated_normal_decides_the_front():
    question = (
        "The plane Π has normal n = (0, 0, −1) and equation z = 0. Does the ray (0,0,5)+t(0,0,-1) "
        "hit Π from the front or from behind?"
    )
    assert read_as(question) == (
        "Read as: a ray and a plane: P = (0, 0, 5) + t(0, 0, −1) and −z = 0; asked where the ray "
        "meets the plane, and whether it hits the front or the back. The normal given, "
        "n = (0, 0, −1), decides the front: the plane z = 0 is written −z = 0, with that normal."
    )
    reading = read_question(question)
    assert reading.inputs["plane"] == "-z = 0"
    result = solve_text(reading.kind, **reading.inputs).result
    assert result.n_dot_v == 1  # n·v > 0: the ray hits the plane from behind


def test_a_stated_normal_that_is_a_multiple_rewrites_the_equation():
    question = (
        "The plane x + 2y - z - 3 = 0 has normal n = (-2, -4, 2). Does the ray (1,0,0)+t(1,0,-2) "
        "hit it from the front or behind?"
    )
    reading = read_question(question)
    assert reading.values["plane"].normal == Vec3(-2, -4, 2)
    assert reading.inputs["plane"] == "-2*x - 4*y + 2*z + 6 = 0"


def test_a_stated_normal_that_agrees_changes_nothing():
    question = (
        "The plane z = 0 has normal (0, 0, 1). Does the ray (0,0,5)+t(0,0,-1) hit it from the "
        "front or behind?"
    )
    reading = read_question(question)
    assert reading.inputs["plane"] == "z = 0"
    assert reading.notes == ()


# 5. agreeing restatements are read
@pytest.mark.parametrize(
    "question",
    [
        "The ray P = (1, 3, 5) + t(1, 1, -1) starts at (1, 3, 5) and has direction (2, 2, -2). "
        "Where does it meet the plane z = 0?",
        "Find where the ray P = (1, 3, 5) + t(1, 1, -1) meets the plane z = 0. The direction of "
        "the ray is v = (1, 1, -1).",
    ],
)
def test_a_restatement_that_agrees_is_read(question):
    reading = read_question(question)
    assert reading.values["ray"].direction == Vec3(1, 1, -1)
    assert reading.notes == ()


def test_a_radius_that_agrees_with_the_equation_is_read():
    question = (
        "A sphere of radius 5 is x² + y² + z² = 25. Find where the ray (0,0,-9)+t(0,0,1) meets it."
    )
    assert read_question(question).values["sphere"].r2 == 25


def test_the_notes_misprinted_direction_is_read_with_a_note():
    """Box example 2 as the notes print it, on to 'we note that the direction of the ray
    v = (0.5, 1, 1)' (the catalogue's erratum): the ray's own direction is used, and said."""
    question = (
        r"**Example** To determine if the ray $$\vec{P} = (1, 3, 5) + t \cdot (0.5, 1, -1)$$ "
        r"intersects with the box defined by the planes  $x = 0$  ,  $x = 5$  ,  $y = 0$  ,  "
        r"$y = 10$  ,  $z = 0$  ,  $z = -3$  we note that the direction of the ray  "
        r"$\vec{v} = (0.5, 1, 1)$  is changing in all three directions starting from the point  "
        r"$(1, 3, 5)$ , so it could hit the outside of the box at  $x = 5$  or  $y = 10$  or  "
        r"$z = -3$ ."
    )
    reading = read_question(question)
    assert reading.values["ray"].direction == Vec3(sp.Rational(1, 2), 1, -1)
    assert reading_line(reading).endswith(
        "v = (0.5, 1, 1) beside the ray is the notes' misprint (the catalogue's erratum): the "
        "ray's own direction v = (1/2, 1, −1) is used."
    )


# 6. where the light (a source, the sun, a lamp) is, or comes from: L
@pytest.mark.parametrize(
    "light",
    [
        "The sun is in the direction (1, 1, 2).",
        "The sun lies in the direction (1, 1, 2).",
        "Light comes from a source in the direction (1, 1, 2).",
        "Light from a lamp in the direction (1, 1, 2) hits it.",
        "Light from the sun in the direction (1, 1, 2) hits it.",
        "The light source is in the direction (1, 1, 2).",
    ],
)
def test_where_the_light_is_gives_L(light):
    question = f"A mirror is the plane y = 4. {light} Find the direction of the reflected light."
    reading = read_question(question)
    assert reading.values["direction"] == Vec3(-1, -1, -2)
    assert read_as(question) == (
        "Read as: light off a mirror plane: light travelling along v = (−1, −1, −2) and the "
        "mirror y = 4; asked the direction of the reflected ray. L = (1, 1, 2) points towards "
        "the light (the notes' L), so the light travels along v = −L = (−1, −1, −2)."
    )


def test_light_in_a_direction_still_travels_along_it():
    question = (
        "A mirror is the plane y = 4. Light in the direction (1, 1, 2) hits it. Find the "
        "direction of the reflected light."
    )
    assert read_question(question).values["direction"] == Vec3(1, 1, 2)


# 1–5: refused in one line, exit 2
REFUSED = [
    (
        "Starting at (0, 0, 5), which is its direction, the ray meets the plane z = 0. Where?",
        "the words before (0, 0, 5) make it a starting point and the words after it make it a "
        "direction: say which it is",
    ),
    (
        "The plane z = 0 has normal (1, 0, 0). Where does the ray (0,0,5)+t(0,0,-1) meet it?",
        "the normal given, (1, 0, 0), is not normal to the plane z = 0: its normals are the "
        "multiples of (0, 0, 1)",
    ),
    (
        "The mirror y = 4 has normal n = (1, 1, 0). Light travelling along (1, -1, 0) hits it. "
        "Find the reflected ray.",
        "the normal given, n = (1, 1, 0), is not normal to the plane y = 4: its normals are the "
        "multiples of (0, 1, 0)",
    ),
    (
        "Find where the ray (5,5,1)+t(-1,0,0) meets the cylinder x² + z² = 4 between y = 0 and y = "
        "2.",
        "cannot read 'between y = 0 and y = 2': it bounds the cylinder, and raysolve solves only "
        "the whole cylinder (x² + z² = 4)",
    ),
    (
        "Find where the ray (5,5,1)+t(-1,0,0) meets the cylinder x² + z² = 4 between the planes y "
        "= 0 and y = 2.",
        "cannot read 'between the planes y = 0 and y = 2': it bounds the cylinder, and raysolve "
        "solves only the whole cylinder (x² + z² = 4)",
    ),
    (
        "Find where the ray (5,5,1)+t(-1,0,0) meets the cylinder x² + z² = 4 for 0 ≤ y ≤ 2.",
        "cannot read 'for 0 ≤ y ≤ 2': it bounds the cylinder, and raysolve solves only the whole "
        "cylinder (x² + z² = 4)",
    ),
    (
        "Find where the ray (0.5,0.5,1)+t(0,0,-1) meets the square 0 ≤ x ≤ 1, 0 ≤ y ≤ 1 in the "
        "plane z = 0.",
        "cannot read '0 ≤ x ≤ 1, 0 ≤ y ≤ 1': it bounds the plane, and raysolve solves only the "
        "whole plane (z = 0)",
    ),
    (
        "Find where the ray (0.5,0.5,1)+t(0,0,-1) meets the disc x² + y² ≤ 1 in the plane z = 0.",
        "cannot read 'x² + y² ≤ 1': it bounds the plane, and raysolve solves only the whole plane "
        "(z = 0)",
    ),
    (
        "Find where the ray (0,0,-5)+t(0,0,1) meets the upper half of the sphere x² + y² + z² = 4.",
        "cannot read 'the upper half of the sphere …': it bounds the sphere, and raysolve solves "
        "only the whole sphere (x² + y² + z² = 4)",
    ),
    (
        "Find where the ray (0,0,-5)+t(0,0,1) meets the hemisphere x² + y² + z² = 4, z ≥ 0.",
        "cannot read 'the hemisphere …, z ≥ 0': it bounds the sphere, and raysolve solves only "
        "the whole sphere (x² + y² + z² = 4)",
    ),
    (
        "Does the ray (0,0,5)+t(0,0,-1) hit the rectangle in the plane z = 0 with corners (0,0,0) "
        "and (1,1,0)?",
        "cannot read 'the rectangle in the plane … with corners … and …': it bounds the plane, and "
        "raysolve solves only the whole plane (z = 0)",
    ),
    (
        "Find the angle between the ray (0,0,5)+t(1,0,-1) and the plane z = 0.",
        "the question asks for 'the angle between the ray … and the plane …', which raysolve does "
        "not work out for a ray and a plane",
    ),
    (
        "Find the distance from the start of the ray (0,0,5)+t(1,0,-1) to the plane z = 0.",
        "the question asks for 'the distance from the start of the ray … to the plane …', which "
        "raysolve does not work out for a ray and a plane",
    ),
    (
        "Find the length of the chord cut by the sphere x² + y² + z² = 4 on the ray "
        "(0,0,-5)+t(0,0,1).",
        "the question asks for 'the length of the chord cut by the sphere … on the …', which "
        "raysolve does not work out for a ray and a sphere",
    ),
    (
        "How far does the ray (0,0,5)+t(1,0,-1) travel before it meets the plane z = 0?",
        "the question asks for 'how far does the ray … travel before it meets the plane …', which "
        "raysolve does not work out for a ray and a plane",
    ),
    (
        "Find where the ray (0,0,-5)+t(0,0,1) meets the sphere x² + y² + z² = 4 and the normal "
        "there.",
        "the question asks for 'the normal there', which raysolve does not work out for a ray and "
        "a sphere",
    ),
    (
        "Find where the ray (0,0,-5)+t(0,0,1) meets the sphere x² + y² + z² = 4, and the unit "
        "normal at that point.",
        "the question asks for 'the unit normal at that point', which raysolve does not work out "
        "for a ray and a sphere",
    ),
    (
        "A ray (0,0,5)+t(1,0,-1) meets the glass plane z = 0. Find the refracted ray.",
        "the question asks for 'the refracted ray', which raysolve does not work out for a ray and "
        "a plane",
    ),
    (
        "A mirror is the plane y = 4. Light from the sun in the direction (1, 1, 2) hits it. Find "
        "the angle of reflection.",
        "the question asks for 'the angle of reflection', which raysolve does not work out for a "
        "ray and a plane",
    ),
    (
        "Find where the ray P = (1, 3, 5) + t(1, 1, -1) meets the plane z = 0. The direction of "
        "the ray is v = (1, 1, 1).",
        "the ray's direction is given twice and the two disagree: v = (1, 1, 1) is not the "
        "direction of the ray P = (1, 3, 5) + t(1, 1, -1)",
    ),
    (
        "The ray starts at (1, 3, 5) with direction (1, 1, -1). Find where the ray P = (2, 2, 2) + "
        "t(1, 1, -1) meets the plane z = 0.",
        "the ray's start is given twice and the two disagree: (1, 3, 5) is not the start of the "
        "ray P = (2, 2, 2) + t(1, 1, -1)",
    ),
    (
        "The ray P = (1, 3, 5) + t(1, 1, -1) has direction (-1, -1, 1). Where does it meet the "
        "plane z = 0?",
        "the ray's direction is given twice and the two disagree: (-1, -1, 1) is not the direction "
        "of the ray P = (1, 3, 5) + t(1, 1, -1)",
    ),
    (
        "A sphere of radius 5 is x² + y² + z² = 5. Find the normal at (0, 0, √5).",
        "the sphere is given twice and the two disagree: x² + y² + z² = 5 is not a sphere of "
        "radius 5",
    ),
    (
        "A sphere of radius 2 is x² + y² + z² = 5. Find where the ray (0,0,-9)+t(0,0,1) meets it.",
        "the sphere is given twice and the two disagree: x² + y² + z² = 5 is not a sphere of "
        "radius 2",
    ),
    (
        "The sphere x² + y² + z² = 25 has centre (1, 0, 0). Find where the ray (0,0,-9)+t(0,0,1) "
        "meets it.",
        "the sphere is given twice and the two disagree: x² + y² + z² = 25 is not a sphere centred "
        "at (1, 0, 0)",
    ),
]


@pytest.mark.parametrize(("question", "message"), REFUSED, ids=[q[:50] for q, _ in REFUSED])
def test_a_question_that_would_be_misread_is_refused_in_one_line(question, message):
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 2
    assert result.stderr == f"raysolve: error: {message}\n"
    assert result.stdout == ""


# a question's marks are no part of its maths
@pytest.mark.parametrize(
    "question",
    [
        "Exercise 1.1: Find where the ray (1,0,0)+t(1,0,-2) meets the plane z = 4 (3 marks)",
        "Find where the ray (1,0,0)+t(1,0,-2) meets the plane z = 4 [3 marks]",
        "Find where the ray (1,0,0)+t(1,0,-2) meets the plane z = 4. [2]",
        "(1 mark) Find where the ray (1,0,0)+t(1,0,-2) meets the plane z = 4.",
    ],
)
def test_marks_beside_the_maths_are_not_read_as_maths(question):
    assert read_as(question) == (
        "Read as: a ray and a plane: P = (1, 0, 0) + t(1, 0, −2) and z = 4; " + WHERE_PLANE
    )


RAY_Q = "Where does the ray (1,0,0)+t(1,0,-2) meet the plane "


@pytest.mark.parametrize(
    ("question", "plane"),
    [
        (RAY_Q + "with normal (0,0,1) through (0,0,2)?", "z = 2"),
        (RAY_Q + "with normal (0,0,-1) through the point (0,0,2)?", "−z = −2"),
        (RAY_Q + "through (0,0,2) with normal (0,0,1)?", "z = 2"),
        ("Where does the ray (x, y, z) = (1, 0, 0) + t(1, 0, -2) meet the plane z = 2?", "z = 2"),
    ],
)
def test_a_plane_by_its_normal_and_a_point_in_either_order_and_a_ray_named_by_xyz(question, plane):
    assert read_as(question) == (
        f"Read as: a ray and a plane: P = (1, 0, 0) + t(1, 0, −2) and {plane}; " + WHERE_PLANE
    )


@pytest.mark.parametrize(
    "start",
    ["$\\vec{P}_0 = (1, 0, 0)$", "$P_{0} = (1,0,0)$", "P_0 = (1,0,0)", "$\\mathbf{P}_0 = (1,0,0)$"],
)
def test_the_start_written_with_a_latex_or_ascii_subscript_is_p0(start):
    question = f"Where does the ray with {start} and v = (1,0,-2) meet the plane z = 4?"
    assert read_as(question) == (
        "Read as: a ray and a plane: P = (1, 0, 0) + t(1, 0, −2) and z = 4; " + WHERE_PLANE
    )


@pytest.mark.parametrize(
    ("sphere", "read"),
    [
        ("the sphere of diameter 4 centred at the origin", "x² + y² + z² = 4"),
        ("the sphere with centre (1,0,0) and diameter 3", "(x − 1)² + y² + z² = 9/4"),
    ],
)
def test_a_sphere_given_by_its_diameter_has_half_of_it_as_radius(sphere, read):
    line = read_as(f"Where does the ray (5,0,0)+t(-1,0,0) meet {sphere}?")
    assert line.startswith(f"Read as: a ray and a sphere: P = (5, 0, 0) + t(−1, 0, 0) and {read};")


def test_a_diameter_that_disagrees_with_the_equation_is_refused():
    result = runner.invoke(
        app,
        ["solve", "Where does (5,0,0)+t(-1,0,0) meet the sphere x^2+y^2+z^2 = 4 of diameter 2?"],
    )
    assert result.exit_code == 2
    assert result.output.strip().endswith("x^2+y^2+z^2 = 4 is not a sphere of radius 1")


def test_a_vector_labelled_n_is_a_normal_whatever_words_come_before():
    line = read_as("Find the reflected direction R for n = (0, 1, 0) and L = (1/√2, 1/√2, 0).")
    assert line.startswith(
        "Read as: light off a mirror: light travelling along v = (−1/√2, −1/√2, 0) and a mirror "
        "with normal n = (0, 1, 0); asked the direction of the reflected ray."
    )
