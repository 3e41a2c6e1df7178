"""The issue's eight hard cases: naive float64, stable float64 and adaptive against exact.

Bounds are in units of the double spacing at 1 (ULP = 2⁻⁵²) relative to the exact value.
Where the problem itself is ill-conditioned (the near-tangent), the stable bound is stated
against the exact roots for the float64 inputs the float form is given (its backward error),
and the error against the decimal problem is what the conditioning allows. The stable numbers
are the shapes' float forms (``shape.floats()``), the naive ones the textbook formulas beside
them (``.naive``).
"""

# ruff: noqa: E741 - O, D: origins and directions, as in the shapes' float forms
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy import Rational as Q

from solver.core import Box, Plane, Ray, Sphere, Vec3, solve_box, solve_plane, solve_sphere
from solver.core import floats as cf
from solver.modes import floats, mode_info, solve_in_mode
from solver.numeric.compare import decisions, errors

ULP = 2.0**-52
ZERO = [0.0, 0.0, 0.0]


def rel(x: float, exact: sp.Expr) -> float:
    e = sp.N(exact, 40)
    return float(abs((sp.Float(float(x), 40) - e) / e))


def sphere_hits(O, D, centre, r2: float) -> tuple[np.ndarray, np.ndarray]:
    """The stable roots t0 ≤ t1 of the sphere whose numbers are these doubles (a tangent's
    one root twice, NaN on a miss)."""
    h = _sphere(centre, r2).floats().hits(O, D)
    return h.t[:, 0], np.where(np.isnan(h.t[:, 1]), h.t[:, 0], h.t[:, 1])


def naive_sphere_hits(O, D, centre, r2: float) -> tuple[np.ndarray, np.ndarray]:
    return _sphere(centre, r2).floats().naive(O, D)


