"""One judge: the number rule of the answer checker in a working's lines, a slip marked once
(a line that says it again follows from it), early rounding found on the line where it first
makes a value wrong, and a sign claim about the roots read as about the roots."""

from __future__ import annotations

import pytest
import sympy as sp

from solver import api
from solver.check import check_exercise, sentences
from solver.check.engine import solved
from solver.check.settings import Course
from solver.check.working import Session, check_exercise_working, check_working

ROUNDING = Course(numbers={"truncation": False})
ABSOLUTE = Course(numbers={"rule": "absolute", "tolerance": 0.05})
OWN = "Follows from your line {} (judged on your own values from there)."
START = "x = 1 + t, y = 0, z = -2t\n(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 2\n"


def _verdicts(check) -> list[str]:
    return [c.verdict for c in check.lines]


@pytest.mark.parametrize(
    ("course", "verdict", "answer"),
    [(Course(), "follows", True), (ROUNDING, "wrong", False)],
)
def test_a_decimal_has_one_verdict_in_a_working_and_in_an_answer(course, verdict, answer):
    text = START + "t = 2/3\nx = 1.66\nP = (1.66, 0, -1.33), behind\n"
    check = check_exercise_working("plane-example", text, course=course)
    assert check.lines[4].verdict == verdict
    assert check.answer.correct is answer
    assert check_exercise("plane-example", "(1.66, 0, -1.33), behind", course=course).correct is (
        answer
    )


def test_a_slip_is_marked_once_and_a_line_saying_it_again_follows():
    text = START + "t = 2/3\nx = 1.66\nP = (1.66, 0, -1.33), behind\n"
    check = check_exercise_working("plane-example", text, course=ROUNDING)
    assert check.first_wrong == 5
    assert check.lines[4].why() == (
        "1.66 is 5/3 ≈ 1.667 cut short rather than rounded, and the rule in force asks for "
        "rounding: rounded at the same digit it is 1.67."
    )
    assert check.lines[5].verdict == "follows"
    assert (
        check.lines[5].why() == "Follows from your line 5 (judged on your own values from there)."
    )


def test_early_rounding_is_the_first_wrong_line():
    text = START + "t = 0.67\nx = 1 + 0.67 = 1.67\nz = -2(0.67) = -1.34\nP = (1.67, 0, -1.34)\n"
    check = check_exercise_working("plane-example", text)
    assert _verdicts(check) == ["follows"] * 5 + ["wrong", "follows"]
    assert check.first_wrong == 6
    assert check.lines[5].findings[0].key == "rounded-early"
    assert check.lines[5].findings[0].values["line"] == 4
    assert (
        check.lines[6].why() == "Follows from your line 6 (judged on your own values from there)."
    )
    assert not check.answer.correct  # the answer checker: a point from t rounded too early


def test_early_rounding_of_another_problem():
    """6t = 1: t = 0.17 passes, but x = 3(0.17) = 0.51 is not 1/2 to two places."""
    solution = api.solve_text("plane", ray="(0, 0, 0) + t(3, 1, 2)", plane="x + y + z = 1")
    text = "6t = 1\nt = 0.17\ny = 0.17\nx = 3(0.17) = 0.51\n"
    check = check_working(solution, text)
    assert _verdicts(check) == ["follows", "follows", "follows", "wrong"]
    assert check.lines[3].findings[0].key == "rounded-early"


def test_a_tolerance_rule_judges_a_line_as_it_judges_an_answer():
    text = START + "t = 0.7\n"
    assert _verdicts(check_exercise_working("plane-example", text, course=ABSOLUTE))[3] == "follows"
    assert _verdicts(check_exercise_working("plane-example", text))[3] == "wrong"  # one figure


def test_both_roots_negative_is_about_the_roots_not_the_discriminant():
    solution = api.solve_text("sphere", ray="(5, 0, 0) + t(1, 0, 0)", sphere="x^2 + y^2 + z^2 = 9")
    text = (
        "t^2 + 10t + 16 = 0\nb^2 - 4ac = 100 - 64 = 36\nt = -2, t = -8\n"
        "both are negative so the ray does not meet the sphere\n"
    )
    check = check_working(solution, text)
    assert _verdicts(check) == ["follows"] * 4
    assert check.answer.correct
    wrong = check_working(solution, text.replace("-2, t = -8", "-2, t = 8"))
    assert wrong.lines[3].why() == "8 is positive, not negative."


