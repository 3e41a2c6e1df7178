"""The triangle in float64 (Möller–Trumbore) and in bounded floats (the same with bounds).

A line that starts on the triangle it is leaving meets it only there (t = 0); an edge or a
corner counts as inside, as in the exact test.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..bounded import Bounded, BoundedHits, BVec, bvec, is_exact_zero, sign3
from ..crossings import Event, Line
from ..floats import EVENTS, LINES, FloatHits, dot, hits, rows, vec

FRONT, BACK = EVENTS.index(Event.FRONT), EVENTS.index(Event.BACK)
MEETS, MISSES, PARALLEL, LIES_IN = (
    LINES.index(x) for x in (Line.MEETS, Line.MISSES, Line.PARALLEL, Line.LIES_IN)
)


class TriangleFloats:
    m = 1

    def __init__(self, tri):
        self.a, self.b, self.c = vec(tri.a), vec(tri.b), vec(tri.c)
        n = np.cross(self.b - self.a, self.c - self.a)
        self.unit = n / np.sqrt(n @ n)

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
        flat = det == 0
        inside = ~flat & (u >= 0) & (v >= 0) & (u + v <= 1)
        if leaving is not None:
            t = np.where(leaving, 0.0, t)
        out = hits(len(O), 1)
        out.t[:, 0] = np.where(inside, t, np.nan)
        out.event[:, 0] = np.where(inside, np.where(dot(D, self.unit[None]) < 0, FRONT, BACK), -1)
        edge_on = flat & (dot(tv, self.unit[None]) == 0)  # in the plane: no t to follow
        out.line[:] = np.where(inside, MEETS, np.where(flat, PARALLEL, MISSES))
        out.line[:] = np.where(edge_on, LIES_IN, out.line)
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
