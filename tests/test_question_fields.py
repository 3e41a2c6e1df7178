"""One reader for every field: a vulgar fraction (½, ⅔ …) is its exact fraction in an option
field as in a question; beside a number (2½, 2 ½, ½2) it is refused in both, exit 2."""

from __future__ import annotations

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.cli.app import app
from solver.core.vector import Vec3
from solver.errors import ParseError
from solver.parse import parse_plane, parse_ray

runner = CliRunner()
RAY = "(1,0,0)+t(1,0,-2)"
BESIDE = (
    "'½' is a single fraction character (= 0.5) at column {col}; a number beside it could be "
    "added to it or multiplied by it: type it as 1/2 with the + or * you mean"
)


@pytest.mark.parametrize(
    ("plane", "rhs"),
    [("z = ½", sp.Rational(1, 2)), ("z = −¾", sp.Rational(-3, 4)), ("z = ⅒", sp.Rational(1, 10))],
)
def test_an_option_field_reads_a_vulgar_fraction(plane, rhs):
    read = parse_plane(plane)
    assert read.normal == Vec3(0, 0, 1)
    assert read.rhs == rhs


def test_a_ray_field_reads_a_vulgar_fraction():
    assert parse_ray("(1, 0, 0) + t(⅔, 0, ½)").direction == Vec3(
        sp.Rational(2, 3), 0, sp.Rational(1, 2)
    )


def test_the_plane_command_reads_a_vulgar_fraction():
    result = runner.invoke(app, ["plane", "--ray", RAY, "--plane", "z = ½", "--plain"])
    assert result.exit_code == 0
    assert result.output.splitlines()[0] == (
        "Where does the ray P = (1, 0, 0) + t(1, 0, -2) meet the plane z = 1/2?"
    )


@pytest.mark.parametrize(("plane", "col"), [("z = 2½", 6), ("z = 2 ½", 7), ("z = ½2", 5)])
def test_a_vulgar_fraction_beside_a_number_is_refused_in_a_field(plane, col):
    with pytest.raises(ParseError) as refused:
        parse_plane(plane)
    assert str(refused.value).splitlines()[0] == BESIDE.format(col=col)
    result = runner.invoke(app, ["plane", "--ray", RAY, "--plane", plane])
    assert result.exit_code == 2
    assert f"--plane: {BESIDE.format(col=col)}" in result.output