T_AS_POINTS = (
    "The question asks where the ray meets it: each t given is read as the point P(t) of the "
    "ray there. Write the point itself too."
)


@pytest.mark.parametrize(
    ("exercise", "answer", "score"),
    [
        ("plane-example", "t = 2/3, behind", 1),
        ("plane-example", "t = 2/3", sp.Rational(1, 2)),  # the side is asked too
        ("plane-example", "t = 1/2, behind", sp.Rational(1, 2)),
        ("sphere-example", "t = 1, t = 2", 1),
        ("sphere-example", "t = 1", sp.Rational(1, 2)),
        ("box-exercise", "t = 3, t = 6", 1),
        ("sphere-exercise-ii", "t = -1/4", sp.Rational(1, 2)),  # as (0, 0, -1) is
    ],
)
def test_t_only_answers_are_read_alike_for_every_kind_and_the_feedback_says_so(
    exercise, answer, score
):
    v = check_exercise(exercise, answer)
    assert v.score == score
    assert T_AS_POINTS in sentences(v)


def test_a_point_given_as_first_is_one_of_the_points():
    first, plain = (check_exercise("sphere-example", a) for a in ("first (-2, 1, 0)", "(-2, 1, 0)"))
    assert first.score == plain.score == sp.Rational(1, 2)
    assert [p.name for p in first.parts if p.asked] == ["point 1", "point 2"]


def test_a_rounding_message_names_only_what_the_number_really_was():
    absolute = Course(numbers={"rule": "absolute", "tolerance": 0.05})
    v = check_exercise(
        "reflect-sphere-example-2", "(-2, -2, 7), (-0.3, -0.9, -0.1)", course=absolute
    )
    assert "(0.2, 0.8, 0.5)" not in " ".join(sentences(v))  # L = (0.267, …) cut, not rounded
    cut = check_exercise(
        "reflect-sphere-example-2", "(-2·85, -4.55, 5.3), (-0.380, -0.914, -0.141)"
    )
    assert "worked out from t cut short to 4.85" in sentences(cut)[1]
    text = "(1.67, 0, -1.34), behind"  # P(0.67): 2/3 rounded
    assert "worked out from t rounded to 0.67" in " ".join(
        sentences(check_exercise("plane-example", text))
    )


def _session(exercise: str, lines: list[str]) -> tuple[Session, list[tuple[str, str | None]]]:
    session = Session(solved(exercise)[1])
    out = []
    for line in lines:
        check = session.judge(line)
        nxt = session.next_unreached()
        out.append((check.verdict, nxt.name if nxt is not None else None))
    return session, out


def test_a_session_judges_one_line_at_a_time_and_names_the_next_step():
    session, seen = _session(
        "plane-example",
        [
            "x = 1 + t, y = 0, z = -2t",
            "3t = 2",
            "t = 2/3",
            "P = (5/3, 0, -4/3)",
            "n·v = 3",
            "behind",
        ],
    )
    assert Session(solved("plane-example")[1]).next_unreached().name == "P(t)"
    assert seen == [
        ("follows", "equation"),
        ("follows", "t"),
        ("follows", "points"),
        ("follows", "n·v"),
        ("follows", "side"),
        ("follows", None),
    ]
    assert session.answer() == "(5/3, 0, -4/3), behind"
    assert session.graph.get("t") == (sp.Rational(2, 3),)


def test_a_wrong_line_reaches_nothing_and_a_skipped_step_is_reached_by_what_follows():
    _, seen = _session("sphere-example", ["t = 1, t = 3", "t = 1, t = 2", "first (-2, 1, 0)"])
    assert seen == [("wrong", "P(t)"), ("follows", "points"), ("follows", None)]
    _, seen = _session("reflect-example", ["L = (-1/√6, -1/√6, -2/√6)", "R = (1/√6, -1/√6, 2/√6)"])
    assert seen == [("follows", "n"), ("follows", None)]  # R follows from n: n is reached


