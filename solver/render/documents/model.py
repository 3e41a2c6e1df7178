"""What a document template is given: each item's words and maths, already in its format.

The templates lay out; this module decides nothing about layout, only what each piece says, in
the order of the terminal view (title, then each step's sentence and its lines, decimals beside).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from markupsafe import Markup

from ...core.working import Approx, Eq
from ...printing import fmt as print_fmt
from ...printing import to_latex
from ..terminal import decimal_of, needs_decimal
from .text import TEXT, filled, heading, md_latex, sentence


@dataclass(frozen=True)
class Row:
    """One line of working, split for alignment at its first relation: ``left rel right``.

    ``left`` and ``rel`` are empty for a line that is not a chain of equalities; ``approx`` is
    the decimal the terminal shows beside an inexact last value (empty when it shows none).
    """

    left: str
    rel: str
    right: str
    approx: str


@dataclass(frozen=True)
class StepView:
    key: str
    sentence: str
    rows: tuple[Row, ...]


@dataclass(frozen=True)
class ItemView:
    id: str | None
    anchor: str
    heading: str
    question: str
    title: str
    steps: tuple[StepView, ...]
    errata: tuple[dict[str, str], ...] = ()
    notes: tuple[str, ...] = ()
    figure: dict[str, str] | None = field(default=None)
    answer: str = ""
    working: dict[str, Any] | None = None  # a checked working (generate --working), html only


def _maths(fmt: str):
    if fmt == "html":
        return lambda v: Markup(print_fmt(v, "mathml"))
    if fmt == "md":
        return md_latex
    return to_latex


def row(math: Any, fmt: str) -> Row:
    """A line of working in ``fmt`` (LaTeX for tex and md, MathML markup for html)."""
    show = _maths(fmt)
    last = math.items[-1] if isinstance(math, Eq) else None
    approx = show(Approx(last)) if last is not None and needs_decimal(last) else ""
    if isinstance(math, Eq) and len(math.items) >= 2:
        first, rest = math.items[0], math.items[1:]
        rhs = rest[0] if len(rest) == 1 else Eq(tuple(rest))
        if isinstance(rest[0], Approx):  # "x ≈ 0.5" has no "=" to align on
            return Row(show(first), "", show(rhs), approx)
        return Row(show(first), "=", show(rhs), approx)
    return Row("", "", show(math), approx)


# Documents break a long chain a = b = c … where the terminal does at its usual width, so every
# format shows the same lines of working as `raysolve` prints (and no line runs off a page).
TERMINAL_WIDTH = 80


def breaks(math: Any) -> bool:
    """True when the terminal (80 columns, decimals shown) puts each '= …' of ``math`` on a
    line of its own."""
    if not (isinstance(math, Eq) and len(math.items) > 2):
        return False
    last = math.items[-1]
    tail = f"   ≈ {decimal_of(last, 'unicode')}" if needs_decimal(last) else ""
    return 4 + len(print_fmt(math, "unicode") + tail) > TERMINAL_WIDTH


def rows(math: Any, fmt: str) -> tuple[Row, ...]:
    """A line of working as the document's rows: one, or one per '=' of a long chain (the
    decimal beside the last), aligned on the '='."""
    if not breaks(math):
        return (row(math, fmt),)
    show = _maths(fmt)
    last = math.items[-1]
    approx = show(Approx(last)) if needs_decimal(last) else ""
    pieces = math.items[1:]
    out = []
    for i, piece in enumerate(pieces):
        rel = "" if isinstance(piece, Approx) else "="
        left = show(math.items[0]) if i == 0 else ""
        out.append(Row(left, rel, show(piece), approx if i == len(pieces) - 1 else ""))
    return tuple(out)


def anchor(text: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in text.lower()).strip("-") or "item"


def item_view(item: Any, fmt: str, index: int, figure: dict[str, str] | None = None) -> ItemView:
    """The view of one DocItem in ``fmt``."""
    text = TEXT[fmt]
    derivation = item.solution.derivation
    steps = tuple(
        StepView(s.key, sentence(s, fmt), tuple(r for m in s.lines for r in rows(m, fmt)))
        for s in derivation
    )
    errata = tuple(
        {"printed": text(e.printed), "correct": text(e.correct), "why": text(e.why)}
        for e in item.errata
    )
    return ItemView(
        id=text(item.id) if item.id else None,
        anchor=anchor(item.id or f"item-{index + 1}"),
        heading=text(item.heading),
        question=text(item.question),
        title=heading(derivation, fmt),
        steps=steps,
        errata=errata,
        notes=tuple(text(n) for n in item.notes),
        figure=figure,
        answer=filled(*item.answer, fmt) if item.answer else "",
        working=_working(item, fmt),
    )


def _working(item: Any, fmt: str) -> dict[str, Any] | None:
    """A checked working's view for the HTML page (other formats leave it out)."""
    check = getattr(item, "working", None)
    if check is None or fmt != "html":
        return None
    from ..working_html import working_view

    return working_view(check)
