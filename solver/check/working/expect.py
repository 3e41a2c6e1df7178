"""What a named value in a working should be: the true value (from the facts) and the value the
student's own earlier lines give (follow-through), for each name a chain can start with."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from ...core.crossings import Event
from ...core.exact import T, same, sign, simplest, unit_vec
from ...core.raylines import P
from ...core.reflect import reflection
from ...core.vector import AXES, Vec3
from ...core.working import Applied, Sym
from ...parse.working import DERIVED, T_ENTRY, T_EXIT
from ..graph import first_ahead
from ..why import shortened
from .state import DISCRIMINANT, PRODUCTS, State, X, Y, Z

Value = sp.Expr | Vec3


@dataclass(frozen=True)
class Expect:
    """What the members of a chain must equal.

    ``what``: the head as sentences show it. ``true``: values true of the problem. ``own``: values
    the student's earlier lines give, each with its line. ``multiples``: 'positive' or 'any' when a
    multiple of a true value counts too (a normal to a plane). ``target``: where the chain's value
    is remembered ('n', ('coord', 0), ('quantity', n·v) …). ``kind``: which slips to look for.
    """

    what: Any
    step: str
    true: tuple[Value, ...] = ()
    own: tuple[tuple[Value, int | None], ...] = ()
    multiples: str = ""
    target: Any = None
    kind: str = "value"


def _own(state: State, name: str) -> tuple[tuple[Value, int | None], ...]:
    stated = state.names.get(name)
    return ((stated.value, stated.line),) if stated is not None else ()


def _vec(value: Any) -> Vec3 | None:
    return value if isinstance(value, Vec3) else None


def multiple_of(value: Value, ref: Value, how: str) -> bool:
    """value = k·ref with k > 0 ('positive') or k ≠ 0 ('any')."""
    if not how or not isinstance(value, Vec3) or not isinstance(ref, Vec3) or ref.is_zero():
        return False
    if any(c.free_symbols for c in (*value, *ref)):
        return False
    if value.is_zero() or not value.cross(ref).is_zero():
        return False
    k = sign(simplest(value.dot(ref)))
    return k > 0 or (how == "any" and k != 0)


#: the question's givens a chain may name, and the step each is
_GIVEN = {"v": "direction", "P0": "start", "C": "centre", "r": "radius"}


def for_label(name: str, arg: Any, has_t: bool, state: State, role: str = "") -> Expect | None:
    """The expectation for a chain ``name = …`` (``arg``: the value in P(…)); None for t."""
    facts = state.facts
    if name == "t":
        return None
    if name in AXES:
        return _axis(AXES.index(name), has_t, state) if facts.ray is not None else None
    if name in ("P", "Q"):
        if arg is not None and not getattr(arg, "free_symbols", None):
            return _point_at(arg, state)
        if has_t or arg is not None:
            return _parametric(state)
        return point(state, role or "point", Sym(name))
    if name == "n":
        return normal(state)
    if name == "L":
        return light(state)
    if name == "R":
        return reflected(state)
    if name in ("a", "b", "c", "Δ"):
        return _coefficient(name, state)
    if name in _GIVEN or name in DERIVED:  # the question's givens, a shape's own steps (w⊥, AB)
        true = facts.value(name)
        if true is None:
            return None
        what = Sym(name, vector=isinstance(true, Vec3))
        return Expect(
            what, _GIVEN.get(name, "derived"), (true,), _own(state, name), target=name, kind=name
        )
    if "_" in name:
        base, axis = name.split("_")
        vec = _vec(facts.names.get(base))
        if vec is None:
            return None
        i = AXES.index(axis)
        own = _own(state, base)
        return Expect(
            Sym(name),
            "direction",
            (vec[i],),
            tuple((v[i], line) for v, line in own if isinstance(v, Vec3)),
        )
    return None


def _one(value: Any) -> tuple:
    return (value,) if value is not None else ()


def _mine(value: Any, line: int | None) -> tuple:
    """The student's own value and its line, when both are known."""
    return ((value, line),) if value is not None and line is not None else ()


