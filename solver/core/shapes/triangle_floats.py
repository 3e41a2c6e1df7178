"""The triangle in float64 (Möller–Trumbore) and in bounded floats (the same with bounds).

A line that starts on the triangle it is leaving meets it only there (t = 0); an edge or a
corner counts as inside, as in the exact test.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..bounded import Bounded, BoundedHits, BVec, bvec, is_exact_zero, sign3
from ..crossings import Event, Line
from ..floats import EVENTS, LINES, NEAR, FloatHits, dot, hits, rows, vec

FRONT, BACK = EVENTS.index(Event.FRONT), EVENTS.index(Event.BACK)
MEETS, MISSES, PARALLEL, LIES_IN = (
    LINES.index(x) for x in (Line.MEETS, Line.MISSES, Line.PARALLEL, Line.LIES_IN)
)


#: a t whose rounding bound is past this part of it (1 + |t|) is not a float answer's t: the
#: ray is so nearly parallel to the plane (det ≈ 4e-13) that t = −1.2504 stands for −5/4
T_LOOSE = 1e-6


def _norm(x: np.ndarray) -> np.ndarray:
    return np.sqrt(dot(x, x))


class TriangleFloats:
    m = 1
    near = True  # also name the decisions within the rounding (``why``)

    def __init__(self, tri):
        self.a, self.b, self.c = vec(tri.a), vec(tri.b), vec(tri.c)
        n = np.cross(self.b - self.a, self.c - self.a)
        self.unit = n / np.sqrt(n @ n)
        self.size = max(float(np.sqrt(p @ p)) for p in (self.a, self.b, self.c))
        e1, e2 = self.b - self.a, self.c - self.a
        self.e12 = float(np.sqrt(e1 @ e1) * np.sqrt(e2 @ e2))
        self.emax = float(max(np.sqrt(e1 @ e1), np.sqrt(e2 @ e2)))

    def hits(self, O, D, leaving=None, part=None) -> FloatHits:
        O, D = rows(O), rows(D)
        e1, e2 = self.b - self.a, self.c - self.a
        with np.errstate(invalid="ignore", divide="ignore"):
            p = np.cross(D, e2)
            det = dot(p, e1[None])  # row by row: the same bits in a batch of any size
            tv = O - self.a
            u = dot(tv, p) / det
            q = np.cross(tv, e1)
            v = dot(D, q) / det
            t = dot(q, e2[None]) / det
            # the rounding of the triple products over det (the inputs' rounding too): u, v
            # and 1 − u − v within it of 0 are on an edge, which counts as inside
            size = _norm(O) + self.size
            e_det = NEAR * _norm(D) * self.e12
            e_uv = NEAR * size * _norm(D) * self.emax / np.abs(det)
            e_t = NEAR * size * self.e12 / np.abs(det) + NEAR * np.abs(t)
            off = dot(tv, self.unit[None])  # the start's distance from the plane
            w = 1 - u - v
        near_flat = np.abs(det) <= e_det
        flat = det == 0
        e = np.where(near_flat, 0.0, e_uv)  # nearly parallel: u and v are as computed
        inside = ~flat & (u >= -e) & (v >= -e) & (w >= -e)
        on_edge = inside & ((np.abs(u) <= e) | (np.abs(v) <= e) | (np.abs(w) <= e))
        in_plane = near_flat & (np.abs(off) <= NEAR * size)
        start = inside & (np.abs(t) <= e_t)
        if leaving is not None:
            t = np.where(leaving, 0.0, t)
            start &= ~leaving  # its own surface: t = 0 by algebra
        why = None
        if self.near:
            # so nearly parallel that t's own bound is past a millionth of it: named too
            loose = inside & (e_t > T_LOOSE * (1 + np.abs(t)))
            code = np.select([in_plane, near_flat | loose, on_edge, start], [1, 2, 3, 4], 0)
            why = np.array(("", "along", "parallel", "edge", "ahead"), dtype=object)[code]
        out = hits(len(O), 1)
        out.t[:, 0] = np.where(inside, t, np.nan)
        out.event[:, 0] = np.where(inside, np.where(dot(D, self.unit[None]) < 0, FRONT, BACK), -1)
        edge_on = flat & (dot(tv, self.unit[None]) == 0)  # in the plane: no t to follow
        out.line[:] = np.where(inside, MEETS, np.where(flat, PARALLEL, MISSES))
        out.line[:] = np.where(edge_on, LIES_IN, out.line)
        out.why = why
        return out

    def normals(self, P, part) -> np.ndarray:
        return np.broadcast_to(self.unit, rows(P).shape).copy()


class TriangleBounded:
    m = 1

    def __init__(self, tri):
        self.a, b, c = bvec(tri.a), bvec(tri.b), bvec(tri.c)
        self.e1, self.e2 = b - self.a, c - self.a
        self.unit = self.e1.cross(self.e2).unit()

    def hits(self, O: BVec, D: BVec, leaving=None, part=None) -> BoundedHits:
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            return self._hits(O, D, leaving, part)

    def _hits(self, O: BVec, D: BVec, leaving=None, part=None) -> BoundedHits:
        p = D.cross(self.e2)
        det = p.dot(self.e1)
        n = len(det.v)
        flat = is_exact_zero(det)
        sdet = sign3(det)
        safe = Bounded(np.where(flat, 1.0, det.v), np.where(flat, 0.0, det.e))
        tv = O - self.a
        q = tv.cross(self.e1)
        u, v = tv.dot(p) / safe, D.dot(q) / safe
        t = self.e2.dot(q) / safe
        signs = np.stack([sign3(x) for x in (u, v, Bounded(1.0) - u - v)])
        outside = (signs == -1).any(axis=0)
        inside = ~flat & ~outside & ~(signs == 2).any(axis=0)
        st = sign3(t)
        if leaving is not None:
            t = Bounded(np.where(leaving, 0.0, t.v), np.where(leaving, 0.0, t.e))
            st = np.where(leaving, 0, st)
        off_plane = np.abs(sign3(tv.dot(self.e1.cross(self.e2)))) == 1  # clearly off it
        certain = (flat & off_plane) | (sdet != 2) & ~flat & (outside | (inside & (st != 2)))
        why = np.where(
            certain, "", np.where(flat | (sdet == 2), "parallel", np.where(inside, "ahead", "part"))
        )
        out = hits(n, 1)
        nd = sign3(D.dot(self.unit))
        tt = Bounded(np.where(inside, t.v, np.nan).reshape(n, 1), t.e.reshape(n, 1))
        out.event[:, 0] = np.where(inside, np.where(nd < 0, FRONT, BACK), -1)
        out.line[:] = np.where(inside, MEETS, np.where(flat, PARALLEL, MISSES))
        return BoundedHits(tt, out.event, out.part, out.line, certain, why)

    def normals(self, P, part) -> BVec:
        return self.unit
