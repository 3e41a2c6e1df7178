"""The labels of an answer's points (enters, leaves, first) judged against what each crossing
is; points matched to the crossings by value where order tells nothing; sentences that are true
of what the answer says; and whole numbers, which are exact, never 'right to the digits
written'."""

from __future__ import annotations

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.api import solve_text
from solver.check import check_exercise, check_solution
from solver.check.feedback import sentences
from solver.check.marks import dedupe
from solver.check.numbers import near_miss
from solver.cli.app import app
from solver.parse.answer.grammar import parse_answer

R = sp.Rational
INSIDE_BOX = dict(ray="(1,1,1)+t(1,0,0)", box="x=0,x=2,y=0,y=2,z=0,z=2")
CYLINDER = dict(ray="(-5, 1, 0) + t(1, 0, 0)", cylinder="from (0, 0, 0) to (0, 2, 0) radius 1")
INSIDE_CYLINDER = dict(ray="(0, 1, 0) + t(1, 0, 0)", cylinder=CYLINDER["cylinder"])


def run(*args: str):
    return CliRunner().invoke(app, list(args))


def box_inside(answer: str):
    return check_solution(solve_text("box", **INSIDE_BOX), answer)


def table(v) -> list[tuple]:
    return [(p.name, p.given, p.correct) for p in v.parts]


# ----- 1. a point under a label that is not true of it ------------------------------------------


def test_the_exit_called_the_entry_is_not_right_when_the_ray_starts_inside_the_box():
    result = run("box", *("--ray", INSIDE_BOX["ray"]), *("--box", INSIDE_BOX["box"]),
                 "--check", "enters (2,1,1)", "--plain")  # fmt: skip
    assert result.exit_code == 1
    assert result.output.startswith(
        "Not right. The answer is enters at (0, 1, 1), leaves at (2, 1, 1).\n"
    )
    v = box_inside("enters (2,1,1)")
    assert (v.correct, v.score, v.codes) == (False, 0, ["entry-exit-swapped"])
    assert v.diagnoses[0].variant == "shape-inside"
    assert sentences(v)[1] == (
        "(2, 1, 1) is where the ray leaves the box, not where it enters: the ray starts inside "
        "the box, so it enters it nowhere ahead of its start (the line enters it behind the "
        "start, at (0, 1, 1), when t = −1)."
    )
    assert not any("does not say where" in s for s in sentences(v))


@pytest.mark.parametrize(
    ("answer", "reading"),
    [("leaves (2,1,1)", "ray"), ("first (2,1,1)", "ray"), ("(2, 1, 1)", "ray"),
     ("enters (0,1,1) leaves (2,1,1)", "line")],
)  # fmt: skip
def test_true_labels_on_a_ray_that_starts_inside_the_box_are_right(answer, reading):
    v = box_inside(answer)
    assert (v.correct, v.score, v.reading) == (True, 1, reading)


def test_one_end_given_under_the_other_label_on_the_box_is_said_once_and_truly():
    v = check_exercise("box-exercise", "leaves (2, 1, 0) leaves (5, 4, 3)")
    assert (v.score, v.codes) == (R(1, 2), ["entry-exit-swapped"])
    assert table(v) == [("entry", "(5, 4, 3)", False), ("exit", "(2, 1, 0)", True)]
    assert sentences(v)[1:] == [
        "(5, 4, 3) is where the ray enters the box; it leaves at (2, 1, 0)."
    ]
    v = check_exercise("box-exercise", "enters (2, 1, 0)")
    assert (v.score, v.codes) == (0, ["entry-exit-swapped"])  # no 'does not say where it leaves'
    assert sentences(v)[1:] == [
        "(2, 1, 0) is where the ray leaves the box; it enters at (5, 4, 3)."
    ]


