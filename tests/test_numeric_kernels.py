"""The shapes' float64 forms: shapes of the answers, NaN for a miss, never inf, 0 and −0.0, and
rays leaving a surface (``leaving``) that never meet it again unless they really go back in."""

# ruff: noqa: E741 - O, D: origins and directions, as in the float forms
from __future__ import annotations

import numpy as np
import sympy as sp

from solver.core import Box, Plane, Sphere, Vec3
from solver.core import floats as cf
from solver.core.crossings import Event, Line

ZERO = np.zeros(3)
ENTER, LEAVE, TOUCH, FRONT, BACK = (
    cf.EVENTS.index(e) for e in (Event.ENTER, Event.LEAVE, Event.TOUCH, Event.FRONT, Event.BACK)
)
MEETS, MISSES, PARALLEL, ALONG = (
    cf.LINES.index(x) for x in (Line.MEETS, Line.MISSES, Line.PARALLEL, Line.ALONG)
)


def exact(values) -> Vec3:
    """A vector of doubles as the exact rationals they are (so the forms see these doubles)."""
    return Vec3(*(sp.Rational(float(x)) for x in np.asarray(values).reshape(3)))


def sphere(centre, r2: float):
    return Sphere(exact(centre), sp.Rational(float(r2))).floats()


def plane(normal, offset: float):
    return Plane(exact(normal), 0, sp.Rational(float(offset))).floats()


def box(lo, hi):
    return Box(exact(lo), exact(hi)).floats()


def roots(h: cf.FloatHits) -> tuple[np.ndarray, np.ndarray]:
    """A sphere's t0 ≤ t1 as the old kernels gave them (a tangent's one root twice)."""
    t0, t1 = h.t[:, 0], h.t[:, 1]
    return t0, np.where(np.isnan(t1), t0, t1)


def test_sphere_hits_sorted_and_nan_on_miss():
    O = np.array([[-5.0, 0, 0], [-5.0, 3, 0], [0.0, 0, 0]])
    D = np.array([[2.0, 0, 0], [1.0, 0, 0], [0.0, 0, 3]])
    h = sphere(ZERO, 4.0).hits(O, D)
    assert h.t.shape == h.event.shape == h.part.shape == (3, 2) and h.line.shape == (3,)
    assert tuple(h.t[0]) == (1.5, 3.5)  # unnormalised direction: t in units of |D|
    assert np.isnan(h.t[1]).all() and list(h.event[1]) == [cf.NONE, cf.NONE]
    assert tuple(h.t[2]) == (-2 / 3, 2 / 3)
    assert [list(e) for e in h.event[[0, 2]]] == [[ENTER, LEAVE], [ENTER, LEAVE]]
    assert list(h.line) == [MEETS, MISSES, MEETS]


def test_sphere_hits_many_blocks_match_one_by_one():
    rng = np.random.default_rng(1)
    O, D = rng.normal(size=(20_000, 3)) * 3, rng.normal(size=(20_000, 3))
    form = sphere([0.5, 0, 0], 2.0)
    h = form.hits(O, D)
    for i in (0, cf.BLOCK - 1, cf.BLOCK, 17_000, 19_999):
        one = form.hits(O[i : i + 1], D[i : i + 1])
        np.testing.assert_array_equal(h.t[i], one.t[0])
        np.testing.assert_array_equal(h.event[i], one.event[0])


def test_tangent_from_the_surface_is_not_nan():
    h = sphere(ZERO, 1.0).hits([[1.0, 0, 0]], [[0.0, 1, 0]])
    assert h.t[0, 0] == 0.0 and np.isnan(h.t[0, 1])  # one root: 0/0 never makes it NaN
    assert (h.event[0, 0], h.line[0]) == (TOUCH, MEETS)
    assert tuple(x[0] for x in roots(h)) == (0.0, 0.0)


