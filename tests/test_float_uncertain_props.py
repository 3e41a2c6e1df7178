"""Property tests over random near-degenerate cylinders, boxes and triangles: float mode either
agrees with the exact engine (the line's case, where the ray starts, each crossing's event,
part and side of the start, t to rounding) or says the answer is uncertain; adaptive always
agrees with exact (certified values within their bound, or the exact engine's own answer).

The problems are built on the shapes' degenerate places with exact numbers (a rim point, a
corner, an edge, a cap's plane, a line along the axis at distance r, a tangent) and then
moved off them by 0, 10⁻¹⁶, 10⁻¹³ or 10⁻⁹, so the exact case is sometimes the degenerate one
and sometimes a neighbour within or just beyond float64's reach.
"""

from __future__ import annotations

import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver.core import Ray, Vec3
from solver.core.shapes.box import Box
from solver.core.shapes.cylinder import Cylinder
from solver.core.shapes.triangle import Triangle
from solver.modes import mode_info, solve_in_mode

SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
R = sp.Rational
SMALL = st.integers(-3, 3)
NUDGE = st.sampled_from([0, 0, R(1, 10**16), R(1, 10**13), R(1, 10**9), R(-1, 10**13)])
# an axis with two unit vectors across it, all rational
AXES = [
    (Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)),
    (Vec3(0, 0, 2), Vec3(1, 0, 0), Vec3(0, 1, 0)),
    (Vec3(3, 4, 0), Vec3(R(-4, 5), R(3, 5), 0), Vec3(0, 0, 1)),
    (Vec3(0, R(3, 10), R(4, 10)), Vec3(1, 0, 0), Vec3(0, R(-4, 5), R(3, 5))),
]


def small_vec(draw) -> Vec3:
    return Vec3(draw(SMALL), draw(SMALL), draw(SMALL))


def nudged(draw, v: Vec3) -> Vec3:
    """v moved by a random tiny amount along a random small direction."""
    e, d = draw(NUDGE), small_vec(draw)
    return v + d * e


@st.composite
def cylinder_problems(draw):
    u, w1, w2 = draw(st.sampled_from(AXES))
    A = small_vec(draw)
    r = draw(st.sampled_from([R(1), R(1, 2), R(2), R(1, 1000)]))
    capped = draw(st.booleans())
    level = draw(st.sampled_from([0, 1, R(1, 2)]))
    c, s = draw(st.sampled_from([(1, 0), (0, 1), (R(3, 5), R(4, 5)), (R(-4, 5), R(3, 5))]))
    rim = A + u * level + (w1 * c + w2 * s) * r  # on the side, at a cap's level or between
    case = draw(st.sampled_from(["through", "along", "cap-plane", "tangent", "far"]))
    lam = draw(st.sampled_from([1, 2, R(1, 2), -1]))
    if case == "through":  # a line through a rim point (or a side point), from anywhere
        d = small_vec(draw)
        if d.is_zero():
            d = u
        origin, direction = rim - d * lam, d
    elif case == "along":  # parallel to the axis, on the side (or just off it)
        origin, direction = rim - u * lam, u * draw(st.sampled_from([1, -1, 2, R(1, 3)]))
    elif case == "cap-plane":  # across the axis in a cap's plane (or just off it)
        k = draw(st.sampled_from([0, R(1, 2), 2]))
        direction = w1 * draw(st.sampled_from([1, 3])) + w2 * draw(SMALL)
        origin = A + u * level + w2 * k - direction * lam * 3
    elif case == "tangent":  # touching the side along w2 at a point of it
        origin, direction = rim - w2 * (c * 3) - w1 * (s * 3), w2 * c + w1 * s * -1
        if direction.is_zero():
            direction = w2
    else:  # a thin tube far away, the ray from the origin towards it
        A = Vec3(10**8, 0, 0)
        r = R(1, 1000)
        origin, direction = Vec3(0, 0, 0), Vec3(1, 0, draw(st.sampled_from([0, R(5, 10**12)])))
        u = Vec3(0, 1, 0)
    origin, direction = nudged(draw, origin), nudged(draw, direction)
    if direction.is_zero():
        direction = u
    return "cylinder", {"ray": Ray(origin, direction), "cylinder": Cylinder(A, u, r * r, capped)}


