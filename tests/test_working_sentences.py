# ruff: noqa: E501  (a table of the exact sentences, one a line, is easier to read unwrapped)
"""The working checker reads sentences as the tool writes them and as students write them:
each claim about its own subject (a heading's face, the first root, the start, the entry), a
name with a subscript (t_in, t_out, t₁) as a value of t, maths inside a sentence read where it
can be and never a false error; after a slip the lines that follow from the student's own
values are 'follows' (a slip is marked once); one digits-aware test of a unit vector."""

from __future__ import annotations

import pytest

from solver import practice
from solver.check.working import check_exercise_working
from tests.test_working_roundtrip import printed_working


def _verdicts(exercise: str, lines: list[str]) -> list[tuple[str, str]]:
    check = check_exercise_working(exercise, "\n".join(lines))
    return [(c.verdict, c.why()) for c in check.lines]


# ----- the hand-found cases -------------------------------------------------------------------


def test_a_t_slip_is_told_the_solution_of_its_own_line():
    # (a): 3 + t = 10 has t = 7, on the same line as the slip
    found = _verdicts(
        "box-example-2", ["P(t) = (1 + t/2, 3 + t, 5 - t)", "y = 10: 3 + t = 10, t = 6"]
    )
    assert found[1] == ("wrong", "t = 6 does not solve the equation: its solution is t = 7.")


def _box_example_2_with_a_slip() -> list[str]:
    """The printed working of box-example-2 with t = 6 for the face y = 10 (and its point)."""
    lines = printed_working("box-example-2", "--plain").splitlines()
    at = lines.index("3 + t = 10")
    lines[at + 1 : at + 3] = ["t = 6", "P(6) = (4, 9, -1)"]
    out = lines.index("t_out = 7")
    lines[out - 1 : out + 1] = ["t_in = 5, t_out = 6"]
    last = lines.index("P(7) = (9/2, 10, -2)")
    lines[last - 2 : last + 1] = ["and leaves at P(6) = (4, 9, -1)"]
    return lines


def test_after_a_t_slip_its_exit_follows_and_the_slip_is_marked_once():
    # (b): t_out = 6 and the exit at P(6) follow from the student's own t = 6
    lines = _box_example_2_with_a_slip()
    check = check_exercise_working("box-example-2", "\n".join(lines))
    wrong = [c for c in check.lines if c.verdict == "wrong"]
    assert [(c.text, c.why()) for c in wrong] == [
        ("t = 6", "t = 6 does not solve the equation: its solution is t = 7.")
    ]
    by_text = {c.text: c for c in check.lines}
    assert by_text["t_in = 5, t_out = 6"].verdict == "follows"
    assert by_text["and leaves at P(6) = (4, 9, -1)"].verdict == "follows"
    assert check.answer_text == "enters (7/2, 8, 0), leaves (4, 9, -1)"
    assert check.answer.status == "partly"


def test_a_unit_normal_to_the_digits_written_is_a_unit_normal():
    # (c): (0.89, 0, −0.45) is (2, 0, −1)/√5 to 2 figures; −0.22 is −1/(2√5) to 2 figures;
    # the first wrong line is R, built from rounded values
    found = _verdicts(
        "reflect-exercise",
        [
            "n = (2, 0, -1)/√5 = (0.89, 0, -0.45)",
            "L = -v = (-0.5, 0.71, -0.5)",
            "n·L = 0.89(-0.5) + (-0.45)(-0.5) = -0.22",
            "R = 2(n·L)n - L = 2(-0.22)(0.89, 0, -0.45) - (-0.5, 0.71, -0.5) = (0.11, -0.71, 0.70)",
        ],
    )
    assert [v for v, _ in found] == ["follows", "follows", "follows", "wrong"]
    assert found[3][1].startswith(
        "2(-0.22)(0.89, 0, -0.45) - (-0.5, 0.71, -0.5) is worked out from a value rounded on line 3"
    )


def test_a_normal_that_is_not_a_unit_vector_to_its_digits_is_still_told_so():
    found = _verdicts(
        "reflect-exercise",
        ["n = (2, 0, -1)", "L = -v = (-1/2, 1/√2, -1/2)", "n·L = -1/2"],
    )
    assert found[2] == (
        "wrong",
        "n = (2, 0, −1) is not a unit vector: the notes make n a unit normal before n·L, "
        "n = (2/√5, 0, −1/√5).",
    )


def test_a_normal_already_marked_wrong_is_not_marked_again_for_its_length():
    """(0.9, 0, −0.9) is no normal to 2x − z = −2 (marked on its line); n·L worked out from it
    follows, not a second mark for its length."""
    found = _verdicts(
        "reflect-exercise",
        ["n = (0.9, 0, -0.9)", "L = -v = (-0.5, 0.71, -0.5)", "n·L = 0.9(-0.5) + (-0.9)(-0.5) = 0"],
    )
    assert [v for v, _ in found] == ["wrong", "follows", "follows"]


