"""The one front end (solver/parse/front.py) every reader goes through: the notes' LaTeX, angle
brackets, column vectors, ``\\cdot`` as the notes' decimal point; messages point at what was typed;
``reflect --light L`` is the notes' L."""

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.cli.app import app
from solver.core.vector import Vec3
from solver.errors import ParseError
from solver.parse import parse_number, parse_plane, parse_ray, parse_sphere, parse_vector
from solver.parse.front import plain

runner = CliRunner()
R = sp.Rational
S6 = sp.sqrt(6)


@pytest.mark.parametrize(
    ("text", "value"),
    [
        (
            r"\left( \frac{1}{\sqrt{6}}, \frac{-1}{\sqrt{6}}, \frac{2}{\sqrt{6}} \right)",
            Vec3(S6 / 6, -S6 / 6, S6 / 3),
        ),
        (r"$\vec{n} = (1, 2, -1)$", Vec3(1, 2, -1)),
        (r"(-1, 0 \cdot 5, -0 \cdot 5)", Vec3(-1, R(1, 2), R(-1, 2))),
        (r"\begin{pmatrix} 1 \\ -2 \\ \frac12 \end{pmatrix}", Vec3(1, -2, R(1, 2))),
        (r"\begin{bmatrix} 0 \\ 3 \\ 4 \end{bmatrix}", Vec3(0, 3, 4)),
        ("<1, 2, 3>", Vec3(1, 2, 3)),
        ("⟨1, -2, 3/4⟩", Vec3(1, -2, R(3, 4))),
        ("[0, 0·6, 0·8]", Vec3(0, R(3, 5), R(4, 5))),
        (r"\left[ 2, \tfrac{1}{2}, \sqrt{2} \right]", Vec3(2, R(1, 2), sp.sqrt(2))),
        (r"\vec{L} = \frac{(1, 1, 1)}{\sqrt{3}}", Vec3(*[sp.sqrt(3) / 3] * 3)),
    ],
)
def test_latex_and_bracketed_vectors(text, value):
    assert parse_vector(text) == value


@pytest.mark.parametrize(
    ("text", "value"),
    [
        (r"16 \cdot 5", R(33, 2)),
        (r"0 \cdot 25", R(1, 4)),
        (r"4 \cdot 85", R(97, 20)),
        (r"3 \cdot (2)", 6),
        (r"\frac{12}{\sqrt{14} \cdot \sqrt{57}}", 12 / (sp.sqrt(14) * sp.sqrt(57))),
        (r"\dfrac{-2}{\sqrt{6}}", -2 / S6),
        (r"$-\frac{4}{3}$", R(-4, 3)),
    ],
)
def test_latex_numbers(text, value):
    assert parse_number(text) == value


def test_the_notes_rays_planes_and_spheres_in_latex():
    assert parse_ray(r"\vec{P} = (1, 0, 0) + t \cdot (1, 0, -2)") == parse_ray("(1,0,0)+t(1,0,-2)")
    aligned = r"\begin{aligned}x &= 1 + t \\y &= 0 \\z &= -2t\end{aligned}"
    assert parse_ray(aligned) == parse_ray("(1,0,0)+t(1,0,-2)")
    assert parse_sphere(r"$x^{2} + y^{2} + z^{2} = 16 \cdot 5$").r2 == R(33, 2)
    assert parse_plane(r"2x - z = -2") == parse_plane(r"$2x - z = -2$")


def test_the_decimals_are_recorded_as_typed():
    assert plain(r"(-0 \cdot 5, 2 \cdot 5, 2)").decimals == (
        (r"0 \cdot 5", "0.5"),
        (r"2 \cdot 5", "2.5"),
    )
    assert plain(r"t \cdot (1, 1, 2)").decimals == ()


def test_a_message_points_at_the_character_typed():
    with pytest.raises(ParseError) as err:
        parse_vector(r"\left( \frac{1}{2}, \foo, 1 \right)")
    assert err.value.column == r"\left( \frac{1}{2}, \foo, 1 \right)".index(r"\foo")
    assert "'\\'" in err.value.message


def test_a_lone_dollar_is_still_refused():
    with pytest.raises(ParseError, match=r"unexpected character '\$'"):
        parse_number("2 $ 3")


def test_reflect_light_is_the_notes_L():
    light = runner.invoke(
        app, ["reflect", "--light", "(0, 3/5, 4/5)", "--mirror", "y = 0", "--json"]
    )
    travel = runner.invoke(
        app, ["reflect", "--direction", "(0, -3/5, -4/5)", "--mirror", "y = 0", "--json"]
    )
    assert (light.exit_code, travel.exit_code) == (0, 0)
    assert light.stdout == travel.stdout
    both = runner.invoke(
        app, ["reflect", "--light", "(0,1,0)", "--direction", "(0,1,0)", "--mirror", "y = 0"]
    )
    assert both.exit_code == 2
    bad = runner.invoke(app, ["reflect", "--light", "(0, 3/5", "--mirror", "y = 0"])
    assert bad.exit_code == 2
    assert "--light: unbalanced brackets" in bad.output


def test_a_fraction_of_a_vector_is_no_set_of_points():
    """``\\frac{(4, 0, 0)}{4}``'s braces are the fraction's, not a set {(4, 0, 0)}: the answer
    reader and the working reader read the notes' own line (they blanked the braces, and the
    fraction lost its parts: "empty brackets '()'")."""
    from solver.check import check_exercise
    from solver.check.working.api import check_exercise_working

    assert plain(r"\frac{(4, 0, 0)}{4}").text == "(4, 0, 0)/4"
    verdict = check_exercise("normal-example-1", r"$\vec{n} = \frac{(5, 0, 0)}{5}$")
    assert (verdict.score, verdict.codes) == (1, [])
    report = check_exercise_working("normal-example-1", r"$$\vec{n} = \frac{(5, 0, 0)}{5}$$")
    assert [line.verdict for line in report.lines] == ["follows"]