def test_swapped_labels_on_a_cylinder_are_a_wrong_claim_beside_right_points():
    s = solve_text("cylinder", **CYLINDER)
    v = check_solution(s, "enters (1, 1, 0) leaves (-1, 1, 0)")
    assert (v.correct, v.score, v.codes) == (False, R(1, 2), ["entry-exit-swapped"])
    assert [(p.name, p.given, p.correct, p.asked) for p in v.parts] == [
        ("point 1", "(-1, 1, 0)", True, True),
        ("point 2", "(1, 1, 0)", True, True),
        ("label 1", "exit", False, False),
        ("label 2", "entry", False, False),
    ]
    assert [p.expected for p in v.parts[2:]] == ["entry", "exit"]
    assert sentences(v)[1] == (
        "Entry and exit are swapped: the ray enters the cylinder at (−1, 1, 0) and leaves it "
        "at (1, 1, 0) (it enters at the smaller t)."
    )
    v = check_solution(s, "enters (1, 1, 0), (-1, 1, 0)")
    assert (v.score, v.diagnoses[0].variant) == (R(2, 3), "shape-one")
    assert sentences(v)[1] == (
        "(1, 1, 0) is where the ray leaves the cylinder, not where it enters: it enters at "
        "(−1, 1, 0)."
    )
    assert check_solution(s, "enters (-1, 1, 0) leaves (1, 1, 0)").correct


def test_the_same_point_as_both_ends_of_a_cylinder_says_where_it_leaves():
    v = check_solution(solve_text("cylinder", **CYLINDER), "enters (-1, 1, 0) leaves (-1, 1, 0)")
    assert (v.score, v.codes, v.diagnoses[0].variant) == (
        R(1, 2), ["entry-exit-swapped"], "shape-one-exit"
    )  # fmt: skip
    assert sentences(v)[1] == (
        "(−1, 1, 0) is where the ray enters the cylinder, not where it leaves: it leaves at "
        "(1, 1, 0)."
    )


def test_enters_on_a_ray_that_starts_inside_a_cylinder_or_sphere_is_not_full_marks():
    v = check_solution(solve_text("cylinder", **INSIDE_CYLINDER), "enters (1, 1, 0)")
    assert (v.correct, v.score, v.codes) == (False, R(1, 2), ["entry-exit-swapped"])
    assert v.diagnoses[0].variant == "shape-inside"
    v = check_exercise("sphere-exercise-i", "enters (5/2, 5/2, 2)")
    assert (v.correct, v.score) == (False, R(1, 2))
    assert sentences(v)[1] == (
        "(5/2, 5/2, 2) is where the ray leaves the sphere, not where it enters: the ray starts "
        "inside the sphere, so it enters it nowhere ahead of its start (the line enters it "
        "behind the start, at (−1/2, −1/2, −4), when t = −1/2)."
    )
    assert check_exercise("sphere-exercise-i", "leaves (5/2, 5/2, 2)").correct


def test_a_point_labelled_first_is_one_of_the_points_too():
    v = check_exercise("sphere-example", "first (-2, 1, 0), (-1, 2, 0)")
    assert (v.correct, v.score) == (True, 1)  # was '(−2, 1, 0) is missing'
    v = check_solution(solve_text("cylinder", **CYLINDER), "first (1, 1, 0), (-1,1,0)")
    assert (v.score, v.codes) == (R(2, 3), ["far-root"])
    assert [(p.name, p.correct) for p in v.parts] == [
        ("first", False), ("point 1", True), ("point 2", True)
    ]  # fmt: skip


# ----- 2. a touch: the given points matched by value ----------------------------------------------


@pytest.mark.parametrize(
    "answer",
    ["enters (7, 1, -1) leaves (5, 2, -2)", "enters (5, 2, -2) leaves (7, 1, -1)",
     "(7, 1, -1), (5, 2, -2)", "(5, 2, -2), (7, 1, -1)"],
)  # fmt: skip
def test_a_touch_scores_the_same_whichever_point_is_labelled_or_first(answer):
    v = check_exercise("box-example-1", answer)
    assert (v.score, v.codes) == (R(1, 2), ["cross-claimed"])
    assert table(v) == [("point", "(5, 2, -2)", True), ("extra", "(7, 1, -1)", False)]


def test_a_touch_point_given_as_both_ends_is_one_point():
    assert check_exercise("box-example-1", "enters (5, 2, -2) leaves (5, 2, -2)").correct


