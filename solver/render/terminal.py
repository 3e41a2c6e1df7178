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
from ..printing import decimal, fmt
from .words import step_sentence, title


def needs_decimal(value: Any) -> bool:
    """True for a value whose decimal helps: a non-integer number or a vector with one."""
    if isinstance(value, Vec3):
        return any(needs_decimal(c) for c in value)
    return isinstance(value, sp.Expr) and value.is_number and not value.is_Integer


def decimal_of(value: Any) -> str:
    if isinstance(value, Vec3):
        return "(" + ", ".join(decimal(c) for c in value) + ")"
    return decimal(value)


class DerivationView:
    """Title, then each step's sentence with its maths indented below it, decimals beside."""

    def __init__(self, derivation: Derivation, plain: bool = False, decimals: bool = True):
        self.derivation = derivation
        self.style = "ascii" if plain else "unicode"
        self.decimals = decimals

    def _line(self, math: Any) -> Text:
        line = Text("    ")
        line.append(fmt(math, self.style), style="bold cyan")
        last = math.items[-1] if isinstance(math, Eq) else None
        if self.decimals and last is not None and needs_decimal(last):
            approx = "~" if self.style == "ascii" else "≈"
            line.append(f"   {approx} {decimal_of(last)}", style="dim")
        return line

    def lines(self) -> Iterator[Text]:
        show = partial(fmt, style=self.style)
        yield Text(title(self.derivation, show), style="bold underline")
        for step in self.derivation:
            yield Text("")
            yield Text(step_sentence(step, show))
            for math in step.lines:
                yield self._line(math)

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        yield from self.lines()

    def plain_text(self) -> str:
        """The same view as plain text (no colour), for files and tests."""
        return "\n".join(t.plain for t in self.lines())