@st.composite
def box_problems(draw):
    lo = small_vec(draw)
    hi = lo + Vec3(*(draw(st.integers(1, 3)) for _ in range(3)))
    box = Box(lo, hi)
    ends = zip(lo, hi, strict=True)
    corner = Vec3(*(draw(st.sampled_from([a, b, (a + b) / 2])) for a, b in ends))
    d = small_vec(draw)
    if d.is_zero():
        d = Vec3(1, 1, 0)
    lam = draw(st.sampled_from([1, 2, R(1, 2), -1]))
    origin, direction = nudged(draw, corner - d * lam), nudged(draw, d)
    if direction.is_zero():
        direction = d
    return "box", {"ray": Ray(origin, direction), "box": box}


@st.composite
def triangle_problems(draw):
    a = small_vec(draw)
    b, c = a + small_vec(draw), a + small_vec(draw)
    if (b - a).cross(c - a).is_zero():
        b, c = a + Vec3(1, 0, 0), a + Vec3(0, 1, 0)
    tri = Triangle(a, b, c)
    wa, wb = draw(st.sampled_from([(0, 0), (1, 0), (R(1, 2), 0), (R(1, 2), R(1, 2)), (0, 1)]))
    point = a + (b - a) * wa + (c - a) * wb  # a corner, an edge's point or beside it
    case = draw(st.sampled_from(["through", "in-plane", "parallel"]))
    n = tri.normal
    if case == "through":
        d = small_vec(draw)
        d = n if d.is_zero() or sp.simplify(d.dot(n)) == 0 else d
    else:
        d = b - a if draw(st.booleans()) else c - b
    lam = draw(st.sampled_from([1, 2, -1]))
    origin = point - d * lam + (n * draw(st.sampled_from([1, -1])) if case == "parallel" else 0 * n)
    origin, direction = nudged(draw, origin), nudged(draw, d)
    return "triangle", {"ray": Ray(origin, direction), "triangle": tri}


def facts(found) -> tuple:
    """What the float answer must match: the line's case, the start, each crossing's event,
    part and class against the ray."""
    return (
        found.line,
        found.start,
        tuple((c.event, frozenset(c.part), c.where) for c in found.items),
    )


def close(a, b) -> bool:
    a, b = float(a), float(b)
    return abs(a - b) <= 1e-6 * (1 + abs(b))


def check(kind: str, problem: dict) -> None:
    exact = solve_in_mode(kind, problem, "exact").result.crossings
    flt = solve_in_mode(kind, problem, "float")
    if not mode_info(flt)["uncertain"]:
        got = flt.result.crossings
        assert facts(got) == facts(exact), (problem, got, exact)
        assert all(close(g.t, e.t) for g, e in zip(got.items, exact.items, strict=True))
    ada = solve_in_mode(kind, problem, "adaptive")
    info = mode_info(ada)
    got = ada.result.crossings
    assert facts(got) == facts(exact), (problem, got, exact)
    for g, e in zip(got.items, exact.items, strict=True):
        if info["fell_back"]:
            assert g.t == e.t
        else:
            # the error of the double itself, exactly (a double minus the exact value rounded
            # to a double can be one ulp while the true error is within the bound)
            err = abs((sp.Rational(float(g.t)) - e.t).evalf(40))
            assert err <= info["bound"] * (1 + 2**-40) + 1e-300


@SETTINGS
@given(cylinder_problems())
def test_float_cylinder_agrees_with_exact_or_says_uncertain(problem):
    check(*problem)


@SETTINGS
@given(box_problems())
def test_float_box_agrees_with_exact_or_says_uncertain(problem):
    check(*problem)


@SETTINGS
@given(triangle_problems())
def test_float_triangle_agrees_with_exact_or_says_uncertain(problem):
    check(*problem)


def test_the_issues_cylinders_right_or_flagged_in_float_and_right_in_adaptive():
    """The quoted cases: a rim (side and top one crossing), a far thin tube (two crossings,
    not one touch), a line in a cap's plane and a ray along an oblique axis at distance r."""
    drum = Cylinder(Vec3(0, 0, 0), Vec3(0, 1, 0), 1, True)
    tube = Cylinder(Vec3(10**8, 0, 0), Vec3(0, 1, 0), R(1, 10**6))
    oblique = Cylinder(Vec3(0, 0, 0), Vec3(R(1, 10), R(1, 10), 0), 1)
    cases = [
        (Ray(Vec3(0, 2, 2), Vec3(0, -1, -1)), drum),
        (Ray(Vec3(0, 0, 0), Vec3(1, 0, R(5, 10**12))), tube),
        (Ray(Vec3(-2, 1, 0), Vec3(1, 0, 0)), drum),
        (Ray(Vec3(0, 0, 1), Vec3(R(3, 10), R(3, 10), 0)), oblique),
    ]
    for ray, cyl in cases:
        check("cylinder", {"ray": ray, "cylinder": cyl})
    rim = solve_in_mode("cylinder", {"ray": cases[0][0], "cylinder": drum}, "float")
    assert [c.part for c in rim.result.crossings] == [("side", "top"), ("base",)]
    thin = solve_in_mode("cylinder", {"ray": cases[1][0], "cylinder": tube}, "float")
    assert [float(c.t) for c in thin.result.crossings] == [99999999.99913397, 100000000.00086603]
    assert mode_info(thin)["uncertain"] == []
    certified = solve_in_mode("cylinder", {"ray": cases[1][0], "cylinder": tube}, "adaptive")
    assert mode_info(certified)["fell_back"] is False  # the bounded form's discriminant too
    assert 0 < mode_info(certified)["bound"] < 1e-6
    for ray, cyl in cases[2:]:
        flt = solve_in_mode("cylinder", {"ray": ray, "cylinder": cyl}, "float")
        assert flt.result.status == "along"


