# ruff: noqa: E501  (a table of the exact lines, one a line, is easier to read unwrapped)
"""A shape's own working, read and judged against its solution graph (the quantities its kind
adds through ``Kind.graph``): a cylinder's A, u, w = P0 − A, v⊥ and w⊥, its side's quadratic,
(P − A)·u at the t in force and its caps; a triangle's n = (B − A) × (C − A) and its edge
tests AB, BC, CA. A right value follows, a wrong one is wrong (never a false "wrong", never
"unread" for what the tool prints); a question, a condition ("when ‖w⊥ + t v⊥‖ = r") and a
rule said in words are notes; "outside 0 ≤ s ≤ 25" is judged as denied."""

from __future__ import annotations

import pytest

from solver import practice
from solver.check.working import check_exercise_working

#: ray (2, −11, −8) + t(−1, 2, 2), axis from (−3, −3, 1) along (5, 0, 0), r = 1: the side at
#: t = 4 and 9/2, the cap planes at t = 5 and 0 (off their discs)
CYLINDER = practice.problem("cylinder", "notes", 7, 1).id
#: corners (0, 3, 3), (0, 3, −1), (0, 7, −1): n = (16, 0, 0), met at (0, 3, 1), t = 1
TRIANGLE = practice.problem("triangle", "notes", 7, 1).id
#: a ray along the cylinder's axis (v⊥ = 0), inside the tube
ALONG = practice.problem("cylinder", "easy", 1, 1).id


def _verdicts(exercise: str, lines: list[str]) -> list[tuple[str, str]]:
    check = check_exercise_working(exercise, "\n".join(lines))
    return [(c.verdict, c.why()) for c in check.lines]


CASES = [
    # the axis, w and the parts across the axis: each against the graph
    (
        CYLINDER,
        [
            "A = (-3, -3, 1)",
            "u = (5, 0, 0)",
            "w = P0 - A = (5, -8, -9)",
            "v⊥ = (0, 2, 2)",
            "w⊥ = (0, -8, -9)",
        ],
        ["follows"] * 5,
    ),
    (CYLINDER, ["w_perp = (0, -8, 9)"], ["wrong"]),
    (CYLINDER, ["v⊥ = v − (((v·u)/(u·u))u) = (0, 2, 2)"], ["follows"]),
    (CYLINDER, ["v_perp = v - (((v.u)/(u.u))*u) = (1, 2, 2)"], ["wrong"]),
    (CYLINDER, ["w = P₀ − A = (5, -8, 9)"], ["wrong"]),
    # the side's quadratic, its coefficients' discriminant, and the roots
    (
        CYLINDER,
        ["‖v⊥‖²t² + 2(w⊥·v⊥)t + ‖w⊥‖² − r² = 0", "8t² − 68t + 144 = 0", "b² − 4ac = 16"],
        ["follows"] * 3,
    ),
    (CYLINDER, ["8t² − 68t + 140 = 0"], ["wrong"]),
    (CYLINDER, ["8t² − 68t + 144 = 0", "b² − 4ac = 64"], ["follows", "wrong"]),
    # (P − A)·u is the point's at the t the line before gives
    (
        CYLINDER,
        ["At t = 9/2 the point is between the caps:", "(P − A)·u = 5/2", "0 ≤ 5/2 ≤ 25"],
        ["follows"] * 3,
    ),
    (
        CYLINDER,
        ["At t = 4 the point is between the caps:", "(P − A)·u = 5/2"],
        ["follows", "wrong"],
    ),
    (CYLINDER, ["0 ≤ 26 ≤ 25"], ["wrong"]),
    # a cap's plane met off its disc: its t follows, it is no answer point
    (
        CYLINDER,
        [
            "The base cap's plane is met at t; the point is further than r from the axis, so off the cap:",
            "t = 5",
            "P(5) = (-3, -1, 2)",
        ],
        ["note", "follows", "follows"],
    ),
    # notes: the question, a condition, what is true of the caps (not of the object)
    (CYLINDER, ["Where does the ray P = (2, −11, −8) + t(−1, 2, 2) meet the cylinder?"], ["note"]),
    (CYLINDER, ["The ray is on the side when ‖w⊥ + t v⊥‖ = r:"], ["note"]),
    (CYLINDER, ["the ray never crosses the caps"], ["note"]),
    (CYLINDER, ["the ray never crosses the cylinder"], ["wrong"]),
    # v⊥ written 0: the zero vector, right only where v is along the axis
    (ALONG, ["v⊥ = 0"], ["follows"]),
    (CYLINDER, ["v⊥ = 0"], ["wrong"]),
    # a triangle's normal as a cross product (× and --plain's x), its edge tests
    (TRIANGLE, ["n = (B − A) × (C − A) = (16, 0, 0)"], ["follows"]),
    (TRIANGLE, ["n = (B - A) x (C - A) = (16, 0, 0)"], ["follows"]),
    (TRIANGLE, ["n = (B − A) × (C − A) = (0, 16, 0)"], ["wrong"]),
    (
        TRIANGLE,
        [
            "The plane of the triangle with corners (0, 3, 3), (0, 3, −1) and (0, 7, −1) has normal n = (B − A) × (C − A):"
        ],
        ["follows"],
    ),
    (TRIANGLE, ["AB = 0 ≥ 0", "BC = 128 ≥ 0", "CA = 128 ≥ 0"], ["follows"] * 3),
    (TRIANGLE, ["BC = 64 ≥ 0"], ["wrong"]),
    (
        TRIANGLE,
        [
            "(0, 3, 1) is on the inner side of every edge (n·(edge × (P − corner)) ≥ 0 for AB, BC and CA), so it is inside the triangle:"
        ],
        ["follows"],
    ),
]


@pytest.mark.parametrize(("exercise", "lines", "verdicts"), CASES)
def test_a_shapes_own_working_is_judged_against_its_graph(exercise, lines, verdicts):
    assert [v for v, _ in _verdicts(exercise, lines)] == verdicts


def test_outside_a_range_the_value_is_in_is_wrong_and_says_so():
    found = _verdicts(
        CYLINDER,
        [
            "At t = 4 the point is beyond the caps (outside 0 ≤ (P − A)·u ≤ 25), so not on the cylinder:"
        ],
    )
    assert found == [("wrong", "0 ≤ (P − A)·u ≤ 25 is true, so the value is not outside it.")]


def test_outside_a_range_the_value_is_not_in_follows():
    found = _verdicts(
        CYLINDER,
        [
            "At t = 4 the point is beyond the caps (outside 0 ≤ (P − A)·u ≤ 4), so not on the cylinder:"
        ],
    )
    assert [v for v, _ in found] == ["follows"]


def test_a_cylinders_answer_has_the_side_points_not_the_caps_planes():
    lines = [
        "t = 4",
        "t = 9/2",
        "t = 5",
        "P(5) = (-3, -1, 2)",
        "So the line meets the cylinder at",
        "P(4) = (-2, -3, 0)",
        "P(9/2) = (-5/2, -2, 1)",
    ]
    check = check_exercise_working(CYLINDER, "\n".join(lines))
    assert check.answer_text == "(-2, -3, 0), (-5/2, -2, 1)"
    assert check.answer.correct
