"""Verdicts that must not drop what an answer says (the tester's classes A–C): a second side, a
miss beside the points, a bracketed remark, a vector too many, a t beside a mirror's hit point,
a recurring decimal; each class tested on kinds and values of its own."""

from __future__ import annotations

import pytest
import sympy as sp

from solver.api import solve_text
from solver.check import check_exercise, check_solution
from solver.check.feedback import sentences
from solver.errors import ParseError

R = sp.Rational


def said(verdict) -> str:
    return "\n".join(sentences(verdict))


def _plane():
    # P = (0, 0, 6) + t(1, 2, -3), plane z = 0 (n = (0, 0, 1)): t = 2, (2, 4, 0), n·v = −3: front
    return solve_text("plane", ray="(0, 0, 6) + t(1, 2, -3)", plane="z = 0")


# ----- C3: a recurring decimal is refused, naming its fraction ------------------------------------


@pytest.mark.parametrize(
    ("answer", "typed", "fraction"),
    [
        ("(2, 4.(3), 0), front", "4.(3)", "13/3"),
        ("(0.1(6), 4, 0)", "0.1(6)", "1/6"),
        ("t = 2.(09)", "2.(09)", "23/11"),
    ],
)
def test_recurring_decimal_is_refused_naming_its_fraction(answer, typed, fraction):
    with pytest.raises(ParseError) as err:
        check_solution(_plane(), answer)
    assert err.value.message == (
        f"'{typed}' may be a recurring decimal ({fraction}) or a product: raysolve reads neither"
    )
    assert err.value.hint.startswith(f"write the fraction {fraction} (or a decimal")


# ----- A5: a bracketed remark is a reason, never a part left out ----------------------------------


@pytest.mark.parametrize(
    "answer",
    [
        "(2, 4, 0), front (n·v < 0)",
        "(2, 4, 0), front (n.v = -3)",
        "(2, 4, 0), front [n·v = -3]",
        "(2, 4, 0) (n·v = -3), front",
        "(2, 4, 0) (t = 2), from the front",
    ],
)
def test_bracketed_remark_is_a_reason(answer):
    v = check_solution(_plane(), answer, require=("side",))
    assert (v.score, v.codes) == (1, [])


def test_bracketed_remark_on_other_kinds():
    sphere = solve_text("sphere", ray="(0, 0, -5) + t(0, 0, 1)", sphere="x^2 + y^2 + z^2 = 4")
    v = check_solution(sphere, "(0, 0, -2) (t = 3), (0, 0, 2) (t = 7)")
    assert (v.score, v.codes) == (1, [])
    away = solve_text("sphere", ray="(0, 0, 5) + t(0, 0, 1)", sphere="x^2 + y^2 + z^2 = 4")
    assert check_solution(away, "no intersection (t < 0)").score == 1
    mirror = solve_text("reflect", direction="(1, 0, -1)", mirror="z = 0")
    v = check_solution(mirror, "R = (1/√2, 0, 1/√2) (n·L = 1/√2)")
    assert (v.score, v.codes) == (1, [])


@pytest.mark.parametrize(
    ("bracketed", "plain"),
    [
        ("(x = 2, y = 4, z = 0), front", "x = 2, y = 4, z = 0, front"),
        ("(x = 2, y = 4, z = 0), behind", "x = 2, y = 4, z = 0, behind"),
        ("front (x = 2, y = 4, z = 0)", "front, x = 2, y = 4, z = 0"),
        ("(t = 2)", "t = 2"),
        ("(t = 2), (2, 4, 0), front", "t = 2, (2, 4, 0), front"),
        ("(2, 4, 0) (t = 2), front", "(2, 4, 0), t = 2, front"),
        ("(2, 4, 0) (t = 7), front", "(2, 4, 0), t = 7, front"),
        ("(x = 2, y = 4, z = 0) (t = 7), front", "x = 2, y = 4, z = 0, t = 7, front"),
    ],
)
def test_named_values_in_brackets_are_read_as_without_them(bracketed, plain):
    """A bracket of named values (a point by its coordinates, a t) is no remark: it is read as
    the same values unbracketed, so a wrong t in brackets is marked (it was dropped as a reason,
    and ``(2, 4, 0) (t = 7), front`` was Right), and a point in brackets is a point (it was
    refused: "'x' is not allowed in an answer")."""
    got, want = check_solution(_plane(), bracketed), check_solution(_plane(), plain)
    assert (got.score, got.codes, got.correct) == (want.score, want.codes, want.correct)
    assert [(p.name, p.correct) for p in got.parts] == [(p.name, p.correct) for p in want.parts]


