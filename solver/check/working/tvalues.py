"""``t = 2/3``, ``t = 1, t = 2``, ``t = (6 ± √(36 − 32))/4``: the values of t a working gives,
each a solution of the student's line before it (or of the problem), and ``t_in = 5``,
``t_out = 7``: where the line enters and leaves a box."""

from __future__ import annotations

from typing import Any

from ...core.crossings import Event
from ...core.exact import T, degree, nearest, real_roots, same
from ...core.vector import AXES, Vec3
from ...core.working import Sym, eq
from ...parse.answer.written import Written
from ...parse.working import T_ENTRY, Chain, Line, Words, places_of, written_of
from ...printing import fmt
from ..values import agrees
from ..why import how_short
from .expect import own_plane_t
from .findings import Finding, right, wrong
from .state import State, Stated, TEquation, evaluate, symbols
from .tslips import covers, solutions, t_slip


def judge_t(chains: list[Chain], line: Line, number: int, state: State) -> list[Finding]:
    """``t = 2/3``, ``t = 1, t = 2``, ``t = (6 ± √(36 − 32))/4``: every value a solution of the
    line before (or of the problem); the values are the student's t from here on."""
    values: list[Any] = []
    places: list[tuple] = []
    texts: list[str] = []
    writtens: list[Written] = []  # how the reader read each t's digits (the number rule's)
    pm = None
    findings: list[Finding] = []
    for i, chain in enumerate(chains):
        sets = [evaluate(line, m, state) for m in chain.members]
        if any(symbols(s) for s in sets):  # t = 2t − 1 or t = x: not a value of t
            return [wrong("mixed-equation", "solve", given=chain.text)]
        if any(isinstance(v, Vec3) for s in sets for v in s):
            return [wrong("t-vector", "solve", given=chain.text)]
        exact = [
            k for k, m in enumerate(chain.members) if all(p is None for p in places_of(line, m))
        ]
        k = exact[0] if exact else len(sets) - 1  # t = 2/3 ≈ 0.667: the value is 2/3
        last, member_k = sets[k], chain.members[k]
        for member, found in zip(chain.members, sets, strict=True):
            if member is member_k or _same_set(found, last, places_of(line, member)):
                continue
            given = member.text
            if member is chain.members[-1]:  # = 2, 1 or = 2 or 1: the values listed on
                more, listed = _listed_on(chains[i + 1 :], line, state)
                if _same_set((*found, *more), last, places_of(line, member)):
                    continue
                given = ", ".join((given, *listed))
            findings.append(wrong("t-link", "solve", given=given, right=solutions(tuple(last))))
        if len(last) == 2:
            pm = last
        where = places_of(line, member_k)
        for v in last:
            if any(same(v, u) or agrees(v, u, where) for u in values):
                continue  # t = (6 ± 2)/4 so t = 1 or t = 2: each root once
            values.append(v)
            places.append(where)
            texts.append(member_k.text if len(last) == 1 else fmt(v, "unicode"))
            read = written_of(line, member_k, v) if len(last) == 1 else ()
            writtens.append(read[0] if read else Written(v, texts[-1]))  # ± roots: worked out
    prev = _before(state, values, places)
    step = _t_step(line, state.equation)
    face = _on_face(chains, values, places, texts, line, state)
    if face:  # t = 0 on y = 0: the t of that plane, whatever the line before
        findings = face + findings
    elif prev is not None and _covers_previous(values, places, prev):
        rounded = _note_rounding(values, texts, _roots_of(prev), state)
        key = "follows-previous" if rounded is None else "follows-previous-rounded"
        findings.insert(0, right(key, step, line=prev.line, **(rounded or {})))
    elif (
        state.facts.t_values
        and covers(values, places, state.facts.t_values)
        and not _solvable(prev, state, len(values))
    ):  # a true t of the problem, but not after a right line of theirs it does not solve
        rounded = _note_rounding(values, texts, state.facts.t_values, state)
        key = "follows-true" if rounded is None else "follows-true-rounded"
        findings.insert(0, right(key, step, **(rounded or {})))
    elif (slip := own_plane_t(state)) and covers(values, places, (slip[0],)):
        findings.insert(0, right("follows-own", step, line=slip[1]))  # n·(A − P0)/(n·v), theirs
    else:
        findings = t_slip(values, places, texts, pm, prev, state, step) + findings
    eq, before = state.equation, state.tvals
    same_roots = before is not None and (eq is None or before.line > eq.line)
    state.t_set = tuple(dict.fromkeys([*(state.t_set if same_roots else ()), *values]))
    state.tvals = Stated(
        (tuple(values), tuple(places)), number, ", ".join(texts), written=tuple(writtens)
    )
    state.t_seen.append(Stated(tuple(values), number, state.tvals.text))
    return findings


