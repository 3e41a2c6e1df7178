"""A slip is found on the line where it happens: a t that does not solve the student's own
right equation, though it be a t of the problem (a box's other face planes); a plane the
shape's working visits beside its surface (a cylinder's cap) is a new equation, not a slip; a
point worked out at a t rounded too early is wrong on its own line, and the lines that say it
again follow from it."""

from __future__ import annotations

import pytest

from solver import api
from solver.check.engine import solved
from solver.check.working import check_exercise_working, check_working

BOX_RAY = "P(t) = (8 - t, 7 - t, 6 - t)\n"
CYLINDER = {
    "ray": "(3,0,1)+t(-1,0,1)",
    "cylinder": "from (0,0,0) to (0,0,4) radius 2",
}


def _lines(check) -> list[tuple[str, str]]:
    return [(c.verdict, c.why()) for c in check.lines]


@pytest.mark.parametrize(
    ("exercise", "text", "why"),
    [
        # −3 and 8 are where the line crosses y = 10 and x = 0: not solutions of 8 − t = 5
        ("box-exercise", BOX_RAY + "8 - t = 5\nt = -3\n", "t = 3, not -3: the sign is wrong."),
        (
            "box-exercise",
            BOX_RAY + "8 - t = 5\nt = 8\n",
            "t = 8 does not solve the equation: its solution is t = 3.",
        ),
        (
            "box-exercise",
            BOX_RAY + "8 - t = 0\nt = 3\n",
            "t = 3 does not solve the equation: its solution is t = 8.",
        ),
        (
            "box-example-2",
            "P(t) = (1 + 0.5t, 3 + t, 5 - t)\nz = 0: 5 - t = 0\nt = 7\n",
            "t = 7 does not solve the equation: its solution is t = 5.",
        ),
    ],
)
def test_a_t_of_another_face_after_a_right_equation_is_a_slip(exercise, text, why):
    check = check_exercise_working(exercise, text)
    assert check.first_wrong == 3
    assert _lines(check)[2] == ("wrong", why)


def test_after_a_wrong_equation_a_true_t_is_still_true():
    text = "x = 1 + t, y = 0, z = -2t\n(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 3\nt = 2/3\n"
    check = check_exercise_working("plane-example", text)
    assert [c.verdict for c in check.lines] == ["follows", "follows", "wrong", "follows"]


def test_the_box_slip_is_marked_once_and_the_rest_follows():
    text = BOX_RAY + "8 - t = 5\nt = -3\nP(-3) = (11, 10, 9)\n6 - t = 0\nt = 6\nP(6) = (2, 1, 0)\n"
    text += "t_in = -3, t_out = 6\nenters (11, 10, 9), leaves (2, 1, 0)\n"
    check = check_exercise_working("box-exercise", text)
    assert [c.line for c in check.lines if c.verdict == "wrong"] == [3]
    assert (
        check.lines[7].why() == "Follows from your line 3 (judged on your own values from there)."
    )


@pytest.mark.parametrize(
    "caps",
    [
        "On the top cap z = 4:\n1 + t = 4\nt = 3\nP(3) = (0, 0, 4)\n",
        "top cap z = 4: 1 + t = 4, t = 3\n1 + t = 0\nt = -1\n",  # and the base cap, off its disc
    ],
)
def test_a_cylinders_cap_equation_is_a_new_equation_not_a_slip(caps):
    text = "P(t) = (3 - t, 0, 1 + t)\n(3 - t)^2 = 4\nt^2 - 6t + 5 = 0\nt = 1 or t = 5\n" + caps
    check = check_working(api.solve_text("cylinder", **CYLINDER), text)
    assert check.first_wrong is None
    assert all(c.verdict == "follows" for c in check.lines)


