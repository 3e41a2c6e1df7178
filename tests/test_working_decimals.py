"""Expressions of decimals are judged to the digits written (D1), and "Follows from your line N"
names the slip a value follows from, only where there is one (D15)."""

from __future__ import annotations

import subprocess
import sys

from solver import api
from solver.check.working import check_exercise_working, check_working

MIRROR = api.solve_text("reflect", direction="(1, 1, 2)", mirror="y = 4")
BOX = api.solve_text(
    "reflect", ray="(8, 2, 1) + t(-1, 0.5, 0)", box="x=0, x=5, y=0, y=10, z=0, z=3"
)
TRIANGLE = api.solve_text(
    "triangle", ray="(2, -1, 2) + t(-1, 0, -1)", triangle="(1, 0, 0), (0, 2, 0), (0, 0, 3)"
)


def _verdicts(check) -> list[str]:
    return [c.verdict for c in check.lines]


def test_a_reflection_in_three_figures_follows_and_exits_0():
    text = "n = (0, 1, 0)\nL = (-0.408, -0.408, -0.816)\nn.L = -0.408\nR = 2(n.L)n - L\n"
    text += "R = (0, -0.816, 0) - (-0.408, -0.408, -0.816)\nR = (0.408, -0.408, 0.816)\n"
    run = subprocess.run(
        [sys.executable, "-m", "solver", "reflect", "--direction", "(1, 1, 2)", "--mirror", "y = 4"]
        + ["--working", "-", "--plain"],
        input=text,
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stdout
    assert "Every line follows, and the answer is right." in run.stdout


def test_a_unit_vector_to_four_figures_stays_one_inside_r():
    text = "n = (0, 1, 0)\nL = (-0.4082, -0.4082, -0.8165)\nn.L = -0.4082\n"
    text += "R = (0, -0.8165, 0) - (-0.4082, -0.4082, -0.8165)\nR = (0.4082, -0.4082, 0.8165)\n"
    check = check_working(MIRROR, text)
    assert _verdicts(check) == ["follows"] * 5
    assert check.exit_code == 0


def test_the_reflect_exercise_in_decimals_follows():
    text = "n = (2, 0, -1)/sqrt(5) = (0.894, 0, -0.447)\nL = -v = (-0.5, 0.707, -0.5)\n"
    text += "n.L = -0.447 + 0 + 0.2236 = -0.2236\nR = 2(n.L)n - L\n"
    text += "R = -0.4472(0.894, 0, -0.447) - (-0.5, 0.707, -0.5)\n"
    text += "R = (-0.4, 0, 0.2) - (-0.5, 0.707, -0.5)\nR = (0.1, -0.707, 0.7)\n"
    check = check_exercise_working("reflect-exercise", text)
    assert _verdicts(check) == ["follows"] * 7
    assert check.exit_code == 0


def test_a_box_mirror_in_decimals_follows():
    text = "P(3) = (5, 3.5, 1)\nn = (1, 0, 0)\nL = (1, -0.5, 0)/sqrt(1.25) = (0.894, -0.447, 0)\n"
    text += "n.L = 0.894\nR = 2(0.894)(1, 0, 0) - (0.894, -0.447, 0)\nR = (0.894, 0.447, 0)\n"
    check = check_working(BOX, text)
    assert _verdicts(check) == ["follows"] * 6
    assert check.exit_code == 0


def test_an_expression_of_decimals_that_is_off_is_still_wrong():
    base = "P(3) = (5, 3.5, 1)\nn = (1, 0, 0)\nL = (0.894, -0.447, 0)\nn.L = 0.894\n"
    check = check_working(BOX, base + "R = 2(0.894)(1, 0, 0) + (0.894, -0.447, 0)\n")
    assert _verdicts(check) == ["follows"] * 4 + ["wrong"]
    assert check.lines[4].findings[0].key == "R-n-dot-l"
    assert check.exit_code == 1
    shown = "R = 2(0.894)(1, 0, 0) - (0.894, -0.447, 0) = (0.894, 0.448, 0)\n"
    check = check_working(BOX, base + shown)
    assert _verdicts(check) == ["follows"] * 4 + ["wrong"]
    assert check.lines[4].why() == (
        "0.448 is wrong in its last digit: 1/√5 ≈ 0.4472 is 0.447 to the same digit. Round once, "
        "at the end, from the exact value (or from one with more digits)."
    )


def test_r_from_values_rounded_early_is_wrong_where_its_value_is_shown():
    """(0.11, −0.71, 0.70) is off R = (0.1, −1/√2, 0.7) to two places: the expression it is
    worked out from is marked; the same expression with no value after it is within its
    digits, and the R written on the next line is the one off."""
    start = "n = (2, 0, -1)/√5 = (0.89, 0, -0.45)\nL = -v = (-0.5, 0.71, -0.5)\n"
    start += "n·L = 0.89(-0.5) + (-0.45)(-0.5) = -0.22\n"
    expr = "2(-0.22)(0.89, 0, -0.45) - (-0.5, 0.71, -0.5)"
    check = check_exercise_working(
        "reflect-exercise", start + f"R = {expr} = (0.11, -0.71, 0.70)\n"
    )
    assert _verdicts(check) == ["follows"] * 3 + ["wrong"]
    assert check.lines[3].why() == (
        f"{expr} is worked out from a value rounded on line 3; it should be (1/10, −1/√2, 7/10)."
        " Keep exact values (or more digits) until the end, and round once."
    )
    check = check_exercise_working(
        "reflect-exercise", start + f"R = {expr}\nR = (0.11, -0.71, 0.70)\n"
    )
    assert _verdicts(check) == ["follows"] * 4 + ["wrong"]
    assert check.lines[4].findings[0].key == "rounded-early"


def test_the_follow_note_names_the_wrong_line_after_a_right_t():
    text = "n = (6, 3, 2)\nt = 7/8\nP(7/8) = (9/8, -1, 9/8)\nAB = 147/8 >= 0\nBC = 441/8 >= 0\n"
    text += "CA = 49/2 >= 0\nso the ray hits the triangle at (9/8, -1, 9/8)\n"
    check = check_working(TRIANGLE, text)
    assert _verdicts(check) == ["follows"] * 5 + ["wrong", "follows"]
    assert (
        check.lines[6].why() == "Follows from your line 6 (judged on your own values from there)."
    )


def test_no_follow_note_when_nothing_is_wrong():
    text = "n = (6, 3, 2)\nn.v = -8\nt = 0.875\nP = (1.125, -1, 1.125)\n"
    text += "y = -1 < 0 so P is outside the triangle, no intersection\n"
    check = check_working(TRIANGLE, text)
    assert _verdicts(check) == ["follows"] * 5
    assert not any("Follows from your line" in c.why() for c in check.lines)
    assert check.exit_code == 0
