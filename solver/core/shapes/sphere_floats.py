"""The sphere in float64 and in bounded floats, and the textbook formula beside them.

Float (Ray Tracing Gems ch. 7): the discriminant is formed as a(r² − |l|²) with
l = f − (f·d/d·d)d, so only numbers of the size of r² are subtracted (a small sphere far away
is not called a tangent); the roots are q/a and c/q with q = −(b + sign(b)√disc), which never
subtracts nearly equal numbers. Bounded: the same formulas on values with rigorous bounds.
A line that starts on the sphere it is leaving has roots 0 and −2(f·d)/(d·d) exactly.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..bounded import Bounded, BoundedHits, BVec, bounded, bvec, sign3
from ..crossings import Event, Line
from ..floats import EVENTS, LINES, NEAR, FloatHits, blocked, dot, hits, near, rows, unit, vec

ENTER, LEAVE, TOUCH = (EVENTS.index(e) for e in (Event.ENTER, Event.LEAVE, Event.TOUCH))
MEETS, MISSES = LINES.index(Line.MEETS), LINES.index(Line.MISSES)


def _stable_block(Ox, Oy, Oz, Dx, Dy, Dz, cx, cy, cz, r2):
    fx, fy, fz = Ox - cx, Oy - cy, Oz - cz
    a = Dx * Dx + Dy * Dy + Dz * Dz
    b = fx * Dx + fy * Dy + fz * Dz  # half the b of a t² + 2b t + c
    c = fx * fx + fy * fy + fz * fz - r2
    # l = f − (b/a)D, the part of f across the ray; disc = a(r² − |l|²)
    k = b / a
    lx, ly, lz = fx - k * Dx, fy - k * Dy, fz - k * Dz
    disc = a * (r2 - (lx * lx + ly * ly + lz * lz))
    # −q = b + sign(b)√disc; the roots are q/a and c/q (NaN when disc < 0)
    s = b + np.copysign(np.sqrt(disc), b)
    t_a, t_b = -s / a, -c / s
    # fmin/fmax skip the NaN of 0/0 (b = 0 on a tangent from the surface)
    return np.fmin(t_a, t_b), np.fmax(t_a, t_b)


def _naive_block(Ox, Oy, Oz, Dx, Dy, Dz, cx, cy, cz, r2):
    fx, fy, fz = Ox - cx, Oy - cy, Oz - cz
    a = Dx * Dx + Dy * Dy + Dz * Dz
    b = 2 * (fx * Dx + fy * Dy + fz * Dz)
    c = fx * fx + fy * fy + fz * fz - r2
    root = np.sqrt(b * b - 4 * a * c)
    return (-b - root) / (2 * a), (-b + root) / (2 * a)


def _events(t0: np.ndarray, t1: np.ndarray, out: FloatHits) -> FloatHits:
    meet = ~np.isnan(t0)
    touch = meet & (t0 == t1)
    out.t[:, 0] = t0
    out.t[:, 1] = np.where(touch, np.nan, t1)
    out.event[:, 0] = np.where(meet, np.where(touch, TOUCH, ENTER), -1)
    out.event[:, 1] = np.where(meet & ~touch, LEAVE, -1)
    out.line[:] = np.where(meet, MEETS, MISSES)
    return out


class SphereFloats:
    """The sphere |P − C|² = r² in float64."""

    m = 2
    near = True  # also name the decisions within the rounding (``why``)

    def __init__(self, sphere, dtype=np.float64):
        self.dtype = dtype
        self.c = vec(sphere.centre, dtype)
        self.r2 = dtype(float(sphere.r2))

    def hits(self, O, D, leaving=None, part=None) -> FloatHits:
        t0, t1 = blocked(_stable_block, rows(O, self.dtype), D, *self.c, self.r2)
        if leaving is not None and leaving.any():
            O, D = rows(O), rows(D)
            other = -2 * dot(O - self.c, D) / dot(D, D)  # the roots are 0 and −2b/a
            t0 = np.where(leaving, np.minimum(0.0, other), t0)
            t1 = np.where(leaving, np.maximum(0.0, other), t1)
        out = _events(t0, t1, hits(len(t0), 2))
        if self.near and self.dtype == np.float64:
            out.why = self._near(rows(O), rows(D), t0, t1, leaving)
        return out

    def _near(self, O, D, t0, t1, leaving) -> np.ndarray:
        """A tangent within the rounding (r² − |l|² against its bound), or a root within it
        of t = 0 (the start's own root, 0 by algebra, aside)."""
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            f = O - self.c
            a, b = dot(D, D), dot(f, D)
            k = b / a
            l = f - k[:, None] * D
            ll = dot(l, l)
            e_l = NEAR * (np.sqrt(dot(O, O)) + np.sqrt(self.c @ self.c)) + np.abs(
                k
            ) * NEAR * np.sqrt(a)
            e_g = 2 * np.sqrt(ll) * e_l + e_l * e_l + NEAR * (self.r2 + ll)
            why = near(np.full(len(O), "", dtype=object), np.abs(self.r2 - ll) <= e_g, "tangent")
            e_t = e_l / np.sqrt(a) + NEAR * np.maximum(np.abs(t0), np.abs(t1))
            own = np.zeros(len(O), bool) if leaving is None else leaving
            for t in (t0, t1):
                why = near(why, ~own & ~np.isnan(t) & (np.abs(t) <= e_t), "ahead")
        return why

    def normals(self, P, part) -> np.ndarray:
        return unit(rows(P) - self.c)

    def naive(self, O, D):
        """The textbook roots (−b ∓ √(b² − 4ac))/2a: cancels badly far away and near tangents."""
        return blocked(_naive_block, rows(O, self.dtype), D, *self.c, self.r2)


def _choose(mask: np.ndarray, a: Bounded, b: Bounded) -> Bounded:
    return Bounded(np.where(mask, a.v, b.v), np.where(mask, a.e, b.e))


class SphereBounded:
    """The sphere in bounded floats: the stable formulas, every decision certain or not."""

    m = 2

    def __init__(self, sphere):
        self.c = bvec(sphere.centre)
        self.r2 = bounded(sphere.r2)
        self.r = self.r2.sqrt()

    def hits(self, O: BVec, D: BVec, leaving=None, part=None) -> BoundedHits:
        f = O - self.c
        a, b, c = D.dot(D), f.dot(D), f.dot(f) - self.r2
        lperp = f - D.scale(b / a)
        disc = a * (self.r2 - lperp.dot(lperp))
        where = sign3(disc)
        s = b + disc.sqrt() * Bounded(np.copysign(1.0, b.v))  # the float form's sign, −0 too
        ta, tb = -s / a, -c / s
        swap = ta.v > tb.v
        t0 = Bounded(np.where(swap, tb.v, ta.v), np.where(swap, tb.e, ta.e))
        t1 = Bounded(np.where(swap, ta.v, tb.v), np.where(swap, ta.e, tb.e))
        touch = where == 0  # an exact zero: every input and step was exact
        if touch.any():
            half = -b / a
            t0 = Bounded(np.where(touch, half.v, t0.v), np.where(touch, half.e, t0.e))
        unsure_side = np.zeros(len(a.v), bool)
        if leaving is not None and leaving.any():
            # the start is on the sphere: the roots are exactly 0 and −2b/a
            other, sb = b * -2.0 / a, sign3(b)
            inward = sb == -1
            t0 = _choose(
                leaving, Bounded(np.where(inward, 0.0, other.v), np.where(inward, 0.0, other.e)), t0
            )
            t1 = _choose(
                leaving, Bounded(np.where(inward, other.v, 0.0), np.where(inward, other.e, 0.0)), t1
            )
            where = np.where(leaving, np.where(sb == 0, 0, 1), where)
            unsure_side = leaving & (sb == 2)
            touch = where == 0
        apart = t0.hi() < t1.lo()
        signs = (sign3(t0) != 2) & ((sign3(t1) != 2) | touch)
        miss = where == -1
        two = (where == 1) & apart & signs & ~unsure_side
        certain = two | miss | (touch & (sign3(t0) != 2))
        why = np.where(
            unsure_side,
            "ahead",
            np.where(where == 2, "tangent", np.where(~apart & ~touch, "first-root", "ahead")),
        )
        why = np.where(certain, "", why)
        t0v = np.where(miss, np.nan, t0.v)
        t1v = np.where(miss | touch, np.nan, t1.v)
        out = _events(t0v, t1v, hits(len(t0v), 2))
        out.event[:, 0] = np.where(touch, TOUCH, out.event[:, 0])
        t = Bounded(np.stack([t0v, t1v], axis=1), np.stack([t0.e, t1.e], axis=1))
        return BoundedHits(t, out.event, out.part, out.line, certain, why)

    def normals(self, P: BVec, part) -> BVec:
        return (P - self.c).scale(1 / self.r)