def test_a_point_at_a_t_rounded_too_early_is_wrong_where_it_is_worked_out():
    text = "(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 2\nt = 0.67\nP(0.67) = (1.67, 0, -1.34)\n"
    text += "so the point is (1.67, 0, -1.34), behind\n"
    check = check_exercise_working("plane-example", text)
    assert [c.verdict for c in check.lines] == ["follows"] * 3 + ["wrong", "follows"]
    assert check.lines[3].findings[0].key == "rounded-early"
    assert check.lines[3].why() == (
        "(1.67, 0, -1.34) is worked out from a value rounded on line 3; it should be "
        "(5/3, 0, −4/3). Keep exact values (or more digits) until the end, and round once."
    )
    assert (
        check.lines[4].why() == "Follows from your line 4 (judged on your own values from there)."
    )


def test_each_root_rounded_too_early_is_judged_by_its_own_point():
    """(1.76, −1.62, 2.24) is off P((7 − √13)/9) ≈ (1.753, −1.623, 2.247) to two places; the
    other point, (3.36, −0.82, 0.64), is the true one to the digits written."""
    solution = api.solve_text(
        "sphere", ray="(1,-2,3)+t(2,1,-2)", sphere="(x-1)^2+(y-1)^2+(z-1)^2=9"
    )
    text = "9t^2 - 14t + 4 = 0\nt = (14 ± √52)/18\nt = 0.38 or t = 1.18\n"
    text += "P(0.38) = (1.76, -1.62, 2.24)\nP(1.18) = (3.36, -0.82, 0.64)\n"
    text += "first hit at (1.76, -1.62, 2.24)\n"
    check = check_working(solution, text)
    assert [c.verdict for c in check.lines] == ["follows"] * 3 + ["wrong"] + ["follows"] * 2
    assert check.lines[3].findings[0].key == "rounded-early"
    assert (
        check.lines[5].why() == "Follows from your line 4 (judged on your own values from there)."
    )


@pytest.mark.parametrize(
    ("exercise", "lines", "why"),
    [
        (
            "reflect-example",
            "n = (0, -1, 0)\nL = (-1/√6, -1/√6, -2/√6)\nn·L = -1/√6\n",
            "n·L = 0(−1/√6) − 1(−1/√6) + 0(−2/√6) = 1/√6, not -1/√6.",
        ),
        (
            "reflect-exercise",
            "n = (-2/√5, 0, 1/√5)\nL = -v\nL = (-1/2, 1/√2, -1/2)\nn·L = 1/√5\n",
            "n·L = −(2/√5)(−1/2) + 0(1/√2) + (1/√5)(−1/2) = 1/(2√5), not 1/√5.",
        ),
    ],
)
def test_with_the_other_normal_n_dot_l_is_judged_by_the_students_own_n(exercise, lines, why):
    """n of the other sign is right (R = 2(n·L)n − L is the same with −n), so n·L is judged
    against their n: the problem's n·L is not right for it, and the products shown are theirs."""
    check = check_exercise_working(exercise, lines)
    assert check.first_wrong == len(lines.splitlines())
    assert check.lines[-1].why() == why


def test_with_the_other_normal_the_working_reaches_the_right_r():
    text = "n = (0, -1, 0)\nL = (-1/√6, -1/√6, -2/√6)\nn·L = 1/√6\nR = 2(n·L)n - L\n"
    check = check_exercise_working("reflect-example", text + "R = (1/√6, -1/√6, 2/√6)\n")
    assert [c.verdict for c in check.lines] == ["follows"] * 5
    assert check.answer.correct


def test_a_box_exit_at_the_students_own_wrong_t_follows_from_it():
    text = BOX_RAY + "x = 5: 8 - t = 5\nt = 3\nP(3) = (5, 4, 3)\nz = 0: 6 - t = 0\nt = 5\n"
    text += "P(5) = (3, 2, 1)\nenters (5, 4, 3), leaves (3, 2, 1)\n"
    check = check_exercise_working("box-exercise", text)
    assert [c.line for c in check.lines if c.verdict == "wrong"] == [6]
    assert (
        check.lines[7].why() == "Follows from your line 7 (judged on your own values from there)."
    )


