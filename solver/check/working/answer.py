"""The final answer a working reaches, as the text ``raysolve check`` reads: the student's own
last point, side, t values, entry and exit, first hit or R, each written as they wrote it (their
decimals kept, since the number rule reads the digits)."""

from __future__ import annotations

from ...core.exact import same
from ...core.vector import AXES
from ..graph import first_ahead
from .facts import State, Stated


def answer_text(state: State) -> str | None:
    """The answer of the working, or None when it never states one: its pieces are the parts
    the kind's question asks for (its answer form's ``asked``), whatever the kind."""
    from ... import problems

    asked = problems.of(state.facts.kind).answer.asked
    part, build = next((part, build) for part, build in _PIECES if part in asked)
    miss = _status(state) if part in ("hit", "entry", "points") else ""
    pieces = [p for p in ([miss] if miss else build(state)) if p]
    return ", ".join(dict.fromkeys(pieces)) or None


def _claim(state: State, role: str) -> Stated | None:
    found = [s for r, s in state.claims if r == role]
    return found[-1] if found else None


def _status(state: State) -> str:
    claim = _claim(state, "miss") or _claim(state, "contained")
    if claim is not None and claim.line >= max((s.line for _, s in state.claims), default=0):
        return claim.text
    return ""


def _plain_points(state: State) -> list[Stated]:
    return [s for s in state.points if s.value[0] is None]


def _roots_points(state: State) -> list[str]:
    """The points P(t) at the student's t values (every t line since their last equation: t = 1
    then t = 2), or the points they named."""
    ts = state.kept(state.t_set or state.t_values())  # not a cap's plane off its disc
    chosen: dict[int, str] = {}
    for s in state.points:
        arg = s.value[0]
        if arg is None or arg.free_symbols:
            continue
        for k, t in enumerate(ts):
            if same(arg, t):
                chosen[k] = s.text
    if chosen:
        return [chosen[k] for k in sorted(chosen)]
    hits = [s.text for r, s in state.claims if r == "hit" and s.text]
    return hits or _last_two(state)


def _last_two(state: State) -> list[str]:
    """The last two points given, each once, where it was last given, and not the point a
    'first …' names again ('A and B, first A': A, B; 'A, W, B, then A and B': A, B)."""
    plain = _plain_points(state)
    for role, said in state.claims:
        if role != "first":
            continue
        again = [i for i, s in enumerate(plain) if s.line == said.line and s.value[1] == said.value]
        if again:
            del plain[again[-1]]
    last = {s.text: i for i, s in enumerate(plain)}  # each point where it was last given
    return sorted(last, key=last.__getitem__)[-2:]


def _coordinates(state: State) -> str:
    parts = [state.names.get(a) for a in AXES]
    if all(p is not None for p in parts):
        return "(" + ", ".join(p.text for p in parts) + ")"  # type: ignore[union-attr]
    return ""


def _plane(state: State) -> list[str]:
    points = _plain_points(state)
    point = points[-1].text if points else _coordinates(state)
    if not point:
        hits = [s.text for r, s in state.claims if r == "hit"]
        point = hits[-1] if hits else ""
    out = [point]
    if not point and state.tvals is not None:
        out.append(", ".join(f"t = {t}" for t in state.tvals.text.split(", ")))
    if state.side is not None:
        out.append(state.side.text)
    return out + [_status(state)]


def _said(state: State, role: str, word: str) -> str:
    """The point the student last gave ``role`` (entry, first …), after ``word``; or ''."""
    claim = _claim(state, role)
    return f"{word} {claim.text}" if claim is not None and claim.text else ""


def _box(state: State) -> list[str]:
    roles = (("touch", "touches"), ("entry", "enters"), ("first", "enters"), ("exit", "leaves"))
    return [_said(state, role, word) for role, word in roles]


def _sphere(state: State) -> list[str]:
    return [*_roots_points(state), _said(state, "first", "first")]


def _first_hit(state: State) -> str:
    said = _said(state, "first", "first")
    if said:
        return said
    t = first_ahead(state.t_values(), state.t_values())  # their smallest t ≥ 0
    if t is not None:
        for s in state.points:
            if s.value[0] is not None and same(s.value[0], t):
                return f"first {s.text}"
    return ""


def _named(state: State, name: str) -> str:
    stated = state.names.get(name)
    return f"{name} = {stated.text}" if stated is not None and stated.text else ""


def _reflect(state: State) -> list[str]:
    return [_named(state, "R")]


def _reflect_sphere(state: State) -> list[str]:
    return [_first_hit(state), _named(state, "R")]


def _normal(state: State) -> list[str]:
    seen = state.history.get("n", [])
    texts = list(dict.fromkeys(s.text for s in seen if s.text))
    return [f"n = {t}" for t in texts[-2:]]


#: the pieces of an answer, by the first part the question asks for that is here (where it
#: asks for a hit, an entry or the points, "no intersection" said last is the whole answer)
_PIECES = (
    ("normal", _normal),
    ("hit", _reflect_sphere),
    ("reflected", _reflect),
    ("entry", _box),
    ("point", _plane),
    ("points", _sphere),
)
