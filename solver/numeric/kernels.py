"""Float64 kernels vectorised over N rays: the stable formulas, and the naive ones beside them.

Every function takes ``O`` (N, 3) origins and ``D`` (N, 3) directions (any non-zero length) and
returns arrays over the N rays. A miss is NaN, never inf and never an exception. The stable
versions follow Ray Tracing Gems ch. 7 (the stable root and the discriminant
r² − |f − (f·d̂)d̂|²), Williams et al. 2005 (the slab test, made safe for 0 and −0.0 components
and for rays lying in a face plane) and pbrt-v4 (error-bound ray offsets). The ``naive_*``
functions are the textbook formulas, kept only so the accuracy study can show what they get wrong.
"""

# ruff: noqa: E741 - O and D (origins, directions) are the names of the published API
from __future__ import annotations

import numpy as np

Array = np.ndarray

U = float(np.finfo(np.float64).eps) / 2  # unit roundoff 2⁻⁵³


def gamma(n: int) -> float:
    """Higham's γₙ = nu/(1 − nu): the relative error bound of n chained float operations."""
    return n * U / (1 - n * U)


def _dot(a: Array, b: Array) -> Array:
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def _rows(x: Array) -> Array:
    return np.asarray(x, dtype=np.float64).reshape(-1, 3)


BLOCK = (
    8192  # rays per block: a block's temporaries stay in cache (about 5x faster than whole arrays)
)


def _blocked(kernel, O: Array, D: Array, n_out: int, *args) -> tuple[Array, ...]:
    """Run ``kernel(Ox, Oy, Oz, Dx, Dy, Dz, *args)`` on cache-sized blocks of columns.

    The outputs take the dtype of the kernel's first block (a mask stays boolean).
    """
    O, D = _rows(O), _rows(D)
    n = len(O)
    outs: tuple[Array, ...] | None = None
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for i in range(0, n, BLOCK):
            cols = (
                np.ascontiguousarray(O[i : i + BLOCK].T),
                np.ascontiguousarray(D[i : i + BLOCK].T),
            )
            got = kernel(*cols[0], *cols[1], *args)
            if outs is None:
                outs = tuple(np.empty(n, dtype=np.asarray(g).dtype) for g in got)
            for out, g in zip(outs, got, strict=True):
                out[i : i + BLOCK] = g
    return outs if outs is not None else tuple(np.empty(0) for _ in range(n_out))


# --- spheres ------------------------------------------------------------------------------


def _sphere_block(Ox, Oy, Oz, Dx, Dy, Dz, cx, cy, cz, r2):
    fx, fy, fz = Ox - cx, Oy - cy, Oz - cz
    a = Dx * Dx
    a += Dy * Dy
    a += Dz * Dz
    b = fx * Dx  # half the b of a t² + 2b t + c
    b += fy * Dy
    b += fz * Dz
    c = fx * fx
    c += fy * fy
    c += fz * fz
    c -= r2
    # l = f − (b/a)D, the part of f across the ray; disc = a(r² − |l|²)
    k = b / a
    tmp = k * Dx
    fx -= tmp
    np.multiply(k, Dy, out=tmp)
    fy -= tmp
    np.multiply(k, Dz, out=tmp)
    fz -= tmp
    disc = fx * fx
    disc += fy * fy
    disc += fz * fz
    np.subtract(r2, disc, out=disc)
    disc *= a
    # −q = b + sign(b)√disc; the roots are q/a and c/q (NaN when disc < 0)
    np.sqrt(disc, out=disc)
    np.copysign(disc, b, out=disc)
    disc += b
    t_a = np.divide(disc, a, out=a)
    np.negative(t_a, out=t_a)
    t_b = np.divide(c, disc, out=c)
    np.negative(t_b, out=t_b)
    # fmin/fmax skip the NaN of 0/0 (b = 0 on a tangent from the surface)
    return np.fmin(t_a, t_b, out=k), np.fmax(t_a, t_b, out=tmp)