# ----- a claim's subject ----------------------------------------------------------------------

SUBJECTS = [
    # a heading's "this point" and t are the crossing of its face, on the student's own ray
    (
        "box-example-2",
        ["P(t) = (1 + t/2, 3 + t, 5 - t)", "On the plane y = 10 (this point is on the box):"],
        "follows",
        "",
    ),
    (
        "box-example-2",
        ["P(t) = (1 + t/2, 3 + t, 5 - t)", "On the plane x = 5 (this point is inside the box):"],
        "wrong",
        "(5, 11, −3) is outside the box.",
    ),
    (
        "box-example-2",
        ["P(t) = (1 + t/2, 3 + t, 5 - t)", "On the face y = 0 (t < 0, behind the start):"],
        "follows",
        "",
    ),
    (
        "box-example-2",
        ["P(t) = (1 + t/2, 3 + t, 5 - t)", "On the face z = 0 (t < 0):"],
        "wrong",
        "5 < 0 is not true.",
    ),
    # "the first root" is the smaller root; "the ray starts inside" is about the start
    (
        "sphere-exercise-i",
        [
            "4t² − 8t − 5 = 0",
            "t = −1/2",
            "t = 5/2",
            "The first root is negative, so the ray starts inside the sphere",
        ],
        "follows",
        "",
    ),
    (
        "sphere-exercise-i",
        ["4t² − 8t − 5 = 0", "t = −1/2", "t = 5/2", "The second root is negative"],
        "wrong",
        "5/2 is positive, not negative.",
    ),
    (
        "sphere-exercise-i",
        ["The ray starts outside the sphere"],
        "wrong",
        "(0, 0, −3) is inside the sphere.",
    ),
    (
        "sphere-exercise-i",
        ["P(5/2) = (5/2, 5/2, 2)", "which is inside the sphere"],
        "wrong",
        "(5/2, 5/2, 2) is on the sphere.",
    ),
    # a sentence about the line, not a point, claims no location
    (
        "box-example-2",
        ["P(5) = (7/2, 8, 0)", "It is inside the box while t is between 5 and 7"],
        "note",
        "",
    ),
    # the discriminant a heading names is its quadratic's, whatever value came last
    (
        "sphere-exercise-ii",
        [
            "P₀·v = 8",
            "48t² + 16t + 1 = 0",
            "The discriminant is positive, so there are two solutions:",
        ],
        "follows",
        "",
    ),
    (
        "sphere-exercise-ii",
        [
            "P₀·v = 8",
            "48t² + 16t + 1 = 0",
            "The discriminant is negative, so there is no solution:",
        ],
        "wrong",
        "64 is positive, not negative.",
    ),
    # the entry and the exit, named
    (
        "box-example-2",
        ["t_in = 5", "t_out = 7", "Both are ahead of the start (t > 0)"],
        "follows",
        "",
    ),
    (
        "box-example-2",
        ["t_in = 5", "t_out = 7", "The entry is behind the start"],
        "wrong",
        "Not every root is behind the start: t = 5 ≥ 0.",
    ),
    # after "starts inside … and leaves it through the edge", the edge is where it leaves
    (
        practice.problem("box", "hard", 3, 3).id,
        [
            "The ray starts inside the box and leaves it through the edge where y = 5 and z = 0 meet at (-2, 5, 0)"
        ],
        "follows",
        "",
    ),
    (
        practice.problem("box", "hard", 3, 3).id,
        [
            "The ray starts inside the box and leaves it through the edge where y = 5 and z = 0 meet at (-2, 4, 1)"
        ],
        "wrong",
        "(-2, 4, 1) is on the line (at t = 0) but is not where it meets the box: that is at (−2, 0, 5) and (−2, 5, 0). (−2, 4, 1) is inside the box, not on its surface.",
    ),
    (
        "box-example-2",
        ["t_in = 7"],
        "wrong",
        "t_in is where the line enters the box, the largest t at which it enters a pair of faces: 5, not 7.",
    ),
]


@pytest.mark.parametrize(("exercise", "lines", "verdict", "why"), SUBJECTS)
def test_a_claim_is_judged_about_its_own_subject(exercise, lines, verdict, why):
    check = check_exercise_working(exercise, "\n".join(lines))
    last = check.lines[-1]
    assert [c.verdict for c in check.lines[:-1]] == ["follows"] * (len(lines) - 1)
    assert (last.verdict, last.why() if verdict == "wrong" else "") == (verdict, why)


# ----- what a student types inside sentences --------------------------------------------------

