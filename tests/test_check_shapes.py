# ruff: noqa: E501  (the cases are one line each: the answer, its score, codes and sentences)
"""Checking answers to a cylinder and a triangle (and a ray reflected off either), which have
no marker of their own: the points come from each shape's Crossings, under the same fair rules
as the sphere's (the line's roots behind the start, which is met first, a miss), and the part
of a cylinder a point is on when the answer names it. Each case is worked by hand: a cylinder
of radius 1 about the y-axis from y = 0 to y = 2, and the triangle (0,0,0), (1,0,0), (0,1,0)."""

from __future__ import annotations

import pytest
import sympy as sp

from solver import api, problems
from solver.check import check_solution
from solver.check.feedback import sentences
from solver.core.vector import Vec3
from solver.errors import ParseError
from solver.parse.answer.grammar import hint

CAPPED = "from (0, 0, 0) to (0, 2, 0) radius 1"
T_AS_POINTS = "The question asks where the ray meets it: each t given is read as the point P(t) of the ray there. Write the point itself too."
TRI = "(0, 0, 0), (1, 0, 0), (0, 1, 0)"

SHAPES = [
    ('cylinder', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, '(-1, 1, 0), (1, 1, 0)', '1', [], ['Right: (−1, 1, 0) and (1, 1, 0).']),
    ('cylinder', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, 't = 4, t = 6', '1', [], ['Right: (−1, 1, 0) and (1, 1, 0).', T_AS_POINTS]),
    ('cylinder', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, '(-1, 1, 0)', '1/2', ['missing-root'], ['Partly right (1/2 of the marks). The answer is (−1, 1, 0) and (1, 1, 0).', 'The line meets the cylinder at 2 points: (1, 1, 0) (t = 6) is missing.']),
    ('cylinder', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, '(1, 1, 0), (-1, 1, 0), (0, 1, 0)', '2/3', ['extra-root'], ['Partly right (2/3 of the marks). The answer is (−1, 1, 0) and (1, 1, 0).', '(0, 1, 0) is one point too many: it is not a point where the line meets the cylinder.']),
    ('cylinder', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, '(-1, 1, 0) on the side, (1, 1, 0) top', '2/3', ['wrong-side'], ['Partly right (2/3 of the marks). The answer is (−1, 1, 0) and (1, 1, 0).', '(1, 1, 0) is on the side of the cylinder, not on the top (the disc at A + u).']),
    ('cylinder', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, 'just touches at (-1, 1, 0)', '1/3', ['touch-claimed'], ['Partly right (1/3 of the marks). The answer is (−1, 1, 0) and (1, 1, 0).', 'The ray does not just touch the cylinder: it goes through it, meeting it at (−1, 1, 0) and (1, 1, 0).']),
    ('cylinder', '(0, -3, 0) + t(0, 1, 0)', CAPPED, 'the base at (0, 0, 0), the top at (0, 2, 0)', '1', [], ['Right: (0, 0, 0) and (0, 2, 0).']),
    ('cylinder', '(0, -3, 0) + t(0, 1, 0)', CAPPED, '(0, 0, 0) on the side, (0, 2, 0) top', '2/3', ['wrong-side'], ['Partly right (2/3 of the marks). The answer is (0, 0, 0) and (0, 2, 0).', '(0, 0, 0) is on the base (the disc at A) of the cylinder, not on the side.']),
    ('cylinder', '(0, -3, 0) + t(0, 1, 0)', CAPPED, '(0, 0, 0) on a cap, (0, 2, 0) on a cap', '1', [], ['Right: (0, 0, 0) and (0, 2, 0).']),
    ('cylinder', '(0, -3, 0) + t(0, 1, 0)', CAPPED, 'no intersection', '0', ['miss-claimed'], ['Not right. The answer is (0, 0, 0) and (0, 2, 0).', 'The ray does meet the cylinder: at (0, 0, 0) and (0, 2, 0).']),
    ('cylinder', '(0, -3, 0) + t(0, 1, 0)', 'x^2 + z^2 = 1', 'no intersection', '1', [], ['Right: no intersection.']),
    ('cylinder', '(0, -3, 0) + t(0, 1, 0)', 'x^2 + z^2 = 1', '(0, 0, 0)', '0', ['hit-claimed'], ['Not right. The answer is no intersection.', 'The ray does not meet the cylinder, so (0, 0, 0) cannot be a point of intersection.']),
    ('cylinder', '(0, 1, 0) + t(1, 0, 0)', CAPPED, '(1, 1, 0)', '1', [], ['Right: (1, 1, 0).', 'This answer reads the problem as the ray itself (t ≥ 0): only the points ahead of its start count.']),
    ('cylinder', '(0, 1, 0) + t(1, 0, 0)', CAPPED, '(-1, 1, 0), (1, 1, 0)', '1', [], ['Right: (−1, 1, 0) and (1, 1, 0).', "This answer reads the problem as the line P = P₀ + t·v for every real t, as the notes do when they solve for t: it counts the points behind the ray's start too."]),
    ('cylinder', '(0, 1, 0) + t(1, 0, 0)', CAPPED, '(-1, 1, 0)', '1/2', ['behind-only'], ['Partly right (1/2 of the marks). The answer is (−1, 1, 0) and (1, 1, 0).', "(−1, 1, 0) is at t = −1 < 0, behind the ray's start (0, 1, 0): the line meets the cylinder there, but the ray never reaches it. The ray itself meets the cylinder at (1, 1, 0) (t = 1).", "This answer reads the problem as the line P = P₀ + t·v for every real t, as the notes do when they solve for t: it counts the points behind the ray's start too."]),
    ('cylinder', '(-5, 1, 1) + t(1, 0, 0)', CAPPED, 'touches at (0, 1, 1)', '1', [], ['Right: (0, 1, 1).']),
    ('cylinder', '(-5, 1, 1) + t(1, 0, 0)', CAPPED, 'crosses at (0, 1, 1)', '1/2', ['cross-claimed'], ['Partly right (1/2 of the marks). The answer is (0, 1, 1).', 'The ray only touches the cylinder, at (0, 1, 1) (t = 5): it does not go through it, so there is no second point.']),
    ('triangle', '(1/4, 1/4, 5) + t(0, 0, -1)', TRI, '(1/4, 1/4, 0)', '1', [], ['Right: (1/4, 1/4, 0).']),
    ('triangle', '(1/4, 1/4, 5) + t(0, 0, -1)', TRI, 't = 5', '1', [], ['Right: (1/4, 1/4, 0).', T_AS_POINTS]),
    ('triangle', '(1/4, 1/4, 5) + t(0, 0, -1)', TRI, '(1/4, 1/4, 1)', '0', ['not-on-object', 'coordinate'], ['Not right. The answer is (1/4, 1/4, 0).', "(1/4, 1/4, 1) is the ray's point at t = 4, which is not on the triangle: the answer is at t = 5.", 'In (1/4, 1/4, 1) the z-coordinate is wrong: the answer is (1/4, 1/4, 0).']),
    ('triangle', '(1/4, 1/4, 5) + t(0, 0, -1)', TRI, '(1/2, 1/4, 0)', '0', ['not-on-ray', 'coordinate'], ['Not right. The answer is (1/4, 1/4, 0).', '(1/2, 1/4, 0) is not on the ray: no t gives P₀ + t·v = (1/2, 1/4, 0) (the ray starts at (1/4, 1/4, 5)), so the ray cannot meet the triangle there.', 'In (1/2, 1/4, 0) the x-coordinate is wrong: the answer is (1/4, 1/4, 0).']),
    ('triangle', '(1/4, 1/4, 5) + t(0, 0, -1)', TRI, 'no intersection', '0', ['miss-claimed'], ['Not right. The answer is (1/4, 1/4, 0).', 'The ray does meet the triangle: at (1/4, 1/4, 0).']),
    ('triangle', '(2, 2, 5) + t(0, 0, -1)', TRI, 'misses', '1', [], ['Right: no intersection.']),
    ('triangle', '(2, 2, 5) + t(0, 0, -1)', TRI, '(2, 2, 0)', '0', ['hit-claimed'], ['Not right. The answer is no intersection.', 'The ray does not meet the triangle, so (2, 2, 0) cannot be a point of intersection.']),
    ('triangle', '(1/2, 1/2, 5) + t(0, 0, -1)', TRI, '(1/2, 1/2, 0) on the edge', '1', [], ['Right: (1/2, 1/2, 0).']),
    ('triangle', '(1/2, 1/2, 5) + t(0, 0, -1)', TRI, '(1/2, 1/2, 0)', '1', [], ['Right: (1/2, 1/2, 0).']),
    ('triangle', '(1/4, 1/4, -5) + t(0, 0, -1)', TRI, 'no intersection', '1', [], ['Right: no intersection.', 'This answer reads the problem as the ray itself (t ≥ 0): only the points ahead of its start count.']),
    ('triangle', '(1/4, 1/4, -5) + t(0, 0, -1)', TRI, '(1/4, 1/4, 0)', '1', [], ['Right: (1/4, 1/4, 0).', "This answer reads the problem as the line P = P₀ + t·v for every real t, as the notes do when they solve for t: it counts the points behind the ray's start too."]),
    # edge-on (the ray in the triangle's plane): it runs across the triangle between two edges
    ('triangle', '(-1, 1/4, 0) + t(1, 0, 0)', TRI, '(0, 1/4, 0), (3/4, 1/4, 0)', '1', [], ['Right: (0, 1/4, 0) and (3/4, 1/4, 0).']),
    ('triangle', '(-1, 1/4, 0) + t(1, 0, 0)', TRI, 'no intersection', '0', ['miss-claimed'], ['Not right. The answer is (0, 1/4, 0) and (3/4, 1/4, 0).', 'The ray does meet the triangle: at (0, 1/4, 0) and (3/4, 1/4, 0).']),
]  # fmt: skip

