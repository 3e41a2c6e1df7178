"""A class at once: a CSV of ``student,exercise,answer`` rows → a verdict per row, a summary,
and a report (CSV or JSON) in which every input row appears, bad rows included.

Each distinct (exercise, answer) is marked once, within a time budget of its own; the whole
batch has a budget too, and when it runs out the rows left are reported as over budget, so a
class of answers that each take long can never run for hours. A row whose answer cannot be read
is 'not read': it is not marked, and it is counted apart from the marks. A blank answer is
'missing': it scores 0 in every mean and is counted apart. A student's repeated answers to one
exercise count once, by the course's ``[batch] attempts`` rule (the best by default).
"""

from __future__ import annotations

import gc
import time
from collections import OrderedDict
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from ..check.engine import check_exercise
from ..check.feedback import expected_text, sentences
from ..check.settings import NO_COURSE, Course
from ..check.verdict import Verdict
from ..errors import RaysolveError
from ..exercise import UnknownExercise
from ..limits import TimeLimitError, default_seconds
from ..rowlimits import Limits
from .batchio import (
    REQUIRED,
    BatchError,
    Table,
    decode_rows,
    header,
    read_table,
)
from .batchstream import open_table
from .report import escape_cell, gradebook_csv, report_csv, report_json, report_object, summary
from .rows import Batch, Row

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
cat,box-exercise,"t_in = 6, t_out = 3",A
cat,sphere-exercise-9,"(0, 2, 1)",A
"""
#: seconds one answer may take (``--row-budget``; None: the limit in force, 20 s or
#: RAYSOLVE_TIME_LIMIT) and the whole batch (``--budget``)
ROW_SECONDS: float | None = None
BATCH_SECONDS = 600.0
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
    seconds; None or 0: no bound). The rows are kept in the batch (see :func:`stream_batch`).
    """
    batch, rows = stream_batch(
        text,
        tolerance,
        done,
        course=course,
        row_seconds=row_seconds,
        batch_seconds=batch_seconds,
        keep=True,
    )
    for _ in rows:
        pass
    return batch


def stream_batch(
    text: str | bytes,
    tolerance: float | None = None,
    done: Callable[[int, int], None] | None = None,
    *,
    course: Course = NO_COURSE,
    row_seconds: float | None = ROW_SECONDS,
    batch_seconds: float | None = BATCH_SECONDS,
    keep: bool | None = False,
) -> tuple[Batch, Iterator[Row]]:
    """The batch (its columns known, its tally empty) and its rows, each read, checked and
    counted into the batch's tally as it is taken: a report written as they come keeps no
    row (``keep``: keep them in ``batch.rows`` too; None: keep them when the file has a
    working column, whose views read the rows). The header is checked before this
    returns; the rows are checked as :func:`run_batch` says."""
    encoding, problems = "UTF-8", {}
    if isinstance(text, bytes):
        text, encoding, problems = decode_rows(text)  # a row in another encoding: bad, alone
    table = open_table(text, encoding, problems)
    if keep is None:
        from .workings import column

        keep = column(table.columns) is not None
    batch = Batch(table.columns, encoding=encoding, attempts=course.attempts, kept=keep)
    return batch, _rows(batch, table, tolerance, done, course, (row_seconds, batch_seconds), keep)


def _rows(batch: Batch, table, tolerance, done, course: Course, budgets, keep: bool):
    row_seconds, batch_seconds = budgets
    names = header(table.columns)
    # each required column's name in the file (the header has them all: open_table checked)
    by_student, by_exercise, by_answer = (names[n] for n in REQUIRED)
    memo = _Memo()
    budget = _Budget(batch_seconds)
    from .workings import column

    working = column(table.columns)
    with _young_collections(), Limits("answer") as limits:  # a class is thousands of answers
        for line, cells, error in table.rows:
            student = cells.get(by_student, "").strip()
            exercise = cells.get(by_exercise, "").strip()
            answer = cells.get(by_answer, "").strip()
            if not answer and working is not None and error is None:  # the working's own
                from .workings import answer_of

                answer = answer_of(exercise, cells.get(working))
            row = Row(line, cells, student, exercise, answer)
            key = (exercise, answer)  # the id as typed: an unknown one is named so
            found = memo.get(key)
            if error is not None:  # an open quote, another encoding, a long cell, too many cells
                row.error = error
            elif not exercise:
                row.error = "the row has no exercise"
            elif not answer:  # a blank cell: no answer, a 0 counted apart (if the exercise exists)
                row.status, row.error = _missing(exercise)
            elif found is not None:
                row.status, row.verdict, row.error, row.feedback, row.expected = found
            elif budget.spent():
                row.status, row.error = "over budget", budget.message()
            else:
                seconds = budget.row(row_seconds)
                found = _check(exercise, answer, tolerance, course, seconds, limits)
                memo.put(key, found)
                row.status, row.verdict, row.error, row.feedback, row.expected = found
            batch.add(row, keep)
            if done is not None:
                done(batch.tally.rows, table.count)
            yield row


#: the young generation while a batch runs (the command's own setting, ``cli.app.GC_YOUNG``):
#: marking an answer makes thousands of short-lived sympy objects, and with Python's default
#: of 700 the collector ran every few answers over everything young
GC_YOUNG = 20_000


