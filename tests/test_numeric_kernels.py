"""The float64 kernels' conventions: shapes, NaN for a miss, never inf, 0 and −0.0, the offsets."""

# ruff: noqa: E741 - O, D: origins and directions, as in solver.numeric.kernels
from __future__ import annotations

import numpy as np

from solver.numeric import kernels as K

ZERO = np.zeros(3)


def test_sphere_hits_sorted_and_nan_on_miss():
    O = np.array([[-5.0, 0, 0], [-5.0, 3, 0], [0.0, 0, 0]])
    D = np.array([[2.0, 0, 0], [1.0, 0, 0], [0.0, 0, 3]])
    t0, t1 = K.sphere_hits(O, D, ZERO, 4.0)
    assert t0.shape == t1.shape == (3,)
    assert (t0[0], t1[0]) == (1.5, 3.5)  # unnormalised direction: t in units of |D|
    assert np.isnan(t0[1]) and np.isnan(t1[1])
    assert (t0[2], t1[2]) == (-2 / 3, 2 / 3)


def test_sphere_hits_many_blocks_match_one_by_one():
    rng = np.random.default_rng(1)
    O, D = rng.normal(size=(20_000, 3)) * 3, rng.normal(size=(20_000, 3))
    t0, t1 = K.sphere_hits(O, D, [0.5, 0, 0], 2.0)
    i = 17_000
    s0, s1 = K.sphere_hits(O[i : i + 1], D[i : i + 1], [0.5, 0, 0], 2.0)
    assert (t0[i], t1[i]) == (s0[0], s1[0]) or np.isnan([t0[i], s0[0]]).all()


def test_tangent_from_the_surface_is_not_nan():
    t0, t1 = K.sphere_hits([[1.0, 0, 0]], [[0.0, 1, 0]], ZERO, 1.0)
    assert (t0[0], t1[0]) == (0.0, 0.0)


def test_plane_hits_parallel_and_never_inf():
    O = np.array([[0.0, 0, 0], [0.0, 0, 0], [0.0, 0, 0]])
    D = np.array([[0.0, 0, 1], [0.0, 1, 1], [1e-320, 0, 0]])
    t = K.plane_hits(O, D, [1.0, 0, 0], 2.0)
    assert np.isnan(t[1])  # exactly parallel
    assert np.isnan(t[2])  # 2/1e−320 overflows: NaN, never inf
    assert np.isnan(t[0])
    assert K.plane_hits([[0, 0, 0]], [[2, 0, 0]], [1, 0, 0], 3.0)[0] == 1.5


def test_box_zero_and_negative_zero_components_and_face_planes():
    lo, hi = ZERO, np.ones(3)
    O = np.array([[0.5, -1, 0.5], [0.5, -1, 0.5], [1.0, -1, 0.5], [1.5, -1, 0.5]])
    D = np.array([[0.0, 1, 0], [-0.0, 1, -0.0], [-0.0, 1, 0], [0.0, 1, 0]])
    t_in, t_out = K.box_hits(O, D, lo, hi)
    assert list(t_in[:3]) == [1.0, 1.0, 1.0] and list(t_out[:3]) == [2.0, 2.0, 2.0]
    assert np.isnan(t_in[3]) and np.isnan(t_out[3])  # the slab x = 1.5 is outside
    n_in, _ = K.naive_box_hits(O, D, lo, hi)
    assert np.isnan(n_in[2])  # (1 − 1)·(1/−0.0) = 0·(−∞) = NaN


def test_box_miss_behind_and_inside():
    O = np.array([[0.5, 0.5, 0.5], [3.0, 3, 3]])
    D = np.array([[1.0, 0, 0], [1.0, 1, 1]])
    t_in, t_out = K.box_hits(O, D, ZERO, np.ones(3))
    assert (t_in[0], t_out[0]) == (-0.5, 0.5)
    assert (t_in[1], t_out[1]) == (-3.0, -2.0)  # the line, behind the start


def test_reflect_dirs_unit_and_formula():
    D = np.array([[3.0, -4, 0], [0.0, 0, -2]])
    N = np.array([[0.0, 1, 0], [0.0, 0, 1]])
    R = K.reflect_dirs(D, N)
    assert np.allclose(R, [[0.6, 0.8, 0], [0, 0, 1]], rtol=0, atol=2**-52)
    assert np.all(np.abs(np.linalg.norm(R, axis=1) - 1) <= 2**-52)