def _axis(i: int, has_t: bool, state: State) -> Expect:
    """x = 1 + t (the ray's coordinate) or x = 5/3 (a coordinate of the point at the t found)."""
    what = Sym(AXES[i])
    if has_t or not (state.t_values() or state.facts.t_values):
        true, own = state.coordinates(own=False), state.coordinates(own=True)
        return Expect(
            what,
            "parametric",
            _one(true[i] if true is not None else None),
            _mine(own[i] if own is not None else None, _ray_line(state)),
            target=("coord", i),
            kind="coordinate-t",
        )
    true = tuple(p[i] for p in state.facts.points)
    points, line = state.own_points()
    own = tuple((p[i], line) for p in points)
    return Expect(what, "point", true, own, target=("point-coord", i), kind="coordinate")


def _ray_line(state: State) -> int | None:
    return state.coords.line if state.coords is not None else None


def _point_at(arg: sp.Expr, state: State) -> Expect:
    """P(2/3) = …: the ray's point at that t. At a decimal t of theirs for a root (P(0.67)) it
    is the point they take for the answer: the true point at the root is right; and when that
    t passed as rounded, the point at it is rounded too early (theirs, from the t's line)."""
    true, own = _one(state.at(arg, own=False)), state.at(arg, own=True)
    mine = _mine(own, _ray_line(state))
    root = _root_for(arg, state)
    if root is not None and state.tvals is not None:
        at_root = _one(state.at(root, own=False))
        if state.tvals.line in state.rounded_lines:
            true, mine = at_root, _mine(own, state.tvals.line)
        else:  # a t off in its last digit: its point, or the true one worked from the root
            true = (*true, *at_root)
    return Expect(Applied(P, arg), "point", true, mine, target=("point", arg), kind="point")


def _root_for(arg: sp.Expr, state: State) -> sp.Expr | None:
    """The root a t of the student's stands for, when it is that root rounded or cut short (as
    a point rounded too early is found in an answer), or one unit out in its last place
    (:func:`solver.check.why.shortened`)."""
    if not any(same(arg, t) for t in state.t_values()):
        return None
    return shortened(arg, state.facts.t_values, near=True)


def _parametric(state: State) -> Expect:
    true, own = state.coordinates(own=False), state.coordinates(own=True)
    mine = _mine(own, _ray_line(state))
    return Expect(Applied(P, T), "parametric", _one(true), mine, target="coords", kind="parametric")


def point(state: State, role: str, what: Any = None) -> Expect:
    """A point the working names: where the line meets the object, the first hit, the start,
    or where the ray enters or leaves a box."""
    facts = state.facts
    what = what if what is not None else Sym("P")
    own: list[tuple[Value, int | None]] = []
    if role == "start":
        true: tuple[Value, ...] = _one(facts.get("P0"))
        own.extend(_own(state, "P0"))
    elif role == "first":
        true = (facts.first,) if facts.first is not None else ()
        own.extend(_own_first(state))
    elif role in ("entry", "exit") and ("entry" in facts or "exit" in facts):
        true = (facts.get(role),) if role in facts else ()
        own.extend(own_point(state, role))  # P(t_in) on their own ray
    elif role == "touch" and facts.crossings is not None:  # where the line only touches
        true = tuple(c.point for c in facts.crossings.items if c.event is Event.TOUCH)
    else:
        true = facts.points
        points, line = state.own_points()
        own.extend((p, line) for p in points)
    step = {"start": "start", "first": "first", "entry": "entry-exit", "exit": "entry-exit"}
    return Expect(
        what,
        step.get(role, "point"),
        true,
        tuple(own),
        target=("point", None),
        kind=f"point-{role}" if role != "point" else "point",
    )


