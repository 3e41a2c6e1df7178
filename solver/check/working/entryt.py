"""``t_in = 5``, ``t_out = 7``: the t at which the line enters the box (the largest entry t) and
leaves it (the smallest exit t). True of the problem, or following from a t the student's own
lines found (after a slip in that t, marked once, its t_out follows)."""

from __future__ import annotations

from typing import Any

from ...core.exact import same
from ...core.vector import Vec3
from ...parse.working import T_ENTRY, Chain, Line, places_of
from .chains import evaluate, symbols
from .facts import State, Stated
from .findings import Finding, right, wrong
from .numbers import agrees


def role_of_t(name: str) -> str:
    return "entry" if name in T_ENTRY else "exit"


def true_t(state: State, role: str) -> Any:
    """The problem's t at its entry (or exit) point, from the graph."""
    graph = state.facts.graph
    point = graph.get(role) if role in graph else None
    found = graph.crossings
    if not isinstance(point, Vec3) and found is not None and len(found.items) == 1:
        point = found.items[0].point  # a touch: it enters and leaves at one point
    if not isinstance(point, Vec3):
        return None
    return next((t for t in state.facts.t_values if same(state.at(t, own=False), point)), None)


def judge_entry_t(chain: Chain, line: Line, number: int, state: State) -> list[Finding]:
    name = chain.label.name  # type: ignore[union-attr]
    role = role_of_t(name)
    span = chain.members[-1]
    found = evaluate(line, span, state)
    if len(found) != 1 or isinstance(found[0], Vec3) or symbols(found):
        return [wrong("mixed-equation", "entry-exit", given=chain.text)]
    value = found[0]
    state.names[name] = Stated(value, number, span.text)
    true = true_t(state, role)
    if true is not None and agrees(value, true, places_of(line, span)):
        return [right("follows-true", "entry-exit")]
    own = next((s for s in state.t_seen if any(same(value, t) for t in s.value)), None)
    if own is not None and own.line in state.wrong_lines:
        return [right("follows-own", "entry-exit", line=own.line)]
    if true is None:
        return [right("note", "entry-exit")]  # the problem has no such t (a miss)
    return [wrong(f"t-{role}-wrong", "entry-exit", name=name, right=true, given=value)]
