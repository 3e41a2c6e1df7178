"""Ray against a triangle, exactly: the plane of the triangle, then the inside test.

The plane through A, B, C has normal n = (B − A) × (C − A). The line meets it at
t = n·(A − P0)/(n·v) (when n·v ≠ 0), and the point P is inside the triangle when it is on the
inner side of every edge: n·((B − A) × (P − A)) ≥ 0, n·((C − B) × (P − B)) ≥ 0 and
n·((A − C) × (P − C)) ≥ 0 (a zero is on the edge, which counts as a hit).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import sympy as sp

from ...errors import GeometryError
from ...record import frozen
from ..crossings import Crossing, Crossings, Event, Line, crossing, lying
from ..derivation import Working
from ..entities import Ray
from ..exact import T, compare, sign, simplest, simplest_vec, unit_vec
from ..fate import fate_step
from ..raylines import P, point_at
from ..results import Solution
from ..vector import Vec3
from ..working import Applied, Dot, Listing, Over, Relation, Scaled, Sym, Terms, eq

if TYPE_CHECKING:
    from ..outline import Outline

N, V, P0 = Sym("n", vector=True), Sym("v", vector=True), Sym("P0", vector=True)
_NAMES = ("A", "B", "C")


def corner_normal(a: Vec3, b: Vec3, c: Vec3) -> Vec3:
    """n = (B − A) × (C − A), the normal of the plane through A, B and C whose front is the
    side they go anticlockwise round (the zero vector when they are on one line)."""
    return (b - a).cross(c - a)


@frozen
class Triangle:
    """The triangle with corners ``a``, ``b``, ``c``; its front is the side n = (B − A) × (C − A)
    points to (corners anticlockwise seen from the front)."""

    a: Vec3
    b: Vec3
    c: Vec3
    kind = "triangle"
    solid = False

    def __post_init__(self) -> None:
        for name in ("a", "b", "c"):
            object.__setattr__(self, name, Vec3.of(getattr(self, name)))
        if self.normal.is_zero():
            raise GeometryError(
                "the triangle's corners are on one line (or repeated): it has no area"
            )

    @property
    def normal(self) -> Vec3:
        return simplest_vec(corner_normal(self.a, self.b, self.c))

    @property
    def corners(self) -> tuple[Vec3, Vec3, Vec3]:
        return (self.a, self.b, self.c)

    def math(self):
        return Listing(self.corners)

    def surface_equations(self, point: Vec3) -> tuple[sp.Expr, ...]:
        """The equation (left minus right) of its plane at ``point``: n·(P − A)."""
        return (self.normal.dot(point - self.a),)

    def edges(self, point: Vec3) -> list[tuple[int, sp.Expr]]:
        """n·((end − start) × (P − start)) for the edges AB, BC, CA: all ≥ 0 inside."""
        n = self.normal
        out = []
        for i in range(3):
            start, end = self.corners[i], self.corners[(i + 1) % 3]
            value = simplest(n.dot((end - start).cross(point - start)))
            out.append((sign(value), value))
        return out

    def plane_t(self, ray: Ray) -> tuple[sp.Expr, sp.Expr]:
        """The notes' t = n·(A − P0)/(n·v) as its two dot products (n·v, n·(A − P0)): the
        engine, the working and the solution graph read them here."""
        n = self.normal
        return simplest(n.dot(ray.direction)), simplest(n.dot(self.a - ray.origin))

    def crossings(self, ray: Ray) -> Crossings:
        """The line through the triangle's plane, if the point there is inside (an edge or a
        corner counts as inside)."""
        nv, num = self.plane_t(ray)
        if sign(nv) == 0:
            if sign(num) != 0:
                return Crossings("triangle", Line.PARALLEL)
            return self.in_plane(ray)
        t = simplest(num / nv)
        point = point_at(ray, t)
        if any(s < 0 for s, _ in self.edges(point)):
            return Crossings("triangle", Line.MISSES)
        event = Event.FRONT if sign(nv) < 0 else Event.BACK
        return Crossings("triangle", Line.MEETS, (crossing(t, point, event),))

    def edge_lines(self, ray: Ray) -> list[tuple[sp.Expr, sp.Expr]]:
        """Each edge's value n·((end − start) × (P(t) − start)) along a ray in the triangle's
        plane, as (α, β) with value α + βt: the ray is inside where all three are ≥ 0."""
        n, out = self.normal, []
        for i in range(3):
            start, end = self.corners[i], self.corners[(i + 1) % 3]
            edge = end - start
            alpha = simplest(n.dot(edge.cross(ray.origin - start)))
            out.append((alpha, simplest(n.dot(edge.cross(ray.direction)))))
        return out

    def stretch(self, ray: Ray) -> tuple[sp.Expr, sp.Expr] | None:
        """The t-range in which a ray lying in the triangle's plane is on the triangle (edges
        included), or None when it passes it by."""
        lo, hi = -sp.oo, sp.oo
        for alpha, beta in self.edge_lines(ray):
            if sign(beta) == 0:
                if sign(alpha) < 0:
                    return None
                continue
            t = simplest(-alpha / beta)
            if sign(beta) > 0:
                lo = t if lo == -sp.oo or compare(t, lo) > 0 else lo
            else:
                hi = t if hi == sp.oo or compare(t, hi) < 0 else hi
        return None if compare(lo, hi) > 0 else (lo, hi)

    def in_plane(self, ray: Ray) -> Crossings:
        """A ray in the triangle's plane (n·v = 0, P0 on the plane), edge-on: it runs across the
        triangle for the stretch of t where it is inside, from one edge to another."""
        found = self.stretch(ray)
        if found is None:
            return Crossings("triangle", Line.MISSES)
        lo, hi = found
        ends = (lo,) if compare(lo, hi) == 0 else (lo, hi)
        return lying("triangle", tuple((t, point_at(ray, t), ()) for t in ends), solid=False)

    def normal_at(self, point: Vec3 = None, part: tuple = ()) -> Vec3:
        """The unit normal (the same everywhere on the triangle)."""
        return unit_vec(self.normal)

    def result(self, ray: Ray, found: Crossings | None = None) -> TriangleResult:
        nv = self.normal.dot(ray.direction)
        if found is None:
            return TriangleResult(self.crossings(ray), simplest(nv))
        return TriangleResult(found, sp.Float(float(nv), 17))

    def extent(self) -> tuple[tuple[Vec3, ...], sp.Expr]:
        """Points and a radius whose balls' hull covers the shape: its corners."""
        return self.corners, sp.Integer(0)

    def floats(self):
        from .triangle_floats import TriangleFloats

        return TriangleFloats(self)

    def bounded(self):
        from .triangle_floats import TriangleBounded

        return TriangleBounded(self)

    def intervals(self):
        """The shape in mpmath intervals at the precision in force (adaptive's middle rungs):
        its case analysis of :mod:`.cases` run in intervals."""
        from ..intervals import CaseIntervals
        from . import cases

        return CaseIntervals(self, cases.triangle, cases.triangle_normal)

    def outline(self, ray: Ray, found: Crossings) -> Outline:
        """The triangle shaded, its three edges, and its normal n = (B − A) × (C − A) at the
        hit (else at its middle)."""
        import numpy as np

        from .. import outline as o

        a, b, c = (o.floats(p) for p in self.corners)
        n = o.floats(self.normal)
        centre = (a + b + c) / 3
        size = max(float(np.linalg.norm(p - centre)) for p in (a, b, c))
        grid = tuple(np.array([[a[i], b[i]], [c[i], c[i]]]) for i in range(3))
        at = o.floats(found.items[0].point) if found.items else centre
        return o.Outline(
            centre,
            size,
            o.reach(ray, o.crossing_ts(found), centre, 1.0, 1.25, 1.0),
            edges=(np.array([a, b, c, a]),),
            patches=(o.Patch(grid),),  # type: ignore[arg-type]
            see=(a, b, c),
            faces=(o.unit(n),),
            facing=o.surface_side(ray, centre, n),
            normal=o.Arrow(at, o.unit(n) * size * 0.7, self.normal),
        )