def at_point(what: str, expr: sp.Expr, state: State) -> Expect:
    """An expression in x, y, z worked out at the point just found (``x + y = 2 ≤ 4``, a
    triangle's inside test): its value at each point the working may find (where the line meets
    the object, or the plane it tries) and at the student's own points (at their own t on their
    own ray, or as they stated them)."""
    xyz = (X, Y, Z)

    def at(p: Vec3) -> sp.Expr:
        return simplest(expr.subs(dict(zip(xyz, p, strict=True))))

    facts = state.facts
    found = [*facts.points, *(state.at(t, own=False) for t in facts.t_values)]
    true = tuple(dict.fromkeys(at(p) for p in found if isinstance(p, Vec3)))
    points, line = state.own_points()
    own = [(at(p), line) for p in points]
    own += [(at(s.value[1]), s.line) for s in state.points[-1:] if isinstance(s.value[1], Vec3)]
    return Expect(what, "location", true, tuple(own))


def own_point(state: State, role: str) -> list[tuple[Value, int | None]]:
    """The student's own entry (or exit) point: P(t_in) (P(t_out)) on their own ray."""
    for name in T_ENTRY if role == "entry" else T_EXIT:
        stated = state.names.get(name)
        point = state.at(stated.value) if stated is not None else None
        if point is not None:
            return [(point, stated.line)]  # type: ignore[union-attr]
    return _slipped_points(state)


def _slipped_points(state: State) -> list[tuple[Value, int | None]]:
    """The points the student worked out at a t of theirs already marked wrong (t = 5, then
    P(5) = (3, 2, 1)), latest first: a point said after it follows from that slip."""
    slipped = [t for s in state.t_seen if s.line in state.wrong_lines for t in s.value]
    return [
        (s.value[1], s.line)
        for s in reversed(state.points)
        if s.value[0] is not None and any(same(s.value[0], t) for t in slipped)
    ]


def _own_first(state: State) -> list[tuple[Value, int | None]]:
    """The point the student's own t values put first: the smallest t ≥ 0."""
    points, line = state.own_points()
    first = first_ahead(state.own_ts()[0], points) if points else None  # type: ignore[index]
    return [(first, line)] if first is not None else []


def _own_hits(state: State) -> list[tuple[Vec3, int | None]]:
    """The points the student's own working takes as the hit, latest first: P = …, a point
    said to be met first (or hit), and the point of their own first t."""
    out: list[tuple[Vec3, int | None]] = []
    stated = state.names.get("P")
    if stated is not None and isinstance(stated.value, Vec3):
        out.append((stated.value, stated.line))
    for role, claim in reversed(state.claims):
        if role in ("first", "hit", "enter") and isinstance(claim.value, Vec3):
            out.append((claim.value, claim.line))
    out += [(v, line) for v, line in _own_first(state) if isinstance(v, Vec3)]
    return out


def normal(state: State) -> Expect:
    """n: the plane's coefficients (or any positive multiple), a mirror's normal or its unit
    vector (either sign), P − C or (P − C)/r on a sphere (at the student's own hit point too)."""
    facts = state.facts
    raw = facts.raw_normal()
    true: list[Value] = [raw] if raw is not None else []
    unit = _vec(facts.names.get("n"))
    if unit is not None and unit not in true:
        true.append(unit)
    own: list[tuple[Value, int | None]] = []
    if facts.sphere is not None:  # P − C and the sphere's own unit normal at their own hit
        for point, line in _own_hits(state):
            own += [(point - facts.sphere.centre, line), (facts.sphere.normal_at(point), line)]
        how = ""
    elif not true and hasattr(facts.shape, "normal_at"):  # a cylinder's: no n in its graph
        true = _normals(facts.shape, [c.point for c in facts.crossing_items])
        own += [
            (v, line) for point, line in _own_hits(state) for v in _normals(facts.shape, [point])
        ]
        how = ""
    else:
        how = "positive" if facts.sided else "any"
    mine = _own(state, "n")
    own.extend(mine)  # and their n made a unit vector: n = (2, 1, 0), then (2/√5, 1/√5, 0)
    own += [(unit_vec(v), line) for v, line in mine if isinstance(v, Vec3) and not v.is_zero()]
    return Expect(Sym("n", vector=True), "normal", tuple(true), tuple(own), how, "n", "normal")