#: words that put a plane beside a t: "t = 0 on y = 0", "t = 8 at x = 5", "t_y = 2 (y = 4 face)"
BESIDE = {"on", "at", "through", "face", "plane"}


def named_face(chains: list[Chain], line: Line, state: State) -> tuple[int, Any] | None:
    """The plane ``x = k`` (a face) a line names just after its t values, with words that put
    it beside them ('t = 0 on y = 0', 't_y = 2 (y = 4 face)'): its axis and k."""
    after = line.parts[line.parts.index(chains[-1]) + 1 :]
    words: set[str] = set()
    for k, part in enumerate(after):
        if isinstance(part, Words):
            words |= set(part.words)
            continue
        label = part.label
        if label is None or label.name not in AXES or label.arg is not None:
            return None
        if len(part.members) != 1 or part.continued or part.relation is not None:
            return None
        value = evaluate(line, part.members[0], state)[0]
        if isinstance(value, Vec3) or value.free_symbols:
            return None
        later = after[k + 1] if k + 1 < len(after) else None  # "(y = 4 face)"
        words |= set(later.words) if isinstance(later, Words) else set()
        return (AXES.index(label.name), value) if words & BESIDE else None
    return None


def _on_face(chains, values, places, texts, line: Line, state: State) -> list[Finding]:
    """A t said to be where the line crosses a plane x = k (``t = 0 on y = 0``): the student's
    own ray (P(t)) must be on it there, whatever the line before it (that plane's equation is
    the one the t solves)."""
    named = named_face(chains, line, state) if len(values) == 1 else None
    if named is None:
        return []
    axis, value = named
    found = []
    for own in (False, True):
        coords = state.coordinates(own)
        along = coords[axis] if coords is not None else None
        roots = real_roots(along - value) if along is not None and T in along.free_symbols else ()
        found.append(roots[0] if len(roots) == 1 else None)
    true, mine = found
    if true is not None and agrees(values[0], true, places[0]):
        return [right("follows-true", "face")]
    if mine is not None and agrees(values[0], mine, places[0]) and state.coords is not None:
        return [right("follows-own", "face", line=state.coords.line)]
    if mine is None:
        return []  # a plane their ray never crosses (or runs in): nothing said of its t
    return [
        wrong("t-face-wrong", "face", face=eq(Sym(AXES[axis]), value), right=mine, given=texts[0])
    ]


def _listed_on(chains: list[Chain], line: Line, state: State) -> tuple[tuple, tuple[str, ...]]:
    """The values (and texts) of the one-member chains that follow a chain in its line
    (``t = (6 ± 2)/4 = 2, 1``: the 1), which list its last member on."""
    out: list[Any] = []
    texts: list[str] = []
    for chain in chains:
        if len(chain.members) != 1:
            break
        out += evaluate(line, chain.members[0], state)
        texts.append(chain.members[0].text)
    return tuple(out), tuple(texts)


