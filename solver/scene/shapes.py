"""Every shape of a scene answers one small interface, whatever it is (as pbrt's shapes do).

``crossings(ray)``: every real t where the line meets the surface, sorted, decided exactly by
the core solver of that kind; ``normal_at(point)``: the outward unit normal there; ``math()``:
the shape as the notes write it. Geometry knows nothing of materials: a
:class:`~solver.scene.model.Primitive` pairs a shape with one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import sympy as sp

from ..core import Box, Plane, Ray, Sphere, solve_box, solve_plane, solve_sphere
from ..core.cylinder import Cylinder, solve_cylinder
from ..core.display import box_math, plane_math, sphere_math
from ..core.exact import compare, simplest
from ..core.triangle import Triangle, solve_triangle
from ..core.vector import Vec3
from ..core.working import Listing, Math, Sym, eq


class Shape(Protocol):
    kind: str

    def crossings(self, ray: Ray) -> tuple[sp.Expr, ...]: ...

    def normal_at(self, point: Vec3) -> Vec3: ...

    def math(self) -> Math: ...


def unit(v: Vec3) -> Vec3:
    """v over its length, each component in its simplest form (the scene's one copy)."""
    n = sp.sqrt(simplest(v.norm2()))
    return Vec3(*(simplest(c / n) for c in v))


@dataclass(frozen=True)
class PlaneShape:
    entity: Plane
    kind: str = "plane"

    def crossings(self, ray: Ray) -> tuple[sp.Expr, ...]:
        r = solve_plane(ray, self.entity).result
        return (r.hit.t,) if r.status == "hit" else ()

    def normal_at(self, point: Vec3) -> Vec3:
        return unit(self.entity.normal)

    def math(self) -> Math:
        return plane_math(self.entity)


@dataclass(frozen=True)
class BoxShape:
    entity: Box
    kind: str = "box"

    def crossings(self, ray: Ray) -> tuple[sp.Expr, ...]:
        r = solve_box(ray, self.entity).result
        if r.status == "miss":
            return ()
        return (r.entry.t,) if r.status == "touch" else (r.entry.t, r.exit.t)

    def normal_at(self, point: Vec3) -> Vec3:
        """The face's outward normal (on an edge or corner, the faces' normals added)."""
        n = [sp.Integer(0)] * 3
        for i in range(3):
            if compare(point[i], self.entity.lo[i]) == 0:
                n[i] -= 1
            elif compare(point[i], self.entity.hi[i]) == 0:
                n[i] += 1
        return unit(Vec3(*n))

    def math(self) -> Math:
        return box_math(self.entity)


@dataclass(frozen=True)
class SphereShape:
    entity: Sphere
    kind: str = "sphere"

    def crossings(self, ray: Ray) -> tuple[sp.Expr, ...]:
        return tuple(h.t for h in solve_sphere(ray, self.entity).result.roots)

    def normal_at(self, point: Vec3) -> Vec3:
        s = self.entity
        return Vec3(*(simplest((p - c) / s.radius) for p, c in zip(point, s.centre, strict=True)))

    def math(self) -> Math:
        return sphere_math(self.entity)


@dataclass(frozen=True)
class CylinderShape:
    entity: Cylinder
    kind: str = "cylinder"

    def crossings(self, ray: Ray) -> tuple[sp.Expr, ...]:
        return tuple(h.t for h in solve_cylinder(ray, self.entity).result.hits)

    def normal_at(self, point: Vec3) -> Vec3:
        return self.entity.normal_at(point)

    def math(self) -> Math:
        c = self.entity
        items = [
            eq(Sym("A", True), c.point),
            eq(Sym("u", True), c.axis),
            eq(sp.Symbol("r") ** 2, c.r2),
        ]
        if c.capped:
            items.append(Sym("capped"))
        return Listing(tuple(items))


@dataclass(frozen=True)
class TriangleShape:
    entity: Triangle
    kind: str = "triangle"

    def crossings(self, ray: Ray) -> tuple[sp.Expr, ...]:
        r = solve_triangle(ray, self.entity).result
        return (r.hit.t,) if r.status == "hit" else ()

    def normal_at(self, point: Vec3) -> Vec3:
        return self.entity.normal_at(point)

    def math(self) -> Math:
        return Listing(self.entity.corners)
