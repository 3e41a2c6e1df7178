"""A checked working as a piece of an HTML worked solution (``generate --working FILE``): what
templates/working.html.j2 lays out, every piece already written as text (the page escapes it)."""

from __future__ import annotations

from typing import Any

from ..check.feedback import sentences
from ..check.working.findings import WorkingCheck
from ..words import wording
from .working import WorkingView

MARKS = {"follows": "✓", "wrong": "✗", "unread": "?", "note": "·"}


def working_view(check: WorkingCheck) -> dict[str, Any]:
    """title, lines (line, text, verdict, mark, why, first), headline and the answer's sentences."""
    first = check.first_wrong
    lines = []
    for c in check.lines:
        show_why = c.noted
        lines.append(
            {
                "line": c.line,
                "text": c.text,
                "verdict": c.verdict,
                "mark": MARKS[c.verdict],
                "why": c.why() if show_why else "",
                "first": c.line == first,
            }
        )
    answer = sentences(check.answer) if check.answer is not None else [check.answer_error or ""]
    return {
        "title": wording()["working-view"]["title-page"],
        "lines": lines,
        "headline": WorkingView(check).headline(),
        "answer": answer,
    }
