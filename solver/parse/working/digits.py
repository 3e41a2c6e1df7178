"""How a number in a line of working was written: the decimal places of each component of a span,
the text of each component of a bracket, and the :class:`~solver.parse.answer.Written` the number
rule reads, made by the answer reader's own :func:`~solver.parse.answer.literal` (so ``x = 1.66``
is the same number, written the same way, in a working and in an answer)."""

from __future__ import annotations

from decimal import Decimal

import sympy as sp

from ...core.exact import sign
from ..answer.reader import _components
from ..answer.written import Written, literal
from ..tokens import Token
from .read import Line, Span

Places = tuple[int | None, ...]  # per component (one for a number): decimal places, or exact


def places_of(line: Line, span: Span) -> Places:
    """How many decimal places each component of a span is written with (None: exact)."""
    tokens = line.parsers[0].tokens[span.start : span.end]
    groups = _components(tokens)
    if groups is not None:
        return tuple(_number_places(g) for g in groups)
    return (_number_places(tokens),)


def _number_places(tokens: list[Token]) -> int | None:
    """A decimal number (with an optional sign): its places, as the answer reader reads its
    digits. An expression with decimals in it (``1 + 0.67``, ``-2(0.67)``) is known to the
    places of its least precise decimal. None: exact (no decimal written; a number with an
    exponent, ``2e-3``, is read as exact here)."""
    read = [literal(t.value, t.text, t.plain, False) for t in tokens if t.kind == "num"]
    found = [w.places for w in read if w.literal == "decimal" and "e" not in w.text.lower()]
    return min(found) if found else None


def component_texts(line: Line, span: Span) -> tuple[str, ...] | None:
    """The text of each component of a span written as one bracket (a, b, c), else None."""
    groups = _components(line.parsers[0].tokens[span.start : span.end])
    if groups is None or any(not g for g in groups):
        return None
    return tuple(line.text[g[0].pos : g[-1].end] for g in groups)


def written_at(value: sp.Expr, places: int | None) -> Written:
    """The number a component stands for, as the number rule reads it: its value written to
    ``places`` decimal places (a decimal literal, read by the answer reader's :func:`literal`),
    or an exact form (``places`` None, or a value that is not a rational)."""
    if places is None or not getattr(value, "is_Rational", False):
        return Written(value)
    d = Decimal(int(value.p)) / Decimal(int(value.q))
    text = format(abs(d).quantize(Decimal(1).scaleb(-places)), "f")
    return literal(value, text, False, sign(value) < 0)
