"""What the ray does, claimed in words: it misses (``no intersection``), the whole line lies in
the plane, it crosses or just touches the shape, its points are behind its start. Each is judged
against the problem's crossings (``Crossings.fate()``) and, with follow-through, against the
student's own values (a miss from their equation with no real root, or their own b² − 4ac)."""

from __future__ import annotations

from ...core.exact import order_key, real_roots, sign, simplest
from ...parse.answer import vocabulary as V
from ...parse.working import Line
from ..points import touches
from . import subjects as S
from .facts import DISCRIMINANT
from .findings import Finding, right, wrong
from .state import State, Stated

BEHIND = V.MEANINGS["behind"]


def miss(number: int, state: State) -> Finding:
    facts = state.facts
    state.claims.append(("miss", Stated(None, number, "no intersection")))
    if facts.missed:  # what the ray does, from Crossings.fate()
        return right("follows-true", "status")
    if state.tvals is not None and not any(sign(t) >= 0 for t in state.t_values()):
        return right("follows-own", "status", line=state.tvals.line)
    if state.equation is not None and not _real(state):
        return right("follows-own", "status", line=state.equation.line)
    disc = state.quantities.get(DISCRIMINANT)  # their own b² − 4ac, once they have worked it out
    latest = state.equation.line if state.equation is not None else 0
    if disc is not None and disc.line >= latest and sign(simplest(disc.value)) < 0:
        return right("follows-own", "status", line=disc.line)
    met = facts.graph.get("points", ())  # where the line meets it, not the planes it tries
    where = facts.first or (met[0] if met else None)
    if where is None:
        return right("note", "status")  # a mirror problem has nothing to miss
    return wrong("miss-wrong", "status", point=where, shape=facts.noun)


def contained(number: int, state: State) -> Finding:
    """ "The whole line lies in the plane": what the ray does (``Crossings.fate()``), or an
    equation of theirs true for every t (0 = 0)."""
    state.claims.append(("contained", Stated(None, number, "the line lies in the plane")))
    if state.facts.graph.fate() == "lies-in":
        return right("follows-true", "status")
    eq = state.equation
    if eq is not None and sign(simplest(eq.value.expr)) == 0:
        return right("follows-own", "status", line=eq.line)
    return wrong("contained-wrong", "status")


def _real(state: State) -> bool:
    roots = real_roots(state.equation.value.expr)  # type: ignore[union-attr]
    return bool(roots) and any(sign(r) >= 0 for r in roots)


def cross(number: int, state: State) -> list[Finding]:
    """ "The ray crosses (passes through) the sphere": wrong where it only touches it, as the
    answer checker marks it (``cross-claimed``); right from the student's own two roots."""
    state.claims.append(("cross", Stated(None, number, "crosses")))
    found = state.facts.graph.crossings
    items = found.items if found is not None else ()
    if not touches(items):
        return []  # the points it gives are judged as points
    if state.tvals is not None and len(state.t_values()) > 1:
        return [right("follows-own", "status", line=state.tvals.line)]
    at = items[0]
    return [wrong("cross-claimed", "status", point=at.point, t=at.t, shape=state.facts.noun)]


def touch(number: int, state: State) -> Finding:
    facts = state.facts
    state.claims.append(("touch", S.said_point(number, state)))
    found = facts.graph.crossings
    if found is not None and touches(found.items):
        return right("follows-true", "status")
    if state.tvals is not None and len(state.t_values()) == 1 and not facts.sided:
        return right("follows-own", "status", line=state.tvals.line)
    items = found.items if found is not None else ()  # not the face planes a box tries
    ahead = tuple(c.point for c in items if c.ahead)
    if ahead or not items:  # what the ray itself meets; or, a mirror's, the graph's points
        met = ahead or tuple(facts.graph.get("points", ()))
        if met:
            return wrong("touch-wrong", "status", points=met, shape=facts.noun)
        return wrong("touch-wrong-none", "status", shape=facts.noun)
    points = tuple(c.point for c in items)  # the line's, all behind the ray's start
    return wrong("touch-wrong-behind", "status", points=points, shape=facts.noun)


def behind_start(line: Line, state: State) -> Finding:
    said = next((w for w in line.words if w in BEHIND), "")
    ts = S.subject_ts(line, state, said)
    if ts and all(sign(t) < 0 for t in ts):
        return right("follows-true", "status")
    t = max(ts, key=order_key) if ts else None
    if S.named_ts_of(line, state, said):  # "t = 2.5 is behind the start": that t
        return wrong("not-behind-one", "status", code="not-behind", t=t)
    return wrong("not-behind", "status", t=t)
