"""Exact values enclosed in mpmath intervals, and the shapes the certified scene path can meet at
a precision above float64's: the rung of adaptive's ladder between float64 error bounds and the
exact engine (CGAL's filtered predicates: the cheap arithmetic first, a finer one only where
it cannot decide).

An interval holds the exact value the exact engine would compute (a decimal 0.1 is 1/10);
every operation rounds outward (``mpmath.iv``), so a sign the interval decides is the exact
engine's sign. The working precision is ``iv.prec``, set by the caller (:func:`at`).

The shape forms here answer one ray at a time: the crossings ahead of the ray's start, each
(t, part code), or the decision the intervals cannot make. They follow the bounded forms'
formulas (the cancellation-free discriminant a(r² − |l|²)); cylinders, boxes and triangles are
their case analysis of :mod:`.shapes.cases` run in :class:`IntervalArith`.
"""

from __future__ import annotations

from contextlib import contextmanager

import mpmath
import sympy as sp
from mpmath import iv

from .crossings import Event, Line
from .scalar import PRECISIONS  # noqa: F401 - the rungs' precisions, read as ci.PRECISIONS
from .shapes import cases
from .shapes.cases import add, dot, scale, sub  # noqa: F401 - the vector steps, as ci.add …


@contextmanager
def at(prec: int):
    """Intervals at ``prec`` bits inside the block."""
    old = iv.prec
    iv.prec = prec
    try:
        yield
    finally:
        iv.prec = old


def num(x) -> iv.mpf:
    """The interval enclosing an exact value (a sympy number, int or float)."""
    if isinstance(x, int):
        x = sp.Integer(x)
    elif isinstance(x, float):
        x = sp.nsimplify(x)
    if x.is_Rational:
        return iv.mpf(int(x.p)) / iv.mpf(int(x.q))
    digits = int(iv.prec * 0.302) + 20
    mid = iv.mpf(str(sp.Float(x.evalf(digits), digits)))
    return mid + iv.mpf([-1, 1]) * abs(mid) * iv.mpf(2) ** (4 - iv.prec)


def vec(v) -> tuple:
    return tuple(num(c) for c in v)


def sign(x) -> int:
    """1 or −1 where certain, 0 for an exact zero, 2 where the interval holds 0 and more."""
    if x is None:
        return 2
    if x.a > 0:
        return 1
    if x.b < 0:
        return -1
    return 0 if (x.a == 0 and x.b == 0) else 2


def sqrt(x):
    """√x of an interval whose exact value is ≥ 0 (its lower end clipped at 0)."""
    lo = x.a if x.a > 0 else iv.mpf(0)
    return iv.sqrt(iv.mpf([lo, x.b]))


def mid(x) -> float:
    """The double nearest the interval's middle (``float`` of an mpmath interval truncates:
    3 − 2⁻¹⁰⁰ would give the double below 3)."""
    with mpmath.workprec(iv.prec):
        return float(mpmath.mpf(x.mid._mpi_[0]))


def width(x) -> float:
    """A bound on the distance of the exact value from :func:`mid`, the double nearest the
    interval's middle: half the width, and that double's own rounding."""
    return (float(x.delta.b) / 2 + 2.0**-53 * abs(mid(x))) * (1 + 2.0**-40) + 2.0**-1074


def unit(a):
    return scale(a, 1 / sqrt(dot(a, a)))


#: a decision this precision cannot make (the message names it); :class:`~.shapes.cases.Lying`
#: where the line lies in a surface (the exact engine's stretch at every precision)
Unsure = cases.Undecided


class IntervalArith:
    """The arithmetic :mod:`.shapes.cases` runs in at this rung: a sign the interval decides,
    or :class:`Unsure` naming the decision (2 when ``why`` is None)."""

    zero = iv.mpf(0)
    num, vec, sqrt = staticmethod(num), staticmethod(vec), staticmethod(sqrt)

    def sign(self, x, why: str | None = "") -> int:
        s = sign(x)
        if s == 2 and why is not None:
            raise Unsure(why)
        return s

    def lean(self, x) -> int:
        return 1 if x.mid >= 0 else -1


ARITH = IntervalArith()


# --- the shapes -------------------------------------------------------------------------------


