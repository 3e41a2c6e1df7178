"""Claims the answer checker dropped or misjudged (issue 21): a vector called a unit normal, a
point said to be outside the shape, a point worked out from a one-figure t, a word answer's span,
and the notes' own sentences (a value restated with ≈, 'starts inside', 'behind the start')."""

from __future__ import annotations

import pytest
import sympy as sp

from solver.api import solve_text
from solver.check import check_exercise, check_solution
from solver.check.feedback import sentences
from solver.parse.answer import parse_answer

R = sp.Rational


def parts(v) -> list[tuple]:
    return [(p.name, p.given, p.correct) for p in v.parts]


# ----- a vector the answer calls a unit normal is judged as one -----------------------------------


def test_unit_normal_alone_is_judged_for_its_length():
    v = check_exercise("normal-example-2", "unit normal (0, 3, 4)")
    assert (v.score, v.codes) == (R(1, 2), ["not-unit"])
    assert parts(v) == [("normal", "(0, 3, 4)", True), ("unit_normal", "(0, 3, 4)", False)]
    assert sentences(v)[1] == (
        "(0, 3, 4) points the right way but its length is not 1: the unit normal is (0, 3/5, 4/5)."
    )


@pytest.mark.parametrize(
    ("answer", "score", "codes"),
    [
        ("unit normal (0, 3/5, 4/5)", 1, []),
        ("unit normal (0, 0.6, 0.8)", 1, []),
        ("unit normal (0, 3/5, 4/5), normal (0, 3, 4)", 1, []),  # the unit one first
        ("unit normal (0, -3/5, -4/5)", 0, ["inward-normal"]),  # said once, not twice
        ("n = (0, 3, 4), unit normal (0, 3, 4)", R(1, 2), ["not-unit"]),
    ],
)
def test_unit_normal_wherever_it_stands(answer, score, codes):
    v = check_exercise("normal-example-2", answer)
    assert (v.score, v.codes) == (score, codes)
    assert [p.name for p in v.parts] == ["normal", "unit_normal"]


def test_reader_keeps_the_word_unit():
    pieces = parse_answer("n = (0, 3, 4), unit normal (0, 3, 4)").pieces
    assert [(p.label, p.unit) for p in pieces] == [("normal", False), ("normal", True)]


# ----- a point said to be outside the shape is a claim, not the answer ----------------------------


def _triangle():
    # (2, 2, 5) + t(0, 0, -1) meets the plane z = 0 at (2, 2, 0), outside the triangle
    return solve_text(
        "triangle", ray="(2, 2, 5) + t(0, 0, -1)", triangle="(0, 0, 0), (1, 0, 0), (0, 1, 0)"
    )


@pytest.mark.parametrize(
    "answer",
    [
        "(2, 2, 0) which is outside the triangle, so no intersection",
        "(2, 2, 0) which is outside the triangle",
        "(2, 2, 0) is outside the triangle",
    ],
)
def test_point_said_outside_a_missed_triangle_is_right(answer):
    v = check_solution(_triangle(), answer)
    assert (v.score, v.codes) == (1, [])


def test_the_point_alone_is_still_a_hit_claimed():
    assert check_solution(_triangle(), "(2, 2, 0)").codes == ["hit-claimed"]


@pytest.mark.parametrize(
    ("exercise", "answer", "said"),
    [
        (
            "practice-triangle-notes-s3-1",
            "(0, 4, -3) which is outside the triangle",
            "The ray does meet the triangle: at (0, 4, −3).",
        ),
        (
            "sphere-example",
            "(-2, 1, 0) which is outside the sphere",
            "The ray does meet the sphere: at (−2, 1, 0) and (−1, 2, 0).",
        ),
        (
            "box-example-2",
            "(5, 11, -3) outside the box",
            "The ray does meet the box: it enters at (7/2, 8, 0).",
        ),
    ],
)
def test_a_hit_said_to_be_outside_is_a_miss_claimed(exercise, answer, said):
    v = check_exercise(exercise, answer)
    assert (v.score, v.codes) == (0, ["miss-claimed"])
    assert sentences(v)[1] == said


