"""Questions that were refused with a reason that named the wrong thing, or misread: a bound on
t as an interval ('t ∈ [0, 5]', 't ∈ [1, ∞)'), a hemisphere, a sphere through a point, a plane's
normal 'in the direction …', a cylinder about a coordinate axis and a point given by its three
coordinates as equations — each read right (said where it is a reading) or refused in one line."""

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.cli.app import app
from solver.core.entities import Ray
from solver.core.shapes.cylinder import Cylinder
from solver.core.vector import Vec3
from solver.errors import ParseError
from solver.parse.objects import parse_ray
from solver.parse.question import QuestionError, read_question
from solver.render.reading import reading_line

runner = CliRunner()
DOWN = "Where does the ray P = (0, 0, 10) + t(0, 0, −1)"
T_BOUND = "raysolve cannot restrict t, and solving without it would answer another question"


def refused(question: str) -> str:
    """The one line ``raysolve solve`` refuses ``question`` with (exit 2)."""
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 2
    return result.output.strip()


@pytest.mark.parametrize(("bound", "said"), [("[0, 5]", "t ∈ [0, 5]"), ("[1, ∞)", "t ∈ [1, ∞)")])
def test_an_interval_that_bounds_t_is_refused_as_a_bound(bound, said):
    question = f"{DOWN}, t ∈ {bound}, meet the plane z = 0?"
    with pytest.raises(QuestionError) as err:
        read_question(question)
    assert str(err.value) == f"cannot read '{said}': {T_BOUND}"
    assert refused(question) == f"raysolve: error: cannot read '{said}': {T_BOUND}"


def test_the_rays_own_interval_is_still_read():
    reading = read_question(f"{DOWN}, t ∈ [0, ∞), meet the plane z = 0?")
    assert reading.values["ray"] == Ray(Vec3(0, 0, 10), Vec3(0, 0, -1))


def test_an_option_field_names_the_interval_it_cannot_restrict_t_to():
    with pytest.raises(ParseError) as err:
        parse_ray("(0, 0, 10) + t(0, 0, −1), t ∈ [0, 5]")
    assert str(err.value).splitlines()[0] == (
        "raysolve cannot restrict t to '[0, 5]' at column 29; leave it out: raysolve solves for "
        "every t and says which roots have t ≥ 0"
    )


@pytest.mark.parametrize(
    ("shape", "said", "whole"),
    [
        (
            "the upper hemisphere x² + y² + z² = 100, z ≥ 0",
            "the upper hemisphere …, z ≥ 0",
            "x² + y² + z² = 100",
        ),
        ("the surface x² + y² + z² = 100, z ≥ 0", "z ≥ 0", "x² + y² + z² = 100"),
    ],
)
def test_a_sphere_cut_by_a_bound_is_refused_as_a_part_of_the_sphere(shape, said, whole):
    question = f"{DOWN} meet {shape}?"
    line = (
        f"cannot read '{said}': it bounds the sphere, and raysolve solves only the whole sphere "
        f"({whole})"
    )
    with pytest.raises(QuestionError) as err:
        read_question(question)
    assert str(err.value) == line
    assert refused(question) == f"raysolve: error: {line}"


def test_a_plane_cut_by_a_bound_is_refused_the_same_way():
    with pytest.raises(QuestionError) as err:
        read_question(f"{DOWN} meet the plane z = 3, x ≥ 0?")
    assert str(err.value) == (
        "cannot read 'x ≥ 0': it bounds the plane, and raysolve solves only the whole plane (z = 3)"
    )


@pytest.mark.parametrize(
    ("words", "centre", "point", "r2", "shown"),
    [
        (
            "centred at the origin passing through (10,0,0)",
            Vec3(0, 0, 0),
            Vec3(10, 0, 0),
            100,
            "10",
        ),
        (
            "centred at (1, 0, 0) that passes through the point (2, 1, 1)",
            Vec3(1, 0, 0),
            Vec3(2, 1, 1),
            3,
            "√3",
        ),
    ],
)
def test_a_sphere_through_a_point_has_the_distance_to_it_as_radius(words, centre, point, r2, shown):
    reading = read_question(
        f"Where does the ray P = (−20, 0, 0) + t(1, 0, 0) meet the sphere {words}?"
    )
    assert reading.key == "sphere"
    assert reading.values["sphere"].centre == centre
    assert reading.values["sphere"].r2 == r2
    assert reading.notes == (
        ("sphere-through", {"point": point, "centre": centre, "radius": sp.sqrt(r2)}),
    )
    assert reading_line(reading).endswith(
        f" The sphere passes through {point_text(point)}, so its radius is the distance from its"
        f" centre {point_text(centre)} to it: r = {shown}."
    )


