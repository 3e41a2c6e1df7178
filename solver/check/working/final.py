"""The final answer a working reaches, as the pieces the answer checker marks (an
:class:`~solver.parse.answer.Answer`). Where its last line holds only answer claims (points, t
values, labels, a side, "no intersection"), that line's own text read by the answer reader
(:func:`said_answer`): a working ending ``(−2, 1, 0) first, then (−1, 2, 0)`` is marked as
``raysolve check ID '(−2, 1, 0) first, then (−1, 2, 0)'`` is, by construction. Else the claims
its lines built (:func:`final_answer`): the student's own last point, side, t values, entry and
exit, first hit or R, each as their lines read it — its value and its digits as written (the
number rule reads them) — never printed and read again. Its text, for showing, is each piece's
own text after the words that label it (``enters (5, 4, 3)``, ``R = (…)``)."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from ...core.exact import order_key, same
from ...core.vector import AXES, Vec3
from ...parse.answer import Answer, Piece
from ...parse.answer.grammar import parse_answer
from ...parse.answer.written import Written
from ...printing import fmt
from ..graph import first_ahead
from .state import State, Stated

#: a claim of the answer: its pieces, shown one after the other ('touches (5, 2, -2)')
Claim = tuple[Piece, ...]
#: the words shown before a piece with each label (an answer's label words)
_SHOWN = {"entry": "enters ", "exit": "leaves ", "first": "first ", "t": "t = "}
_SHOWN |= {"reflected": "R = ", "normal": "n = "}


def said_answer(text: str, how: str) -> Answer | None:
    """The answer the working's last line ``text`` gives, read by the answer reader; None when
    it is maths the reader cannot read, or holds no point or t of its own (then the working's
    own claims are its answer): a side or a word alone leans on the lines before it. A point
    said to be off the shape ("(1, 4, 1), which is outside the triangle") is read as check
    reads it, a miss claimed; where the line gives fewer points than the working reached (a
    box's slab step last), :func:`~.api.reached_answer` keeps the working's."""
    if "\\\\" in text:  # rows of LaTeX (an aligned block): steps, each judged as a line's
        return None
    try:
        answer = parse_answer(text, how)
    except (ValueError, TypeError):  # ParseError: maths, or words the answer reader has not
        return None
    if not any(p.kind in ("point", "number") for p in answer.pieces):
        return None
    if any(p.kind == "number" and p.label is None for p in answer.pieces):
        return None  # a bare number: maths read as numbers ("3t = 2"), not a t given
    return answer


def final_answer(state: State) -> Answer | None:
    """The answer of the working, or None when it never states one: its pieces are the parts
    the kind's question asks for (its answer form's ``asked``), whatever the kind. A point
    written in the working's names (P0 + v, 2(n·L)n − L) is no value: the answer has no pieces."""
    from ... import problems

    asked = problems.of(state.facts.solution.kind).answer.asked
    part, build = next((part, build) for part, build in _PIECES if part in asked)
    meets = part in ("hit", "entry", "points", "point")
    miss = _status(state, last=True) if meets else None
    claims: dict[str, Claim] = {}  # each claim once, where it is first given
    for claim in [miss] if miss else build(state):
        claims.setdefault(_shown(claim), claim)
    claims.pop("", None)
    meeting = _meeting(state) if meets and part != "point" and not miss else ()
    if meeting and not any(_shown(meeting) in s for s in claims):
        claims[_shown(meeting)] = meeting  # "the ray crosses the sphere at …": a claim too
    if not claims:
        return None
    text = ", ".join(claims)
    if any(p.kind == "point" and len(p.comps) != 3 for c in claims.values() for p in c):
        return Answer(text, ())
    pieces, at = [], 0
    for claim in claims.values():
        for p in claim:
            at += len(_SHOWN.get(p.label, ""))  # type: ignore[arg-type]
            pieces.append(replace(p, column=at))
            at += len(p.text) + 1
        at += 1
    return Answer(text, tuple(pieces), ())


def _shown(claim: Claim) -> str:
    return " ".join(_SHOWN.get(p.label, "") + p.text for p in claim)  # type: ignore[arg-type]