def _before(state: State, values: list, places: list) -> Stated | None:
    """The line a t line is worked from: the latest equation or t values; but the equation
    still when the t values written since it are fewer than its roots and roots of it, and
    this line's are none of them (t = (3 − √3)/2, then t = (3 + √3)/2: a quadratic's roots one
    line each)."""
    prev, eq = state.previous(), state.equation
    if prev is None or eq is None or prev is eq or not isinstance(eq.value, TEquation):
        return prev
    roots, (before, where) = _roots_of(eq), prev.value
    if not roots or covers(values, places, _roots_of(prev)):
        return prev
    since = state.t_set  # every t written since the equation, one line or more
    some = len(since) < len(roots) and covers(list(before), list(where), roots)
    return eq if some else prev


def _roots_of(prev: Stated) -> tuple:
    if isinstance(prev.value, TEquation):
        return tuple(real_roots(prev.value.expr) or ())
    return tuple(prev.value[0])


def _note_rounding(values: list, texts: list[str], roots: tuple, state: State) -> dict | None:
    """A t that agrees with a root only under the number rule (rounded, or cut short) is
    remembered: a value worked on from it may be off by more than the rule allows. Returns the
    first such t and its root, for the sentence (None when every t is exact)."""
    for v, text in zip(values, texts, strict=True):
        if not any(same(v, r) for r in roots):
            state.rounded_lines.add(state.number)
            root = nearest(roots, v)
            return {"given": text.split("=")[-1].strip(), "exact": root, "how": how_short(v, root)}
    return None


def _covers_previous(values: list[Any], places: list[tuple], prev: Stated) -> bool:
    """Every value a solution of the line before (one root of a quadratic at a time is fine)."""
    roots = _roots_of(prev)
    return bool(roots or not isinstance(prev.value, TEquation)) and covers(values, places, roots)


def _solvable(prev: Stated | None, state: State, given: int) -> bool:
    """Whether the line before is a right equation in t of the student's with real roots, no
    fewer than the ``given`` t: a t that does not solve it is a slip, though it be a t of the
    problem (8 − t = 5, then t = −3: y = 10); more t list the faces' crossings (t_x1, t_x2)."""
    if prev is None or not isinstance(prev.value, TEquation) or prev.line in state.wrong_lines:
        return False
    return 0 < given <= len(_roots_of(prev))


def _t_step(line: Line, prev: Stated | None) -> str:
    if line.has_pm:
        return "quadratic-formula"
    if prev is not None and isinstance(prev.value, TEquation) and degree(prev.value.expr) == 2:
        return "roots"
    return "solve"


def _same_set(a: tuple, b: tuple, places: tuple) -> bool:
    """Each of ``a`` (written with ``places``) is one of ``b``."""
    return len(a) == len(b) and all(any(agrees(x, y, places) for y in b) for x in a)


# ----- t_in = 5, t_out = 7: the t at which the line enters (the largest entry t) and leaves
# (the smallest exit t) the box; true of the problem, or following from a t of the student's own


def role_of_t(name: str) -> str:
    return "entry" if name in T_ENTRY else "exit"


def true_t(state: State, role: str) -> Any:
    """The problem's t where the line enters (or leaves) the shape: its crossing's own t (a
    touch's, where it enters and leaves at one point)."""
    items = state.facts.crossing_items
    event = Event.ENTER if role == "entry" else Event.LEAVE
    hit = next((c for c in items if c.event is event), items[0] if len(items) == 1 else None)
    return hit.t if hit is not None else state.facts.get(_SLAB_T[role])  # a miss too


_SLAB_T = {"entry": "t_in", "exit": "t_out"}  # a box's largest entry t, smallest exit t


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
    slabs, slip = state.own_slabs()  # max and min of their own ranges of t, after a slip there
    if slip is not None:
        mine = state.facts.value(_SLAB_T[role], {"slabs": slabs})
        if mine is not None and agrees(value, mine, places_of(line, span)):
            return [right("follows-own", "entry-exit", line=slip)]
    if true is None:
        return [right("note", "entry-exit")]  # the problem has no such t (a miss)
    return [wrong(f"t-{role}-wrong", "entry-exit", name=name, right=true, given=value)]