def sphere_hits(O: Array, D: Array, centre: Array, r2: float) -> tuple[Array, Array]:
    """Both parameters t0 ≤ t1 where the lines O + tD meet the sphere |P − C|² = r2.

    The discriminant is formed as a(r² − |l|²) with l = f − (f·d/d·d)d, f = O − C (Ray Tracing
    Gems ch. 7): only numbers of the size of r² are subtracted, so a small sphere far away is
    not called a tangent. The roots are q/a and c/q with q = −(b + sign(b)√disc), which never
    subtracts nearly equal numbers. NaN in both where the line misses.
    """
    cx, cy, cz = (float(x) for x in np.asarray(centre, dtype=np.float64))
    return _blocked(_sphere_block, O, D, 2, cx, cy, cz, float(r2))


def _naive_sphere_block(Ox, Oy, Oz, Dx, Dy, Dz, cx, cy, cz, r2):
    fx, fy, fz = Ox - cx, Oy - cy, Oz - cz
    a = Dx * Dx
    a += Dy * Dy
    a += Dz * Dz
    b = fx * Dx
    b += fy * Dy
    b += fz * Dz
    b *= 2
    c = fx * fx
    c += fy * fy
    c += fz * fz
    c -= r2
    c *= a
    c *= 4
    disc = b * b
    disc -= c
    np.sqrt(disc, out=disc)
    a *= 2
    t0 = np.negative(b)
    t0 -= disc
    t0 /= a
    np.negative(b, out=b)
    b += disc
    b /= a
    return t0, b


def naive_sphere_hits(O: Array, D: Array, centre: Array, r2: float) -> tuple[Array, Array]:
    """The textbook roots (−b ∓ √(b² − 4ac))/2a: cancels badly far away and near tangents."""
    cx, cy, cz = (float(x) for x in np.asarray(centre, dtype=np.float64))
    return _blocked(_naive_sphere_block, O, D, 2, cx, cy, cz, float(r2))


# --- planes -------------------------------------------------------------------------------


def plane_parallel_bound(D: Array, normal: Array) -> Array:
    """The largest |n·D| that rounding alone could produce when n·D is really 0.

    γ₅ Σ|nᵢDᵢ|: three products and two sums (γ₃), plus one rounding of each factor when it was
    typed as a decimal (0.1 is not a double), so x + y + z = 1 and direction (0.1, 0.2, −0.3),
    whose float dot product is 5.55e−17, is called parallel, as it is exactly.
    """
    return gamma(5) * _dot(np.abs(_rows(D)), np.abs(np.asarray(normal, dtype=np.float64))[None])


def _plane_block(Ox, Oy, Oz, Dx, Dy, Dz, nx, ny, nz, k):
    nd = nx * Dx
    nd += ny * Dy
    nd += nz * Dz
    # |n·D| within γ₅Σ|nᵢDᵢ| of 0 is parallel
    bound = np.abs(nx * Dx)
    bound += np.abs(ny * Dy)
    bound += np.abs(nz * Dz)
    bound *= gamma(5)
    parallel = np.abs(nd) <= bound
    t = nx * Ox
    t += ny * Oy
    t += nz * Oz
    np.subtract(k, t, out=t)
    t /= nd
    t[parallel | ~np.isfinite(t)] = np.nan
    return (t,)


def plane_hits(O: Array, D: Array, normal: Array, offset: float) -> Array:
    """t where each line O + tD meets the plane n·P = offset; NaN where parallel (or lying in it).

    Parallel means |n·D| is within :func:`plane_parallel_bound` of 0; a t that would overflow
    is NaN too, so the result is never inf.
    """
    nx, ny, nz = (float(x) for x in np.asarray(normal, dtype=np.float64))
    return _blocked(_plane_block, O, D, 1, nx, ny, nz, float(offset))[0]


