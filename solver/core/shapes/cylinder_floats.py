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
from ..floats import EVENTS, LINES, NEAR, FloatHits, dot, hits, rows, vec

SIDE, BASE, TOP = 1, 2, 4
WHY = ("", "parallel", "along", "tangent", "rim", "cap-plane", "ahead", "shallow")
ENTER, LEAVE, TOUCH = (EVENTS.index(e) for e in (Event.ENTER, Event.LEAVE, Event.TOUCH))
MEETS, MISSES, ALONG = (LINES.index(x) for x in (Line.MEETS, Line.MISSES, Line.ALONG))


def _order(cols: list[np.ndarray], parts: list[int], out):
    """Sort each line's candidate t (NaN last) into ``out`` with events and parts."""
    t = np.stack(cols, axis=1)
    p = np.broadcast_to(np.array(parts), t.shape) if np.ndim(parts[0]) == 0 else np.stack(parts, 1)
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
    """The cylinder in float64 (axis through A along u, radius² r2, capped or not).

    The side's quadratic is a t² + 2b t + c with a = |v⊥|², b = f⊥·v⊥, c = |f⊥|² − r²; its
    discriminant is formed as a(r² − |l|²) with l = f⊥ − (b/a)v⊥, the part of f⊥ across v⊥
    (the sphere's form, Ray Tracing Gems ch. 7, perpendicular to the axis), so a thin cylinder
    far away keeps its two roots. Each decision the exact engine makes (v along the axis, the
    line in the side, a tangent, a root between the caps, a cap's point on its disc, the line
    in a cap's plane, a root at the start) is compared with a bound on its rounding: within
    it, the case the exact engine takes at equality is taken (a rim is one crossing, on the
    side and the cap, as exact has it) and ``why`` names the decision.
    """

    m = 4
    near = True  # also name the decisions within the rounding (``why``)

    def __init__(self, cyl):
        self.A, self.u = vec(cyl.point), vec(cyl.axis)
        self.uu, self.r2, self.capped = float(self.u @ self.u), float(cyl.r2), cyl.capped
        self.r, self.nu = float(np.sqrt(self.r2)), float(np.sqrt(self.uu))

    def hits(self, O, D, leaving=None, part=None) -> FloatHits:
        O, D = rows(O), rows(D)
        n = len(O)
        left = np.zeros(n, np.int64) if leaving is None else np.where(leaving, part, 0)
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            s = _Side(self, O, D, left)
            cols = [s.t0, s.t1, np.full(n, np.nan), np.full(n, np.nan)]
            bits = [np.full(n, SIDE), np.full(n, SIDE), np.full(n, BASE), np.full(n, TOP)]
            errs = [s.e0, s.e1, np.zeros(n), np.zeros(n)]
            in_cap = np.zeros(n, bool)
            if self.capped:
                in_cap = self._caps(s, left, cols, bits, errs)
            for t, e in zip(cols, errs, strict=True):  # a crossing at the start, or nearly
                s.flag(~np.isnan(t) & (e > 0) & (np.abs(t) <= e), "ahead")  # (e = 0: by algebra)
                s.flag(~np.isnan(t) & (e > 1e-9 * (1 + np.abs(t))), "shallow")
        out = hits(n, 4)
        out.t, out.event, out.part, out.line = _order(cols, bits, out)
        lying = s.lies | in_cap  # along the side, or across a cap in its plane
        out.event[:] = np.where(lying[:, None] & (out.event >= 0), TOUCH, out.event)
        two = ~np.isnan(out.t[:, 1])
        out.line[:] = np.where(lying & (two | (s.lies & ~self.capped)), ALONG, out.line)
        out.why = np.array(WHY, dtype=object)[s.code] if self.near else None
        return out

    def _caps(self, s: _Side, left, cols, bits, errs) -> np.ndarray:
        """Keep the side's roots between the caps, add each cap's crossing on its disc, and
        make a rim (a root at a cap's level, that cap's point on its rim) one crossing."""
        uu, nu = self.uu, self.nu
        e_u = NEAR * (np.abs(s.fu) + uu) + s.e_f * nu  # the rounding of (P − A)·u
        flat = np.abs(s.du) <= s.e_v * nu  # v·u = 0, to rounding: no cap plane is crossed
        in_cap = np.zeros(len(s.du), bool)
        rims = []
        for bit, level in ((BASE, 0.0), (TOP, uu)):
            plane = flat & (np.abs(s.fu - level) <= e_u)  # the line lies in this cap's plane
            in_cap |= plane
            s.flag(plane, "cap-plane")
            mine = (left & bit) != 0
            t = np.where(mine, 0.0, (level - s.fu) / s.du)
            e_t = np.where(mine, 0.0, e_u / np.abs(s.du) + NEAR * np.abs(t))
            P = s.fp + t[:, None] * s.vp  # the point's part across the axis
            pp = dot(P, P)
            e_p = 2 * np.sqrt(pp) * (s.e_f + np.abs(t) * s.e_v + np.sqrt(s.a) * e_t)
            e_p += NEAR * (pp + self.r2)
            rim = ~flat & ~mine & (np.abs(pp - self.r2) <= e_p)
            s.flag(rim & ~s.lies, "rim")
            keep = mine | (~flat & (pp - self.r2 <= np.where(rim, np.inf, 0.0)))
            s.flag(flat & (s.du != 0) & ~plane, "parallel")
            cols[3 if bit == TOP else 2] = np.where(keep, t, np.nan)
            errs[3 if bit == TOP else 2] = e_t
            rims.append((bit, level, keep, t, e_t))
        for j in (0, 1):  # the side's roots: between the caps, at a rim, or in a cap's plane
            t = cols[j]
            at = s.fu + t * s.du
            e_at = e_u + np.abs(t) * s.e_v * nu + np.abs(s.du) * errs[j] + NEAR * np.abs(at)
            keep = (at >= 0) & (at <= uu)
            for bit, level, cap_kept, tc, e_tc in rims:
                close = ~np.isnan(t) & ~in_cap & (np.abs(at - level) <= e_at)
                s.flag(close, "rim")
                keep |= close
                merge = close & cap_kept  # one point on the side and the cap: one crossing
                bits[j] = np.where(merge, bits[j] | bit, bits[j])
                k = 3 if bit == TOP else 2
                # its t: the side's root or the cap's, whichever is the better conditioned
                cols[j] = np.where(merge & (e_tc < errs[j]), tc, cols[j])
                cols[k] = np.where(merge, np.nan, cols[k])
            for bit, level, _, _, _ in rims:  # across a cap: the side's roots are on its rim
                plane = in_cap & (np.abs(s.fu - level) <= e_u)
                bits[j] = np.where(plane, bits[j] | bit, bits[j])
                keep |= plane
            cols[j] = np.where(keep | np.isnan(t), cols[j], np.nan)
        for k in (2, 3):  # along the side: the caps' points are the rim ends
            bits[k] = np.where(s.lies, bits[k] | SIDE, bits[k])
        _outer(cols, bits, s)
        return in_cap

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


