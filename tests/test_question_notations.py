"""The notes' own notations in a question: the ray P = P₀ + t·v with P₀ and v given beside it
(W2), the coordinate planes by name (W5), a box as ranges (W6) and a plane as n·P = d (W4)."""

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

runner = CliRunner()


def solved(args: list[str]) -> list[str]:
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    return result.stdout.splitlines()


def refused(question: str) -> str:
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 2, result.output
    assert result.stdout == ""
    return result.stderr.splitlines()[0]


PLANE_Z4 = (
    "Read as: a ray and a plane: P = (1, 0, 0) + t(1, 0, −2) and z = −4; asked where the ray "
    "meets the plane (the working says which side it hits, too)."
)


@pytest.mark.parametrize(
    "question",
    [
        "Where does the ray P = P₀ + t·v with P₀ = (1,0,0) and v = (1,0,−2) meet the plane z = -4?",
        "Where does the ray P = P_0 + t v, P_0 = (1,0,0), v = (1,0,-2) meet the plane z = -4?",
        "Where does the ray P = P_{0} + tv with v = (1,0,-2) and P_0 = (1,0,0) meet the plane "
        "z = -4?",
        r"Where does the ray $\vec{P} = \vec{P_0} + t\vec{v}$ with $\vec{P_0} = (1,0,0)$ and "
        r"$\vec{v} = (1,0,-2)$ meet the plane $z = -4$?",
        "Let P₀ = (1,0,0) and v = (1,0,-2). Where does the ray P = P₀ + tv meet the plane z = -4?",
        "Where does the ray P = P_0 + tv meet the plane z = -4? Here v = (1,0,-2), P_0 = (1,0,0).",
    ],
)
def test_the_ray_p0_plus_tv_is_read_with_its_p0_and_v_given_apart(question):
    lines = solved(["solve", question])
    assert lines[0] == PLANE_Z4
    assert "    P(2) = (3, 0, −4)" in lines


YZ = (
    "Read as: a ray and a plane: P = (3, 2, 1) + t(−1, −1, −1) and x = 0; asked where the ray "
    "meets the plane (the working says which side it hits, too)."
)


@pytest.mark.parametrize(
    ("name", "plane", "point"),
    [
        ("the yz-plane", "x = 0", "    P(3) = (0, −1, −2)"),
        ("the y-z plane", "x = 0", "    P(3) = (0, −1, −2)"),
        ("the xy-plane", "z = 0", "    P(1) = (2, 1, 0)"),
        ("the XY plane", "z = 0", "    P(1) = (2, 1, 0)"),
        ("xy-plane", "z = 0", "    P(1) = (2, 1, 0)"),
        ("the xz-plane", "y = 0", "    P(2) = (1, 0, −1)"),
        ("the zx plane", "y = 0", "    P(2) = (1, 0, −1)"),
    ],
)
def test_a_coordinate_plane_by_name_is_its_equation(name, plane, point):
    lines = solved(["solve", f"Find where the ray (3, 2, 1) + t(-1, -1, -1) meets {name}."])
    assert lines[0] == YZ.replace("x = 0", plane)
    assert point in lines


def test_a_coordinate_plane_is_a_mirror_in_a_question_and_as_an_option():
    lines = solved(
        ["solve", "Light travelling along (1,-1,0) hits the xz-plane mirror. Reflected direction?"]
    )
    assert lines[0] == (
        "Read as: light off a mirror plane: light travelling along v = (1, −1, 0) and the "
        "mirror y = 0; asked the direction of the reflected ray."
    )
    assert "    R = (1/√2, 1/√2, 0)   ≈ (0.7071, 0.7071, 0)" in lines
    option = solved(["reflect", "--direction", "(1,-1,0)", "--mirror", "the xz-plane"])
    assert "    R = (1/√2, 1/√2, 0)   ≈ (0.7071, 0.7071, 0)" in option
    plane = solved(["plane", "--ray", "(3,0,0)+t(-1,0,0)", "--plane", "yz-plane"])
    assert "    P(3) = (0, 0, 0)" in plane


@pytest.mark.parametrize(
    ("question", "message"),
    [
        (
            "Where does the ray (1, 0, 5) + t(1, 0, -2) meet the xx-plane?",
            "raysolve: error: found a ray ((1, 0, 5) + t(1, 0, -2)) but no plane, box or sphere",
        ),
        (
            "The ray (1,0,0)+t(1,1,0) lies in the xy-plane. Where does it meet the sphere "
            "x^2+y^2+z^2=4?",
            "raysolve: error: found a ray and more than one object for it, a sphere "
            "(x^2+y^2+z^2=4) and a plane (z = 0): ask about one at a time",
        ),
    ],
)
def test_a_coordinate_plane_that_is_not_the_one_asked_about_is_not_guessed(question, message):
    assert refused(question) == message


@pytest.mark.parametrize(
    ("question", "message"),
    [
        (
            "Where does the ray (1,0,0)+t(1,0,-2) meet the plane х + 2y - z = 3?",
            "raysolve: error: cannot read 'х + 2y - z = 3': 'х' is not the character 'x': it is "
            "the cyrillic small letter ha, U+0445; type the ordinary x",
        ),
        (
            "Where does the ray (1,0,0)+t(1,0,-2) meet the plane q + 2y - z = 3?",
            "raysolve: error: cannot read 'q + 2y - z = 3': unexpected character 'q'; use digits, "
            "x, y, z, t, + − × / ^ √ and brackets",
        ),
    ],
)
def test_a_letter_glued_to_a_plane_is_refused_not_dropped(question, message):
    assert refused(question) == message