@pytest.mark.parametrize(
    ("exercise", "answer"),
    [
        ("practice-triangle-notes-s3-1", "(0, 4, -3) which is inside the triangle"),
        ("sphere-example", "(-2, 1, 0), (-1, 2, 0), the ray starts outside the sphere"),
        ("box-example-2", "(5, 11, -3) outside the box, enters (7/2, 8, 0), leaves (9/2, 10, -2)"),
    ],
)
def test_outside_beside_the_answer_is_not_the_claim(exercise, answer):
    assert (check_exercise(exercise, answer).score, check_exercise(exercise, answer).codes) == (
        1,
        [],
    )


# ----- a point worked out from t cut short to one figure is rounded too early ---------------------


@pytest.mark.parametrize(
    ("answer", "said"),
    [
        (
            "(1.6, 0, -1.2), behind",
            "(1.6, 0, -1.2) is P(0.6), worked out from t cut short to 0.6; the root is "
            "t = 2/3 ≈ 0.6667. Round only at the end: the point is P(2/3).",
        ),
        (
            "(1.7, 0, -1.4), behind",
            "(1.7, 0, -1.4) is P(0.7), worked out from t rounded to 0.7; the root is "
            "t = 2/3 ≈ 0.6667. Round only at the end: the point is P(2/3).",
        ),
    ],
)
def test_one_figure_t_rounded_early(answer, said):
    v = check_exercise("plane-example", answer)
    assert (v.score, v.codes) == (R(1, 2), ["rounding"])
    assert sentences(v)[1] == said


def test_a_whole_t_is_not_rounded_early():
    v = check_exercise("plane-example", "(2, 0, -2), behind")  # P(1): another t, said so
    assert "rounding" not in v.codes


# ----- a word answer is shown as typed ------------------------------------------------------------


@pytest.mark.parametrize("typed", ["the origin", "The Origin"])
def test_the_origin_is_shown_whole(typed):
    v = check_exercise("plane-exercise-2", f"{typed}, front")
    assert parts(v) == [("point", typed, True), ("side", "front", False)]
    assert [(p.text, p.column) for p in parse_answer(f"{typed}, front").pieces] == [
        (typed, 0),
        ("front", 12),
    ]


# ----- the notes' own sentences are read --------------------------------------------------------


@pytest.mark.parametrize(
    "answer",
    [
        "t = 2/3 ≈ 0.667, P ≈ (1.667, 0, -1.333), behind",
        "P = (5/3, 0, -4/3) ≈ (1.667, 0, -1.333), behind",
        "P = (5/3, 0, -4/3) ≈ (1.667, 0, -1.333), t=2/3≈0.67, behind",
    ],
)
def test_value_restated_with_approx_is_read(answer):
    assert check_exercise("plane-example", answer).score == 1


def test_restated_decimal_is_a_reason():
    answer = parse_answer("t = 2/3 ≈ 0.667, P ≈ (1.667, 0, -1.333), behind")
    assert answer.reasons == ("≈ 0.667",)
    assert [p.text for p in answer.pieces] == ["2/3", "(1.667, 0, -1.333)", "behind"]


@pytest.mark.parametrize(
    ("exercise", "answer", "given"),
    [
        ("sphere-exercise-ii", "behind the start, no intersection", "no intersection"),
        (
            "sphere-exercise-i",
            "The ray starts inside the sphere and leaves at (5/2, 5/2, 2)",
            "(5/2, 5/2, 2)",
        ),
    ],
)
def test_words_of_the_notes_about_the_start_are_read(exercise, answer, given):
    v = check_exercise(exercise, answer)
    assert (v.score, [p.given for p in v.parts]) == (1, [given])