class _Side:
    """The side's quadratic for N lines, its roots and the rounding of each step."""

    def __init__(self, cyl: CylinderFloats, O, D, left) -> None:
        u, uu, r2, r = cyl.u, cyl.uu, cyl.r2, cyl.r
        self.code = np.zeros(len(O), np.int8)  # the first near decision, as its index in WHY
        f = O - cyl.A
        self.du, self.fu = dot(D, u[None]), dot(f, u[None])  # row by row, whatever the batch
        self.vp = vp = D - (self.du / uu)[:, None] * u
        self.fp = fp = f - (self.fu / uu)[:, None] * u
        self.a = a = dot(vp, vp)
        b, ff = dot(fp, vp), dot(fp, fp)
        c = ff - r2
        # the rounding of v⊥ and f⊥ (their inputs' too), and of c
        self.e_v = e_v = NEAR * _norm(D)
        self.e_f = e_f = NEAR * (_norm(O) + float(np.sqrt(cyl.A @ cyl.A)))
        e_c = 2 * np.sqrt(ff) * e_f + e_f * e_f + NEAR * (ff + r2)
        on_side = (left & SIDE) != 0
        # v along the axis (v⊥ = 0): the side is never crossed, or the line lies in it
        par = ~on_side & (np.sqrt(a) <= e_v)
        self.flag(par, "parallel")
        self.lies = par & (np.abs(c) <= e_c)
        # the discriminant a(r² − |l|²) and the stable pair q/a, c/q
        k = b / a
        l = fp - k[:, None] * vp
        ll = dot(l, l)
        e_l = e_f + np.abs(k) * e_v
        g = r2 - ll
        e_g = 2 * np.sqrt(ll) * e_l + e_l * e_l + NEAR * (r2 + ll)
        tangent = ~par & ~on_side & (np.abs(g) <= e_g)
        self.flag(tangent, "tangent")
        g = np.where(tangent, 0.0, g)
        q = -(b + np.copysign(np.sqrt(a * g), b))
        t0, t1 = np.fmin(q / a, c / q), np.fmax(q / a, c / q)
        t0 = np.where(tangent, -k, t0)
        other = -2 * k  # a line that starts on the side: its roots are 0 and −2b/a exactly
        t0 = np.where(on_side, np.minimum(0.0, other), t0)
        t1 = np.where(on_side, np.maximum(0.0, other), t1)
        live = ~par & (on_side | (g >= 0))
        self.t0 = np.where(live, t0, np.nan)
        self.t1 = np.where(live & ~tangent & (t1 != t0), t1, np.nan)
        # each root's rounding: the side's equation's at the root, over its slope 2√(a·g)
        slope = 2 * np.sqrt(a * np.maximum(g, e_g))
        self.e0, self.e1 = (
            np.where(
                on_side & (t == 0),  # the start's own root, 0 by algebra
                0.0,
                (2 * r * (e_f + np.abs(t) * e_v) + NEAR * r2) / slope + NEAR * np.abs(t),
            )
            for t in (self.t0, self.t1)
        )

    def flag(self, mask: np.ndarray, reason: str) -> None:
        self.code = np.where(mask & (self.code == 0), WHY.index(reason), self.code)


