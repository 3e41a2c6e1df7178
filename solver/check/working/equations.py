"""Equations in t and the t values they give: each must have the same solutions as the student's
line before it, or as the notes' equation for this problem; when it has neither, the slip is
found by comparing polynomials (a square expanded without its middle term, a term moved across
'=' without changing its sign, the quadratic formula over 2 instead of 2a)."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.crossings import Event
from ...core.exact import (
    T,
    degree,
    equivalent,
    nearest,
    proportional,
    real_roots,
    same,
    sign,
    simplest,
)
from ...core.vector import Vec3
from ...parse.working import T_ENTRY, Chain, Line, Span, places_of
from ...printing import fmt
from ..diagnose import how_short
from .chains import evaluate, symbols
from .expect import own_plane_t
from .facts import State, Stated, TEquation
from .findings import Finding, right, wrong
from .numbers import agrees
from .tslips import covers, equation_slip, solutions, t_slip


def judge_equation(chain: Chain, line: Line, number: int, state: State) -> list[Finding]:
    """An equation in t: ``(1 + t) + 2(0) − (−2t) − 3 = 0``, ``2t² − 6t + 4 = 0``, ``8 − t = 5``."""
    sides = [evaluate(line, m, state)[0] for m in chain.members]
    if any(isinstance(s, Vec3) for s in sides) or len(sides) < 2:
        return [wrong("mixed-equation", "equation", given=chain.text)]
    findings: list[Finding] = []
    for k in range(len(sides) - 1):
        spans = chain.members[k], chain.members[k + 1]
        teq = _structure(line, spans, sides[k], sides[k + 1], state)
        findings.append(_judge(teq, spans, line, state))
        state.equation = Stated(teq, number)
    return findings


def _judge(teq: TEquation, spans: tuple[Span, Span], line: Line, state: State) -> Finding:
    e, facts = teq.expr, state.facts
    step = _step(state)
    if T not in e.free_symbols:
        if sign(simplest(e)) == 0:
            return right("follows-true", step)
        true = facts.equation
        if true is not None and T not in true.free_symbols and sign(simplest(true)) != 0:
            return right("follows-true", step)  # a parallel ray: the t terms cancel, 0 = −5
        return wrong("false-equation", step, given=f"{spans[0].text} = {spans[1].text}")
    if facts.box is not None and _sets_a_coordinate(teq, state):
        if _on_a_face(teq, state, own=False):
            return right("follows-true", "face")
        if state.coords is not None and _on_a_face(teq, state, own=True):
            return right("follows-own", "face", line=state.coords.line)
        return equation_slip(teq, f"{spans[0].text} = {spans[1].text}", state, step)
    prev = _previous(state)
    if (
        isinstance(prev, Stated)
        and isinstance(prev.value, TEquation)
        and equivalent(e, prev.value.expr)
    ):
        return right("follows-previous", step, line=prev.line)
    if facts.equation is not None and equivalent(e, facts.equation):
        return right("follows-true", step)
    if facts.box is not None and _is_face_equation(e, state, own=False):
        return right("follows-true", "face")
    if degree(e) == 1 and any(
        same(r, t) for r in real_roots(e) for t in state.facts.graph.get("t tried", ())
    ):
        return right("follows-true", step)  # 1 + t = 4: a plane the shape's working visits
    own = _own_equations(state)
    for other, line_no in own:
        if equivalent(e, other):
            return (
                right("follows-own", step, line=line_no)
                if line_no
                else right("follows-own-values", step)
            )
    if facts.box is not None and _is_face_equation(e, state, own=True):
        return right("follows-own", "face", line=state.coords.line if state.coords else 0)
    return equation_slip(teq, f"{spans[0].text} = {spans[1].text}", state, step)


def _on_a_face(teq: TEquation, state: State, own: bool) -> bool:
    """One side is the ray's i-th coordinate and the other the value of an i-face."""
    return any(set(axes) & set(owners) for axes, owners, _, _ in state.face_sides(teq, own))


def _sets_a_coordinate(teq: TEquation, state: State) -> bool:
    """8 − t = 5: one side is a coordinate of the ray (the student's or the true one), the other
    a number — a new face, not a rearrangement of the line before."""
    return any(
        axes and getattr(moving, "free_symbols", None)
        for own in (False, True)
        for axes, _, moving, _ in state.face_sides(teq, own)
    )


def _step(state: State) -> str:
    prev = state.equation
    if state.facts.box is not None:
        return "face"
    if prev is None:
        return "substitute"
    return "expand" if prev.value.squares else "collect"


def _previous(state: State) -> Stated | None:
    """The student's latest equation or t values, whichever came last."""
    options = [s for s in (state.equation, state.tvals) if s is not None]
    return max(options, key=lambda s: s.line) if options else None


def _is_face_equation(e: sp.Expr, state: State, own: bool) -> bool:
    coords = state.coordinates(own)
    if coords is None or degree(e) != 1:
        return False
    return any(proportional(e, coords[i] - v) for i, v in state.facts.faces())


