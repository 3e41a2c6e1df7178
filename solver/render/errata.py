"""The catalogue's extras in a terminal: the question, what the notes print, errata, readings."""

from __future__ import annotations

from rich.console import Group
from rich.panel import Panel
from rich.text import Text

from ..catalogue import Exercise


def question_text(ex: Exercise) -> Text:
    text = Text()
    text.append(f"{ex.id}", style="bold")
    text.append(f"  (§{ex.section}, {ex.title})\n", style="dim")
    text.append(ex.question)
    return text


def errata_panel(ex: Exercise, plain: bool = False) -> Panel | None:
    """A boxed note listing each misprint: what the notes print, what is right, and why."""
    if not ex.errata and not ex.notes:
        return None
    parts: list[Text] = []
    for e in ex.errata:
        t = Text()
        t.append("The notes print: ", style="bold")
        t.append(e.printed + "\n")
        t.append("It should be:    ", style="bold")
        t.append(e.correct + "\n", style="green")
        t.append(e.why, style="italic")
        parts.append(t)
    for note in ex.notes:
        parts.append(Text(note, style="italic"))
    title = f"Errata ({len(ex.errata)})" if ex.errata else "Note"
    if ex.errata and ex.notes:
        title += " and notes"
    body = Group(*[item for p in parts for item in (p, Text(""))][:-1])
    return Panel(body, title=title, border_style="yellow", expand=True)
