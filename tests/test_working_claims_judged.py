"""Claims in words judged as the answer checker judges them: a cross claimed at a touch, a
touch claimed where the ray goes through, a claim about a named t, and a miss said last."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from solver.check.working import check_exercise_working
from solver.cli.app import app

TANGENT = "t^2 - 6t + 9 = 0\nt = 3\nP(3) = (0, 2, 1)\n"
CROSS_WHY = (
    "The ray only touches the sphere, at (0, 2, 1) (t = 3): it does not go through it, so "
    "there is no second point."
)


@pytest.mark.parametrize(
    "said",
    [
        "the ray crosses the sphere at (0, 2, 1)",
        "the ray passes through the sphere at (0, 2, 1)",
        "the ray does not just touch the sphere at (0, 2, 1)",
    ],
)
def test_a_cross_claimed_at_a_touch_is_wrong_and_its_answer_is_marked_as_check_marks_it(said):
    check = check_exercise_working("sphere-exercise-iii", TANGENT + said + "\n")
    line = check.lines[3]
    assert (line.verdict, line.why(), line.mistakes) == ("wrong", CROSS_WHY, ["cross-claimed"])
    assert check.answer is not None
    assert (check.answer.correct, str(check.answer.score)) == (False, "1/2")
    assert "cross-claimed" in check.answer.codes


def test_a_touch_at_a_touch_follows_and_is_right():
    check = check_exercise_working(
        "sphere-exercise-iii", TANGENT + "the ray touches the sphere at (0, 2, 1)\n"
    )
    assert [c.verdict for c in check.lines] == ["follows"] * 4
    assert check.answer is not None and check.answer.correct


def test_passes_through_is_a_cross_claim_in_an_answer_too():
    result = CliRunner().invoke(
        app,
        [
            "check",
            "sphere-exercise-iii",
            "the ray passes through the sphere at (0, 2, 1)",
            "--plain",
        ],
    )
    assert result.exit_code == 1
    assert result.output.startswith("Partly right (1/2 of the marks).")


def test_a_touch_claimed_where_the_ray_goes_through_says_that_not_the_point():
    text = "2t^2 - 6t + 4 = 0\nt = 1 or t = 2\nthe ray just touches the sphere at (-2, 1, 0)\n"
    check = check_exercise_working("sphere-example", text)
    line = check.lines[2]
    assert (line.verdict, line.mistakes) == ("wrong", ["touch-claimed"])
    assert line.why() == (
        "The ray does not just touch: it meets the sphere at (−2, 1, 0) and (−1, 2, 0)."
    )
    assert check.answer is not None and "touch-claimed" in check.answer.codes


ROOTS = "6t^2 - 12t - 7.5 = 0\nt = 2.5 or t = -0.5\nP(2.5) = (2.5, 2.5, 2)\n"


@pytest.mark.parametrize(
    "said",
    [
        "t = -0.5 is behind the start",
        "t = -0.5 < 0 so that point is behind the start",
        "P(-0.5) is behind the start of the ray",
        "P(-0.5) is behind the start",
        "the root t = -0.5 is behind the start, so the ray starts inside the sphere",
    ],
)
def test_a_claim_about_a_named_t_is_about_that_t(said):
    check = check_exercise_working(
        "sphere-exercise-i", ROOTS + said + "\nso the first hit is (2.5, 2.5, 2)\n"
    )
    assert [c.verdict for c in check.lines] == ["follows"] * 5
    assert check.answer is not None and check.answer.correct


@pytest.mark.parametrize("said", ["t = 2.5 is behind the start", "P(2.5) is behind the start"])
def test_a_named_t_ahead_said_to_be_behind_is_wrong_about_that_t(said):
    check = check_exercise_working("sphere-exercise-i", ROOTS + said + "\n")
    line = check.lines[3]
    assert (line.verdict, line.mistakes) == ("wrong", ["not-behind"])
    assert line.why() == "t = 5/2 is not behind the start: t ≥ 0, so P(5/2) is on the ray itself."


def test_every_root_said_behind_is_still_about_every_root():
    check = check_exercise_working("sphere-exercise-i", ROOTS + "both roots are behind the start\n")
    assert check.lines[3].why() == "Not every root is behind the start: t = 5/2 ≥ 0."


def test_a_miss_said_last_is_the_answer_of_a_plane_working():
    text = (
        "x = 2 + t, y = 0, z = 0\n2 + t = 0\nt = -2\n"
        "t < 0 so the intersection is behind the start and the ray does not hit the plane\n"
    )
    args = ["plane", "--ray", "(2, 0, 0) + t(1, 0, 0)", "--plane", "x = 0"]
    result = CliRunner().invoke(app, [*args, "--working", "-", "--plain"], input=text)
    out = " ".join(result.output.split())
    assert result.exit_code == 0
    assert "Every line follows, and the answer is right. Right: no intersection." in out
    assert "Write the point" not in out