def test_the_graph_recomputes_downstream_of_a_students_own_value():
    g = solved("plane-example")[1]
    from solver.check.graph import graph_of
    from solver.core.vector import Vec3

    graph = graph_of(g)
    assert graph.value("side") == "behind"
    assert graph.value("side", {"v": Vec3(-1, 0, 2)}) == "front"  # n·v = −3 from their v
    assert graph.downstream("n·v") == ["side"]
    r = graph_of(solved("reflect-example")[1])
    own_n = Vec3(0, -1, 0)
    assert r.value("R", {"n": own_n}) == Vec3(
        *(2 * own_n.dot(r.get("L")) * c for c in own_n)
    ) - r.get("L")


def test_a_box_slip_said_again_is_marked_once_and_a_face_point_is_not_a_crossing():
    text = (
        "P(t) = (1 + 0.5t, 3 + t, 5 - t)\nt = 7\nit enters the box at (4.5, 10, -2)\n"
        "so it enters at (4.5, 10, -2) and leaves at (5, 11, -3)\n"
    )
    check = check_exercise_working("box-example-2", text)
    assert check.first_wrong == 3
    last = check.lines[3]
    assert [f.key for f in last.findings if not f.ok] == ["point-not-a-crossing"]
    assert last.why() == (
        "(5, 11, -3) is on the line (at t = 8) but is not where it meets the box: that is at "
        "(7/2, 8, 0) and (9/2, 10, −2)."
    )
    assert any(f.key == "follows-own" and f.values["line"] == 3 for f in last.findings)


def test_a_normal_over_the_wrong_length_is_marked_once():
    text = "t = 4\nP = (-2, -2, 7)\nn = (-2, -2, 7)/√14\nn = (-2/√14, -2/√14, 7/√14)\n"
    check = check_exercise_working("reflect-sphere-example-2", text)
    assert [c.verdict for c in check.lines] == ["follows", "follows", "wrong", "follows"]
    assert check.lines[3].why() == OWN.format(3)


@pytest.mark.parametrize("answer", ["t = 0.68, behind", "t = 0.6, front", "t = 2/3 ± 1"])
def test_a_near_t_alone_is_a_t_slip_not_a_point(answer):
    v = check_exercise("plane-example", answer)
    assert not v.correct
    assert any(d.part == "point" for d in v.diagnoses)


@pytest.mark.parametrize(
    ("answer", "right"),
    [
        ("enters (5, 4, 3) on x = 5, leaves (2, 1, 0) on z = 0", True),
        ("enters (5, 4, 3) on the x-plane, leaves (2, 1, 0)", True),  # a word: its axis
        ("enters (5, 4, 3) on y = 0, leaves (2, 1, 0)", False),
    ],
)
def test_a_face_named_beside_a_point_is_marked_from_the_crossings(answer, right):
    v = check_exercise("box-exercise", answer)
    assert v.correct is right
    if not right:
        assert v.score == sp.Rational(2, 3)  # not asked: a wrong one counts against
        assert (
            sentences(v)[1] == "(5, 4, 3) is where the ray crosses x = 5 and z = 3, not on y = 0."
        )


SPHERE_I = "t^2 + t^2 + (-3+2t)^2 = 16.5\n6t^2 - 12t - 7.5 = 0\n"


@pytest.mark.parametrize(
    ("exercise", "text", "verdicts", "why"),
    [
        # a wrong b² − 4ac, then the miss it gives: the slip is marked once, on its line
        (
            "sphere-exercise-i",
            SPHERE_I + "b^2 - 4ac = 144 - 180 = -36\nnegative so the ray misses the sphere\n",
            ["follows", "follows", "wrong", "follows"],
            OWN.format(3),
        ),
        (
            "sphere-exercise-i",
            SPHERE_I + "Δ = -36\nso there is no intersection\n",
            ["follows", "follows", "wrong", "follows"],
            OWN.format(3),
        ),
        (
            "sphere-exercise-i",
            SPHERE_I + "D = -36\nso there is no intersection\n",  # D for Δ
            ["follows", "follows", "wrong", "follows"],
            OWN.format(3),
        ),
        (
            "sphere-example",
            "2t^2 - 6t + 4 = 0\nb^2 - 4ac = 36 - 48 = -12\nthe ray misses the sphere\n",
            ["follows", "wrong", "follows"],
            OWN.format(2),
        ),
        # a right b² − 4ac that is positive: the miss is wrong, and the sentence names the shape
        (
            "sphere-exercise-i",
            SPHERE_I + "b^2 - 4ac = 144 + 180 = 324\nso the ray misses the sphere\n",
            ["follows", "follows", "follows", "wrong"],
            "The ray does meet the sphere: at (5/2, 5/2, 2).",
        ),
        (
            "box-exercise",
            "the ray just touches the box\n",
            ["wrong"],
            "The ray does not just touch: it meets the box at (5, 4, 3) and (2, 1, 0).",
        ),
    ],
)
def test_a_miss_follows_from_the_students_own_discriminant(exercise, text, verdicts, why):
    check = check_exercise_working(exercise, text)
    assert _verdicts(check) == verdicts
    assert check.lines[-1].why() == why