def test_a_wrong_t_in_brackets_costs_what_it_costs_unbracketed():
    v = check_solution(_plane(), "(2, 4, 0) (t = 7), front")
    assert (v.score, v.correct) == (sp.Rational(1, 2), False)
    assert [(p.name, p.given, p.correct) for p in v.parts] == [
        ("point", "(2, 4, 0)", True),
        ("t", "7", False),
        ("side", "front", True),
    ]


def test_working_in_brackets_is_still_a_remark():
    """``(t = 2 > 0)`` is working beside the answer, not a claim of t: a reason, not marked."""
    v = check_solution(_plane(), "(2, 4, 0), front (t = 2 > 0)")
    assert (v.score, v.codes) == (1, [])
    v = check_solution(_plane(), "(2, 4, 0) (n·v = -3), front")
    assert (v.score, v.codes) == (1, [])


# ----- A1: two sides named are refused, in either order -------------------------------------------


@pytest.mark.parametrize(
    ("answer", "first", "second"),
    [
        ("(2, 4, 0), front, behind", "front", "behind"),
        ("(2, 4, 0), behind, front", "behind", "front"),
        ("front (2, 4, 0), hits from behind", "front", "hits from behind"),
    ],
)
def test_two_sides_are_refused(answer, first, second):
    with pytest.raises(ParseError) as err:
        check_solution(_plane(), answer)
    a, b = ("front", "behind") if "front" in first else ("behind", "front")
    assert err.value.message == f"'{first}' and '{second}' say both {a} and {b}: which is it?"


def test_the_same_side_twice_is_one_side():
    assert check_solution(_plane(), "(2, 4, 0), front, hits the front").score == 1


# ----- A2: a miss said beside the points is a wrong claim -----------------------------------------


def _sphere(start: str = "(0, 0, -5)"):
    # the line meets x² + y² + z² = 4 at (0, 0, ±2)
    return solve_text("sphere", ray=f"{start} + t(0, 0, 1)", sphere="x^2 + y^2 + z^2 = 4")


def test_miss_beside_points_is_a_wrong_claim():
    v = check_solution(_sphere(), "(0, 0, -2), (0, 0, 2), misses")
    assert (v.score, v.codes) == (R(2, 3), ["miss-claimed"])
    assert said(v).splitlines()[1] == "The ray does meet the sphere: at (0, 0, −2) and (0, 0, 2)."
    v = check_solution(_plane(), "(2, 4, 0), front, it does not meet the plane")
    assert (v.score, v.codes) == (R(1, 2), ["miss-claimed"])
    assert said(v).splitlines()[1] == "The ray does meet the plane: at (2, 4, 0), when t = 2."
    assert check_solution(_plane(), "(2, 4, 0), front, parallel").codes == ["miss-claimed"]


def test_miss_beside_the_lines_points_behind_the_start_is_the_rays_reading():
    v = check_solution(_sphere("(0, 0, 5)"), "(0, 0, 2), (0, 0, -2), no intersection")
    assert (v.score, v.reading) == (1, "ray")


# ----- C1: a ray that starts inside a box only leaves it ------------------------------------------


