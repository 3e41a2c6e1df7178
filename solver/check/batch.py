"""A class at once: a CSV of ``student,exercise,answer`` rows → a verdict per row, a summary,
and a report (CSV or JSON) in which every input row appears, bad rows included.

Each distinct (exercise, answer) is marked once, within a time budget of its own; the whole
batch has a budget too, and when it runs out the rows left are reported as over budget, so a
class of answers that each take long can never run for hours. A row whose answer cannot be read
is 'not read': it is not marked, and it is counted apart from the marks.
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..errors import RaysolveError
from ..exercise import UnknownExercise
from ..limits import TimeLimitError, default_seconds, time_limit
from .batchio import REQUIRED, UNQUOTED, BatchError, Table, decode, header, read_table, too_long
from .engine import check_exercise
from .feedback import expected_text, sentences
from .report import escape_cell, gradebook_csv, report_csv, report_json, report_object
from .settings import NO_COURSE, Course
from .verdict import Verdict

#: a small class to start from (``raysolve check --sample FILE``): right answers, mistakes,
#: a formula, and an unknown exercise, so a first batch shows every kind of row
SAMPLE = """student,exercise,answer,group
ann,plane-example,"(5/3, 0, -4/3), behind",A
ann,box-exercise,"enters (2, 1, 0) leaves (5, 4, 3)",A
ann,sphere-example,"(-1, 2, 0)",A
bob,plane-example,"(1.67, 0, -1.33), front",B
bob,box-exercise,"(5, 4, 3), (2, 1, 0)",B
bob,sphere-example,"(-2, 1, 0), (-1, 2, 0)",B
cat,plane-example,=1+1,A
cat,box-exercise,"(2, 1, 0), (5, 4, 3)",A
cat,sphere-exercise-9,"(0, 2, 1)",A
"""
#: seconds one answer may take (``--row-budget``; None: the limit in force, 20 s or
#: RAYSOLVE_TIME_LIMIT) and the whole batch (``--budget``)
ROW_SECONDS: float | None = None
BATCH_SECONDS = 600.0
#: statuses of rows that are not marked (so they weigh in no mark and no mean)
NOT_MARKED = ("not read", "over budget", "bad")


@dataclass
class Row:
    """One input row: its line in the file, every cell, and what the check made of it.

    ``status`` is 'right', 'partly', 'wrong'; 'not read' (the answer cannot be read: the
    student is told how to write it, and it is not marked); 'over budget' (it took longer
    than its budget); or 'bad' (no such exercise, a cell missing or too long).
    """

    line: int
    cells: dict[str, str]
    student: str
    exercise: str
    answer: str
    status: str = "bad"
    verdict: Verdict | None = None
    error: str | None = None
    feedback: str = ""
    expected: str = ""

    @property
    def marked(self) -> bool:
        return self.status not in NOT_MARKED


@dataclass
class Batch:
    columns: list[str]
    rows: list[Row] = field(default_factory=list)
    encoding: str = "UTF-8"

    @property
    def exit_code(self) -> int:
        """2 when a row was bad, else 1 when an answer was not right, else 0."""
        if any(r.status == "bad" for r in self.rows):
            return 2
        return 0 if all(r.status == "right" for r in self.rows) else 1


#: status, verdict, error, feedback (the sentences in one line) and the expected answer's text
Checked = tuple[str, Verdict | None, str | None, str, str]


def read_batch(text: str) -> tuple[list[str], list[tuple[int, dict[str, str]]], set[int]]:
    """The columns, the (line, cells) of each row, and the lines of rows with more cells than
    the header (kept in an 'extra' column)."""
    table = read_table(text)
    return table.columns, table.rows, table.overflow


def run_batch(
    text: str | bytes,
    tolerance: float | None = None,
    done: Callable[[int, int], None] | None = None,
    *,
    course: Course = NO_COURSE,
    row_seconds: float | None = ROW_SECONDS,
    batch_seconds: float | None = BATCH_SECONDS,
) -> Batch:
    """Check every row; a bad row is marked in its row and never stops the batch.

    ``text`` may be the file's bytes (decoded as UTF-8, else Windows-1252, else Latin-1).
    ``done(rows checked, rows)`` is called after each row (for a progress bar);
    ``row_seconds`` bounds each distinct answer and ``batch_seconds`` the whole batch (CPU
    seconds; None or 0: no bound).
    """
    encoding = "UTF-8"
    if isinstance(text, bytes):
        text, encoding = decode(text)
    table = read_table(text, encoding)
    names = header(table.columns)
    batch = Batch(table.columns, encoding=encoding)
    memo: dict[tuple[str, str], Checked] = {}
    budget = _Budget(batch_seconds)
    for line, cells in table.rows:
        student, exercise, answer = (cells.get(names[n], "").strip() for n in REQUIRED)
        row = Row(line, cells, student, exercise, answer)
        key = (exercise.lower(), answer)
        if line in table.too_long:
            row.error = too_long(table.too_long[line])
        elif line in table.overflow:
            row.error = UNQUOTED
        elif not exercise:
            row.error = "the row has no exercise"
        elif key in memo:
            row.status, row.verdict, row.error, row.feedback, row.expected = memo[key]
        elif budget.spent():
            row.status, row.error = "over budget", budget.message()
        else:
            memo[key] = _check(key[0], answer, tolerance, course, budget.row(row_seconds))
            row.status, row.verdict, row.error, row.feedback, row.expected = memo[key]
        batch.rows.append(row)
        if done is not None:
            done(len(batch.rows), len(table.rows))
    return batch


def cpu_seconds() -> float:
    """The CPU time this process has used: the batch's clock (the same at any load)."""
    return time.process_time()