@contextmanager
def _young_collections() -> Iterator[None]:
    """The collector's young threshold at least :data:`GC_YOUNG` while the rows are checked,
    and what it was afterwards (the older generations' thresholds are left alone, so cyclic
    garbage is still found and memory stays flat). What was loaded before the batch (sympy's
    modules, the exercises solved so far) is out of the collector's reach while it runs
    (``gc.freeze``, as the command does after its imports): a full collection walks the batch's
    own objects, not the million of sympy's. Given back afterwards, unless it was frozen before."""
    before, frozen = gc.get_threshold(), gc.get_freeze_count()
    gc.set_threshold(max(before[0], GC_YOUNG), *before[1:])
    gc.freeze()
    try:
        yield
    finally:
        gc.set_threshold(*before)
        if not frozen:  # a library caller's heap, as it was; the command's stays frozen
            gc.unfreeze()


class _Memo:
    """Each distinct answer's check, kept once: the most recent :data:`MEMO_SIZE` of those met
    more than once, and the last :data:`ONCE_SIZE` met once so far. A class of a million
    distinct answers does not keep a million checks, and one of thousands of one-off answers
    (each new) does not keep thousands: their checks are what a streamed batch's collections
    walk and the caches' memory holds. An answer met again after more than ONCE_SIZE new ones
    is checked again (the same result) and kept from then on, its key remembered (``seen``)."""

    def __init__(self) -> None:
        self.found: OrderedDict[tuple[str, str], Checked] = OrderedDict()
        self.once: OrderedDict[tuple[str, str], Checked] = OrderedDict()
        self.seen: dict[tuple[str, str], None] = {}  # met once, its check let go

    def get(self, key: tuple[str, str]) -> Checked | None:
        found = self.found.get(key)
        if found is not None:
            self.found.move_to_end(key)
            return found
        found = self.once.pop(key, None)
        if found is not None:  # met again: kept with the answers that repeat
            self._keep(key, found)
        return found

    def put(self, key: tuple[str, str], checked: Checked) -> None:
        if self.seen.pop(key, 0) is None:  # met before: an answer that repeats
            self._keep(key, checked)
            return
        self.once[key] = checked
        if len(self.once) > ONCE_SIZE:
            if len(self.seen) >= SEEN_SIZE:
                self.seen.clear()
            self.seen[self.once.popitem(last=False)[0]] = None

    def _keep(self, key: tuple[str, str], checked: Checked) -> None:
        self.found[key] = checked
        if len(self.found) > MEMO_SIZE:
            self.found.popitem(last=False)


#: the distinct answers met more than once whose checks a batch keeps at once (an answer met
#: again after more than this many others is checked again, with the same result)
MEMO_SIZE = 4096
#: the answers met once so far whose checks a batch keeps (the last this many new answers)
ONCE_SIZE = 256
#: the keys of answers met once whose checks were let go, remembered (emptied when full)
SEEN_SIZE = 16384


MISSING = "no answer (the cell is blank): it counts 0"


def _missing(exercise: str) -> tuple[str, str]:
    """A blank answer: 'missing' when the exercise exists, 'bad' when it does not (the id
    named as it was typed)."""
    from .. import catalogue

    try:
        catalogue.find(exercise)
    except UnknownExercise as err:
        return "bad", str(err)
    return "missing", MISSING


def cpu_seconds() -> float:
    """The CPU time this process has used: the batch's clock (the same at any load)."""
    return time.process_time()


class _Budget:
    """The whole batch's CPU time: spent when it runs out; each row gets at most what is left."""

    def __init__(self, seconds: float | None) -> None:
        self.seconds = seconds or 0.0
        self.start = cpu_seconds()
        self.own = default_seconds()  # a row's limit in force, read once for the batch

    def left(self) -> float:
        return self.seconds - (cpu_seconds() - self.start)

    def spent(self) -> bool:
        return self.seconds > 0 and self.left() <= 0

    def row(self, seconds: float | None) -> float:
        """The budget of the next row: its own, or what the batch has left if that is less."""
        own = self.own if seconds is None else seconds
        if self.seconds <= 0:
            return own
        left = max(self.left(), 1e-3)
        return min(own, left) if own > 0 else left

    def message(self) -> str:
        return (
            f"the batch's time budget ({self.seconds:g} s) ran out before this row; "
            "raise it with --budget SECONDS"
        )


def _check(
    exercise: str, answer: str, tolerance, course: Course, seconds: float, limits: Limits
) -> Checked:
    """One distinct answer marked, its feedback written, within ``seconds`` of CPU time (the
    batch's ``limits``: one slow answer cannot stop the class); whatever goes wrong stays in its
    row (an unknown id is named as it was typed: :func:`~solver.check.check_exercise` says so)."""
    try:
        limits.start(seconds)
        try:
            verdict = check_exercise(exercise, answer, tolerance, course=course)
            expected = expected_text(verdict)
            feedback = " ".join(sentences(verdict, expected=expected))
        finally:
            limits.stop()
    except UnknownExercise as err:
        return "bad", None, str(err), "", ""
    except TimeLimitError as err:
        if err.what != "answer":  # the command's budget, not this row's: it stops the command
            raise
        advice = "use smaller numbers or simpler expressions (or raise --row-budget SECONDS)"
        return "over budget", None, f"{err.said}; {advice}", "", ""
    except RaysolveError as err:
        return "not read", None, str(err), "", ""
    except Exception as err:  # noqa: BLE001 - one row's internal error must not stop the class
        message = f"internal error ({type(err).__name__}: {err}); please report it"
        return "bad", None, message, "", ""
    return verdict.status, verdict, None, feedback, expected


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
