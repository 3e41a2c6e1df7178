"""The catalogue's extras in a terminal: the question, what the notes print, errata, readings."""

from __future__ import annotations

from rich import box
from rich.console import Group
from rich.panel import Panel
from rich.text import Text

from ..exercise import Exercise
from ..words import for_output as _words
from ..words import wording
from .prose import Prose


def question_text(ex: Exercise, plain: bool = False) -> Prose:
    """The id, the section and title, then the question (wrapped, never inside its maths)."""
    text = Text()
    text.append(f"{ex.id}", style="bold")
    where = f"§{ex.section}, {ex.title}" if ex.section else ex.title  # a kind with no section
    text.append(_words(f"  ({where})\n", plain), style="dim")
    text.append(_words(ex.question, plain))
    return Prose(text)


def errata_panel(ex: Exercise, plain: bool = False) -> Panel | None:
    """A boxed note listing each misprint: what the notes print, what is right, and why."""
    if not ex.errata and not ex.notes:
        return None
    words = wording()["errata"]
    parts: list[Prose] = []
    for e in ex.errata:
        t = Text()
        t.append(words["printed"], style="bold")
        t.append(_words(e.printed, plain) + "\n")
        t.append(words["correct"], style="bold")
        t.append(_words(e.correct, plain) + "\n", style="green")
        t.append(_words(e.why, plain), style="italic")
        parts.append(Prose(t))
    for note in ex.notes:
        parts.append(Prose(_words(note, plain), style="italic"))
    key = "title-with-notes" if ex.errata and ex.notes else "title" if ex.errata else "title-notes"
    title = words[key].format(count=len(ex.errata))
    body = Group(*[item for p in parts for item in (p, Text(""))][:-1])
    frame = box.ASCII if plain else box.ROUNDED
    return Panel(body, title=title, border_style="yellow", expand=True, box=frame)
