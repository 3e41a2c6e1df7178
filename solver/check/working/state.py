"""What the student's lines have said so far (:class:`State`): the values they gave each name,
the equation in t and the t values they reached, the points they found. Later lines are judged
against these (follow-through, as Andes does) as well as against the facts, so one slip is
marked once."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ...core.exact import T, proportional, real_roots, same
from ...core.raylines import coordinates_at
from ...core.vector import AXES, Vec3
from ...parse.values import Term
from ...parse.values import Value as ParsedValue
from ...parse.working import T_ENTRY, T_EXIT, Line, NamedVec, Span, written_of
from ..graph import Graph
from ..values import may_be_unit

#: the quantities the student's P(t) follows from, and the products they may state by name
RAY = ("P(t)", "P0", "v")
PRODUCTS = {"n·L": sp.Symbol("n") * sp.Symbol("L"), "n·v": sp.Symbol("n") * sp.Symbol("v")}
PRODUCTS["n·(A − P0)"] = sp.Symbol("n") * (sp.Symbol("A") - sp.Symbol("P0"))  # a triangle's
#: b² − 4ac (Δ), the key the value a student works out for it is kept under
DISCRIMINANT = sp.Symbol("b") ** 2 - 4 * sp.Symbol("a") * sp.Symbol("c")
#: the names of space a line's values may keep (x, y, z); t is :data:`~solver.core.exact.T`
X, Y, Z = (sp.Symbol(a, real=True) for a in AXES)
XYZ = Vec3(X, Y, Z)


@dataclass(frozen=True)
class Stated:
    """A value and the line (from 1) that gave it."""

    value: Any
    line: int
    text: str = ""
    places: tuple = ()  # the decimal places of each component as written (None: exact)
    written: tuple = ()  # how each component was written (Written), as an answer's are read


@dataclass(frozen=True)
class TEquation:
    """An equation in t as the student wrote it: both sides, and left minus right (expanded)."""

    lhs: sp.Expr
    rhs: sp.Expr
    squares: tuple[tuple[sp.Expr, sp.Expr, int], ...] = ()  # (a, b, copies) of each (a + b)²
    terms: tuple[tuple[sp.Expr, int], ...] = ()  # each top-level term, and its side (1 or −1)

    @property
    def expr(self) -> sp.Expr:
        return sp.expand(self.lhs - self.rhs)


@dataclass
class State:
    facts: Graph  # what is true of the problem: its solution graph
    names: dict[str, Stated] = field(default_factory=dict)
    quantities: dict[sp.Expr, Stated] = field(default_factory=dict)
    coords: Stated | None = None  # the ray P(t) as the student wrote it (a Vec3 in t)
    equation: Stated | None = None  # the latest TEquation
    tvals: Stated | None = None  # the latest t values (a tuple), with their places
    points: list[Stated] = field(default_factory=list)
    last: Any = None  # the last chain's expectation, for a line that starts with '='
    last_value: Any = None  # and its last value
    last_wrong: bool = False  # whether that value carries a slip already marked
    last_scalar: Stated | None = None
    side: Stated | None = None
    history: dict[str, list[Stated]] = field(default_factory=dict)  # every value of each name
    claims: list[tuple[str, Stated]] = field(default_factory=list)  # (role, what was claimed)
    marked: set[str] = field(default_factory=set)  # slips already marked once ('unit')
    rules: Any = None  # the number rule in force (a check.rules.Rules)
    number: int = 0  # the line being judged
    wrong_lines: set[int] = field(default_factory=set)  # lines already marked wrong
    rounded_lines: set[int] = field(default_factory=set)  # lines with a value rounded, not exact
    slipped: list[Stated] = field(default_factory=list)  # values already marked wrong, by line
    t_set: tuple = ()  # every t the t lines since the last equation gave (t = 1, then t = 2)
    t_seen: list[Stated] = field(default_factory=list)  # every t line's values, in order
    carried: str = ""  # the role the line before gave the next line's point ("enters … at")
    point_coords: list[tuple] = field(default_factory=list)  # x = 7.5: (axis, t line, t, Stated)
    intervals: dict[int, Stated] = field(default_factory=dict)  # axis: t ∈ [a, b], as written
    off_shape: Stated | None = None  # the point they said is off it, from their own slip

    def note_interval(self, axis: int, a: sp.Expr, b: sp.Expr, text: str) -> None:
        self.intervals[axis] = Stated((a, b), self.number, text)

    def keep_coordinates(self, line: Line, number: int) -> None:
        """Keep each coordinate of a point the line gives, with the t it is at (the answer's
        point, when a working gives it a coordinate a line): the x = 7.5 the judge stored, and a
        z = 0 on a line of its own that it read as the plane z = 0 or a face. Before any t, none
        is kept (a box's faces listed)."""
        ts = self.own_ts()
        for part in line.chains if ts is not None else ():
            label = part.label if not part.continued else None
            if label is None or label.name not in AXES or label.arg is not None:
                continue
            stated = self.names.get(label.name)
            if stated is None or stated.line != number:
                if line.words or len(part.members) != 1 or part.relation is not None:
                    continue  # "On the plane x = 0:" names a face
                span = part.members[0]
                value = evaluate(line, span, self)[0]
                if isinstance(value, Vec3) or symbols((value,)):
                    continue
                stated = Stated(value, number, span.text, (), written_of(line, span, value))
            t = ts[0][0] if len(ts[0]) == 1 else None  # type: ignore[index]
            self.point_coords.append((AXES.index(label.name), ts[1], t, stated))  # type: ignore[index]

    def slab_ts(self, own: bool = True) -> dict[str, Any]:
        """t_in, t_out (t_enter, t_exit …) as a comparison reads them (t_in > t_out): the box's,
        from the student's own ranges of t when ``own`` (a t_in they stated comes first)."""
        g, mine = self.facts, {"slabs": self.own_slabs()[0]} if own else None
        pairs = ((T_ENTRY, "t_in"), (T_EXIT, "t_out")) if "t_in" in g else ()
        return {n: g.value(key, mine) for names, key in pairs for n in names}

    def own_slabs(self) -> tuple[tuple | None, int | None]:
        """The graph's ``slabs`` with the student's own ranges, and their latest wrong one."""
        true = self.facts.get("slabs")
        if true is None or not self.intervals:
            return true, None
        own = tuple(
            self.intervals[i].value if i in self.intervals else r for i, r in enumerate(true)
        )
        wrong = [s.line for s in self.intervals.values() if s.line in self.wrong_lines]
        return own, max(wrong) if wrong else None

    def units(self) -> bool:
        """Whether the student's n and L are unit vectors, or that slip was already marked
        (after it, their own values are followed through)."""
        wrong = {n for n, s in self.names.items() if s.line in self.wrong_lines}  # marked there
        return "unit" in self.marked or all(self.is_unit(n) for n in {"n", "L"} - wrong)

    def is_unit(self, name: str) -> bool:
        """Whether the student's ``name`` (the problem's, until they state it) is a unit vector
        to the digits it is written to: (0.89, 0, −0.45) is one, as (−0.5, 0.707, −0.5) is."""
        u, stated = self.value(name), self.names.get(name)
        return not isinstance(u, Vec3) or may_be_unit(u, stated.places if stated else ())

    def accepted(self, key: sp.Expr) -> bool:
        """Whether the student stated a name of ``key`` and every one they stated was judged
        right (another right choice, as the normal of the other sign): then what ``key`` is
        worked out from their values is its value, and the problem's is not."""
        stated = [self.names[s.name] for s in key.free_symbols if s.name in self.names]
        exact = all(p is None for s in stated for p in s.places)  # not a decimal to the digits
        return bool(stated) and exact and all(s.line not in self.wrong_lines for s in stated)

    def value(self, name: str, own: bool = True) -> Any:
        """The student's value of a name (when ``own`` and stated), else the true one."""
        if own and name in self.names:
            return self.names[name].value
        return self.facts.names.get(name)

    def own(self, *names: str) -> dict[str, Any]:
        """The student's own values of the graph's quantities ``names``, those their lines
        stated: the ray's P(t), its P0 and v, their t values, n·L, n, L and so on."""
        out: dict[str, Any] = {}
        for name in names:
            if name == "P(t)":
                found = self.coords
            elif name == "t":
                ts = self.own_ts()
                found = Stated(ts[0], ts[1]) if ts is not None else None
            elif name in PRODUCTS:
                found = self.quantities.get(PRODUCTS[name])
            else:
                found = self.names.get(name)
            if found is not None:
                out[name] = found.value
        return out

    def follow(self, name: str, *using: str) -> Any:
        """The graph's ``name`` worked out again from the student's own values of ``using``
        (:meth:`~solver.check.graph.Graph.value`): what a line after a slip should say."""
        return self.facts.value(name, self.own(*using))

    def coordinates(self, own: bool = True) -> Vec3 | None:
        """The ray's P(t): the student's when they wrote one (or P0 + t·v from their own P0
        or v) when ``own``, else the true one."""
        return self.follow("P(t)", *(RAY if own else ()))

    def own_points(self) -> tuple[tuple[Vec3, ...], int | None]:
        """The points at the student's own t values, on their own ray, and the line of those t
        (none when they have found no t)."""
        ts = self.own_ts()
        if ts is None or "points" not in self.facts:
            return (), None
        return tuple(self.follow("points", "t", *RAY)), ts[1]

    def at(self, t: sp.Expr, own: bool = True) -> Vec3 | None:
        coords = self.coordinates(own)
        if coords is None:
            return None
        return coordinates_at(coords, t)

    def t_values(self) -> tuple[sp.Expr, ...]:
        return tuple(self.tvals.value[0]) if self.tvals is not None else ()

    def found_ts(self) -> tuple[sp.Expr, ...]:
        """Every t the working found since its last equation (``t = 4`` then ``t = 34/7``: both),
        else its latest t line's."""
        return self.t_set or self.t_values()

    def previous(self) -> Stated | None:
        """The student's latest equation or t values, whichever came last."""
        options = [s for s in (self.equation, self.tvals) if s is not None]
        return max(options, key=lambda s: s.line) if options else None

    def own_ts(self) -> tuple[tuple[sp.Expr, ...], int] | None:
        """The student's own t values and the line that gave them: their ``t = …`` line, or,
        when they went on without one, the solutions of their latest equation in t (3t = 3
        then P = (2, 0, −2) follows from the 3t = 3 line)."""
        if self.tvals is not None:
            return self.t_values(), self.tvals.line
        eq = self.equation
        if eq is None or not isinstance(eq.value, TEquation) or T not in eq.value.expr.free_symbols:
            return None
        roots = real_roots(eq.value.expr)
        return (roots, eq.line) if roots else None

    def coefficients(self, own: bool = True) -> dict[str, sp.Expr]:
        """a, b, c and Δ = b² − 4ac of the latest quadratic: the graph's, worked out again from
        the student's equation (:meth:`~solver.check.graph.Graph.value`); none when it is not
        a quadratic. Not ``own``: the true ones, in the student's own scaling when theirs is a
        multiple of the notes' (7t² − 62t + 136)."""
        expr = self.equation.value.expr if self.equation is not None else None
        true = self.facts.equation
        if not own and (expr is None or true is None or not proportional(expr, true)):
            expr = true
        g = self.facts
        found = {k: g.value(k, {"equation": expr}) for k in "abc"} if expr is not None else {}
        if not found or None in found.values():
            return {}
        return {**found, "Δ": g.value("Δ", found)}

    def face_sides(self, teq: TEquation, own: bool = True) -> list[tuple]:
        """Each way ``teq`` sets a side to a number (8 − t = 5): (the axes whose coordinate of
        the ray, the student's when ``own``, that side is; the axes of the box's faces at that
        number; the side; the number)."""
        coords, out = self.coordinates(own), []
        for moving, fixed in ((teq.lhs, teq.rhs), (teq.rhs, teq.lhs)) if coords else ():
            if isinstance(fixed, Vec3) or isinstance(moving, Vec3) or fixed.free_symbols:
                continue
            axes = [i for i in range(3) if same(moving, coords[i])]  # type: ignore[index]
            owners = [i for i, v in self.facts.faces() if same(v, fixed)]
            out.append((axes, owners, moving, fixed))
        return out

    def kept(self, ts) -> tuple:
        """``ts`` without the t values the shape's working tries and rejects (a cylinder's cap
        plane met off its disc: ``t tried`` in its graph, not a crossing's t)."""
        g = self.facts
        crossing = g.get("t", ())
        off = [t for t in g.get("t tried", ()) if not any(same(t, u) for u in crossing)]
        return tuple(t for t in ts if not any(same(t, u) for u in off))

    def restates(self, value: Any) -> bool:
        """Whether ``value`` is a vector the question gives (the ray's start or direction, a
        triangle's corner) and no point the ray meets: a sentence with it restates the
        question."""
        g = self.facts
        given = [q.value for q in g.quantities.values() if q.given and isinstance(q.value, Vec3)]
        return any(value == v for v in given) and not any(value == p for p in g.get("points", ()))

    def point_here(self) -> Vec3 | None:
        """The point at the one t the line before stated, where the shape's working visits
        its points one t at a time (``t tried`` in its graph: at t = 4, (P − A)·u = 5)."""
        ts = self.t_values()
        if "t tried" not in self.facts or len(ts) != 1 or self.tvals is None:
            return None
        if self.tvals.line < self.number - 1:
            return None
        return self.at(ts[0])

    def env(self, own: bool = True) -> dict[str, ParsedValue]:
        """Every name's value as the parser takes it: the student's (``own``) or the facts'."""
        values: dict[str, Any] = dict(self.facts.names)
        if own:
            values.update({k: s.value for k, s in self.names.items()})
        values.update(self.coefficients(own))
        values.update({k: v for k, v in self.slab_ts(own).items() if k not in values})
        here = self.point_here()
        if here is not None and "P" not in self.names:
            values["P"] = here
        out: dict[str, ParsedValue] = {}
        for name, value in values.items():
            if isinstance(value, Vec3):
                out[name] = NamedVec(tuple(Term(c) for c in value), name)
            elif isinstance(value, sp.Expr) and not value.free_symbols:
                out[name] = Term(value)
        return out

    def stated(self, own: bool = True) -> dict[sp.Expr, sp.Expr]:
        """The dot products and lengths the student stated (none for the facts)."""
        return {k: s.value for k, s in self.quantities.items()} if own else {}


# ----- a span of a line as values ---------------------------------------------------------------


def evaluate(line: Line, span: Span, state: State, own: bool = True) -> tuple[Any, ...]:
    """The value(s) of ``span`` (two for a span with ±), read with the working's names bound to
    the student's values (or, not ``own``, the problem's); x, y, z and t are left in it."""
    return line.values(span, state.env(own), state.stated(own))


def symbols(values: tuple[Any, ...]) -> set[sp.Symbol]:
    """The symbols (x, y, z, t) left in values."""
    found: set[sp.Symbol] = set()
    for v in values:
        parts = v if isinstance(v, Vec3) else (v,)
        for p in parts:
            found |= p.free_symbols
    return found
