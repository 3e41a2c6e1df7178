"""A value a student wrote — a number or a vector, in an answer or a line of working — against
the value it should be, under the number rule (:mod:`.numbers` judges each number): a point or
a direction component by component, along another vector, of unit length to the digits written;
and a working's values, exact or as decimals that pass the rule, so ``x = 1.66`` gets one verdict
in a working and in an answer (a decimal that nearly passes is a slip, said in the answer
checker's terms). Each decimal of a working is the answer reader's
:class:`~solver.parse.answer.Written` (:func:`~solver.parse.working.written_at`)."""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from contextvars import ContextVar
from decimal import Decimal
from fractions import Fraction
from typing import NamedTuple

import sympy as sp

from ..core.exact import is_unit, same, sign, simplest
from ..core.vector import Vec3
from ..parse.answer.pieces import Piece
from ..parse.answer.written import Written
from ..parse.working import Line, Places, Span, component_texts, written_at
from .numbers import Kept, agree, approx, near_miss, slack
from .numbers import same as same_constant
from .rules import DIGITS, Rules

_NORMED = Kept()


def parallel(piece: Piece, target: Vec3, rules: Rules) -> int:
    """1 when the piece points along ``target`` (any length), −1 when opposite, 0 otherwise.

    Each component may be off by what its digits allow (its last place), no more.
    """
    if piece.kind != "point":
        return 0
    g: Vec3 = piece.value  # type: ignore[assignment]
    if all(w.literal != "decimal" for w in piece.comps) and rules.by_digits:
        if not (g.cross(target)).is_zero():
            return 0
        return 1 if approx(sp.expand(g.dot(target))) > 0 else -1
    gs, norm_g = _normed(g)
    ts, norm_t = _normed(target)
    if norm_g == 0 or norm_t == 0:
        return 0
    u = [slack(w, rules) + Decimal("1e-30") for w in piece.comps]
    for s in (1, -1):
        k = s * norm_g / norm_t
        if all(abs(a - k * b) <= e for a, b, e in zip(gs, ts, u, strict=True)):
            return s
    return 0


def near_zero(piece: Piece, value: Callable[[Vec3], sp.Expr], bound: Decimal) -> bool:
    """Whether ``value`` (zero on the object) is zero at the point, to the digits written."""
    found = value(piece.value)  # type: ignore[arg-type]
    if not found.is_Rational:
        found = sp.expand(found)
    if bound == 0:
        return same_constant(found, sp.Integer(0))
    return abs(approx(found)) <= bound


def _normed(v: Vec3) -> tuple[list[Decimal], Decimal]:
    """The decimals of ``v`` and their length, kept by the vector object (an answer's is
    compared with each of the catalogue's wrong values; theirs are the exercise's)."""
    kept = _NORMED.get(id(v))
    if kept is None or kept[0] is not v:
        ds = [approx(c) for c in v]
        kept = _NORMED.put(id(v), (v, ds, sum(c * c for c in ds).sqrt()))  # its id its own
    return kept[1], kept[2]


def apart(p: Vec3, q: Vec3) -> Decimal:
    """Σ|pᵢ − qᵢ| of two points in decimals (how far a wrong point is from a crossing)."""
    a, b = _normed(p)[0], _normed(q)[0]
    return abs(a[0] - b[0]) + abs(a[1] - b[1]) + abs(a[2] - b[2])


def unit_length(piece: Piece, rules: Rules) -> bool:
    """Whether the vector may be a unit vector, given the digits it is written to."""
    return unit_within(piece.value, piece.comps, rules)  # type: ignore[arg-type]


def unit_within(value: Vec3, comps: Sequence[Written], rules: Rules) -> bool:
    """Whether ``value``, its components written as ``comps``, may be a unit vector to the
    digits written (the answer's test, and a working's)."""
    g = [approx(c) for c in value]
    length = sum(c * c for c in g).sqrt()
    bound = sum((slack(w, rules) * 2 * abs(c) for w, c in zip(comps, g, strict=True)))
    return abs(length * length - 1) <= bound + Decimal("1e-30")


# ----- a line of working's values ---------------------------------------------------------------

Value = sp.Expr | Vec3

#: the number rule in force while a working is judged: the course's, the exercise's or the
#: option's, exactly as the answer checker takes it (one rule for answers and workings)
RULES: ContextVar[Rules] = ContextVar("working_rules", default=DIGITS)


class Miss(NamedTuple):
    """A decimal component nearly its exact value, not right: why, as :func:`near_miss` says."""

    exact: sp.Expr
    places: int
    reason: dict


def _decimal(v: sp.Expr, e: sp.Expr, p: int | None) -> bool:
    """Whether a component is a decimal the rule judges: written with decimal places, a
    rational value, and an exact value with no t in it."""
    return p is not None and getattr(v, "is_Rational", False) and not e.free_symbols


def _passes(v: sp.Expr, e: sp.Expr, p: int | None) -> bool:
    """Exactly the value, or passing the rule as the answer checker judges it: a decimal by its
    digits, and, under a tolerance rule, any number within it (33/20 for 5/3 within ±0.05)."""
    if same(v, e):
        return True
    rules = RULES.get()
    if _decimal(v, e, p):
        return agree(written_at(v, p), e, rules) is not None
    if rules.by_digits or v.free_symbols or e.free_symbols:
        return False
    return agree(written_at(v, None), e, rules) is not None