@pytest.mark.parametrize(
    ("lines", "answer"),
    [
        # the point named first again is not a third point: the student's two, in their order
        (
            ["(-2, 1, 0) and (-1, 2, 0), first (-2, 1, 0)"],
            "(-2, 1, 0) and (-1, 2, 0), first (-2, 1, 0)",  # its own answer line, as typed
        ),
        (
            ["(-1, 2, 0) and (-2, 1, 0)", "first (-2, 1, 0)"],
            "(-1, 2, 0), (-2, 1, 0), first (-2, 1, 0)",
        ),
        # a point given wrong, then the two right ones: the last two given
        (["(1, 1, 1)", "(-2, 1, 0) and (-1, 2, 0)"], "(-2, 1, 0) and (-1, 2, 0)"),
        # each point where it was last given: a wrong one between is not one of the last two
        (
            ["(-2, 1, 0)", "(0, 3, 0)", "(-1, 2, 0)", "(-2, 1, 0) and (-1, 2, 0)"],
            "(-2, 1, 0) and (-1, 2, 0)",
        ),
    ],
)
def test_the_workings_answer_is_the_points_given_each_once(lines, answer):
    text = "2t^2 - 6t + 4 = 0\nt = 1 or t = 2\n" + "\n".join(lines) + "\n"
    assert check_exercise_working("sphere-example", text).answer_text == answer


@pytest.mark.parametrize(
    ("line", "verdict", "t_values"),
    [
        # the roots written twice in one line (by the formula, then listed): each once
        ("t = (6 ± 2)/4 so t = 1 or t = 2", "follows", (2, 1)),
        ("t = (6 ± 2)/4, so t = 2 or t = 1", "follows", (2, 1)),
        # the formula's value listed on after it, with a comma, 'or' or 'and'
        ("t = (6 ± 2)/4 = 2, 1", "follows", (2, 1)),
        ("t = (6 ± 2)/4 = 2 or 1", "follows", (2, 1)),
        ("t = 2 or 1", "follows", (2, 1)),
        ("t = 1 and 2", "follows", (1, 2)),
        # a number listed after 'or' is judged too (it was left out: t = 2 or 3 was right)
        ("t = 2 or 3", "wrong", (2, 3)),
        # a point after 'and' is a point, not a t
        ("t = 1 and (-2, 1, 0)", "follows", (1,)),
        ("t = (6 ± 2)/4 = 2", "wrong", (2, 1)),
    ],
)
def test_the_t_values_of_one_line_are_each_root_once(line, verdict, t_values):
    check = check_exercise_working("sphere-example", "2t^2 - 6t + 4 = 0\n" + line + "\n")
    assert check.lines[1].verdict == verdict
    session, _ = _session("sphere-example", ["2t^2 - 6t + 4 = 0", line])
    assert session.state.t_values() == tuple(sp.Integer(t) for t in t_values)


@pytest.mark.parametrize(
    ("text", "answer", "error"),
    [
        # the last line is a formula, no answer: there is nothing to mark, and it says so
        (
            "3t^2 - 14t + 11 = 0\nt = 1 or t = 11/3\nR = 2(n.L)n - L\n",
            None,
            "The working does not reach a final answer to mark: end it with the answer (write "
            "where the ray hits and then R, as in (4, 0, 0), R = (1/√3, -1/√3, -1/√3)).",
        ),
        ("3t^2 - 14t + 11 = 0\n", None, None),
        # an answer given that cannot be read: its own error, not 'no answer'
        ("3t^2 - 14t + 11 = 0\n", "R = (1, 2", None),
    ],
)
def test_a_working_with_no_answer_to_mark_says_so(text, answer, error):
    from solver.render.working import WorkingView

    check = check_exercise_working("reflect-sphere-example-1", text, answer=answer)
    assert check.answer is None
    assert WorkingView(check).headline() == "Every line follows, but there is no answer to mark."
    if error is not None:
        assert check.answer_error == error
    if answer is not None:
        assert "does not reach a final answer" not in check.answer_error


