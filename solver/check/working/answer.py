"""The final answer a working reaches, as the text ``raysolve check`` reads: the student's own
last point, side, t values, entry and exit, first hit or R, each written as they wrote it (their
decimals kept, since the number rule reads the digits)."""

from __future__ import annotations

from ...core.exact import order_key, same
from ...core.vector import AXES, Vec3
from ...parse.working import Line
from ..graph import first_ahead
from .state import State, Stated, evaluate, symbols


def answer_text(state: State) -> str | None:
    """The answer of the working, or None when it never states one: its pieces are the parts
    the kind's question asks for (its answer form's ``asked``), whatever the kind."""
    from ... import problems

    asked = problems.of(state.facts.solution.kind).answer.asked
    part, build = next((part, build) for part, build in _PIECES if part in asked)
    meets = part in ("hit", "entry", "points", "point")
    miss = _status(state, last=True) if meets else ""
    pieces = [p for p in ([miss] if miss else build(state)) if p]
    said = _meeting(state) if meets and part != "point" and not miss else ""
    if said and not any(said in p for p in pieces):
        pieces.append(said)  # "the ray crosses the sphere at (0, 2, 1)": the claim is marked too
    return ", ".join(dict.fromkeys(pieces)) or None


def _meeting(state: State) -> str:
    """How the working last said the ray meets the shape, as the answer reader reads it:
    'touches' or 'crosses' (it only touches, it goes through), or ''."""
    said = [r for r, _ in state.claims if r in ("touch", "cross")]
    return {"touch": "touches", "cross": "crosses"}[said[-1]] if said else ""


def _claim(state: State, role: str) -> Stated | None:
    found = [s for r, s in state.claims if r == role]
    return found[-1] if found else None


def _status(state: State, last: bool = False) -> str:
    """ "No intersection" (or "the line lies in the plane") when it is the working's last claim;
    ``last``: and no point is stated after it (then it is the whole answer)."""
    claim = _claim(state, "miss") or _claim(state, "contained")
    lines = [s.line for _, s in state.claims] + [s.line for s in _stated_points(state)] * last
    if claim is not None and claim.line >= max(lines, default=0):
        return claim.text
    return ""


def keep_coordinates(line: Line, number: int, state: State) -> None:
    """Keep each coordinate of a point the line gives, with the t it is at (the answer's point,
    when a working gives it a coordinate a line): the x = 7.5 the judge stored, and a z = 0 on a
    line of its own that it read as the plane z = 0 or a face. Before any t, none is kept (a
    box's faces listed)."""
    ts = state.own_ts()
    if ts is None:
        return
    for part in line.chains:
        label = part.label if not part.continued else None
        if label is None or label.name not in AXES or label.arg is not None:
            continue
        stated = state.names.get(label.name)
        if stated is None or stated.line != number:
            if line.words or len(part.members) != 1 or part.relation is not None:
                continue  # "On the plane x = 0:" names a face
            value = evaluate(line, part.members[0], state)[0]
            if isinstance(value, Vec3) or symbols((value,)):
                continue
            stated = Stated(value, number, part.members[0].text)
        t = ts[0][0] if len(ts[0]) == 1 else None
        state.point_coords.append((AXES.index(label.name), ts[1], t, stated))


def _stated_points(state: State) -> list[Stated]:
    """Every point the working states, in the order of its lines, each as (its t or None, the
    point): P = (…), P(t) = (…) at a number t, and x = …, y = …, z = … on lines of their own,
    after the same t (at that t when it is one)."""
    out = [s for s in state.points if s.value[0] is None or not s.value[0].free_symbols]
    group: dict[int, Stated] = {}
    at = None
    for axis, line, t, stated in state.point_coords:
        if (line, t) != at:
            group, at = {}, (line, t)
        group[axis] = stated
        if len(group) == 3:
            parts = [group[i] for i in range(3)]
            text = "(" + ", ".join(p.text for p in parts) + ")"
            point = Vec3(*(p.value for p in parts))
            out.append(Stated((t, point), max(p.line for p in parts), text))
            group = {}
    return sorted(out, key=lambda s: s.line)


