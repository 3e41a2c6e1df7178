"""When a value in a working is the value it should be: exactly, or as a decimal that passes the
number rule in force (:mod:`solver.check.rules`, the same rule and the same reading of digits as
the answer checker's, so ``x = 1.66`` gets one verdict in a working and in an answer). A decimal
that nearly passes (cut short under a rounding rule, off in its last digit, too few figures) is
not the value: the line that writes it is wrong, and says why, as the answer checker would.

Equations in t are compared as the notes compare them: two equations are the same step when they
have the same solutions (proportional polynomials, or the same set of real roots)."""

from __future__ import annotations

from contextvars import ContextVar
from dataclasses import dataclass
from decimal import Decimal as DecimalNumber

import sympy as sp

from ...core.exact import T, order_key, sign, simplest
from ...core.vector import Vec3
from ...parse import Token
from ..numbers import Written, agree, approx, at_place, literal, near_miss
from ..rules import DIGITS, Rules
from .read import Line, Span

Value = sp.Expr | Vec3
Places = tuple[int | None, ...]  # per component (one for a number): decimal places, or exact


def places_of(line: Line, span: Span) -> Places:
    """How many decimal places each component of a span is written with (None: exact)."""
    tokens, groups = _bracket(line, span)
    if groups is not None:
        return tuple(_number_places(g) for g in groups)
    return (_number_places(tokens),)


def _bracket(line: Line, span: Span) -> tuple[list[Token], list[list[Token]] | None]:
    """The span's tokens, and its three components when it is one bracket (a, b, c)."""
    tokens = line.parsers[0].tokens[span.start : span.end]
    if len(tokens) < 2 or tokens[0].kind != "(" or tokens[-1].kind != ")":
        return tokens, None
    return tokens, _components(tokens[1:-1])


def _components(tokens: list[Token]) -> list[list[Token]] | None:
    groups: list[list[Token]] = [[]]
    depth = 0
    for tok in tokens:
        depth += {"(": 1, ")": -1}.get(tok.kind, 0)
        if depth < 0:
            return None
        if tok.kind == "," and depth == 0:
            groups.append([])
        else:
            groups[-1].append(tok)
    return groups if len(groups) == 3 else None


def _number_places(tokens: list[Token]) -> int | None:
    """A decimal number (with an optional sign): its places. An expression with decimals in it
    (``1 + 0.67``, ``-2(0.67)``) is known to the places of its least precise decimal. None:
    exact (no decimal written)."""
    found = [_places(t.text) for t in tokens if t.kind == "num" and not t.plain]
    found = [p for p in found if p is not None]
    return min(found) if found else None


def _places(text: str) -> int | None:
    for point in ".·⋅∙":
        if point in text and "e" not in text.lower():
            return len(text.split(point, 1)[1])
    return None


def same(a: Value, b: Value) -> bool:
    """Exact equality of two numbers, vectors or expressions in t."""
    if isinstance(a, Vec3) != isinstance(b, Vec3):
        return False
    if isinstance(a, Vec3):
        return all(same(p, q) for p, q in zip(a, b, strict=True))  # type: ignore[arg-type]
    diff = sp.expand(a - b)
    if diff.free_symbols:
        return False
    return sign(diff) == 0


def _has_symbols(value: object) -> bool:
    return bool(getattr(value, "free_symbols", ()))


#: the number rule in force while a working is judged: the course's, the exercise's or the
#: option's, exactly as the answer checker takes it (one rule for answers and workings)
RULES: ContextVar[Rules] = ContextVar("working_rules", default=DIGITS)


def _written(value: sp.Expr, places: int) -> Written | None:
    """The decimal the student wrote (its exact value, to ``places`` places), as the answer
    checker reads a number: its digits, figures and last place."""
    if not getattr(value, "is_Rational", False):
        return None
    d = DecimalNumber(int(value.p)) / DecimalNumber(int(value.q))
    text = format(abs(d).quantize(DecimalNumber(1).scaleb(-places)), "f")
    return literal(value, text, False, sign(value) < 0)


def _one_agrees(v: sp.Expr, e: sp.Expr, p: int | None) -> bool:
    if same(v, e):
        return True
    if p is None or _has_symbols(e) or _has_symbols(v):
        return False
    w = _written(v, p)
    return w is not None and agree(w, e, RULES.get()) is not None


def may_be_unit(value: Vec3, places: Places) -> bool:
    """Whether a vector may be a unit vector to the digits it is written to (0.89, 0, −0.45 is
    (2, 0, −1)/√5 to 2 figures), by the answer checker's test (:func:`~..marks.unit_within`)
    under the number rule in force."""
    from ..marks import unit_within

    if sign(simplest(value.norm2() - 1)) == 0:
        return True
    if len(places) != 3 or all(p is None for p in places):
        return False
    comps = [
        (_written(c, p) if p is not None else None) or Written(c)
        for c, p in zip(value, places, strict=True)
    ]
    return unit_within(value, comps, RULES.get())


def agrees(value: Value, exact: Value, places: Places) -> bool:
    """The value is the exact one, or each decimal component passes the number rule in force."""
    if same(value, exact):
        return True
    if isinstance(value, Vec3) != isinstance(exact, Vec3):
        return False
    pairs = zip(value, exact, strict=True) if isinstance(value, Vec3) else [(value, exact)]
    spread = places if len(places) == 3 or not isinstance(value, Vec3) else (None,) * 3
    return all(_one_agrees(v, e, p) for (v, e), p in zip(pairs, spread, strict=False))


