"""Classes of working the checker misread or misjudged (#21): equations joined by ± or 'or', a
triangle's inside test written as a chain, a face named beside its t, words for no real root,
and a hit claimed in plain words on a shape the ray misses. Each line is judged as the answer
checker judges the same claim."""

from __future__ import annotations

import pytest

from solver import api
from solver.check.working import check_exercise_working, check_working

TRIANGLE = {"ray": "(1, 1, 5) + t(0, 0, -1)", "triangle": "(0, 0, 0), (4, 0, 0), (0, 4, 0)"}
TRIANGLE_OUT = {"ray": "(3, 3, 5) + t(0, 0, -1)", "triangle": "(0, 0, 0), (4, 0, 0), (0, 4, 0)"}
TRIANGLE_2 = {"ray": "(2, 2, 2) + t(-1, -1, -1)", "triangle": "(1, 0, 0), (0, 2, 0), (0, 0, 3)"}
SPHERE_MISS = {"ray": "(0, 3, 0) + t(1, 0, 0)", "sphere": "x^2 + y^2 + z^2 = 1"}
BOX_MISS = {"ray": "(9, 0, 0) + t(-1, 0, 1)", "box": "x=0, x=5, y=0, y=4, z=0, z=-2"}
PROBLEMS = {
    "TRIANGLE": ("triangle", TRIANGLE),
    "TRIANGLE_OUT": ("triangle", TRIANGLE_OUT),
    "TRIANGLE_2": ("triangle", TRIANGLE_2),
    "SPHERE_MISS": ("sphere", SPHERE_MISS),
    "BOX_MISS": ("box", BOX_MISS),
}
TRUE = "Right: this is true of the problem."
SPHERE_MEETS = "The ray does meet the sphere: at (−2, 1, 0)."
BEHIND_POINTS = "(0, 0, −1) and (2/3, 2/3, −1/3)"


def _check(where: str, text: str):
    if where in PROBLEMS:
        kind, fields = PROBLEMS[where]
        return check_working(api.solve_text(kind, **fields), text)
    return check_exercise_working(where, text)


def _lines(where: str, text: str) -> list[tuple[str, str | None, list[str], str]]:
    return [(c.verdict, c.step, c.mistakes, c.why()) for c in _check(where, text).lines]


# ----- equations joined by ± or 'or': one equation, whose solutions are all of theirs ----------


@pytest.mark.parametrize(
    ("where", "text", "judged"),
    [
        ("sphere-example", "t^2 - 3t + 2 = 0\nt - 3/2 = ±1/2\nt = 1 or t = 2\n",
         [("follows", "collect", [], "Same solutions as line 1."),
          ("follows", "roots", [], "Same solutions as line 2.")]),
        ("sphere-example", "t^2 - 3t + 2 = 0\nt - 1 = 0 or t - 2 = 0\nt = 1, t = 2\n",
         [("follows", "collect", [], "Same solutions as line 1."),
          ("follows", "roots", [], "Same solutions as line 2.")]),
        ("sphere-exercise-ii", "48t^2 + 16t + 1 = 0\nt + 1/6 = ±1/12\nt = -1/4 or t = -1/12\n",
         [("follows", "collect", [], "Same solutions as line 1."),
          ("follows", "roots", [], "Same solutions as line 2.")]),
        ("sphere-example", "2t^2 - 6t + 4 = 0\nt - 3/2 = +/-1/4\n",
         [("wrong", "collect", ["not-same-solutions"],
           "t - 3/2 = +/-1/4 does not have the same solutions as line 1 (t = 1, t = 2): it "
           "gives t = 5/4, t = 7/4.")]),
        ("sphere-example", "t^2 - 3t + 2 = 0\nt - 2 = 1 or t - 2 = -1\n",
         [("wrong", "collect", ["not-same-solutions"],
           "t - 2 = 1 or t - 2 = -1 does not have the same solutions as line 1 (t = 1, t = 2): "
           "it gives t = 1, t = 3.")]),
    ],
)  # fmt: skip
def test_equations_joined_by_pm_or_or_are_one_equation(where, text, judged):
    assert _lines(where, text)[1:] == judged


def test_an_or_equation_after_a_slip_follows_the_students_own_quadratic():
    text = "t^2 - 6t + 8 = 0\n(t - 3)^2 = 1\nt - 3 = 1 or t - 3 = -1\nt = 4 or t = 2\n"
    found = _lines("SPHERE_MISS", text)
    assert [v for v, *_ in found] == ["wrong", "follows", "follows", "follows"]
    assert found[2][3] == "Same solutions as line 2."