class _Budget:
    """The whole batch's CPU time: spent when it runs out; each row gets at most what is left."""

    def __init__(self, seconds: float | None) -> None:
        self.seconds = seconds or 0.0
        self.start = cpu_seconds()

    def left(self) -> float:
        return self.seconds - (cpu_seconds() - self.start)

    def spent(self) -> bool:
        return self.seconds > 0 and self.left() <= 0

    def row(self, seconds: float | None) -> float:
        """The budget of the next row: its own, or what the batch has left if that is less."""
        own = default_seconds() if seconds is None else seconds
        if self.seconds <= 0:
            return own
        left = max(self.left(), 1e-3)
        return min(own, left) if own > 0 else left

    def message(self) -> str:
        return (
            f"the batch's time budget ({self.seconds:g} s) ran out before this row; "
            "raise it with --budget SECONDS"
        )


def _check(exercise: str, answer: str, tolerance, course: Course, seconds: float) -> Checked:
    """One distinct answer marked, its feedback written; whatever goes wrong stays in its row."""
    try:
        with time_limit(seconds, what="answer"):  # one slow answer cannot stop the class
            verdict = check_exercise(exercise, answer, tolerance, course=course)
            feedback, expected = " ".join(sentences(verdict)), expected_text(verdict)
    except UnknownExercise as err:
        return "bad", None, str(err), "", ""
    except TimeLimitError as err:
        return "over budget", None, f"{err} (raise it with --row-budget SECONDS)", "", ""
    except RaysolveError as err:
        return "not read", None, str(err), "", ""
    except Exception as err:  # noqa: BLE001 - one row's internal error must not stop the class
        message = f"internal error ({type(err).__name__}: {err}); please report it"
        return "bad", None, message, "", ""
    return verdict.status, verdict, None, feedback, expected


def summary(batch: Batch) -> dict[str, Any]:
    """Totals, per student, per exercise, and how often each mistake occurred; answers not
    marked (not read, over budget, bad) are counted apart and weigh in no mark."""
    marked = [r for r in batch.rows if r.marked]
    mistakes: Counter[str] = Counter()
    for r in marked:
        mistakes.update(r.verdict.codes if r.verdict else [])
    counts = Counter(r.status for r in batch.rows)
    return {
        "rows": len(batch.rows),
        "checked": len(marked),
        "right": counts["right"],
        "partly": counts["partly"],
        "wrong": counts["wrong"],
        "not_read": counts["not read"],
        "unreadable": counts["not read"],  # the name of earlier releases
        "over_budget": counts["over budget"],
        "bad": counts["bad"],
        "encoding": batch.encoding,
        "mean_score": _mean(marked),
        "students": _groups(batch.rows, lambda r: r.student),
        "exercises": _groups(batch.rows, lambda r: r.exercise.lower()),
        "mistakes": [
            {"code": code, "count": n, "share": round(n / len(marked), 4)}
            for code, n in sorted(mistakes.items(), key=lambda kv: (-kv[1], kv[0]))
        ],
    }


def _score(r: Row) -> float:
    return float(r.verdict.score) if r.verdict else 0.0


def _mean(rows: list[Row]) -> float:
    return round(sum(_score(r) for r in rows) / len(rows), 4) if rows else 0.0


def _groups(rows: list[Row], key) -> list[dict[str, Any]]:
    groups: dict[str, list[Row]] = {}
    for r in rows:
        if r.status != "bad":
            groups.setdefault(key(r), []).append(r)
    out = []
    for name, items in groups.items():
        marked = [r for r in items if r.marked]
        codes: Counter[str] = Counter()
        for r in marked:
            codes.update(r.verdict.codes if r.verdict else [])
        out.append(
            {
                "name": name,
                "answers": len(marked),
                "not_read": sum(r.status == "not read" for r in items),
                "right": sum(r.status == "right" for r in items),
                "score": round(sum(_score(r) for r in marked), 4),
                "mean_score": _mean(marked),
                "top_mistake": codes.most_common(1)[0][0] if codes else None,
            }
        )
    return out


__all__ = [
    "SAMPLE",
    "Batch",
    "BatchError",
    "Row",
    "Table",
    "escape_cell",
    "gradebook_csv",
    "read_batch",
    "report_csv",
    "report_json",
    "report_object",
    "run_batch",
    "summary",
]