def _roots_points(state: State) -> list[str]:
    """The points P(t) at the student's t values (every t line since their last equation: t = 1
    then t = 2), or the points they named."""
    ts = state.t_set or state.t_values()
    if "t tried" in state.facts:  # met on several surfaces (a cylinder's side, its caps)
        ts = tuple(dict.fromkeys(t for s in state.t_seen for t in s.value)) or ts
    ts = state.kept(ts)  # not a cap's plane off its disc
    chosen: dict[int, str] = {}
    for s in _stated_points(state):
        arg = s.value[0]
        for k, t in enumerate(ts if arg is not None else ()):
            if same(arg, t):
                chosen[k] = s.text
    if chosen:
        return [chosen[k] for k in sorted(chosen)]
    hits = [s.text for r, s in state.claims if r == "hit" and s.text]
    return hits or [s.text for s in _last_two(state)]


def _last_two(state: State) -> list[Stated]:
    """The last two points given, each once, where it was last given, and not the point a
    'first …' names again ('A and B, first A': A, B; 'A, W, B, then A and B': A, B)."""
    points = _stated_points(state)
    for role, said in state.claims:
        if role != "first":
            continue
        again = [
            i for i, s in enumerate(points) if s.line == said.line and s.value[1] == said.value
        ]
        if again:
            del points[again[-1]]
    last = {s.text: s for s in points}  # each point where it was last given
    return sorted(last.values(), key=points.index)[-2:]


def _coordinates(state: State) -> str:
    parts = [state.names.get(a) for a in AXES]
    if all(p is not None for p in parts):
        return "(" + ", ".join(p.text for p in parts) + ")"  # type: ignore[union-attr]
    return ""


def _plane(state: State) -> list[str]:
    hits = [s for r, s in state.claims if r == "hit" and s.text]
    given = sorted([*_stated_points(state), *hits], key=lambda s: s.line)
    point = given[-1].text if given else _coordinates(state)  # the last point written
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
    """The points said to be where the line touches, enters and leaves (the exit, unsaid, the
    last point after the entry); without those words, the last two points given, the entry
    first (at the smaller of their t, when both have one), or the one point."""
    roles = (("touch", "touches"), ("entry", "enters"), ("first", "enters"), ("exit", "leaves"))
    said = [_said(state, role, word) for role, word in roles]
    entry = _claim(state, "entry") or _claim(state, "first")
    if entry is not None and not said[0] and not said[3]:  # enters A, then P(6) = B: leaves B
        later = [s for s in _stated_points(state) if s.line > entry.line]
        later = [s for s in later if s.value[1] != entry.value]
        said[3] = f"leaves {later[-1].text}" if later else ""
    if any(said):
        return said
    points = _last_two(state)
    if len(points) == 2 and all(s.value[0] is not None for s in points):
        points.sort(key=lambda s: order_key(s.value[0]))
    if len(points) == 2:
        return [f"enters {points[0].text}", f"leaves {points[1].text}"]
    return [s.text for s in points]


def _sphere(state: State) -> list[str]:
    ends = [_said(state, role, word) for role, word in (("entry", "enters"), ("exit", "leaves"))]
    points = ends if all(ends) else _roots_points(state)  # enters A, leaves B: the two it said
    return [*points, _said(state, "first", "first")]


def _first_hit(state: State) -> str:
    """The point said to be the first hit; else the point at the student's smallest t ≥ 0, or
    the one point the working gives."""
    said = _said(state, "first", "first")
    if said:
        return said
    points = _stated_points(state)
    t = first_ahead(state.t_values(), state.t_values())  # their smallest t ≥ 0
    if t is not None:
        for s in points:
            if s.value[0] is not None and same(s.value[0], t):
                return f"first {s.text}"
    if len({s.text for s in points}) == 1:
        return f"first {points[0].text}"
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