# ----- a triangle's inside test as a chain: x, y, z at the point found, then the relation ------


@pytest.mark.parametrize(
    ("where", "text", "last"),
    [
        ("TRIANGLE", "t = 5\nP = (1, 1, 0)\nx + y = 2 <= 4\n", ("follows", "location", [], TRUE)),
        ("TRIANGLE", "t = 5\nP = (1, 1, 0)\nx + y = 3 <= 4\n",
         ("wrong", "location", ["value-wrong"], "x + y = 2, not 3.")),
        ("TRIANGLE_OUT", "t = 5\nP = (3, 3, 0)\nx + y = 6 > 4\n",
         ("follows", "location", [], TRUE)),
        ("TRIANGLE_OUT", "t = 5\nP = (3, 3, 0)\nx + y = 6 <= 4\n",
         ("wrong", "sign", ["relation-wrong"], "6 <= 4 is not true.")),
        ("TRIANGLE_2", "t = 16/11\nP = (6/11, 6/11, 6/11)\nx/1 + y/2 + z/3 = 1 <= 1\n",
         ("follows", "location", [], TRUE)),
        ("TRIANGLE", "t = 5\nP = (1, 2, 0)\nx + y = 3 <= 4\n",
         ("follows", "location", [],
          "Follows from your line 2 (judged on your own values from there).")),
    ],
)  # fmt: skip
def test_an_inside_test_written_as_a_chain_is_judged_at_the_point(where, text, last):
    assert _lines(where, text)[-1] == last


# ----- a face named beside its t: the student's own ray is on that plane at that t -------------


@pytest.mark.parametrize(
    ("where", "line", "judged"),
    [
        ("box-example-2", "t = 5 on z = 0", ("follows", "face", [], TRUE)),
        ("box-example-2", "t_y = 7 (y = 10 face)", ("follows", "face", [], TRUE)),
        ("box-example-2", "t = -2 at x = 0", ("follows", "face", [], TRUE)),
        ("box-example-2", "t = 7 on z = 0",
         ("wrong", "face", ["t-face-wrong"], "The line crosses z = 0 at t = 5, not at t = 7.")),
        ("box-example-2", "t_y = 5 (y = 10 face)",
         ("wrong", "face", ["t-face-wrong"], "The line crosses y = 10 at t = 7, not at t = 5.")),
        ("box-example-1", "t = 0 on y = 0", ("follows", "face", [], TRUE)),
        ("box-example-1", "t = 5 on x = 5",
         ("wrong", "face", ["t-face-wrong"], "The line crosses x = 5 at t = 4, not at t = 5.")),
    ],
)  # fmt: skip
def test_a_t_with_its_face_is_the_t_of_that_face(where, line, judged):
    ray = {"box-example-2": "P(t) = (1 + t/2, 3 + t, 5 - t)\n", "box-example-1": ""}[where]
    assert _lines(where, ray + line + "\n")[-1] == judged


def test_a_t_with_its_face_follows_the_students_own_ray():
    text = "P(t) = (1 + t/2, 3 + t, 5 - 2t)\nt = 5/2 on z = 0\n"
    assert _lines("box-example-2", text)[-1] == (
        "follows",
        "face",
        [],
        "Follows from your line 1 (judged on your own values from there).",
    )


# ----- words for no real root: a miss, judged against the problem ------------------------------


@pytest.mark.parametrize(
    "line",
    [
        "sqrt of a negative",
        "no real roots",
        "the discriminant is negative so it misses",
        "the roots are not real so there is no intersection",
    ],
)
def test_no_real_root_in_words_is_right_where_the_line_misses(line):
    check = _check("SPHERE_MISS", line + "\n")
    assert [(c.verdict, c.step, c.why()) for c in check.lines] == [("follows", "status", TRUE)]
    assert check.answer_text == "no intersection" and check.exit_code == 0


@pytest.mark.parametrize(
    "line", ["sqrt of a negative", "no real roots, so it misses", "the square root of a negative"]
)
def test_no_real_root_where_the_ray_hits_is_the_answer_checkers_miss_claimed(line):
    check = _check("sphere-example", line + "\n")
    assert [(c.verdict, c.mistakes, c.why()) for c in check.lines] == [
        ("wrong", ["miss-claimed"], SPHERE_MEETS)
    ]
    assert check.answer.diagnoses[0].code == "miss-claimed" and check.exit_code == 1


