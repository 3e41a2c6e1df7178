"""A question asking for a reflection off any shape of the registry (the tester's S5) is read as
that reflection, as ``raysolve reflect --ray … --<shape> …`` solves it, never as the intersection
alone."""

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.api import solve_text
from solver.cli.app import app
from solver.core.vector import Vec3
from solver.parse.question import read_question
from solver.parse.question.kinds import BY_KEY
from solver.registry import SHAPES

runner = CliRunner()
ASKED = "and the direction of the reflected ray."
CYLINDER = "A = (0, 0, 0), u = (0, 1, 0), r² = 4"


def read_as(question: str) -> str:
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 0, result.output
    return result.stdout.splitlines()[0]


@pytest.mark.parametrize(
    ("question", "line"),
    [
        (
            "Reflect the ray (-5,1,0)+t(1,0,0) off the cylinder x² + z² = 4.",
            "Read as: a ray and a mirror cylinder: P = (−5, 1, 0) + t(1, 0, 0) and "
            f"{CYLINDER}; asked where the ray first hits the cylinder, {ASKED}",
        ),
        (
            "Find the reflected direction when the ray (-5,1,0)+t(1,0,0) hits the mirror "
            "cylinder x² + z² = 4.",
            "Read as: a ray and a mirror cylinder: P = (−5, 1, 0) + t(1, 0, 0) and "
            f"{CYLINDER}; asked where the ray first hits the cylinder, {ASKED}",
        ),
        (
            "A ray (-5,1,0)+t(1,0,0) bounces off the shiny cylinder x² + z² = 4. Find where it "
            "hits and the reflected direction.",
            "Read as: a ray and a mirror cylinder: P = (−5, 1, 0) + t(1, 0, 0) and "
            f"{CYLINDER}; asked where the ray first hits the cylinder, {ASKED}",
        ),
        (
            "Reflect the ray (0.5, 0.5, 5) + t(0, 0, -1) off the box [0,1]^3.",
            "Read as: a ray and a mirror box: P = (1/2, 1/2, 5) + t(0, 0, −1) and 0 ≤ x ≤ 1, "
            f"0 ≤ y ≤ 1, 0 ≤ z ≤ 1; asked where the ray first hits the box, {ASKED}",
        ),
        (
            "Reflect the ray (1/4, 1/4, 5) + t(0, 0, -1) off the mirror triangle with corners "
            "(0,0,0), (1,0,0), (0,1,0).",
            "Read as: a ray and a mirror triangle: P = (1/4, 1/4, 5) + t(0, 0, −1) and (0, 0, 0), "
            f"(1, 0, 0), (0, 1, 0); asked where the ray hits the triangle, {ASKED}",
        ),
    ],
)
def test_a_reflection_off_a_shape_is_read_as_that_reflection(question, line):
    assert read_as(question) == line


@pytest.mark.parametrize(
    ("question", "point", "reflected"),
    [
        (
            "Reflect the ray (-5,1,0)+t(1,0,0) off the cylinder x² + z² = 4.",
            Vec3(-2, 1, 0),
            Vec3(-1, 0, 0),
        ),
        (
            "Reflect the ray (0.5, 0.5, 5) + t(0, 0, -1) off the box [0,1]^3.",
            Vec3(sp.Rational(1, 2), sp.Rational(1, 2), 1),
            Vec3(0, 0, 1),
        ),
        (
            "Reflect the ray (1/4, 1/4, 5) + t(0, 0, -1) off the mirror triangle with corners "
            "(0,0,0), (1,0,0), (0,1,0).",
            Vec3(sp.Rational(1, 4), sp.Rational(1, 4), 0),
            Vec3(0, 0, 1),
        ),
    ],
)
def test_the_reflection_hits_and_reflects_where_the_reflect_command_says(
    question, point, reflected
):
    reading = read_question(question)
    result = solve_text(reading.kind, **reading.inputs).result
    assert (result.hit.point, result.reflected) == (point, reflected)


def test_every_registry_shape_but_the_mirror_plane_has_a_reflection_kind():
    assert {f"reflect-{name}" for name in SHAPES} - set(BY_KEY) == {"reflect-plane"}
    assert BY_KEY["reflect-ray"].roles == ("ray", "plane:mirror")


def test_a_reflection_with_two_objects_is_refused_not_chosen():
    result = runner.invoke(
        app,
        ["solve", "Reflect the ray (0.5,0.5,5)+t(0,0,-1) off the box [0,1]^3 or the mirror y = 3."],
    )
    assert result.exit_code == 2
    assert result.stderr == (
        "raysolve: error: found a ray and more than one object for it, a box ([0,1]^3) and a "
        "plane (y = 3): ask about one at a time\n"
    )


def test_an_intersection_with_a_cylinder_still_asks_only_where():
    line = read_as("Where does the ray (-5,1,0)+t(1,0,0) meet the cylinder x² + z² = 4?")
    assert line.startswith("Read as: a ray and a cylinder: ")
