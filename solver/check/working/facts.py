"""What is true of a problem, taken from the exact engine's Solution: every value a working may
state (P0, v, n, L, R, the roots, the points), the equation in t the notes set up, and the
object itself (to test a point against a face, a box or a sphere)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ...core import solve_sphere
from ...core.entities import Ray
from ...core.exact import T, sign, simplest, simplest_vec
from ...core.results import Solution
from ...core.shapes import Box, Plane, Sphere
from ...core.vector import Vec3

Value = sp.Expr | Vec3


@dataclass(frozen=True)
class Facts:
    """The true values of one problem.

    ``names``: the values of the names a working uses (P0, v, n, L, R, C, r, P). ``normal``: the
    normal before it is made a unit vector (the plane's coefficients, P − C on a sphere).
    ``equation``: the notes' equation in t (left side minus right side), None for a box or a mirror.
    ``t_values``: every t the working may find (a box: where the line crosses each face's plane).
    ``points``: where the line meets the object. ``first``: where the ray meets it first.
    """

    solution: Solution
    kind: str
    ray: Ray | None = None
    plane: Plane | None = None
    box: Box | None = None
    sphere: Sphere | None = None
    names: dict[str, Value] = field(default_factory=dict)
    normal: Vec3 | None = None
    equation: sp.Expr | None = None
    t_values: tuple[sp.Expr, ...] = ()
    points: tuple[Vec3, ...] = ()
    first: Vec3 | None = None

    @property
    def result(self) -> Any:
        return self.solution.result

    def coordinates(self) -> Vec3 | None:
        """P(t) = P0 + t·v, a vector of expressions in t."""
        return None if self.ray is None else self.ray.origin + self.ray.direction * T

    def faces(self) -> list[tuple[int, sp.Expr]]:
        return self.box.faces() if self.box is not None else []


def facts_of(solution: Solution) -> Facts:
    """The facts of a solved problem (any kind the catalogue has)."""
    return _BUILDERS[solution.kind](solution)


def _plane(s: Solution) -> Facts:
    ray, plane, result = s.problem["ray"], s.problem["plane"], s.result
    coords = ray.origin + ray.direction * T
    equation = sp.expand(plane.normal.dot(coords) - plane.offset)
    names = {"P0": ray.origin, "v": ray.direction, "n": plane.normal}
    hit = result.hit
    if hit is not None:
        names["P"] = hit.point
    return Facts(
        s,
        "plane",
        ray=ray,
        plane=plane,
        names=names,
        normal=plane.normal,
        equation=equation,
        t_values=(hit.t,) if hit is not None else (),
        points=(hit.point,) if hit is not None else (),
        first=hit.point if hit is not None and hit.ahead else None,
    )


def _box(s: Solution) -> Facts:
    ray, box, result = s.problem["ray"], s.problem["box"], s.result
    crossings = []
    for axis, value in box.faces():
        if sign(ray.direction[axis]) != 0:
            crossings.append(simplest((value - ray.origin[axis]) / ray.direction[axis]))
    ts = tuple(sorted(set(crossings), key=lambda t: t.evalf(30)))
    names: dict[str, Value] = {"P0": ray.origin, "v": ray.direction}
    events = [e for e in (result.entry, result.exit) if e is not None]
    if events:
        names["P"] = events[0].point
    first = next((e.point for e in events if e.ahead), None)
    return Facts(
        s,
        "box",
        ray=ray,
        box=box,
        names=names,
        t_values=ts,
        points=tuple(simplest_vec(ray.at(t)) for t in ts),
        first=first,
    )


def _sphere_parts(ray: Ray, sphere: Sphere) -> dict[str, Any]:
    coords = ray.origin + ray.direction * T
    equation = sp.expand((coords - sphere.centre).norm2() - sphere.r2)
    result = solve_sphere(ray, sphere).result
    first = result.first_hit
    return {
        "equation": equation,
        "t_values": tuple(r.t for r in result.roots),
        "points": tuple(r.point for r in result.roots),
        "first": first.point if first is not None else None,
    }


def _sphere(s: Solution) -> Facts:
    ray, sphere = s.problem["ray"], s.problem["sphere"]
    parts = _sphere_parts(ray, sphere)
    names: dict[str, Value] = {
        "P0": ray.origin,
        "v": ray.direction,
        "C": sphere.centre,
        "r": sphere.radius,
    }
    if parts["first"] is not None:
        names["P"] = parts["first"]
    return Facts(s, "sphere", ray=ray, sphere=sphere, names=names, **parts)


def _reflect_names(result: Any, names: dict[str, Value]) -> None:
    for name, value in (("n", result.normal), ("L", result.light), ("R", result.reflected)):
        if value is not None:
            names[name] = value


def _reflect(s: Solution) -> Facts:
    problem, result = s.problem, s.result
    names: dict[str, Value] = {"v": problem["direction"]}
    _reflect_names(result, names)
    return Facts(s, "reflect", plane=problem.get("mirror"), names=names, normal=problem["normal"])


def _reflect_sphere(s: Solution) -> Facts:
    ray, sphere, result = s.problem["ray"], s.problem["sphere"], s.result
    parts = _sphere_parts(ray, sphere)
    names: dict[str, Value] = {
        "P0": ray.origin,
        "v": ray.direction,
        "C": sphere.centre,
        "r": sphere.radius,
    }
    _reflect_names(result, names)
    normal = None
    if result.hit is not None:
        names["P"] = result.hit.point
        normal = result.hit.point - sphere.centre
    return Facts(s, "reflect-sphere", ray=ray, sphere=sphere, names=names, normal=normal, **parts)


def _normal(s: Solution) -> Facts:
    sphere, point, result = s.problem["sphere"], s.problem["point"], s.result
    names: dict[str, Value] = {
        "C": sphere.centre,
        "r": sphere.radius,
        "P": point,
        "n": result.unit_normal,
    }
    return Facts(
        s, "normal", sphere=sphere, names=names, normal=result.normal, points=(point,), first=point
    )


_BUILDERS = {
    "plane": _plane,
    "box": _box,
    "sphere": _sphere,
    "reflect": _reflect,
    "reflect-sphere": _reflect_sphere,
    "normal": _normal,
}
