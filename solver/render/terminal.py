"""The working in a terminal: a rich renderable that describes, and the console prints."""

from __future__ import annotations

from collections.abc import Iterator
from functools import partial
from typing import Any

import sympy as sp
from rich.console import Console, ConsoleOptions, RenderResult
from rich.text import Text

from ..core.derivation import Derivation
from ..core.vector import Vec3
from ..core.working import Eq
from ..printing import decimal, decimal_vec, fmt
from ..words import for_output, step_sentence, title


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
    """Title, then each step's sentence with its maths indented below it, decimals beside."""

    def __init__(self, derivation: Derivation, plain: bool = False, decimals: bool = True):
        self.derivation = derivation
        self.style = "ascii" if plain else "unicode"
        self.decimals = decimals

    def _lines(self, math: Any, width: int) -> Iterator[Text]:
        """A line of maths; a long chain a = b = c … breaks before each '=', aligned."""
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
                line = Text("    " + (head if i == 0 else " " * len(head)) + " = ")
                line.append(piece, style="bold cyan")
                if i == len(pieces) - 1 and tail:
                    line.append(tail, style="dim")
                yield line
            return
        line = Text("    ")
        line.append(whole, style="bold cyan")
        if tail:
            line.append(tail, style="dim")
        yield line

    def _words(self, text: str) -> str:
        return for_output(text, self.style == "ascii")

    def lines(self, width: int = 80) -> Iterator[Text]:
        show = partial(fmt, style=self.style)
        yield Text(self._words(title(self.derivation, show)), style="bold underline")
        for step in self.derivation:
            yield Text("")
            yield Text(self._words(step_sentence(step, show)))
            for math in step.lines:
                yield from self._lines(math, width)

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        yield from self.lines(options.max_width)

    def plain_text(self, width: int = 80) -> str:
        """The same view as plain text (no colour), for files and tests."""
        return "\n".join(t.plain for t in self.lines(width))
