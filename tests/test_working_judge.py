"""One judge: the number rule of the answer checker in a working's lines, a slip marked once
(a line that says it again follows from it), early rounding found on the line where it first
makes a value wrong, and a sign claim about the roots read as about the roots."""

from __future__ import annotations

import pytest

from solver import api
from solver.check import check_exercise
from solver.check.settings import Course
from solver.check.working import check_exercise_working, check_working

ROUNDING = Course(numbers={"truncation": False})
ABSOLUTE = Course(numbers={"rule": "absolute", "tolerance": 0.05})
OWN = "Follows from your line {} (judged on your own values from there)."
START = "x = 1 + t, y = 0, z = -2t\n(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 2\n"


def _verdicts(check) -> list[str]:
    return [c.verdict for c in check.lines]


@pytest.mark.parametrize(
    ("course", "verdict", "answer"),
    [(Course(), "follows", True), (ROUNDING, "wrong", False)],
)
def test_a_decimal_has_one_verdict_in_a_working_and_in_an_answer(course, verdict, answer):
    text = START + "t = 2/3\nx = 1.66\nP = (1.66, 0, -1.33), behind\n"
    check = check_exercise_working("plane-example", text, course=course)
    assert check.lines[4].verdict == verdict
    assert check.answer.correct is answer
    assert check_exercise("plane-example", "(1.66, 0, -1.33), behind", course=course).correct is (
        answer
    )


def test_a_slip_is_marked_once_and_a_line_saying_it_again_follows():
    text = START + "t = 2/3\nx = 1.66\nP = (1.66, 0, -1.33), behind\n"
    check = check_exercise_working("plane-example", text, course=ROUNDING)
    assert check.first_wrong == 5
    assert check.lines[4].why() == (
        "1.66 cuts 5/3 ≈ 1.667 short: to 2 decimal places it rounds to 1.67."
    )
    assert check.lines[5].verdict == "follows"
    assert (
        check.lines[5].why() == "Follows from your line 5 (judged on your own values from there)."
    )


def test_early_rounding_is_the_first_wrong_line():
    text = START + "t = 0.67\nx = 1 + 0.67 = 1.67\nz = -2(0.67) = -1.34\nP = (1.67, 0, -1.34)\n"
    check = check_exercise_working("plane-example", text)
    assert _verdicts(check) == ["follows"] * 5 + ["wrong", "follows"]
    assert check.first_wrong == 6
    assert check.lines[5].findings[0].key == "rounded-early"
    assert check.lines[5].findings[0].values["line"] == 4
    assert (
        check.lines[6].why() == "Follows from your line 6 (judged on your own values from there)."
    )
    assert not check.answer.correct  # the answer checker: a point from t rounded too early


def test_early_rounding_of_another_problem():
    """6t = 1: t = 0.17 passes, but x = 3(0.17) = 0.51 is not 1/2 to two places."""
    solution = api.solve_text("plane", ray="(0, 0, 0) + t(3, 1, 2)", plane="x + y + z = 1")
    text = "6t = 1\nt = 0.17\ny = 0.17\nx = 3(0.17) = 0.51\n"
    check = check_working(solution, text)
    assert _verdicts(check) == ["follows", "follows", "follows", "wrong"]
    assert check.lines[3].findings[0].key == "rounded-early"


def test_a_tolerance_rule_judges_a_line_as_it_judges_an_answer():
    text = START + "t = 0.7\n"
    assert _verdicts(check_exercise_working("plane-example", text, course=ABSOLUTE))[3] == "follows"
    assert _verdicts(check_exercise_working("plane-example", text))[3] == "wrong"  # one figure


def test_both_roots_negative_is_about_the_roots_not_the_discriminant():
    solution = api.solve_text("sphere", ray="(5, 0, 0) + t(1, 0, 0)", sphere="x^2 + y^2 + z^2 = 9")
    text = (
        "t^2 + 10t + 16 = 0\nb^2 - 4ac = 100 - 64 = 36\nt = -2, t = -8\n"
        "both are negative so the ray does not meet the sphere\n"
    )
    check = check_working(solution, text)
    assert _verdicts(check) == ["follows"] * 4
    assert check.answer.correct
    wrong = check_working(solution, text.replace("-2, t = -8", "-2, t = 8"))
    assert wrong.lines[3].why() == "8 is positive, not negative."