@pytest.mark.parametrize(
    ("solution", "text", "wrong"),
    [
        (  # n divided by ‖v‖: marked on its line; n·L = 6/14 is right for that n
            ("exercise", "reflect-sphere-example-2"),
            "P = (2 - t, 10 - 3t, 15 - 2t)\n7t^2 - 62t + 136 = 0\nt = 4 or t = 34/7\n"
            "P(4) = (-2, -2, 7)\nfirst hit at (-2, -2, 7)\nL = (1, 3, 2)/√14\n"
            "n = (-2, -2, 7)/√14\nn.L = 6/14\nR = 2(n.L)n - L\nR = (-0.725, -1.260, 1.069)\n",
            [7],
        ),
        (  # L not a unit vector: marked on its line; n·L = 1 is right for that L
            ("reflect", {"ray": "(-1,0,1)+t(1,1,0)", "box": "x=0,x=2,y=0,y=2,z=0,z=2"}),
            "P(t) = (-1 + t, t, 1)\n-1 + t = 0\nt = 1\nP(1) = (0, 1, 1)\nn = (-1, 0, 0)\n"
            "L = (-1, -1, 0)\nn.L = 1\nR = 2(n.L)n - L\n"
            "R = (-2, 0, 0) - (-1, -1, 0) = (-1, 1, 0)\n",
            [6],
        ),
        (  # P − C with a slip, then that n made a unit vector
            ("normal", {"sphere": "(x-1)^2+(y-2)^2+(z+1)^2=9", "point": "(3,3,1)"}),
            "n = P - C = (3, 3, 1) - (1, 2, -1) = (2, 1, 0)\n|n| = √(4 + 1) = √5\n"
            "n = (2/√5, 1/√5, 0)\n",
            [1],
        ),
    ],
)
def test_a_vector_slip_is_marked_once_and_what_is_worked_from_it_follows(solution, text, wrong):
    how, given = solution
    if how == "exercise":
        check = check_exercise_working(given, text)
    else:
        check = check_working(api.solve_text(how, **given), text)
    assert [c.line for c in check.lines if c.verdict == "wrong"] == wrong


def test_the_true_point_after_a_t_off_in_its_last_digit_is_right():
    """t = 1.179 for (7 + √13)/9 ≈ 1.1784 is wrong on its line; (3.357, −0.821, 0.643), the
    true point to the digits written (as the answer checker takes it), is right after it, and
    so is P(1.179) worked out from the student's own t."""
    solution = api.solve_text(
        "sphere", ray="(1,-2,3)+t(2,1,-2)", sphere="(x-1)^2+(y-1)^2+(z-1)^2=9"
    )
    start = "9t^2 - 14t + 4 = 0\nt = 0.377 or t = 1.179\n"
    for point in ("(3.357, -0.821, 0.643)", "(3.358, -0.821, 0.642)"):
        check = check_working(solution, start + f"P(1.179) = {point}\n")
        assert [c.verdict for c in check.lines] == ["follows", "wrong", "follows"]
    check = check_working(solution, start + "P(1.179) = (3.5, -0.821, 0.642)\n")
    assert check.lines[2].verdict == "wrong"


@pytest.mark.parametrize(
    ("formula", "code"),
    [("R = 2(n.L)n + L", "reflected-sign.n-dot-l"), ("R = L - 2(n.L)n", "reflected-sign")],
)
def test_r_written_as_a_wrong_formula_has_the_answer_checkers_code(formula, code):
    text = f"n = (0, 1, 0)\nL = -v = (-1/√6, -1/√6, -2/√6)\nn.L = -1/√6\n{formula}\n"
    check = check_exercise_working("reflect-example", text)
    assert check.lines[3].verdict == "wrong"
    assert [f.mistake for f in check.lines[3].findings] == [code]