def _word(meaning: str, text: str) -> Claim:
    """A claim in words: ``meaning`` as the answer reader names it, written ``text``."""
    return (Piece("word", meaning, text, 0, None, (), None),)


def _point(value: Vec3, stated: Stated, label: str | None = None) -> Piece:
    """A point the student gave, with the digits its line wrote (none: written in names)."""
    return Piece("point", value, stated.text, 0, label, stated.written, None)


def _meeting(state: State) -> Claim:
    """How the working last said the ray meets the shape: it only touches, it goes through."""
    said = [r for r, _ in state.claims if r in ("touch", "cross")]
    return _word(said[-1], {"touch": "touches", "cross": "crosses"}[said[-1]]) if said else ()


def _claim(state: State, role: str) -> Stated | None:
    found = [s for r, s in state.claims if r == role]
    return found[-1] if found else None


def _status(state: State, last: bool = False) -> Claim:
    """ "No intersection" (or "the line lies in the plane") when it is the working's last claim;
    ``last``: and no point is stated after it (then it is the whole answer)."""
    role = "miss" if _claim(state, "miss") is not None else "contained"
    claim = _claim(state, role)
    lines = [s.line for _, s in state.claims] + [s.line for s in _stated_points(state)] * last
    ok = claim is not None and claim.line >= max(lines, default=0)
    return _word(role, claim.text) if ok else ()  # type: ignore[union-attr]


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
            out.append(_grouped([group[i] for i in range(3)], t))
            group = {}
    return sorted(out, key=lambda s: s.line)


def _grouped(parts: list[Stated], t) -> Stated:
    """The point x = …, y = …, z = … give, as one stated point (at ``t``)."""
    text = "(" + ", ".join(p.text for p in parts) + ")"
    written = tuple(p.written[0] for p in parts if p.written)  # x = P0_x: in names, none
    point = Vec3(*(p.value for p in parts))
    return Stated((t, point), max(p.line for p in parts), text, (), written)


def _roots_points(state: State) -> list[Claim]:
    """The points P(t) at the student's t values (every t line since their last equation: t = 1
    then t = 2), or the points they named."""
    ts = state.found_ts()
    if "t tried" in state.facts:  # met on several surfaces (a cylinder's side, its caps)
        ts = tuple(dict.fromkeys(t for s in state.t_seen for t in s.value)) or ts
    ts = state.kept(ts)  # not a cap's plane off its disc
    chosen: dict[int, Stated] = {}
    for s in _stated_points(state):
        arg = s.value[0]
        for k, t in enumerate(ts if arg is not None else ()):
            if same(arg, t):
                chosen[k] = s
    if chosen:
        return [(_point(chosen[k].value[1], chosen[k]),) for k in sorted(chosen)]
    hits = [(_point(s.value, s),) for r, s in state.claims if r == "hit" and s.text]
    return hits or [(_point(s.value[1], s),) for s in _last_two(state)]


def _last_two(state: State, off: Any = None) -> list[Stated]:
    """The last two points given, each once, where it was last given, and not the point a
    'first …' names again ('A and B, first A': A, B; 'A, W, B, then A and B': A, B), nor one
    ``off`` says is a step aside (a box's slab crossing)."""
    points = [s for s in _stated_points(state) if off is None or not off(s)]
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


def _plane(state: State) -> list[Claim]:
    hits = [s for r, s in state.claims if r == "hit" and s.text]
    hits = [Stated((None, s.value), s.line, s.text, (), s.written) for s in hits]
    given = sorted([*_stated_points(state), *hits], key=lambda s: s.line)
    parts = [state.names.get(a) for a in AXES]
    if not given and all(parts):
        given = [_grouped(parts, None)]  # type: ignore[arg-type]
    out = [(_point(given[-1].value[1], given[-1]),)] if given else []  # the last point written
    if not given and state.tvals is not None:
        out += _ts(state.tvals)
    if state.side is not None:
        out.append(_word(state.side.value, state.side.text))
    return [*out, _status(state)]