def naive_plane_hits(O: Array, D: Array, normal: Array, offset: float) -> Array:
    """The textbook t = (k − n·O)/(n·D), parallel only when n·D == 0 exactly."""
    O, D = _rows(O), _rows(D)
    n = np.asarray(normal, dtype=np.float64)[None]
    nd = _dot(n, D)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (offset - _dot(n, O)) / nd
    return np.where(nd == 0, np.nan, t)


# --- axis-aligned boxes -------------------------------------------------------------------


def _box_block(Ox, Oy, Oz, Dx, Dy, Dz, lo, hi):
    t_in = np.full(len(Ox), -np.inf)
    t_out = np.full(len(Ox), np.inf)
    for o, d, a, b in ((Ox, Dx, lo[0], hi[0]), (Oy, Dy, lo[1], hi[1]), (Oz, Dz, lo[2], hi[2])):
        flat = d == 0  # −0.0 == 0 too: decided without dividing, so no 0·∞
        ta = (a - o) / d
        tb = (b - o) / d
        near, far = np.minimum(ta, tb), np.maximum(ta, tb)
        if flat.any():
            inside = (a <= o) & (o <= b)
            near[flat] = np.where(inside[flat], -np.inf, np.inf)
            far[flat] = np.where(inside[flat], np.inf, -np.inf)
        np.maximum(t_in, near, out=t_in)
        np.minimum(t_out, far, out=t_out)
    miss = ~(t_in <= t_out) | np.isinf(t_in) | np.isinf(t_out)
    t_in[miss] = np.nan
    t_out[miss] = np.nan
    return t_in, t_out


def box_hits(O: Array, D: Array, lo: Array, hi: Array) -> tuple[Array, Array]:
    """Where each line enters and leaves the box lo ≤ P ≤ hi (over all real t); NaN on a miss.

    A zero component (0.0 or −0.0) is decided without dividing: the slab holds every t when
    lo ≤ O ≤ hi (a ray lying in a face plane is inside) and none otherwise, so 0·∞ never makes a
    NaN. Other slabs divide (correctly rounded), never multiply by a reciprocal. A single point
    of contact (an edge graze) has t_in = t_out.
    """
    lo = tuple(float(x) for x in np.asarray(lo, dtype=np.float64))
    hi = tuple(float(x) for x in np.asarray(hi, dtype=np.float64))
    return _blocked(_box_block, O, D, 2, lo, hi)


def _naive_box_block(Ox, Oy, Oz, Dx, Dy, Dz, lo, hi):
    t_in = np.full(len(Ox), -np.inf)
    t_out = np.full(len(Ox), np.inf)
    for o, d, a, b in ((Ox, Dx, lo[0], hi[0]), (Oy, Dy, lo[1], hi[1]), (Oz, Dz, lo[2], hi[2])):
        inv = 1.0 / d
        ta = (a - o) * inv
        tb = (b - o) * inv
        np.maximum(t_in, np.minimum(ta, tb), out=t_in)  # NaN from 0·∞ spreads: a miss
        np.minimum(t_out, np.maximum(ta, tb), out=t_out)
    miss = ~(t_in <= t_out)
    t_in[miss] = np.nan
    t_out[miss] = np.nan
    return t_in, t_out


def naive_box_hits(O: Array, D: Array, lo: Array, hi: Array) -> tuple[Array, Array]:
    """The textbook slab test with reciprocals: 0·∞ = NaN loses rays lying in a face plane."""
    lo = tuple(float(x) for x in np.asarray(lo, dtype=np.float64))
    hi = tuple(float(x) for x in np.asarray(hi, dtype=np.float64))
    return _blocked(_naive_box_block, O, D, 2, lo, hi)


# --- reflection ---------------------------------------------------------------------------