def point_text(v: Vec3) -> str:
    return "(" + ", ".join(str(c) for c in v) + ")"


def test_a_normal_in_the_direction_of_a_vector_is_the_planes_normal():
    reading = read_question(
        f"{DOWN} meet the plane z = 0 whose normal points in the direction (0, 0, −1)?"
    )
    assert reading.inputs["plane"] == "-z = 0"
    assert reading.values["plane"].normal == Vec3(0, 0, -1)
    assert reading.values["ray"] == Ray(Vec3(0, 0, 10), Vec3(0, 0, -1))
    assert [key for key, _ in reading.notes] == ["oriented"]


def test_a_plane_through_the_origin_by_its_normal_direction():
    reading = read_question(
        f"{DOWN} meet the plane through the origin whose normal points in the direction (0, 0, 1)?"
    )
    assert reading.inputs["plane"] == "point (0, 0, 0) normal (0, 0, 1)"
    assert reading.values["plane"].normal == Vec3(0, 0, 1)
    assert reading.values["plane"].rhs == 0
    assert reading.values["ray"] == Ray(Vec3(0, 0, 10), Vec3(0, 0, -1))


def test_a_normal_that_is_not_the_planes_is_refused():
    with pytest.raises(QuestionError) as err:
        read_question(
            f"{DOWN} meet the plane z = 0 whose normal points in the direction (1, 0, 0)?"
        )
    assert str(err.value) == (
        "the normal given, (1, 0, 0), is not normal to the plane z = 0: its normals are the "
        "multiples of (0, 0, 1)"
    )


@pytest.mark.parametrize(
    ("words", "axis", "text", "r2"),
    [
        ("of radius 2 whose axis is the y-axis", "y", "x^2 + z^2 = 4", 4),
        ("of radius √2 about the z axis", "z", "x^2 + y^2 = 2", 2),
    ],
)
def test_a_cylinder_about_a_coordinate_axis_is_read_as_infinite(words, axis, text, r2):
    reading = read_question(
        f"Where does the ray P = (5, 0, 0) + t(−1, 0, 0) meet the cylinder {words}?"
    )
    unit = Vec3(*(int(a == axis) for a in "xyz"))
    assert reading.key == "cylinder"
    assert reading.inputs["cylinder"] == text
    assert reading.values["cylinder"] == Cylinder(Vec3(0, 0, 0), unit, r2, False)
    assert reading.notes == (("axis-cylinder", {"axis": f"{axis}-axis"}),)
    assert reading_line(reading).endswith(
        f" The cylinder about the {axis}-axis is given no ends, so it is read as infinite, its axis"
        f" the whole {axis}-axis."
    )


def test_a_cylinder_with_a_radius_alone_is_still_refused():
    line = "found a ray (P = (5, 0, 0) + t(-1, 0, 0)) and a radius (2) but no plane, box or sphere"
    assert refused(
        "Where does the ray P = (5, 0, 0) + t(−1, 0, 0) meet the cylinder of radius 2?"
    ) == (f"raysolve: error: {line}")


@pytest.mark.parametrize(
    "where", ["x = 0, y = 3, z = 4", "x = 0, y = 3 and z = 4", "z = 4, x = 0, y = 3"]
)
def test_a_point_given_by_its_coordinates_is_read(where):
    reading = read_question(
        f"Find the normal to the sphere x² + y² + z² = 25 at the point where {where}."
    )
    assert reading.key == "normal"
    assert reading.values["point"] == Vec3(0, 3, 4)
    assert reading.values["sphere"].r2 == 25
    assert reading.notes == ()


def test_a_point_missing_a_coordinate_is_refused():
    assert (
        refused("Find the normal to the sphere x² + y² + z² = 25 at the point where x = 0, y = 3.")
        == "raysolve: error: found a sphere (x² + y² + z² = 25) but no point"
    )