def _outer(cols: list, bits: list, s: _Side) -> None:
    """A convex solid's line meets it at two points at most: where rounding left more (a rim
    nearly met twice), keep the first and the last."""
    t = np.stack(cols, axis=1)
    k = (~np.isnan(t)).sum(axis=1)
    many = k > 2
    if not many.any():
        return
    s.flag(many, "rim")
    lo, hi = (
        np.nanmin(np.where(many[:, None], t, np.nan), axis=1),
        np.nanmax(np.where(many[:, None], t, np.nan), axis=1),
    )
    for j in range(len(cols)):
        drop = many & (cols[j] != lo) & (cols[j] != hi)
        cols[j] = np.where(drop, np.nan, cols[j])


def _norm(x: np.ndarray) -> np.ndarray:
    x = np.atleast_2d(x)
    return np.sqrt(dot(x, x))


class CylinderBounded:
    """The cylinder in bounded floats; every decision (parallel, tangent, between the caps, on
    a cap, ahead) certain or not."""

    m = 4

    def __init__(self, cyl):
        self.A, self.u = bvec(cyl.point), bvec(cyl.axis)
        self.uu, self.r2, self.capped = self.u.dot(self.u), bounded(cyl.r2), cyl.capped
        self.r = self.r2.sqrt()

    def hits(self, O: BVec, D: BVec, leaving=None, part=None) -> BoundedHits:
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            return self._hits(O, D, leaving, part)

    def _hits(self, O: BVec, D: BVec, leaving=None, part=None) -> BoundedHits:
        n = len(O.x.v)
        left = np.zeros(n, np.int64) if leaving is None else np.where(leaving, part, 0)
        u, uu = self.u, self.uu
        f = O - self.A
        du, fu = D.dot(u), f.dot(u)
        vp, fp = D - u.scale(du / uu), f - u.scale(fu / uu)
        # half the b of a t² + 2b t + c; the discriminant a(r² − |l|²), l = f⊥ − (b/a)v⊥
        a, b, c = vp.dot(vp), fp.dot(vp), fp.dot(fp) - self.r2
        sa = sign3(a)
        safe_a = _where(sa == 0, Bounded(np.ones(n)), a)
        lp = fp - vp.scale(b / safe_a)
        disc = a * (self.r2 - lp.dot(lp))
        sd = sign3(disc)
        on_side = (left & SIDE) != 0
        sb = sign3(b)
        unsure = (sa == 2) | (~on_side & (sa == 1) & (sd == 2)) | (on_side & (sb == 2))
        why = np.where(sa == 2, "parallel", np.where(unsure, "tangent", ""))
        if not self.capped:  # along the axis the tube is never crossed: where the ray is
            unsure |= (sa == 0) & (sign3(c) != 1)  # (inside, on the side) is the exact's
        q = -(b + disc.sqrt() * Bounded(np.where(b.v >= 0, 1.0, -1.0)))
        r0, r1 = q / a, c / q
        half = -b / a
        other = b * -2.0 / a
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
        why = np.where(why != "", why, np.where(unsure, "part", ""))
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