def _ts(tvals: Stated) -> list[Claim]:
    """The student's t values, each as ``t = …`` with its digits as the reader read them (its
    :class:`Written`: a decimal to its places, a whole number, an exact form), never read again."""
    values = tvals.value[0]
    texts = tvals.text.split(", ")
    if len(texts) != len(values):
        texts = [fmt(t, "unicode") for t in values]
    writtens = tvals.written if len(tvals.written) == len(values) else ()
    writtens = writtens or tuple(Written(t, text) for t, text in zip(values, texts, strict=True))
    return [
        (Piece("number", t, text, 0, "t", (w,), None),)
        for t, text, w in zip(values, texts, writtens, strict=True)
    ]


def _said(state: State, role: str, label: str | None) -> Claim:
    """The point the student last gave ``role`` (entry, first …), labelled ``label``."""
    claim = _claim(state, role)
    return (_point(claim.value, claim, label),) if claim is not None and claim.text else ()


def _box(state: State) -> list[Claim]:
    """The points said to be where the line touches, enters and leaves (the exit, unsaid, the
    last point after the entry); without those words, the last two points given, the entry
    first (at the smaller of their t, when both have one), or the one point."""
    touch = _said(state, "touch", None)
    said = [_word("touch", "touches") + touch if touch else ()]
    said += [_said(state, role, label) for role, label in _ENDS]
    entry = _claim(state, "entry") or _claim(state, "first")
    if entry is not None and not said[0] and not said[3]:  # enters A, then P(6) = B: leaves B
        later = [s for s in _stated_points(state) if s.line > entry.line]
        later = [s for s in later if s.value[1] != entry.value]
        said[3] = (_point(later[-1].value[1], later[-1], "exit"),) if later else ()
    if any(said):
        return said
    points = _last_two(state, lambda s: _slab_point(state, s))
    if len(points) == 2 and all(s.value[0] is not None for s in points):
        points.sort(key=lambda s: order_key(s.value[0]))
    labels = ("entry", "exit") if len(points) == 2 else (None,)
    return [(_point(s.value[1], s, label),) for s, label in zip(points, labels, strict=False)]


def _slab_point(state: State, s: Stated) -> bool:
    """P(t) worked out right at a t where the line crosses a slab's plane off the box (P(14)
    = (1, −20, 6)): a step of the slab method, not a claim of where the ray meets the box."""
    t, point = s.value
    start, v, box = state.facts.get("P0"), state.facts.get("v"), state.facts.box
    if t is None or not isinstance(start, Vec3) or not isinstance(v, Vec3) or box is None:
        return False
    return point == start + v * t and not box.contains(point)


#: the roles a box's ends are said with, and the labels their points take
_ENDS = (("entry", "entry"), ("first", "entry"), ("exit", "exit"))


def _sphere(state: State) -> list[Claim]:
    ends = [_said(state, role, role) for role in ("entry", "exit")]
    points = ends if all(ends) else _roots_points(state)  # enters A, leaves B: the two it said
    return [*points, _said(state, "first", "first")]


def _first_hit(state: State) -> Claim:
    """The point said to be the first hit; else the point at the student's smallest t ≥ 0, or
    the one point the working gives."""
    said = _said(state, "first", "first")
    points = _stated_points(state)
    t = first_ahead(state.found_ts(), state.found_ts())  # their smallest t ≥ 0
    at_t = [s for s in points if t is not None and s.value[0] is not None and same(s.value[0], t)]
    if not said and (at_t or len({s.text for s in points}) == 1):
        said = (_point((at_t or points)[0].value[1], (at_t or points)[0], "first"),)
    return said


def _named(stated: Stated | None, label: str) -> Claim:
    """The vector the student last gave a name (R, n), labelled as the part it answers."""
    if stated is None or not stated.text:
        return ()
    vector = isinstance(stated.value, Vec3)  # a number is no answer here: nothing to mark
    return (_point(stated.value, stated if vector else replace(stated, written=()), label),)


def _reflect(state: State) -> list[Claim]:
    return [_named(state.names.get("R"), "reflected")]


def _reflect_sphere(state: State) -> list[Claim]:
    return [_first_hit(state), *_reflect(state)]


def _normal(state: State) -> list[Claim]:
    seen = {s.text: s for s in state.history.get("n", []) if s.text}
    return [_named(s, "normal") for s in list(seen.values())[-2:]]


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
