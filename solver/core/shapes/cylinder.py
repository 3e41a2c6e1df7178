"""The cylinder about an axis, infinite or capped: its crossings, normal and working.

The axis passes through A with direction u. A point P is on the side when its distance from
the axis is r: with w = P − A and w⊥ = w − (w·u/u·u)u, ‖w⊥‖² = r². Along the ray
P0 + t·v that is the quadratic ‖v⊥‖²t² + 2(w⊥·v⊥)t + ‖w⊥‖² − r² = 0, the sphere's equation with
the component along the axis taken away (the notes' remark: the normal points away from the
axis). A capped cylinder runs from A to A + u, closed by two discs. Parts: 'side', 'base',
'top'; a point on a cap's rim is on both, and its normal is the two normals summed, made unit
(the rim is taken as rounded), as a box's edge is.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import sympy as sp

from ...errors import GeometryError
from ...record import frozen
from ..crossings import Crossing, Crossings, Event, Line, Start, crossing, lying
from ..entities import Ray
from ..exact import compare, discriminant, sign, simplest, simplest_vec, unit_vec
from ..labels import Label
from ..raylines import point_at
from ..vector import Vec3, exact
from ..working import Listing, Sym, eq

A, U, V, W = (Sym(s, vector=True) for s in ("A", "u", "v", "w"))
V_PERP = Label("v_perp", "v⊥", r"\vec{v}_\perp")
W_PERP = Label("w_perp", "w⊥", r"\vec{w}_\perp")

if TYPE_CHECKING:
    from ..outline import Outline
    from .cylinder_floats import CylinderBounded, CylinderFloats


@frozen
class Cylinder:
    """Radius² ``r2`` about the axis through ``point`` along ``axis``.

    ``capped`` closes it: the side runs from ``point`` to ``point + axis``, with a disc at each
    end; otherwise it is infinite both ways.
    """

    point: Vec3
    axis: Vec3
    r2: sp.Expr
    capped: bool = False
    kind = "cylinder"
    solid = True
    PARTS = ("side", "base", "top")  # the float forms' part bits 1, 2, 4

    def __post_init__(self) -> None:
        object.__setattr__(self, "point", Vec3.of(self.point))
        object.__setattr__(self, "axis", Vec3.of(self.axis))
        object.__setattr__(self, "r2", exact(self.r2))
        if self.axis.is_zero():
            raise GeometryError("the cylinder's axis is the zero vector: it has no direction")
        if sign(self.r2) <= 0:
            raise GeometryError(f"the cylinder's r² must be positive, but it is {self.r2}")

    def along(self, point: Vec3) -> sp.Expr:
        """(P − A)·u: 0 on the base disc, u·u on the top one."""
        return simplest((point - self.point).dot(self.axis))

    def radial(self, point: Vec3) -> Vec3:
        """P − A less its component along the axis: the outward normal on the side, length r."""
        w = point - self.point
        k = w.dot(self.axis) / self.axis.norm2()
        return simplest_vec(w - self.axis * k)

    def surface_equations(self, point: Vec3) -> tuple[sp.Expr, ...]:
        """The equations (left minus right) of the surfaces it lies on, at ``point``: the side's
        ‖(P − A)⊥‖² − r² (x² + y² − 4 for the z-axis and r = 2) and, capped, its caps' planes."""
        side = self.radial(point).norm2() - self.r2
        along = (point - self.point).dot(self.axis)
        return (side, along, along - self.axis.norm2()) if self.capped else (side,)

    def math(self):
        items = [eq(A, self.point), eq(U, self.axis), eq(sp.Symbol("r") ** 2, self.r2)]
        if self.capped:
            items.append(Sym("capped"))
        return Listing(tuple(items))

    # --- exact -------------------------------------------------------------------------

    def analyse(self, ray: Ray) -> Analysis:
        """Every candidate crossing (the side's roots, each cap's plane) with its test."""
        u, v = self.axis, ray.direction
        f = simplest_vec(ray.origin - self.point)
        vp, fp = _perp(v, u), _perp(f, u)
        a, b, c = simplest(vp.norm2()), simplest(2 * fp.dot(vp)), simplest(fp.norm2() - self.r2)
        out = Analysis(f, vp, fp, a, b, c)
        if sign(a) != 0:
            out.disc = discriminant(a, b, c)
            if sign(out.disc) >= 0:
                root = sp.sqrt(out.disc)
                ts = {simplest((-b - root) / (2 * a)), simplest((-b + root) / (2 * a))}
                top = simplest(u.norm2())
                for t in sorted(ts, key=lambda t: t.evalf(60)):
                    point = point_at(ray, t)
                    s = self.along(point)
                    inside = not self.capped or (compare(s, 0) >= 0 and compare(top, s) >= 0)
                    out.side.append((t, point, s, inside))
        if self.capped:
            out.nv = simplest(v.dot(u))
            if sign(out.nv) != 0:
                base = self.along(ray.origin)
                for name, level in (("base", sp.Integer(0)), ("top", simplest(u.norm2()))):
                    t = simplest((level - base) / out.nv)
                    point = point_at(ray, t)
                    dist2 = simplest(self.radial(point).norm2())
                    out.caps.append((name, t, point, dist2, compare(dist2, self.r2) <= 0))
        return out

    def crossings(self, ray: Ray) -> Crossings:
        return self.analyse(ray).crossings(self)

    def parts_at(self, point: Vec3) -> tuple[str, ...]:
        """The parts the point lies on: 'side', and a cap ('base' or 'top') at its rim."""
        out = []
        if compare(self.radial(point).norm2(), self.r2) == 0:
            out.append("side")
        if self.capped:
            s = self.along(point)
            if sign(s) == 0:
                out.append("base")
            elif compare(s, self.axis.norm2()) == 0:
                out.append("top")
        return tuple(out)

    def normal_at(self, point: Vec3, part: tuple = ()) -> Vec3:
        """The outward unit normal: the side's radial direction, a cap's ±u; at a rim the two
        summed and made unit."""
        parts = part or self.parts_at(point) or ("side",)
        length = sp.sqrt(self.axis.norm2())
        normals = {
            "side": lambda: simplest_vec(self.radial(point) / sp.sqrt(self.r2)),
            "base": lambda: simplest_vec(-self.axis / length),
            "top": lambda: simplest_vec(self.axis / length),
        }
        total = Vec3(0, 0, 0)
        for p in parts:
            total = total + normals[p]()
        return total if len(parts) == 1 else unit_vec(total)

    def raw_normal_at(self, point: Vec3, part: tuple = ()) -> Vec3:
        """The normal before it is made a unit vector: on the side the radial vector (P less
        its foot on the axis), on a cap ±u; at a rim the unit normal itself."""
        parts = part or self.parts_at(point) or ("side",)
        if len(parts) != 1:
            return self.normal_at(point, part)
        return {"side": self.radial(point), "base": -self.axis, "top": self.axis}[parts[0]]

    def result(self, ray: Ray, found: Crossings | None = None) -> CylinderResult:
        if found is None:
            an = self.analyse(ray)
            return CylinderResult(an.crossings(self), parallel=an.disc is None)
        return CylinderResult(found)

    def part_of(self, bits: int) -> tuple[str, ...]:
        return tuple(p for i, p in enumerate(self.PARTS) if bits >> i & 1)

    def part_code(self, part: tuple[str, ...]) -> int:
        return sum(1 << self.PARTS.index(p) for p in part)

    # --- float64 and bounded ------------------------------------------------------------

    def extent(self) -> tuple[tuple[Vec3, ...], sp.Expr] | None:
        """Points and a radius whose balls' hull covers the shape: a capped cylinder's two
        axis ends and r; an infinite one has none (None)."""
        if not self.capped:
            return None
        return (self.point, self.point + self.axis), sp.sqrt(self.r2)

    def floats(self) -> CylinderFloats:
        from .cylinder_floats import CylinderFloats

        return CylinderFloats(self)

    def bounded(self) -> CylinderBounded:
        from .cylinder_floats import CylinderBounded

        return CylinderBounded(self)

    def intervals(self):
        """The shape in mpmath intervals at the precision in force (adaptive's middle rungs):
        its case analysis of :mod:`.cases` run in intervals."""
        from ..intervals import CaseIntervals
        from . import cases

        return CaseIntervals(self, cases.cylinder, cases.cylinder_normal)

    def outline(self, ray: Ray, found: Crossings) -> Outline:
        """A wireframe of the side and the rims of the caps; an infinite cylinder drawn along
        the stretch of its axis beside the ray's start and crossings."""
        import numpy as np

        from .. import outline as o

        a, u, r = o.floats(self.point), o.floats(self.axis), o.number(sp.sqrt(self.r2))
        p0, _ = o.ray_floats(ray)
        if self.capped:
            s = np.linspace(0.0, 1.0, 5)
        else:  # the axis's parameter at the start and each crossing, and a radius either side
            points = [p0, *(o.floats(c.point) for c in found)]
            at = [float(np.dot(p - a, u) / np.dot(u, u)) for p in points]
            margin = 2 * r / float(np.linalg.norm(u))
            s = np.linspace(min(at) - margin, max(at) + margin, 5)
        rims = [o.ring(a + k * u, u, r, 25) for k in s]
        wire = tuple(np.array([rim[:, i] for rim in rims]) for i in range(3))
        ends = (rims[0], rims[-1]) if self.capped else ()
        centre = a + u * (s[0] + s[-1]) / 2
        first = found.first_hit or (found.items[0] if found.items else None)
        facing = None
        if first is not None:
            facing = o.unit(o.floats(self.normal_at(first.point, first.part)))
        return o.Outline(
            centre,
            r,
            o.reach(ray, o.crossing_ts(found), centre, 2.0, 1.15, 2 * r),
            edges=ends,
            wires=(wire,),  # type: ignore[arg-type]
            see=(*rims[0], *rims[-1]),
            facing=facing,
        )


