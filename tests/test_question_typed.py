"""What pasted text carries, typed into the ordinary commands: X, Y, Z in capitals are read as
x, y, z; a spaced decimal dot (16 · 5) is refused with exactly what to type."""

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.errors import ParseError
from solver.parse import parse_box, parse_number, parse_plane, parse_ray, parse_sphere

runner = CliRunner()


@pytest.mark.parametrize(
    ("parse", "capitals", "lower"),
    [
        (parse_ray, "X = 1 + t, Y = 0, Z = -2t", "x = 1 + t, y = 0, z = -2t"),
        (parse_ray, "X = 1 + t Y = 0 Z = −2t", "x = 1 + t, y = 0, z = -2t"),
        (parse_plane, "X + 2Y − Z − 3 = 0", "x + 2y - z - 3 = 0"),
        (parse_plane, "Z = 0", "z = 0"),
        (parse_sphere, "X² + Y² + Z² = 16·5", "x^2 + y^2 + z^2 = 16.5"),
        (parse_sphere, "(X - 1)^2 + Y^2 + Z^2 = 9", "(x - 1)^2 + y^2 + z^2 = 9"),
        (parse_box, "X = 0, X = 5, Y = 0, Y = 4, Z = 0, Z = -2", "x=0, x=5, y=0, y=4, z=0, z=-2"),
        (parse_box, "0 ≤ X ≤ 5, 0 ≤ Y ≤ 4, −2 ≤ Z ≤ 0", "x=0, x=5, y=0, y=4, z=0, z=-2"),
    ],
)
def test_capital_axes_are_read_as_x_y_z(parse, capitals, lower):
    assert parse(capitals) == parse(lower)


def test_a_capital_axis_where_none_may_stand_is_named_as_typed():
    with pytest.raises(ParseError) as info:
        parse_ray("P = (X, 0, 0) + t(1, 0, 0)")
    assert info.value.message == "the ray's x-coordinate contains x: it may only contain t"
    from solver.parse import parse_vector

    with pytest.raises(ParseError) as info:
        parse_vector("(X, 0, 0)")
    assert info.value.message == "'X' is not allowed in a vector"


def test_the_plane_command_reads_capitals():
    capitals = runner.invoke(
        app, ["plane", "--ray", "X = 1 + t, Y = 0, Z = -2t", "--plane", "Z = 1"]
    )
    lower = runner.invoke(app, ["plane", "--ray", "x = 1 + t, y = 0, z = -2t", "--plane", "z = 1"])
    assert capitals.exit_code == lower.exit_code == 0
    assert capitals.stdout == lower.stdout


def test_one_spaced_dot_says_what_to_type():
    result = runner.invoke(
        app, ["sphere", "--ray", "(0, 0, -3) + t(1, 1, 2)", "--sphere", "x^2 + y^2 + z^2 = 16 · 5"]
    )
    assert result.exit_code == 2
    assert result.stderr.splitlines()[0] == (
        "raysolve: error: --sphere: '16 · 5' is ambiguous: a decimal or a product? at column 22; "
        "write 16.5 (or 16·5 with no spaces) for a decimal, or 16 × 5 for a product"
    )


def test_several_spaced_dots_get_the_whole_input_to_type():
    result = runner.invoke(
        app,
        [
            "box",
            "--ray",
            "(9, 0, 0) + t·(−1, 0 · 5, −0 · 5)",
            "--box",
            "x=0, x=5, y=0, y=4, z=0, z=-2",
        ],
    )
    assert result.exit_code == 2
    assert result.stderr.splitlines()[0] == (
        "raysolve: error: --ray: '0 · 5' is ambiguous: a decimal or a product? at column 22; "
        "write 0.5 (or 0·5 with no spaces) for a decimal, or 0 × 5 for a product; with decimals "
        "throughout, type (9, 0, 0) + t·(−1, 0.5, −0.5)"
    )
    typed = runner.invoke(
        app,
        ["box", "--ray", "(9, 0, 0) + t·(−1, 0.5, −0.5)", "--box", "x=0, x=5, y=0, y=4, z=0, z=-2"],
    )
    assert typed.exit_code == 0  # what it says to type is read


@pytest.mark.parametrize("text", ["1 · 2 · 3", "0 · 5 · 5"])
def test_no_whole_input_is_offered_when_it_would_not_read(text):
    with pytest.raises(ParseError) as info:
        parse_number(text)
    assert "throughout" not in info.value.hint