def test_plane_hits_parallel_and_never_inf():
    O = np.zeros((3, 3))
    D = np.array([[0.0, 0, 1], [0.0, 1, 1], [1e-320, 0, 0]])
    h = plane([1.0, 0, 0], 2.0).hits(O, D)
    assert h.t.shape == (3, 1)
    assert np.isnan(h.t[1, 0])  # exactly parallel
    assert np.isnan(h.t[2, 0])  # 2/1e−320 overflows: NaN, never inf
    assert np.isnan(h.t[0, 0])
    assert list(h.line) == [PARALLEL, PARALLEL, PARALLEL]
    one = plane([1, 0, 0], 3.0).hits([[0, 0, 0]], [[2, 0, 0]])
    assert (one.t[0, 0], one.event[0, 0]) == (1.5, BACK)  # n·v > 0: through from behind
    assert plane([-1, 0, 0], -3.0).hits([[0, 0, 0]], [[2, 0, 0]]).event[0, 0] == FRONT


def test_box_zero_and_negative_zero_components_and_face_planes():
    form = box(ZERO, np.ones(3))
    O = np.array([[0.5, -1, 0.5], [0.5, -1, 0.5], [1.0, -1, 0.5], [1.5, -1, 0.5]])
    D = np.array([[0.0, 1, 0], [-0.0, 1, -0.0], [-0.0, 1, 0], [0.0, 1, 0]])
    h = form.hits(O, D)
    assert list(h.t[:3, 0]) == [1.0, 1.0, 1.0] and list(h.t[:3, 1]) == [2.0, 2.0, 2.0]
    assert np.isnan(h.t[3]).all()  # the slab x = 1.5 is outside
    assert list(h.line) == [MEETS, MEETS, ALONG, MISSES]  # the third lies in the face x = 1
    n_in, _ = form.naive(O, D)
    assert np.isnan(n_in[2])  # (1 − 1)·(1/−0.0) = 0·(−∞) = NaN


def test_box_miss_behind_and_inside():
    O = np.array([[0.5, 0.5, 0.5], [3.0, 3, 3]])
    D = np.array([[1.0, 0, 0], [1.0, 1, 1]])
    h = box(ZERO, np.ones(3)).hits(O, D)
    assert tuple(h.t[0]) == (-0.5, 0.5)
    assert tuple(h.t[1]) == (-3.0, -2.0)  # the line, behind the start


def test_reflect_dirs_unit_and_formula():
    D = np.array([[3.0, -4, 0], [0.0, 0, -2]])
    N = np.array([[0.0, 1, 0], [0.0, 0, 1]])
    R = cf.reflect(D, N)
    assert np.allclose(R, [[0.6, 0.8, 0], [0, 0, 1]], rtol=0, atol=2**-52)
    assert np.all(np.abs(np.linalg.norm(R, axis=1) - 1) <= 2**-52)


def test_nearest_ahead_is_the_first_crossing_strictly_after_the_start():
    t = np.array([[-1.0, 2.0], [1.0, 4.0], [-3.0, -2.0], [np.nan, np.nan], [0.0, 3.0]])
    part = np.array([[1, 2], [4, 8], [1, 2], [0, 0], [16, 32]])
    h = cf.FloatHits(t, np.zeros((5, 2), np.int8), part, np.zeros(5, np.int8))
    got, p = h.nearest_ahead()
    assert got[0] == 2.0 and got[1] == 1.0 and np.isnan(got[2]) and np.isnan(got[3])
    assert got[4] == 3.0  # t = 0 is the start itself, not a crossing ahead of it
    assert list(p) == [2, 4, 0, 0, 32]


def test_reflect_dirs_blocked_matches_row_by_row_across_blocks():
    rng = np.random.default_rng(3)
    n = cf.BLOCK + 5
    D, N = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    N /= np.linalg.norm(N, axis=1)[:, None]
    R = cf.reflect(D, N)
    for i in (0, cf.BLOCK - 1, cf.BLOCK, n - 1):
        assert np.array_equal(R[i], cf.reflect(D[i : i + 1], N[i : i + 1])[0])
    assert np.all(np.abs(np.linalg.norm(R, axis=1) - 1) <= 4 * 2**-52)
    shared = cf.reflect(D[:3], N[0])  # one normal for every ray
    assert np.array_equal(shared, cf.reflect(D[:3], np.repeat(N[:1], 3, axis=0)))


