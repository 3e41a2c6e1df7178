"""The sphere, as in §1.3 of the notes: everything about its crossings and normal.

Along P0 + t·v, with f = P0 − C, the sphere |P − C|² = r² is met where
‖v‖²t² + 2(f·v)t + ‖f‖² − r² = 0: two roots (the line goes in and out), one (it touches), or
none. The sign of ‖f‖² − r² says where the ray starts (inside, on, outside). The normal at a
point is (P − C)/r, pointing away from the centre (the notes' remark).
"""

from __future__ import annotations

from dataclasses import replace
from functools import cached_property
from typing import TYPE_CHECKING

import sympy as sp

from ...errors import GeometryError
from ...record import frozen
from ..crossings import Crossings, Event, Line, Start, crossing
from ..entities import Ray, real, vector
from ..exact import (
    discriminant,
    rational_gcd,
    sign,
    simplest,
    simplest_vec,
    sqrt_rational,
    surd,
)
from ..raylines import point_at
from ..results import SphereResult
from ..scalar import one_surd
from ..vector import Scalar, Vec3
from ..working import Squared, Terms, eq

if TYPE_CHECKING:
    from ..outline import Outline
    from .sphere_floats import SphereBounded, SphereFloats

XYZ = sp.symbols("x y z")


@frozen
class Sphere:
    """(x − a)² + (y − b)² + (z − c)² = r²: ``centre`` (a, b, c) and ``r2`` = r² > 0."""

    centre: Vec3
    r2: Scalar
    kind = "sphere"
    solid = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "centre", vector(self.centre, "the sphere's centre"))
        r2 = real(self.r2, "the sphere's r²")
        if sign(r2) <= 0:
            raise GeometryError(
                f"the sphere's r² must be positive, but it is {r2}: there is no sphere with r² ≤ 0"
            )
        object.__setattr__(self, "r2", r2)

    @cached_property
    def radius(self) -> Scalar:
        """r = √r², taken when first asked for (the root of a large r² factors it)."""
        return sp.sqrt(self.r2)

    @classmethod
    def with_radius(cls, centre: Vec3, radius: object) -> Sphere:
        r = real(radius, "the sphere's radius")
        if sign(r) <= 0:
            raise GeometryError(f"the sphere's radius must be positive, but it is {r}")
        return cls(centre, r**2)

    def value_at(self, point: Vec3) -> Scalar:
        """|P − C|² − r²: zero on the sphere, negative inside."""
        return (point - self.centre).norm2() - self.r2

    def at_origin(self) -> bool:
        return self.centre.is_zero()

    def math(self):
        """x² + y² + z² = 16, or (x − 1)² + (y + 2)² + z² = 9."""
        if self.at_origin():
            return eq(XYZ[0] ** 2 + XYZ[1] ** 2 + XYZ[2] ** 2, self.r2)
        items = tuple(
            s**2 if c == 0 else Squared(Terms((s, -c)))
            for s, c in zip(XYZ, self.centre, strict=True)
        )
        return eq(Terms(items), self.r2)

    # --- exact -------------------------------------------------------------------------

    def crossings(self, ray: Ray, q: Quadratic | None = None) -> Crossings:
        """Every root of the quadratic, in order: enter and leave, or one touch, or none
        (``q``: the ray's quadratic, if the caller has it already)."""
        q = Quadratic.of(ray, self) if q is None else q
        c = q.c
        start = Start.INSIDE if sign(c) < 0 else Start.ON if sign(c) == 0 else Start.OUTSIDE
        ts = q.roots()
        if not ts:
            return Crossings("sphere", Line.MISSES, start=start)
        events = (Event.TOUCH,) if len(ts) == 1 else (Event.ENTER, Event.LEAVE)
        items = tuple(crossing(t, point_at(ray, t), e) for t, e in zip(ts, events, strict=True))
        return Crossings("sphere", Line.MEETS, items, start)

    def normal_at(self, point: Vec3, part: tuple = ()) -> Vec3:
        """The outward unit normal (P − C)/r."""
        return simplest_vec((point - self.centre) / self.radius)

    def result(self, ray: Ray, found: Crossings | None = None) -> SphereResult:
        return SphereResult(self.crossings(ray) if found is None else found)

    # --- float64 and bounded ------------------------------------------------------------

    def extent(self) -> tuple[tuple[Vec3, ...], Scalar]:
        """Points and a radius whose balls cover the shape (a scene's bounding volumes): C, r."""
        return (self.centre,), self.radius

    def floats(self, dtype=None) -> SphereFloats:
        """The shape in float64 (or the ``dtype`` asked for: the bench's float32 study)."""
        import numpy as np

        from .sphere_floats import SphereFloats

        return SphereFloats(self, dtype or np.float64)

    def bounded(self) -> SphereBounded:
        from .sphere_floats import SphereBounded

        return SphereBounded(self)

    def intervals(self):
        """The shape in mpmath intervals at the precision in force (adaptive's middle rungs)."""
        from ..intervals import SphereIntervals

        return SphereIntervals(self)

    def outline(self, ray: Ray | None = None, found: Crossings | None = None) -> Outline:
        """A wireframe of meridians and parallels; the eye over the first point met. Without
        a ray (a normal at a point), the wireframe alone."""
        import numpy as np

        from .. import outline as o

        c, r = o.floats(self.centre), o.number(self.radius)
        uu, vv = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
        wire = (
            c[0] + r * np.cos(uu) * np.sin(vv),
            c[1] + r * np.sin(uu) * np.sin(vv),
            c[2] + r * np.cos(vv),
        )
        out = o.Outline(c, r, wires=(wire,), see=(c - r, c + r))
        if ray is None or found is None:
            return out
        first = found.first_hit or (found.items[0] if found.items else None)
        return replace(
            out,
            reach=o.reach(ray, o.crossing_ts(found), c, 2.0, 1.15, 2 * r),
            facing=None if first is None else o.unit(o.floats(first.point) - c),
        )


