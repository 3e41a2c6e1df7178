# ruff: noqa: E501  (a table of the exact sentences, one a line, is easier to read unwrapped)
"""Typical slips, at least five for every kind of problem: each makes the line it is on the first
wrong one, with a sentence that names the slip in the notes' terms; and after a slip the lines
that follow from the student's own values are marked 'follows' (follow-through, as Andes does)."""

from __future__ import annotations

import pytest

from solver.check.working import check_exercise_working

# (exercise, the working, the first wrong line, its reason)
PLANE_SLIPS = [
    (
        "plane-example",
        ["x = 1 + t, y = 0, z = -2t", "(1 + t) + 2(0) - (2t) - 3 = 0"],
        2,
        "With z = −2t, the term −z is 2t, not −2t.",
    ),
    (
        "plane-example",
        ["(1 + t) + 2(0) - (-2t) = 0"],
        1,
        "The plane's constant −3 is missing: x + 2y − z − 3 = 0.",
    ),
    (
        "plane-example",
        ["(1 + t) + 2(0) - (-2t) - 3 = 0", "3t = -2"],
        2,
        "−2 was moved to the other side without changing its sign.",
    ),
    (
        "plane-example",
        ["(1 + t) + 2(0) - (-2t) - 3 = 0", "3t = 2", "t = 3/2"],
        3,
        "Divide both sides by 3: t = 2/3, not 3/2.",
    ),
    (
        "plane-example",
        ["3t = 2", "t = 2/3", "z = -2(2/3) = 4/3"],
        3,
        "At t = 2/3, z = −4/3, not 4/3.",
    ),
    (
        "plane-example",
        ["t = 2/3", "P = (5/3, 0, 4/3)"],
        2,
        "P = (5/3, 0, −4/3): its z-coordinate is −4/3, not 4/3.",
    ),
    (
        "plane-example",
        ["n = (1, 2, -1)", "n·v = (1, 2, -1)·(1, 0, -2) = -1"],
        2,
        "n·v = 1(1) + 2(0) − 1(−2) = 3, not -1.",
    ),
    (
        "plane-example",
        ["n·v = 3", "so it hits the front"],
        2,
        "n·v = 3 is positive, so the ray hits the plane from behind, not from the front.",
    ),
    (
        "plane-example",
        ["n = (-1, -2, 1)"],
        1,
        "(-1, -2, 1) points the other way: the normal of x + 2y − z − 3 = 0 is read from its coefficients, n = (1, 2, −1), and the front of the plane is the side it points to.",
    ),
    (
        "plane-exercise-1",
        ["x = 5 + t, y = 5 + 3t, z = 5 + 2t"],
        1,
        "The ray P = (5, 5, 5) + t(1, 3, −2) has z = 5 − 2t, not 5 + 2t: each coordinate is the start's plus t times the direction's.",
    ),
    ("plane-exercise-1", ["5 - 2t = 0", "t = -5/2"], 2, "t = 5/2, not -5/2: the sign is wrong."),
]
BOX_SLIPS = [
    (
        "box-exercise",
        ["P(t) = (8 + t, 7 - t, 6 - t)"],
        1,
        "The ray P = (8, 7, 6) + t(−1, −1, −1) has x = 8 − t, not 8 + t: each coordinate is the start's plus t times the direction's.",
    ),
    (
        "box-exercise",
        ["P(t) = (8 - t, 7 - t, 6 - t)", "8 - t = 6"],
        2,
        "The x-faces of the box are x = 0 and x = 5; 6 is not one of them.",
    ),
    (
        "box-exercise",
        ["P(t) = (8 - t, 7 - t, 6 - t)", "7 - t = 5"],
        2,
        "On the face x = 5, the x-coordinate is what equals it: 8 − t, not 7 − t.",
    ),
    (
        "box-exercise",
        ["8 - t = 5", "t = 13"],
        2,
        "5 was moved to the other side without changing its sign.",
    ),
    (
        "box-exercise",
        ["t = 3", "P(3) = (5, 4, 4)"],
        2,
        "P(3) = (5, 4, 3): its z-coordinate is 3, not 4.",
    ),
    (
        "box-exercise",
        ["P(7) = (1, 0, -1) which is inside the box"],
        1,
        "(1, 0, −1) is outside the box.",
    ),
    (
        "box-exercise",
        ["P(3) = (5, 4, 3) which is inside the box"],
        1,
        "(5, 4, 3) is on an edge of the box (on two of its faces).",
    ),
    (
        "box-exercise",
        ["enters (2, 1, 0), leaves (5, 4, 3)"],
        1,
        "Entry and exit are swapped: the ray enters at (5, 4, 3) (t = 3) and leaves at (2, 1, 0) (t = 6); it enters at the smaller t.",
    ),
    (
        "box-exercise",
        ["it could hit the box at x = 0 or y = 0 or z = 0"],
        1,
        "With v = (−1, −1, −1) and the ray's start, the first face it can cross on each axis is "
        "x = 5, y = 0, z = 3; x = 0, z = 0 is not (each such face is behind the start, or met "
        "only after the other face of its axis).",
    ),
    ("box-exercise", ["the ray misses the box"], 1, "The ray does meet the box: at (5, 4, 3)."),
    (
        "box-example-1",
        ["P(4) = (5, 2, -2) which is inside the box"],
        1,
        "(5, 2, −2) is on an edge of the box (on two of its faces).",
    ),
]
SPHERE_SLIPS = [
    (
        "sphere-example",
        ["(-3 + t)² + t² + 0² = 5", "9 + t² + t² = 5"],
        2,
        "(−3 + t)² was expanded as 9 + t²; it is 9 − 6t + t².",
    ),
    (
        "sphere-example",
        ["(-3 + t)² + t² + 0² = 5", "9 + 6t + t² + t² = 5"],
        2,
        "(−3 + t)² was expanded as 9 + 6t + t²; it is 9 − 6t + t².",
    ),
    (
        "sphere-example",
        ["9 - 6t + t² + t² = 5", "2t² - 6t + 14 = 0"],
        2,
        "5 was moved to the other side without changing its sign.",
    ),
    (
        "sphere-example",
        ["2t² - 6t + 4 = 0", "t = (6 ± √(36 - 32))/2"],
        2,
        "The quadratic formula divides by 2a = 4, not 2.",
    ),
    (
        "sphere-example",
        ["2t² - 6t + 4 = 0", "t = (-6 ± √(36 - 32))/4"],
        2,
        "The quadratic formula starts with −b = 6, not −6.",
    ),
    (
        "sphere-example",
        ["2t² - 6t + 4 = 0", "t = (6 ± √(36 + 32))/4"],
        2,
        "Under the square root is b² − 4ac = 4, not 68.",
    ),
    (
        "sphere-example",
        ["2t² - 6t + 4 = 0", "(t + 1)(t + 2) = 0"],
        2,
        "The signs in the brackets are the wrong way round: this gives t = −2, t = −1, but the solutions are t = 1, t = 2.",
    ),
    (
        "sphere-example",
        ["2t² - 6t + 4 = 0", "t = -1, t = -2"],
        2,
        "t = -1, -2 has the signs the wrong way round: the solutions are t = 1, t = 2.",
    ),
    (
        "sphere-example",
        ["t = 1, t = 2", "P(1) = (-3, 0, 0) + 1(1, 1, 0) = (-2, 1, 1)"],
        2,
        "P(1) = (−2, 1, 0): its z-coordinate is 0, not 1.",
    ),
    (
        "sphere-example",
        ["t = 1, t = 2", "the first intersection is at the point (-1, 2, 0)"],
        2,
        "The ray starts at (−3, 0, 0) and meets (−2, 1, 0) first; (-1, 2, 0) is further along.",
    ),
    ("sphere-example", ["‖v‖² = 1"], 1, "‖v‖² = 1² + 1² + 0² = 2, not 1."),
    (
        "sphere-example",
        ["2t² + 2(3)t + 9 - 5 = 0"],
        1,
        "The ray meets the sphere where ‖v‖²t² + 2(P₀·v)t + ‖P₀‖² − r² = 0: 2(P₀·v) is −6, not 6.",
    ),
    (
        "sphere-exercise-ii",
        [
            "48t² + 16t + 1 = 0",
            "t = -1/4, t = -1/12",
            "so the ray meets the sphere at (0, 0, -1) first",
        ],
        3,
        "The ray meets nothing ahead of its start, so there is no first point; (0, 0, -1) is behind it.",
    ),
]
REFLECT_SLIPS = [
    (
        "reflect-example",
        ["R = 2(n·L)n + L"],
        1,
        "R = 2(n·L)n + L has the sign of L the wrong way round: R = 2(n·L)n − L.",
    ),
    (
        "reflect-example",
        ["R = L - 2(n·L)n"],
        1,
        "R = L - 2(n·L)n is −R: the notes' formula is R = 2(n·L)n − L.",
    ),
    (
        "reflect-example",
        ["R = (n·L)n - L"],
        1,
        "R = (n·L)n - L has lost the factor 2: R = 2(n·L)n − L.",
    ),
    (
        "reflect-example",
        ["R = 2(n·v)n - v"],
        1,
        "R = 2(n·v)n - v uses v where the formula has L = −v/‖v‖: R = 2(n·L)n − L.",
    ),
    (
        "reflect-example",
        ["L = v = (1/√6, 1/√6, 2/√6)"],
        1,
        "(1/√6, 1/√6, 2/√6) points along v, away from the light: L points towards the light, L = −v/‖v‖ = (−1/√6, −1/√6, −2/√6).",
    ),
    (
        "reflect-example",
        ["n = (0, 1, 0)", "L = -v = (-1/√6, -1/√6, -2/√6)", "n·L = 1/√6"],
        3,
        "n·L = 0(−1/√6) + 1(−1/√6) + 0(−2/√6) = −1/√6, not 1/√6.",
    ),
    (
        "reflect-example",
        ["R = (1/√6, -1/√6, -2/√6)"],
        1,
        "R = (1/√6, −1/√6, 2/√6): its z-component is 2/√6, not -2/√6.",
    ),
    (
        "reflect-example",
        ["R = (1/√6, 1/√6, 2/√6)"],
        1,
        "(1/√6, 1/√6, 2/√6) is the incoming direction v, not the reflected one: R = 2(n·L)n − L = (1/√6, −1/√6, 2/√6).",
    ),
    (
        "reflect-exercise",
        [
            "n = (2, 0, -1)",
            "L = -v = (-1/2, 1/√2, -1/2)",
            "n·L = (2, 0, -1)·(-1/2, 1/√2, -1/2) = -1/2",
        ],
        3,
        "n = (2, 0, −1) is not a unit vector: the notes make n a unit normal before n·L, n = (2/√5, 0, −1/√5).",
    ),
    (
        "reflect-exercise",
        ["n = (2, 0, 1)"],
        1,
        "(2, 0, 1) is not a normal to 2x − z = −2: read it from the coefficients of x, y and z, n = (2, 0, −1).",
    ),
]
REFLECT_SPHERE_SLIPS = [
    (
        "reflect-sphere-example-2",
        ["n = (-2, -2, 7)/‖v‖"],
        1,
        "n was divided by ‖v‖ = √14; divide by its own length, r = √57: n = (−2/√57, −2/√57, 7/√57).",
    ),
    (
        "reflect-sphere-example-1",
        ["n = (-1, 0, 0)"],
        1,
        "(-1, 0, 0) points into the sphere: the normal points away from the centre, n = (4, 0, 0) (as a unit vector (1, 0, 0)).",
    ),
    (
        "reflect-sphere-example-1",
        ["n = (4/3, -8/3, -8/3)/4"],
        1,
        "(4/3, -8/3, -8/3)/4 is the normal at (4/3, −8/3, −8/3), the second point the line meets; the ray hits (4, 0, 0) first, so n = (1, 0, 0).",
    ),
    (
        "reflect-sphere-example-1",
        ["L = (1, 1, 1)"],
        1,
        "(1, 1, 1) points towards the light but is not a unit vector: divide by ‖v‖ = √3, L = (1/√3, 1/√3, 1/√3).",
    ),
    (
        "reflect-sphere-example-1",
        ["L = (-1/√3, -1/√3, -1/√3)"],
        1,
        "(-1/√3, -1/√3, -1/√3) points along v, away from the light: L points towards the light, L = −v/‖v‖ = (1/√3, 1/√3, 1/√3).",
    ),
    (
        "reflect-sphere-example-1",
        ["t = 1, t = 11/3", "it hits the sphere at (4/3, -8/3, -8/3) first"],
        2,
        "The ray starts at (5, 1, 1) and meets (4, 0, 0) first; (4/3, -8/3, -8/3) is further along.",
    ),
    (
        "reflect-sphere-example-1",
        [
            "L = (1/√3, 1/√3, 1/√3)",
            "n = (4, 0, 0)",
            "R = 2(n·L)n - L",
            "  = 8/√3(4, 0, 0) - (1/√3, 1/√3, 1/√3)",
        ],
        4,
        "n = (4, 0, 0) is not a unit vector: make n a unit normal first, n = (1, 0, 0); then R = (1/√3, −1/√3, −1/√3).",
    ),
    (
        "reflect-sphere-example-1",
        ["(5 - t)² + (1 - t)² + (1 - t)² = 16", "27 + 3t² = 16"],
        2,
        "(5 − t)² was expanded as 25 + t²; it is 25 − 10t + t².",
    ),
    (
        "reflect-sphere-example-1",
        ["the ray starts at (4, 0, 0)"],
        1,
        "The ray starts at P₀ = (5, 1, 1); (4, 0, 0) is where it meets the sphere.",
    ),
]
NORMAL_SLIPS = [
    (
        "normal-example-2",
        ["n = (0, 3, 4)/25"],
        1,
        "(0, 3, 4)/25 points the right way but is not a unit vector: divide P − C by its length, r = 5: n = (0, 3/5, 4/5).",
    ),
    (
        "normal-example-2",
        ["n = (0, -3, -4)"],
        1,
        "(0, -3, -4) points into the sphere: the normal points away from the centre, n = (0, 3, 4) (as a unit vector (0, 3/5, 4/5)).",
    ),
]