# --- rays leaving a surface: the crossing at t = 0 is dropped by algebra, not by an offset ----


def _off_sphere(rng, n, centre, r2, spread, aim):
    """Rays from outside that enter the sphere: (form, hit points P, unit normals N, D)."""
    form = sphere(centre, r2)
    O = centre + rng.normal(size=(n, 3)) * spread
    D = centre + rng.normal(size=(n, 3)) * aim - O
    h = form.hits(O, D)
    ok = h.t[:, 0] > 0  # starts outside and goes in
    P = O[ok] + h.t[ok, 0][:, None] * D[ok]
    return form, P, form.normals(P, None), D[ok]


def test_reflected_rays_never_rehit_many_spheres_and_planes():
    """pbrt's re-intersection test: 10⁴ reflected rays from their hit points, zero re-hits;
    started at the hit point without ``leaving`` (the textbook way) they re-hit at t ≈ 1e−16."""
    rng = np.random.default_rng(7)
    n = 10_000
    centre = np.array([1e3, -2e2, 5e2])
    form, P, N, D = _off_sphere(rng, n, centre, 37.0**2, 400, 30)
    assert len(P) > 5000
    R = cf.reflect(D, N)
    away = form.hits(P, R, leaving=np.ones(len(P), bool), part=np.zeros(len(P), np.int64))
    assert np.isnan(away.nearest_ahead()[0]).all()
    assert (away.t[:, 1] == 0).all()  # the start is a crossing at t = 0 exactly, and the last
    again, _ = form.hits(P, R).nearest_ahead()
    rehit = ~np.isnan(again)
    assert rehit.sum() > 100 and (again[rehit] < 1e-10).all()  # the textbook spawn re-hits

    normal, offset = np.array([0.3, -1.7, 0.2]), 123.456
    pf = plane(normal, offset)
    O = rng.normal(size=(n, 3)) * 1e3
    D = rng.normal(size=(n, 3))
    t = pf.hits(O, D).t[:, 0]
    ok = ~np.isnan(t)
    P = O[ok] + t[ok, None] * D[ok]
    R = cf.reflect(D[ok], pf.normals(P, None))
    away = pf.hits(P, R, leaving=np.ones(len(P), bool))
    assert not (away.t > 0).any()
    assert (away.t[~np.isnan(away.t[:, 0]), 0] == 0).all()
    again = pf.hits(P, R).t[:, 0]
    rehit = again > 0
    assert rehit.sum() > 100
    # the re-hit is the rounding of P = O + tD itself: a few ulps of O and P, along n
    off = again[rehit] * np.abs(R[rehit] @ (normal / np.linalg.norm(normal)))
    scale = np.abs(O[ok][rehit]).max(axis=1) + np.abs(P[rehit]).max(axis=1)
    assert (off <= 8 * 2**-52 * scale).all()


def test_refracted_ray_into_a_sphere_meets_it_again_only_where_it_leaves():
    """Going in is really going back in: the one crossing ahead is the far end of the chord,
    2r·cos θt from the hit point; the ray reflected inside there meets it at 2r·cos θi again,
    and the ray refracted out meets nothing."""
    rng = np.random.default_rng(11)
    centre, r = np.array([3.0, -1e2, 40.0]), 2.5
    form, P, N, D = _off_sphere(rng, 2000, centre, r * r, 30, 2)
    inside = np.full(len(P), 1.5)
    T, _, tir, _, _, _, cos_t = cf.refract(cf.unit(D), N, inside)
    assert not tir.any()
    leaving = np.ones(len(P), bool)
    t, _ = form.hits(P, T, leaving=leaving).nearest_ahead()
    assert np.allclose(t, 2 * r * cos_t, rtol=1e-9, atol=0)
    Q = P + t[:, None] * T  # where it reaches the surface again, from inside
    NQ = form.normals(Q, None)
    out, inner, tir, _, _, cos_i, _ = cf.refract(T, NQ, inside)
    assert not tir.any()  # the chord is symmetric: it leaves at the angle it came in
    assert np.isnan(form.hits(Q, out, leaving=leaving).nearest_ahead()[0]).all()
    back, _ = form.hits(Q, inner, leaving=leaving).nearest_ahead()
    assert np.allclose(back, 2 * r * cos_i, rtol=1e-9, atol=0)


