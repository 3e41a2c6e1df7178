"""Ray against a triangle, exactly: the plane of the triangle, then the inside test.

The plane through A, B, C has normal n = (B − A) × (C − A). The line meets it at
t = n·(A − P0)/(n·v) (when n·v ≠ 0), and the point P is inside the triangle when it is on the
inner side of every edge: n·((B − A) × (P − A)) ≥ 0, n·((C − B) × (P − B)) ≥ 0 and
n·((A − C) × (P − C)) ≥ 0 (a zero is on the edge, which counts as a hit).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..errors import GeometryError
from .derivation import Working
from .entities import Ray
from .exact import T, sign, simplest, simplest_vec, unit_vec
from .raylines import P, point_at
from .results import Hit, Solution
from .vector import Vec3
from .working import Applied, Dot, Over, Relation, Scaled, Sym, Terms, eq

N, V, P0 = Sym("n", vector=True), Sym("v", vector=True), Sym("P0", vector=True)
_NAMES = ("A", "B", "C")


@dataclass(frozen=True)
class Triangle:
    """The triangle with corners ``a``, ``b``, ``c``; its front is the side n = (B − A) × (C − A)
    points to (corners anticlockwise seen from the front)."""

    a: Vec3
    b: Vec3
    c: Vec3

    def __post_init__(self) -> None:
        for name in ("a", "b", "c"):
            object.__setattr__(self, name, Vec3.of(getattr(self, name)))
        if self.normal.is_zero():
            raise GeometryError(
                "the triangle's corners are on one line (or repeated): it has no area"
            )

    @property
    def normal(self) -> Vec3:
        return simplest_vec((self.b - self.a).cross(self.c - self.a))

    @property
    def corners(self) -> tuple[Vec3, Vec3, Vec3]:
        return (self.a, self.b, self.c)

    def normal_at(self, point: Vec3) -> Vec3:
        """The unit normal (the same everywhere on the triangle)."""
        return unit_vec(self.normal)


@dataclass(frozen=True)
class TriangleResult:
    """``status`` is 'hit', 'outside' (the plane is met outside the triangle) or 'parallel'."""

    status: str
    n_dot_v: sp.Expr
    hit: Hit | None = None
    plane_point: Vec3 | None = None


def solve_triangle(ray: Ray, tri: Triangle) -> Solution:
    """Where the line meets the triangle's plane, and whether that point is inside it."""
    w = Working("triangle", ray=ray, triangle=tri)
    n = tri.normal
    w.step(
        "triangle-normal",
        eq(N, n),
        corners=tri.corners,
    )
    nv = simplest(n.dot(ray.direction))
    if sign(nv) == 0:
        w.step("triangle-parallel", eq(Dot(N, V), Dot(n, ray.direction), 0))
        result = TriangleResult("parallel", nv)
        return Solution("triangle", {"ray": ray, "triangle": tri}, result, w.done())
    num = simplest(n.dot(tri.a - ray.origin))
    t = simplest(num / nv)
    point = point_at(ray, t)
    w.step(
        "triangle-plane",
        eq(T, Over(Dot(N, Terms((Sym("A", True), Scaled(-1, P0)))), Dot(N, V)), Over(num, nv), t),
        eq(Applied(P, t), point),
    )
    inside = True
    lines = []
    for i in range(3):
        start, end = tri.corners[i], tri.corners[(i + 1) % 3]
        value = simplest(n.dot((end - start).cross(point - start)))
        s = sign(value)
        inside = inside and s >= 0
        edge = Sym(f"{_NAMES[i]}{_NAMES[(i + 1) % 3]}")
        lines.append(Relation(eq(edge, value), "≥" if s >= 0 else "<", 0))
    w.step("triangle-inside" if inside else "triangle-outside", *lines, point=point)
    result = TriangleResult(
        "hit" if inside else "outside", nv, Hit(t, point) if inside else None, point
    )
    return Solution("triangle", {"ray": ray, "triangle": tri}, result, w.done())