def _two_roots(a, b, c, disc, leaving: bool) -> list:
    """The crossings of a t² + 2b t + c = 0 (disc = b² − ac, in a stable form) with t ≠ 0 when
    the ray starts on the surface (the roots are then 0 and −2b/a)."""
    if leaving:
        sb = sign(b)
        if sb == 2:
            raise Unsure("side")
        return [b * -2 / a] if sb == -1 else []
    sd = sign(disc)
    if sd == 2:
        raise Unsure("tangent")
    if sd == -1:
        return []
    if sd == 0:
        return [-b / a]
    s = b + sqrt(disc) * (1 if b.mid >= 0 else -1)
    if sign(s) == 2:
        raise Unsure("tangent")
    r0, r1 = -s / a, -c / s
    r0, r1 = (r0, r1) if r0.mid <= r1.mid else (r1, r0)
    if not r0.b < r1.a:
        raise Unsure("tangent")
    return [r0, r1]


class SphereIntervals:
    def __init__(self, sphere):
        self.c, self.r2 = vec(sphere.centre), num(sphere.r2)
        self.r = sqrt(self.r2)

    def hits(self, o, d, leaving: bool, part: int) -> list:
        f = sub(o, self.c)
        a, b, c = dot(d, d), dot(f, d), dot(f, f) - self.r2
        lp = sub(f, scale(d, b / a))
        return [(t, 0) for t in _two_roots(a, b, c, a * (self.r2 - dot(lp, lp)), leaving)]

    def normal(self, p, part: int):
        return scale(sub(p, self.c), 1 / self.r)

    def line(self, o, d) -> tuple[Line, list]:
        roots = self.hits(o, d, False, 0)
        events = [Event.TOUCH] if len(roots) == 1 else [Event.ENTER, Event.LEAVE]
        items = [(t, code, e) for (t, code), e in zip(roots, events, strict=False)]
        return (Line.MEETS if items else Line.MISSES), items


class CaseIntervals:
    """A cylinder (capped or not), a box or a triangle: its case analysis of
    :mod:`.shapes.cases` in intervals, so a case it decides is the exact engine's."""

    def __init__(self, shape, run, normal) -> None:
        self.shape, self.run, self._normal = shape, run, normal

    def hits(self, o, d, leaving: bool, part: int) -> list:
        """(t, part bits) of the line's crossings (the part it leaves at t = 0 left out)."""
        try:
            _, items = self.run(ARITH, self.shape, o, d, part if leaving else 0)
        except cases.Lying as err:
            if not self.shape.solid:  # a triangle met edge-on is not seen, as in exact
                return []
            raise Unsure(str(err)) from None
        return [(t, bits) for t, bits, *_ in items]

    def line(self, o, d) -> tuple[Line, list]:
        """(line, [(t, part bits, event)]) as the exact engine has them."""
        return self.run(ARITH, self.shape, o, d, 0)

    def normal(self, p, part: int):
        return unit(self._normal(ARITH, self.shape, p, part))


class PlaneIntervals:
    def __init__(self, plane):
        self.n, self.k = vec(plane.normal), num(plane.offset)
        self.unit = unit(self.n)

    def hits(self, o, d, leaving: bool, part: int) -> list:
        if leaving:  # a plane is met once: at the start, t = 0, which is not ahead
            return []
        nd = dot(self.n, d)
        s = sign(nd)
        if s == 2:
            raise Unsure("parallel")
        return [] if s == 0 else [((self.k - dot(self.n, o)) / nd, 0)]

    def normal(self, p, part: int):
        return self.unit

    def line(self, o, d) -> tuple[Line, list]:
        """:meth:`~.shapes.plane.Plane.crossings`: parallel off the plane, in it (a
        :class:`~.shapes.cases.Lying`), else from the front (n·v < 0) or from behind."""
        nd, k = dot(self.n, d), self.k - dot(self.n, o)
        s = ARITH.sign(nd, "parallel")
        if s == 0:
            if ARITH.sign(k, "parallel") == 0:
                raise cases.Lying("lies-in")
            return Line.PARALLEL, []
        return Line.MEETS, [(k / nd, 0, Event.FRONT if s < 0 else Event.BACK)]


def form(shape):
    """The shape's interval form (its ``intervals()``), or None where this rung has none."""
    make = getattr(shape, "intervals", None)
    return make() if make is not None else None