def test_rays_leaving_a_box_face_never_rehit_it_refracted_ones_cross_it():
    """Reflected off a face: nothing ahead; refracted in: the one crossing ahead is the exit,
    on the face its part names."""
    rng = np.random.default_rng(5)
    lo, hi = np.array([-2.0, 0.5, 10.0]), np.array([3.0, 1.75, 12.5])
    form = box(lo, hi)
    O = (lo + hi) / 2 + rng.normal(size=(4000, 3)) * 20
    D = lo + rng.random((4000, 3)) * (hi - lo) - O
    h = form.hits(O, D)
    ok = (h.t[:, 0] > 0) & (h.event[:, 0] == ENTER)
    assert ok.sum() > 3000
    part = h.part[ok, 0]
    P = O[ok] + h.t[ok, 0, None] * D[ok]
    N = form.normals(P, part)
    leaving = np.ones(len(P), bool)
    R = cf.reflect(D[ok], N)
    assert np.isnan(form.hits(P, R, leaving=leaving, part=part).nearest_ahead()[0]).all()
    T = cf.refract(cf.unit(D[ok]), N, np.full(len(P), 1.3))[0]
    through = form.hits(P, T, leaving=leaving, part=part)
    t, exit_bits = through.nearest_ahead()
    assert (t > 0).all() and (through.t[:, 0] == 0).all()
    X = P + t[:, None] * T  # the exit point is on the face its bits name
    for axis in range(3):
        for high, face in ((0, lo), (1, hi)):
            on = (exit_bits >> (2 * axis + high)) & 1 == 1
            assert np.allclose(X[on, axis], face[axis], rtol=0, atol=1e-12)
    # from inside at the exit: reflected back in it crosses another face ahead (never the one it
    # leaves), refracted out it meets nothing
    NX = form.normals(X, exit_bits)
    inner, _ = form.hits(X, cf.reflect(T, NX), leaving=leaving, part=exit_bits).nearest_ahead()
    assert (inner > 0).all()
    out, _, tir, *_ = cf.refract(T, NX, np.full(len(P), 1.3))
    assert 0 < tir.sum() < len(P)
    gone, _ = form.hits(
        X[~tir], out[~tir], leaving=leaving[~tir], part=exit_bits[~tir]
    ).nearest_ahead()
    assert np.isnan(gone).all()
    again, _ = form.hits(P, R).nearest_ahead()  # without ``leaving``: t ≈ 0 either side
    assert (again[~np.isnan(again)] < 1e-12).all()


def test_reflected_rays_off_a_sphere_smaller_than_the_spacing_of_doubles_never_rehit():
    """r = 7.5e−9 at |C| ≈ 1e8 (spacing 1.5e−8): the hit points are far off the surface, yet a
    ray leaving it outwards never meets it again."""
    rng = np.random.default_rng(2)
    centre, r = np.array([1.2e8, -0.7e8, 0.4e8]), 7.5e-9
    with np.errstate(all="ignore"):
        form, P, N, D = _off_sphere(rng, 400, centre, r * r, r * 10, r * 0.7)
        R = cf.reflect(D, N)
        again, _ = form.hits(P, R, leaving=np.ones(len(P), bool)).nearest_ahead()
    leaving = np.einsum("ij,ij->i", R, N) > 0
    assert leaving.sum() > 50
    assert np.isnan(again[leaving]).all()
