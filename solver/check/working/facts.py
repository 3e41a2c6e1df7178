"""What is true of a problem, as a working checker reads it: the solution graph's values under the
names a working uses (P0, v, n, L, R, C, r, P), the equation in t, the t values and the points,
and the shape itself (to test a point against a face, a box or a sphere). Built from the graph
for every kind of problem, so no kind needs a table of its own here."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ...core.entities import Ray
from ...core.exact import T, simplest, simplest_vec
from ...core.results import Solution
from ...core.shapes import Box, Plane, Sphere
from ...core.vector import Vec3
from ..graph import Graph, graph_of

Value = sp.Expr | Vec3


@dataclass(frozen=True)
class Facts:
    """The true values of one problem.

    ``names``: the values of the names a working uses (P0, v, n, L, R, C, r, P). ``normal``: the
    normal before it is made a unit vector (the plane's coefficients, P − C on a sphere).
    ``equation``: the equation in t of the shape's surface (left side minus right side), None
    when the shape has no one surface function (a box, a cylinder) or there is no ray.
    ``t_values``: every t the working may find (a box: where the line crosses each face's plane).
    ``points``: where the line meets the object. ``first``: where the ray meets it first.
    """

    solution: Solution
    kind: str
    graph: Graph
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

    @property
    def sided(self) -> bool:
        """A surface the ray crosses from its front or its back, whose side is asked (a plane)."""
        return "side" in self.graph or ("n·v" in self.graph and not self.reflection)

    @property
    def solid(self) -> bool:
        """A solid the line enters and leaves (a box, a cylinder)."""
        return "entry" in self.graph or "exit" in self.graph

    @property
    def reflection(self) -> bool:
        return "R" in self.graph

    @property
    def missed(self) -> bool:
        """The ray never reaches the shape (read from ``Crossings.fate()``)."""
        return self.graph.fate() in ("misses", "parallel", "behind")

    def coordinates(self) -> Vec3 | None:
        """P(t) = P0 + t·v, a vector of expressions in t."""
        return None if self.ray is None else self.ray.origin + self.ray.direction * T

    def faces(self) -> list[tuple[int, sp.Expr]]:
        return self.box.faces() if self.box is not None else []


def facts_of(solution: Solution) -> Facts:
    """The facts of a solved problem, of any kind, from its solution graph."""
    g = graph_of(solution)
    problem, shape, ray = solution.problem, g.shape, g.ray
    names: dict[str, Value] = {
        k: g.get(k) for k in ("P0", "v", "C", "r", "n", "L", "R", "P") if k in g
    }
    plane = shape if isinstance(shape, Plane) else problem.get("mirror")
    normal = problem.get("normal")
    if isinstance(shape, Plane) and "R" not in g:
        normal = names["n"] = shape.normal  # the plane's own coefficients, as the notes use them
    elif isinstance(shape, Sphere) and "P" in g:
        normal = g.get("P") - shape.centre
    elif "P − C" in g:
        normal = g.get("P − C")
    elif normal is None:
        normal = names.get("n")
    found = g.crossings
    if "P" not in names and isinstance(shape, Sphere):
        if g.get("first") is not None:
            names["P"] = g.get("first")
    elif "P" not in names and found is not None and found.items:
        events = [c for c in found.items if c.event.value in ("enter", "leave", "touch")]
        names["P"] = (events or found.items)[0].point
    ts, points = g.get("t", ()), g.get("points", ())
    if isinstance(shape, Box) and ray is not None:  # every face plane the line crosses
        ts = _face_ts(ray, shape)
        points = tuple(simplest_vec(ray.at(t)) for t in ts)
    if "P − C" in g:
        points = (g.get("P"),)
    return Facts(
        solution,
        solution.kind,
        g,
        ray=ray,
        plane=plane,
        box=shape if isinstance(shape, Box) else None,
        sphere=shape if isinstance(shape, Sphere) else problem.get("sphere"),
        names=names,
        normal=normal,
        equation=g.get("equation"),
        t_values=tuple(ts),
        points=tuple(points),
        first=g.get("first") if "P − C" not in g else g.get("P"),
    )


def _face_ts(ray: Ray, box: Box) -> tuple[sp.Expr, ...]:
    from ...core.exact import sign

    found = [
        simplest((value - ray.origin[axis]) / ray.direction[axis])
        for axis, value in box.faces()
        if sign(ray.direction[axis]) != 0
    ]
    return tuple(sorted(set(found), key=lambda t: t.evalf(30)))