def _reflect_block(Nx, Ny, Nz, Dx, Dy, Dz):
    # L = −D/|D|; R = 2(n·L)n − L, then renormalised
    inv = Dx * Dx
    inv += Dy * Dy
    inv += Dz * Dz
    np.sqrt(inv, out=inv)
    np.divide(-1.0, inv, out=inv)
    Lx, Ly, Lz = Dx * inv, Dy * inv, Dz * inv
    k = Nx * Lx
    k += Ny * Ly
    k += Nz * Lz
    k += k
    Rx, Ry, Rz = k * Nx, k * Ny, k * Nz
    Rx -= Lx
    Ry -= Ly
    Rz -= Lz
    np.multiply(Rx, Rx, out=k)
    k += Ry * Ry
    k += Rz * Rz
    np.sqrt(k, out=k)
    Rx /= k
    Ry /= k
    Rz /= k
    return Rx, Ry, Rz


def reflect_dirs(D: Array, N: Array) -> Array:
    """Unit R = 2(n·L)n − L for incoming directions D (any length) and unit normals N.

    L = −D/|D| points towards the light. R is renormalised, so |R| = 1 within an ulp or two
    even when N is only unit to rounding. Cache-blocked like the intersection kernels.
    """
    D = _rows(D)
    N = np.broadcast_to(_rows(N), D.shape)
    return np.stack(_blocked(_reflect_block, N, D, 3), axis=1)


def naive_reflect_dirs(D: Array, N: Array) -> Array:
    """R = D − 2(D·n)n, not renormalised."""
    D, N = _rows(D), _rows(N)
    return D - 2 * _dot(D, N)[:, None] * N


# --- choosing the hit ---------------------------------------------------------------------


def first_hit_ahead(t0: Array, t1: Array, t_min: float | Array = 0.0) -> Array:
    """The nearest of the roots t0 ≤ t1 with t ≥ t_min, or NaN when neither is (NaN stays NaN)."""
    return np.where(t0 >= t_min, t0, np.where(t1 >= t_min, t1, np.nan))


# --- spawning rays that cannot re-hit the surface they leave ------------------------------


def sphere_points(O: Array, D: Array, t: Array, centre: Array, r: float) -> tuple[Array, Array]:
    """Hit points O + tD moved onto the sphere, and a bound on each coordinate's error.

    The point is reprojected, C + r(P − C)/|P − C| (pbrt's refinement), which leaves an error of
    at most γ₅|P − C| + γ₁|C| per coordinate, whatever the error in t was.
    """
    O, D = _rows(O), _rows(D)
    c = np.asarray(centre, dtype=np.float64)[None]
    rel = O + np.asarray(t, dtype=np.float64)[:, None] * D - c
    rel = rel * (r / np.sqrt(_dot(rel, rel)))[:, None]
    P = rel + c
    return P, gamma(5) * np.abs(rel) + gamma(1) * (np.abs(c) + np.abs(P))


def offset_ray_origin(P: Array, P_err: Array, N: Array, W: Array) -> Array:
    """Origins for rays leaving surface points P (error ±P_err per axis) along W, as pbrt does.

    P is pushed along the normal N by d = |N|·P_err (the distance to the far side of the error
    box along N), towards the side W leaves by, then each coordinate is rounded one more float
    away from P. The exact surface point lies inside the error box, so the new origin is on the
    right side of the surface; :func:`spawn_off_sphere` and :func:`spawn_off_plane` go on to
    check that with the intersection kernel itself.
    """
    P, P_err, N, W = _rows(P), _rows(P_err), _rows(N), _rows(W)
    d = _dot(np.abs(N), P_err)
    off = d[:, None] * N
    off = np.where(_dot(W, N)[:, None] < 0, -off, off)
    po = P + off
    return np.where(
        off > 0, np.nextafter(po, np.inf), np.where(off < 0, np.nextafter(po, -np.inf), po)
    )


