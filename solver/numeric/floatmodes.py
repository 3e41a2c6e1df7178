"""The float modes of the accuracy study over a whole batch: 'stable', 'naive', 'float32' and
'adaptive', all computed by the shapes' own forms (:mod:`solver.core.shapes`), and the
decision codes of their answers (to compare with :func:`.reference.exact_reference`).
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..core import bounded as cb
from ..core import floats as cf
from ..core.bounded import BVec
from ..core.crossings import Event
from ..core.floats import EVENTS, FloatHits
from ..core.shapes.box_floats import entry_exit_bits
from .batch import Batch

_BACK = EVENTS.index(Event.BACK)


def _codes(kind: str, vals: tuple[np.ndarray, ...], b: Batch) -> tuple[np.ndarray, np.ndarray]:
    """Decision codes (as :func:`.reference.exact_values` makes them) and values."""
    if kind == "plane":
        (t,) = vals
        nd = b.D @ np.asarray(b.obj["normal"], dtype=np.float64)
        code = np.where(np.isnan(t), 0, 10 * np.sign(nd) + np.sign(np.nan_to_num(t)) + 2)
        return code.astype(int), t[:, None]
    if kind == "box":
        t_in, t_out, *bits = vals
        status = np.where(np.isnan(t_in), 0, np.where(t_in == t_out, 1, 2))
        code = np.where(status == 0, 0, 10 * status + np.sign(np.nan_to_num(t_in)) + 2)
        if bits:
            code = code + np.where(status == 0, 0, 100 * _axis(bits[0]) + 1000 * _axis(bits[1]))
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


def _axis(bits: np.ndarray) -> np.ndarray:
    """The axis of a face's bits, or 3 when two or three faces share the t (an edge or a
    corner), as :func:`.reference.box_code` has them."""
    axes = np.stack([((bits >> (2 * i)) & 3) != 0 for i in range(3)], axis=1)
    return np.where(axes.sum(axis=1) > 1, 3, axes.argmax(axis=1))


def _box(form, O, D) -> tuple[np.ndarray, ...]:
    h = form.hits(O, D)
    touch = ~np.isnan(h.t[:, 0]) & np.isnan(h.t[:, 1])
    t_out = np.where(touch, h.t[:, 0], h.t[:, 1])
    return (h.t[:, 0], t_out, *entry_exit_bits(h, D))


def _pair(h) -> tuple[np.ndarray, np.ndarray]:
    """A sphere's two roots (a tangent's one twice)."""
    t0, t1 = h.t[:, 0], h.t[:, 1]
    return t0, np.where(np.isnan(t1), t0, t1)


def float_mode(mode: str, b: Batch) -> tuple[np.ndarray, ...]:
    """The raw answers of a float mode ('stable', 'naive', 'float32') for a batch."""
    if mode == "float32":
        return _float32(b)
    naive = mode == "naive"
    if b.kind in ("plane", "box", "sphere"):
        form = b.shape.floats()
        if naive:
            return form.naive(b.O, b.D)
        if b.kind == "box":
            return _box(form, b.O, b.D)
        h = form.hits(b.O, b.D)
        return (h.t[:, 0],) if b.kind == "plane" else _pair(h)
    if b.kind == "reflect-sphere":
        return _reflect_sphere(b, naive)
    n = np.broadcast_to(b.obj["normal"], b.D.shape)
    if naive:
        D = cf.rows(b.D)
        R = D - 2 * cf.dot(D, n)[:, None] * n  # R = D − 2(D·n)n, not renormalised
        return R / np.linalg.norm(D, axis=1)[:, None], -(b.D @ b.obj["normal"])
    return cf.reflect(b.D, n), -(b.D @ b.obj["normal"])


def _reflect_sphere(b: Batch, naive: bool = False) -> tuple[np.ndarray, ...]:
    """Roots, then the reflection at the first hit ahead (NaN where there is none)."""
    form = b.shape.floats()
    t0, t1 = form.naive(b.O, b.D) if naive else _pair(form.hits(b.O, b.D))
    t = np.where(t0 >= 0, t0, np.where(t1 >= 0, t1, np.nan))
    c = np.asarray(b.obj["centre"], dtype=np.float64)
    n = b.O + t[:, None] * b.D - c
    if naive:
        n = n / np.sqrt(b.obj["r2"])
        D = cf.rows(b.D)
        R = D - 2 * cf.dot(D, n)[:, None] * n
        return t0, t1, R / np.linalg.norm(D, axis=1)[:, None]
    return t0, t1, cf.reflect(b.D, cf.unit(n))


def _float32(b: Batch) -> tuple[np.ndarray, ...]:
    """The stable formulas computed in float32: the same forms, in single precision."""
    O, D = b.O.astype(np.float32), b.D.astype(np.float32)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        if b.kind in ("plane", "box", "sphere"):
            form = b.shape.floats(np.float32)
            if b.kind == "box":
                out = _box(form, O, D)
            else:
                h = form.hits(O, D)
                out = (h.t[:, 0],) if b.kind == "plane" else _pair(h)
        elif b.kind == "reflect-sphere":
            form = b.shape.floats(np.float32)
            t0, t1 = _pair(form.hits(O, D))
            t = np.where(t0 >= 0, t0, np.where(t1 >= 0, t1, np.nan)).astype(np.float32)
            c = np.asarray(b.obj["centre"], dtype=np.float32)
            n = O + t[:, None] * D - c
            out = (t0, t1, cf.reflect(D, cf.unit(n)))
        else:
            n = np.broadcast_to(np.asarray(b.obj["normal"], dtype=np.float32), D.shape)
            out = (cf.reflect(D, n), -(D @ n[0]))
    return tuple(x if np.asarray(x).dtype.kind == "i" else np.asarray(x, np.float64) for x in out)


def reflect_sphere_adaptive(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """Sure roots, then the reflection there."""
    (t0, t1), certain = _bounded(b)
    t = np.where(t0 >= 0, t0, np.where(t1 >= 0, t1, np.nan))
    form = b.shape.bounded()
    O, D = _bv(b.O), _bv(b.D)
    ok = ~np.isnan(t)
    R = np.full((len(t), 3), np.nan)
    if ok.any():
        tb = cb.Bounded(t[ok], 0.0)
        P = O[ok] + D[ok].scale(tb)
        _, _, nl, Rb, sure = cb.reflect(D[ok], form.normals(P, None))
        R[ok] = Rb.values()
        certain = certain.copy()
        certain[ok] &= sure
    return (t0, t1, R), certain


def _bv(x: np.ndarray) -> BVec:
    return BVec.of_arrays(x, np.zeros_like(x))


def _bounded(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    h = b.shape.bounded().hits(_bv(b.O), _bv(b.D))
    t = h.t.v
    if b.kind == "plane":
        return (t[:, 0],), h.certain
    if b.kind == "box":
        touch = ~np.isnan(t[:, 0]) & np.isnan(t[:, 1])
        floats = FloatHits(t, h.event, h.part, h.line)
        return (
            t[:, 0],
            np.where(touch, t[:, 0], t[:, 1]),
            *entry_exit_bits(floats, b.D),
        ), h.certain
    return (t[:, 0], np.where(np.isnan(t[:, 1]), t[:, 0], t[:, 1])), h.certain


def adaptive_mode(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """The adaptive answers (floats) and the mask of rays it is certain about: the shapes'
    bounded forms on the batch's doubles (exact inputs); the caller hands the uncertain rays
    to the exact engine."""
    if b.kind == "reflect-sphere":
        return reflect_sphere_adaptive(b)
    if b.kind in ("plane", "box", "sphere"):
        return _bounded(b)
    n = np.broadcast_to(b.obj["normal"], b.D.shape)
    _, _, nl, R, certain = cb.reflect(_bv(b.D), _bv(np.ascontiguousarray(n)))
    return (R.values(), nl.v), certain
