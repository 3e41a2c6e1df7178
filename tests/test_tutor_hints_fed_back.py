"""The tutor's own lines get full marks (issue #21, one judge): for every catalogue exercise and
a practice problem of every practice kind and level, the lines its bottom-out hints give, fed
back as a working (``check --working``) and typed into a fresh tutor, each follow, and the
answer they reach is right."""

from __future__ import annotations

import pytest
from tutor_support import hinted_lines, problem_ids

from solver.api import Tutor
from solver.check.working import check_exercise_working


@pytest.mark.parametrize("exercise", problem_ids())
def test_the_tutors_own_lines_get_full_marks(exercise):
    lines, tutor = hinted_lines(exercise)
    assert tutor.done, lines
    assert [c.verdict for c, _ in tutor.working()] == ["follows"] * len(lines)
    assert tutor.summary().answer_score == 1
    check = check_exercise_working(exercise, "\n".join(lines))
    assert [(c.line, c.verdict) for c in check.lines if c.verdict != "follows"] == []
    assert check.answer is not None and check.answer.score == 1
    assert check.exit_code == 0
    typed = Tutor(exercise)
    replies = [typed.answer(line) for line in lines]
    assert [r.verdict for r in replies] == ["follows"] * len(lines)
    assert typed.done
    assert typed.summary().full_marks


REFLECT_SPHERE = [
    "7t² − 62t + 136 = 0",
    "t = 4",
    "t = 34/7",
    "P(4) = (2, 10, 15) + 4(−1, −3, −2) = (−2, −2, 7)",
    "P(34/7) = (2, 10, 15) + (34/7)(−1, −3, −2) = (−20/7, −32/7, 37/7)",
    "n = (−2, −2, 7)/√57 = (−2/√57, −2/√57, 7/√57)",
    "L = (1/√14, 3/√14, 2/√14)",
    "R = (−27/(19√14), −65/(19√14), −10/(19√14))",
]


@pytest.mark.parametrize("order", [(1, 2), (2, 1)])
def test_the_first_hit_is_at_the_smallest_of_every_t_the_working_found(order):
    """t = 4 and t = 34/7 on lines of their own: the first hit is P(4), not the last t's point."""
    lines = list(REFLECT_SPHERE)
    lines[1], lines[2] = (lines[o] for o in order)
    check = check_exercise_working("reflect-sphere-example-2", "\n".join(lines))
    assert [c.verdict for c in check.lines] == ["follows"] * len(lines)
    assert check.answer.score == 1
    assert "(−2, −2, 7)" in check.answer_text or "(-2, -2, 7)" in check.answer_text
