"""The box in float64 and in bounded floats: the slab method of :mod:`.box`, vectorised.

Float (Williams et al. 2005, made safe for 0 and −0.0 components and for rays lying in a face
plane): a zero component is decided without dividing, so 0·∞ never makes a NaN; other slabs
divide (correctly rounded), never multiply by a reciprocal. Bounded: the same with every t an
interval; a face is certain when no other slab's t can reach it, or ties it exactly.

Parts are face bits: bit 2·axis for the low face of an axis, 2·axis + 1 for the high one; an
edge has two bits, a corner three, and the normal is their outward normals summed, made unit.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..bounded import Bounded, BoundedHits, BVec, bvec, is_exact_zero, sign3
from ..crossings import Event, Line
from ..floats import EVENTS, LINES, NEAR, FloatHits, blocked, dot, hits, near, rows, vec

ENTER, LEAVE, TOUCH = (EVENTS.index(e) for e in (Event.ENTER, Event.LEAVE, Event.TOUCH))
MEETS, MISSES, ALONG = (LINES.index(x) for x in (Line.MEETS, Line.MISSES, Line.ALONG))


def bit(axis: int, high: bool) -> int:
    return 1 << (2 * axis + int(high))


def bits_normals(bits: np.ndarray) -> np.ndarray:
    """The unit normal of each part: the outward normals of its faces, summed, made unit."""
    bits = np.asarray(bits, dtype=np.int64)
    n = np.zeros((len(bits), 3))
    for axis in range(3):
        n[:, axis] = ((bits >> (2 * axis + 1)) & 1) - ((bits >> (2 * axis)) & 1)
    length = np.sqrt(dot(n, n))
    return n / np.where(length > 0, length, 1.0)[:, None]


def entry_exit_bits(hits: FloatHits, D) -> tuple[np.ndarray, np.ndarray]:
    """The faces the line enters and leaves by, as the exact slabs name them: of a crossing's
    faces, only the moving slabs' — the near face of each axis for the entry, the far one for
    the exit (the faces a line lies in, and at a touch the other end's faces, are left out)."""
    D = rows(D)
    near = sum(
        np.where(D[:, i] > 0, bit(i, False), np.where(D[:, i] < 0, bit(i, True), 0))
        for i in range(3)
    )
    far = sum(
        np.where(D[:, i] > 0, bit(i, True), np.where(D[:, i] < 0, bit(i, False), 0))
        for i in range(3)
    )
    touch = np.isnan(hits.t[:, 1])
    return hits.part[:, 0] & near, np.where(touch, hits.part[:, 0], hits.part[:, 1]) & far


def _slab_block(Ox, Oy, Oz, Dx, Dy, Dz, lo, hi):
    n = len(Ox)
    t_in, t_out = np.full(n, -np.inf), np.full(n, np.inf)
    in_bits, out_bits, lie_bits = (np.zeros(n, dtype=np.int64) for _ in range(3))
    outside = np.zeros(n, dtype=bool)
    for i, (o, d) in enumerate(((Ox, Dx), (Oy, Dy), (Oz, Dz))):
        a, b = lo[i], hi[i]
        flat = d == 0  # −0.0 == 0 too: decided without dividing
        pos = d > 0
        ta, tb = (a - o) / d, (b - o) / d
        near, far = np.where(pos, ta, tb), np.where(pos, tb, ta)
        near_bit = np.where(pos, bit(i, False), bit(i, True))
        far_bit = np.where(pos, bit(i, True), bit(i, False))
        if flat.any():
            outside |= flat & ~((a <= o) & (o <= b))
            lie_bits |= np.where(flat & (o == a), bit(i, False), 0)
            lie_bits |= np.where(flat & (o == b), bit(i, True), 0)
            near, far = np.where(flat, -np.inf, near), np.where(flat, np.inf, far)
        in_bits = np.where(
            near > t_in, near_bit, np.where(near == t_in, in_bits | near_bit, in_bits)
        )
        out_bits = np.where(
            far < t_out, far_bit, np.where(far == t_out, out_bits | far_bit, out_bits)
        )
        t_in, t_out = np.maximum(t_in, near), np.minimum(t_out, far)
    miss = outside | ~(t_in <= t_out) | np.isinf(t_in) | np.isinf(t_out)
    return t_in, t_out, in_bits, out_bits, lie_bits, miss


class BoxFloats:
    """The box lo ≤ P ≤ hi in float64. ``near``: also say which decisions were within the
    rounding (``why``; a second pass over the slabs, which the bench's kernels and a render
    leave out)."""

    m = 2
    near = True

    def __init__(self, box, dtype=np.float64):
        self.dtype = dtype
        self.lo, self.hi = tuple(vec(box.lo, dtype)), tuple(vec(box.hi, dtype))

    def hits(self, O, D, leaving=None, part=None) -> FloatHits:
        """Entry and exit over all real t (a touch has one crossing, a line in a face plane
        two TOUCHes); a line starting on the box it is leaving has its crossing there at 0."""
        O = rows(O, self.dtype)
        t_in, t_out, ib, ob, lie, miss = blocked(_slab_block, O, D, self.lo, self.hi)
        out = hits(len(t_in), 2)
        meet = ~miss
        touch = meet & (t_in == t_out)
        along = meet & (lie != 0)
        if leaving is not None:
            inward = dot(rows(D), bits_normals(part)) < 0
            t_in = np.where(leaving, np.where(inward, 0.0, np.minimum(t_in, 0.0)), t_in)
            t_out = np.where(leaving & ~inward, 0.0, t_out)
        out.t[:, 0] = np.where(meet, t_in, np.nan)
        out.t[:, 1] = np.where(meet & ~touch, t_out, np.nan)
        out.event[:, 0] = np.where(meet, np.where(touch | along, TOUCH, ENTER), -1)
        out.event[:, 1] = np.where(meet & ~touch, np.where(along, TOUCH, LEAVE), -1)
        out.part[:, 0] = np.where(touch, ib | ob, ib) | lie
        out.part[:, 1] = ob | lie
        out.line[:] = np.where(miss, MISSES, np.where(along, ALONG, MEETS))
        if self.near:
            out.why = self._near(O, rows(D, O.dtype), t_in, t_out, leaving)
        return out

    def _near(self, O, D, t_in, t_out, leaving) -> np.ndarray:
        """Which decision of the slab test was within the rounding, if any: v nearly 0 along
        an axis, the start nearly in a flat slab's face plane, two slabs' t nearly tied (an
        edge), the entry and exit nearly one point (a touch), a crossing nearly at t = 0."""
        why = np.full(len(O), "", dtype=object)
        if O.dtype != np.float64:
            return why
        size = np.abs(D).sum(axis=1)
        nears, fars, errs = [], [], []
        with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
            for i in range(3):
                o, d, a, b = O[:, i], D[:, i], self.lo[i], self.hi[i]
                flat = d == 0
                why = near(why, ~flat & (np.abs(d) <= NEAR * size), "parallel")
                in_face = (np.abs(o - a) <= NEAR * (abs(a) + np.abs(o))) | (
                    np.abs(b - o) <= NEAR * (abs(b) + np.abs(o))
                )
                why = near(why, flat & in_face, "slab")
                ta, tb = (a - o) / d, (b - o) / d
                e = NEAR * (max(abs(a), abs(b)) + np.abs(o)) / np.abs(d)
                nears.append(np.where(flat, np.nan, np.minimum(ta, tb)))
                fars.append(np.where(flat, np.nan, np.maximum(ta, tb)))
                errs.append(np.where(flat, np.nan, e + NEAR * np.maximum(np.abs(ta), np.abs(tb))))
            e_in = np.nanmax(np.stack(errs), axis=0)
            for ts, best in ((nears, t_in), (fars, t_out)):  # two slabs at nearly one t
                close = sum(np.where(np.abs(t - best) <= e_in, 1, 0) for t in ts)
                why = near(why, close >= 2, "edge")
                # the slab that gave it crossed so shallowly that its t is not known to 9 figures
                gave = [np.where(t == best, e, 0.0) for t, e in zip(ts, errs, strict=True)]
                shallow = np.nanmax(gave, axis=0) > 1e-9 * (1 + np.abs(best))
                why = near(why, np.isfinite(best) & shallow, "shallow")
            why = near(why, np.abs(t_in - t_out) <= e_in, "touch")
            for t in (t_in, t_out):
                at_start = np.isfinite(t) & (np.abs(t) <= e_in)
                if leaving is not None:
                    at_start &= ~leaving
                why = near(why, at_start, "ahead")
        return why

    def normals(self, P, part) -> np.ndarray:
        return bits_normals(part)

    def naive(self, O, D):
        """The textbook slab test with reciprocals: 0·∞ = NaN loses rays lying in a face."""
        O, D = rows(O), rows(D)
        t_in, t_out = np.full(len(O), -np.inf), np.full(len(O), np.inf)
        with np.errstate(divide="ignore", invalid="ignore"):
            for i in range(3):
                inv = 1.0 / D[:, i]
                ta, tb = (self.lo[i] - O[:, i]) * inv, (self.hi[i] - O[:, i]) * inv
                t_in = np.maximum(t_in, np.minimum(ta, tb))  # a NaN spreads: a miss
                t_out = np.minimum(t_out, np.maximum(ta, tb))
        miss = ~(t_in <= t_out)
        return np.where(miss, np.nan, t_in), np.where(miss, np.nan, t_out)


def _pick(ts: list[Bounded], flats: list[np.ndarray], bits: list[np.ndarray], largest: bool):
    """The largest (or smallest) slab t, its face bits (exact ties joined), and whether it is
    certainly that slab's: no other slab's interval reaches it, unless it ties exactly."""
    s = 1.0 if largest else -1.0
    vals = np.stack([np.where(f, -np.inf, s * t.v) for t, f in zip(ts, flats, strict=True)])
    errs = np.stack([np.where(f, 0.0, t.abs_bound()) for t, f in zip(ts, flats, strict=True)])
    best = vals.argmax(axis=0)
    cols = np.arange(vals.shape[1])
    bv, be = vals[best, cols], errs[best, cols]
    exact_tie = (vals == bv) & (errs == 0) & (be == 0)[None]
    with np.errstate(invalid="ignore"):
        clear = (vals + errs < bv - be) | np.stack(flats) | exact_tie
    clear[best, cols] = True
    got = np.zeros(len(bv), dtype=np.int64)
    for k, b in enumerate(bits):
        got |= np.where((k == best) | exact_tie[k], b, 0)
    return Bounded(s * bv, np.where(np.isfinite(bv), be, 0.0)), got, clear.all(axis=0)


class BoxBounded:
    """The box in bounded floats: every slab t an interval, every decision certain or not."""

    m = 2

    def __init__(self, box):
        self.lo, self.hi = bvec(box.lo), bvec(box.hi)

    def hits(self, O: BVec, D: BVec, leaving=None, part=None) -> BoundedHits:
        n = len(O.x.v)
        nears, fars, flats, nbits, fbits = [], [], [], [], []
        outside, unsure, lie = np.zeros(n, bool), np.zeros(n, bool), np.zeros(n, np.int64)
        reach = np.full(n, np.inf)  # |t| up to which an almost-flat slab cannot stop the line
        for i, (o, d, a, b) in enumerate(zip(O, D, self.lo, self.hi, strict=True)):
            sd, below, above = sign3(d), sign3(o - a), sign3(b - o)
            # v may be 0 along this axis, but the start is certainly inside the slab: the line
            # stays in it for |t| < (distance to a face)/|v|, far beyond the other slabs' t
            almost = (sd == 2) & (below == 1) & (above == 1)
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                room = np.minimum((o - a).lo(), (b - o).lo()) / (np.abs(d.v) + d.abs_bound())
            reach = np.where(almost, np.minimum(reach, room * (1 - 2.0**-40)), reach)
            flat = is_exact_zero(d) | almost
            outside |= is_exact_zero(d) & ((below == -1) | (above == -1))
            unsure |= (flat & ((below == 2) | (above == 2))) | (~flat & (sd == 2))
            lie |= np.where(is_exact_zero(d) & (below == 0), bit(i, False), 0)
            lie |= np.where(is_exact_zero(d) & (above == 0), bit(i, True), 0)
            safe = Bounded(np.where(flat, 1.0, d.v), np.where(flat, 0.0, d.e))
            ta, tb = (a - o) / safe, (b - o) / safe
            pos = d.v > 0
            nears.append(Bounded(np.where(pos, ta.v, tb.v), np.where(pos, ta.e, tb.e)))
            fars.append(Bounded(np.where(pos, tb.v, ta.v), np.where(pos, tb.e, ta.e)))
            flats.append(flat)
            nbits.append(np.where(pos, bit(i, False), bit(i, True)))
            fbits.append(np.where(pos, bit(i, True), bit(i, False)))
        t_in, ib, in_sure = _pick(nears, flats, nbits, largest=True)
        t_out, ob, out_sure = _pick(fars, flats, fbits, largest=False)
        with np.errstate(invalid="ignore"):
            within = (np.abs(t_in.v) + t_in.abs_bound() < reach) & (
                np.abs(t_out.v) + t_out.abs_bound() < reach
            )
        unsure |= ~within & np.isfinite(reach)
        with np.errstate(invalid="ignore"):
            miss = outside | (t_in.lo() > t_out.hi())
            apart = t_in.hi() < t_out.lo()
        touch = ~miss & (t_in.v == t_out.v) & (t_in.e == 0) & (t_out.e == 0)
        s_in, s_out = sign3(t_in), sign3(t_out)
        if leaving is not None:
            goes_in = (s_out == 1) & (s_in != -1)
            goes_out = (s_in == -1) & (s_out != 1)
            unsure |= leaving & ~goes_in & ~goes_out
            zero = np.zeros(n)
            t_in = Bounded(
                np.where(leaving & goes_in, zero, t_in.v), np.where(leaving & goes_in, zero, t_in.e)
            )
            t_out = Bounded(
                np.where(leaving & goes_out, zero, t_out.v),
                np.where(leaving & goes_out, zero, t_out.e),
            )
            s_in, s_out = sign3(t_in), sign3(t_out)
        why = np.where(
            unsure,
            "slab",
            np.where(~(in_sure & out_sure), "face", np.where(~(apart | touch), "touch", "ahead")),
        )
        sure = ~unsure & in_sure & out_sure & (apart | touch) & (s_in != 2) & (s_out != 2)
        certain = miss | sure
        why = np.where(certain, "", why)
        out = hits(n, 2)
        meet = ~miss
        along = meet & (lie != 0)
        t = Bounded(
            np.stack(
                [np.where(meet, t_in.v, np.nan), np.where(meet & ~touch, t_out.v, np.nan)], axis=1
            ),
            np.stack([t_in.e, t_out.e], axis=1),
        )
        out.event[:, 0] = np.where(meet, np.where(touch | along, TOUCH, ENTER), -1)
        out.event[:, 1] = np.where(meet & ~touch, np.where(along, TOUCH, LEAVE), -1)
        out.part[:, 0] = np.where(touch, ib | ob, ib) | lie
        out.part[:, 1] = ob | lie
        out.line[:] = np.where(miss, MISSES, np.where(along, ALONG, MEETS))
        return BoundedHits(t, out.event, out.part, out.line, certain, why)

    def normals(self, P, part) -> BVec:
        n = bits_normals(part)  # ±1, or ±1/√2, ±1/√3 rounded once at an edge or corner
        err = np.where((n == 0) | (np.abs(n) == 1), 0.0, 2.0**-52 * np.abs(n))
        return BVec(*(Bounded(n[:, i], err[:, i]) for i in range(3)))