@frozen
class TriangleResult:
    """``status`` is the line's: 'hit', 'along' (the line lies in the triangle's plane and runs
    across the triangle), 'outside' (the plane is met outside the triangle, or the line lies in
    the plane and passes the triangle by) or 'parallel'; ``plane_point`` where the line meets
    the plane."""

    crossings: Crossings
    n_dot_v: sp.Expr
    plane_point: Vec3 | None = None

    @property
    def status(self) -> str:
        line = self.crossings.line
        names = {Line.MEETS: "hit", Line.ALONG: "along", Line.MISSES: "outside"}
        return names.get(line, "parallel")

    @property
    def hit(self) -> Crossing | None:
        return self.crossings.items[0] if self.crossings.items else None

    @property
    def first_hit(self) -> Crossing | None:
        return self.crossings.first_hit


def solve_triangle(ray: Ray, tri: Triangle) -> Solution:
    """Where the line meets the triangle's plane, and whether that point is inside it."""
    found = tri.crossings(ray)
    w = Working("triangle", ray=ray, triangle=tri)
    n = tri.normal
    w.step("triangle-normal", eq(N, n), corners=tri.corners)
    nv, num = tri.plane_t(ray)
    problem = {"ray": ray, "triangle": tri}
    if found.line is Line.PARALLEL:
        w.step("triangle-parallel", eq(Dot(N, V), Dot(n, ray.direction), 0))
        result = TriangleResult(found, nv)
        conclude(w, ray, tri, result)
        return Solution("triangle", problem, result, w.done())
    if sign(nv) == 0:  # the line lies in the triangle's plane
        _in_plane_steps(w, ray, tri, found)
        result = TriangleResult(found, nv)
        conclude(w, ray, tri, result)
        return Solution("triangle", problem, result, w.done())
    t = simplest(num / nv)
    point = point_at(ray, t)
    w.step(
        "triangle-plane",
        eq(T, Over(Dot(N, Terms((Sym("A", True), Scaled(-1, P0)))), Dot(N, V)), Over(num, nv), t),
        eq(Applied(P, t), point),
    )
    lines = [
        Relation(eq(Sym(f"{_NAMES[i]}{_NAMES[(i + 1) % 3]}"), value), "≥" if s >= 0 else "<", 0)
        for i, (s, value) in enumerate(tri.edges(point))
    ]
    inside = found.line is Line.MEETS
    w.step("triangle-inside" if inside else "triangle-outside", *lines, point=point)
    result = TriangleResult(found, nv, point)
    conclude(w, ray, tri, result)
    return Solution("triangle", problem, result, w.done())