# ----- 3. the same point for both ends of the box -------------------------------------------------


def test_the_entry_given_again_as_the_exit_is_said_to_be_the_entry():
    result = run("check", "box-exercise", "enters (5, 4, 3) leaves (5, 4, 3)", "--plain")
    assert result.exit_code == 1
    assert "does not say where the ray leaves" not in result.output
    v = check_exercise("box-exercise", "enters (5, 4, 3) leaves (5, 4, 3)")
    assert (v.score, v.codes) == (R(1, 2), ["entry-exit-swapped"])
    assert table(v) == [("entry", "(5, 4, 3)", True), ("exit", "(5, 4, 3)", False)]
    assert sentences(v)[1:] == [
        "(5, 4, 3) is where the ray enters the box; it leaves at (2, 1, 0)."
    ]
    assert check_exercise("box-exercise", "(5, 4, 3), leaves (5, 4, 3)").codes == [
        "entry-exit-swapped"
    ]


def test_a_point_twice_is_kept_twice_only_when_it_is_given_as_two_ends():
    pieces = parse_answer("enters (1, 2, 3) leaves (1, 2, 3)").pieces
    assert [p.label for p in dedupe(list(pieces))] == ["entry", "exit"]
    pieces = parse_answer("(1, 2, 3), (1, 2, 3)").pieces
    assert len(dedupe(list(pieces))) == 1
    pieces = parse_answer("(1, 2, 3), first (1, 2, 3)").pieces
    assert [p.label for p in dedupe(list(pieces))] == [None]


# ----- 4. whole numbers are exact ---------------------------------------------------------------


def _w(text):
    return parse_answer(text).pieces[0].comps[0]


@pytest.mark.parametrize(
    ("text", "exact", "found"),
    [
        ("2", R(5, 3), {"why": "whole"}),  # 5/3 rounded: one figure, still a whole number
        ("-1", R(-4, 3), {"why": "whole"}),
        ("5", R(34, 7), {"why": "whole"}),
        ("1", R(3, 2), None),  # 3/2 cut short, not rounded: simply wrong
        ("12", R(127, 10), None),  # 12.7 rounds to 13: 12 is simply wrong
        ("13", R(127, 10), {"why": "whole"}),
        ("1.68", R(5, 3), {"why": "last-digit", "suggest": "1.67"}),  # a decimal as before
    ],
)
def test_whole_numbers_are_never_right_to_the_digits_written(text, exact, found):
    assert near_miss(_w(text), exact) == found


def test_a_whole_t_beside_its_own_point_is_simply_wrong():
    result = run("plane", "--ray", "(1,2,3)+t(2,-1,1)", "--plane", "2x + y - z = 4",
                 "--check", "t = 1, (3, 1, 4), behind", "--plain")  # fmt: skip
    assert result.exit_code == 1
    assert "digits written" not in result.output and "significant figures" not in result.output
    s = solve_text("plane", ray="(1,2,3)+t(2,-1,1)", plane="2x + y - z = 4")
    v = check_solution(s, "t = 1, (3, 1, 4), behind")
    assert (v.score, v.codes) == (R(1, 2), ["follow-through", "wrong-value"])
    assert sentences(v)[-1] == "t = 1 is not right: t = 3/2."


def test_a_whole_point_for_a_fraction_is_wrong_and_said_to_be_whole():
    result = run("check", "plane-example", "(2, 0, -1), behind", "--plain")
    assert result.exit_code == 1
    assert "digits written" not in result.output
    v = check_exercise("plane-example", "(2, 0, -1), behind")
    assert (v.score, v.codes) == (R(1, 2), ["coordinate", "rounding"])
    assert v.diagnoses[1].variant == "whole"
    assert sentences(v)[1:] == [
        "In (2, 0, -1) the x and z-coordinates are wrong: the answer is (5/3, 0, −4/3).",
        "2 is 5/3 ≈ 1.667 rounded, but a whole number is read as exact: write the decimal to "
        "the digits you mean, or the exact value 5/3.",
    ]