def test_miss_claimed_from_inside_a_box_says_where_it_leaves():
    box = solve_text("box", ray="(2, 2, 2) + t(0, 1, 0)", box="x=0, x=4, y=0, y=4, z=0, z=4")
    v = check_solution(box, "misses")
    assert v.codes == ["miss-claimed"]
    assert said(v).splitlines()[1] == (
        "The ray does meet the box: it starts inside it and leaves it at (2, 4, 2), when t = 2."
    )


# ----- A3, C2: a vector too many in a normal answer; the zero vector ------------------------------


def _normal():
    return solve_text("normal", sphere="(x - 1)^2 + y^2 + z^2 = 4", point="(1, 2, 0)")


def test_a_third_vector_in_a_normal_answer_is_one_too_many():
    v = check_solution(_normal(), "(0, 2, 0), (0, 1, 0), (0, -1, 0)")
    assert v.codes == ["extra-root"]
    assert [(p.name, p.correct) for p in v.parts] == [
        ("normal", True),
        ("extra", False),
        ("unit_normal", True),
    ]
    assert said(v).splitlines()[1] == (
        "(0, -1, 0) is one vector too many: the answer is the normal (0, 2, 0) and, if you give "
        "it, the unit normal (0, 1, 0)."
    )


@pytest.mark.parametrize("answer", ["(0, 0, 0)", "(0, 2, 0), (0, 0, 0)"])
def test_the_zero_vector_has_no_direction(answer):
    v = check_solution(_normal(), answer)
    assert [d.key for d in v.diagnoses] == ["coordinate.zero"]
    assert said(v).splitlines()[1] == (
        "(0, 0, 0) is the zero vector: it has no direction, so it cannot be a direction at all "
        "(a normal, L or R)."
    )


# ----- A4: a t in an answer about a mirror shape is read as P(t), and marked beside the point -----


def _mirror_sphere():
    # down the z-axis onto x² + y² + z² = 4: hits (0, 0, 2) at t = 3, R = (0, 0, 1)
    return solve_text("reflect", ray="(0, 0, 5) + t(0, 0, -1)", sphere="x^2 + y^2 + z^2 = 4")


@pytest.mark.parametrize(
    ("answer", "score", "codes", "line"),
    [
        ("t = 3, (0, 0, 2), (0, 0, 1)", 1, [], None),
        ("t = 4, (0, 0, 2), (0, 0, 1)", R(2, 3), ["wrong-value"], "t = 4 is not right: t = 3."),
        (
            "(0, 0, 2) at t = 4, (0, 0, 1)",
            R(2, 3),
            ["wrong-value"],
            "(0, 0, 2) is the ray's point at t = 3, not t = 4.",
        ),
        ("t = 3, (0, 0, 1)", 1, [], None),
        ("t = 5, R = (0, 0, 1)", R(1, 2), ["wrong-value"], "t = 5 is not right: t = 3."),
        (
            "(0, 0, 2), (0, 0, -2), (0, 0, 1)",
            R(2, 3),
            ["extra-root"],
            "(0, 0, -2) is one vector too many: the answer is the point where the ray meets the "
            "sphere first, (0, 0, 2), and R.",
        ),
    ],
)
def test_mirror_shape_reads_t_and_extra_points(answer, score, codes, line):
    v = check_solution(_mirror_sphere(), answer)
    assert (v.score, v.codes) == (score, codes)
    if line is not None:
        assert said(v).splitlines()[1] == line


def test_t_alone_off_a_mirror_shape_is_its_hit_point():
    v = check_solution(_mirror_sphere(), "t = 3")
    assert (v.score, v.codes) == (R(1, 2), ["missing-part"])
    assert [(p.name, p.correct) for p in v.parts] == [("hit", True), ("reflected", False)]
    assert "The question also asks where the ray hits the mirror" not in said(v)


# ----- B2: an unlabelled list of a box's points claims no order -----------------------------------