def _in_plane_steps(w: Working, ray: Ray, tri: Triangle, found: Crossings) -> None:
    """n·v = 0 with P0 in the plane: each edge's value along the line, then where all are ≥ 0."""
    n = tri.normal
    w.step(
        "triangle-in-plane",
        eq(Dot(N, V), Dot(n, ray.direction), 0),
        eq(Dot(N, Terms((Sym("A", True), Scaled(-1, P0)))), 0),
    )
    lines = [
        eq(Sym(f"{_NAMES[i]}{_NAMES[(i + 1) % 3]}"), simplest(alpha + beta * T))
        for i, (alpha, beta) in enumerate(tri.edge_lines(ray))
    ]
    if found.line is Line.MISSES:
        w.step("triangle-in-plane-outside", *lines)
        return
    lo, hi = found.along
    w.step("triangle-in-plane-edges", *lines)
    ends = [eq(Applied(P, c.t), c.point) for c in found.items]
    w.step(
        "triangle-in-plane-across" if len(ends) == 2 else "triangle-in-plane-corner",
        *ends,
        lo=lo,
        hi=hi,
    )


def conclude(w: Working, ray: Ray, shape: Triangle, result: TriangleResult) -> None:
    """What the ray itself does (the end of the working, and all a float mode says)."""
    fate_step(w, ray, result.crossings)


def graph(g) -> None:
    """The triangle's own quantities in its solution graph (``Kind.graph``): its corners A, B,
    C, its normal n = (B − A) × (C − A) (where no reflection gives n), and each edge's test
    AB, BC, CA at the point where the line meets its plane."""
    tri = g.shape
    for name, corner in zip(_NAMES, tri.corners, strict=True):
        if name not in g:
            g.add(name, corner, given=True)
    if "n" not in g:
        g.add("n", tri.normal, ("A", "B", "C"))
    if g.ray is not None and "equation" not in g:  # its plane's: n·(P(t) − A) = 0
        plane = lambda q: sp.expand(tri.normal.dot(q("P(t)") - tri.a))  # noqa: E731
        g.add("equation", plane(g.get), ("P(t)", "n"), plane)
    nv, num = tri.plane_t(g.ray) if g.ray is not None else (0, 0)
    if "n·v" in g and sign(nv):  # the notes' t = n·(A − P0)/(n·v)
        key, over = "n·(A − P0)", lambda q: simplest(q("n·(A − P0)") / q("n·v"))  # noqa: E731
        redo = lambda q: simplest(q("n").dot(q("A") - q("P0")))  # noqa: E731
        g.add(key, num, ("n", "A", "P0"), redo, optional=True)
        g.add("t plane", simplest(num / g.get("n·v")), ("n·v", key), over, optional=True)
    found = g.crossings
    point = found.items[0].point if found is not None and len(found.items) == 1 else None
    if point is None and sign(nv):
        t = simplest(num / nv)
        point = point_at(g.ray, t)
        g.add("t tried", (t,), ("n",), optional=True)  # the plane's t, the point outside
    if point is not None:
        for i, (_, value) in enumerate(tri.edges(point)):
            g.add(f"{_NAMES[i]}{_NAMES[(i + 1) % 3]}", value, ("n",), optional=True)
