"""Follow-through from an equation's own solutions: a student who goes from a slipped equation in
t straight to the point (no ``t = …`` line) is judged on that equation's solutions, so the slip
is marked once, on the equation; and a line that follows partly from the student's own values
says so rather than calling itself true of the problem."""

from __future__ import annotations

from solver.check.working import check_exercise_working

OWN = "Follows from your line {} (judged on your own values from there)."


def test_a_point_from_a_slipped_linear_equation_follows_from_it():
    text = (
        "x = 1 + t, y = 0, z = -2t\n(1+t) + 2(0) - (-2t) - 3 = 0\n3t = 3\nP = (2, 0, -2), behind\n"
    )
    check = check_exercise_working("plane-example", text)
    assert [c.verdict for c in check.lines] == ["follows", "follows", "wrong", "follows"]
    assert check.first_wrong == 3
    assert check.lines[3].why() == OWN.format(3)


def test_points_from_a_slipped_quadratic_follow_from_its_roots():
    text = (
        "x = -3 + t, y = t, z = 0\n(-3 + t)^2 + t^2 = 5\n2t^2 - 8t + 6 = 0\n"
        "P = (-2, 1, 0) and (0, 3, 0)\n"
    )
    check = check_exercise_working("sphere-example", text)
    assert [c.verdict for c in check.lines] == ["follows", "follows", "wrong", "follows"]
    assert check.lines[3].why() == OWN.format(3)


def test_a_point_the_slipped_equation_does_not_give_is_still_wrong():
    text = "x = 1 + t, y = 0, z = -2t\n3t = 3\nP = (3, 0, -4), behind\n"
    check = check_exercise_working("plane-example", text)
    assert [c.verdict for c in check.lines] == ["follows", "wrong", "wrong"]


def test_a_t_line_still_comes_before_the_equation_it_solves():
    text = "x = 1 + t, y = 0, z = -2t\n3t = 3\nt = 2\nP = (3, 0, -4), behind\n"
    check = check_exercise_working("plane-example", text)
    assert check.lines[3].verdict == "follows"
    assert check.lines[3].why() == OWN.format(3)
