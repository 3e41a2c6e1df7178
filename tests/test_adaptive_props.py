"""Property tests over random and near-degenerate problems, coordinates from 1e−8 to 1e8.

The reference is exact: inputs are doubles (so exactly rationals), decisions and rational
values come from ``fractions``, roots from mpmath at 60 digits (solver.numeric.study).
"""

# ruff: noqa: E741 - O, D: origins and directions, as in solver.numeric.kernels
from __future__ import annotations

from fractions import Fraction

import numpy as np
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from solver.core import Ray, Sphere, Vec3, solve_sphere
from solver.numeric import adaptive, kernels
from solver.numeric.bounded import Bounded, BVec
from solver.numeric.compare import decisions, errors
from solver.numeric.modes import mode_info, solve_in_mode
from solver.numeric.study import Batch, _exact_one

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def scaled(lo: int = -8, hi: int = 8):
    """Doubles m·10ᵉ with |m| ≤ 1 and e in [lo, hi]: from 1e−8 to 1e8 and zero."""
    mantissa = st.one_of(st.just(0.0), st.floats(0.1, 1), st.floats(-1, -0.1))
    return st.builds(lambda m, e: float(m * 10.0**e), mantissa, st.integers(lo, hi))


vec = st.tuples(scaled(), scaled(), scaled())
nonzero = vec.filter(any)


def bv(rows: np.ndarray) -> BVec:
    return BVec.of_arrays(rows, np.zeros_like(rows))


@st.composite
def sphere_problems(draw):
    """A sphere and a ray aimed near it: a far miss, a hit, or within 10⁻ᵏ of a tangent."""
    centre = np.array(draw(vec))
    r = abs(draw(scaled(-4, 6))) + 1e-8
    d = np.array(draw(nonzero.filter(lambda v: np.linalg.norm(v) > 1e-8)))
    unit = d / np.linalg.norm(d)
    side = np.cross(unit, (1.0, 0, 0) if abs(unit[0]) < 0.5 else (0, 1.0, 0))
    side = side / np.linalg.norm(side)
    gap = draw(st.sampled_from([0.0, 1e-12, -1e-12, 1e-6, 0.5, -0.5, 3.0]))
    back = draw(st.floats(-1e3, 1e3))
    origin = centre + side * r * (1 + gap) - d * back
    return origin[None], d[None], centre, float(r * r)


@SETTINGS
@given(sphere_problems())
def test_adaptive_sphere_decisions_exact_and_stable_within_bound(problem):
    O, D, centre, r2 = problem
    code, want = _exact_one("sphere", O[0], D[0], {"centre": centre, "r2": r2})
    got = adaptive.sphere(bv(O), bv(D), BVec.of_arrays(centre, np.zeros(3)), Bounded(r2))
    t0, t1 = kernels.sphere_hits(O, D, centre, r2)
    if got.certain[0]:
        if code == 0:
            assert got.status[0] == "miss"
        else:
            assert got.status[0] == "two" and code // 10 == 2
            first = 0 if t0[0] >= 0 else 1 if t1[0] >= 0 else 2
            assert first == code % 10
            # the stable kernel's roots are within the adaptive bound of the exact roots
            assert abs(t0[0] - want[0]) <= got.t0.abs_bound()[0] + abs(want[0]) * 2**-53
            assert abs(t1[0] - want[1]) <= got.t1.abs_bound()[0] + abs(want[1]) * 2**-53
            assert (t0[0], t1[0]) == (got.t0.v[0], got.t1.v[0])


@SETTINGS
@given(sphere_problems())
def test_hit_points_lie_on_the_sphere_within_their_bound(problem):
    O, D, centre, r2 = problem
    got = adaptive.sphere(bv(O), bv(D), BVec.of_arrays(centre, np.zeros(3)), Bounded(r2))
    if not (got.certain[0] and got.status[0] == "two"):
        return
    for t in (got.t0, got.t1):
        p = bv(O) + bv(D).scale(t)
        e = float(p.bounds().max())
        rel = [
            Fraction(float(x)) - Fraction(float(c))
            for x, c in zip(p.values()[0], centre, strict=True)
        ]
        residual = abs(sum(x * x for x in rel) - Fraction(r2))
        r = float(np.sqrt(r2))
        assert float(residual) <= (2 * np.sqrt(3) * (r + e) * e + 3 * e * e) * (1 + 1e-9)


@SETTINGS
@given(nonzero, nonzero)
def test_reflection_unit_and_twice_gives_the_direction_back(d, n):
    D, N = np.array([d]), np.array([n])
    N = N / np.linalg.norm(N)
    R = kernels.reflect_dirs(D, N)
    assert abs(float(np.linalg.norm(R)) - 1) <= 4 * 2**-52
    back = kernels.reflect_dirs(R, N)
    assert np.allclose(back, D / np.linalg.norm(D), rtol=0, atol=16 * 2**-52)


