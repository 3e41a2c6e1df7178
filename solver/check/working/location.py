"""Where a point is, claimed in words: outside, inside, on the box (or the sphere), on an edge or
at a corner; on the face it is said to be on (``which is the plane z = 0``); and the faces that
face the ray (``it could hit the box at x = 5 or y = 4``)."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.entities import Ray
from ...core.exact import sign, simplest
from ...core.vector import AXES, Vec3
from ...core.working import Listing, Sym, eq
from ...parse.working import Chain, Line
from . import subjects as S
from .findings import Finding, right, wrong
from .state import State
from .values import evaluate


def location(where: str, line: Line, clause: Line, state: State, word: str) -> Finding:
    """Outside, inside, on the box (or the sphere), on an edge or at a corner."""
    point, facts = S.subject_point(line, state, clause, word), state.facts
    if not isinstance(point, Vec3):
        return right("note", "location")
    actual = S.where(point, facts)
    if actual is None:
        return right("note", "location")
    ok = (
        where == actual
        or (where == "on" and actual in ("on", "edge", "corner"))
        or (where == "edge" and actual == "corner")
    )
    if ok:
        return right("follows-true", "location")
    shape = "" if facts.box is not None else "sphere-"  # the words name the object's shape
    return wrong(f"location-{shape}{actual}", "location", point=point)


def on_faces(line: Line, state: State) -> list[Finding]:
    """P(5) = (3.5, 8, 0) which is the plane z = 0: the point's z is 0."""
    out = []
    point = None
    for part in line.parts:
        if not isinstance(part, Chain):
            continue
        value = evaluate(line, part.members[-1], state)[0]
        if part.label is not None and part.label.name in AXES and point is not None:
            if not isinstance(value, Vec3) and not value.free_symbols:
                i = AXES.index(part.label.name)
                if sign(simplest(point[i] - value)) != 0:
                    out.append(
                        wrong("not-on-face", "location", point=point, face=eq(Sym(AXES[i]), value))
                    )
        elif isinstance(value, Vec3) and not any(c.free_symbols for c in value):
            point = None if state.restates(value) else value  # "along (1, −1, 0) off y = 0"
    return out


def facing(line: Line, roles: dict[int, str], state: State) -> list[Finding]:
    """'it could hit the box at x = 5 or y = 4 or z = −2': the faces that face the ray."""
    faces = []
    for i, part in enumerate(line.parts):
        if roles.get(i) != "facing" or not isinstance(part, Chain) or part.label is None:
            continue
        value = evaluate(line, part.members[-1], state)[0]
        if part.label.name in AXES and not isinstance(value, Vec3) and not value.free_symbols:
            faces.append((AXES.index(part.label.name), value))
    facts = state.facts
    if not faces or facts.box is None or facts.ray is None:
        return []
    true = _facing_faces(facts.ray, facts.box)
    own_v = state.value("v")
    own = _facing_faces(Ray(facts.ray.origin, own_v), facts.box) if _moving(own_v) else true
    given = {(i, simplest(v)) for i, v in faces}
    if given == true:
        return [right("follows-true", "facing")]
    if given == own and "v" in state.names:
        return [right("follows-own", "facing", line=state.names["v"].line)]

    def listing(items: set) -> Listing:
        return Listing(tuple(eq(Sym(AXES[i]), v) for i, v in sorted(items, key=lambda f: f[0])))

    away = {(i, v) for i, v in given if (i, v) not in true}
    return [
        wrong(
            "facing",
            "facing",
            v=facts.ray.direction,
            right=listing(true),
            away=listing(away) if away else listing(given),
        )
    ]


def _facing_faces(ray: Ray, box: Any) -> set[tuple[int, sp.Expr]]:
    """The faces the ray can cross, as the box decides them (the first face plane of each
    axis met after the start: which depends on where the ray starts, not only on v)."""
    return {(f.axis, simplest(f.value)) for f in box.faces_ahead(ray)}


def _moving(v: Any) -> bool:
    return isinstance(v, Vec3) and not v.is_zero()
