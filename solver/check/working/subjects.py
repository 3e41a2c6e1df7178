"""What a sentence's claim is about (its subject), so that a true sentence is judged true:
"On the plane x = 0 (t < 0; this point is outside the box):" heads the step that finds where the
ray meets x = 0, so its t and "this point" are that crossing's, on the student's own ray; "the
first root is negative" is about the smaller root, not every root; "the ray starts inside the
sphere" is about the start; "it is inside the box while …" (the line) is about no point."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.exact import T, order_key, same, sign, simplest
from ...core.vector import AXES, Vec3
from ...parse.answer import vocabulary as V
from ...parse.working import T_ENTRY, T_EXIT, Chain, Line, Span, Words
from .state import State, Stated, evaluate

#: words that give the point after them (or before them, at the end of a line) a role: the
#: answer reader's words for a first point, an entry, an exit and a touch (its ``in``, ``out``
#: and ``edge`` aside: in a working's sentences they say where a point is, not which it is)
ROLES = {
    "facing": {"facing", "faces", "could"},
    "start": {"starts", "start", "starting", "begins", "source"},
    "first": V.LABEL_WORDS["first"],
    "entry": V.LABEL_WORDS["entry"] - {"in", "into"},
    "exit": V.LABEL_WORDS["exit"] - {"out", "leaves at"},
    "touch": V.MEANINGS["touch"] - {"edge"},
    "hit": {"hits", "hit", "meets", "meet", "intersects", "intersect", "intersection"}
    | {"intersections", "crosses", "reaches"},
}
STARTING = ROLES["start"] - {"source"}
#: words that say which root a claim is about
FIRST_ROOT, OTHER_ROOT = {"first", "smaller", "smallest", "lower"}, {"second", "larger", "other"}
ROOT_WORDS = {"root", "roots", "solution", "value"}
#: words that point back at a point already stated ("which is outside", "this point is on")
POINTING = {"point", "which", "this", "that", "these", "those", "intersection", "hit"}
#: verbs after which a location is about where the ray goes, not where it starts
MOVING = {w for r in ("entry", "exit", "hit") for w in ROLES[r] if w.endswith("s")}
MOVING -= {"intersections"}  # the verbs of entering, leaving and meeting, not the noun
#: the nouns a claim about t may be about
SUBJECTS = {"entry": "entry", "exit": "exit", "both": "both", "they": "both"}


def face(line: Line, state: State) -> tuple[int, sp.Expr] | None:
    """The face a heading names (``On the plane x = 0:``): its axis and value, when the line
    names one face and states no point of its own."""
    found = None
    for part in line.chains:
        value = evaluate(line, part.members[-1], state)[0]
        if isinstance(value, Vec3):
            return None
        if part.label is not None and part.label.name in AXES and part.label.arg is None:
            if value.free_symbols or found is not None:
                return None
            found = (AXES.index(part.label.name), value)
    return found


def face_t(line: Line, state: State) -> sp.Expr | None:
    """The t at which the student's own ray (or the problem's) meets the face the line heads."""
    named = face(line, state)
    coords = state.coordinates()
    if named is None or coords is None:
        return None
    axis, value = named
    roots = sp.solve(sp.Eq(coords[axis], value), T)
    return simplest(roots[0]) if len(roots) == 1 else None


def face_point(line: Line, state: State) -> Vec3 | None:
    t = face_t(line, state)
    return state.at(t) if t is not None else None


def subject_ts(line: Line, state: State, claim: str = "") -> tuple[sp.Expr, ...]:
    """The t values a claim about t (``t > 0``, "is negative", "behind the start") is about:
    the t its clause names before the ``claim`` word ("t = −0.5 is behind the start",
    "P(−0.5) is behind", "the root t = −0.5 is"); the t of the face the line heads; the
    entry's or the exit's t (t_in, t_out) when the words before the ``claim`` word name one
    ("the entry is behind the start"), both when they say both; the one root they name; else
    every t the student found."""
    named_ts = named_ts_of(line, state, claim) if claim else ()
    if named_ts:
        return named_ts
    t = face_t(line, state)
    if t is not None:
        return (t,)
    words = list(line.words)
    before = words[: words.index(claim)] if claim in words else words
    named = {
        role: state.names[n].value
        for role, names in (("entry", T_ENTRY), ("exit", T_EXIT))
        for n in names
        if n in state.names
    }
    noun = next((w for w in reversed(before) if w in SUBJECTS), "")
    if named and SUBJECTS.get(noun) in named:
        return (named[SUBJECTS[noun]],)
    if named and SUBJECTS.get(noun) == "both" and len(named) == 2:
        return tuple(named.values())
    ts = state.kept(state.t_set or state.facts.t_values)  # not a cap's plane off its disc
    if ts and set(words) & ROOT_WORDS and set(words) & (FIRST_ROOT | OTHER_ROOT):
        order = sorted(ts, key=order_key)
        return (order[0],) if set(words) & FIRST_ROOT else (order[-1],)
    return tuple(ts)


def named_ts_of(line: Line, state: State, claim: str) -> tuple[sp.Expr, ...]:
    """The numbers t the clause of the ``claim`` word names before it: ``t = −0.5`` (also
    ``t = −0.5 < 0``) and ``P(−0.5)``; none when it names none."""
    at = next((p for p in line.parts if isinstance(p, Words) and claim in p.words), None)
    if at is None:
        return ()
    out: list[sp.Expr] = []
    for part in line.parts[: line.parts.index(at)]:
        if not isinstance(part, Chain) or part.clause != at.clause or part.continued:
            continue
        span = _t_of(part, line)
        if span is None:
            continue
        value = evaluate(line, span, state)[0]
        if not isinstance(value, Vec3) and not value.free_symbols:
            out.append(simplest(value))
    return tuple(out)


def _t_of(part: Chain, line: Line) -> Span | None:
    """The span of the t a chain names: the value of ``t = …``, the argument of ``P(…)``."""
    label = part.label
    if label is not None and label.name == "t" and label.arg is None and part.members:
        return part.members[-1]
    if label is not None and label.name in ("P", "Q") and label.arg is not None:
        return label.arg
    if label is None and len(part.members) == 1:
        return line.argument(part.members[0])  # P(−0.5) on its own: its argument
    return None


def subject_point(line: Line, state: State, clause: Line, word: str) -> Any:
    """The point a location ``word`` ("outside", "on an edge") in ``clause`` is about, from
    what comes before the word: a point the clause states, the start when it says the ray
    starts there, the point of the face the line heads, or the last point stated when the
    words point back to it; else None (the sentence is about the line, not a point)."""
    point, starting, pointing, after = None, False, False, None
    seen = False
    for part in clause.parts:
        if isinstance(part, Chain):
            if part.label is None or part.label.name in ("P", "Q"):
                value = evaluate(line, part.members[-1], state)[0]
                if isinstance(value, Vec3) and not any(c.free_symbols for c in value):
                    if seen:
                        after = value if after is None else after
                    else:
                        point, starting = value, False
            continue
        if seen:
            continue
        before = part.words[: part.words.index(word)] if word in part.words else part.words
        for w in before:  # the last verb decides: "starts inside … and leaves it through"
            starting = (starting or w in STARTING) and w not in MOVING
        pointing = pointing or bool(set(before) & POINTING)
        seen = word in part.words
    if starting:
        return state.value("P0")
    if point is not None:
        return point
    if after is not None and not pointing:  # "leaves through the edge … at (−2, 5, 0)"
        return after
    point = face_point(line, state)
    if point is not None:
        return point
    if state.points and pointing:
        return state.points[-1].value[1]
    return None


def is_t(chain: Chain, line: Line, state: State) -> bool:
    """A chain that is t alone with a relation after it: ``t > 0``, ``t < 0``."""
    if chain.relation is None or len(chain.members) != 1 or chain.label is not None:
        return False
    return evaluate(line, chain.members[0], state)[0] == T


#: words before maths that make it a condition, not a claim ("when ‖w⊥ + t v⊥‖ = r")
CONDITION = {"when", "if"}
#: words before a comparison that deny it ("outside 0 ≤ (P − A)·u ≤ 16")
DENIED = {"outside", "beyond"}

#: the words that name the vector after them the normal: "unit normal (0, 3/5, 4/5)" is n, and
#: the words that may stand between the name and its vector ("the normal is (0, 6, 8)")
NORMAL_WORDS, COPULA = {"normal"}, {"is", "was", "becomes"}


def names_normal(line: Line, i: int) -> tuple[bool, bool]:
    """Whether the words just before part ``i`` in its clause name it the normal ("normal
    (…)", "the normal is (…)"), and whether they call it the unit normal."""
    before = line.parts[i - 1] if i else None
    if not isinstance(before, Words) or before.clause != line.parts[i].clause:
        return False, False
    words = list(before.words)
    while words and words[-1] in COPULA:
        words.pop()
    named = bool(words) and words[-1] in NORMAL_WORDS
    return named, named and "unit" in words[-2:-1]


def words_before(line: Line, i: int) -> set[str]:
    """The last word of the run of words just before part ``i`` in its clause, if any."""
    before = line.parts[i - 1] if i else None
    if isinstance(before, Words) and before.clause == line.parts[i].clause and before.words:
        return {before.words[-1]}
    return set()


def restated(chain: Chain, line: Line, state: State) -> bool:
    """A vector in a sentence that the question gives (a triangle's corner, the ray's start)
    and that is no point the ray meets: the sentence restates the question."""
    if chain.label is not None or len(chain.members) != 1 or not line.words:
        return False
    return state.restates(evaluate(line, chain.members[0], state)[0])


def where(point: Vec3, facts: Any) -> str | None:
    """Where a point is on the box or the sphere: inside, outside, on a face, an edge, a corner;
    on any other shape, 'on' where the ray meets it (else None: not judged)."""
    if facts.box is not None:  # the faces it lies on, as the box decides them
        if not facts.box.contains(point):
            return "outside"
        on = {face.axis for face in facts.box.faces_at(point)}
        return ("inside", "on", "edge", "corner")[len(on)]
    if facts.sphere is not None:
        s = sign(simplest(facts.sphere.value_at(point)))
        return "inside" if s < 0 else "outside" if s > 0 else "on"
    found = facts.crossings  # any other shape: a point where the ray meets it is on it
    if found is not None and any(same(c.point, point) for c in found if c.point is not None):
        return "on"
    return None


def said_point(number: int, state: State) -> Stated:
    """The point the line gives (its last), as a claim's text, or an empty claim."""
    given = [s for r, s in state.claims if r == "hit" and s.line == number]
    given += [
        Stated(s.value[1], s.line, s.text, (), s.written) for s in state.points if s.line == number
    ]
    return given[-1] if given else Stated(None, number, "")
