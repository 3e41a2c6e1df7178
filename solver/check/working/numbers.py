"""When a value in a working is the value it should be: exactly, or as a decimal rounded to the
places it is written with (``4·857`` for 34/7). A decimal that is cut short (``4·85``) or wrong in
its last place is not the value: the line that writes it is wrong, and says which it is."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ...core.exact import sign, simplest
from ...core.vector import Vec3
from ...parse import Token
from .read import Line, Span

Value = sp.Expr | Vec3
Places = tuple[int | None, ...]  # per component (one for a number): decimal places, or exact


def places_of(line: Line, span: Span) -> Places:
    """How many decimal places each component of a span is written with (None: exact)."""
    tokens = line.parsers[0].tokens[span.start : span.end]
    if len(tokens) >= 2 and tokens[0].kind == "(" and tokens[-1].kind == ")":
        groups = _components(tokens[1:-1])
        if groups is not None:
            return tuple(_number_places(g) for g in groups)
    return (_number_places(tokens),)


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
    """A single decimal number (with an optional sign): its places; else None (exact)."""
    rest = [t for t in tokens if not (t.kind == "op" and t.text in "+-")]
    if len(rest) != 1 or rest[0].kind != "num" or rest[0].plain:
        return None
    text = rest[0].text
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


def _close(value: sp.Expr, exact: sp.Expr, places: int) -> bool:
    gap = abs(sp.N(exact - value, 40))
    return bool(gap <= sp.Rational(1, 2) * sp.Rational(10) ** -places * (1 + sp.Rational(1, 10**9)))


def agrees(value: Value, exact: Value, places: Places) -> bool:
    """The value is the exact one, or each decimal component is it rounded to its places."""
    if same(value, exact):
        return True
    if isinstance(value, Vec3) != isinstance(exact, Vec3):
        return False
    pairs = zip(value, exact, strict=True) if isinstance(value, Vec3) else [(value, exact)]
    spread = places if len(places) == 3 or not isinstance(value, Vec3) else (None,) * 3
    for (v, e), p in zip(pairs, spread, strict=False):
        if _has_symbols(e) or _has_symbols(v):
            if not same(v, e):
                return False
        elif not (same(v, e) or (p is not None and _close(v, e, p))):
            return False
    return True


@dataclass(frozen=True)
class Decimal:
    """A decimal component that is not its exact value: cut short, or off in its last place."""

    given: sp.Expr
    exact: sp.Expr
    places: int
    rounded: sp.Expr
    cut: bool


def rounded(exact: sp.Expr, places: int) -> sp.Expr:
    """The exact value rounded (half away from zero) to ``places`` decimal places."""
    scale = sp.Integer(10) ** places
    scaled = sp.N(abs(exact) * scale, 50)
    whole = sp.floor(scaled + sp.Rational(1, 2))
    return sp.Rational(int(whole), scale) * (1 if sign(exact) >= 0 else -1)


def near_misses(value: Value, exact: Value, places: Places) -> list[tuple[int | None, Decimal]]:
    """The decimal components that are near their exact value (within ten in the last place)
    but not right: each with its component index (None for a number)."""
    out: list[tuple[int | None, Decimal]] = []
    if isinstance(value, Vec3) and isinstance(exact, Vec3) and len(places) == 3:
        items = [(i, v, e, p) for i, (v, e, p) in enumerate(zip(value, exact, places, strict=True))]
    elif not isinstance(value, Vec3) and not isinstance(exact, Vec3):
        items = [(None, value, exact, places[0])]
    else:
        return out
    for i, v, e, p in items:
        if p is None or _has_symbols(e) or _close(v, e, p):
            continue
        if abs(sp.N(e - v, 30)) < sp.Rational(10) ** (1 - p):
            scale = sp.Integer(10) ** p
            cut = sp.Rational(int(sp.floor(sp.N(abs(e) * scale, 50))), scale)
            cut = cut if sign(e) >= 0 else -cut
            out.append((i, Decimal(v, simplest(e), p, rounded(e, p), same(cut, v))))
    return out


def component_texts(line: Line, span: Span) -> tuple[str, ...] | None:
    """The text of each component of a span written as one bracket (a, b, c), else None."""
    tokens = line.parsers[0].tokens[span.start : span.end]
    if len(tokens) < 2 or tokens[0].kind != "(" or tokens[-1].kind != ")":
        return None
    groups = _components(tokens[1:-1])
    if groups is None or any(not g for g in groups):
        return None
    return tuple(line.text[g[0].pos : g[-1].end] for g in groups)