REFLECTIONS = [
    ('reflect', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, 'cylinder', '(-1, 1, 0), R = (-1, 0, 0)', '1', [], ['Right: hits at (−1, 1, 0), R = (−1, 0, 0).']),
    ('reflect', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, 'cylinder', '(1, 1, 0), R = (-1, 0, 0)', '1/2', ['far-root'], ['Partly right (1/2 of the marks). The answer is hits at (−1, 1, 0), R = (−1, 0, 0).', 'The ray starts at (−5, 1, 0), so it meets (−1, 1, 0) first (t = 4); (1, 1, 0) is the second point the line meets (t = 6).']),
    ('reflect', '(-5, 1, 0) + t(1, 0, 0)', CAPPED, 'cylinder', 'R = (-1, 0, 0)', '1/2', ['missing-part'], ['Partly right (1/2 of the marks). The answer is hits at (−1, 1, 0), R = (−1, 0, 0).', 'The question also asks where the ray hits the mirror: at (−1, 1, 0).']),
    ('reflect', '(1/4, 1/4, 5) + t(0, 0, -1)', TRI, 'triangle', '(1/4, 1/4, 0), R = (0, 0, 1)', '1', [], ['Right: hits at (1/4, 1/4, 0), R = (0, 0, 1).']),
    ('reflect', '(1/4, 1/4, 5) + t(0, 0, -1)', TRI, 'triangle', '(1/4, 1/4, 0), R = (0, 0, -1)', '1/2', ['reflected-sign'], ['Partly right (1/2 of the marks). The answer is hits at (1/4, 1/4, 0), R = (0, 0, 1).', '(0, 0, -1) is −R, the reflected direction reversed: R = 2(n·L)n − L = (0, 0, 1). Check the sign of L (it points towards the light, L = −v/‖v‖ = (0, 0, 1)) and of n·L.']),
    ('reflect', '(2, 2, 5) + t(0, 0, -1)', TRI, 'triangle', 'no intersection', '1', [], ['Right: no intersection.']),
    ('reflect', '(2, 2, 5) + t(0, 0, -1)', TRI, 'triangle', '(2, 2, 0), R = (0, 0, 1)', '0', ['hit-claimed'], ['Not right. The answer is no intersection.', 'The ray does not meet the triangle, so (2, 2, 0) cannot be a point of intersection.']),
]  # fmt: skip


