"""One verdict per number (issue #21): a line of working and the answer checker judge the same
number alike, say its slip in the same sentence, and a slip is marked once."""

from __future__ import annotations

import pytest

from solver.check import check_exercise, sentences
from solver.check.working import check_exercise_working

LAST = (
    "-1.4 is wrong in its last digit: −4/3 ≈ −1.333 is -1.3 to the same digit. Round once, "
    "at the end, from the exact value (or from one with more digits)."
)
FEW = (
    "-0.4 has too few significant figures: the rule asks for at least 2. It is right to the "
    "digits written, so give -0.41, or the exact value −1/√6 ≈ −0.4082."
)


def _lines(check) -> list[tuple[str, str]]:
    return [(c.verdict, c.why()) for c in check.lines]


# ----- 1. a line whose numbers are wrong is not ✓ ---------------------------------------------


@pytest.mark.parametrize(
    ("exercise", "text", "answer", "line", "why"),
    [
        # a bracket of an exact form and a decimal: judged digit by digit, as the answer is
        (
            "plane-example",
            "t = 2/3\nx = 5/3\nP = (5/3, 0, -1.4), behind",
            "(5/3, 0, -1.4), behind",
            3,
            LAST,
        ),
        ("plane-example", "P = (5/3, 0, -1.4), behind", "(5/3, 0, -1.4), behind", 1, LAST),
        ("plane-example", "t = 2/3\nP = (5/3, 0, -1.4)", "(5/3, 0, -1.4)", 2, LAST),
        # a bracket's expression of decimals is the number it is worth, as check reads it
        # (1 + 0.667 is 1667/1000, not 5/3), beside a component judged by its digits
        (
            "plane-example",
            "t = 2/3\nP = (1 + 0.667, 0, -1.4)",
            "(1 + 0.667, 0, -1.4)",
            2,
            "P = (5/3, 0, −4/3): its x-coordinate is 5/3, not 1 + 0.667. " + LAST,
        ),
        ("reflect-example", "R = (1/√6, -0.4, 0.816)", "R = (1/√6, -0.4, 0.816)", 1, FEW),
        ("reflect-example", "R = (0.41, -0.4, 0.82)", "R = (0.41, -0.4, 0.82)", 1, FEW),
    ],
)
def test_a_line_stating_a_wrong_number_is_the_first_wrong_line(exercise, text, answer, line, why):
    check = check_exercise_working(exercise, text)
    assert check.first_wrong == line
    assert check.lines[line - 1].why() == why
    assert not check.every_line_follows
    assert check.exit_code == 1
    assert check_exercise(exercise, answer).correct is False


def test_the_lines_decimal_slip_is_the_answers_sentence_word_for_word():
    text = "t = 2/3\nx = 5/3\nP = (5/3, 0, -1.4), behind"
    check = check_exercise_working("plane-example", text)
    assert check.lines[2].why() in sentences(check.answer)
    assert check.lines[2].why() in sentences(
        check_exercise("plane-example", "(5/3, 0, -1.4), behind")
    )


@pytest.mark.parametrize(
    ("exercise", "text"),
    [
        ("plane-example", "t = 2/3\nx = 5/3\nP = (5/3, 0, -1.3), behind"),  # cut short: allowed
        ("plane-example", "t = 2/3\nP = (5/3, 0, -1.33), behind"),
        ("reflect-example", "R = (1/√6, -0.41, 0.82)"),
        ("reflect-example", "R = (1/√6, -1/√6, 0.8165)"),
    ],
)
def test_a_bracket_right_to_its_digits_follows_and_the_answer_is_right(exercise, text):
    check = check_exercise_working(exercise, text)
    assert [c.verdict for c in check.lines] == ["follows"] * len(check.lines)
    assert check.answer.correct is True
    assert check.exit_code == 0


def test_a_line_restating_the_students_own_slip_follows_and_the_slip_is_marked_once():
    check = check_exercise_working("plane-example", "t = 2/3\nx = 2\nP = (2, 0, -4/3), behind")
    assert _lines(check) == [
        ("follows", "Right: this is true of the problem."),
        ("wrong", "At t = 2/3, x = 5/3, not 2."),
        ("follows", "Follows from your line 2 (judged on your own values from there)."),
    ]
    assert check.answer.correct is False


# ----- 2. a parallel ray: its equation of numbers is right, and "parallel" is a claim ----------


def _solved(kind: str, **given: str):
    from solver import api

    return api.solve_text(kind, **given)


PLANE = dict(ray="(0,0,1)+t(1,0,0)", plane="z = 0")
TRIANGLE = dict(ray="(0,0,5)+t(1,-1,0)", triangle="(1,0,0),(0,1,0),(0,0,3)")
CYLINDER = dict(ray="(3,-1,0)+t(0,1,0)", cylinder="from (0, 0, 0) to (0, 2, 0) radius 1")
BOX = dict(ray="(7,1,1)+t(0,1,0)", box="x=0, x=5, y=0, y=10, z=0, z=3")


@pytest.mark.parametrize(
    ("kind", "given", "text"),
    [
        ("plane", PLANE, "n·v = 0\n1 = 0\nparallel, no intersection"),
        ("plane", PLANE, "n·v = 0\nparallel\nno intersection"),
        ("plane", PLANE, "(1) = 0\nno t satisfies this: the ray is parallel to the plane"),
        ("triangle", TRIANGLE, "n·v = 0\nparallel\nno intersection"),
        ("cylinder", CYLINDER, "the ray is parallel to the axis\nno intersection"),
        ("box", BOX, "parallel\nno intersection"),
    ],
)
def test_a_parallel_rays_working_follows(kind, given, text):
    from solver.check.working import check_working

    check = check_working(_solved(kind, **given), text)
    assert [(c.verdict, c.why()) for c in check.lines if c.verdict != "follows"] == []
    assert check.answer.correct is True
    assert check.exit_code == 0


