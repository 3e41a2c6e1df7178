# ruff: noqa: E501  (the cases are one line each: the answer, its score and sentences)
"""A t given with a point (``P(2) = (…)``, ``(…) at t = 2``, ``at t = 2, (…)``, ``t = 2: (…)``)
is a claim that the point is the ray's point P(t) there, marked the same way for every kind: a
right point with another t is right as a point, and its t is a wrong part (``wrong-value``,
variant ``at-point``) weighing as the scoring rule's 3 says — the plane's t beside its point,
as it was. A t given with no point keeps its reading (each t read as P(t)), and a claim that
the ray meets a shape it does not meet says so. Exact scores, codes, sentences, exit codes."""

from __future__ import annotations

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver import api
from solver.check import check_exercise, check_solution
from solver.check.feedback import sentences
from solver.cli.app import app
from solver.parse.answer import parse_answer

R = sp.Rational
CAPPED = "from (0, 0, 0) to (0, 2, 0) radius 1"
CYLINDER = "(-5, 1, 0) + t(1, 0, 0)"  # meets CAPPED at (−1, 1, 0), t = 4, and (1, 1, 0), t = 6
INSIDE = "(0, 1, 0) + t(1, 0, 0)"  # starts inside CAPPED: (−1, 1, 0) at t = −1 behind it
T_AS_POINTS = (
    "The question asks where the ray meets it: each t given is read as the point P(t) of the "
    "ray there. Write the point itself too."
)
SPHERE = "The answer is (−2, 1, 0) and (−1, 2, 0)."
BOX = "The answer is enters at (5, 4, 3), leaves at (2, 1, 0)."
PLANE = "The answer is (5/3, 0, −4/3), t = 2/3, it hits from behind."
CYL = "The answer is (−1, 1, 0) and (1, 1, 0)."
SPHERE_SWAPPED = [
    "(−2, 1, 0) is the ray's point at t = 1, not t = 2.",
    "(−1, 2, 0) is the ray's point at t = 2, not t = 1.",
]
BOX_SWAPPED = [
    "(5, 4, 3) is the ray's point at t = 3, not t = 6.",
    "(2, 1, 0) is the ray's point at t = 6, not t = 3.",
]
CYL_SWAPPED = [
    "(−1, 1, 0) is the ray's point at t = 4, not t = 6.",
    "(1, 1, 0) is the ray's point at t = 6, not t = 4.",
]


def marked(exercise: str, answer: str):
    v = check_exercise(exercise, answer)
    return v.score, v.codes, sentences(v)


def cylinder(answer: str, ray: str = CYLINDER):
    v = check_solution(api.solve_text("cylinder", ray=ray, cylinder=CAPPED), answer)
    return v.score, v.codes, sentences(v)


# ----- the reader: which t goes with which point ----------------------------------------------


@pytest.mark.parametrize(
    ("answer", "ts"),
    [
        ("P(2) = (-2, 1, 0), P(1) = (-1, 2, 0)", [2, 1]),
        ("P(2/3) = (5/3, 0, -4/3)", [R(2, 3)]),
        ("P(0.5) = (1, 2, 3)", [R(1, 2)]),
        ("P(1) = 1/2, 3, 4", [1]),
        ("(-2, 1, 0) at t = 2, (-1, 2, 0) at t = 1", [2, 1]),
        ("(-2, 1, 0) when t = 2", [2]),
        ("x = 1, y = 2, z = 3 at t = 2", [2]),
        ("at t = 2, (-2, 1, 0); at t = 1, (-1, 2, 0)", [2, 1]),
        ("t = 2: (-2, 1, 0), t = 1: (-1, 2, 0)", [2, 1]),
        ("at t = 1, (-2, 1, 0), (-1, 2, 0) at t = 2", [1, 2]),
        ("enters at t = 3, (5, 4, 3), leaves at t = 6: (2, 1, 0)", [3, 6]),
        ("enters (5, 4, 3) at t = 6, leaves (2, 1, 0) at t = 3", [6, 3]),
        # a t apart from the points goes with none of them
        ("t = 1, t = 2, (-2, 1, 0), (-1, 2, 0)", [None, None]),
        ("t = 1, (2, 0, -2), behind", [None]),
        ("(5/3, 0, -4/3), t = 1, behind", [None]),
        ("P(t) = (1, 2, 3)", [None]),
        ("P = (1, 2, 3)", [None]),
    ],
)
def test_the_t_each_point_is_given_with(answer, ts):
    points = [p for p in parse_answer(answer).pieces if p.kind == "point"]
    assert [None if p.at is None else p.at.value for p in points] == ts


