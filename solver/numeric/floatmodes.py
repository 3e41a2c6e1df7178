"""The float modes of the accuracy study over a whole batch, vectorised: 'stable', 'naive',
'float32' and 'adaptive', and the decision codes of their answers (to compare with
:func:`.reference.exact_reference`).
"""

from __future__ import annotations

import numpy as np

from . import adaptive, kernels
from .batch import Batch


def _codes(kind: str, vals: tuple[np.ndarray, ...], b: Batch) -> tuple[np.ndarray, np.ndarray]:
    """Decision codes (as :func:`_exact_one` makes them) and values from float answers."""
    if kind == "plane":
        (t,) = vals
        nd = b.D @ np.asarray(b.obj["normal"], dtype=np.float64)
        code = np.where(np.isnan(t), 0, 10 * np.sign(nd) + np.sign(np.nan_to_num(t)) + 2)
        return code.astype(int), t[:, None]
    if kind == "box":
        t_in, t_out = vals
        status = np.where(np.isnan(t_in), 0, np.where(t_in == t_out, 1, 2))
        code = np.where(status == 0, 0, 10 * status + np.sign(np.nan_to_num(t_in)) + 2)
        code = code + np.where(status == 0, 0, _float_faces(b, t_in, t_out))
        return code.astype(int), np.stack([t_in, t_out], axis=1)
    if kind == "sphere":
        t0, t1 = vals
        status = np.where(np.isnan(t0), 0, np.where(t0 == t1, 1, 2))
        first = np.where(t0 >= 0, 0, np.where(t1 >= 0, 1, 2))
        code = np.where(status == 0, 0, 10 * status + first)
        return code.astype(int), np.stack([t0, t1], axis=1)
    if kind == "reflect-sphere":
        t0, t1, R = vals
        status = np.where(np.isnan(t0), 0, np.where(t0 == t1, 1, 2))
        first = np.where(t0 >= 0, 0, np.where(t1 >= 0, 1, 2))
        code = np.where((status == 0) | (first == 2), 0, 10 * status + first)
        return code.astype(int), np.where((code == 0)[:, None], np.nan, R)
    (R, nl) = vals
    return np.sign(nl).astype(int), R