def _normals(shape: Any, points: list[Vec3]) -> list[Value]:
    """The shape's normals at these points (each once): the unit one and the one before it is
    made unit (P less its foot on a cylinder's axis, a cap's u)."""
    out: list[Value] = []
    for point in points:
        for normal in (
            shape.normal_at(point),
            getattr(shape, "raw_normal_at", shape.normal_at)(point),
        ):
            if normal not in out:
                out.append(normal)
    return out


def light(state: State) -> Expect:
    """L = −v/‖v‖, towards the light (from the student's v too, as the graph works it out)."""
    facts = state.facts
    v, true = facts.get("v"), _vec(facts.get("L"))
    if true is None and isinstance(v, Vec3):
        true = unit_vec(-v)
    own = []
    mine = state.names.get("v")
    if mine is not None and isinstance(mine.value, Vec3):
        redo = state.follow("L", "v") if "L" in facts else unit_vec(-mine.value)
        own.append((redo, mine.line))
    own.extend(_own(state, "L"))
    return Expect(Sym("L", vector=True), "light", _one(true), tuple(own), "", "L", "light")


def reflected(state: State) -> Expect:
    """R = 2(n·L)n − L: the true R, and R from the student's own n, L and n·L."""
    true = _vec(state.facts.get("R"))
    own = []
    n, L = state.value("n"), state.value("L")
    if isinstance(n, Vec3) and isinstance(L, Vec3) and state.units():
        # R from an n or L that is not a unit vector is a slip of its own (marked once)
        nl = state.quantities.get(PRODUCTS["n·L"])
        lines = [s.line for k, s in state.names.items() if k in ("n", "L")]
        lines += [nl.line] if nl is not None else []
        if true is not None:  # the graph's R from their own n, L and n·L
            redo = state.follow("R", "n", "L", "n·L")
        else:  # a problem with no R of its own: the notes' formula with their values
            redo = reflection(n, L, nl.value if nl is not None else None)
        own.append((redo, max(lines) if lines else None))
    own.extend(_own(state, "R"))  # the student's own R again
    return Expect(Sym("R", vector=True), "reflected", _one(true), tuple(own), "", "R", "reflected")


def _coefficient(name: str, state: State) -> Expect:
    """a, b, c or Δ = b² − 4ac of the latest quadratic (the student's, and the true one)."""
    line = state.equation.line if state.equation is not None else None
    true, own = state.coefficients(own=False).get(name), state.coefficients(own=True).get(name)
    kept = ("quantity", DISCRIMINANT) if name == "Δ" else name  # a miss may follow from Δ
    return Expect(Sym(name), "coefficients", _one(true), _mine(own, line), target=kept)


def for_expression(what: str, true: Value | None, own: Value | None, key: Any) -> Expect:
    """A chain whose head is an expression (n·v, ‖v‖², b² − 4ac): its own value in the facts,
    and with the student's values."""
    step = "value"
    if key is not None and key.is_Mul and all(a.is_Symbol for a in key.args):
        step = "dot"
    elif key is not None and key.is_Pow and str(key.base).startswith("‖"):
        step = "norm"
    return Expect(
        what,
        step,
        _one(true),
        _one((own, None) if own is not None else None),
        target=("quantity", key) if key is not None else None,
        kind="expression",
    )


def own_plane_t(state: State) -> tuple[Value, int] | None:
    """The graph's ``t plane`` (a triangle's n·(A − P0)/(n·v)) from the student's own n·v or
    n·(A − P0) (the true one for a part they did not write) after a slip in them or in their
    n, and the first wrong line among those."""
    parts = ("n·v", "n·(A − P0)")
    stated = [k for k in parts if PRODUCTS[k] in state.quantities]
    if "t plane" not in state.facts or not stated:
        return None
    lines = [state.quantities[PRODUCTS[k]].line for k in stated]
    lines += [state.names["n"].line] if "n" in state.names else []
    slips = sorted(n for n in lines if n in state.wrong_lines)
    mine = state.follow("t plane", *parts)
    return (mine, slips[0]) if slips and mine is not None else None
