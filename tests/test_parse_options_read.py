"""An option's value is read by the question reader too: the texts a question names an object
by are the texts its option takes (one reader, not two languages); what neither reads keeps the
option parser's own message."""

import pytest
from typer.testing import CliRunner

from solver.api import InputError, read
from solver.cli.app import app
from solver.core.shapes import Plane, Sphere
from solver.core.vector import Vec3

runner = CliRunner()


@pytest.mark.parametrize(
    "text",
    [
        "through (0,0,-4) with normal (0,0,1)",
        "with normal (0, 0, 1) through (0, 0, -4)",
        "the plane through (0,0,-4) with normal (0,0,1)",
        "passing through the point (0, 0, -4) perpendicular to (0, 0, 1)",
    ],
)
def test_a_plane_in_words_is_the_plane_a_question_reads(text):
    plane = read("plane", text)
    assert plane == Plane.through(Vec3(0, 0, -4), Vec3(0, 0, 1))
    assert read("mirror", text) == plane


def test_a_plane_named_with_its_noun_is_its_equation():
    assert read("plane", "the plane x + 2y - z - 3 = 0") == read("plane", "x + 2y - z - 3 = 0")


@pytest.mark.parametrize("text", ["P(0,3,4)", "P = (0, 3, 4)", "the point (0,3,4)", "at (0, 3, 4)"])
def test_a_point_is_read_labelled_worded_or_without_brackets(text):
    assert read("point", text) == Vec3(0, 3, 4)


@pytest.mark.parametrize(
    ("field", "text", "value"),
    [
        ("normal", "n = (0, 0, 1)", Vec3(0, 0, 1)),
        ("direction", "v = (1, 0, -2)", Vec3(1, 0, -2)),
        ("direction", "along (1, 0, -2)", Vec3(1, 0, -2)),
    ],
)
def test_a_vector_option_reads_as_the_question_does(field, text, value):
    assert read(field, text) == value


def test_a_sphere_in_words_is_the_sphere_a_question_reads():
    assert read("sphere", "of radius 5 centred at the origin") == Sphere(Vec3(0, 0, 0), 25)
    assert read("sphere", "centred at (1, 2, 0) with radius 3") == Sphere(Vec3(1, 2, 0), 9)


def test_a_ray_in_words_is_the_ray_a_question_reads():
    ray = read("ray", "from (1, 0, 0) in the direction (1, 0, -2)")
    assert (ray.origin, ray.direction) == (Vec3(1, 0, 0), Vec3(1, 0, -2))


@pytest.mark.parametrize(
    ("field", "text", "message"),
    [
        ("point", "0, 3", "--point: a vector needs brackets around its components"),
        ("point", "banana", "--point: unknown name 'banana'"),
        ("plane", "through (0,0,-4)", "--plane: the plane has no normal at column 17"),
        ("plane", "through (0,0,-4) with normal (0,0,1) and (1, 1, 1)", "--plane: unknown"),
        ("point", "(0,3,4) and (1,2,3)", "--point: "),
        ("point", "0, 3, 4", "--point: a vector needs brackets around its components at column 1"),
        ("point", "P(0,3,4)'", "--point: unexpected quote ' at column 9"),
        ("plane", "the plane z = 1,", "--plane: unknown name 'the' at column 1"),
        ("plane", "the plane z = 1\x07", "--plane: a control character (U+0007) at column 16"),
    ],
)
def test_what_no_reader_reads_keeps_the_option_parsers_message(field, text, message):
    with pytest.raises(InputError) as err:
        read(field, text)
    assert str(err.value).startswith(message)


def test_the_commands_solve_the_plane_and_the_point_a_question_gives():
    plane = runner.invoke(
        app,
        ["plane", "--ray", "(0,0,1)+t(0,0,-1)", "--plane", "through (0,0,-4) with normal (0,0,1)"],
    )
    assert plane.exit_code == 0, plane.output
    assert "    P(5) = (0, 0, −4)" in plane.stdout.splitlines()
    for point in ("P(0,3,4)", "the point (0, 3, 4)"):
        normal = runner.invoke(
            app, ["normal", "--sphere", "x^2+y^2+z^2=25", "--point", point, "--json"]
        )
        assert normal.exit_code == 0, normal.output
        assert '"normal": [\n    "0",\n    "3",\n    "4"\n  ]' in normal.stdout


def test_maths_the_question_reader_would_clean_is_not_read_silently():
    with pytest.raises(InputError) as err:
        read("sphere", "of radius 16 · 5 centred at the origin")
    assert str(err.value).startswith("--sphere: '16 · 5' is ambiguous: a decimal or a product?")


def test_a_look_alike_letter_in_an_option_is_refused_not_dropped():
    with pytest.raises(InputError) as err:
        read("plane", "х + 2y - z = 3")
    assert str(err.value) == (
        "--plane: 'х' is not 'x': 'х' is the cyrillic small letter ha, U+0445, which only looks "
        "like 'x' at column 1; retype it as x on an ordinary keyboard"
    )


@pytest.mark.parametrize(
    "text",
    [
        "(1,1,1)·P = 6",
        "(1, 1, 1) · P = 6",
        "(1,1,1)·(x,y,z) = 6",
        "(x, y, z)·(1, 1, 1) = 6",
        "P·(1,1,1) = 6",
        "n·P = 6, n = (1,1,1)",
        "n·P = 6 with n = (1, 1, 1)",
        "n = (1,1,1) and n·P = 6",
    ],
)
def test_a_plane_written_n_dot_p_equals_d_is_read(text):
    assert read("plane", text) == Plane(Vec3(1, 1, 1), 0, 6)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("(1,1,x)·P = 6", "--plane: 'x' is not allowed in a vector at column 6"),
        ("(1,1)·P = 6", "--plane: a vector has 3 components (x, y, z), but this one has 2"),
        ("(1,1,1)·P = y", "--plane: 'y' is not allowed in a number at column 13"),
        ("n·P = 6", "--plane: a plane needs a point as well as its normal n at column 1"),
        ("(0,0,0)·P = 6", "--plane: the plane's normal is the zero vector"),
    ],
)
def test_an_n_dot_p_plane_that_is_not_one_says_what_is_wrong(text, message):
    with pytest.raises(InputError) as err:
        read("plane", text)
    assert str(err.value).startswith(message)
