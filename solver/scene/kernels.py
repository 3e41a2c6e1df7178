"""Float64 kernels for the scene's own shapes (cylinder, triangle) over (N, 3) arrays.

The same conventions as :mod:`solver.numeric.kernels`: NaN is a miss, directions may have any
length. Plane, box and sphere come from there.
"""

# ruff: noqa: E741 - O and D (origins, directions), as in solver.numeric.kernels
from __future__ import annotations

import numpy as np

Array = np.ndarray


def _dot(a: Array, b: Array) -> Array:
    return np.einsum("ij,ij->i", a, b)


def _nearest_ahead(ts: list[Array], t_min: float) -> Array:
    """The smallest t ≥ t_min of each row of candidates (NaN when none)."""
    stack = np.stack(ts, axis=1)
    stack = np.where(stack >= t_min, stack, np.inf)
    best = stack.min(axis=1)
    return np.where(np.isfinite(best), best, np.nan)


def cylinder_hits(
    O: Array, D: Array, point: Array, axis: Array, r2: float, capped: bool, t_min: float = 0.0
) -> Array:
    """The nearest t ≥ t_min where O + tD meets the cylinder (side, and caps when capped)."""
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        u = np.asarray(axis, dtype=np.float64)
        uu = float(u @ u)
        f = O - np.asarray(point, dtype=np.float64)
        du, fu = D @ u, f @ u
        vp = D - (du / uu)[:, None] * u
        fp = f - (fu / uu)[:, None] * u
        a = _dot(vp, vp)
        b = 2 * _dot(fp, vp)
        c = _dot(fp, fp) - r2
        disc = b * b - 4 * a * c
        root = np.sqrt(np.where(disc >= 0, disc, np.nan))
        q = -0.5 * (b + np.copysign(root, b))  # the stable pair q/a, c/q
        t0, t1 = q / a, c / q
        t0 = np.where(a > 0, t0, np.nan)
        t1 = np.where(a > 0, t1, np.nan)
        cands = [t0, t1]
        if capped:
            for t in (t0, t1):
                s = fu + t * du
                t[(s < 0) | (s > uu)] = np.nan
            for level in (0.0, uu):
                t = (level - fu) / du
                P = f + t[:, None] * D
                radial = P - ((P @ u) / uu)[:, None] * u
                t = np.where(_dot(radial, radial) <= r2, t, np.nan)
                cands.append(t)
        return _nearest_ahead(cands, t_min)


def cylinder_normals(P: Array, point: Array, axis: Array, r2: float, capped: bool) -> Array:
    """Outward unit normals at points of the cylinder."""
    u = np.asarray(axis, dtype=np.float64)
    uu = float(u @ u)
    w = P - np.asarray(point, dtype=np.float64)
    s = w @ u
    n = w - (s / uu)[:, None] * u
    n = n / np.sqrt(r2)
    if capped:
        tol = 1e-9 * uu
        unit = u / np.sqrt(uu)
        n = np.where((np.abs(s) <= tol)[:, None], -unit, n)
        n = np.where((np.abs(s - uu) <= tol)[:, None], unit, n)
    return n / np.linalg.norm(n, axis=1)[:, None]


def triangle_hits(O: Array, D: Array, a: Array, b: Array, c: Array, t_min: float = 0.0) -> Array:
    """t ≥ t_min where O + tD meets the triangle abc (Möller–Trumbore); NaN on a miss."""
    a, b, c = (np.asarray(x, dtype=np.float64) for x in (a, b, c))
    e1, e2 = b - a, c - a
    with np.errstate(invalid="ignore", divide="ignore"):
        p = np.cross(D, e2)
        det = p @ e1
        inv = 1.0 / det
        tv = O - a
        u = _dot(tv, p) * inv
        q = np.cross(tv, e1)
        v = _dot(D, q) * inv
        t = (q @ e2) * inv
        ok = (np.abs(det) > 1e-300) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= t_min)
    return np.where(ok, t, np.nan)
