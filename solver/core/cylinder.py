"""Ray against a cylinder about an axis, infinite or capped, exactly.

The axis passes through A with direction u. A point P is on the side when its distance from
the axis is r: with w = P − A and w⊥ = w − (w·u/u·u)u, ‖w⊥‖² = r². Along the ray
P0 + t·v that is the quadratic ‖v⊥‖²t² + 2(w⊥·v⊥)t + ‖w⊥‖² − r² = 0, the sphere's equation with
the component along the axis taken away (the notes' remark: the normal points away from the
axis). A capped cylinder runs from A to A + u, closed by two discs.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..errors import GeometryError
from .derivation import Working
from .entities import Ray
from .exact import T, compare, sign, simplest, simplest_vec
from .raylines import P, point_at
from .refract import Label
from .results import Solution
from .vector import Vec3, exact
from .working import Applied, Dot, Norm, Over, PlusMinus, Relation, Scaled, Sym, Terms, eq

A, U, V, W = (Sym(s, vector=True) for s in ("A", "u", "v", "w"))
V_PERP = Label("v_perp", "v⊥", r"\vec{v}_\perp")
W_PERP = Label("w_perp", "w⊥", r"\vec{w}_\perp")


@dataclass(frozen=True)
class Cylinder:
    """Radius² ``r2`` about the axis through ``point`` along ``axis``.

    ``capped`` closes it: the side runs from ``point`` to ``point + axis``, with a disc at each
    end; otherwise it is infinite both ways.
    """

    point: Vec3
    axis: Vec3
    r2: sp.Expr
    capped: bool = False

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

    def normal_at(self, point: Vec3) -> Vec3:
        """The outward unit normal at a point of the surface (a cap's, on a cap)."""
        if self.capped:
            s = self.along(point)
            length = sp.sqrt(self.axis.norm2())
            if sign(s) == 0:
                return simplest_vec(-self.axis / length)
            if compare(s, self.axis.norm2()) == 0:
                return simplest_vec(self.axis / length)
        return simplest_vec(self.radial(point) / sp.sqrt(self.r2))


@dataclass(frozen=True)
class CylinderHit:
    """Where the line meets the surface, and which part: 'side', 'base' or 'top'."""

    t: sp.Expr
    point: Vec3
    part: str

    @property
    def ahead(self) -> bool:
        return sign(self.t) >= 0


@dataclass(frozen=True)
class CylinderResult:
    """``status`` is 'hit', 'miss' or 'parallel' (v along the axis: an infinite tube never meets
    the line, or contains it); ``hits`` sorted by t, over all real t."""

    status: str
    hits: tuple[CylinderHit, ...] = ()

    @property
    def first_hit(self) -> CylinderHit | None:
        return next((h for h in self.hits if h.ahead), None)


def _perp(vec: Vec3, axis: Vec3) -> Vec3:
    k = vec.dot(axis) / axis.norm2()
    return simplest_vec(vec - axis * k)


def solve_cylinder(ray: Ray, cyl: Cylinder) -> Solution:
    """Every point where the line meets the cylinder (side and caps), sorted by t."""
    w = Working("cylinder", ray=ray, cylinder=cyl)
    u, v = cyl.axis, ray.direction
    f = simplest_vec(ray.origin - cyl.point)
    w.step(
        "cylinder-axis",
        eq(A, cyl.point),
        eq(U, u),
        eq(W, Terms((Sym("P0", True), Scaled(-1, A))), f),
    )
    vp, fp = _perp(v, u), _perp(f, u)
    w.step(
        "cylinder-perp",
        eq(V_PERP, Terms((V, Scaled(-1, Scaled(Over(Dot(V, U), Dot(U, U)), U)))), vp),
        eq(W_PERP, Terms((W, Scaled(-1, Scaled(Over(Dot(W, U), Dot(U, U)), U)))), fp),
    )
    a, b, c = simplest(vp.norm2()), simplest(2 * fp.dot(vp)), simplest(fp.norm2() - cyl.r2)
    w.step(
        "cylinder-quadratic",
        eq(
            Terms(
                (
                    Scaled(Norm(V_PERP, True), T**2),
                    Scaled(Scaled(2, Dot(W_PERP, V_PERP)), T),
                    Norm(W_PERP, True),
                    -(sp.Symbol("r") ** 2),
                )
            ),
            0,
        ),
        eq(a * T**2 + b * T + c, 0),
    )
    side: list[CylinderHit] = []
    if sign(a) == 0:
        w.step(
            "cylinder-parallel-inside" if sign(c) <= 0 else "cylinder-parallel-outside",
            eq(Norm(V_PERP, True), 0),
            v_perp=V_PERP,
        )
    else:
        disc = simplest(b**2 - 4 * a * c)
        where = sign(disc)
        w.step(
            {1: "cylinder-disc-two", 0: "cylinder-disc-tangent", -1: "cylinder-disc-miss"}[where],
            eq(sp.Symbol("b") ** 2 - 4 * sp.Symbol("a") * sp.Symbol("c"), disc),
        )
        if where >= 0:
            root = sp.sqrt(disc)
            ts = sorted(
                {simplest((-b - root) / (2 * a)), simplest((-b + root) / (2 * a))},
                key=lambda t: t.evalf(60),
            )
            w.step(
                "cylinder-roots", eq(T, Over(PlusMinus(-b, root), 2 * a)), *(eq(T, t) for t in ts)
            )
            side = [CylinderHit(t, point_at(ray, t), "side") for t in ts]
    hits = _side_within_caps(w, ray, cyl, side) + (_caps(w, ray, cyl) if cyl.capped else [])
    hits.sort(key=lambda h: h.t.evalf(60))
    if not hits:
        status = "parallel" if sign(a) == 0 else "miss"
        w.step("cylinder-miss")
    else:
        status = "hit"
        w.step("cylinder-hits", *(eq(Applied(P, h.t), h.point) for h in hits))
    return Solution(
        "cylinder", {"ray": ray, "cylinder": cyl}, CylinderResult(status, tuple(hits)), w.done()
    )


def _side_within_caps(w: Working, ray: Ray, cyl: Cylinder, side: list[CylinderHit]) -> list:
    if not cyl.capped:
        return side
    kept = []
    top = simplest(cyl.axis.norm2())
    for h in side:
        s = cyl.along(h.point)
        inside = compare(s, 0) >= 0 and compare(top, s) >= 0
        w.step(
            "cylinder-side-between" if inside else "cylinder-side-beyond",
            eq(Dot(Terms((Sym("P", True), Scaled(-1, A))), U), s),
            *([Relation(0, "≤", Relation(s, "≤", top))] if inside else []),
            t=h.t,
            top=top,
        )
        if inside:
            kept.append(h)
    return kept


def _caps(w: Working, ray: Ray, cyl: Cylinder) -> list[CylinderHit]:
    """Each disc: the plane (P − A)·u = 0 or u·u, then the distance from the axis ≤ r."""
    u = cyl.axis
    nv = simplest(ray.direction.dot(u))
    if sign(nv) == 0:
        w.step("cylinder-caps-parallel")
        return []
    out = []
    base = cyl.along(ray.origin)
    for part, level in (("base", sp.Integer(0)), ("top", simplest(u.norm2()))):
        t = simplest((level - base) / nv)
        point = point_at(ray, t)
        dist2 = simplest(cyl.radial(point).norm2())
        on = compare(dist2, cyl.r2) <= 0
        w.step(
            "cylinder-cap-on" if on else "cylinder-cap-off",
            eq(T, t),
            eq(Applied(P, t), point),
            Relation(dist2, "≤" if on else ">", cyl.r2),
            part=Sym(part),
        )
        if on:
            out.append(CylinderHit(t, point, part))
    return out