def _pairs(value: Value, exact: Value, places: Places) -> list[tuple] | None:
    """(index or None, component, exact value, places) of each; None: a vector and a number."""
    if isinstance(value, Vec3) != isinstance(exact, Vec3):
        return None
    if not isinstance(value, Vec3):
        return [(None, value, exact, p) for p in places[:1]]
    spread = places if len(places) == 3 else (None,) * 3
    return list(zip(range(3), value, exact, spread, strict=True))  # type: ignore[arg-type]


def agrees(value: Value, exact: Value, places: Places) -> bool:
    """The value is the exact one, or each decimal component passes the number rule in force."""
    if same(value, exact):
        return True
    pairs = _pairs(value, exact, places)
    return pairs is not None and all(_passes(v, e, p) for _, v, e, p in pairs)


def near_misses(value: Value, exact: Value, places: Places) -> list[tuple[int | None, Miss]]:
    """The decimal components that are nearly their exact value under the rule in force (the
    answer checker's near misses) but not right: each with its component index (None for a
    number)."""
    out: list[tuple[int | None, Miss]] = []
    for i, v, e, p in _pairs(value, exact, places) or ():
        if not _decimal(v, e, p) or _passes(v, e, p):
            continue
        reason = near_miss(written_at(v, p), e, RULES.get())
        if reason is not None:
            out.append((i, Miss(simplest(e), p, reason)))
    return out


def holds(op: str, value: sp.Expr, bound: sp.Expr) -> bool:
    """Whether ``value op bound`` is true (op one of <, >, <=, >=)."""
    s = sign(simplest(value - bound))
    return {"<": s < 0, ">": s > 0, "<=": s <= 0, ">=": s >= 0}[op]


def may_be_unit(value: Vec3, places: Places) -> bool:
    """Whether a vector may be a unit vector to the digits it is written to (0.89, 0, −0.45 is
    (2, 0, −1)/√5 to 2 figures), by the answer checker's test (:func:`unit_within`)
    under the number rule in force."""
    if is_unit(value):
        return True
    if len(places) != 3 or all(p is None for p in places):
        return False
    comps = [written_at(c, p) for c, p in zip(value, places, strict=True)]
    return unit_within(value, comps, RULES.get())


#: a number written out on its own, with its sign (−0.408, 2, 0·5)
_NUMBER = re.compile(r"\s*[-−+]?\s*(\d+([.·]\d*)?|[.·]\d+)\s*")
#: a decimal in a component's text (an expression with none in it is exact: 5/3, 1/√6)
_DECIMAL = re.compile(r"\d[.·]|[.·]\d")


def allowance(line: Line, span: Span, env: dict, quantities: dict) -> tuple[sp.Expr, ...] | None:
    """How far the value of an expression of decimals (``-0.4472(0.894, 0, -0.447) - L``) may
    be from the value it stands for, by the digits written: each decimal is known to its last
    digit (the answer checker's slack, :func:`~.numbers.slack`), carried through the expression
    (to first order, with the square of the whole slack for the products), a bound per
    component. None for a number or a bracket of numbers written out (those are judged digit
    by digit, as an answer is), a line with ±, or an expression with no decimal in it."""
    texts = component_texts(line, span) or (span.text,)
    if line.has_pm or not any(_DECIMAL.search(t) and not _NUMBER.fullmatch(t) for t in texts):
        return None  # (5/3, 0, −1.4): numbers and exact forms written out, judged by digits
    bumps = [(i, Fraction(str(slack(w, RULES.get())))) for i, w in line.decimals(span)]
    if not bumps:
        return None
    base = line.values(span, env, quantities)[0]
    total = [sp.Integer(0)] * (3 if isinstance(base, Vec3) else 1)
    for i, h in bumps:
        moved = line.values(span, env, quantities, {i: h})[0]
        if isinstance(moved, Vec3) != isinstance(base, Vec3):
            return None
        pairs = zip(moved, base, strict=True) if isinstance(base, Vec3) else [(moved, base)]
        total = [a + abs(m - b) for a, (m, b) in zip(total, pairs, strict=True)]
    square = sp.Rational(sum(h for _, h in bumps)) ** 2
    bracket = component_texts(line, span) is not None
    plain = [_NUMBER.fullmatch(t) or not _DECIMAL.search(t) or _numbers(t, bracket) for t in texts]
    if len(plain) != len(total):
        plain = [False] * len(total)
    # a bracket's component of numbers alone, in (1 + 0.667, 0, −1.4), is the number it is
    # worth, as the answer checker reads it (1 + 0.6 is 8/5, not 5/3 to 0.6's digits): no bound
    return tuple(None if p else a + square for a, p in zip(total, plain, strict=True))


def _numbers(text: str, bracket: bool) -> bool:
    """A bracket's component written in numbers alone (no name: not t, not n·L)."""
    return bracket and not any(ch.isalpha() for ch in text)


def within(
    value: Value, exact: Value, bounds: tuple[sp.Expr | None, ...] | None, places: Places = ()
) -> bool:
    """Whether each component of ``value`` is within its bound of the exact value; one with
    no bound (written out) passes by its digits, as an answer's component does."""
    if bounds is None or isinstance(value, Vec3) != isinstance(exact, Vec3):
        return False
    pairs = zip(value, exact, strict=True) if isinstance(value, Vec3) else [(value, exact)]
    spread = places if len(places) == len(bounds) else (None,) * len(bounds)
    for (v, e), bound, p in zip(pairs, bounds, spread, strict=True):
        if bound is None:
            if not _passes(v, e, p):
                return False
            continue
        gap = v - e
        if gap.free_symbols or bound.free_symbols or abs(approx(gap)) > approx(bound):
            return False
    return True