def _float_faces(b: Batch, t_in: np.ndarray, t_out: np.ndarray) -> np.ndarray:
    """100·(entry axis) + 1000·(exit axis) as :func:`box_code` has them, from float answers.

    The face is the slab whose t (recomputed in float64) is nearest the answer; 3 where two
    slabs give the answer exactly (the float path then reports an edge).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        ta = (b.obj["lo"] - b.O) / b.D
        tb = (b.obj["hi"] - b.O) / b.D
    flat = b.D == 0
    near = np.where(flat, -np.inf, np.minimum(ta, tb))
    far = np.where(flat, np.inf, np.maximum(ta, tb))
    out = np.zeros(len(t_in), dtype=int)
    for ts, t, scale in ((near, t_in, 100), (far, t_out, 1000)):
        gap = np.abs(ts - t[:, None])
        axis = np.argmin(np.where(np.isnan(gap), np.inf, gap), axis=1)
        axis = np.where((gap == 0).sum(axis=1) > 1, 3, axis)
        out += scale * axis
    return out


def float_mode(mode: str, b: Batch) -> tuple[np.ndarray, ...]:
    """The raw answers of a float mode ('stable', 'naive', 'float32') for a batch."""
    O, D = b.O, b.D  # noqa: E741
    if mode == "float32":
        return _float32(b)
    naive = mode == "naive"
    if b.kind == "plane":
        f = kernels.naive_plane_hits if naive else kernels.plane_hits
        return (f(O, D, b.obj["normal"], b.obj["offset"]),)
    if b.kind == "box":
        f = kernels.naive_box_hits if naive else kernels.box_hits
        return f(O, D, b.obj["lo"], b.obj["hi"])
    if b.kind == "sphere":
        f = kernels.naive_sphere_hits if naive else kernels.sphere_hits
        return f(O, D, b.obj["centre"], b.obj["r2"])
    if b.kind == "reflect-sphere":
        return _reflect_sphere(b, naive)
    n = np.broadcast_to(b.obj["normal"], D.shape)
    f = kernels.naive_reflect_dirs if naive else kernels.reflect_dirs
    R = f(D, n)
    if naive:
        R = R / np.linalg.norm(D, axis=1)[:, None]  # the naive R has the length of D
    return R, -(D @ b.obj["normal"])


def _reflect_sphere(b: Batch, naive: bool = False) -> tuple[np.ndarray, ...]:
    """Roots, then the reflection at the first hit ahead (NaN where there is none)."""
    c, r2 = np.asarray(b.obj["centre"], dtype=b.O.dtype), b.obj["r2"]
    hits = kernels.naive_sphere_hits if naive else kernels.sphere_hits
    t0, t1 = hits(b.O, b.D, c, r2)
    t = kernels.first_hit_ahead(t0, t1, 0.0)
    n = b.O + t[:, None] * b.D - c if naive else (b.O - c) + t[:, None] * b.D
    if naive:
        n = n / np.sqrt(r2)
        R = kernels.naive_reflect_dirs(b.D, n)
        return t0, t1, R / np.linalg.norm(b.D, axis=1)[:, None]
    return t0, t1, kernels.reflect_dirs(b.D, n / np.sqrt((n * n).sum(axis=1))[:, None])


def reflect_sphere_adaptive(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """Sure roots, then the reflection there (:func:`.adaptive.reflect_sphere_bounds`)."""
    t0, t1, R, _, certain = adaptive.reflect_sphere_bounds(b.O, b.D, b.obj["centre"], b.obj["r2"])
    return (t0, t1, R), certain


def _float32(b: Batch) -> tuple[np.ndarray, ...]:
    """The stable formulas in float32 (the same block kernels, single precision throughout)."""
    O, D = b.O.astype(np.float32).T.copy(), b.D.astype(np.float32).T.copy()  # noqa: E741
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        if b.kind == "reflect-sphere":
            c = np.asarray(b.obj["centre"], dtype=np.float32)
            t0, t1 = kernels._sphere_block(*O, *D, *c, np.float32(b.obj["r2"]))
            t = kernels.first_hit_ahead(t0, t1, np.float32(0))
            d = D.T
            n = O.T + t[:, None] * d - c
            n = n / np.sqrt((n * n).sum(axis=1))[:, None]
            R = np.stack(kernels._reflect_block(*n.T.copy(), *D), axis=1)
            return t0.astype(np.float64), t1.astype(np.float64), R.astype(np.float64)
        if b.kind == "sphere":
            c = [np.float32(x) for x in b.obj["centre"]]
            out = kernels._sphere_block(*O, *D, *c, np.float32(b.obj["r2"]))
        elif b.kind == "box":
            lo = [np.float32(x) for x in b.obj["lo"]]
            hi = [np.float32(x) for x in b.obj["hi"]]
            out = kernels._box_block(*O, *D, lo, hi)
        elif b.kind == "plane":
            n = [np.float32(x) for x in b.obj["normal"]]
            out = kernels._plane_block(*O, *D, *n, np.float32(b.obj["offset"]))
        else:
            n = np.asarray(b.obj["normal"], dtype=np.float32)
            d = D.T
            light = -d / np.sqrt((d * d).sum(axis=1))[:, None]
            R = 2 * (light @ n)[:, None] * n - light
            return R.astype(np.float64), (light @ n).astype(np.float64)
    return tuple(x.astype(np.float64) for x in out)


def adaptive_mode(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """The adaptive answers (floats) and the mask of rays it is certain about.

    The blocked kernels of :mod:`.adaptive` (bounds as γ-terms, inputs exact doubles); the
    caller hands the uncertain rays to the exact engine.
    """
    if b.kind == "plane":
        t, _, certain = adaptive.plane_block_bounds(b.O, b.D, b.obj["normal"], b.obj["offset"])
        return (np.where(certain, t, np.nan),), certain
    if b.kind == "box":
        t_in, t_out, _, _, certain = adaptive.box_block_bounds(b.O, b.D, b.obj["lo"], b.obj["hi"])
        return (t_in, t_out), certain
    if b.kind == "sphere":
        t0, t1, _, _, certain = adaptive.sphere_block_bounds(b.O, b.D, b.obj["centre"], b.obj["r2"])
        return (t0, t1), certain
    if b.kind == "reflect-sphere":
        return reflect_sphere_adaptive(b)
    R, nl, certain = adaptive.reflect_block_bounds(b.D, b.obj["normal"])
    return (R, nl), certain