def test_box_points_unlabelled_are_marked_by_value():
    box = solve_text("box", ray="(-1, 1, 1) + t(1, 0, 0)", box="x=0, x=4, y=0, y=4, z=0, z=4")
    assert check_solution(box, "(4, 1, 1), (0, 1, 1)").score == 1
    assert check_solution(box, "t = 5, t = 1").score == 1
    assert check_solution(box, "(4, 1, 1)").score == R(1, 2)
    v = check_solution(box, "enters (4, 1, 1), leaves (0, 1, 1)")  # labels claim the order
    assert (v.score, v.codes) == (0, ["entry-exit-swapped"])
    assert check_solution(box, "t_in = 5, t_out = 1").codes == ["entry-exit-swapped"]


# ----- B1: what a pasted question asks is what is marked ------------------------------------------


def test_a_pasted_question_marks_what_its_reading_asks():
    from solver.parse.question import read_question

    side = read_question(
        "Where does the ray (0, 0, 6) + t(1, 2, -3) hit the plane z = 0? Front or back?"
    )
    first = read_question(
        "Find where the ray (0, 0, -5) + t(0, 0, 1) meets the sphere x^2 + y^2 + z^2 = 4, and "
        "which point it meets first."
    )
    where = read_question("Where does the ray (0, 0, 6) + t(1, 2, -3) hit the plane z = 0?")
    assert (side.asks, first.asks, where.asks) == (("side",), ("first",), ())
    v = check_solution(_plane(), "(2, 4, 0)", require=side.asks)
    assert (v.score, v.codes) == (R(1, 2), ["missing-part"])
    v = check_solution(_sphere(), "(0, 0, -2), (0, 0, 2)", require=first.asks)
    assert (v.score, v.codes) == (R(1, 2), ["missing-part"])
    assert said(v).splitlines()[1] == (
        "The question also asks which point the ray meets first: (0, 0, −2) (write first (…))."
    )
    assert check_solution(_sphere(), "first (0, 0, -2), (0, 0, 2)", require=first.asks).score == 1


def test_the_catalogue_asks_what_its_questions_ask():
    """check ID requires the side where the exercise's answer has one: the same parts its
    question's reading asks (one rule for check ID and solve "QUESTION")."""
    from solver import catalogue
    from solver.parse.question import read_question

    for ex in catalogue.catalogue().values():
        if ex.kind not in ("plane", "sphere"):
            continue
        asked = ("side",) if "side" in ex.answer else ()
        assert read_question(ex.question).asks == asked, ex.id


# ----- A6: a side named on a shape whose graph has one (a triangle) is marked as on a plane ------

_TRIANGLES = [  # n = (0, 0, 16) for both; n·v < 0: the front, n·v > 0: the back
    ("(1, 1, 5) + t(0, 0, -1)", "(1, 1, 0)", "front", "behind"),
    ("(1, 1, -5) + t(0, 0, 2)", "(1, 1, 0)", "behind", "front"),
]


@pytest.mark.parametrize(("ray", "point", "side", "other"), _TRIANGLES)
def test_a_wrong_side_on_a_triangle_counts_against(ray, point, side, other):
    solved = solve_text("triangle", ray=ray, triangle="(0, 0, 0), (4, 0, 0), (0, 4, 0)")
    verdict = check_solution(solved, f"{point}, {other}")
    assert (verdict.score, [d.code for d in verdict.diagnoses]) == (R(1, 2), ["wrong-side"])
    right = check_solution(solved, f"{point}, {side}")
    assert (right.score, right.diagnoses) == (1, ())


def test_a_triangle_answer_without_a_side_is_not_asked_for_one():
    solved = solve_text(
        "triangle", ray="(1, 1, 5) + t(0, 0, -1)", triangle="(0, 0, 0), (4, 0, 0), (0, 4, 0)"
    )
    assert check_solution(solved, "(1, 1, 0)").score == 1


# ----- "no intersection" beside a mirror's hit point is a wrong claim ---------------------------