@pytest.mark.parametrize(("kind", "ray", "shape", "answer", "score", "codes", "said"), SHAPES)
def test_a_shape_answer_is_marked_from_its_crossings(kind, ray, shape, answer, score, codes, said):
    v = check_solution(api.solve_text(kind, ray=ray, **{kind: shape}), answer)
    assert (v.score, v.codes, sentences(v)) == (sp.Rational(score), codes, said)


@pytest.mark.parametrize(
    ("family", "ray", "shape", "kind", "answer", "score", "codes", "said"), REFLECTIONS
)
def test_a_reflection_off_any_shape_is_marked(family, ray, shape, kind, answer, score, codes, said):
    solution = api.solve_text(family, ray=ray, **{kind: shape})
    assert solution.kind == f"reflect-{kind}"
    v = check_solution(solution, answer)
    assert (v.score, v.codes, sentences(v)) == (sp.Rational(score), codes, said)


def test_a_wrong_part_weighs_against_and_the_right_one_nothing():
    s = api.solve_text("cylinder", ray="(0, -3, 0) + t(0, 1, 0)", cylinder=CAPPED)
    v = check_solution(s, "(0, 0, 0) on the side, (0, 2, 0) top")
    assert [(p.name, p.expected, p.correct, p.asked) for p in v.parts] == [
        ("point 1", s.result.crossings.items[0].point, True, True),
        ("point 2", s.result.crossings.items[1].point, True, True),
        ("part 1", "base", False, False),
        ("part 2", "top", True, False),
    ]
    assert [(d.code, d.part, d.variant) for d in v.diagnoses] == [("wrong-side", "part 1", "part")]