@frozen
class Quadratic:
    """a t² + b t + c = 0 along the ray (a = ‖v‖², b = 2 f·v, c = ‖f‖² − r², f = P0 − C),
    and the same divided by the content of its rational coefficients (as the notes divide
    14t² − 124t + 272 = 0 by 2), from which the roots are taken."""

    a: sp.Expr
    b: sp.Expr
    c: sp.Expr
    content: sp.Expr = sp.Integer(1)

    @classmethod
    def of(cls, ray: Ray, sphere: Sphere) -> Quadratic:
        f, v = ray.origin - sphere.centre, ray.direction
        a, b, c = simplest(v.norm2()), simplest(2 * f.dot(v)), simplest(f.norm2() - sphere.r2)
        rational = all(x.is_Rational for x in (a, b, c))
        content = rational_gcd([a, b, c]) if rational else sp.Integer(1)  # sp.gcd_list's
        return cls(a, b, c, sp.Integer(1) if content == 0 else content)

    @cached_property
    def reduced(self) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
        k = self.content
        return self.a / k, self.b / k, self.c / k

    @cached_property
    def disc(self) -> sp.Expr:
        return discriminant(*self.reduced)

    def roots(self) -> tuple[sp.Expr, ...]:
        """The real roots in increasing order: two, one (a double root) or none."""
        a, b, _ = self.reduced
        disc = self.disc
        s = sign(disc)
        if s < 0:
            return ()
        if s == 0:
            return (simplest(-b / (2 * a)),)
        if a.is_Rational and b.is_Rational and disc.is_Rational:
            less, more = _rational_roots(a, b, disc)
        else:
            root = sp.sqrt(disc)
            less, more = simplest((-b - root) / (2 * a)), simplest((-b + root) / (2 * a))
        return (less, more) if sign(a) > 0 else (more, less)  # √disc > 0


def _rational_roots(a: sp.Rational, b: sp.Rational, disc: sp.Rational) -> tuple[sp.Expr, sp.Expr]:
    """(−b ∓ √disc)/2a of rational a, b and disc > 0, in rationals: −b/2a ∓ (k/2a)·√m where
    √disc = k·√m (the values sympy's arithmetic and ``simplest`` give)."""
    found = one_surd(sqrt_rational(disc))
    if found is None:  # sympy's own √ left a form of another shape
        root = sp.sqrt(disc)
        return simplest((-b - root) / (2 * a)), simplest((-b + root) / (2 * a))
    k, s, m = found  # √disc = k + s·√m: k = 0 or s = 0
    r = -b / (2 * a)
    if m == 1:
        return simplest(r - k / (2 * a)), simplest(r + k / (2 * a))
    s = s / (2 * a)
    return surd(r, -s, m), surd(r, s, m)