@dataclass
class Analysis:
    """The cylinder against one line: the quadratic of the side, its roots kept or not, and
    each cap's crossing kept or not (decided once; the crossings and the working read it)."""

    f: Vec3
    vp: Vec3
    fp: Vec3
    a: sp.Expr
    b: sp.Expr
    c: sp.Expr
    disc: sp.Expr | None = None
    nv: sp.Expr | None = None
    side: list = field(default_factory=list)  # (t, P, (P − A)·u, between the caps)
    caps: list = field(default_factory=list)  # (part, t, P, distance² from the axis, on it)

    def crossings(self, cyl: Cylinder) -> Crossings:
        found: dict = {}
        for t, point, _, inside in self.side:
            if inside:
                found.setdefault(t, (point, []))[1].append("side")
        for name, t, point, _, on in self.caps:
            if on:
                found.setdefault(t, (point, []))[1].append(name)
        ts = sorted(found, key=lambda t: t.evalf(60))
        start = (
            Start.INSIDE if sign(self.c) < 0 else Start.ON if sign(self.c) == 0 else Start.OUTSIDE
        )
        if cyl.capped and start is not Start.OUTSIDE:
            s = cyl.along(cyl.point + self.f)
            top = cyl.axis.norm2()
            edge = sign(s) == 0 or compare(s, top) == 0
            outside = sign(s) < 0 or compare(s, top) > 0
            start = Start.OUTSIDE if outside else Start.ON if edge else start
        if self.disc is None and sign(self.c) == 0:  # parallel to the axis, on the side
            return self._on_side(ts, found)
        cap = self.in_cap_plane(cyl)
        if cap is not None:  # the line lies in a cap's plane: across the disc, rim to rim
            return self._across_cap(ts, found, cap)
        if not ts:
            return Crossings("cylinder", Line.MISSES, start=start)
        events = [Event.TOUCH] if len(ts) == 1 else [Event.ENTER, Event.LEAVE]
        items = tuple(
            crossing(t, found[t][0], e, tuple(found[t][1])) for t, e in zip(ts, events, strict=True)
        )
        return Crossings("cylinder", Line.MEETS, items, start)

    def in_cap_plane(self, cyl: Cylinder) -> str | None:
        """'base' or 'top' when the line lies in that cap's plane (v·u = 0, P0 in the plane)."""
        if not cyl.capped or self.nv is None or sign(self.nv) != 0:
            return None
        s = cyl.along(cyl.point + self.f)
        return "base" if sign(s) == 0 else "top" if compare(s, cyl.axis.norm2()) == 0 else None

    def _across_cap(self, ts: list, found: dict, cap: str) -> Crossings:
        """A line in a cap's plane meets the cylinder where it is on the disc: from the rim
        where the side's first root is to the rim where its second is (one point if it only
        touches the rim), running across the cap between them."""
        if not ts:
            return Crossings("cylinder", Line.MISSES, start=Start.OUTSIDE)
        stretch = lying("cylinder", tuple((t, found[t][0], ("side", cap)) for t in (ts[0], ts[-1])))
        if ts[0] == ts[-1]:  # it only touches the rim: one point, met as a touch
            return replace(stretch, line=Line.MEETS, items=stretch.items[:1], along=None)
        return stretch

    def _on_side(self, ts: list, found: dict) -> Crossings:
        """A line parallel to the axis at distance r lies in the side: along all of it (an
        infinite tube), or from one cap's rim to the other's (a capped one)."""
        if not ts:  # infinite: every t
            return Crossings("cylinder", Line.ALONG, (), Start.ON, (-sp.oo, sp.oo))
        return lying(
            "cylinder", tuple((t, found[t][0], ("side", *found[t][1])) for t in (ts[0], ts[-1]))
        )


@frozen
class CylinderResult:
    """``status`` is the line's: 'hit', 'miss', 'parallel' (v along the axis, off the side: an
    infinite tube never meets the line) or 'along' (v along the axis at distance r: the line
    lies in the side); ``hits`` every crossing, in order of t."""

    crossings: Crossings
    parallel: bool = False

    @property
    def status(self) -> str:
        if self.crossings.line is Line.ALONG:
            return "along"
        return "hit" if self.crossings.items else "parallel" if self.parallel else "miss"

    @property
    def hits(self) -> tuple[Crossing, ...]:
        return self.crossings.items

    @property
    def first_hit(self) -> Crossing | None:
        return self.crossings.first_hit


def _perp(vec: Vec3, axis: Vec3) -> Vec3:
    k = vec.dot(axis) / axis.norm2()
    return simplest_vec(vec - axis * k)
