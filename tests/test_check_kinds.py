# ruff: noqa: E501  (the sentences are one line each)
"""One marker for every shape: the plane and the box are marked by the any-shape marker from
their crossings, like the sphere, the cylinder and the triangle, with only what is truly their
own named on their registry lines (the plane's side, the box's entry and exit). So a fact the
marker decides (a t alone read as P(t), a t accepted to its digits, a t for a ray that meets
nothing, "first" on a surface met once) is decided the same way for every kind."""

from __future__ import annotations

import pytest
import sympy as sp

from solver import registry
from solver.api import solve_text
from solver.check import check_exercise, check_solution
from solver.check.feedback import sentences
from solver.check.marks import on_surface
from solver.check.rules import DIGITS
from solver.core.exact import order_key
from solver.core.shapes.box import t_at
from solver.core.vector import Vec3
from solver.parse.answer.grammar import parse_answer

BOX = "x=0, x=5, y=0, y=4, z=0, z=-2"
T_AS_POINTS = "The question asks where the ray meets it: each t given is read as the point P(t) of the ray there. Write the point itself too."


def test_every_shape_is_marked_by_one_marker_with_its_own_hooks_named_on_its_line():
    marks = {k.mark for k in registry.SHAPES.values()}
    assert len(marks) == 1
    assert registry.kind("plane").own_marks is not None  # its side
    assert registry.kind("box").apart is not None  # its entry and exit
    others = [k for k in registry.SHAPES if k not in ("plane", "box")]
    assert all(
        registry.kind(k).own_marks is None and registry.kind(k).apart is None for k in others
    )


@pytest.mark.parametrize(
    ("kind", "ray", "shape", "answer", "said"),
    [
        # plane-example's t = 2/3, for every kind a t is said to be t, not a point
        (
            "plane",
            "(1, 0, 0) + t(1, 0, -2)",
            "x + 2y - z - 3 = 0",
            "t = 0.667",
            "0.667 is 2/3 ≈ 0.6667 rounded at its last digit, so it counts; the exact value is 2/3.",
        ),
        # y = 1 meets x² + y² = 4 at x = ±√3: t = 5 ∓ √3 from x = −5
        (
            "sphere",
            "(-5, 1, 0) + t(1, 0, 0)",
            "x^2 + y^2 + z^2 = 4",
            "t = 3.27, t = 6.73",
            "3.27 is 5 − √3 ≈ 3.268 rounded at its last digit, so it counts; the exact value is 5 − √3.",
        ),
        # from (−3, 1, −1) along (3, 1, 0): x = 0 at t = 1, x = 5 at t = 8/3
        (
            "box",
            "(-3, 1, -1) + t(3, 1, 0)",
            BOX,
            "t = 1, t = 2.67",
            "2.67 is 8/3 ≈ 2.667 rounded at its last digit, so it counts; the exact value is 8/3.",
        ),
    ],
)
def test_a_t_accepted_to_its_digits_is_said_as_t_for_every_kind(kind, ray, shape, answer, said):
    v = check_solution(solve_text(kind, ray=ray, **{kind: shape}), answer)
    lines = sentences(v)
    assert said in lines
    assert T_AS_POINTS in lines
    assert all(p.correct for p in v.parts)


@pytest.mark.parametrize(
    ("kind", "ray", "shape", "said"),
    [
        (
            "plane",
            "(0, 0, 1) + t(1, 0, 0)",
            "z = 0",
            "The ray never meets the plane (n·v = 0: it is parallel to it), so 7 cannot be a point of intersection.",
        ),
        (
            "box",
            "(9, 9, 9) + t(1, 0, 0)",
            BOX,
            "The ray misses the box, so 7 cannot be a point of intersection.",
        ),
        (
            "sphere",
            "(-5, 3, 0) + t(1, 0, 0)",
            "x^2 + y^2 + z^2 = 4",
            "The ray does not meet the sphere, so 7 cannot be a point of intersection.",
        ),
    ],
)
def test_a_t_for_a_ray_that_meets_nothing_is_read_as_its_point_for_every_kind(
    kind, ray, shape, said
):
    v = check_solution(solve_text(kind, ray=ray, **{kind: shape}), "t = 7")
    assert v.score == 0
    assert v.codes == ["hit-claimed"]
    assert sentences(v)[1] == said
    assert [(p.name, p.given) for p in v.parts] == [("status", "7")]


def test_first_on_a_surface_met_once_is_its_point_and_on_a_solid_one_of_its_points():
    plane = [check_exercise("plane-example", a) for a in ("first (5/3, 0, -4/3)", "(5/3, 0, -4/3)")]
    assert [v.score for v in plane] == [sp.Rational(1, 2)] * 2  # the side is asked too
    assert [p.name for p in plane[0].parts] == ["point", "side"]
    assert plane[0].expected == plane[1].expected
    sphere = [check_exercise("sphere-example", a) for a in ("first (-2, 1, 0)", "(-2, 1, 0)")]
    assert [v.score for v in sphere] == [sp.Rational(1, 2)] * 2
    assert [p.name for p in sphere[0].parts] == ["first", "point 1", "point 2"]


def test_t_alone_is_read_as_the_point_for_the_plane_as_for_the_sphere():
    plane = check_exercise("plane-example", "t = 2/3")
    sphere = check_exercise("sphere-example", "t = 1, t = 2")
    assert [(p.name, p.given, p.correct) for p in plane.parts] == [
        ("point", "2/3", True),
        ("side", None, False),
    ]
    assert plane.score == sp.Rational(1, 2) and sphere.score == 1
    assert T_AS_POINTS in sentences(plane) and T_AS_POINTS in sentences(sphere)