ALL = PLANE_SLIPS + BOX_SLIPS + SPHERE_SLIPS + REFLECT_SLIPS + REFLECT_SPHERE_SLIPS + NORMAL_SLIPS


@pytest.mark.parametrize(
    "slips", [PLANE_SLIPS, BOX_SLIPS, SPHERE_SLIPS, REFLECT_SLIPS, REFLECT_SPHERE_SLIPS]
)
def test_every_kind_has_at_least_five_slips(slips):
    assert len({why for *_, why in slips}) >= 5


@pytest.mark.parametrize(("exercise", "lines", "line", "why"), ALL)
def test_a_slip_is_the_first_wrong_line_and_its_reason_names_it(exercise, lines, line, why):
    check = check_exercise_working(exercise, "\n".join(lines))
    assert check.first_wrong == line
    wrong = next(c for c in check.lines if c.line == line)
    assert wrong.why() == why
    assert all(c.verdict == "follows" for c in check.lines if c.line < line)


# (exercise, the working, the wrong line, the reason each later line gives)
FOLLOW_THROUGH = [
    (
        "plane-example",
        [
            "(1 + t) + 2(0) - (2t) - 3 = 0",
            "-t - 2 = 0",
            "t = -2",
            "x = 1 + (-2) = -1",
            "P = (-1, 0, 4)",
        ],
        1,
        [
            "Same solutions as line 1.",
            "Same solutions as line 2.",
            "Follows from your line 3 (judged on your own values from there).",
            "Follows from your line 3 (judged on your own values from there).",
        ],
    ),
    (
        "plane-example",
        ["n·v = (1, 2, -1)·(1, 0, -2) = -1", "so it hits the front"],
        1,
        ["Follows from your line 1 (judged on your own values from there)."],
    ),
    (
        "plane-exercise-1",
        ["x = 5 + t, y = 5 + 3t, z = 5 + 2t", "5 + 2t = 0", "t = -5/2", "P = (5/2, -5/2, 0)"],
        1,
        [
            "Follows from your line 1 (judged on your own values from there).",
            "Same solutions as line 2.",
            "Follows from your line 3 (judged on your own values from there).",
        ],
    ),
    (
        "box-exercise",
        ["P(t) = (8 + t, 7 - t, 6 - t)", "8 + t = 5", "t = -3", "P(-3) = (5, 10, 9)"],
        1,
        [
            "Follows from your line 1 (judged on your own values from there).",
            "Same solutions as line 2.",
            "Follows from your line 1 (judged on your own values from there).",
        ],
    ),
    (
        "sphere-example",
        [
            "(-3 + t)² + t² + 0² = 5",
            "9 + t² + t² = 5",
            "2t² + 4 = 0",
            "so the ray does not intersect the sphere",
        ],
        2,
        [
            "Same solutions as line 2.",
            "Follows from your line 3 (judged on your own values from there).",
        ],
    ),
    (
        "sphere-example",
        ["‖v‖² = 1", "t² - 6t + 4 = 0", "t = 3 ± √5"],
        1,
        ["Follows from the values you worked out earlier.", "Same solutions as line 2."],
    ),
    (
        "sphere-example",
        ["2t² - 6t + 4 = 0", "t = (6 ± √(36 - 32))/2", "t = 4, t = 2"],
        2,
        ["Same solutions as line 2."],
    ),
    (
        "reflect-example",
        [
            "n = (0, 1, 0)",
            "L = -v = (-1/√6, -1/√6, -2/√6)",
            "n·L = 1/√6",
            "R = 2(n·L)n - L",
            "  = 2(1/√6)(0, 1, 0) - (-1/√6, -1/√6, -2/√6)",
            "R = (1/√6, 3/√6, 2/√6)",
        ],
        3,
        [
            "Right: this is true of the problem.",
            "Follows from your line 3 (judged on your own values from there).",
            "Follows from your line 3 (judged on your own values from there).",
        ],
    ),
    (
        "reflect-example",
        [
            "R = 2(n·L)n + L",
            "  = 2(-1/√6)(0, 1, 0) + (-1/√6, -1/√6, -2/√6)",
            "  = (-1/√6, -3/√6, -2/√6)",
            "R = (-1/√6, -3/√6, -2/√6)",
        ],
        1,
        [
            "Equal to the step before it (the slip is where the chain first went wrong).",
            "Equal to the step before it (the slip is where the chain first went wrong).",
            "Follows from your line 3 (judged on your own values from there).",
        ],
    ),
    (
        "reflect-exercise",
        [
            "n = (2, 0, -1)",
            "L = -v = (-1/2, 1/√2, -1/2)",
            "n·L = (2, 0, -1)·(-1/2, 1/√2, -1/2) = -1/2",
            "R = 2(n·L)n - L",
            "  = -(2, 0, -1) - (-1/2, 1/√2, -1/2)",
            "R = (-3/2, -1/√2, 3/2)",
        ],
        3,
        [
            "Right: this is true of the problem.",
            "Follows from your line 3 (judged on your own values from there).",
            "Follows from your line 3 (judged on your own values from there).",
        ],
    ),
    (
        "reflect-sphere-example-1",
        [
            "L = (1/√3, 1/√3, 1/√3)",
            "n = (4/3, -8/3, -8/3)/4 = (1/3, -2/3, -2/3)",
            "n·L = -1/√3",
            "R = 2(n·L)n - L",
            "R = (-5/(3√3), 1/(3√3), 1/(3√3))",
        ],
        2,
        [
            "Follows from the values you worked out earlier.",
            "Right: this is true of the problem.",
            "Follows from your line 3 (judged on your own values from there).",
        ],
    ),
]


