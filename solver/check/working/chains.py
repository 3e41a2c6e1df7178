"""Judging a chain ``head = m1 = m2 …`` that states a value: every member must be the value the
head names — true of the problem, or what the student's own earlier lines give — and the last
member becomes the student's value of it for the lines that follow."""

from __future__ import annotations

import re
from typing import Any

import sympy as sp

from ...core.exact import T, same
from ...core.vector import AXES, Vec3
from ...errors import ParseError
from ...parse.working import (
    VECTORS,
    Chain,
    Line,
    Span,
    component_texts,
    phrase,
    places_of,
    written_of,
)
from ...printing import fmt
from ..values import agrees, allowance, holds, within
from . import expect as E
from .findings import Finding, right, wrong
from .slips import Given, diagnose, restated
from .space import face_or_plane, space, space_values
from .state import State, Stated, X, Y, Z, evaluate, symbols


def judge_chain(chain: Chain, line: Line, number: int, state: State, role: str) -> list[Finding]:
    """The findings of one chain that is not about t (t is judged by :mod:`.equations`)."""
    if chain.continued:
        expect = state.last
        if expect is None:
            raise ParseError(phrase("continues-nothing"), line.text, chain.members[0].column)
        return _members(expect, chain.members, chain, line, number, state)
    if chain.label is not None:
        return _labelled(chain, line, number, state, role)
    head = chain.members[0]
    own, true = evaluate(line, head, state), evaluate(line, head, state, own=False)
    if symbols(own) & {X, Y, Z} and chain.relation is not None and len(chain.members) > 1:
        expect = E.at_point(head.text, own[0], state)  # x + y = 2 ≤ 4: at the point found
        return _members(expect, chain.members[1:], chain, line, number, state)
    if symbols(own) & {X, Y, Z}:
        return [space(chain, line, state)]
    if len(chain.members) == 1 and T in symbols(own):
        raise ParseError(
            phrase("no-equals-t", given=head.text),
            line.text,
            head.column,
            phrase("no-equals-t-hint"),
        )
    if len(chain.members) == 1 and chain.relation is not None:
        return [_relation(chain, line, state, own[0])]  # n·v > 0
    if len(chain.members) == 1:
        value = own[0]
        named = line.formula(head)
        if isinstance(value, Vec3) and named is not None and named.free_symbols and not role:
            return []  # "the unit vector along −v": a vector named in words claims nothing
        if isinstance(value, Vec3):
            asked = _asked_vector(state) if not role else None  # R, n: as the answer reads it
            expect = E.for_label(asked, None, False, state) if asked else None
            expect = expect or E.point(state, role or "point")
            return _members(expect, chain.members, chain, line, number, state)
        return []  # a number on its own among words: nothing to judge
    key = line.formula(head)
    key = key if key is not None and key.free_symbols and not key.free_symbols & {T} else None
    own_value = own[0] if own[0] != true[0] else None
    if key == sp.Symbol("n") * sp.Symbol("L") and not state.units():
        own_value = None  # n·L with an n that is not a unit vector: the slip is marked here
    truth = true[0]
    if own_value is not None and key is not None and state.accepted(key):
        truth, own_value = own_value, None  # n = (0, −1, 0) was right: n·L is +1/√6 with it
    expect = E.for_expression(head.text, truth, own_value, key)
    return _members(expect, chain.members[1:], chain, line, number, state)


#: the name a working gives each vector an answer may ask for (a vector given alone is it)
_ASKED = {"reflected": "R", "normal": "n", "unit_normal": "n"}


def _asked_vector(state: State) -> str | None:
    """The name of the vector the question asks for, where it asks for no point (a mirror's
    R, a sphere's normal): a vector written alone on a line is that, as the answer reads it."""
    from ... import problems

    if state.facts.points:
        return None
    asked = problems.of(state.facts.solution.kind).answer.asked
    return next((_ASKED[part] for part in asked if part in _ASKED), None)