def test_a_box_point_behind_the_start_is_one_the_line_meets_there():
    # the ray starts inside the box at (1, 1, −1): it leaves at x = 5 (t = 4); the line came in
    # at x = 0, t = −1, behind the start
    v = check_solution(
        solve_text("box", ray="(1, 1, -1) + t(1, 0, 0)", box=BOX), "(5, 1, -1), (0, 1, -1)"
    )
    # an unlabelled list claims no order: both points are where the line meets the box
    assert v.score == 1 and v.reading == "line"
    assert sentences(v)[1].startswith("This answer reads the problem as the line")


def test_the_box_swapped_and_off_box_crossings_stay_its_own():
    swapped = "enters (2, 1, 0), leaves (5, 4, 3)"
    assert check_exercise("box-exercise", swapped).codes == ["entry-exit-swapped"]
    # box-example-2's ray crosses the plane x = 5 at (5, 11, −3), outside the box
    v = check_exercise("box-example-2", "(7/2, 8, 0), (9/2, 10, -2), (5, 11, -3)")
    assert v.codes == ["extra-root"]
    assert sentences(v)[1].startswith(
        "(5, 11, -3) is where the ray crosses the plane x = 5, but that is outside the box"
    )


@pytest.mark.parametrize(
    ("point", "on"),
    # a decimal may be off by a unit in its last place (rounded or cut short): 3.9 may be 4
    [
        ("(5, 2, -1)", True),
        ("(2.5, 4, -1)", True),
        ("(2.5, 3.9, -1)", True),
        ("(2.5, 3.8, -1)", False),
        ("(5.2, 2, -1)", False),
        ("(2.5, 3.98, -1)", False),
        ("(2.5, 2, -1)", False),
    ],
)
def test_a_point_on_the_box_is_tested_to_its_digits_by_the_shared_surface_test(point, on):
    box = registry.kind("box").read(BOX)
    piece = parse_answer(point).pieces[0]
    assert on_surface(piece, box, DIGITS) is on


def test_the_t_where_a_line_meets_a_face_plane_and_the_sort_key():
    origin, direction = Vec3(9, 0, 0), Vec3(-1, sp.Rational(1, 2), 0)
    assert t_at(origin, direction, 0, 5) == 4
    assert t_at(origin, direction, 1, 4) == 8
    assert t_at(origin, direction, 2, -2) is None  # v has no z-component
    roots = [5 + sp.sqrt(3), 5 - sp.sqrt(3), sp.Rational(13, 2)]
    assert sorted(roots, key=order_key) == [5 - sp.sqrt(3), sp.Rational(13, 2), 5 + sp.sqrt(3)]
    assert str(order_key(sp.sqrt(2))) == "1.41421356237309504880168872421"  # 30 digits


@pytest.mark.parametrize(
    ("exercise", "answer", "said"),
    [
        # a point of the ray at the wrong t: the t is the slip, and the sentence says which
        (
            "plane-example",
            "(2, 0, -2), behind",
            "(2, 0, -2) is the ray's point at t = 1, which is not on the plane: the answer is at t = 2/3.",
        ),
        (
            "plane-example",
            "(7/3, 0, -8/3), behind",
            "(7/3, 0, -8/3) is the ray's point at t = 4/3, which is not on the plane: the answer is at t = 2/3.",
        ),
        (
            "reflect-sphere-example-1",
            "(3, -1, -1), R = (1/sqrt3, -1/sqrt3, -1/sqrt3)",
            "(3, -1, -1) is the ray's point at t = 2, which is not on the sphere: the answer is at t = 1.",
        ),
        # the line's point behind the start: not called the ray's
        (
            "plane-example",
            "(0, 0, 2), behind",
            "(0, 0, 2) is the line's point at t = −1, behind the ray's start, and it is not on the plane: the answer is at t = 2/3.",
        ),
        # off the ray too: the plane's own sentence
        (
            "plane-example",
            "(2, 1, -2), behind",
            "(2, 1, -2) is not on the plane x + 2y − z − 3 = 0: putting its coordinates into the plane's equation does not give a true equation.",
        ),
    ],
)
def test_a_point_of_the_ray_at_the_wrong_t_is_named_so(exercise, answer, said):
    v = check_exercise(exercise, answer)
    assert said in sentences(v)
    codes = [(d.code, d.variant) for d in v.diagnoses]
    variant = (
        "at-t" if "ray's point" in said else "at-t-behind" if "line's point" in said else "plane"
    )
    assert ("not-on-object", variant) in codes


@pytest.mark.parametrize(
    ("kind", "fields", "answer", "said"),
    [
        (
            "triangle",
            {"ray": "(0.2,0.2,1)+t(0,0,-1)", "triangle": "(0,0,0), (1,0,0), (0,1,0)"},
            "(0.2, 0.2, -1)",
            "(0.2, 0.2, -1) is the ray's point at t = 2, which is not on the triangle: the answer is at t = 1.",
        ),
        (
            "cylinder",
            {"ray": "(3,1,0)+t(-1,0,0)", "cylinder": "from (0,0,0) to (0,2,0) radius 1"},
            "(0, 1, 0), (-1, 1, 0)",
            "(0, 1, 0) is the ray's point at t = 3, which is not on the cylinder: the answer is at t = 2.",
        ),
    ],
)
def test_a_point_of_the_ray_at_the_wrong_t_is_named_so_for_any_shape(kind, fields, answer, said):
    v = check_solution(solve_text(kind, **fields), answer)
    assert said in sentences(v)


def test_a_point_of_a_line_lying_in_the_shape_is_not_said_to_be_off_it():
    solution = solve_text("plane", ray="(0,0,0)+t(1,0,0)", plane="z = 0")
    v = check_solution(solution, "(1, 0, 0)")
    assert not any(d.variant == "at-t" for d in v.diagnoses)