@dataclass(frozen=True)
class Decimal:
    """A decimal component that is not the value under the rule but nearly it: ``why`` as the
    answer checker says it ('truncated', 'last-digit', 'few', 'fewer', 'whole', 'tolerance'),
    with the rest of its reason (``reason``) and the exact value rounded at its last digit."""

    given: sp.Expr
    exact: sp.Expr
    places: int
    rounded: sp.Expr
    why: str
    reason: tuple = ()

    @property
    def cut(self) -> bool:
        return self.why == "truncated"


def rounded(exact: sp.Expr, places: int) -> sp.Expr:
    """The exact value rounded (half away from zero) to ``places`` decimal places."""
    return sp.Rational(str(at_place(approx(exact), DecimalNumber(1).scaleb(-places))))


def near_misses(value: Value, exact: Value, places: Places) -> list[tuple[int | None, Decimal]]:
    """The decimal components that are nearly their exact value under the rule in force (the
    answer checker's near misses) but not right: each with its component index (None for a
    number)."""
    out: list[tuple[int | None, Decimal]] = []
    if isinstance(value, Vec3) and isinstance(exact, Vec3) and len(places) == 3:
        items = [(i, v, e, p) for i, (v, e, p) in enumerate(zip(value, exact, places, strict=True))]
    elif not isinstance(value, Vec3) and not isinstance(exact, Vec3):
        items = [(None, value, exact, places[0])]
    else:
        return out
    for i, v, e, p in items:
        if p is None or _has_symbols(e) or _has_symbols(v) or _one_agrees(v, e, p):
            continue
        w = _written(v, p)
        reason = near_miss(w, e, RULES.get()) if w is not None else None
        if reason is not None:
            why = reason.pop("why")
            out.append((i, Decimal(v, simplest(e), p, rounded(e, p), why, tuple(reason.items()))))
    return out


def component_texts(line: Line, span: Span) -> tuple[str, ...] | None:
    """The text of each component of a span written as one bracket (a, b, c), else None."""
    groups = _bracket(line, span)[1]
    if groups is None or any(not g for g in groups):
        return None
    return tuple(line.text[g[0].pos : g[-1].end] for g in groups)


def decimal_slip(d: Decimal, step: str, given: str):
    """The finding for a decimal that nearly passes the rule: why, in the answer checker's
    terms (cut short, off in its last digit, too few figures …)."""
    from .findings import Fixed, wrong

    key = {"truncated": "decimal-cut", "last-digit": "decimal-last"}.get(d.why, f"decimal-{d.why}")
    values = dict(d.reason)
    return wrong(
        key,
        step,
        given=given,
        exact=d.exact,
        places=d.places,
        rounded=Fixed(d.rounded, d.places),
        **{k: v for k, v in values.items() if k not in ("exact", "given", "places")},
    )


# ----- equations in t -------------------------------------------------------------------------

MAX_DEGREE = 4


def poly(expr: sp.Expr) -> sp.Poly | None:
    """``expr`` as a polynomial in t (None when it is not one, or is of degree above 4)."""
    if expr.free_symbols - {T}:
        return None
    p = sp.Poly(sp.expand(expr), T)
    return p if p.degree() <= MAX_DEGREE else None


def proportional(a: sp.Expr, b: sp.Expr) -> bool:
    """a = k·b for a constant k ≠ 0 (as polynomials in t)."""
    pa, pb = poly(a), poly(b)
    if pa is None or pb is None or pa.is_zero or pb.is_zero or pa.degree() != pb.degree():
        return False
    la, lb = pa.LC(), pb.LC()
    return _zero(pa.as_expr() * lb - pb.as_expr() * la)


def _zero(expr: sp.Expr) -> bool:
    p = sp.Poly(sp.expand(expr), T)
    return all(sign(simplest(c)) == 0 for c in p.all_coeffs())


def real_roots(expr: sp.Expr) -> tuple[sp.Expr, ...] | None:
    """The real solutions of expr = 0, smallest first (None: not a polynomial in t, or 0 = 0)."""
    p = poly(expr)
    if p is None or p.is_zero:
        return None
    if p.degree() == 0:
        return ()
    found = sp.roots(p, T)
    if sum(found.values()) != p.degree():  # a quartic sympy cannot solve in radicals
        return None
    real = {simplest(r) for r in found if r.is_real}
    return tuple(sorted(real, key=order_key))


def equivalent(a: sp.Expr, b: sp.Expr) -> bool:
    """Same solutions: proportional, or the same non-empty set of real roots."""
    if proportional(a, b):
        return True
    ra, rb = real_roots(a), real_roots(b)
    if not ra or not rb or len(ra) != len(rb):
        return False
    return all(sign(simplest(x - y)) == 0 for x, y in zip(ra, rb, strict=True))


def degree(expr: sp.Expr) -> int | None:
    p = poly(expr)
    return None if p is None or p.is_zero else p.degree()


def coefficients(expr: sp.Expr) -> tuple[sp.Expr, ...]:
    """(a, b, c) of a t² + b t + c (or (a, b) of a linear one), highest power first."""
    p = poly(expr)
    return tuple(p.all_coeffs()) if p is not None else ()
