"""The cylinder in float64 and in bounded floats: the side's quadratic with the axis component
taken away, and the caps' planes, as in :mod:`.cylinder`.

Parts are bits: 1 the side, 2 the base, 4 the top. A line that starts on the part it is
leaving has its crossing there at exactly 0: on the side the quadratic's c is 0, so its roots
are 0 and −b/a; on a cap that cap's plane is met at 0.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..bounded import Bounded, BoundedHits, BVec, bounded, bvec, sign3
from ..crossings import Event, Line
from ..floats import EVENTS, LINES, FloatHits, dot, hits, rows, vec

SIDE, BASE, TOP = 1, 2, 4
ENTER, LEAVE, TOUCH = (EVENTS.index(e) for e in (Event.ENTER, Event.LEAVE, Event.TOUCH))
MEETS, MISSES, ALONG = (LINES.index(x) for x in (Line.MEETS, Line.MISSES, Line.ALONG))


def _order(cols: list[np.ndarray], parts: list[int], out):
    """Sort each line's candidate t (NaN last) into ``out`` with events and parts."""
    t = np.stack(cols, axis=1)
    p = np.broadcast_to(np.array(parts), t.shape)
    order = np.argsort(np.where(np.isnan(t), np.inf, t), axis=1)
    t = np.take_along_axis(t, order, axis=1)
    p = np.take_along_axis(p, order, axis=1)
    k = (~np.isnan(t)).sum(axis=1)
    cols_ = np.arange(t.shape[1])[None]
    event = np.where(cols_ < k[:, None], TOUCH, -1)
    event = np.where((cols_ == 0) & (k[:, None] >= 2), ENTER, event)
    event = np.where((cols_ == k[:, None] - 1) & (k[:, None] >= 2), LEAVE, event)
    return t, event, np.where(np.isnan(t), 0, p), np.where(k > 0, MEETS, MISSES)


class CylinderFloats:
    """The cylinder in float64 (axis through A along u, radius² r2, capped or not)."""

    m = 4

    def __init__(self, cyl):
        self.A, self.u = vec(cyl.point), vec(cyl.axis)
        self.uu, self.r2, self.capped = float(self.u @ self.u), float(cyl.r2), cyl.capped

    def hits(self, O, D, leaving=None, part=None) -> FloatHits:
        O, D = rows(O), rows(D)
        n = len(O)
        left = np.zeros(n, np.int64) if leaving is None else np.where(leaving, part, 0)
        u, uu = self.u, self.uu
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            f = O - self.A
            du, fu = dot(D, u[None]), dot(f, u[None])  # row by row, whatever the batch
            vp, fp = D - (du / uu)[:, None] * u, f - (fu / uu)[:, None] * u
            a, b, c = dot(vp, vp), 2 * dot(fp, vp), dot(fp, fp) - self.r2
            root = np.sqrt(b * b - 4 * a * c)
            q = -0.5 * (b + np.copysign(root, b))  # the stable pair q/a, c/q
            s0, s1 = np.fmin(q / a, c / q), np.fmax(q / a, c / q)
            on_side = (left & SIDE) != 0
            other = -b / a
            s0 = np.where(on_side, np.minimum(0.0, other), s0)
            s1 = np.where(on_side, np.maximum(0.0, other), s1)
            s0, s1 = np.where(a > 0, s0, np.nan), np.where((a > 0) & (s1 != s0), s1, np.nan)
            cols, parts = [s0, s1], [SIDE, SIDE]
            if self.capped:
                for t in (s0, s1):
                    s = fu + t * du
                    t[(s < 0) | (s > uu)] = np.nan
                for bit, level in ((BASE, 0.0), (TOP, uu)):
                    t = (level - fu) / du
                    P = f + t[:, None] * D
                    radial = P - (dot(P, u[None]) / uu)[:, None] * u
                    t = np.where(dot(radial, radial) <= self.r2, t, np.nan)
                    cols.append(np.where((left & bit) != 0, 0.0, t))
                    parts.append(bit)
            else:
                cols += [np.full(n, np.nan)] * 2
                parts += [BASE, TOP]
        out = hits(n, 4)
        out.t, out.event, out.part, out.line = _order(cols, parts, out)
        # along the axis at distance r (a = 0, c = 0 as computed): the line lies in the side
        out.line[:] = np.where((a == 0) & (c == 0) & ~on_side, ALONG, out.line)
        return out

    def normals(self, P, part) -> np.ndarray:
        P = rows(P)
        part = np.asarray(part, dtype=np.int64)
        w = P - self.A
        side = w - (dot(w, self.u[None]) / self.uu)[:, None] * self.u
        side = side / np.sqrt(self.r2)
        cap = self.u / np.sqrt(self.uu)
        n = np.where((part & SIDE != 0)[:, None], side, 0.0)
        n = n + np.where((part & TOP != 0)[:, None], cap, 0.0)
        n = n - np.where((part & BASE != 0)[:, None], cap, 0.0)
        return n / np.sqrt(dot(n, n))[:, None]