def test_the_t_of_p_keeps_its_text_and_column_and_the_point_its_label():
    (point,) = parse_answer("P(2/3) = (5/3, 0, -4/3)").pieces
    assert (point.label, point.at.text, point.at.column, point.at.label) == ("point", "2/3", 2, "t")
    assert (point.at.value, point.at.kind) == (R(2, 3), "number")


# ----- a right point with another t: the t is wrong, for every kind ---------------------------


@pytest.mark.parametrize(
    ("exercise", "answer", "score", "said"),
    [
        ("sphere-example", "P(2) = (-2,1,0), P(1) = (-1,2,0)", R(1, 2), SPHERE_SWAPPED),
        ("sphere-example", "at t = 2, (-2,1,0); at t = 1, (-1,2,0)", R(1, 2), SPHERE_SWAPPED),
        ("sphere-example", "t = 2: (-2, 1, 0), t = 1: (-1, 2, 0)", R(1, 2), SPHERE_SWAPPED),
        ("sphere-example", "(-2, 1, 0) at t = 2, (-1, 2, 0) at t = 1", R(1, 2), SPHERE_SWAPPED),
        (
            "sphere-example",
            "(-2, 1, 0) at t = 2, (-1, 2, 0)",
            R(2, 3),
            ["(−2, 1, 0) is the ray's point at t = 1, not t = 2."],
        ),
        (
            "sphere-example",
            "(-2, 1, 0) at t = 5, (-1, 2, 0) at t = 2",
            R(2, 3),
            ["(−2, 1, 0) is the ray's point at t = 1, not t = 5."],
        ),
        (
            "box-exercise",
            "enters (5, 4, 3) at t = 6, leaves (2, 1, 0) at t = 3",
            R(1, 2),
            BOX_SWAPPED,
        ),
        ("box-exercise", "P(6) = (5, 4, 3), P(3) = (2, 1, 0)", R(1, 2), BOX_SWAPPED),
        (
            "box-exercise",
            "at t = 3, enters (5, 4, 3); at t = 7, leaves (2, 1, 0)",
            R(2, 3),
            ["(2, 1, 0) is the ray's point at t = 6, not t = 7."],
        ),
        (
            "plane-example",
            "(5/3, 0, -4/3) at t = 1, behind",
            R(2, 3),
            ["(5/3, 0, −4/3) is the ray's point at t = 2/3, not t = 1."],
        ),
        (
            "plane-example",
            "P(1) = (5/3, 0, -4/3), behind",
            R(2, 3),
            ["(5/3, 0, −4/3) is the ray's point at t = 2/3, not t = 1."],
        ),
        (
            "plane-example",
            "(5/3, 0, -4/3) at t = -2/3, behind",
            R(2, 3),
            ["(5/3, 0, −4/3) is the ray's point at t = 2/3, not t = -2/3."],
        ),
    ],
)
def test_a_right_point_with_another_t_is_a_wrong_t(exercise, answer, score, said):
    headline = {"sphere": SPHERE, "box": BOX, "plane": PLANE}[exercise.split("-")[0]]
    partly = f"Partly right ({score} of the marks). {headline}"
    assert marked(exercise, answer) == (score, ["wrong-value"], [partly, *said])


