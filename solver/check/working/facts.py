"""What is true of a problem, as a working checker reads it: the solution graph's values under the
names a working uses (P0, v, n, L, R, C, r, P), the equation in t, the t values and the points,
and the shape itself (to test a point against a face, a box or a sphere). Built from the graph
for every kind of problem, so no kind needs a table of its own here. What the student's lines
have said so far is :class:`~.state.State`."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp

from ...core.entities import Ray
from ...core.results import Solution
from ...core.shapes import Box, Plane, Sphere
from ...core.vector import Vec3
from ...parse.working import DERIVED
from ...words import noun
from ..graph import Graph, graph_of

Value = sp.Expr | Vec3


@dataclass(frozen=True)
class Facts:
    """The true values of one problem: a view of its solution graph under the names a working
    uses, reading each from the graph (nothing is worked out here).

    ``names``: the values of the names a working uses (P0, v, n, L, R, C, r, P and a shape's own
    steps). ``normal``: the normal before it is made a unit vector (the plane's coefficients,
    P − C on a sphere). ``equation``: the equation in t of the shape's surface (left side minus
    right side), None when the shape has no one surface function or there is no ray.
    ``t_values``: every t the working may find (the crossings', and ``t tried``: a box's face
    planes, a cylinder's caps). ``points``: where the line meets the object (``points tried``
    where the shape's working visits more). ``first``: where the ray meets it first.
    """

    solution: Solution
    graph: Graph

    @property
    def kind(self) -> str:
        return self.solution.kind

    @property
    def ray(self) -> Ray | None:
        return self.graph.ray

    @property
    def equation(self) -> sp.Expr | None:
        return self.graph.get("equation")

    @property
    def plane(self) -> Plane | None:
        shape = self.graph.shape
        return shape if isinstance(shape, Plane) else self.solution.problem.get("mirror")

    @property
    def noun(self) -> str:
        """The shape's name in a sentence ('sphere', a mirror's own)."""
        return noun(getattr(self.graph.shape, "kind", None))

    @property
    def box(self) -> Box | None:
        return self.graph.shape if isinstance(self.graph.shape, Box) else None

    @property
    def sphere(self) -> Sphere | None:
        shape = self.graph.shape
        return shape if isinstance(shape, Sphere) else self.solution.problem.get("sphere")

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

    @cached_property
    def names(self) -> dict[str, Value]:
        g, shape = self.graph, self.graph.shape
        keys = ("P0", "v", "C", "r", "n", "L", "R", "P", *sorted(DERIVED))
        names: dict[str, Value] = {k: g.get(k) for k in keys if k in g}
        if not self.reflection and self.normal is not None and "n" not in names:
            names["n"] = self.normal  # a plane's own coefficients, as the notes use them
        found = g.crossings
        if "P" in names or found is None or not found.items:
            return names
        if isinstance(shape, Sphere):  # P: the hit, where the graph has no P of its own
            if g.get("first") is not None:
                names["P"] = g.get("first")
        else:
            events = [c for c in found.items if c.event.value in ("enter", "leave", "touch")]
            names["P"] = (events or found.items)[0].point
        return names

    @property
    def normal(self) -> Vec3 | None:
        return self.graph.raw_normal()

    @property
    def t_values(self) -> tuple[sp.Expr, ...]:
        ts = self.graph.get("t", ())
        if "t tried" in self.graph:  # every t a shape's working finds (a box's face planes too)
            ts = sorted(set(ts) | set(self.graph.get("t tried")), key=lambda t: t.evalf(30))
        return tuple(ts)

    @property
    def points(self) -> tuple[Vec3, ...]:
        g = self.graph
        if "P − C" in g:
            return (g.get("P"),)
        return tuple(g.get("points tried", g.get("points", ())))

    @property
    def first(self) -> Vec3 | None:
        return self.graph.get("P" if "P − C" in self.graph else "first")

    def faces(self) -> list[tuple[int, sp.Expr]]:
        return self.box.faces() if self.box is not None else []

    def equations_xyz(self, xyz: Vec3) -> list[sp.Expr]:
        """The object's equations in x, y, z (each left minus right): its surface function, its
        faces, or the surfaces the shape says it lies on (``surface_equations``: a cylinder's
        side and caps, a triangle's plane)."""
        out = [s.value_at(xyz) for s in (self.plane, self.sphere) if s is not None]
        own = getattr(self.graph.shape, "surface_equations", None)
        out += list(own(xyz)) if callable(own) else []
        return out + [xyz[i] - v for i, v in self.faces()]


def facts_of(solution: Solution) -> Facts:
    """The facts of a solved problem, of any kind, from its solution graph."""
    return Facts(solution, graph_of(solution))


#: the quantities the student's P(t) follows from, and the products they may state by name
RAY = ("P(t)", "P0", "v")
PRODUCTS = {"n·L": sp.Symbol("n") * sp.Symbol("L"), "n·v": sp.Symbol("n") * sp.Symbol("v")}
PRODUCTS["n·(A − P0)"] = sp.Symbol("n") * (sp.Symbol("A") - sp.Symbol("P0"))  # a triangle's
#: b² − 4ac (Δ), the key the value a student works out for it is kept under
DISCRIMINANT = sp.Symbol("b") ** 2 - 4 * sp.Symbol("a") * sp.Symbol("c")
