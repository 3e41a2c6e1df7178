"""A problem's solution as a graph of named quantities, built once from its Solution.

Each :class:`Quantity` has its exact value and the names it follows from, with a way to work it
out again from those (``redo``), so a value downstream of a student's own slip can be recomputed
from the student's value (follow-through: a slip is marked once). Every kind gets its graph from
its :class:`~solver.core.crossings.Crossings` and its ray (the defaults below, for any shape);
a kind may add quantities of its own through the registry (``Kind.graph``). The working checker,
the answer checker and the tutor read the same graph.

Names: ``P0``, ``v``, ``P(t)``, ``‖v‖²``, ``P0·v``, ``equation`` (the shape's surface function at
P(t), left minus right), ``a``, ``b``, ``c``, ``Δ`` (a quadratic's), ``t`` (every crossing's t),
``points``, ``first``, ``fate``, ``n·v`` and ``side`` (a surface met from its front or back),
``entry`` and ``exit`` (a solid's, with their parts), ``n``, ``L``, ``n·L``, ``R`` (a reflection),
``C``, ``r``, ``P`` (a sphere's normal problem).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any

import sympy as sp

from ..core.crossings import Crossings, Event
from ..core.exact import T, discriminant, order_key, sign, simplest, simplest_vec, unit_vec
from ..core.raylines import coordinates_at
from ..core.reflect import reflection
from ..core.results import Solution
from ..core.shapes import Box, Plane, Sphere
from ..core.vector import Vec3
from ..parse.working import DERIVED
from ..record import frozen
from ..words import noun


@frozen
class Quantity:
    """One named value of the solution, what it follows from, and how to work it out again
    from those (``redo(value)``: ``value(name)`` gives each of ``after``'s values)."""

    name: str
    value: Any
    after: tuple[str, ...] = ()
    redo: Callable[[Callable[[str], Any]], Any] | None = None
    given: bool = False  # part of the question (P0, v, C, r): never a step to reach
    optional: bool = False  # a step some workings take and others skip (‖v‖², a, b, c …)


@dataclass
class Graph:
    """The quantities of one solved problem, in the order a working reaches them."""

    solution: Solution
    quantities: dict[str, Quantity] = field(default_factory=dict)
    crossings: Crossings | None = None
    ray: Any = None
    shape: Any = None
    words: Mapping[str, str] | None = None  # the shape's own sentences' variants (Kind.words)
    own: Any = None  # the shape's registry line (its Kind), for its optional marking hooks

    def add(self, name: str, value: Any, after: Iterable[str] = (), redo=None, **how) -> None:
        if value is not None:
            self.quantities[name] = Quantity(name, value, tuple(after), redo, **how)

    def __contains__(self, name: str) -> bool:
        return name in self.quantities

    def get(self, name: str, default: Any = None) -> Any:
        q = self.quantities.get(name)
        return q.value if q is not None else default

    def raw_normal(self) -> Vec3 | None:
        """The normal before it is made a unit vector (§1.4: the plane y = 4 "has normal vector
        n = (0, 1, 0)"): P − C on a sphere, a plane's (or a triangle's) own coefficients, the
        normal a question gives, else the unit normal itself."""
        if "P − C" in self:
            return self.get("P − C")
        centre = getattr(self.shape, "centre", None)
        if isinstance(centre, Vec3) and self.get("P") is not None:
            return self.get("P") - centre
        at = getattr(self.shape, "raw_normal_at", None)  # the shape's own (a cylinder's radial)
        if callable(at) and self.get("P") is not None:
            return at(self.get("P"))
        raw = getattr(self.shape, "normal", None) if self.ray is not None else None
        if isinstance(raw, Vec3):
            return raw
        given = self.solution.problem.get("normal")
        return given if isinstance(given, Vec3) else self.get("n")

    def fate(self) -> str | None:
        """What the ray does (``Crossings.fate()``), or None for a problem without a ray."""
        return self.crossings.fate() if self.crossings is not None else None

    def upstream(self, name: str) -> set[str]:
        """Every quantity ``name`` follows from, however far back."""
        out: set[str] = set()
        todo = list(self.quantities[name].after) if name in self.quantities else []
        while todo:
            n = todo.pop()
            if n not in out:
                out.add(n)
                todo += self.quantities[n].after if n in self.quantities else ()
        return out

    def downstream(self, name: str) -> list[str]:
        """The quantities that follow from ``name``, in order."""
        return [k for k in self.quantities if name in self.upstream(k)]

    def value(self, name: str, own: Mapping[str, Any] | None = None) -> Any:
        """The value of ``name``: the student's own (``own``) when they gave it, else worked out
        again from their own values upstream of it, else the true one."""
        own = own or {}
        if name in own:
            return own[name]
        q = self.quantities.get(name)
        if q is None:
            return None
        if q.redo is None or not (self.upstream(name) & set(own)):
            return q.value
        try:
            return q.redo(lambda n: self.value(n, own))
        except (TypeError, ValueError, ZeroDivisionError, AttributeError):
            return q.value

    def quadratic(
        self, equation: sp.Expr, after: Iterable[str], redo=None, optional_disc: bool = False
    ) -> None:
        """A shape's equation in t (``equation``, left minus right) and, when it is a quadratic,
        its a, b, c and discriminant Δ, each worked out again from the student's own equation
        (and their own a, b, c): an expansion slip before them is marked once. ``optional_disc``:
        Δ is not a step of its working (a cylinder's sets it out by its roots)."""
        self.add("equation", sp.expand(equation), after, redo)
        poly = sp.Poly(sp.expand(equation), T)
        if poly.degree() != 2:
            return
        for i, name in enumerate("abc"):
            self.add(name, poly.all_coeffs()[i], ("equation",), _coefficient(i), optional=True)
        a, b, c = poly.all_coeffs()
        self.add("Δ", discriminant(a, b, c), ("a", "b", "c"), _disc, optional=optional_disc)

    def next_unreached(self, reached: Iterable[str]) -> Quantity | None:
        """The first step of the solution, in the working's order, not yet reached (the tutor's
        hint); what the question gives and the optional steps are never next."""
        done = set(reached)
        return next(
            (
                q
                for k, q in self.quantities.items()
                if k not in done and not q.given and not q.optional
            ),
            None,
        )

    # ----- the problem as a working names it: views of the quantities, nothing worked out ------

    @property
    def equation(self) -> sp.Expr | None:
        """The equation in t of the shape's surface (left minus right), None when it has none."""
        return self.get("equation")

    @property
    def crossing_items(self) -> tuple:
        """Every crossing of the line with the shape (none for a problem without crossings)."""
        return self.crossings.items if self.crossings is not None else ()

    @property
    def plane(self) -> Plane | None:
        shape = self.shape
        return shape if isinstance(shape, Plane) else self.solution.problem.get("mirror")

    @property
    def noun(self) -> str:
        """The shape's name in a sentence ('sphere', a mirror's own)."""
        return noun(getattr(self.shape, "kind", None))

    @property
    def box(self) -> Box | None:
        return self.shape if isinstance(self.shape, Box) else None

    @property
    def sphere(self) -> Sphere | None:
        shape = self.shape
        return shape if isinstance(shape, Sphere) else self.solution.problem.get("sphere")

    @property
    def sided(self) -> bool:
        """A surface the ray crosses from its front or its back, whose side is asked (a plane)."""
        return "side" in self or ("n·v" in self and "R" not in self)

    @property
    def missed(self) -> bool:
        """The ray never reaches the shape (read from ``Crossings.fate()``)."""
        return self.fate() in ("misses", "parallel", "behind")

    @cached_property
    def names(self) -> dict[str, Any]:
        """The values of the names a working uses (P0, v, C, r, n, L, R, P and a shape's own
        steps); n a plane's own coefficients, P the hit where the graph has no P of its own."""
        keys = ("P0", "v", "C", "r", "n", "L", "R", "P", *sorted(DERIVED))
        names: dict[str, Any] = {k: self.get(k) for k in keys if k in self}
        if "R" not in self and "n" not in names and self.raw_normal() is not None:
            names["n"] = self.raw_normal()  # a plane's own coefficients, as the notes use them
        found = self.crossings
        if "P" in names or found is None or not found.items:
            return names
        if isinstance(self.shape, Sphere):
            if self.get("first") is not None:
                names["P"] = self.get("first")
        else:
            events = [c for c in found.items if c.event.value in ("enter", "leave", "touch")]
            names["P"] = (events or found.items)[0].point
        return names

    @property
    def t_values(self) -> tuple[sp.Expr, ...]:
        """Every t the working may find: the crossings', and ``t tried`` (a box's face planes,
        a cylinder's caps)."""
        ts = self.get("t", ())
        if "t tried" in self:
            ts = sorted(set(ts) | set(self.get("t tried")), key=lambda t: t.evalf(30))
        return tuple(ts)

    @property
    def points(self) -> tuple[Vec3, ...]:
        """Where the line meets the object (``points tried`` where the shape's working visits
        more)."""
        if "P − C" in self:
            return (self.get("P"),)
        return tuple(self.get("points tried", self.get("points", ())))

    @property
    def first(self) -> Vec3 | None:
        return self.get("P" if "P − C" in self else "first")

    def faces(self) -> list[tuple[int, sp.Expr]]:
        return self.box.faces() if self.box is not None else []

    def equations_xyz(self, xyz: Vec3) -> list[sp.Expr]:
        """The object's equations in x, y, z (each left minus right): its surface function, its
        faces, or the surfaces the shape says it lies on (``surface_equations``: a cylinder's
        side and caps, a triangle's plane)."""
        out = [s.value_at(xyz) for s in (self.plane, self.sphere) if s is not None]
        own = getattr(self.shape, "surface_equations", None)
        out += list(own(xyz)) if callable(own) else []
        return out + [xyz[i] - v for i, v in self.faces()]


def graph_of(solution: Solution) -> Graph:
    """The solution graph of any solved problem: the defaults from its ray and its crossings,
    then the quantities its kind adds (``Kind.graph`` in the registry, when it has one). Built
    once per solution and kept with it (the answer checker, the working checker and the tutor
    read the same graph; nothing changes a graph once built)."""
    kept = vars(solution).get("_graph")
    if kept is not None:
        return kept
    g = _build(solution)
    object.__setattr__(solution, "_graph", g)  # a frozen Solution: kept beside its fields
    return g


def _build(solution: Solution) -> Graph:
    from .. import problems, registry

    problem, result = solution.problem, solution.result
    g = Graph(solution)
    g.ray, g.shape = problem.get("ray"), registry.shape_in(problem)
    own = registry.SHAPES.get(getattr(g.shape, "kind", None))
    g.own, g.words = own, (own.words if own is not None else None)
    g.crossings = getattr(result, "crossings", None)
    if g.ray is not None:
        _ray(g)
    if g.crossings is not None:
        _crossings(g)
    if problem.get("direction") is not None or getattr(result, "reflected", None) is not None:
        _reflection(g, problem, result)
    if hasattr(result, "unit_normal"):
        _normal(g, problem, result)
    kind = problems.of(solution.kind)
    asked = kind.answer.asked
    for name in ("entry", "exit", "Δ"):  # steps only where the question asks for them
        q = g.quantities.get(name)
        if q is not None and name not in asked:
            g.quantities[name] = replace(q, optional=True)
    if kind.graph is not None:
        kind.graph(g)
    return g


def _ray(g: Graph) -> None:
    ray = g.ray
    g.add("P0", ray.origin, given=True)
    g.add("v", ray.direction, given=True)
    g.add("P(t)", ray.origin + ray.direction * T, ("P0", "v"), lambda q: q("P0") + q("v") * T)
    norm2 = simplest(ray.direction.norm2())
    g.add("‖v‖²", norm2, ("v",), lambda q: simplest(q("v").norm2()), optional=True)
    dot = simplest(ray.origin.dot(ray.direction))
    g.add("P0·v", dot, ("P0", "v"), _dot("P0", "v"), optional=True)
    for name, attr in (("C", "centre"), ("r", "radius")):
        g.add(name, getattr(g.shape, attr, None), given=True)
    surface = getattr(g.shape, "value_at", None)
    if surface is None:
        return
    equation = surface(ray.origin + ray.direction * T)
    g.quadratic(equation, ("P(t)",), lambda q: sp.expand(surface(q("P(t)"))))


def _dot(a: str, b: str):
    return lambda q: simplest(q(a).dot(q(b)))


def _coefficient(i: int):
    """a, b or c of an equation in t, None when it is no quadratic (a student's 3t = 2)."""

    def coefficient(q) -> sp.Expr | None:
        poly = sp.Poly(q("equation"), T)
        return poly.all_coeffs()[i] if poly.degree() == 2 else None

    return coefficient


def _disc(q) -> sp.Expr:
    return discriminant(q("a"), q("b"), q("c"))


def _at(ts: tuple, coords: Vec3) -> tuple[Vec3, ...]:
    return tuple(coordinates_at(coords, t) for t in ts)


def first_ahead(ts: Iterable[sp.Expr], points: Iterable[Vec3]) -> Vec3 | None:
    """The point of the smallest t ≥ 0 (where a ray with these crossings first meets the
    shape), or None when every t is behind the start."""
    ahead = [(order_key(t), p) for t, p in zip(ts, points, strict=False) if sign(t) >= 0]
    return min(ahead, key=lambda tp: tp[0])[1] if ahead else None


def _first_of(q) -> Vec3 | None:
    return first_ahead(q("t"), q("points"))


def _crossings(g: Graph) -> None:
    found = g.crossings
    ts = tuple(c.t for c in found.items)
    after = ("equation",) if "equation" in g else ("P(t)",)
    g.add("t", ts, after)
    g.add("points", tuple(c.point for c in found.items), ("t", "P(t)"), _points)
    first = found.first_hit
    g.add("first", first.point if first is not None else None, ("t", "points"), _first_of)
    g.add("fate", found.fate(), ("t",))
    sides = [c for c in found.items if c.event in (Event.FRONT, Event.BACK)]
    normal = getattr(g.shape, "normal", None)
    if sides and isinstance(normal, Vec3) and g.ray is not None:
        g.add("n·v", simplest(normal.dot(g.ray.direction)), ("v",), _n_dot_v(normal))
        side = "front" if sides[0].event is Event.FRONT else "behind"
        g.add("side", side, ("n·v",), _side)
    for name, event in (("entry", Event.ENTER), ("exit", Event.LEAVE)):
        c = next((c for c in found.items if c.event is event), None)
        if c is not None:
            g.add(name, c.point, ("t", "P(t)"))
            g.add(f"{name} part", c.part, (name,), optional=True)


def _points(q) -> tuple[Vec3, ...]:
    return _at(q("t"), q("P(t)"))


def _n_dot_v(normal: Vec3):
    return lambda q: simplest(normal.dot(q("v")))


def _side(q) -> str | None:
    s = sign(q("n·v"))
    return "front" if s < 0 else "behind" if s > 0 else None


def _reflection(g: Graph, problem: dict, result: Any) -> None:
    if "v" not in g:
        g.add("v", problem.get("direction"), given=True)
    hit = getattr(result, "hit", None)
    if hit is not None:
        g.add("P", hit.point, ("first",) if "first" in g else ())
    g.add("n", result.normal, ("P",) if "P" in g else ())
    g.add("L", result.light, ("v",), lambda q: unit_vec(-q("v")))
    g.add("n·L", result.n_dot_l, ("n", "L"), _dot("n", "L"))
    g.add("R", result.reflected, ("n", "L", "n·L"), _reflected)


def _reflected(q) -> Vec3:
    return reflection(q("n"), q("L"), q("n·L"))


def _normal(g: Graph, problem: dict, result: Any) -> None:
    sphere = problem["sphere"]
    g.add("C", sphere.centre, given=True)
    g.add("r", sphere.radius, given=True)
    g.add("P", problem["point"], given=True)
    g.add("P − C", result.normal, ("P", "C"), lambda q: q("P") - q("C"))
    g.add("n", result.unit_normal, ("P − C", "r"), lambda q: simplest_vec(q("P − C") / q("r")))
