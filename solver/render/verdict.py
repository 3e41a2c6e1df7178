"""A checked answer in the terminal: a renderable that describes, the console prints; and, for a
right answer, the same lines as plain text, written without rich where rich would print just
them (:func:`solver.cli.streams.print_view`). A checked class is :mod:`solver.render.batch`."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..check.feedback import say, sentences, shower
from ..check.verdict import Verdict
from ..errors import shown as outside
from ..words import ascii_text
from .prose import Prose, rich_text, wrap

if TYPE_CHECKING:  # rich loads when a console prints the view (a right answer needs none)
    from rich.console import Console, ConsoleOptions, RenderResult
    from rich.table import Table

_STYLE = {"right": "bold green", "partly": "bold yellow", "wrong": "bold red"}
_MARK = {True: ("✓", "ok"), False: ("✗", "x"), "follow-through": ("✓ ft", "ok ft")}


class VerdictView:
    """The headline (green, yellow or red), each part marked, then the feedback sentences."""

    def __init__(self, verdict: Verdict, plain: bool = False):
        self.verdict = verdict
        self.style = "ascii" if plain else "unicode"
        self.plain = plain

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        v = self.verdict
        lines = sentences(v, self.style)
        yield Prose(lines[0], style=_STYLE[v.status])
        if not v.correct:
            yield self._parts()
        for line in lines[1:]:
            yield Prose(line, indent="  ")  # wrapped, never inside a piece of maths

    def printed(self, width: int) -> list[str] | None:
        """The lines a console without colour, ``width`` wide, prints of a right answer's view,
        made without rich; None for any other (its table is rich's), or when rich would change
        a character of them or cut a line."""
        if not self.verdict.correct:
            return None
        lines = sentences(self.verdict, self.style)
        out = wrap(lines[0], width)
        for line in lines[1:]:
            out += ["  " + piece for piece in wrap(line, width - 2)]
        fits = all(line.isprintable() and len(line) <= width for line in out)
        return out if fits else None

    def _parts(self) -> Table:
        from rich.table import Table

        Text = rich_text()
        show = shower(self.style)
        table = Table("part", "given", "expected", "", box=None, padding=(0, 2, 0, 2))
        for p in self.verdict.parts:
            expected = "" if p.expected is None else _shown(p.expected, show, self.style)
            key = "follow-through" if p.how == "follow-through" else p.correct
            mark = _MARK[key][1 if self.plain else 0]
            given = p.given or ("-" if self.plain else "—")
            shown = ascii_text(given) if self.plain else given
            table.add_row(
                Text(outside(p.name)), Text(outside(shown)), Text(expected), mark
            )  # Text: no markup
        return table

    def plain_text(self, width: int = 100) -> str:
        import io

        from rich.console import Console

        out = io.StringIO()
        Console(file=out, width=width, no_color=True, _environ={}).print(self)
        return out.getvalue()


#: what a word the checker expects means, as the headline says it ('miss': no intersection)
_WORDS = {"miss": "status-miss", "none": "status-miss", "contained": "status-contained"}


def _shown(value, show, style: str) -> str:
    if isinstance(value, list):
        return ", ".join(show(v) for v in value)
    if isinstance(value, str) and value in _WORDS:
        return say("expected", _WORDS[value], {}, style)
    return show(value)
