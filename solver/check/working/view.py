"""A checked working in the terminal: each line with its mark, the reason under every line that
does not simply follow, a headline, then the final answer as ``raysolve check`` shows it."""

from __future__ import annotations

from rich.console import Console, ConsoleOptions, RenderResult
from rich.padding import Padding
from rich.table import Table
from rich.text import Text

from ...words import ascii_text, wording
from .findings import LineCheck, WorkingCheck, say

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
            from ...render.verdict import VerdictView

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
        if c.answer is not None and c.answer.correct:
            return say("headline-right", {}, self.style)
        return say("headline-answer", {}, self.style)

    def _why(self, c: LineCheck) -> str:
        if c.verdict in ("wrong", "unread"):
            return c.why(self.style)
        if c.verdict == "follows" and any(f.key.startswith("follows-own") for f in c.findings):
            return c.why(self.style)
        return ""

    def _text(self, text: str) -> str:
        return ascii_text(text) if self.plain else text

    def plain_text(self, width: int = 100) -> str:
        import io

        out = io.StringIO()
        Console(file=out, width=width, no_color=True, _environ={}).print(self)
        return out.getvalue()


def _why_style(c: LineCheck) -> str:
    return {"wrong": "red", "unread": "yellow"}.get(c.verdict, "dim")


def batch_tables(batch: object, plain: bool = False) -> list:
    """A batch's workings: each row's first wrong line, and each exercise's commonest wrong step
    (nothing when the batch has no working column)."""
    from rich import box

    from .batch import row_workings, step_name, summary

    rows = row_workings(batch)
    if not rows:
        return []
    frame = box.ASCII if plain else box.HEAVY_HEAD

    def head(key: str) -> str:
        return wording()["working-view"][key]

    lines = Table(
        head("line"),
        head("student"),
        head("exercise"),
        head("first-wrong"),
        head("step"),
        title=head("title-rows"),
        box=frame,
    )
    for w in rows:
        first = "" if w.first_wrong is None else str(w.first_wrong)
        shown = w.error or (step_name(w.step) if w.step else "")
        lines.add_row(
            str(w.line),
            Text(w.student),
            Text(w.exercise),
            first,
            Text(ascii_text(shown) if plain else shown),
        )
    steps = Table(
        head("exercise"),
        head("workings"),
        head("with-a-wrong-line"),
        head("top-step"),
        title=head("title-steps"),
        box=frame,
    )
    for e in summary(batch)["exercises"]:
        top = e["top_step_name"] or ""
        if top:
            top = f"{top} ({e['top_step_count']})"
        steps.add_row(
            Text(e["exercise"]),
            str(e["workings"]),
            str(e["with_a_wrong_line"]),
            Text(ascii_text(top) if plain else top),
        )
    from .batch import headline

    return [
        Text(""),
        lines,
        Text(""),
        steps,
        Text(headline(rows) if not plain else ascii_text(headline(rows))),
    ]