def test_first_hit_ahead():
    t0 = np.array([-1.0, 1.0, -3.0, np.nan])
    t1 = np.array([2.0, 4.0, -2.0, np.nan])
    got = K.first_hit_ahead(t0, t1, 0.0)
    assert got[0] == 2.0 and got[1] == 1.0 and np.isnan(got[2]) and np.isnan(got[3])
    assert K.first_hit_ahead(t0, t1, 1.5)[1] == 4.0


def test_offset_ray_origin_moves_past_the_error_box_towards_w():
    P = np.array([[1.0, 0, 0]])
    err = np.array([[1e-10, 1e-10, 1e-10]])
    N = np.array([[1.0, 0, 0]])
    out = K.offset_ray_origin(P, err, N, np.array([[1.0, 1, 0]]))
    back = K.offset_ray_origin(P, err, N, np.array([[-1.0, 0, 0]]))
    assert out[0, 0] > 1 + 1e-10 and out[0, 1] == 0
    assert back[0, 0] < 1 - 1e-10


def test_spawned_rays_never_rehit_many_spheres_and_planes():
    """pbrt's re-intersection test: 10⁴ reflected rays from hit points, zero re-hits."""
    rng = np.random.default_rng(7)
    n = 10_000
    centre = np.array([1e3, -2e2, 5e2])
    r2 = 37.0**2
    O = centre + rng.normal(size=(n, 3)) * 400
    D = centre + rng.normal(size=(n, 3)) * 30 - O
    t0, _ = K.sphere_hits(O, D, centre, r2)
    t = t0
    ok = t0 > 0  # starts outside: the reflected ray leaves outwards
    assert ok.sum() > 5000
    origin, R, _ = K.spawn_off_sphere(O[ok], D[ok], t[ok], centre, r2)
    assert np.isnan(K.first_hit_ahead(*K.sphere_hits(origin, R, centre, r2), 0.0)).all()
    p, rn, _ = K.naive_spawn_off_sphere(O[ok], D[ok], t[ok], centre, r2)
    assert (~np.isnan(K.first_hit_ahead(*K.sphere_hits(p, rn, centre, r2), 0.0))).sum() > 100

    normal, offset = np.array([0.3, -1.7, 0.2]), 123.456
    O = rng.normal(size=(n, 3)) * 1e3
    D = rng.normal(size=(n, 3))
    t = K.plane_hits(O, D, normal, offset)
    ok = ~np.isnan(t)
    origin, R, _ = K.spawn_off_plane(O[ok], D[ok], t[ok], normal, offset)
    assert not (K.plane_hits(origin, R, normal, offset) >= 0).any()


def test_reflect_dirs_blocked_matches_row_by_row_across_blocks():
    rng = np.random.default_rng(3)
    n = K.BLOCK + 5
    D, N = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    N /= np.linalg.norm(N, axis=1)[:, None]
    R = K.reflect_dirs(D, N)
    for i in (0, K.BLOCK - 1, K.BLOCK, n - 1):
        assert np.array_equal(R[i], K.reflect_dirs(D[i : i + 1], N[i : i + 1])[0])
    assert np.all(np.abs(np.linalg.norm(R, axis=1) - 1) <= 4 * 2**-52)
    shared = K.reflect_dirs(D[:3], N[0])  # one normal for every ray
    assert np.array_equal(shared, K.reflect_dirs(D[:3], np.repeat(N[:1], 3, axis=0)))


def test_spawn_off_a_sphere_smaller_than_the_spacing_of_doubles_never_rehits():
    """r = 7.5e−9 at |C| ≈ 1e8 (spacing 1.5e−8): a ray that cannot be certified is NaN."""
    rng = np.random.default_rng(2)
    centre, r = np.array([1.2e8, -0.7e8, 0.4e8]), 7.5e-9
    O = centre + rng.normal(size=(400, 3)) * r * 10
    D = centre + rng.normal(size=(400, 3)) * r * 0.7 - O
    t0, _ = K.sphere_hits(O, D, centre, r * r)
    ok = t0 > 0
    with np.errstate(all="ignore"):
        origin, R, n = K.spawn_off_sphere(O[ok], D[ok], t0[ok], centre, r * r)
        again = K.first_hit_ahead(*K.sphere_hits(origin, R, centre, r * r), 0.0)
    leaving = np.einsum("ij,ij->i", R, n) > 0
    assert np.isnan(again[leaving]).all()