def _labelled(chain: Chain, line: Line, number: int, state: State, role: str) -> list[Finding]:
    label = chain.label
    assert label is not None
    arg = evaluate(line, label.arg, state)[0] if label.arg is not None else None
    values = [evaluate(line, m, state) for m in chain.members]
    has_t = any(T in symbols(v) for v in values)
    if label.name in AXES and any(symbols(v) & {X, Y, Z} for v in values):  # x = 2y: a plane
        first = (X, Y, Z)[AXES.index(label.name)]
        return [space_values(first, [v[0] for v in values], chain.text, state.facts)]
    if label.name in AXES and not has_t and len(chain.members) == 1:
        face = face_or_plane(AXES.index(label.name), values[0][0], state.facts)
        if face is not None:
            return [face]
    expect = E.for_label(label.name, arg, has_t, state, role)
    if expect is None:
        return []
    return _members(expect, chain.members, chain, line, number, state)


def _members(
    expect: E.Expect,
    members: tuple[Span, ...],
    chain: Chain,
    line: Line,
    number: int,
    state: State,
) -> list[Finding]:
    findings: list[Finding] = []
    last = None
    # a member equal to a wrong member before it carries that slip on: it is marked only once
    before = state.last_value if chain.continued and state.last_wrong else None
    for span, after in zip(members, (*members[1:], None), strict=True):
        value = evaluate(line, span, state)[0]
        found = check_member(expect, line, span, state, after)
        slipped = not all(f.ok for f in found) or any(f.values.get("again") for f in found)
        if slipped and before is not None and agrees(value, before, places_of(line, span)):
            found, slipped = [right("follows-link", expect.step)], True
        elif slipped and not all(f.ok for f in found):
            state.slipped.append(Stated(value, number, span.text))
        findings.extend(found)
        before = value if slipped else None
        last = Stated(
            value, number, span.text, places_of(line, span), written_of(line, span, value)
        )
    state.last_wrong = before is not None
    if chain.relation is not None and last is not None:
        findings.append(_relation(chain, line, state, last.value))
    if last is not None:
        state.last_value = last.value
        _store(expect.target, last, state)
        if not isinstance(last.value, Vec3) and not symbols((last.value,)):
            state.last_scalar = last
    state.last = expect
    return findings


def check_member(
    expect: E.Expect, line: Line, span: Span, state: State, after: Span | None = None
) -> list[Finding]:
    """One member against what it should be: why it follows, or every slip in it (``after``:
    the member written after it, its value worked out)."""
    own = evaluate(line, span, state)[0]
    true = evaluate(line, span, state, own=False)[0]
    if own == 0 and any(isinstance(r, Vec3) and r.is_zero() for r in expect.true):
        own = true = Vec3(*(sp.Integer(0),) * 3)  # v⊥ = 0: the zero vector, written 0
    places = places_of(line, span)
    bounds = lambda: _bounds(expect, line, span, after, own, state)  # noqa: E731
    found = _match(expect, own, true, places, state, span.text, bounds)
    if found is not None:
        return [found]
    prior = restated(own, places, expect, state)
    if prior is not None:  # the slip of an earlier line said again: it is marked once, there
        return [right("follows-own", expect.step, line=prior.line, again=True)]
    named = re.fullmatch(r"[A-Za-z][A-Za-z0-9_₀]*", span.text.strip())
    text = fmt(own, "unicode") if named else span.text  # v → the vector it stands for
    given = Given(own, text, places, component_texts(line, span), line.formula(span))
    return diagnose(expect, given, state) or [
        wrong("value-unknown", expect.step, name=expect.what, given=span.text)
    ]