def test_a_miss_said_beside_the_hit_off_a_mirror_plane_is_wrong():
    """It was dropped: ``(0, 0, 0), (0, 0, 1), misses`` was Right."""
    mirror = solve_text("reflect", ray="(0, 0, 5) + t(0, 0, -1)", mirror="z = 0")
    v = check_solution(mirror, "(0, 0, 0), (0, 0, 1), misses")
    assert (v.score, v.correct, v.codes) == (sp.Rational(2, 3), False, ["miss-claimed"])
    assert [(p.name, p.given, p.correct) for p in v.parts] == [
        ("hit", "(0, 0, 0)", True),
        ("reflected", "(0, 0, 1)", True),
        ("claim", "misses", False),
    ]
    assert sentences(v)[-1] == "The ray does meet the plane: at (0, 0, 0), when t = 5."
    right = check_solution(mirror, "(0, 0, 0), (0, 0, 1)")
    assert (right.score, right.codes) == (1, [])


def test_a_miss_said_beside_the_hit_off_a_sphere_is_wrong():
    r = "(-27/(19*sqrt(14)), -65/(19*sqrt(14)), -10/(19*sqrt(14)))"
    v = check_exercise("reflect-sphere-example-2", f"(-2, -2, 7), {r}, no intersection")
    assert (v.score, v.codes) == (sp.Rational(2, 3), ["miss-claimed"])
    assert sentences(v)[-1] == (
        "The ray does meet the sphere: at (−2, −2, 7) and (−20/7, −32/7, 37/7)."
    )


def test_a_ray_that_misses_the_mirror_is_still_right_to_say_so():
    away = solve_text("reflect", ray="(0, 0, 5) + t(0, 0, 1)", mirror="z = 0")
    assert (
        check_solution(away, "no intersection").score,
        check_solution(away, "misses").codes,
    ) == (
        1,
        [],
    )


# ----- a normal beside the answer on a plane or a triangle is marked ----------------------------


@pytest.mark.parametrize(
    ("normal", "right"),
    [
        ("(0, 0, 1)", True),
        ("(0, 0, -3)", False),  # the other way: a normal, but it gives the wrong side
        ("(0, 0, 3)", True),  # any positive multiple
        ("(0, 0, 0.5)", True),
        ("(1, 2, -3)", False),  # the ray's direction, not the normal
        ("(0, 0, 0)", False),
    ],
)
def test_a_normal_beside_a_planes_point_is_marked(normal, right):
    """It was dropped: ``n = (9, 9, 9)`` beside a right point and side was Right."""
    v = check_solution(_plane(), f"(2, 4, 0), front, n = {normal}")
    assert [(p.name, p.given, p.correct, p.asked) for p in v.parts][-1] == (
        "normal",
        normal,
        right,
        False,
    )
    if right:
        assert (v.score, v.codes) == (1, [])
    else:
        assert (v.score, v.codes) == (sp.Rational(1, 2), ["wrong-value"])
        other = (
            f"{normal} is not a normal of the plane: its normal is (0, 0, 1), "
            "or any positive multiple of it (the other way gives the wrong side)."
        )
        assert sentences(v)[-1] == _NOT_NORMAL.get(normal, other).format(normal)


_NOT_NORMAL = {
    "(0, 0, -3)": "{} points the other way: the normal of z = 0 is read from its coefficients,"
    " n = (0, 0, 1); the other way is a normal too, but it gives the wrong side (the front of"
    " the plane is the side n points to).",
}


def test_a_normal_beside_a_triangles_point_is_marked():
    tri = solve_text(
        "triangle", ray="(1/4, 1/4, 5) + t(0, 0, -1)", triangle="(0, 0, 0), (1, 0, 0), (0, 1, 0)"
    )
    assert check_solution(tri, "(1/4, 1/4, 0), n = (0, 0, 2)").score == 1
    v = check_solution(tri, "(1/4, 1/4, 0), n = (0, 1, 2)")
    assert (v.score, v.codes) == (sp.Rational(1, 2), ["wrong-value"])


