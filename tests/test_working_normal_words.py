"""Words that name a vector the normal, in a line of working: "the normal is (…)" names n, as
"normal (…)" does (it was read as the point P), and a vector called the *unit* normal must be
a unit vector (P − C on a sphere is n, not the unit normal: it was marked as following)."""

from __future__ import annotations

import pytest

from solver.check.working import check_exercise_working


@pytest.mark.parametrize(
    ("exercise", "line", "verdict", "why"),
    [
        (
            "plane-example",
            "the normal is (1, 2, -1)",
            "follows",
            "Right: this is true of the problem.",
        ),
        (
            "plane-example",
            "the normal is (2, 4, -2)",
            "follows",
            "Right: this is a normal to the plane (a multiple of (1, 2, −1)).",
        ),
        (
            "normal-example-2",
            "the normal is (0, 6, 8)",
            "wrong",
            "(0, 6, 8) points the right way but is not a unit vector: divide P − C by its "
            "length, r = 5: n = (0, 3/5, 4/5).",
        ),
        (
            "normal-example-2",
            "the normal is (0, 3, 4)",
            "follows",
            "Right: this is true of the problem.",
        ),
    ],
)
def test_the_normal_is_a_vector_names_n_not_the_point(exercise, line, verdict, why):
    check = check_exercise_working(exercise, line)
    assert [(c.verdict, c.why()) for c in check.lines] == [(verdict, why)]


def test_a_vector_called_the_unit_normal_mid_working_must_be_a_unit_vector():
    text = "n = P − C = (5, 0, 0)\nunit normal (5, 0, 0)\nn = (1, 0, 0)"
    check = check_exercise_working("normal-example-1", text)
    assert [c.verdict for c in check.lines] == ["follows", "wrong", "follows"]
    assert check.lines[1].why() == (
        "(5, 0, 0) points the right way but is not a unit vector: divide P − C by its length, "
        "r = 5: n = (1, 0, 0)."
    )
    assert check.lines[1].mistakes == ["not-unit.normal"]  # the answer checker's code for it
    assert check.answer.score == 1


def test_a_unit_normal_that_is_one_follows():
    check = check_exercise_working(
        "normal-example-1", "n = P − C = (5, 0, 0)\nunit normal (1, 0, 0)"
    )
    assert [c.verdict for c in check.lines] == ["follows", "follows"]
