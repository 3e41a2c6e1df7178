"""The working in a terminal: a rich renderable that describes, and the console prints; and the
same lines as plain text, which a command writes without rich when rich would print just them
(:func:`solver.cli.streams.print_view`)."""

from __future__ import annotations

from collections.abc import Iterator
from functools import partial
from typing import TYPE_CHECKING, Any

import sympy as sp

if TYPE_CHECKING:  # rich loads when a console prints the view, not with this module
    from rich.console import Console, ConsoleOptions, RenderResult
    from rich.text import Text

from ..core.derivation import Derivation
from ..core.vector import Vec3
from ..core.working import Eq
from ..printing import decimal, decimal_vec, fmt
from ..words import for_output, step_sentence, title
from .prose import Prose, keep, rich_text, wrap


def needs_decimal(value: Any) -> bool:
    """True for a value whose decimal helps: a non-integer number or a vector with one."""
    if isinstance(value, Vec3):
        return any(needs_decimal(c) for c in value)
    return (
        isinstance(value, sp.Expr)
        and value.is_number
        and not value.is_Integer
        and not value.has(sp.Float)  # a float is its own decimal
    )


def decimal_of(value: Any, style: str = "ascii") -> str:
    style = "unicode" if style == "unicode" else "ascii"
    if isinstance(value, Vec3):
        return decimal_vec(value, style=style)
    return decimal(value, style=style)


class DerivationView:
    """Title, then each step's sentence with its maths indented below it, decimals beside.

    In a console the sentences are wrapped to its width, never inside a piece of maths
    (:mod:`solver.render.prose`), and a line of maths is never wrapped at all: a long chain
    ``a = b = c …`` breaks before each '=', and a line still too long stays whole. Print it with
    ``crop=False`` so that such a line is not cut at the console's edge.
    """

    def __init__(self, derivation: Derivation, plain: bool = False, decimals: bool = True):
        self.derivation = derivation
        self.style = "ascii" if plain else "unicode"
        self.decimals = decimals

    def _pieces(self, math: Any, width: int) -> Iterator[tuple[str, str, str]]:
        """A line of maths as (indent, maths, decimal); a long chain a = b = c … breaks before
        each '=', aligned."""
        whole = fmt(math, self.style)
        last = math.items[-1] if isinstance(math, Eq) else None
        tail = ""
        if self.decimals and last is not None and needs_decimal(last):
            approx = "~" if self.style == "ascii" else "≈"
            tail = f"   {approx} {decimal_of(last, self.style)}"
        if isinstance(math, Eq) and len(math.items) > 2 and 4 + len(whole + tail) > width:
            head = fmt(math.items[0], self.style)
            pieces = [fmt(item, self.style) for item in math.items[1:]]
            for i, piece in enumerate(pieces):
                lead = "    " + (head if i == 0 else " " * len(head)) + " = "
                yield lead, piece, tail if i == len(pieces) - 1 else ""
            return
        yield "    ", whole, tail

    def _lines(self, math: Any, width: int) -> Iterator[Text]:
        for lead, maths, tail in self._pieces(math, width):
            line = _maths(lead)
            line.append(maths, style="bold cyan")
            if tail:
                line.append(tail, style="dim")
            yield line

    def _words(self, text: str) -> str:
        return for_output(text, self.style == "ascii")

    def _sentences(self, shown) -> Iterator[tuple[str, Any]]:
        """("title" | "sentence", text) and ("maths", math) in order, values shown by ``shown``."""
        yield "title", self._words(title(self.derivation, shown))
        for step in self.derivation:
            yield "sentence", self._words(step_sentence(step, shown))
            for math in step.lines:
                yield "maths", math

    def lines(self, width: int = 80) -> Iterator[Text]:
        """Every line as a Text, each sentence on one line (for files and tests)."""
        for kind, item in self._sentences(partial(fmt, style=self.style)):
            if kind == "maths":
                yield from self._lines(item, width)
                continue
            if kind == "sentence":
                yield rich_text()("")
            yield rich_text()(item, style="bold underline" if kind == "title" else "")

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        def shown(value: Any) -> str:
            return keep(fmt(value, self.style))

        for kind, item in self._sentences(shown):
            if kind == "maths":
                yield from self._lines(item, options.max_width)
                continue
            if kind == "sentence":
                yield rich_text()("")
            yield Prose(item, style="bold underline" if kind == "title" else "")

    def plain_text(self, width: int = 80) -> str:
        """The same view as plain text (no colour), for files and tests."""
        return "\n".join(t.plain for t in self.lines(width))

    def printed(self, width: int) -> list[str] | None:
        """The lines a console without colour, ``width`` wide, prints of this view (with
        ``crop=False``), made without rich; None when rich would change a character of them
        (a tab, a control character: only rich's own printing says what it does with one)."""
        out: list[str] = []
        for kind, item in self._sentences(lambda value: keep(fmt(value, self.style))):
            if kind == "maths":
                out += ["".join(piece) for piece in self._pieces(item, width)]
                continue
            if kind == "sentence":
                out.append("")
            out += wrap(item, width)
        return out if all(line.isprintable() for line in out) else None


def _maths(start: str) -> Text:
    """A line of maths: never wrapped (and never cut, when printed with ``crop=False``)."""
    return rich_text()(start, no_wrap=True, overflow="ignore")
