"""A working's final answer is marked as ``raysolve check`` marks the same text: when its last
lines hold only answer claims, the working and the answer get one verdict and one score."""

from __future__ import annotations

import pytest

from solver.check import check_exercise
from solver.check.working.api import check_exercise_working

#: (exercise, working lines before the answer, the answer's last lines)
CASES = [
    # 1. "first, then" read as written
    ("sphere-example", [], ["(-1, 2, 0) first, then (-2, 1, 0)"]),
    ("sphere-example", [], ["(-2, 1, 0) first, then (-1, 2, 0)"]),
    ("sphere-example", [], ["(-1, 2, 0) is hit first and (-2, 1, 0) second"]),
    ("practice-cylinder-notes-s1-1", [], ["(3, 2.5, 7) first, then (2, 3, 7)"]),
    ("box-exercise", [], ["(5, 4, 3) first, then (2, 1, 0)"]),
    # 2. a wrong t or a wrong label is marked
    ("plane-example", [], ["P(1) = (5/3, 0, -4/3), behind"]),
    ("box-exercise", [], ["enters (5, 4, 3) at t = 6, leaves (2, 1, 0) at t = 3"]),
    ("sphere-example", [], ["P(2) = (-2, 1, 0), P(1) = (-1, 2, 0)"]),
    ("practice-cylinder-notes-s1-1", [], ["(2, 3, 7) on the base, (3, 2·5, 7) on the cap"]),
    ("box-exercise", [], ["(5, 4, 3) on y = 0, (2, 1, 0) on z = 0"]),
    ("reflect-exercise", [], ["n = (1, 0, 1), R = (1/10, -1/√2, 7/10)"]),
    ("sphere-exercise-i", [], ["enters (5/2, 5/2, 2)"]),
    # 3. t values alone are an answer
    ("sphere-example", ["2t^2 - 6t + 4 = 0"], ["t = 1 or t = 2"]),
    ("box-exercise", [], ["t = 3, t = 6"]),
    ("box-exercise", [], ["t_in = 3, t_out = 6"]),
    # 4. two points unlabelled
    ("box-exercise", [], ["(2, 1, 0), (5, 4, 3)"]),
    # 5. unlabelled vectors
    ("reflect-example", [], ["(1/√6, -1/√6, 2/√6)"]),
    ("normal-example-2", [], ["(0, 3, 4), (0, 0.6, 0.8)"]),
    # 6. points with more said
    ("sphere-example", [], ["(-2, 1, 0), (-1, 2, 0), misses"]),
    ("box-exercise", [], ["(5, 4, 3), (2, 1, 0), (1, 0, -1)"]),
    ("box-exercise", [], ["(5, 4, 3) entry, (2, 1, 0) exit"]),
    # of our own: each kind, right and wrong, one line and two
    ("sphere-example", ["2t^2 - 6t + 4 = 0"], ["P(1) = (-2, 1, 0), P(2) = (-1, 2, 0)"]),
    ("sphere-example", ["x = -3 + t"], ["(-2, 1, 0) and (-1, 2, 0), first (-2, 1, 0)"]),
    ("sphere-example", [], ["no intersection"]),
    ("plane-example", [], ["P(2/3) = (5/3, 0, -4/3), behind"]),
    ("plane-example", [], ["t = 2/3"]),
    ("box-exercise", [], ["enters (2, 1, 0), leaves (5, 4, 3)"]),
    ("box-example-1", ["9 - t = 5"], ["P(4) = (5, 2, -2)"]),
    ("box-exercise", ["8 - t = 5", "t = 3"], ["P(3) = (5, 4, 3)"]),
    ("reflect-exercise", [], ["R = (1, 2, 3)"]),
    ("normal-example-2", [], ["n = (0, 0.6, 0.8)"]),
    ("practice-cylinder-notes-s1-1", [], ["(2, 3, 7), (3, 2.5, 7)"]),
]


@pytest.mark.parametrize(("exercise", "before", "answer"), CASES)
def test_working_answer_is_marked_as_check_marks_it(exercise, before, answer):
    working = check_exercise_working(exercise, "\n".join([*before, *answer]) + "\n")
    checked = check_exercise(exercise, ", ".join(answer))
    assert working.answer is not None
    assert working.answer.score == checked.score
    assert working.answer.parts == checked.parts
    assert working.answer.diagnoses == checked.diagnoses


def test_maths_read_as_numbers_is_no_answer():
    """'3t = 2' is an equation, not a t given: a working ending so reaches no answer."""
    assert check_exercise_working("plane-example", "3t = 2\n").answer is None


def test_maths_last_line_keeps_the_workings_claims():
    """A last line the answer reader cannot read: the claims the lines built are the answer."""
    text = "2t^2 - 6t + 4 = 0\nt = 1 or t = 2\nP(1) = (-2, 1, 0), P(2) = (-1, 2, 0)\nx = -3 + t\n"
    working = check_exercise_working("sphere-example", text)
    assert working.answer is not None
    assert working.answer.score == 1


@pytest.mark.parametrize(("exercise", "before", "answer"), CASES)
def test_the_tutor_marks_the_answer_as_check_does(exercise, before, answer):
    """The tutor read the working's built claims only, so '(-1, 2, 0) first, then (-2, 1, 0)'
    got full marks there while check and --working gave 2/3."""
    from solver import catalogue
    from solver.tutor.judge import Judge

    judge = Judge(catalogue.get(exercise).solve(), exercise)
    for number, line in enumerate([*before, *answer], 1):
        judge.line(number, line)
    checked = check_exercise(exercise, ", ".join(answer))
    final = judge.final()
    assert final is not None and final.score == checked.score
    assert final.parts == checked.parts


def test_a_side_said_before_the_last_point_is_kept():
    """'behind' on a line of its own, then 'P = (…)': the last line gives no side, so the claims
    the lines built are the answer (the last line alone would lose the side)."""
    working = check_exercise_working("plane-example", "behind\nP = (5/3, 0, -4/3)\n")
    assert working.answer is not None and working.answer.score == 1


def test_a_rounded_unit_vector_is_not_called_not_a_unit_vector():
    """number-rules.md: a decimal vector with too few figures is never called 'not a unit
    vector'. The working said it of R = (0.4, -0.4, 0.8), which the answer calls too few
    figures; a vector twice as long still is not a unit vector."""
    from solver.check.working.api import check_exercise_working

    rounded = check_exercise_working("reflect-example", "R = (0.4, -0.4, 0.8)\n")
    why = rounded.lines[0].why()
    assert "too few significant figures" in why and "not a unit vector" not in why
    longer = check_exercise_working("reflect-example", "R = (0.8, -0.8, 1.6)\n")
    assert "points the right way but is not a unit vector" in longer.lines[0].why()