def test_parallel_on_its_own_line_is_a_claim_judged_from_the_crossings():
    from solver.check.working import check_working

    plane = check_working(_solved("plane", **PLANE), "parallel\nno intersection")
    assert plane.lines[0].verdict == "follows"
    assert plane.lines[0].findings[0].step == "status"
    hit = _solved("plane", ray="(0,0,1)+t(1,0,-1)", plane="z = 0")
    check = check_working(hit, "parallel\nP = (1, 0, 0)")
    assert check.lines[0].verdict == "wrong"
    assert check.first_wrong == 1
    through = _solved("cylinder", ray="(0,-1,0.5)+t(0,1,1)", **{"cylinder": CYLINDER["cylinder"]})
    axis = check_working(through, "parallel to the axis").lines[0]
    assert (axis.verdict, axis.why()) == (
        "wrong",
        "The part of v across the axis is (0, 0, 1), not 0: the ray is not parallel to the "
        "cylinder's axis.",
    )


def test_a_false_equation_of_numbers_is_still_wrong_where_the_ray_is_not_parallel():
    from solver.check.working import check_working

    hit = _solved("plane", ray="(0,0,1)+t(1,0,-1)", plane="z = 0")
    check = check_working(hit, "1 = 0")
    assert check.lines[0].verdict == "wrong"


# ----- 5. a line holding only an answer is read as the answer reader reads it -----------------


@pytest.mark.parametrize(
    ("exercise", "answer"),
    [
        ("sphere-example", "{(-2,1,0), (-1,2,0)}"),
        ("sphere-example", "{(-2, 1, 0), (-1, 3, 0)}"),
        ("sphere-example", "the points are {(-2, 1, 0), (-1, 2, 0)}"),
        ("sphere-example", "x = -2, y = 1, z = 0 and x = -1, y = 2, z = 0"),
        ("sphere-example", "x = -2, y = 1, z = 0 and x = -1, y = 3, z = 0"),
        ("plane-example", "t = 2/3, (5/3, 0, -4/3), behind"),
        ("plane-example", "t = 1, (2, 0, -2)"),
        ("plane-example", "P = 5/3 i - 4/3 k, behind"),
        ("reflect-example", "(1/√6)i - (1/√6)j + (2/√6)k"),
        ("reflect-example", "(1/√6)i - (1/√6)j + (2/√5)k"),
        ("reflect-example", "(1/√6, -1/√6, 2/√6)"),
        ("reflect-example", "R = i/√6 - j/√6 + 2k/√6"),
    ],
)
def test_a_working_line_holding_an_answer_gets_the_answers_verdict(exercise, answer):
    said = check_exercise(exercise, answer)
    check = check_exercise_working(exercise, answer)
    assert check.lines[0].verdict != "unread", check.lines[0].why()
    assert check.lines[0].verdict == ("follows" if said.correct else "wrong")
    assert check.answer is not None
    assert (check.answer.correct, check.answer.score) == (said.correct, said.score)


def test_t_then_a_point_after_a_comma_is_the_point_not_a_second_t():
    from solver.parse.working import read_line

    chains = read_line("t = 1, (2, 0, -2)").parts
    assert [(c.label.name if c.label else None, c.members[0].text) for c in chains] == [
        ("t", "1"),
        (None, "(2, 0, -2)"),
    ]
    listed = read_line("t = 1, 2").parts
    assert [c.label.name for c in listed] == ["t", "t"]  # t = 1, 2: both are t


# ----- 6. a t's digits are the reader's Written, kept with it, never read again ---------------


@pytest.mark.parametrize(
    ("t", "literal", "places"),
    [("0.67", "decimal", 2), ("2/3", None, 0), ("1", "integer", 0), ("-1", "integer", 0)],
)
def test_the_answers_t_carries_the_readers_own_written_record(t, literal, places):
    from solver.check.engine import solved
    from solver.check.working.final import final_answer
    from solver.check.working.judge import judge_lines

    _, solution = solved("plane-example")
    _, state = judge_lines(solution, f"3t = 2\nt = {t}\nit hits from behind")
    (w,) = state.tvals.written
    assert (w.text, w.literal, w.places) == (t, literal, places)
    answer = final_answer(state)
    (piece,) = answer.of("number")
    assert piece.comps[0] is w  # the reader's own record, not a second reading of the text


BOX_FLAT = dict(ray="(11,3,-5)+t(0,3/2,2/3)", box="x=0, x=8, y=0, y=8, z=0, z=-7")


@pytest.mark.parametrize(
    ("text", "verdict"),
    [
        ("11 + 0t = 0", "follows"),  # the face x = 0 with v_x = 0: no t satisfies it
        ("11 = 8", "follows"),
        ("0 = 11", "follows"),
        ("12 = 0", "wrong"),  # not the ray's x
        ("11 + 0t = 5", "wrong"),  # not a face
    ],
)
def test_a_box_face_the_ray_runs_parallel_to_gives_an_equation_of_numbers(text, verdict):
    from solver.check.working import check_working

    check = check_working(_solved("box", **BOX_FLAT), text)
    assert check.lines[0].verdict == verdict, check.lines[0].why()


def test_parallel_to_an_axis_claims_nothing_where_the_shape_has_no_axis():
    from solver.check.working import check_working

    box = _solved("box", **BOX_FLAT)
    assert check_working(box, "the ray is parallel to the y-axis").lines[0].verdict == "note"
    assert check_working(box, "parallel").lines[0].verdict == "follows"  # v_x = 0
    cylinder = _solved("cylinder", **CYLINDER)
    assert check_working(cylinder, "parallel to the axis").lines[0].verdict == "follows"