READ = [
    ("sphere-example", ["t^2 - 3t + 2 = 0", "t = (3 +/- 1)/2"], ["follows", "follows"]),
    ("sphere-example", ["t^2 - 3t + 2 = 0", "t = (3 +/- 2)/2"], ["follows", "wrong"]),
    ("sphere-example", ["the ray's start is (-3, 0, 0)"], ["follows"]),
    ("plane-example", ["Collect the terms in t:", "3t - 2 = 0"], ["note", "follows"]),
    ("sphere-example", ["t₁ = 1, t₂ = 2"], ["follows"]),
    ("box-exercise", ["0 <= y <= 10, t in [-3, 7]"], ["follows"]),
    ("box-exercise", ["0 ≤ y ≤ 10, t ∈ [−3, 8]"], ["wrong"]),
    ("box-exercise", ["since 0 ≤ 3 ≤ 4 the ray is between the faces"], ["follows"]),
    ("box-exercise", ["since 0 ≤ 5 ≤ 4 the ray is between the faces"], ["wrong"]),
    ("reflect-sphere-example-1", ["L is the unit vector along −v (‖v‖ = √3)"], ["follows"]),
    ("reflect-sphere-example-1", ["L is the unit vector along −v (‖v‖ = 3)"], ["wrong"]),
]


@pytest.mark.parametrize(("exercise", "lines", "verdicts"), READ)
def test_maths_in_a_sentence_is_read_where_it_can_be(exercise, lines, verdicts):
    check = check_exercise_working(exercise, "\n".join(lines))
    assert [c.verdict for c in check.lines] == verdicts


def test_an_interval_slip_names_the_right_interval():
    found = _verdicts("box-exercise", ["0 ≤ y ≤ 10, t ∈ [−3, 8]"])
    assert found == [
        ("wrong", "The line is between the faces y = 0 and y = 10 while t is in [−3, 7].")
    ]


@pytest.mark.parametrize("typed", ["≤", "<="])
def test_an_unread_relation_is_named_as_typed(typed):
    found = _verdicts("reflect-example", [f"1 {typed} n·v {typed} 4 {typed}"])
    assert found[0][0] == "unread"
    assert f"'{typed}' with nothing after it" in found[0][1]


def test_the_answer_of_a_sphere_working_has_every_point_stated():
    lines = [
        "t^2 - 3t + 2 = 0",
        "t = 1",
        "t = 2",
        "P(1) = (-2, 1, 0)",
        "P(2) = (-1, 2, 0)",
        "the first intersection is at (-2, 1, 0)",
    ]
    check = check_exercise_working("sphere-example", "\n".join(lines))
    assert check.answer_text == "(-2, 1, 0), (-1, 2, 0), first (-2, 1, 0)"
    assert check.answer.status == "right"


def test_a_role_at_the_end_of_a_line_goes_to_the_next_lines_point():
    lines = [
        "The line enters the box through z = 0 at",
        "P(5) = (7/2, 8, 0)",
        "and leaves it through y = 10 at",
        "P(8) = (5, 11, -3)",
    ]
    check = check_exercise_working("box-example-2", "\n".join(lines))
    assert [c.verdict for c in check.lines] == ["follows", "follows", "follows", "wrong"]
    assert check.lines[3].why() == (
        "(5, 11, -3) is on the line (at t = 8) but is not where it meets the box: that is at (7/2, 8, 0) and (9/2, 10, −2)."
    )
    assert check.answer_text == "enters (7/2, 8, 0), leaves (5, 11, -3)"


def test_a_triangles_normal_the_other_way_is_named_not_a_crash():
    """n = (16, 0, 16) for a triangle whose (B − A) × (C − A) is (−16, 0, −16): the sentence had
    the triangle's plane equation to show, which it has none of ('internal error (TypeError)'
    in --working, the tutor and a whole --batch)."""
    report = check_exercise_working("practice-triangle-notes-s5-1", "n = (16, 0, 16)")
    (line,) = report.lines
    assert (line.verdict, line.why()) == (
        "wrong",
        "(16, 0, 16) points the other way: the normal is n = (B − A) × (C − A) = (−16, 0, −16),"
        " the corners taken in their order, and the front is the side it points to.",
    )


def test_a_met_point_said_outside_a_shape_with_no_inside_is_wrong():
    """'(1, 4, 1), which is outside the triangle' where the ray meets the triangle at (1, 4, 1)
    was a note (only a box or a sphere had a where): a point the ray meets is on the shape."""
    report = check_exercise_working(
        "practice-triangle-notes-s5-1", "(1, 4, 1), which is outside the triangle"
    )
    (line,) = report.lines
    assert (line.verdict, line.why()) == (
        "wrong",
        "(1, 4, 1) is on the triangle: the ray meets it there.",
    )
    said_on = check_exercise_working("practice-triangle-notes-s5-1", "(1, 4, 1) is on the triangle")
    assert [c.verdict for c in said_on.lines] == ["follows"]