@pytest.mark.parametrize(
    ("answer", "score", "said"),
    [
        ("P(6) = (-1, 1, 0), P(4) = (1, 1, 0)", R(1, 2), CYL_SWAPPED),
        ("(-1, 1, 0) at t = 6, (1, 1, 0) at t = 4", R(1, 2), CYL_SWAPPED),
        ("enters (-1, 1, 0) at t = 6, leaves (1, 1, 0) at t = 4", R(1, 2), CYL_SWAPPED),
        (
            "t = 4: (-1, 1, 0), t = 5: (1, 1, 0)",
            R(2, 3),
            ["(1, 1, 0) is the ray's point at t = 6, not t = 5."],
        ),
    ],
)
def test_a_right_point_on_a_cylinder_with_another_t_is_a_wrong_t(answer, score, said):
    partly = f"Partly right ({score} of the marks). {CYL}"
    assert cylinder(answer) == (score, ["wrong-value"], [partly, *said])


def test_each_wrong_t_has_its_variant_part_and_expected_value():
    v = check_exercise("sphere-example", "P(2) = (-2,1,0), P(1) = (-1,2,0)")
    assert [(d.code, d.variant, d.part) for d in v.diagnoses] == [
        ("wrong-value", "at-point", "t 1"),
        ("wrong-value", "at-point", "t 2"),
    ]
    ts = [(p.name, p.expected, p.given, p.correct, p.asked) for p in v.parts if p.name[0] == "t"]
    assert ts == [("t 1", 1, "2", False, False), ("t 2", 2, "1", False, False)]


def test_a_point_behind_the_start_with_another_t_says_it_is_the_lines_point():
    v = check_exercise(
        "sphere-exercise-i", "(-1/2, -1/2, -4) at t = 5/2, (5/2, 5/2, 2) at t = -1/2"
    )
    assert (v.score, v.codes, [d.variant for d in v.diagnoses]) == (
        R(1, 2),
        ["wrong-value"],
        ["at-point-behind", "at-point"],
    )
    assert sentences(v)[1:3] == [
        "(−1/2, −1/2, −4) is the line's point at t = −1/2, behind the ray's start, not t = 5/2.",
        "(5/2, 5/2, 2) is the ray's point at t = 5/2, not t = -1/2.",
    ]


def test_a_point_of_a_ray_that_starts_inside_with_another_t():
    assert cylinder("(1, 1, 0) at t = -1", INSIDE) == (
        R(1, 2),
        ["wrong-value"],
        [
            "Partly right (1/2 of the marks). The answer is (1, 1, 0).",
            "(1, 1, 0) is the ray's point at t = 1, not t = -1.",
            "This answer reads the problem as the ray itself (t ≥ 0): only the points ahead of its "
            "start count.",
        ],
    )


# ----- the right t with each point: right, as before ------------------------------------------


@pytest.mark.parametrize(
    ("exercise", "answer", "said"),
    [
        ("sphere-example", "P(1) = (-2,1,0), P(2) = (-1,2,0)", ["Right: (−2, 1, 0) and (−1, 2, 0)."]),
        ("sphere-example", "(-2, 1, 0) at t = 1, (-1, 2, 0) at t = 2", ["Right: (−2, 1, 0) and (−1, 2, 0)."]),
        ("sphere-example", "t = 1: (-2, 1, 0), t = 2: (-1, 2, 0)", ["Right: (−2, 1, 0) and (−1, 2, 0)."]),
        ("box-exercise", "enters (5, 4, 3) at t = 3, leaves (2, 1, 0) at t = 6", ["Right: enters at (5, 4, 3), leaves at (2, 1, 0)."]),
        ("box-exercise", "P(3) = (5, 4, 3), P(6) = (2, 1, 0)", ["Right: enters at (5, 4, 3), leaves at (2, 1, 0)."]),
        ("plane-example", "P(2/3) = (5/3, 0, -4/3), behind", ["Right: (5/3, 0, −4/3), t = 2/3, it hits from behind."]),
        ("plane-example", "at t = 2/3, (5/3, 0, -4/3), behind", ["Right: (5/3, 0, −4/3), t = 2/3, it hits from behind."]),
        ("plane-example", "t = 2/3: (5/3, 0, -4/3), behind", ["Right: (5/3, 0, −4/3), t = 2/3, it hits from behind."]),
    ],
)  # fmt: skip
def test_each_point_with_its_own_t_is_right(exercise, answer, said):
    assert marked(exercise, answer) == (1, [], said)