@pytest.mark.parametrize(
    ("exercise", "given", "lines", "verdicts", "why"),
    [
        (  # 144 − 180 for 144 + 180: the slip is the discriminant, and the miss follows from it
            ("exercise", "sphere-exercise-i"),
            "6t^2 - 12t - 7.5 = 0\nt = (12 ± √(144 - 180))/12\n",
            "no real roots so the ray does not intersect the sphere\n",
            ["follows", "wrong", "follows"],
            "Δ = 324, not −36.",
        ),
        (
            ("sphere", {"ray": "(0,5,0)+t(1,0,0)", "sphere": "x^2+y^2+z^2=1"}),
            "t^2 + 24 = 0\nt = (0 ± √(0 - 96))/2\n",
            "so the ray misses the sphere\n",
            ["follows", "follows", "follows"],
            "Right: this is true of the problem.",
        ),
    ],
)
def test_a_negative_discriminant_in_the_formula_is_judged_not_unread(
    exercise, given, lines, verdicts, why
):
    how, what = exercise
    solution = solved(what)[1] if how == "exercise" else api.solve_text(how, **what)
    check = check_working(solution, given + lines)
    assert [c.verdict for c in check.lines] == verdicts
    assert check.lines[1].why() == why
    assert check.answer.correct is (verdicts == ["follows"] * 3)  # the miss said, right or not


@pytest.mark.parametrize(
    "lines",
    [
        "the plane is z = 0\n2 - 2t = 0\nt = 1\n",  # z(t) = 0 in the triangle's plane z = 0
        "P(t) = (t, t, 2 - 2t)\nn = (0, 0, 16)\nn.(P(t) - A) = 0\n16(2 - 2t) = 0\nt = 1\n",
    ],
)
def test_a_triangles_plane_equation_in_t_is_its_equation(lines):
    solution = api.solve_text(
        "triangle", ray="(0,0,2)+t(1,1,-2)", triangle="(0,0,0), (4,0,0), (0,4,0)"
    )
    check = check_working(solution, lines + "the ray hits the triangle at (1, 1, 0)\n")
    assert all(c.verdict == "follows" for c in check.lines)
    assert check.answer.correct


@pytest.mark.parametrize(
    ("text", "verdicts"),
    [
        (  # a, b and c named from ‖v‖² and P0·v, with no quadratic line: b² − 4ac reads them
            "|v|^2 = 2, P0.v = -3, |P0|^2 = 9, r^2 = 5\na = 2, b = -6, c = 4\n"
            "b^2 - 4ac = 36 - 32 = 4\nt = (6 +/- 2)/4\nt = 1 or t = 2\n",
            ["follows"] * 5,
        ),
        (  # c wrong: b² − 4ac and the miss follow from the student's own a, b, c
            "a = 2, b = -6, c = 5\nb^2 - 4ac = 36 - 40 = -4\nso the ray misses the sphere\n",
            ["wrong", "follows", "follows"],
        ),
    ],
)
def test_the_students_own_a_b_c_are_what_b2_4ac_is_worked_from(text, verdicts):
    check = check_exercise_working("sphere-example", text)
    assert [c.verdict for c in check.lines] == verdicts


@pytest.mark.parametrize(
    "ending",
    ["enters (0.5, 0, 4), leaves (0.5, 0, 0)\n", ""],  # said, or only the two P(t) lines
)
def test_a_cylinder_met_through_both_caps_has_both_points_as_its_answer(ending):
    solution = api.solve_text(
        "cylinder", ray="(0.5, 0, 6) + t(0, 0, -1)", cylinder="from (0,0,0) to (0,0,4) radius 2"
    )
    text = "P(t) = (0.5, 0, 6 - t)\n6 - t = 4\nt = 2\nP(2) = (0.5, 0, 4)\n6 - t = 0\nt = 6\n"
    check = check_working(solution, text + "P(6) = (0.5, 0, 0)\n" + ending)
    assert check.answer.correct and check.exit_code == 0


def test_a_list_of_face_crossings_after_one_faces_equation_is_not_a_slip():
    """More t than the equation before has roots list the faces' crossings (x = 5 at t = 3,
    x = 0 at t = 8): true of the problem; one t that does not solve it is still a slip."""
    text = BOX_RAY + "8 - t = 5, t = 3\nt_x1 = 3, t_x2 = 8\n"
    assert [c.verdict for c in check_exercise_working("box-exercise", text).lines] == [
        "follows"
    ] * 3
    text = BOX_RAY + "8 - t = 5\nt = 8\n"
    assert check_exercise_working("box-exercise", text).first_wrong == 3
