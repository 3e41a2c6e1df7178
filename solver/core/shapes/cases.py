"""The capped cylinder's, the box's and the triangle's case analysis written once over an
arithmetic (pbrt-v4's quadrics over ``Interval``): rims, lying-in, corners and edges, tangents.

An arithmetic gives exact values (``num``, ``vec``), the operators, ``sqrt`` and ``sign``, which
is the exact sign or, where the arithmetic cannot decide it, raises :class:`Undecided` naming
the decision (``sign(x, None)`` gives 2 instead). Every branch below is taken on a decided
sign, so the analysis, when it finishes, takes the exact engine's branches: in
:class:`ExactArith` (sympy) it is the exact engine's case analysis again (tests check the two
agree), in :class:`~solver.core.intervals.IntervalArith` it is adaptive's interval rung. A line
lying in a surface (in a cylinder's side or a cap's plane, in a box's face, in a triangle's
plane) raises :class:`Lying`: the exact engine's stretch, not this rung's.

Each function gives (line, crossings) with the crossings in order of t as (t, part bits,
event); the bits are the float forms' (a cylinder's side 1, base 2, top 4; a box's face bits;
a triangle 0). ``left``: the bits of the part a ray starts on and is leaving; its crossing
there is at t = 0 by algebra and is left out.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import sympy as sp

from ..crossings import Event, Line
from ..exact import order_key

SIDE, BASE, TOP = 1, 2, 4


class Undecided(Exception):  # noqa: N818 - a decision, not a failure
    """A sign the arithmetic cannot decide (the message names the decision)."""


class Lying(Undecided):
    """The line lies in a surface: a stretch, which the exact engine gives."""


class ExactArith:
    """sympy: every sign decided."""

    zero = sp.Integer(0)

    def num(self, x):
        if isinstance(x, (float, sp.Float)):
            return sp.Rational(x)  # the double, exactly
        return sp.Integer(x) if isinstance(x, int) else x

    def vec(self, v) -> tuple:
        return tuple(self.num(c) for c in v)

    def sqrt(self, x):
        return sp.sqrt(x)

    def sign(self, x, why: str | None = "") -> int:
        from ..exact import sign

        return sign(sp.expand(x))

    def lean(self, x) -> int:
        """±1: the side a value is nearer (for the stable root's choice)."""
        return -1 if self.sign(x) < 0 else 1


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def sub(a, b) -> tuple:
    return tuple(x - y for x, y in zip(a, b, strict=True))


def add(a, b) -> tuple:
    return tuple(x + y for x, y in zip(a, b, strict=True))


def scale(a, k) -> tuple:
    return tuple(x * k for x in a)


def cross(a, b) -> tuple:
    return (
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    )


def _events(items: list, line: Line = Line.MEETS) -> tuple[Line, list]:
    if not items:
        return Line.MISSES, []
    events = [Event.TOUCH] if len(items) == 1 else [Event.ENTER, Event.LEAVE]
    return line, [(t, bits, e) for (t, bits), e in zip(items, events, strict=True)]


def _ordered(ar, items: list, why: str) -> list:
    """Crossings (t, bits) of distinct t in order; a convex solid has two at most."""
    if len(items) == 2 and ar.sign(items[1][0] - items[0][0], why) < 0:
        items = [items[1], items[0]]
    if len(items) > 2:
        raise Undecided(why)  # (rounding-free decisions cannot give three)
    return items


def roots(ar, a, b, c, disc) -> list:
    """The distinct roots of a t² + 2b t + c = 0 (a ≠ 0; disc = b² − ac in a stable form), in
    order: the stable pair q/a, c/q (no cancellation)."""
    sd = ar.sign(disc, "tangent")
    if sd < 0:
        return []
    if sd == 0:
        return [-b / a]
    s = b + ar.sqrt(disc) * ar.lean(b)
    if ar.sign(s, "tangent") == 0:
        raise Undecided("tangent")  # (b ≠ 0 or disc > 0 makes s ≠ 0)
    r0, r1 = -s / a, -c / s
    return [r0, r1] if ar.sign(r1 - r0, "tangent") > 0 else [r1, r0]


def cylinder(ar, cyl, o, d, left: int = 0) -> tuple[Line, list]:
    """The exact engine's :meth:`~.cylinder.Analysis.crossings`: the side's roots between the
    caps (one at a cap's level is on the rim: side and cap, one crossing), each cap's point
    strictly inside its disc; v along the axis at distance r, or the line in a cap's plane:
    :class:`Lying`."""
    A, u, r2 = ar.vec(cyl.point), ar.vec(cyl.axis), ar.num(cyl.r2)
    uu = dot(u, u)
    f = sub(o, A)
    du, fu = dot(d, u), dot(f, u)

    def perp(w, wu):
        return sub(w, scale(u, wu / uu))

    vp, fp = perp(d, du), perp(f, fu)
    a, b, c = dot(vp, vp), dot(fp, vp), dot(fp, fp) - r2
    ts: list = []
    if ar.sign(a, "parallel") != 0:
        if left & SIDE:  # c = 0: the roots are 0 (left out) and −2b/a
            ts = [] if ar.sign(b, "tangent") == 0 else [b * -2 / a]
        else:
            lp = sub(fp, scale(vp, b / a))
            ts = roots(ar, a, b, c, a * (r2 - dot(lp, lp)))
    elif not left & SIDE and ar.sign(c, "along") == 0:
        raise Lying("along")
    elif not cyl.capped and ar.sign(c, "parallel") < 0:
        raise Undecided("parallel")  # inside a tube along its axis: the exact's start
    items = []
    for t in ts:
        if not cyl.capped:
            items.append((t, SIDE))
            continue
        s = fu + t * du
        lo, hi = ar.sign(s, "rim"), ar.sign(uu - s, "rim")
        if lo >= 0 and hi >= 0:  # between the caps, or on a rim (one crossing, two parts)
            items.append((t, SIDE | (BASE if lo == 0 else 0) | (TOP if hi == 0 else 0)))
    if cyl.capped:
        if ar.sign(du, "parallel") == 0:
            if not left & (BASE | TOP) and (
                ar.sign(fu, "cap-plane") == 0 or ar.sign(uu - fu, "cap-plane") == 0
            ):
                raise Lying("cap-plane")
        else:
            for bit, level in ((BASE, ar.zero), (TOP, uu)):
                if left & bit:
                    continue  # its own cap, met at t = 0
                t = (level - fu) / du
                w = add(f, scale(d, t))
                radial = perp(w, level)
                # inside the disc; on its rim the side's root is the same crossing
                if ar.sign(r2 - dot(radial, radial), "rim") > 0:
                    items.append((t, bit))
    if left:
        return (Line.MEETS if items else Line.MISSES), items
    items = _ordered(ar, sorted(items, key=lambda x: _mid(ar, x[0])), "rim")
    return _events(items)


def _mid(ar, x) -> float:
    return float(x.mid) if hasattr(x, "mid") else float(order_key(x))


def box(ar, bx, o, d, left: int = 0) -> tuple[Line, list]:
    """The slab method as :meth:`~.box.Box.interval` decides it: a slab v does not move along
    with the start outside it misses, on a face of it lies in that face (:class:`Lying`); the
    entry is the largest near t with every face that ties it, the exit the smallest far t;
    equal, one touch with the faces of both. ``left``: the faces the ray starts on, their
    slabs' t exactly 0."""
    lo, hi = ar.vec(bx.lo), ar.vec(bx.hi)
    nears, fars = [], []
    for i in range(3):
        s = ar.sign(d[i], "parallel")
        low, high = 1 << (2 * i), 1 << (2 * i + 1)
        if s == 0:
            below, above = ar.sign(o[i] - lo[i], None), ar.sign(hi[i] - o[i], None)
            if below == -1 or above == -1:
                return Line.MISSES, []
            if 2 in (below, above):
                raise Undecided("slab")
            if below == 0 or above == 0:
                raise Lying("slab")
            continue
        ta = ar.zero if left & low else (lo[i] - o[i]) / d[i]
        tb = ar.zero if left & high else (hi[i] - o[i]) / d[i]
        nears.append((ta, low) if s > 0 else (tb, high))
        fars.append((tb, high) if s > 0 else (ta, low))
    t_in, in_bits = _extreme(ar, nears, 1)
    t_out, out_bits = _extreme(ar, fars, -1)
    gap = ar.sign(t_out - t_in, "touch")
    if gap < 0:
        return Line.MISSES, []
    items = [(t_in, in_bits | out_bits)] if gap == 0 else [(t_in, in_bits), (t_out, out_bits)]
    if left:  # the start's own crossing (t = 0 exactly) left out
        items = [x for x in items if ar.sign(x[0], None) != 0]
        return (Line.MEETS if items else Line.MISSES), items
    return _events(items)


def _extreme(ar, slabs: list, s: int):
    """The largest (s = 1) or smallest (s = −1) t, with the bits of every slab that ties it."""
    best, bits = slabs[0]
    for t, b in slabs[1:]:
        k = ar.sign(t - best, "face") * s  # two slabs' t nearly tied: which face
        if k > 0:
            best, bits = t, b
        elif k == 0:
            bits |= b
    return best, bits


def triangle(ar, tri, o, d, left: int = 0) -> tuple[Line, list]:
    """:meth:`~.triangle.Triangle.crossings`: the plane's t, then the point inside every edge
    (on one counts); parallel off the plane, or in it (:class:`Lying`)."""
    if left:
        return Line.MISSES, []  # it met the triangle at its start, t = 0, and only there
    a, b, c = ar.vec(tri.a), ar.vec(tri.b), ar.vec(tri.c)
    n = cross(sub(b, a), sub(c, a))
    nv, num = dot(n, d), dot(n, sub(a, o))
    s = ar.sign(nv, "parallel")
    if s == 0:
        if ar.sign(num, "along") != 0:
            return Line.PARALLEL, []
        raise Lying("along")
    t = num / nv
    P = add(o, scale(d, t))
    corners = (a, b, c)
    signs = [
        ar.sign(dot(n, cross(sub(corners[(i + 1) % 3], corners[i]), sub(P, corners[i]))), None)
        for i in range(3)
    ]
    if -1 in signs:
        return Line.MISSES, []
    if 2 in signs:
        raise Undecided("edge")
    return Line.MEETS, [(t, 0, Event.FRONT if s < 0 else Event.BACK)]


def box_normal(ar, shape, p, bits: int) -> tuple:
    """The outward normal at a box's crossing: the faces' unit normals summed (an edge, a
    corner), made unit by the caller."""
    return tuple(ar.num(((bits >> (2 * i + 1)) & 1) - ((bits >> (2 * i)) & 1)) for i in range(3))


def triangle_normal(ar, shape, p, bits: int) -> tuple:
    """The triangle's normal (B − A) × (C − A), made unit by the caller."""
    a, b, c = ar.vec(shape.a), ar.vec(shape.b), ar.vec(shape.c)
    return cross(sub(b, a), sub(c, a))


def cylinder_normal(ar, shape, p, bits: int) -> tuple:
    """The outward normal at a cylinder's crossing: the side's and the caps' unit normals
    summed (a rim), made unit by the caller."""
    A, u, r = ar.vec(shape.point), ar.vec(shape.axis), ar.sqrt(ar.num(shape.r2))
    uu = dot(u, u)
    w = sub(p, A)
    total = (ar.zero, ar.zero, ar.zero)
    if bits & SIDE or not bits:
        total = add(total, scale(sub(w, scale(u, dot(w, u) / uu)), 1 / r))
    cap = scale(u, 1 / ar.sqrt(uu))
    if bits & TOP:
        total = add(total, cap)
    if bits & BASE:
        total = sub(total, cap)
    return total