def test_the_front_side_of_a_plane_is_still_the_front():
    s = api.solve_text("plane", ray="(1, 0, 0) + t(1, 0, -2)", plane="x + 2y - z - 3 = 0")
    v = check_solution(s, "(5/3, 0, -4/3), it hits the back side")
    assert (v.score, v.codes) == (1, [])


@pytest.mark.parametrize("kind", sorted(problems.KINDS))
def test_every_kind_of_problem_has_its_own_answer_hint(kind):
    assert hint(kind) != hint()


def test_an_unreadable_answer_to_a_cylinder_says_how_to_write_one():
    s = api.solve_text("cylinder", ray="(-5, 1, 0) + t(1, 0, 0)", cylinder=CAPPED)
    with pytest.raises(ParseError) as err:
        check_solution(s, "the ray touches it and crosses it")
    assert err.value.hint == hint("cylinder")


def test_r_off_a_mirror_cylinder_with_its_normal_not_made_unit_is_named():
    """R = 2(n·L)n − L with n = (2, 0, 0), the radial vector at (2, 0, 2) not made a unit
    vector, is named as off a mirror sphere (the shape's own raw normal, ``raw_normal_at``)."""
    solution = api.solve_text(
        "reflect", ray="(3,0,1)+t(-1,0,1)", cylinder="from (0,0,0) to (0,0,4) radius 2"
    )
    v = check_solution(solution, "(2,0,2), R = (7/√2, 0, 1/√2)")
    assert (v.score, v.codes) == (sp.Rational(1, 2), ["normal-not-unit"])
    cylinder = solution.problem["cylinder"]
    assert cylinder.raw_normal_at(Vec3(2, 0, 2)) == Vec3(2, 0, 0)
    assert cylinder.raw_normal_at(Vec3(0, 0, 4)) == Vec3(0, 0, 4)  # the top cap: u


def test_a_point_on_a_cylinders_side_beyond_its_cap_is_said_to_be_so():
    solution = api.solve_text(
        "cylinder", ray="(3,0,1)+t(-1,0,1)", cylinder="from (0,0,0) to (0,0,4) radius 2"
    )
    v = check_solution(solution, "(2,0,2) and (-2,0,6)")
    assert v.score == sp.Rational(1, 2)
    assert sentences(v)[1] == (
        "(-2,0,6) is the ray's point at t = 5, where the line meets the cylinder's surface "
        "extended beyond the cylinder itself, so it is not on the cylinder: the answer is at t = 3."
    )
