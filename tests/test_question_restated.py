"""The notes' W6 and W9 forms: a box by each axis's two faces ('x = 0, 2; y = 0, 2; z = 0, 2'),
read in a question (said) and in --box alike; a plane written again ('z + 4 = 0 (i.e. z = -4)'),
read as one plane and said when the two are the same plane, refused when they differ."""

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.cli.app import app
from solver.core.entities import Ray
from solver.core.shapes import Box
from solver.core.vector import Vec3
from solver.errors import RaysolveError
from solver.parse.objects import parse_box
from solver.parse.question import QuestionError, read_question
from solver.render.reading import reading_line

runner = CliRunner()
DOWN = "Where does the ray P = (0, 0, 10) + t(0, 0, −1) meet the plane z + 4 = 0"
W6 = (
    "Does the ray P = (−1, 1, 1) + t(1, 0, 0) meet the box bounded by x = 0, 2; y = 0, 2; z = 0, 2?"
)
FACES = "x = 0, x = 2, y = 0, y = 2, z = 0, z = 2"


def test_a_box_by_each_axis_two_faces_is_read_and_said():
    reading = read_question(W6)
    assert reading.key == "box"
    assert reading.values["box"] == Box(Vec3(0, 0, 0), Vec3(2, 2, 2))
    assert reading.values["ray"] == Ray(Vec3(-1, 1, 1), Vec3(1, 0, 0))
    assert reading.notes == (
        ("paired-faces", {"typed": "x = 0, 2; y = 0, 2; z = 0, 2", "faces": FACES}),
    )
    assert reading_line(reading).endswith(
        f" x = 0, 2; y = 0, 2; z = 0, 2 is read as each axis's two faces: {FACES}."
    )


def test_the_box_option_reads_each_axis_two_faces():
    assert parse_box("z = 1/2, 5; x = 0, 2; y = -1, 3") == Box(
        Vec3(0, -1, sp.Rational(1, 2)), Vec3(2, 3, 5)
    )
    result = runner.invoke(
        app, ["box", "--ray", "(-1,1,1)+t(1,0,0)", "--box", "x = 0, 2; y = 0, 2; z = 0, 2"]
    )
    assert result.exit_code == 0


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("x = 0, 0; y = 0, 2; z = 0, 2", "the box has zero thickness in x: both x-faces are x = 0"),
        (
            "x = 0, 2; x = 0, 2; z = 0, 2",
            "'2' has no '=' sign and no x, y or z, so it is not a box at column 9",
        ),
    ],
)
def test_each_axis_two_faces_that_are_not_a_box_are_refused(text, message):
    with pytest.raises(RaysolveError) as err:
        parse_box(text)
    assert str(err.value).splitlines()[0].startswith(message)


@pytest.mark.parametrize(
    ("again", "shown"),
    [
        ("(i.e. z = -4)", "z = -4"),
        (", that is 2z = -8", "2z = -8"),
        ("(or equivalently -z = 4)", "-z = 4"),
    ],
)
def test_a_plane_written_again_is_one_plane_and_said(again, shown):
    reading = read_question(f"{DOWN} {again}?")
    assert reading.key == "plane"
    assert reading.inputs["plane"] == "z + 4 = 0"
    assert reading.values["plane"].normal == Vec3(0, 0, 1)
    assert reading.values["plane"].constant == 4
    assert reading.values["plane"].rhs == 0
    assert reading.notes == (("restated-plane", {"plane": "z + 4 = 0", "again": shown}),)
    assert reading_line(reading).endswith(
        f" {shown} is the plane z + 4 = 0 written again: one plane, read as z + 4 = 0."
    )


def test_a_plane_written_again_differently_is_refused():
    question = f"{DOWN} (i.e. z = -3)?"
    line = "the plane is given twice and the two disagree: z = -3 is not the plane z + 4 = 0"
    with pytest.raises(QuestionError) as err:
        read_question(question)
    assert str(err.value) == line
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 2
    assert result.output.strip() == f"raysolve: error: {line}"


def test_two_planes_not_restated_are_still_two():
    with pytest.raises(QuestionError) as err:
        read_question(f"{DOWN} or z = 3?")
    assert str(err.value) == (
        "found more than one plane, a plane (z + 4 = 0) and a plane (z = 3): a question can have "
        "only one"
    )
