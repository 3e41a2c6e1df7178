"""A class's workings in a batch view: each row's first wrong line, and each exercise's
commonest wrong step (the optional 'working' column of ``check --batch``)."""

from __future__ import annotations

from rich.table import Table
from rich.text import Text

from ..errors import shown as outside
from ..words import ascii_text, wording


def batch_tables(batch: object, plain: bool = False) -> list:
    """A batch's workings: each row's first wrong line, and each exercise's commonest wrong step
    (nothing when the batch has no working column)."""
    from rich import box

    from ..classwork.workings import row_workings, step_name, summary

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
            Text(outside(w.student)),
            Text(outside(w.exercise)),
            first,
            Text(ascii_text(outside(shown)) if plain else outside(shown)),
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
        top = ", ".join(step_name(t) for t in e.get("top_steps", ()))  # ties all shown
        if top:
            top = f"{top} ({e['top_step_count']})"
        steps.add_row(
            Text(outside(e["exercise"])),
            str(e["workings"]),
            str(e["with_a_wrong_line"]),
            Text(ascii_text(top) if plain else top),
        )
    from ..classwork.workings import headline

    return [
        Text(""),
        lines,
        Text(""),
        steps,
        Text(headline(rows) if not plain else ascii_text(headline(rows))),
    ]