def test_no_real_root_where_the_line_meets_behind_the_start_is_wrong_the_miss_is_right():
    found = _lines("sphere-exercise-ii", "no real roots\nso the ray misses\n")
    assert found == [
        ("wrong", "status", ["miss-claimed"],
         "The equation in t has real roots: the line does meet the sphere, at "
         f"{BEHIND_POINTS}, though only behind the ray's start."),
        ("follows", "status", [], TRUE),
    ]  # fmt: skip


def test_no_real_root_follows_the_students_own_discriminant():
    text = "2t^2 - 6t + 14 = 0\nb^2 - 4ac = 36 - 112 = -76\nsqrt of a negative, so no real roots\n"
    assert _lines("sphere-example", text)[-1] == (
        "follows",
        "status",
        [],
        "Follows from your line 1 (judged on your own values from there).",
    )


# ----- a hit claimed in plain words: judged, wrong on a miss (the answer checker's code) --------


@pytest.mark.parametrize(
    "line", ["the ray hits the box", "so it enters the box", "the ray passes through the box"]
)
def test_a_hit_claimed_on_a_box_the_ray_misses_is_wrong(line):
    assert _lines("BOX_MISS", line + "\n") == [
        (
            "wrong",
            "status",
            ["missing-part"],
            "The ray does not meet the box: the answer is no intersection.",
        )
    ]


@pytest.mark.parametrize(
    ("where", "line"),
    [("box-example-2", "the ray hits the box"), ("sphere-example", "so it meets the sphere")],
)
def test_a_hit_claimed_where_the_ray_hits_follows(where, line):
    assert _lines(where, line + "\n") == [("follows", "status", [], TRUE)]


def test_a_hit_claimed_where_the_line_meets_only_behind_says_so():
    assert _lines("sphere-exercise-ii", "the ray hits the sphere\n") == [
        ("wrong", "status", ["missing-part"],
         f"The ray does not meet the sphere: the line meets it at {BEHIND_POINTS}, behind the "
         "ray's start, and the ray itself never reaches it."),
    ]  # fmt: skip


def test_a_hit_follows_the_students_own_entry_and_exit_after_a_slip():
    found = _lines("BOX_MISS", "t_in = 4\nt_out = 9\nso it enters the box\n")
    assert [v for v, *_ in found] == ["follows", "wrong", "follows"]
    assert found[2][3] == "Follows from your line 2 (judged on your own values from there)."


@pytest.mark.parametrize(
    "line",
    ["it could hit the box at x = 5", "if it hits the box it enters through a face"],
)
def test_a_hit_that_is_no_claim_is_not_judged_as_one(line):
    assert all(c.step != "status" for c in _check("BOX_MISS", line + "\n").lines)


# ----- a t worked from the student's own line before it -------------------------------------

OFF_CENTRE = {"ray": "(0, 0, 0) + t(1, 1, 0)", "sphere": "(x - 1)^2 + (y - 1)^2 + z^2 = 1/2"}


@pytest.mark.parametrize(
    "text",
    [
        "2t^2 - 4t + 3/2 = 0\nt = (2 - sqrt(1))/2\nt = (2 + sqrt(1))/2\n",
        "4t^2 - 8t + 3 = 0\nt = 1/2\nt = 3/2\n",
        "4t^2 - 8t + 3 = 0\nt = 3/2\nt = 1/2\n",
    ],
)
def test_a_quadratics_roots_one_line_each_each_follow_from_it(text):
    result = check_working(api.solve_text("sphere", **OFF_CENTRE), text)
    assert [(c.verdict, c.why()) for c in result.lines[1:]] == [
        ("follows", "Same solutions as line 1."),
        ("follows", "Same solutions as line 1."),
    ]


def test_a_root_after_the_roots_that_is_none_of_them_is_wrong():
    text = "4t^2 - 8t + 3 = 0\nt = 1/2\nt = 3/2\nt = 5/2\n"
    last = check_working(api.solve_text("sphere", **OFF_CENTRE), text).lines[-1]
    assert (last.verdict, last.mistakes, last.why()) == (
        "wrong",
        ["t-not-solutions"],
        "t = 5/2 does not solve the equation: its solutions are t = 1/2, t = 3/2.",
    )


@pytest.mark.parametrize(
    ("where", "text", "slip"),
    [
        ("TRIANGLE", "n = (0, 0, 16)\nn.v = 16\nt = -5\n", 2),
        ("TRIANGLE_2", "n.v = 3\nt = -16/3\n", 1),
    ],
)
def test_a_triangles_t_follows_from_the_students_own_n_dot_v_alone(where, text, slip):
    assert _lines(where, text)[-1] == (
        "follows",
        "solve",
        [],
        f"Follows from your line {slip} (judged on your own values from there).",
    )