class CylinderBounded:
    """The cylinder in bounded floats; every decision (parallel, tangent, between the caps, on
    a cap, ahead) certain or not."""

    m = 4

    def __init__(self, cyl):
        self.A, self.u = bvec(cyl.point), bvec(cyl.axis)
        self.uu, self.r2, self.capped = self.u.dot(self.u), bounded(cyl.r2), cyl.capped
        self.r = self.r2.sqrt()

    def hits(self, O: BVec, D: BVec, leaving=None, part=None) -> BoundedHits:
        n = len(O.x.v)
        left = np.zeros(n, np.int64) if leaving is None else np.where(leaving, part, 0)
        u, uu = self.u, self.uu
        f = O - self.A
        du, fu = D.dot(u), f.dot(u)
        vp, fp = D - u.scale(du / uu), f - u.scale(fu / uu)
        a, b, c = vp.dot(vp), fp.dot(vp) * 2.0, fp.dot(fp) - self.r2
        sa, disc = sign3(a), b * b - a * c * 4.0
        sd = sign3(disc)
        on_side = (left & SIDE) != 0
        sb = sign3(b)
        unsure = (sa == 2) | (~on_side & (sa == 1) & (sd == 2)) | (on_side & (sb == 2))
        if not self.capped:  # along the axis the tube is never crossed: where the ray is
            unsure |= (sa == 0) & (sign3(c) != 1)  # (inside, on the side) is the exact's
        q = (b + disc.sqrt() * Bounded(np.where(b.v >= 0, 1.0, -1.0))) * -0.5
        r0, r1 = q / a, c / q
        half = -b / (a * 2.0)
        other = -b / a
        zero = Bounded(np.zeros(n))
        s0 = _where(sd == 0, half, _where(r0.v <= r1.v, r0, r1))
        s1 = _where(r0.v <= r1.v, r1, r0)
        s0 = _where(on_side, _where(other.v < 0, other, zero), s0)
        s1 = _where(on_side, _where(other.v < 0, zero, other), s1)
        keep0 = (sa == 1) & np.where(on_side, True, sd >= 0)
        keep1 = (sa == 1) & np.where(on_side, sb != 0, sd == 1)
        unsure |= keep0 & keep1 & ~(s0.hi() < s1.lo()) & ~on_side
        cols, parts, keeps = [s0, s1], [SIDE, SIDE], [keep0, keep1]
        if self.capped:
            for i, t in enumerate((s0, s1)):
                s = fu + t * du
                lo, hi = sign3(s), sign3(uu - s)
                unsure |= keeps[i] & ((lo == 2) | (hi == 2))
                keeps[i] = keeps[i] & (lo >= 0) & (hi >= 0)
            sdu = sign3(du)
            unsure |= sdu == 2
            # v·u = 0 with the start in (or not surely off) a cap's plane: the line may lie in
            # the cap, which the exact engine decides (it runs across the disc, rim to rim)
            in_base, in_top = np.abs(sign3(fu)) != 1, np.abs(sign3(uu - fu)) != 1
            unsure |= (sdu == 0) & (in_base | in_top)
            for bit, level in ((BASE, Bounded(0.0)), (TOP, uu)):
                t = (level - fu) / _where(sdu == 0, Bounded(np.ones(n)), du)
                P = f + D.scale(t)
                radial = P - u.scale(P.dot(u) / uu)
                on = sign3(self.r2 - radial.dot(radial))
                mine = (left & bit) != 0
                unsure |= (sdu != 0) & ~mine & (on == 2)
                cols.append(_where(mine, zero, t))
                parts.append(bit)
                keeps.append((sdu != 0) & (mine | (on >= 0)))
        for t, keep in zip(cols, keeps, strict=True):
            unsure |= keep & (sign3(t) == 2)
        tv = [np.where(k, t.v, np.nan) for t, k in zip(cols, keeps, strict=True)]
        while len(tv) < 4:
            tv.append(np.full(n, np.nan))
            cols.append(zero)
            parts.append(0)
        out = hits(n, 4)
        t, event, prt, line = _order(tv, parts, out)
        order = np.argsort(np.where(np.isnan(np.stack(tv, axis=1)), np.inf, np.stack(tv, 1)), 1)
        errs = np.take_along_axis(np.stack([x.e for x in cols], axis=1), order, axis=1)
        why = np.where(unsure, "part", "")
        return BoundedHits(Bounded(t, errs), event, prt, line, ~unsure, why)

    def normals(self, P: BVec, part) -> BVec:
        part = np.asarray(part, dtype=np.int64)
        w = P - self.A
        side = (w - self.u.scale(w.dot(self.u) / self.uu)).scale(1 / self.r)
        cap = self.u.unit()
        only = np.where(part == TOP, 2, np.where(part == BASE, 3, 1))  # one part a crossing
        pick = [side, cap, -cap]
        return BVec(
            *(
                Bounded(
                    np.choose(only - 1, [getattr(p, ax).v for p in pick]),
                    np.choose(only - 1, [getattr(p, ax).e for p in pick]),
                )
                for ax in "xyz"
            )
        )


def _where(mask, a: Bounded, b: Bounded) -> Bounded:
    return Bounded(np.where(mask, a.v, b.v), np.where(mask, a.e, b.e))
