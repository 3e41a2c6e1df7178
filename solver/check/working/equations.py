"""Equations in t: each must have the same solutions as the student's line before it, or as the
notes' equation for this problem (a box's face, a plane the shape's working visits); when it has
neither, the slip is found by comparing polynomials (a square expanded without its middle term,
a term moved across '=' without changing its sign). The t values they give are :mod:`.tvalues`."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.exact import T, degree, equivalent, proportional, real_roots, same, sign, simplest
from ...core.vector import Vec3
from ...parse.working import Chain, Line, Span
from .findings import Finding, right, wrong
from .state import State, Stated, TEquation, evaluate
from .tslips import equation_slip


def judge_equation(chain: Chain, line: Line, number: int, state: State) -> list[Finding]:
    """An equation in t: ``(1 + t) + 2(0) − (−2t) − 3 = 0``, ``2t² − 6t + 4 = 0``, ``8 − t = 5``;
    with ± (``t − 3/2 = ±1/2``), the equations of both signs at once (:func:`either`)."""
    sides = [evaluate(line, m, state) for m in chain.members]
    if any(isinstance(v, Vec3) for s in sides for v in s) or len(sides) < 2:
        return [wrong("mixed-equation", "equation", given=chain.text)]
    findings: list[Finding] = []
    for k in range(len(sides) - 1):
        spans = chain.members[k], chain.members[k + 1]
        if len(sides[k]) > 1 or len(sides[k + 1]) > 1:
            teq = either(_signs(sides[k], sides[k + 1]))
        else:
            teq = _structure(line, spans, sides[k][0], sides[k + 1][0], state)
        findings.append(_judge(teq, f"{spans[0].text} = {spans[1].text}", state))
        state.equation = Stated(teq, number)
    return findings


def judge_either(chains: list[Chain], line: Line, number: int, state: State) -> list[Finding]:
    """Equations joined by 'or' (``t − 2 = 1 or t − 2 = −1``): one equation, whose solutions are
    all of theirs (:func:`either`), judged as one line of the working."""
    pairs: list[tuple[Any, Any]] = []
    for chain in chains:
        sides = [evaluate(line, m, state) for m in chain.members]
        if any(isinstance(v, Vec3) for s in sides for v in s) or len(sides) != 2:
            return [wrong("mixed-equation", "equation", given=chain.text)]
        pairs += _signs(*sides)
    teq = either(pairs)
    found = _judge(teq, " or ".join(c.text for c in chains), state)
    state.equation = Stated(teq, number)
    return [found]


def either(pairs: list[tuple[Any, Any]]) -> TEquation:
    """The equation that holds where one of ``pairs`` (left, right) does: the product of their
    differences = 0, written as one factored side (as ``(t − 1)(t − 2) = 0`` is)."""
    parts = list(dict.fromkeys(sp.expand(a - b) for a, b in pairs))
    if len(parts) == 1:
        return TEquation(*pairs[0])
    product = sp.Mul(*parts)
    return TEquation(product, sp.Integer(0), terms=((sp.expand(product), 1),))


def _signs(lhs: tuple, rhs: tuple) -> list[tuple[Any, Any]]:
    """The equation of each sign of a ±: its two readings (a side without ± is the same in
    both)."""
    n = max(len(lhs), len(rhs))
    return [(lhs[min(r, len(lhs) - 1)], rhs[min(r, len(rhs) - 1)]) for r in range(n)]


def _judge(teq: TEquation, text: str, state: State) -> Finding:
    e, facts = teq.expr, state.facts
    step = _step(state)
    if T not in e.free_symbols:
        if sign(simplest(e)) == 0:
            return right("follows-true", step)
        true = facts.equation
        if true is not None and T not in true.free_symbols and sign(simplest(true)) != 0:
            if any(sign(simplest(e - s * true)) == 0 for s in (1, -1)):
                return right("follows-true", step)  # a parallel ray: the t terms cancel, 0 = −5
            return wrong("parallel-equation", step, given=text, right=true)  # not the ray's own
        if e in flat_faces(facts):
            return right("follows-true", step)  # a box face the ray runs parallel to: 11 = 0
        return wrong("false-equation", step, given=text)
    if facts.box is not None and _sets_a_coordinate(teq, state):
        if _on_a_face(teq, state, own=False):
            return right("follows-true", "face")
        if state.coords is not None and _on_a_face(teq, state, own=True):
            return right("follows-own", "face", line=state.coords.line)
        return equation_slip(teq, text, state, step)
    prev = state.previous()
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
        same(r, t) for r in real_roots(e) for t in state.facts.get("t tried", ())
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
    return equation_slip(teq, text, state, step)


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


def _is_face_equation(e: sp.Expr, state: State, own: bool) -> bool:
    coords = state.coordinates(own)
    if coords is None or degree(e) != 1:
        return False
    return any(proportional(e, coords[i] - v) for i, v in state.facts.faces())


def _own_equations(state: State) -> list[tuple[sp.Expr, int | None]]:
    """The notes' equation from the student's own ray (P(t) as they wrote it), and the sphere's
    ‖v‖²t² + 2(P0·v)t + ‖P0‖² − r² = 0 with the values they stated."""
    facts, out = state.facts, []
    if state.coords is not None and "equation" in facts:  # the graph's, at their P(t)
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


def flat_faces(facts: Any) -> set:
    """Each equation of numbers (left minus right, either way round) a box's face plane gives
    where the ray runs parallel to it (v's component 0): x = 11 on the face x = 0 is 11 = 0."""
    box, start, v = facts.box, facts.get("P0"), facts.get("v")
    if box is None or not isinstance(start, Vec3) or not isinstance(v, Vec3):
        return set()
    gaps = [start[i] - k for i, k in box.faces() if sign(v[i]) == 0]
    return {sp.expand(s * g) for g in gaps for s in (1, -1)}
