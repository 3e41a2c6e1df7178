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


SIDE, BASE, TOP = 1, 2, 3  # the parts of a cylinder (0: not on it)


def cylinder_hits(
    O: Array,
    D: Array,
    point: Array,
    axis: Array,
    r2: float,
    capped: bool,
    skip: Array | None = None,
) -> tuple[Array, Array]:
    """The nearest t > 0 where O + tD meets the cylinder (side, and caps when capped), and the
    part met (SIDE, BASE or TOP; 0 on a miss). ``skip`` is, per ray, the part it starts on:
    that part's crossing at t = 0 is dropped by algebra, not by a tolerance (on the side the
    roots are then 0 and −b/a, so only −b/a is kept)."""
    n = len(O)
    skip = np.zeros(n, dtype=np.int8) if skip is None else skip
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
        on_side = skip == SIDE
        t0 = np.where(a > 0, np.where(on_side, -b / a, t0), np.nan)
        t1 = np.where((a > 0) & ~on_side, t1, np.nan)
        cands, parts = [t0, t1], [SIDE, SIDE]
        if capped:
            for t in (t0, t1):
                s = fu + t * du
                t[(s < 0) | (s > uu)] = np.nan
            for part, level in ((BASE, 0.0), (TOP, uu)):
                t = (level - fu) / du
                P = f + t[:, None] * D
                radial = P - ((P @ u) / uu)[:, None] * u
                t = np.where((_dot(radial, radial) <= r2) & (skip != part), t, np.nan)
                cands.append(t)
                parts.append(part)
        stack = np.stack(cands, axis=1)
        stack = np.where(stack > 0, stack, np.inf)
        best = stack.argmin(axis=1)
        t = stack[np.arange(n), best]
        part = np.where(np.isfinite(t), np.array(parts, dtype=np.int8)[best], 0)
        return np.where(np.isfinite(t), t, np.nan), part


def cylinder_normals(
    P: Array, point: Array, axis: Array, r2: float, capped: bool, part: Array | None = None
) -> Array:
    """Outward unit normals at points of the cylinder (on the caps where ``part`` says so, or
    where the point is within 1e-9·u·u of a cap's plane when the part is not known)."""
    u = np.asarray(axis, dtype=np.float64)
    uu = float(u @ u)
    w = P - np.asarray(point, dtype=np.float64)
    s = w @ u
    n = w - (s / uu)[:, None] * u
    n = n / np.sqrt(r2)
    if capped:
        unit = u / np.sqrt(uu)
        if part is None:
            tol = 1e-9 * uu
            base, top = np.abs(s) <= tol, np.abs(s - uu) <= tol
        else:
            base, top = part == BASE, part == TOP
        n = np.where(base[:, None], -unit, n)
        n = np.where(top[:, None], unit, n)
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