def test_a_t_with_its_point_rounded_at_its_last_digit_counts():
    assert marked("plane-example", "(5/3, 0, -4/3) at t = 0.67, behind") == (
        1,
        [],
        [
            "Right: (5/3, 0, −4/3), t = 2/3, it hits from behind.",
            "0.67 is 2/3 ≈ 0.6667 rounded at its last digit, so it counts; the exact value is 2/3.",
            "Rule for numbers (the default): an exact form, or a decimal rounded or cut short at its "
            "last digit with at least 2 significant figures.",
        ],
    )


def test_a_cylinders_points_with_their_own_t_are_right():
    assert cylinder("P(4) = (-1, 1, 0), P(6) = (1, 1, 0)") == (
        1,
        [],
        ["Right: (−1, 1, 0) and (1, 1, 0)."],
    )
    assert cylinder("(-1, 1, 0) on the side at t = 4, (1, 1, 0)") == (
        1,
        [],
        ["Right: (−1, 1, 0) and (1, 1, 0)."],
    )
    assert cylinder("(-1, 1, 0) on the side at t = 6, (1, 1, 0)") == (
        R(2, 3),
        ["wrong-value"],
        [f"Partly right (2/3 of the marks). {CYL}", CYL_SWAPPED[0]],
    )


# ----- a wrong point with a t: follow-through and the t said once ----------------------------


@pytest.mark.parametrize(
    ("exercise", "answer", "said"),
    [
        (
            "plane-example",
            "(2, 0, -2) at t = 1, behind",
            [
                f"Partly right (2/3 of the marks). {PLANE}",
                "(2, 0, -2) is not the point, but it is P(1), right for the answer's own t = 1, so "
                "it is marked right (follow-through). The mistake is in t: t = 2/3.",
                "t = 1 is not right: t = 2/3.",
            ],
        ),
        (
            "sphere-example",
            "P(3) = (0, 3, 0), P(1) = (-2, 1, 0)",
            [
                f"Partly right (2/3 of the marks). {SPHERE}",
                "(0, 3, 0) is not the point, but it is P(3), right for the answer's own t = 3, so "
                "it is marked right (follow-through). The mistake is in t: t = 2.",
                "t = 3 is not right: t = 2.",
            ],
        ),
    ],
)
def test_a_wrong_point_that_is_p_of_its_own_t_follows_through(exercise, answer, said):
    assert marked(exercise, answer) == (R(2, 3), ["follow-through", "wrong-value"], said)


# ----- a t with no point, and a t apart from the points: as before ----------------------------


@pytest.mark.parametrize(
    ("exercise", "answer", "score", "codes", "said"),
    [
        ("sphere-example", "t = 2, t = 1", 1, [], ["Right: (−2, 1, 0) and (−1, 2, 0).", T_AS_POINTS]),
        ("box-exercise", "t = 3, t = 6", 1, [], ["Right: enters at (5, 4, 3), leaves at (2, 1, 0).", T_AS_POINTS]),
        ("plane-example", "t = 2/3, behind", 1, [], ["Right: (5/3, 0, −4/3), t = 2/3, it hits from behind.", T_AS_POINTS]),
        ("sphere-example", "t = 1, t = 2, (-1, 2, 0), (-2, 1, 0)", 1, [], ["Right: (−2, 1, 0) and (−1, 2, 0)."]),
        ("plane-example", "(5/3, 0, -4/3), t = 1, behind", R(2, 3), ["wrong-value"], [f"Partly right (2/3 of the marks). {PLANE}", "t = 1 is not right: t = 2/3."]),
    ],
)  # fmt: skip
def test_a_t_with_no_point_is_read_as_before(exercise, answer, score, codes, said):
    assert marked(exercise, answer) == (score, codes, said)