def test_box_corner_touch_in_a_face_lists_its_three_faces_in_every_mode():
    """The line in the face z = 1 reaches the box only at the corner (1, 1, 1): on x = 1,
    y = 1 and z = 1 (exact listed two of them)."""
    problem = {"ray": Ray(Vec3(2, 0, 1), Vec3(-1, 1, 0)), "box": Box(Vec3(0, 0, 0), Vec3(1, 1, 1))}
    for mode in ("exact", "float", "adaptive"):
        (only,) = solve_in_mode("box", problem, mode).result.crossings.items
        assert [f.name + " = " + str(f.value) for f in only.part] == ["x = 1", "y = 1", "z = 1"]


def test_a_box_slab_crossed_shallowly_is_uncertain_in_float():
    """Found by the property test: the start 1e-13 above the face z = 1 and v nearly along it,
    so float's z-slab t (1/2 exactly) comes out with only three figures right: said, not hidden."""
    problem = {
        "ray": Ray(Vec3(R(1, 2), R(-1, 2), 1 + R(1, 10**13)), Vec3(0, 2, R(-1, 5 * 10**12))),
        "box": Box(Vec3(0, 0, 1), Vec3(1, 1, 2)),
    }
    assert [c.t for c in solve_in_mode("box", problem, "exact").result.crossings.items] == [
        R(1, 4),
        R(1, 2),
    ]
    assert mode_info(solve_in_mode("box", problem, "float"))["uncertain"] == ["shallow"]
    check("box", problem)


def test_adaptive_bound_is_on_the_printed_double_not_on_a_rounded_reference():
    """Found by the property test: a far-off nearly tangent crossing decided at 106 bits; its
    double is within the bound of the exact root, though not the double nearest to it."""
    problem = {
        "ray": Ray(Vec3(R(1000000003, 10**9), 0, -3), Vec3(R(-1, 10**9), 0, 1)),
        "cylinder": Cylinder(point=Vec3(0, 0, 0), axis=Vec3(0, 1, 0), r2=1, capped=False),
    }
    check("cylinder", problem)


def test_adaptive_reports_the_double_nearest_an_interval_and_bounds_it():
    """Found by the property test: the 106-bit rung took ``float`` of an mpmath interval, which
    truncates, so an exact t = 3 came out as 2.9999999999999996 with a bound of 3.3e-16."""
    problem = {
        "ray": Ray(Vec3(R(9999999999997, 10**13), 0, -3), Vec3(R(1, 10**13), 0, 1)),
        "cylinder": Cylinder(point=Vec3(0, 0, 0), axis=Vec3(0, 1, 0), r2=1, capped=False),
    }
    solved = solve_in_mode("cylinder", problem, "adaptive")
    assert mode_info(solved)["rung"] == "interval-106"
    assert float(solved.result.crossings.items[1].t) == 3.0
    check("cylinder", problem)


def test_a_ray_all_but_parallel_to_a_triangle_is_named_not_given_a_loose_t():
    """Found by the property above: n·v ≈ 4e-13, so float t = −1.2504… for the exact −5/4, and
    the float answer said nothing; t's own bound (0.09) is far past a millionth of it."""
    R = sp.Rational
    ray = Ray(
        Vec3(R(7500000000001, 5000000000000), R(1, 2), R(-14999999999997, 10000000000000)),
        Vec3(R(10000000000001, 10000000000000), 0, R(-9999999999997, 10000000000000)),
    )
    problem = {"ray": ray, "triangle": Triangle(Vec3(0, 0, 0), Vec3(1, 0, -1), Vec3(0, 1, 0))}
    assert mode_info(solve_in_mode("triangle", problem, "float"))["uncertain"] == ["parallel"]
    check("triangle", problem)