BOX = (
    "Read as: a ray and a box: P = (1, 1, 5) + t(0, 0, −1) and 0 ≤ x ≤ 2, 0 ≤ y ≤ 3, "
    "0 ≤ z ≤ 4; asked whether the ray meets the box, and where it enters and leaves."
)
RANGES = [
    "0 ≤ x ≤ 2, 0 ≤ y ≤ 3 and 0 ≤ z ≤ 4",
    "0 ≤ x ≤ 2 and 0 ≤ y ≤ 3 and 0 ≤ z ≤ 4",
    "0 <= x <= 2, 0 <= y <= 3, 0 <= z <= 4",
    "0 <= x <= 2, 0 <= y <= 3 and 0 <= z <= 4",
    "x in [0,2], y in [0,3], z in [0,4]",
    "x in [0, 2], y in [0, 3] and z in [0, 4]",
    "x∈[0,2], y∈[0,3], z∈[0,4]",
    "x ∈ [0,2], y ∈ [0,3] and z ∈ [0,4]",
    "0 ≤ x ≤ 2, y ∈ [0, 3], z in [0, 4]",
    "[0,2]×[0,3]×[0,4]",
    "x from 0 to 2, y from 0 to 3, z from 0 to 4",
    "x between 0 and 2, y between 0 and 3 and z between 0 and 4",
]


@pytest.mark.parametrize("box", RANGES + [r"$x \in [0,2]$, $y \in [0,3]$ and $z \in [0,4]$"])
def test_a_box_as_ranges_is_read_in_a_question(box):
    lines = solved(["solve", f"Does the ray (1, 1, 5) + t(0, 0, -1) hit the box {box}?"])
    assert lines[0] == BOX
    at = lines.index("The line enters the box through z = 4 at")
    assert lines[at + 1 : at + 5] == [
        "    P(1) = (1, 1, 4)",
        "",
        "and leaves it through z = 0 at",
        "    P(5) = (1, 1, 0)",
    ]


@pytest.mark.parametrize("box", RANGES)
def test_a_box_as_ranges_is_read_as_an_option(box):
    lines = solved(["box", "--ray", "(1, 1, 5) + t(0, 0, -1)", "--box", box])
    assert "    P(1) = (1, 1, 4)" in lines
    assert "    P(5) = (1, 1, 0)" in lines


@pytest.mark.parametrize(
    ("box", "message"),
    [
        (
            "x ∈ (0,2), y ∈ [0,3], z ∈ [0,4]",
            "raysolve: error: --box: expected a closed interval such as x ∈ [0, 5] but found '(' "
            "at column 5; write each pair of faces as x ∈ [a, b] or a ≤ x ≤ b",
        ),
        (
            "x ∈ [0,2], y ∈ [0,3]",
            "raysolve: error: --box: the box has no z-faces: it needs z = a and z = b at column "
            "21; write a box as its six planes x = 0, x = 5, y = 0, y = 4, z = 0, z = -2, as "
            "ranges 0 ≤ x ≤ 5, 0 ≤ y ≤ 4, -2 ≤ z ≤ 0, or as corners (0, 0, -2) to (5, 4, 0)",
        ),
        (
            "x ∈ [0], y ∈ [0,3], z ∈ [0,4]",
            "raysolve: error: --box: expected ',' between the bounds, as in x ∈ [0, 5] at "
            "column 7; write each pair of faces as x ∈ [a, b] or a ≤ x ≤ b",
        ),
    ],
)
def test_a_range_that_is_not_a_closed_interval_is_refused(box, message):
    result = runner.invoke(app, ["box", "--ray", "(1, 1, 5) + t(0, 0, -1)", "--box", box])
    assert result.exit_code == 2
    assert result.stderr.splitlines()[0] == message


DOT_PLANE = (
    "Read as: a ray and a plane: P = (1, 1, 1) + t(1, 2, 3) and x + y + z = 6; asked where the "
    "ray meets the plane (the working says which side it hits, too)."
)
ASK = "Where does the ray P = (1, 1, 1) + t(1, 2, 3) meet the plane "


@pytest.mark.parametrize(
    "question",
    [
        ASK + "(1, 1, 1)·P = 6?",
        ASK + "(1,1,1)·(x,y,z) = 6?",
        ASK + "P·(1, 1, 1) = 6?",
        ASK + "n·P = 6 with n = (1, 1, 1)?",
        ASK + "n · P = 6, where n = (1, 1, 1)?",
        "Let n = (1, 1, 1). " + ASK + "n·P = 6?",
    ],
)
def test_a_plane_written_n_dot_p_equals_d_is_read_in_a_question(question):
    lines = solved(["solve", question])
    assert lines[0] == DOT_PLANE
    assert "    P(1/2) = (3/2, 2, 5/2)   ≈ (1.5, 2, 2.5)" in lines


@pytest.mark.parametrize(
    ("question", "message"),
    [
        (
            ASK + "n·P = 6?",
            "raysolve: error: found a ray (P = (1, 1, 1) + t(1, 2, 3)) but no plane, box or sphere",
        ),
        (
            ASK + "n·P = 6 with n = (1, 1, 1) and n = (1, 2, 3)?",
            "raysolve: error: found a ray (P = (1, 1, 1) + t(1, 2, 3)), a normal (n = (1, 1, 1)) "
            "and a normal (n = (1, 2, 3)) but no plane, box or sphere",
        ),
    ],
)
def test_an_n_dot_p_plane_without_one_n_is_refused(question, message):
    assert refused(question) == message