def box_hits(O, D, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """Entry and exit t over all real t (a touch's one point twice, NaN on a miss)."""
    h = Box(_exact(lo), _exact(hi)).floats().hits(O, D)
    return h.t[:, 0], np.where(np.isnan(h.t[:, 1]), h.t[:, 0], h.t[:, 1])


def naive_box_hits(O, D, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    return Box(_exact(lo), _exact(hi)).floats().naive(O, D)


def plane_hits(O, D, normal, offset: float) -> np.ndarray:
    return Plane(_exact(normal), 0, sp.Rational(float(offset))).floats().hits(O, D).t[:, 0]


def naive_plane_hits(O, D, normal, offset: float) -> np.ndarray:
    return Plane(_exact(normal), 0, sp.Rational(float(offset))).floats().naive(O, D)[0]


def _exact(values) -> Vec3:
    """Doubles as the exact rationals they are: the forms then compute on these very doubles."""
    return Vec3(*(sp.Rational(float(x)) for x in np.asarray(values).reshape(3)))


def _sphere(centre, r2: float) -> Sphere:
    return Sphere(_exact(centre), sp.Rational(float(r2)))


def as_float_problem(ray: Ray) -> Ray:
    """The same ray with every coordinate replaced by the double nearest it (exactly)."""
    o, d = floats(ray.origin)[0], floats(ray.direction)[0]
    return Ray(Vec3(*map(sp.Rational, o)), Vec3(*map(sp.Rational, d)))


def check_adaptive(kind: str, problem: dict, exact) -> dict:
    """Adaptive decisions equal exact; its numbers within its stated bound."""
    got = solve_in_mode(kind, problem, "adaptive")
    assert decisions(got) == decisions(exact)
    info = mode_info(got)
    if not info["fell_back"]:
        assert all(e <= info["bound"] for e, _ in errors(got, exact))
    else:
        assert got.result == exact.result
    return info


# 1. Small far sphere ---------------------------------------------------------------------

FAR_RAY = Ray(Vec3(-(10**7), Q(95, 1000), 0), Vec3(1, 0, 0))
FAR_SPHERE = Sphere(Vec3(0, 0, 0), Q(1, 100))


def test_small_far_sphere_exact():
    r = solve_sphere(FAR_RAY, FAR_SPHERE).result
    assert r.status == "two"
    assert [h.t for h in r.roots] == [10**7 - sp.sqrt(39) / 200, 10**7 + sp.sqrt(39) / 200]


def test_small_far_sphere_stable_within_one_ulp_naive_calls_it_a_tangent():
    exact = solve_sphere(FAR_RAY, FAR_SPHERE).result.roots
    O, D = floats(FAR_RAY.origin), floats(FAR_RAY.direction)
    t0, t1 = sphere_hits(O, D, ZERO, 0.01)
    assert rel(t0[0], exact[0].t) <= 1 * ULP
    assert rel(t1[0], exact[1].t) <= 1 * ULP
    n0, n1 = naive_sphere_hits(O, D, ZERO, 0.01)
    assert n0[0] == n1[0] == 1e7  # discriminant rounded to 0: a "tangent"
    assert rel(n0[0], exact[0].t) > 10**6 * ULP


def test_small_far_sphere_adaptive():
    exact = solve_sphere(FAR_RAY, FAR_SPHERE)
    info = check_adaptive("sphere", {"ray": FAR_RAY, "sphere": FAR_SPHERE}, exact)
    assert not info["fell_back"]
    assert info["bound"] < 1e-14 * 1e7  # relative to t ≈ 10⁷: a few ulps


# 2. Near-tangent -------------------------------------------------------------------------

DELTA = Q(1, 10**9)
NEAR_RAY = Ray(Vec3(-10, 1 - DELTA, 0), Vec3(1, 0, 0))
UNIT = Sphere(Vec3(0, 0, 0), 1)


def test_near_tangent_exact():
    ts = [h.t for h in solve_sphere(NEAR_RAY, UNIT).result.roots]
    half = sp.sqrt(2 * DELTA - DELTA**2)
    assert [sp.simplify(t - w) for t, w in zip(ts, (10 - half, 10 + half), strict=True)] == [0, 0]


def test_near_tangent_stable_is_backward_stable_naive_is_not():
    O, D = floats(NEAR_RAY.origin), floats(NEAR_RAY.direction)
    exact_f = solve_sphere(as_float_problem(NEAR_RAY), UNIT).result.roots
    exact_d = solve_sphere(NEAR_RAY, UNIT).result.roots
    t0, t1 = sphere_hits(O, D, ZERO, 1.0)
    n0, n1 = naive_sphere_hits(O, D, ZERO, 1.0)
    for t, n, e in ((t0, n0, exact_f[0]), (t1, n1, exact_f[1])):
        assert rel(t[0], e.t) <= 8 * ULP  # against the roots of the doubles it was given
        assert rel(n[0], e.t) > 10**4 * ULP
    # the half-chord √(2δ − δ²) ≈ 4.5e−5 is where the conditioning shows
    half_d = (exact_d[1].t - exact_d[0].t) / 2
    assert rel((t1[0] - t0[0]) / 2, half_d) < 2e-8  # input rounding: |dt/dy| ≈ 2·10⁴
    assert rel((n1[0] - n0[0]) / 2, half_d) > 1e-6


def test_near_tangent_adaptive():
    exact = solve_sphere(NEAR_RAY, UNIT)
    info = check_adaptive("sphere", {"ray": NEAR_RAY, "sphere": UNIT}, exact)
    assert not info["fell_back"]


# 3. Large ground sphere ------------------------------------------------------------------

GROUND_RAY = Ray(Vec3(0, 1, 0), Vec3(1 / sp.sqrt(2), -1 / sp.sqrt(2), 0))
GROUND = Sphere(Vec3(0, -(10**6), 0), 10**12)


def test_ground_sphere_stable_within_an_ulp_naive_loses_the_near_root():
    exact = solve_sphere(GROUND_RAY, GROUND).result.roots
    O, D = floats(GROUND_RAY.origin), floats(GROUND_RAY.direction)
    t0, t1 = sphere_hits(O, D, [0.0, -1e6, 0.0], 1e12)
    assert rel(t0[0], exact[0].t) <= 1 * ULP
    assert rel(t1[0], exact[1].t) <= 1 * ULP
    n0, _ = naive_sphere_hits(O, D, [0.0, -1e6, 0.0], 1e12)
    assert rel(n0[0], exact[0].t) > 10**4 * ULP


def test_ground_sphere_adaptive():
    exact = solve_sphere(GROUND_RAY, GROUND)
    assert not check_adaptive("sphere", {"ray": GROUND_RAY, "sphere": GROUND}, exact)["fell_back"]


# 4. A ray lying in a box's face ----------------------------------------------------------

FACE_BOX = Box(
    Vec3(Q(3223, 1000), Q(241, 1000), Q(2119, 1000)),
    Vec3(Q(3225, 1000), Q(243, 1000), Q(2121, 1000)),
)
FACE_RAY = Ray(Vec3(Q(3225, 1000), Q(243, 1000), Q(2221, 1000)), Vec3(0, 0, -1))


def test_ray_in_face_plane():
    exact = solve_box(FACE_RAY, FACE_BOX)
    assert exact.result.status == "hit"
    assert (exact.result.entry.t, exact.result.exit.t) == (Q(1, 10), Q(51, 500))
    O, D = floats(FACE_RAY.origin), floats(FACE_RAY.direction)
    lo, hi = floats(FACE_BOX.lo)[0], floats(FACE_BOX.hi)[0]
    t_in, t_out = box_hits(O, D, lo, hi)
    assert rel(t_in[0], Q(1, 10)) <= 64 * ULP  # 2.221 − 2.121 cancels: 2.121 is not a double
    assert rel(t_out[0], Q(51, 500)) <= 64 * ULP
    n_in, n_out = naive_box_hits(O, D, lo, hi)
    assert np.isnan(n_in[0]) and np.isnan(n_out[0])  # 0·∞: the naive test calls it a miss
    info = check_adaptive("box", {"ray": FACE_RAY, "box": FACE_BOX}, exact)
    assert info["fell_back"] and info["reason"] == "slab"  # lying in a face is an exact tie


# 5. A −0.0 direction component -----------------------------------------------------------

UNIT_BOX = Box(Vec3(0, 0, 0), Vec3(1, 1, 1))


def test_negative_zero_component():
    ray = Ray(Vec3(Q(1, 2), -1, Q(1, 2)), Vec3(0, 1, 0))  # −0.0 typed is the exact 0
    exact = solve_box(ray, UNIT_BOX).result
    assert (exact.entry.t, exact.exit.t) == (1, 2)
    O, D = np.array([[0.5, -1.0, 0.5]]), np.array([[-0.0, 1.0, 0.0]])
    assert [x[0] for x in box_hits(O, D, ZERO, [1.0] * 3)] == [1.0, 2.0]
    # the reciprocal test survives −0.0 when the origin is strictly inside the slab (−∞, +∞) …
    assert [x[0] for x in naive_box_hits(O, D, ZERO, [1.0] * 3)] == [1.0, 2.0]
    # … but not when the ray also lies in that slab's face: (0 − 0)·(1/−0.0) = NaN
    O_face = np.array([[0.0, -1.0, 0.5]])
    assert [x[0] for x in box_hits(O_face, D, ZERO, [1.0] * 3)] == [1.0, 2.0]
    assert np.isnan(naive_box_hits(O_face, D, ZERO, [1.0] * 3)[0][0])
    assert not check_adaptive("box", {"ray": ray, "box": UNIT_BOX}, solve_box(ray, UNIT_BOX))[
        "fell_back"
    ]


# 6. An edge graze ------------------------------------------------------------------------


def test_edge_graze_is_a_single_point():
    ray = Ray(Vec3(-1, 0, Q(1, 2)), Vec3(1, 1, 0))
    exact = solve_box(ray, UNIT_BOX)
    assert exact.result.status == "touch" and exact.result.entry.t == 1
    O, D = floats(ray.origin), floats(ray.direction)
    assert [x[0] for x in box_hits(O, D, ZERO, [1.0] * 3)] == [1.0, 1.0]
    # the reciprocal test gets this one right too (1/0 = inf, z = 0.5 strictly inside) …
    assert [x[0] for x in naive_box_hits(O, D, ZERO, [1.0] * 3)] == [1.0, 1.0]
    # … but not the same graze along the box's face z = 1: (1 − 1)·(1/0) = NaN, a "miss"
    O_face = np.array([[-1.0, 0.0, 1.0]])
    assert [x[0] for x in box_hits(O_face, D, ZERO, [1.0] * 3)] == [1.0, 1.0]
    assert np.isnan(naive_box_hits(O_face, D, ZERO, [1.0] * 3)[0][0])
    info = check_adaptive("box", {"ray": ray, "box": UNIT_BOX}, exact)
    # a touch is an exact tie: float64's bounds can never certify it; the 106-bit intervals
    # compute t_out − t_in of these binary numbers as an exact 0
    assert (info["fell_back"], info["rung"]) == (False, "interval-106")
    assert solve_in_mode("box", {"ray": ray, "box": UNIT_BOX}, "float").result.status == "touch"


# 7. A plane exactly parallel in decimals -------------------------------------------------

PAR_PLANE = Plane(Vec3(1, 1, 1), 0, 1)
PAR_RAY = Ray(Vec3(0, 0, 0), Vec3(Q(1, 10), Q(2, 10), Q(-3, 10)))


def test_parallel_in_decimals():
    exact = solve_plane(PAR_RAY, PAR_PLANE)
    assert exact.result.status == "parallel" and exact.result.n_dot_v == 0
    O, D = floats(PAR_RAY.origin), floats(PAR_RAY.direction)
    assert np.isnan(plane_hits(O, D, [1.0, 1.0, 1.0], 1.0)[0])
    naive = naive_plane_hits(O, D, [1.0, 1.0, 1.0], 1.0)[0]
    assert 1e16 < naive < 2e16  # "hits" at t ≈ 1.8e16
    got = solve_in_mode("plane", {"ray": PAR_RAY, "plane": PAR_PLANE}, "float")
    assert got.result.status == "parallel"
    info = check_adaptive("plane", {"ray": PAR_RAY, "plane": PAR_PLANE}, exact)
    assert info == {"mode": "adaptive", "fell_back": True, "reason": "parallel", "bound": None}


# 8. A mirror sphere ----------------------------------------------------------------------

MIRROR_RAY = Ray(Vec3(Q(7, 10), Q(2, 10), -5), Vec3(0, 0, 1))


def test_mirror_sphere_reflected_ray_never_rehits():
    O, D = floats(MIRROR_RAY.origin), floats(MIRROR_RAY.direction)
    form = UNIT.floats()
    t, _ = form.hits(O, D).nearest_ahead()
    assert rel(t[0], 5 - sp.sqrt(Q(47, 100))) <= 2 * ULP
    P = O + t[:, None] * D
    R = cf.reflect(D, form.normals(P, None))
    away = form.hits(P, R, leaving=np.array([True]), part=np.zeros(1, np.int64))
    assert np.isnan(away.nearest_ahead()[0][0])  # leaving the surface: only t = 0 and behind
    assert away.t[0, 1] == 0 and away.t[0, 0] < -1  # the other root, −2(f·d)/(d·d), behind
    # the textbook way: start at P itself, R = D − 2(D·n)n with n = (P − C)/r
    n = P  # C = 0, r = 1
    r_naive = D - 2 * (D @ n[0]) * n
    again = form.hits(P, r_naive).nearest_ahead()[0][0]
    assert 0 <= again < 1e-14  # the textbook spawn re-hits its own surface


@pytest.mark.parametrize("mode", ["float", "adaptive"])
def test_mirror_sphere_modes(mode):
    problem = {"ray": MIRROR_RAY, "sphere": UNIT}
    from solver.core import reflect_off_sphere

    exact = reflect_off_sphere(MIRROR_RAY, UNIT)
    got = solve_in_mode("reflect-sphere", problem, mode)
    assert decisions(got) == decisions(exact)
    assert max(e for e, _ in errors(got, exact)) < 1e-15
    if mode == "adaptive":
        check_adaptive("reflect-sphere", problem, exact)