@pytest.mark.parametrize(
    ("kind", "fields", "lines", "why"),
    [
        # no equation of the student's: the t is judged against where the line meets the shape
        (
            "triangle",
            {"ray": "(0.2,0.2,1)+t(0,0,-1)", "triangle": "(0,0,0), (1,0,0), (0,1,0)"},
            "n = (0, 0, 1)\nt = 2\n",
            "t = 2 is not where the line meets the triangle: it meets it at t = 1.",
        ),
        # a box's: its crossings, not every face plane its working tries
        (
            "box",
            {"ray": "(8,7,6)+t(-1,-1,-1)", "box": "x=0,x=5,y=0,y=10,z=0,z=3"},
            "t = 4\n",
            "t = 4 is not where the line meets the box: it meets it at t = 3, t = 6.",
        ),
        # one root: 'its solution is'
        (
            "plane",
            {"ray": "(1,0,0)+t(1,0,-2)", "plane": "x + 2y - z - 3 = 0"},
            "3t = 2\nt = 5\n",
            "t = 5 does not solve the equation: its solution is t = 2/3.",
        ),
    ],
)
def test_a_wrong_t_is_judged_against_what_the_working_has(kind, fields, lines, why):
    check = check_working(api.solve_text(kind, **fields), lines)
    assert check.lines[-1].verdict == "wrong"
    assert check.lines[-1].why() == why
    assert check.lines[-1].mistakes == ["t-not-solutions"]  # one stable code, however said


BOX_1 = "x = 9 - t, y = t/2, z = -t/2\n"


@pytest.mark.parametrize(
    ("lines", "verdicts", "why"),
    [
        # an axis as a line's heading ('x:'), as students set out a box's slabs
        (
            "x: t = 4 and t = 9\ny: t = 0 and t = 8\nz: t = 0 and t = 4\n",
            ["follows"] * 4,
            "",
        ),
        ("x: x = 0 gives t = 9\n", ["follows"] * 2, ""),
        # only the t that is no face plane's is named
        (
            "x: t = 4 and t = 10\n",
            ["follows", "wrong"],
            "t = 10 is not where the line meets the box: it meets it at t = 4.",
        ),
    ],
)
def test_a_box_working_set_out_axis_by_axis(lines, verdicts, why):
    check = check_exercise_working("box-example-1", BOX_1 + lines)
    assert _verdicts(check) == verdicts
    if why:
        assert check.lines[-1].why() == why


@pytest.mark.parametrize(
    ("exercise", "why"),
    [
        # the line meets the sphere only behind the start: the ray meets nothing to touch
        (
            "sphere-exercise-ii",
            "The ray does not touch the sphere: the line meets it at (0, 0, −1) and"
            " (2/3, 2/3, −1/3), behind the ray's start, and the ray itself never reaches it.",
        ),
        # it starts inside: only the point ahead is where the ray meets it
        ("sphere-exercise-i", "The ray does not just touch: it meets the sphere at (5/2, 5/2, 2)."),
        (
            "sphere-example",
            "The ray does not just touch: it meets the sphere at (−2, 1, 0) and (−1, 2, 0).",
        ),
    ],
)
def test_a_wrong_touch_says_what_the_ray_itself_meets(exercise, why):
    check = check_exercise_working(exercise, "the ray just touches the sphere\n")
    assert (check.lines[0].verdict, check.lines[0].why()) == ("wrong", why)
    assert check.lines[0].mistakes == ["touch-claimed"]  # the answer checker's code, every way


def test_a_touch_claimed_where_the_line_misses_says_so():
    solution = api.solve_text("sphere", ray="(5,5,5)+t(1,0,0)", sphere="x^2+y^2+z^2=1")
    check = check_working(solution, "the ray just touches it\n")
    assert (
        check.lines[0].why()
        == "The ray does not touch the sphere: the line does not meet it at all."
    )