def test_a_cylinders_t_values_alone_are_read_as_its_points():
    assert cylinder("t = 4, t = 6") == (1, [], ["Right: (−1, 1, 0) and (1, 1, 0).", T_AS_POINTS])


def test_a_wrong_t_apart_from_the_point_is_still_not_a_root():
    v = check_exercise("plane-example", "t = 3/2, (5/3, 0, -4/3), behind")
    assert (v.score, [(d.code, d.variant) for d in v.diagnoses]) == (
        R(2, 3),
        [("wrong-value", "t")],
    )


# ----- a claim that the ray meets a shape it does not meet ------------------------------------

MEETS_II = [
    "Not right. The answer is (0, 0, −1) and (2/3, 2/3, −1/3).",
    "The ray does not meet it: the answer is no intersection.",
    "Read as the ray itself (t ≥ 0), only the points ahead of its start count: the answer is "
    "then no intersection.",
]


@pytest.mark.parametrize(
    "answer", ["the ray does intersect the sphere", "it meets the sphere", "it does not miss"]
)
def test_a_claim_that_it_meets_where_it_meets_only_behind_says_the_ray_does_not(answer):
    v = check_exercise("sphere-exercise-ii", answer)
    assert (v.score, v.codes, sentences(v)) == (0, ["missing-part"], MEETS_II)
    assert [(d.code, d.variant, d.part) for d in v.diagnoses] == [("missing-part", "miss", None)]


def test_a_claim_that_it_meets_where_it_does_still_asks_for_the_points():
    assert marked("sphere-example", "the ray does intersect the sphere") == (
        0,
        ["missing-root"],
        [
            "Not right. The answer is (−2, 1, 0) and (−1, 2, 0).",
            "The line meets the sphere at two points: (−2, 1, 0) (t = 1) is missing.",
            "The line meets the sphere at two points: (−1, 2, 0) (t = 2) is missing.",
        ],
    )


# ----- the command line: exit codes ------------------------------------------------------------


@pytest.mark.parametrize(
    ("exercise", "answer", "code", "first"),
    [
        ("sphere-example", "P(2) = (-2,1,0), P(1) = (-1,2,0)", 1, "Partly right (1/2 of the marks)."),
        ("sphere-example", "at t = 2, (-2,1,0); at t = 1, (-1,2,0)", 1, "Partly right (1/2 of the marks)."),
        ("box-exercise", "enters (5, 4, 3) at t = 6, leaves (2, 1, 0) at t = 3", 1, "Partly right (1/2 of the marks)."),
        ("plane-example", "(5/3, 0, -4/3) at t = 1, behind", 1, "Partly right (2/3 of the marks)."),
        ("sphere-example", "t = 1: (-2, 1, 0), t = 2: (-1, 2, 0)", 0, "Right: (-2, 1, 0) and (-1, 2, 0)."),
        ("sphere-exercise-ii", "the ray does intersect the sphere", 1, "Not right."),
    ],
)  # fmt: skip
def test_the_command_says_so_and_exits_with_its_code(exercise, answer, code, first):
    result = CliRunner().invoke(app, ["check", exercise, answer, "--plain"])
    assert result.exit_code == code, result.output
    assert result.output.startswith(first)


def test_the_command_names_the_t_that_goes_with_the_point():
    result = CliRunner().invoke(app, ["check", "sphere-example", "P(2) = (-2,1,0)", "--plain"])
    assert result.exit_code == 1
    assert "(-2, 1, 0) is the ray's point at t = 1, not t = 2." in result.output
    assert "Partly right (1/3 of the marks)." in result.output
