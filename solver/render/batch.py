"""A checked class in the terminal: a table per student and per exercise, the class's mistakes
and the rows not marked (a renderable that describes, the console prints)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rich.box import SIMPLE_HEAVY, Box
from rich.console import Console, ConsoleOptions, RenderResult
from rich.table import Table
from rich.text import Text

from ..errors import shown as outside
from ..words import message

if TYPE_CHECKING:  # a batch's machinery (csv, the report, the tallies) loads with a batch
    from ..classwork.batch import Batch

#: SIMPLE_HEAVY in ASCII: a rule under the header and no vertical lines, so that the longest
#: exercise id and the longest code both fit in 80 columns and neither is ever cut
_ASCII_SIMPLE = Box("    \n    \n -- \n    \n    \n -- \n    \n    \n", ascii=True)


def _table(*headers: str, title: str, style: Box) -> Table:
    """A batch table: a rule under the header, columns two spaces apart, no outer edge."""
    return Table(
        *headers,
        title=title,
        box=style,
        show_edge=False,
        pad_edge=False,
        collapse_padding=True,
    )


#: the most rows a batch's terminal tables show; the report (--report) has every row
MAX_SHOWN = 200


def _more(count: int, what: str) -> str | None:
    """The caption of a table cut at MAX_SHOWN rows."""
    if count <= MAX_SHOWN:
        return None
    return f"the first {MAX_SHOWN} of {count} {what}: the report (--report FILE) has them all"


class BatchView:
    """A table per student and per exercise, the class's mistakes, and the bad rows.

    A table longer than :data:`MAX_SHOWN` rows shows its first rows and says how many more the
    report has, so a class of a million rows prints in seconds rather than many minutes.
    """

    def __init__(self, batch: Batch, plain: bool = False):
        self.batch = batch
        from ..classwork.batch import summary

        self.summary = summary(batch)
        self.plain = plain
        self._box = _ASCII_SIMPLE if plain else SIMPLE_HEAVY

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        s = self.summary
        if not s["rows"]:  # a header and nothing under it: no tables of nothing, no mean
            yield Text(message("batch-no-rows"), style="bold")
            return
        yield self._groups("student", s["students"])
        yield Text("")
        yield self._groups("exercise", s["exercises"])
        yield Text("")
        yield self._mistakes()
        marks = self.batch.marks  # the first rows not marked are kept, however many rows
        bad, unmarked = marks.unmarked, marks.rows - marks.marked
        if bad:
            yield Text("")
            table = _table(
                "line",
                "student",
                "exercise",
                "status",
                "problem",
                title="Rows not marked",
                style=self._box,
            )
            _no_cut(table, 2, [r.exercise for r in bad[:MAX_SHOWN]])
            for r in bad[:MAX_SHOWN]:
                table.add_row(
                    str(r.line),
                    Text(outside(r.student)),
                    Text(outside(r.exercise)),
                    r.status,
                    Text(outside(r.error or "")),
                )
            table.caption = _more(unmarked, "rows not marked")
            yield table
        from .working_batch import batch_tables  # the optional 'working' column (#13)

        yield from batch_tables(self.batch, self.plain)
        yield Text("")
        over = f", {s['over_budget']} over budget" if s["over_budget"] else ""
        missing = f", {s['missing']} missing (counted 0)" if s["missing"] else ""
        mean = s["mean_score"]
        yield Text(
            f"{s['rows']} rows: {s['right']} right, {s['partly']} partly right, "
            f"{s['wrong']} wrong{missing}, {s['not_read']} not read{over}, {s['bad']} bad; "
            + (message("batch-no-mean") if mean is None else f"mean score {mean:.2f}"),
            style="bold",
        )
        if s["repeated"]:
            yield Text(
                f"{s['repeated']} answered more than once: the {s['attempts']} "
                "answer counts, in these tables and the gradebook ([batch] attempts)"
            )

    def _groups(self, what: str, groups: list[dict]) -> Table:
        # a blank answer is in the score and mean as 0; it is shown apart, under the tables
        heads = ["answers", "right", "score", "mean"]
        table = _table(what, *heads, "commonest mistake", title=f"By {what}", style=self._box)
        _no_cut(table, 0, [g["name"] for g in groups[:MAX_SHOWN]] + [what])
        codes = [c for g in groups[:MAX_SHOWN] for c in g["top_mistakes"]]
        _no_cut(table, len(heads) + 1, codes)  # each code whole; tied codes one a line if need be
        table.columns[len(heads) + 1].no_wrap = False
        none = "-" if self.plain else "—"
        for g in groups[:MAX_SHOWN]:
            counted = g["answers"] or g["missing"]  # none marked nor missing: no score yet
            table.add_row(
                Text(outside(g["name"])),  # a name such as '[/b]' is text, not markup
                str(g["answers"]),
                str(g["right"]),
                f"{g['score']:.2f}" if counted else none,
                f"{g['mean_score']:.2f}" if counted else none,
                Text(outside(g["top_mistake"] or "")),
            )
        table.caption = _more(len(groups), f"{what}s")
        return table

    def _mistakes(self) -> Table:
        table = _table(
            "mistake", "answers", "share", title="Mistakes in the class", style=self._box
        )
        for m in self.summary["mistakes"]:
            table.add_row(Text(outside(m["code"])), str(m["count"]), f"{100 * m['share']:.0f}%")
        return table


def _no_cut(table: Table, index: int, names: list[str]) -> None:
    """A column of ids or names that is never cut short: as wide as its longest entry."""
    column = table.columns[index]
    column.no_wrap = True
    column.min_width = max((len(n) for n in names), default=0)