def _match(
    expect: E.Expect, own: Any, true: Any, places: tuple, state: State, text: str, bounds: Any
) -> Finding | None:
    for ref in expect.true:  # an expression of decimals: to the digits written (within bounds)
        if (
            agrees(own, ref, places)
            or agrees(true, ref, places)
            or within(own, ref, bounds(), places)
        ):
            if not (same(own, ref) or same(true, ref)):
                state.rounded_lines.add(state.number)  # right under the rule, but rounded
            return right("follows-true", expect.step)
        if E.multiple_of(own, ref, expect.multiples):
            return right("follows-multiple", expect.step, normal=ref)
    for ref, line in expect.own:
        if agrees(own, ref, places):
            if line is None:
                return right("follows-own-values", expect.step)
            if line in state.rounded_lines and expect.true:  # worked on from a rounded value
                prior = restated(own, places, expect, state)
                if prior is not None:
                    return right("follows-own", expect.step, line=prior.line)
                if f"rounded-early {line}" in state.marked:  # the same rounding, marked once
                    return right("follows-own", expect.step, line=line)
                state.marked.add(f"rounded-early {line}")
                return wrong(
                    "rounded-early", expect.step, line=line, given=text, right=expect.true[0]
                )
            slip = _slip(line, state)  # the note names a slip, and only where there is one
            return (
                right("follows-own", expect.step, line=slip)
                if slip
                else right("follows-true", expect.step)
            )
    return None


def _slip(line: int, state: State) -> int | None:
    """The line whose slip a value worked out from line ``line`` follows from: that line when
    it is wrong or follows from a slip before it (``t = 5`` after a wrong ``6 - t = 0``), else
    the latest wrong line since (a right t, then a wrong edge test); None when none is wrong."""
    if any(n <= line for n in state.wrong_lines):
        return line
    return max((n for n in state.wrong_lines if n < state.number), default=None)


def _bounds(expect: E.Expect, line: Line, span: Span, after: Span | None, own: Any, state: State):
    """How far an expression of decimals may be from its value (:func:`.allowance`); none when
    the value written after it is the expression's to its digits and off the true one (``2(−0.22)
    (0.89, 0, −0.45) − … = (0.11, −0.71, 0.70)``): it is judged by those digits, and is off."""
    if after is not None:
        shown, digits = evaluate(line, after, state)[0], places_of(line, after)
        if agrees(shown, own, digits) and not any(agrees(shown, r, digits) for r in expect.true):
            return None
    return allowance(line, span, state.env(), state.stated())


def _relation(chain: Chain, line: Line, state: State, value: Any) -> Finding:
    """n·v = 3 > 0, 0 ≤ 3 ≤ 4: is each value on that side of the next? (0 ≤ x ≤ 5 names a
    slab of space, and claims nothing.)"""
    for op, span in (chain.relation, *chain.more):  # type: ignore[misc]
        bound = evaluate(line, span, state)[0]
        if symbols((value, bound)) & {X, Y, Z}:
            return right("note", "sign")
        if isinstance(value, Vec3) or isinstance(bound, Vec3) or symbols((value, bound)):
            return wrong("relation-unread", "sign", relation=op)
        if not holds(op, value, bound):
            return wrong("relation-wrong", "sign", value=value, relation=op, bound=bound)
        value = bound
    return right("follows-true", "sign")


def _store(target: Any, stated: Stated, state: State) -> None:
    """Remember the chain's value where later lines will look for it."""
    if target is None or not _fits(target, stated.value):
        return  # a value of the wrong type (t = 3L) was marked where it stood; it is not kept
    if isinstance(target, str):
        if target == "coords":
            state.coords = stated
        else:
            state.names[target] = stated
            state.history.setdefault(target, []).append(stated)
        return
    what, arg = target
    if what == "coord":
        base = state.coordinates()
        parts = list(base) if base is not None else [sp.Integer(0)] * 3
        parts[arg] = stated.value
        state.coords = Stated(Vec3(*parts), stated.line)
    elif what == "point-coord":
        state.names[AXES[arg]] = stated
    elif what == "point":
        state.points.append(
            Stated((arg, stated.value), stated.line, stated.text, (), stated.written)
        )
    elif what == "quantity":
        state.quantities[arg] = stated


def _fits(target: Any, value: Any) -> bool:
    """Whether a value can stand where ``target`` keeps it (a vector for n, a number for r …)."""
    vector = isinstance(value, Vec3)
    constant = not symbols((value,))
    if isinstance(target, str):
        if target == "coords":
            return vector
        return vector == (target in VECTORS) and constant
    what = target[0]
    if what == "coord":
        return not vector
    if what == "point":
        return vector and constant
    return constant and not vector  # a coordinate, a dot product, a length: numbers