def _certify(origin: Array, push: Array, rehits) -> Array:
    """Double the push wherever the kernel still re-hits (at most 60 rounds; almost never any).

    A ray that still re-hits after that (only on a surface too small to resolve in doubles) gets
    a NaN origin: no ray, rather than one that re-hits.
    """
    scale = np.ones(len(origin))
    for _ in range(60):
        bad = rehits(origin)
        if not bad.any():
            return origin
        scale = np.where(bad, scale * 2, scale)
        origin = np.where(bad[:, None], origin + scale[:, None] * push, origin)
    return np.where(rehits(origin)[:, None], np.nan, origin)


def spawn_off_sphere(
    O: Array, D: Array, t: Array, centre: Array, r2: float
) -> tuple[Array, Array, Array]:
    """Reflected rays from where O + tD meets the sphere: (origins, unit directions R, normals).

    Origins come from :func:`offset_ray_origin` on the reprojected points, then are certified:
    any ray for which ``first_hit_ahead(*sphere_hits(origin, R, centre, r2), 0.0)`` is not NaN
    is pushed twice as far again until it is, so a reflected ray never re-hits the sphere it
    leaves in this arithmetic (checked, not hoped). Rays that leave inwards (grazing, n·R ≤ 0)
    are left at the offset point. On a sphere too small to resolve around its centre (r near
    the spacing of doubles at C) a ray that cannot be certified gets a NaN origin.
    """
    r = float(np.sqrt(r2))
    P, err = sphere_points(O, D, t, centre, r)
    n = (P - np.asarray(centre, dtype=np.float64)[None]) / r
    n = n / np.sqrt(_dot(n, n))[:, None]
    R = reflect_dirs(D, n)
    origin = offset_ray_origin(P, err, n, R)
    out = _dot(R, n) > 0
    push = (origin - P) + np.where(out[:, None], n * np.spacing(np.abs(P)).max(axis=1)[:, None], 0)

    def rehits(o: Array) -> Array:
        return out & ~np.isnan(first_hit_ahead(*sphere_hits(o, R, centre, r2), 0.0))

    return _certify(origin, push, rehits), R, n


def spawn_off_plane(
    O: Array, D: Array, t: Array, normal: Array, offset: float
) -> tuple[Array, Array, Array]:
    """Reflected rays from where O + tD meets the plane n·P = offset: (origins, R, unit normals).

    The point's error is bounded by γ₁|P| (from P = O + tD, each coordinate rounded once, plus
    the error in t carried by |D|·|Δt| which the push along n covers), offset as in
    :func:`offset_ray_origin`, and certified as in :func:`spawn_off_sphere`: ``plane_hits`` from
    the new origin along R finds no t ≥ 0.
    """
    O, D = _rows(O), _rows(D)
    normal = np.asarray(normal, dtype=np.float64)
    n = np.broadcast_to(normal / np.sqrt(normal @ normal), D.shape)
    t = np.asarray(t, dtype=np.float64)
    P = O + t[:, None] * D
    err = gamma(3) * (np.abs(O) + np.abs(t[:, None] * D)) + gamma(1) * np.abs(P)
    R = reflect_dirs(D, n)
    origin = offset_ray_origin(P, err, n, R)
    push = (origin - P) + n * np.spacing(np.abs(P)).max(axis=1)[:, None]

    def rehits(o: Array) -> Array:
        th = plane_hits(o, R, normal, offset)
        return th >= 0

    return _certify(origin, push, rehits), R, n


def naive_spawn_off_sphere(
    O: Array, D: Array, t: Array, centre: Array, r2: float
) -> tuple[Array, Array, Array]:
    """The reflected rays started at O + tD itself: the textbook way, which re-hits."""
    O, D = _rows(O), _rows(D)
    P = O + np.asarray(t, dtype=np.float64)[:, None] * D
    n = (P - np.asarray(centre, dtype=np.float64)[None]) / np.sqrt(r2)
    return P, naive_reflect_dirs(D, n), n