@pytest.mark.parametrize(("exercise", "lines", "line", "later"), FOLLOW_THROUGH)
def test_after_a_slip_later_lines_follow_from_the_students_own_values(exercise, lines, line, later):
    check = check_exercise_working(exercise, "\n".join(lines))
    assert check.first_wrong == line
    after = [c for c in check.lines if c.line > line]
    assert [c.verdict for c in after] == ["follows"] * len(later)
    assert [c.why() for c in after] == later


# A wrong hit point, then the normal at the student's own point: it follows from their line.
OWN_HIT = [
    (  # a slip in the formula puts the hit at (3, -1, -1); n = P - C there follows from it
        [
            "P = (5 - t, 1 - t, 1 - t)",
            "(5-t)^2 + (1-t)^2 + (1-t)^2 = 16",
            "3t^2 - 14t + 11 = 0",
            "t = (14 ± √(196 - 132))/3",
            "t = 22/3, t = 2",
            "P(2) = (3, -1, -1)",
            "it hits the sphere at (3, -1, -1) first",
            "n = (3, -1, -1)",
        ],
        4,
        {
            7: "Follows from your line 5 (judged on your own values from there).",
            8: "Follows from your line 7 (judged on your own values from there).",
        },
    ),
    (  # the far root taken as the hit; the unit normal there follows from that line
        [
            "3t^2 - 14t + 11 = 0",
            "t = 1, t = 11/3",
            "it hits the sphere at (4/3, -8/3, -8/3) first",
            "n = (4/3, -8/3, -8/3)/4 = (1/3, -2/3, -2/3)",
        ],
        3,
        {4: "Follows from your line 3 (judged on your own values from there)."},
    ),
]


@pytest.mark.parametrize(("lines", "line", "later"), OWN_HIT)
def test_the_normal_follows_from_the_students_own_hit_point(lines, line, later):
    check = check_exercise_working("reflect-sphere-example-1", "\n".join(lines))
    assert check.first_wrong == line
    got = {c.line: (c.verdict, c.why()) for c in check.lines if c.line in later}
    assert got == {n: ("follows", why) for n, why in later.items()}


def test_a_normal_wrong_at_the_students_own_hit_point_is_still_wrong():
    lines = [
        "3t^2 - 14t + 11 = 0",
        "t = 1, t = 11/3",
        "it hits the sphere at (4/3, -8/3, -8/3) first",
        "n = (4/3, -8/3, -8/3)/5",
    ]
    check = check_exercise_working("reflect-sphere-example-1", "\n".join(lines))
    assert (check.first_wrong, [c.verdict for c in check.lines]) == (
        3,
        ["follows", "follows", "wrong", "wrong"],
    )
