"""Word forms students type for what raysolve solves: a sphere by its radius about the origin
(r² = 5, radius sqrt(5), a ball of radius √5, |P| = √5), the normal asked as 'n', R asked by its
letter, the incoming light vector, the reflection of a vector, a ray starting at a sphere's
centre or heading towards a point, v named apart from the ray, a plane through three points —
each read as the problem typed, or refused in one clear line (three points on a line, the
notes' u1, u2, u3, refraction)."""

import pytest
import sympy as sp

from solver.core.vector import Vec3
from solver.parse.question import QuestionError, read_question
from solver.render.reading import reading_line

RAY = "Find where the ray P = (-3, 0, 0) + t(1, 1, 0) meets "


@pytest.mark.parametrize(
    "sphere",
    [
        "the sphere centred at the origin with r² = 5",
        "the sphere of radius sqrt(5) about the origin",
        "a ball of radius √5 at the origin",
        "the sphere |P| = √5",
        "the sphere of radius √5 around the origin.",
    ],
)
def test_a_sphere_about_the_origin_in_words_is_read(sphere):
    reading = read_question(RAY + sphere)
    assert reading.key == "sphere"
    assert (reading.values["sphere"].centre, reading.values["sphere"].r2) == (Vec3(0, 0, 0), 5)
    assert reading.values["ray"].origin == Vec3(-3, 0, 0)


def test_a_sphere_of_radius_about_another_centre_is_not_taken_for_the_origin():
    with pytest.raises(QuestionError) as refused:
        read_question(RAY + "the sphere of radius 2.")
    assert str(refused.value) == (
        "found a ray (P = (-3, 0, 0) + t(1, 1, 0)) and a radius (2) but no plane, box or sphere"
    )


@pytest.mark.parametrize(
    "question",
    [
        "Find the normal to the sphere of radius 5 centred at the origin at the point (0, -3, 4).",
        "What is n at (0,-3,4) on x²+y²+z²=25?",
    ],
)
def test_the_normal_at_a_point_in_words(question):
    reading = read_question(question)
    assert reading.key == "normal"
    assert reading.values["point"] == Vec3(0, -3, 4)
    assert reading.values["sphere"].r2 == 25


@pytest.mark.parametrize(
    "question",
    [
        "The mirror is the plane y = 0. The incoming light vector is (1, -1, 0). Find the"
        " reflected direction.",
        "Find the reflection of the vector (1, -1, 0) off the plane y = 0.",
        "Light with incident direction (1, -1, 0) hits the mirror y = 0. Find the reflected ray.",
    ],
)
def test_the_light_vector_of_a_reflection_in_words(question):
    reading = read_question(question)
    assert reading.key == "reflect"
    assert reading.values["direction"] == Vec3(1, -1, 0)
    assert reading.inputs["mirror"] == "y = 0"


def test_R_asked_by_its_letter_is_the_reflected_ray():
    reading = read_question("Find R for n = (0, 1, 0) and L = (1, 1, 0).")
    assert reading.key == "reflect-normal"
    assert reading.values["normal"] == Vec3(0, 1, 0)
    assert reading.values["direction"] == Vec3(-1, -1, 0)


@pytest.mark.parametrize(
    ("sphere", "start"),
    [("x² + y² + z² = 9", Vec3(0, 0, 0)), ("(x - 1)^2 + y^2 + z^2 = 9", Vec3(1, 0, 0))],
)
def test_a_ray_from_the_centre_of_the_sphere_starts_at_that_sphere_s_centre(sphere, start):
    reading = read_question(
        f"A ray starts at the centre of the sphere {sphere} and travels in the direction"
        " (1, 2, 2). Where does it leave the sphere?"
    )
    assert reading.key == "sphere"
    assert reading.values["ray"].origin == start
    assert reading.values["ray"].direction == Vec3(1, 2, 2)


def test_a_ray_towards_a_point_goes_through_it_and_says_so():
    reading = read_question(
        "A ray starts at (1, 0, 0) and travels in the direction of the point (3, 1, 2)."
        " Where does it meet the plane z = 4?"
    )
    assert reading.values["ray"].direction == Vec3(2, 1, 2)
    assert reading_line(reading).endswith(
        " The ray starts at (1, 0, 0) and goes through (3, 1, 2), so v = (3, 1, 2) − (1, 0, 0)"
        " = (2, 1, 2)."
    )


def test_v_named_apart_from_the_ray_is_its_direction():
    reading = read_question(
        "Where does the ray P = (1,0,0) + t·v, where v = (1,0,−2), meet the plane z = -4?"
    )
    assert (reading.values["ray"].origin, reading.values["ray"].direction) == (
        Vec3(1, 0, 0),
        Vec3(1, 0, -2),
    )
    assert reading.inputs["plane"] == "z = -4"


@pytest.mark.parametrize(
    ("points", "normal", "rhs"),
    [
        ("(0,0,4), (1,0,4) and (0,1,4)", Vec3(0, 0, 1), 4),
        ("(1, 0, 0), (0, 1, 0) and (0, 0, 1)", Vec3(1, 1, 1), 1),
    ],
)
def test_a_plane_through_three_points_has_their_cross_product_for_its_normal(points, normal, rhs):
    reading = read_question(
        f"Where does the ray P = (1,2,3) + t(1,1,1) meet the plane through {points}?"
    )
    plane = reading.values["plane"]
    assert reading.key == "plane-where"[: len(reading.key)]
    assert plane.normal == normal
    assert plane.rhs - plane.constant == rhs


@pytest.mark.parametrize(
    ("question", "message"),
    [
        (
            "Where does the ray P = (1,2,3) + t(1,1,1) meet the plane through (0,0,4), (1,1,4)"
            " and (2,2,4)?",
            "the points (0,0,4), (1,1,4) and (2,2,4) lie on one line, so no one plane goes"
            " through them: give three points not on a line, or the plane's equation",
        ),
        (
            "Find the refracted direction when light travelling along (1,1,-1) enters the plane"
            " z = 0.",
            "raysolve does not work out refraction: it solves where a ray meets a plane, a box, a"
            " sphere, a cylinder or a triangle, and how light reflects off a mirror",
        ),
        (
            "Does the ray (1, 1, 5) + t(0, 0, -1) hit the box with u1 = 2, u2 = 3, u3 = 4 (corner"
            " at origin)?",
            "cannot read 'u1 = 2, u2 = 3, u3 = 4': raysolve does not read a box by the notes'"
            " sides u1, u2, u3; give its faces, as in 'the box x = 0, x = 2, y = 0, y = 3, z = 0,"
            " z = 4'",
        ),
    ],
)
def test_what_is_not_solved_is_refused_saying_why(question, message):
    with pytest.raises(QuestionError) as refused:
        read_question(question)
    assert str(refused.value) == message


def test_the_sphere_radius_squared_reads_a_fraction():
    reading = read_question(RAY + "the sphere centred at the origin with r^2 = 9/4")
    assert reading.values["sphere"].r2 == sp.Rational(9, 4)


def test_a_reflection_named_R_is_not_taken_for_the_light_s_direction():
    with pytest.raises(QuestionError) as refused:
        read_question(
            "The mirror y = 0 gives the reflection R = (1, 1, 0). Find the incoming light."
        )
    assert str(refused.value) == "found a plane (y = 0) but no ray or direction for the light"
