"""A checked working in the terminal: each line with its mark, the reason under every line that
does not simply follow, a headline, then the final answer as ``raysolve check`` shows it."""

from __future__ import annotations

from rich.console import Console, ConsoleOptions, RenderResult
from rich.padding import Padding
from rich.table import Table
from rich.text import Text

from ..check.working.findings import LineCheck, WorkingCheck, say
from ..errors import shown
from ..words import ascii_text

_MARKS = {
    "follows": ("✓", "ok", "green"),
    "wrong": ("✗", "x", "bold red"),
    "unread": ("?", "?", "yellow"),
    "note": ("·", "-", "dim"),
}


class WorkingView:
    """Describes a checked working; the console prints it (rich's renderable protocol)."""

    def __init__(self, check: WorkingCheck, plain: bool = False) -> None:
        self.check = check
        self.plain = plain
        self.style = "ascii" if plain else "unicode"

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        table = Table(box=None, show_header=False, padding=(0, 1, 0, 0))
        table.add_column(justify="right", style="dim")
        table.add_column()
        table.add_column(overflow="fold")
        for c in self.check.lines:
            symbol, ascii_mark, colour = _MARKS[c.verdict]
            mark = Text(ascii_mark if self.plain else symbol, style="" if self.plain else colour)
            table.add_row(str(c.line), mark, Text(self._text(c.text)))
            why = self._why(c)
            if why:
                table.add_row("", "", Text(why, style="" if self.plain else _why_style(c)))
        yield table
        yield Text("")
        yield Text(self.headline(), style="" if self.plain else "bold")
        if self.check.answer is not None:
            from .verdict import VerdictView

            yield Padding(VerdictView(self.check.answer, self.plain), (1, 0, 0, 0))
        elif self.check.answer_error:
            yield Text(self._text(self.check.answer_error))

    def headline(self) -> str:
        c = self.check
        unread = sum(1 for x in c.lines if x.verdict == "unread")
        if c.first_wrong is not None:
            return say("headline-lines", {"line": c.first_wrong}, self.style)
        if unread:
            return say("headline-unread", {"count": unread}, self.style)
        if c.answer is None:
            return say("headline-no-answer", {}, self.style)
        if c.answer.correct:
            return say("headline-right", {}, self.style)
        return say("headline-answer", {}, self.style)

    def _why(self, c: LineCheck) -> str:
        return c.why(self.style) if c.noted else ""

    def _text(self, text: str) -> str:
        text = shown(text)  # a line of the student's working
        return ascii_text(text) if self.plain else text

    def plain_text(self, width: int = 100) -> str:
        import io

        out = io.StringIO()
        Console(file=out, width=width, no_color=True, _environ={}).print(self)
        return out.getvalue()


def _why_style(c: LineCheck) -> str:
    return {"wrong": "red", "unread": "yellow"}.get(c.verdict, "dim")