def _own_equations(state: State) -> list[tuple[sp.Expr, int | None]]:
    """The notes' equation from the student's own ray (P(t) as they wrote it), and the sphere's
    ‖v‖²t² + 2(P0·v)t + ‖P0‖² − r² = 0 with the values they stated."""
    facts, out = state.facts, []
    if state.coords is not None and "equation" in facts.graph:  # the graph's, at their P(t)
        out.append((state.follow("equation", "P(t)"), state.coords.line))
    elif state.coords is not None and facts.sphere is not None:  # a sphere without a ray
        out.append((facts.sphere.value_at(state.coords.value), state.coords.line))
    if facts.sphere is not None and facts.ray is not None and facts.sphere.at_origin():
        q = state.quantities
        keys = {
            "vv": sp.Symbol("‖v‖") ** 2,
            "pv": sp.Symbol("P0") * sp.Symbol("v"),
            "pp": sp.Symbol("‖P0‖") ** 2,
            "rr": sp.Symbol("r") ** 2,
        }
        if any(k in q for k in keys.values()):
            ray, r2 = facts.ray, facts.sphere.r2
            true = {
                "vv": ray.direction.norm2(),
                "pv": ray.origin.dot(ray.direction),
                "pp": ray.origin.norm2(),
                "rr": r2,
            }
            got = {n: (q[k].value if k in q else true[n]) for n, k in keys.items()}
            out.append((got["vv"] * T**2 + 2 * got["pv"] * T + got["pp"] - got["rr"], None))
    return out


# ----- the structure of an equation: its terms and its squares ---------------------------------


def _structure(line: Line, spans: tuple[Span, Span], lhs: Any, rhs: Any, state: State) -> TEquation:
    squares, terms = [], []
    for side, span in zip((1, -1), spans, strict=True):
        for sgn, term in _terms(line, span):
            value = evaluate(line, term, state)[0]
            if isinstance(value, Vec3):
                continue
            terms.append((sp.expand(sgn * value), side))
            inner = _square(line, term, state)
            if inner is not None:
                squares.append((inner[0], inner[1], side * sgn))
    return TEquation(lhs, rhs, tuple(squares), tuple(terms))


def _terms(line: Line, span: Span) -> list[tuple[int, Span]]:
    """The top-level terms of a side, each with its sign."""
    tokens = line.parsers[0].tokens
    out: list[tuple[int, Span]] = []
    depth, start, sgn = 0, span.start, 1
    k = span.start
    if tokens[k].kind == "op" and tokens[k].text in "+-":
        sgn, start = (-1 if tokens[k].text == "-" else 1), k + 1
        k += 1
    while k < span.end:
        tok = tokens[k]
        depth += {"(": 1, ")": -1}.get(tok.kind, 0)
        if depth == 0 and tok.kind == "op" and tok.text in "+-" and k > start:
            prev = tokens[k - 1]
            if not (prev.kind == "op" or prev.text == "^"):  # 2·−3 or t^-1: a sign, not a term
                out.append((sgn, _span(line, start, k)))
                sgn, start = (-1 if tok.text == "-" else 1), k + 1
        k += 1
    if start < span.end:
        out.append((sgn, _span(line, start, span.end)))
    return out


def _span(line: Line, start: int, end: int) -> Span:
    tokens = line.parsers[0].tokens
    return Span(start, end, line.text[tokens[start].pos : tokens[end - 1].end], tokens[start].pos)


def _square(line: Line, term: Span, state: State) -> tuple[Any, Any] | None:
    """(a, b) when the term is (a + b)² (or (a + b)^2) with two terms inside."""
    tokens = line.parsers[0].tokens
    first, last = tokens[term.start], tokens[term.end - 1]
    if first.kind != "(":
        return None
    if last.kind == "sup" and last.value == 2:
        close = term.end - 2
    elif last.kind == "num" and last.value == 2 and tokens[term.end - 2].text == "^":
        close = term.end - 3
    else:
        return None
    if tokens[close].kind != ")" or close <= term.start + 1:
        return None
    depth = 0
    for k in range(term.start, close):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0:
            return None  # (a)(b)²: the bracket closes before the square
    inner = _terms(line, _span(line, term.start + 1, close))
    if len(inner) != 2:
        return None
    a, b = (s * evaluate(line, part, state)[0] for s, part in inner)
    return a, b


def judge_t(chains: list[Chain], line: Line, number: int, state: State) -> list[Finding]:
    """``t = 2/3``, ``t = 1, t = 2``, ``t = (6 ± √(36 − 32))/4``: every value a solution of the
    line before (or of the problem); the values are the student's t from here on."""
    values: list[Any] = []
    places: list[tuple] = []
    texts: list[str] = []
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
    prev = _previous(state)
    step = _t_step(line, state.equation)
    if prev is not None and _covers_previous(values, places, prev):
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
    state.tvals = Stated((tuple(values), tuple(places)), number, ", ".join(texts))
    state.t_seen.append(Stated(tuple(values), number, state.tvals.text))
    return findings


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
    found = state.facts.graph.crossings
    items = found.items if found is not None else ()
    event = Event.ENTER if role == "entry" else Event.LEAVE
    hit = next((c for c in items if c.event is event), items[0] if len(items) == 1 else None)
    return hit.t if hit is not None else state.facts.graph.get(_SLAB_T[role])  # a miss too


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
        mine = state.facts.graph.value(_SLAB_T[role], {"slabs": slabs})
        if mine is not None and agrees(value, mine, places_of(line, span)):
            return [right("follows-own", "entry-exit", line=slip)]
    if true is None:
        return [right("note", "entry-exit")]  # the problem has no such t (a miss)
    return [wrong(f"t-{role}-wrong", "entry-exit", name=name, right=true, given=value)]