@pytest.mark.parametrize(("label", "what"), [("R", "R"), ("L", "L"), ("reflected", "R")])
def test_a_reflections_vector_where_nothing_reflects_is_one_too_many(label, what):
    """It was dropped: ``(2, 4, 0), front, R = (1, 2, 3)`` was Right. It is a vector too many,
    as an unlabelled third vector is."""
    v = check_solution(_plane(), f"(2, 4, 0), front, {label} = (1, 2, 3)")
    assert (v.score, v.codes) == (sp.Rational(1, 2), ["extra-root"])
    assert sentences(v)[-1] == (
        f"{what} = (1, 2, 3) is one vector too many: nothing reflects in this question, so it "
        f"has no {what}."
    )
    box = check_exercise("box-exercise", f"enters (5, 4, 3), leaves (2, 1, 0), {label} = (1, 2, 3)")
    assert (box.score, box.codes) == (sp.Rational(2, 3), ["extra-root"])


# ----- a t, or a 'first' point, where the question has no ray --------------------------------

R_EXAMPLE = "R = (1/√6, -1/√6, 2/√6)"


@pytest.mark.parametrize(
    ("exercise", "answer"),
    [
        ("reflect-example", f"{R_EXAMPLE}, t = 7"),
        ("reflect-example", f"t = 1, {R_EXAMPLE}"),
        ("normal-example-2", "n = (0, 3, 4), unit normal (0, 3/5, 4/5), t = 7"),
    ],
)
def test_a_t_where_there_is_no_ray_is_one_value_too_many(exercise, answer):
    """It was dropped: each answer was Right."""
    v = check_exercise(exercise, answer)
    assert (v.correct, v.codes) == (False, ["extra-root"])
    given = "7" if "7" in answer else "1"
    assert sentences(v)[-1] == (
        f"t = {given} is one value too many: this question has no ray, so it has no t."
    )


def test_a_first_point_where_there_is_no_ray_is_one_vector_too_many():
    """It was taken as the hit point and then dropped (there is none): Right."""
    v = check_exercise("reflect-example", f"{R_EXAMPLE}, first (9, 9, 9)")
    assert (v.score, v.codes) == (sp.Rational(1, 2), ["extra-root"])
    assert [(p.name, p.given, p.correct) for p in v.parts][-1] == ("extra", "(9, 9, 9)", False)


def test_off_a_shape_a_first_point_is_still_the_hit():
    v = check_exercise("reflect-sphere-example-1", "first (4, 0, 0), R = (1/√3, −1/√3, −1/√3)")
    assert (v.score, v.codes) == (1, [])


# ----- too few figures: the number that is too short named, the others kept ---------------------


def test_too_few_figures_names_the_one_number_and_keeps_the_exact_ones():
    """(0.1, -0.7, 0.7) for (1/10, -1/√2, 7/10): 0.1 and 0.7 are exact. The sentence said the
    whole vector had too few figures and advised (0.10, -0.71, 0.70), when (0.1, -0.71, 0.7)
    is what counts."""
    v = check_exercise("reflect-exercise", "(0.1, -0.7, 0.7)")
    assert sentences(v)[1] == (
        "-0.7 has too few significant figures: the rule asks for at least 2. It is right to the "
        "digits written, so give (0.1, -0.71, 0.7), or the exact value (1/10, −1/√2, 7/10) ≈ "
        "(0.1, −0.7071, 0.7)."
    )
    assert check_exercise("reflect-exercise", "(0.1, -0.71, 0.7)").correct


def test_too_few_figures_in_every_number_names_the_vector():
    v = check_exercise("reflect-example", "(0.4, -0.4, 0.8)")
    assert sentences(v)[1].startswith("(0.4, -0.4, 0.8) has too few significant figures")
    assert "so give (0.41, -0.41, 0.82)" in sentences(v)[1]
