"""What the student's lines have said so far: the values they gave each name, the equation in t
and the t values they reached, the points they found. Later lines are judged against these
(follow-through, as Andes does) as well as against the facts, so one slip is marked once."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ...core.exact import T, sign, simplest, simplest_vec
from ...core.vector import Vec3
from ...parse.values import Term, Value
from .algebra import proportional, real_roots
from .facts import Facts
from .read import NamedVec


@dataclass(frozen=True)
class Stated:
    """A value and the line (from 1) that gave it."""

    value: Any
    line: int
    text: str = ""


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
    facts: Facts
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

    def units(self) -> bool:
        """Whether the student's n and L are unit vectors, or that slip was already marked
        (after it, their own values are followed through)."""
        if "unit" in self.marked:
            return True
        return all(
            not isinstance(u, Vec3) or sign(simplest(u.norm2() - 1)) == 0
            for u in (self.value("n"), self.value("L"))
        )

    def value(self, name: str, own: bool = True) -> Any:
        """The student's value of a name (when ``own`` and stated), else the true one."""
        if own and name in self.names:
            return self.names[name].value
        return self.facts.names.get(name)

    def coordinates(self, own: bool = True) -> Vec3 | None:
        """The ray's P(t): the student's when they wrote one (and ``own``), else the true one."""
        if own and self.coords is not None:
            return self.coords.value
        if own and ("P0" in self.names or "v" in self.names):
            p0, v = self.value("P0"), self.value("v")
            if isinstance(p0, Vec3) and isinstance(v, Vec3):
                return p0 + v * T
        return self.facts.coordinates()

    def at(self, t: sp.Expr, own: bool = True) -> Vec3 | None:
        coords = self.coordinates(own)
        if coords is None:
            return None
        return simplest_vec(Vec3(*(c.subs(T, t) for c in coords)))

    def t_values(self) -> tuple[sp.Expr, ...]:
        return tuple(self.tvals.value[0]) if self.tvals is not None else ()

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

    def quadratic(self, own: bool = True) -> tuple[sp.Expr, sp.Expr, sp.Expr] | None:
        """(a, b, c) of the latest equation in t when it is a quadratic."""
        expr = self.equation.value.expr if self.equation is not None else None
        true = self.facts.equation
        if not own and (expr is None or true is None or not proportional(expr, true)):
            expr = true  # the student's own scaling is as true as the notes' (7t² − 62t + 136)
        if expr is None:
            return None
        if expr is None:
            return None
        poly = sp.Poly(expr, T)
        if poly.degree() != 2:
            return None
        a, b, c = poly.all_coeffs()
        return a, b, c

    def env(self, own: bool = True) -> dict[str, Value]:
        """Every name's value as the parser takes it: the student's (``own``) or the facts'."""
        values: dict[str, Any] = dict(self.facts.names)
        if own:
            values.update({k: s.value for k, s in self.names.items()})
        quad = self.quadratic(own)
        if quad is not None:
            values.update(zip("abc", quad, strict=True))
            values["Δ"] = simplest(quad[1] ** 2 - 4 * quad[0] * quad[2])
        out: dict[str, Value] = {}
        for name, value in values.items():
            if isinstance(value, Vec3):
                out[name] = NamedVec(tuple(Term(c) for c in value), name)
            elif isinstance(value, sp.Expr) and not value.free_symbols:
                out[name] = Term(value)
        return out

    def stated(self, own: bool = True) -> dict[sp.Expr, sp.Expr]:
        """The dot products and lengths the student stated (none for the facts)."""
        return {k: s.value for k, s in self.quantities.items()} if own else {}
