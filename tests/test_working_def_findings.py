"""The tester's findings D, E and G's last (/tmp/tester2/findings-open.md), each pinned with its
verdicts and sentences. D: a slip is marked once — the triangle's wrong edge test AB = −128
makes "(1, 4, 1) is outside" follow from it, and "so the ray does not hit" follow from that. E:
the working's final answer is ``raysolve check``'s verdict on its last line's claim ("(1, 4, 1),
which is outside the triangle" is a miss claimed, Not right, in both). G: a cylinder's n is
judged against the cylinder's normals at its points (a cap's ±u/‖u‖), not "cannot be checked"."""

from solver.check import check_exercise
from solver.check.feedback import headline
from solver.check.working.api import check_exercise_working

TRIANGLE = "practice-triangle-notes-s5-1"
CYLINDER = "practice-cylinder-notes-s3-1"
SLIP = "n = (-16, 0, -16)\nt = 1\nP(1) = (1, 4, 1)\nAB = -128 < 0\n"


def _lines(check) -> list[tuple[str, str]]:
    return [(line.verdict, line.why()) for line in check.lines]


def test_d_a_slip_in_an_edge_test_is_marked_once():
    text = SLIP + "so (1, 4, 1) is outside the triangle\nso the ray does not hit the triangle\n"
    check = check_exercise_working(TRIANGLE, text)
    assert _lines(check)[3:] == [
        ("wrong", "AB = 128, not -128."),
        ("follows", "Follows from your line 4 (judged on your own values from there)."),
        ("follows", "Follows from your line 5 (judged on your own values from there)."),
    ]
    assert check.first_wrong == 4
    assert check.answer is not None and check.answer.score == 0


def test_d_a_right_edge_test_leaves_outside_wrong():
    text = "n = (-16, 0, -16)\nt = 1\nP(1) = (1, 4, 1)\nso (1, 4, 1) is outside the triangle\n"
    check = check_exercise_working(TRIANGLE, text)
    assert _lines(check)[3] == (
        "wrong",
        "(1, 4, 1) is on the triangle: the ray meets it there.",
    )


def test_e_the_final_answer_is_checks_verdict_on_the_last_line():
    last = "(1, 4, 1), which is outside the triangle"
    check = check_exercise_working(TRIANGLE, "n = (-16, 0, -16)\nt = 1\nP(1) = (1, 4, 1)\n" + last)
    alone = check_exercise(TRIANGLE, last)
    assert _lines(check)[3] == ("wrong", "(1, 4, 1) is on the triangle: the ray meets it there.")
    assert (check.answer.correct, check.answer.score) == (alone.correct, alone.score) == (False, 0)
    assert headline(check.answer) == headline(alone) == "Not right. The answer is (1, 4, 1)."


def test_e_a_slab_step_last_does_not_hide_the_points_found():
    text = "P(3) = (5, 4, 3)\nP(6) = (2, 1, 0)\nP(7) = (1, 0, -1), which is outside the box\n"
    check = check_exercise_working("box-exercise", text)
    assert [line.verdict for line in check.lines] == ["follows"] * 3
    assert check.answer.score == 1


def test_g_a_cylinders_normal_is_judged():
    right = check_exercise_working(CYLINDER, "n = (1, 0, 0)\n")  # the top cap's, at (3, −2, 1)
    assert _lines(right) == [("follows", "Right: this is true of the problem.")]
    wrong = check_exercise_working(CYLINDER, "n = (0, 1, 0)\n")
    assert _lines(wrong) == [("wrong", "n = (−1, 0, 0), not (0, 1, 0).")]