@SETTINGS
@given(vec, nonzero, vec, scaled())
def test_adaptive_plane_and_box_decisions_equal_exact(o, d, n, k):
    O, D = np.array([o]), np.array([d])
    if any(n):
        obj = {"normal": np.array(n), "offset": k}
        code, _ = _exact_one("plane", o, d, obj)
        got = adaptive.plane(bv(O), bv(D), BVec.of_arrays(obj["normal"], np.zeros(3)), Bounded(k))
        if got.certain[0]:
            want = 10 * int(np.sign(got.n_dot_v.v[0])) + int(np.sign(got.t.v[0])) + 2
            assert want == code
    lo = np.minimum(n, k)
    hi = np.maximum(n, k) + 1e-3
    obj = {"lo": lo, "hi": hi}
    code, want = _exact_one("box", o, d, obj)
    got = adaptive.box(
        bv(O), bv(D), BVec.of_arrays(lo, np.zeros(3)), BVec.of_arrays(hi, np.zeros(3))
    )
    t_in, t_out = kernels.box_hits(O, D, lo, hi)
    if got.certain[0]:
        assert (got.status[0] == "miss") == (code == 0)
        if code:
            assert (code % 100) // 10 == 2 and np.sign(t_in[0]) + 2 == code % 10
            assert (got.axis_in[0], got.axis_out[0]) == ((code // 100) % 10, code // 1000)
            assert abs(t_in[0] - want[0]) <= got.t_in.abs_bound()[0] + abs(want[0]) * 2**-53
    elif code == 0:
        assert np.isnan(t_in[0]) or not np.isnan(t_out[0])


decimal = st.builds(lambda n, k: sp.Rational(n, 10**k), st.integers(-999, 999), st.integers(0, 3))


@settings(max_examples=25, deadline=None)
@given(
    st.tuples(decimal, decimal, decimal),
    st.tuples(decimal, decimal, decimal).filter(any),
    st.tuples(decimal, decimal, decimal),
    st.integers(1, 50),
)
def test_solve_in_mode_adaptive_equals_exact_on_decimal_problems(o, d, c, r2):
    """Typed decimals (0.1 is not a double): adaptive decisions equal exact, values in bound."""
    ray, sphere = Ray(Vec3(*o), Vec3(*d)), Sphere(Vec3(*c), r2)
    exact = solve_sphere(ray, sphere)
    got = solve_in_mode("sphere", {"ray": ray, "sphere": sphere}, "adaptive")
    assert decisions(got) == decisions(exact)
    info = mode_info(got)
    if not info["fell_back"]:
        assert all(e <= info["bound"] for e, _ in errors(got, exact))


def test_batch_is_importable_for_the_bench():
    assert Batch("sphere", np.zeros((1, 3)), np.ones((1, 3)), {}).kind == "sphere"


# --- the blocked adaptive kernels (bounds as γ-terms): certain ⇒ the exact decision ----------

_STUDY = __import__("solver.numeric.study", fromlist=["study"])


def _certify(kind: str, O: np.ndarray, D: np.ndarray, obj: dict) -> None:
    """Every ray the kernel is certain about has the exact code, and values within bound."""
    b = Batch(kind, O, D, obj)
    out, certain = _STUDY.adaptive_mode(b)
    codes, values = _STUDY._codes(kind, out, b)
    bounds = None
    if kind == "sphere":
        bounds = adaptive.sphere_block_bounds(O, D, obj["centre"], obj["r2"])[2:4]
    elif kind == "plane":
        bounds = adaptive.plane_block_bounds(O, D, obj["normal"], obj["offset"])[1:2]
    elif kind == "box":
        bounds = adaptive.box_block_bounds(O, D, obj["lo"], obj["hi"])[2:4]
    elif kind == "reflect-sphere":
        e = adaptive.reflect_sphere_bounds(O, D, obj["centre"], obj["r2"])[3]
        bounds = (e, e, e)
    for i in np.flatnonzero(certain):
        code, want = _STUDY.exact_values(kind, O[i], D[i], obj)
        assert codes[i] == code, (kind, i, O[i], D[i])
        for j, w in enumerate(want):
            if isinstance(w, float) and np.isnan(w):
                continue
            err = abs(Fraction(float(values[i, j])) - Fraction(float(w)))
            bound = adaptive.REFLECT_BOUND if bounds is None else bounds[j][i]
            assert float(err) <= bound * (1 + 1e-9) + abs(float(w)) * 2**-53


@SETTINGS
@given(st.lists(sphere_problems(), min_size=1, max_size=8))
def test_blocked_adaptive_sphere_certain_means_exact(problems):
    for O, D, centre, r2 in problems:
        # the same sphere, many rays: the problem's ray and its near neighbours
        shifts = np.array([0.0, 1e-15, -1e-15, 1e-9, -1e-9])[:, None] * (np.abs(O) + 1)
        O5, D5, obj = O + shifts, np.repeat(D, 5, axis=0), {"centre": centre, "r2": r2}
        _certify("sphere", O5, D5, obj)
        _certify("reflect-sphere", O5, D5, obj)


@SETTINGS
@given(st.lists(st.tuples(vec, nonzero), min_size=1, max_size=16), nonzero, scaled())
def test_blocked_adaptive_plane_box_reflect_certain_means_exact(rays, n, k):
    O = np.array([o for o, _ in rays], dtype=float)
    D = np.array([d for _, d in rays], dtype=float)
    n = np.array(n)
    _certify("plane", O, D, {"normal": n, "offset": k})
    lo = np.minimum(n, k)
    _certify("box", O, D, {"lo": lo, "hi": np.maximum(n, k) + 1e-3})
    _certify("box", O, D, {"lo": lo, "hi": lo})  # a degenerate box: every hit is a touch
    _certify("reflect", O, D, {"normal": n / np.linalg.norm(n)})
    # rays lying in a face plane, or aimed exactly at an edge, are exact ties: never certain
    edge = np.array([[lo[0], lo[1] - 1, lo[2]]])
    got = adaptive.box_block_bounds(edge, [[0.0, 1, 0]], lo, lo + 1)
    assert not got[4][0]


def test_blocked_adaptive_box_ray_in_a_face_plane():
    """Lying in the face x = 1 is inside that slab: a miss through another slab is certain,
    a hit (an exact tie with the face) falls back."""
    O = np.array([[1.0, -1, 0.5], [1.0, -1, 3.0], [1.0, -1, 0.5], [1.0, -1, 0.5]])
    D = np.array([[0.0, 1, 0], [0.0, 1, 0], [0.0, 1, 0.125], [0.0, 1, 1]])
    t_in, t_out, _, _, certain = adaptive.box_block_bounds(O, D, [0.0, 0, 0], [1.0, 1, 1])
    assert list(certain) == [False, True, False, True]  # z: t in [−0.5, 0.5], y: [1, 2]
    assert np.isnan(t_in).all()
    unit = {"lo": np.zeros(3), "hi": np.ones(3)}  # 1123: hit ahead (23), in and out by y
    assert [_STUDY.exact_values("box", o, d, unit)[0] for o, d in zip(O, D, strict=True)] == [
        1123,
        0,
        1123,
        0,
    ]


def test_blocked_adaptive_sphere_hard_decisions_fall_back():
    """A tangent and a ray starting on the sphere are exact ties: never certain."""
    O = np.array([[-5.0, 1, 0], [1.0, 0, 0], [-1e7, 0.095, 0]])
    D = np.array([[1.0, 0, 0], [-1.0, 1, 0], [1.0, 0, 0]])
    t0, t1, e0, e1, certain = adaptive.sphere_block_bounds(O, D, [0.0, 0, 0], 1.0)
    assert list(certain[:2]) == [False, False]
    # the small far sphere is certain through its own bound, not just decided
    t0, t1, e0, e1, certain = adaptive.sphere_block_bounds(O[2:], D[2:], [0.0, 0, 0], 0.01)
    assert certain[0] and e0[0] < 1e-6 and t1[0] - t0[0] > 0.06  # t ≈ 1e7: 1e-13 relative


@SETTINGS
@given(vec, scaled(-6, 8), nonzero, scaled(), st.integers(0, 2**32 - 1))
def test_spawned_rays_never_rehit_at_any_scale(centre, r, normal, offset, seed):
    """pbrt's re-intersection test, coordinates 1e−8 to 1e8: 64 rays spawned, zero re-hits.

    The sphere must be resolvable in doubles around its centre (r ≥ 1e−9·|C|): one smaller
    than the spacing of doubles at C has no representable surface to leave.
    """
    centre, r = np.array(centre), abs(r) + 1e-8
    if r < 1e-9 * np.abs(centre).max():
        return
    rng = np.random.default_rng(seed)
    far = rng.choice([1.01, 1.5, 10, 1e3, 1e6], size=(64, 1))
    O = centre + rng.normal(size=(64, 3)) * r * far
    D = centre + rng.normal(size=(64, 3)) * r * rng.choice([0.3, 0.999999], size=(64, 1)) - O
    t0, _ = kernels.sphere_hits(O, D, centre, r * r)
    ok = t0 > 0
    origin, R, _ = kernels.spawn_off_sphere(O[ok], D[ok], t0[ok], centre, r * r)
    again = kernels.first_hit_ahead(*kernels.sphere_hits(origin, R, centre, r * r), 0.0)
    assert np.isnan(again).all()
    normal = np.array(normal)
    Op = rng.normal(size=(64, 3)) * (np.abs(centre).max() + r)
    Dp = rng.normal(size=(64, 3))
    t = kernels.plane_hits(Op, Dp, normal, offset)
    hit = t > 0
    origin, R, _ = kernels.spawn_off_plane(Op[hit], Dp[hit], t[hit], normal, offset)
    assert not (kernels.plane_hits(origin, R, normal, offset) >= 0).any()
