"""A class at once: a CSV of ``student,exercise,answer`` rows → a verdict per row, a summary,
and a report (CSV or JSON) in which every input row appears, bad rows included."""

from __future__ import annotations

import csv
import io
import json
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from ..errors import RaysolveError
from ..exercise import UnknownExercise
from ..limits import time_limit
from .engine import check_exercise
from .feedback import expected_text, sentences
from .jsonout import verdict_json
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
REQUIRED = ("student", "exercise", "answer")
ADDED = ("status", "correct", "score", "diagnoses", "feedback", "expected", "reading", "error")
#: a cell starting with one of these could run as a formula in a spreadsheet
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


class BatchError(RaysolveError):
    """The batch file as a whole cannot be read (no header, a required column missing)."""


@dataclass
class Row:
    """One input row: its line in the file, every cell, and what the check made of it.

    ``status`` is 'right', 'partly', 'wrong', 'unreadable' (the answer does not parse: it
    counts as wrong) or 'bad' (no such exercise, or a cell missing: the row is not checked).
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


@dataclass
class Batch:
    columns: list[str]
    rows: list[Row] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        """2 when a row was bad, else 1 when an answer was not right, else 0."""
        if any(r.status == "bad" for r in self.rows):
            return 2
        return 0 if all(r.status == "right" for r in self.rows) else 1


def _header(names: Iterable[str]) -> dict[str, str]:
    """The file's column for each required name (case and spaces ignored)."""
    found: dict[str, str] = {}
    for name in names:
        key = (name or "").strip().lower()
        if key in REQUIRED and key not in found:
            found[key] = name
    return found


def read_batch(text: str) -> tuple[list[str], list[tuple[int, dict[str, str]]], set[int]]:
    """The columns, the (line, cells) of each row of a CSV text with a header row, and the lines
    of the rows with more cells than the header (kept in an 'extra' column)."""
    reader = csv.DictReader(io.StringIO(text.lstrip("\ufeff")), restkey="extra")
    columns = [c for c in (reader.fieldnames or [])]
    missing = [n for n in REQUIRED if n not in _header(columns)]
    if missing:
        raise BatchError(
            f"the batch file needs a header row with the columns {', '.join(REQUIRED)} "
            f"(in any order); it has no {', '.join(missing)} column{_delimiter_hint(text)}"
        )
    rows = []
    overflow: set[int] = set()
    for cells in reader:
        extra = cells.pop("extra", None)
        clean = {k: ("" if v is None else v) for k, v in cells.items()}
        if extra:
            clean["extra"] = ",".join(extra)
            overflow.add(reader.line_num)
        rows.append((reader.line_num, clean))
    if "extra" in {k for _, c in rows for k in c} and "extra" not in columns:
        columns.append("extra")
    return columns, rows, overflow


def _delimiter_hint(text: str) -> str:
    """A header split by ';' or tabs (a spreadsheet's export) rather than commas: say so."""
    lines = text.lstrip("\ufeff").splitlines()
    first = lines[0] if lines else ""
    for sep, name in ((";", "';'"), ("\t", "tabs")):
        if sep in first and "," not in first:
            return f" (its header is split by {name}: save the file as CSV with commas)"
    return ""


#: the error of a row with more cells than the header (an answer's commas not in quotes)
UNQUOTED = (
    "this row has more cells than the header: an answer with commas in it must be in double "
    'quotes, as in "(5/3, 0, -4/3), behind"'
)


def run_batch(
    text: str, tolerance: float | None = None, done: Callable[[int, int], None] | None = None
) -> Batch:
    """Check every row; a bad row is marked in its row and never stops the batch.
    ``done(rows checked, rows)`` is called after each row (for a progress bar)."""
    columns, rows, overflow = read_batch(text)
    names = _header(columns)
    batch = Batch(columns)
    memo: dict[tuple[str, str], Checked] = {}
    for line, cells in rows:
        student, exercise, answer = (cells.get(names[n], "").strip() for n in REQUIRED)
        row = Row(line, cells, student, exercise, answer)
        if line in overflow:
            row.error = UNQUOTED
        elif not exercise:
            row.error = "the row has no exercise"
        else:
            if (exercise, answer) not in memo:
                memo[(exercise, answer)] = _check(exercise, answer, tolerance)
            row.status, row.verdict, row.error, row.feedback, row.expected = memo[
                (exercise, answer)
            ]
        batch.rows.append(row)
        if done is not None:
            done(len(batch.rows), len(rows))
    return batch


#: status, verdict, error, feedback (the sentences in one line) and the expected answer's text
Checked = tuple[str, Verdict | None, str | None, str, str]


def _check(exercise: str, answer: str, tolerance: float | None) -> Checked:
    """One distinct answer marked, its feedback written; whatever goes wrong stays in its row."""
    try:
        with time_limit(what="answer"):  # one slow answer cannot stop the class
            verdict = check_exercise(exercise, answer, tolerance)
            feedback, expected = " ".join(sentences(verdict)), expected_text(verdict)
    except UnknownExercise as err:
        return "bad", None, str(err), "", ""
    except RaysolveError as err:
        return "unreadable", None, str(err), "", ""
    except Exception as err:  # noqa: BLE001 - one row's internal error must not stop the class
        message = f"internal error ({type(err).__name__}: {err}); please report it"
        return "bad", None, message, "", ""
    return verdict.status, verdict, None, feedback, expected


def summary(batch: Batch) -> dict[str, Any]:
    """Totals, per student, per exercise, and how often each mistake occurred."""
    checked = [r for r in batch.rows if r.status != "bad"]
    mistakes: Counter[str] = Counter()
    for r in checked:
        mistakes.update(r.verdict.codes if r.verdict else ["unreadable"])
    return {
        "rows": len(batch.rows),
        "checked": len(checked),
        "right": sum(r.status == "right" for r in batch.rows),
        "partly": sum(r.status == "partly" for r in batch.rows),
        "wrong": sum(r.status == "wrong" for r in batch.rows),
        "unreadable": sum(r.status == "unreadable" for r in batch.rows),
        "bad": sum(r.status == "bad" for r in batch.rows),
        "mean_score": _mean(checked),
        "students": _groups(checked, lambda r: r.student),
        "exercises": _groups(checked, lambda r: r.exercise),
        "mistakes": [
            {"code": code, "count": n, "share": round(n / len(checked), 4)}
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
        groups.setdefault(key(r), []).append(r)
    out = []
    for name, items in groups.items():
        codes: Counter[str] = Counter()
        for r in items:
            codes.update(r.verdict.codes if r.verdict else ["unreadable"])
        out.append(
            {
                "name": name,
                "answers": len(items),
                "right": sum(r.status == "right" for r in items),
                "score": round(sum(_score(r) for r in items), 4),
                "mean_score": _mean(items),
                "top_mistake": codes.most_common(1)[0][0] if codes else None,
            }
        )
    return out


def escape_cell(text: str) -> str:
    """A cell a spreadsheet shows as text: one starting with = + - @ gets a leading '."""
    return "'" + text if text.startswith(FORMULA_START) else text


def _added(row: Row) -> dict[str, str]:
    v = row.verdict
    return {
        "status": row.status,
        "correct": "" if v is None else str(v.correct).lower(),
        "score": "" if v is None else f"{float(v.score):.4g}",
        "diagnoses": "" if v is None else " ".join(v.codes),
        "feedback": row.feedback,
        "expected": row.expected,
        "reading": "" if v is None or v.reading is None else v.reading,
        "error": row.error or "",
    }


def _names(columns: list[str]) -> dict[str, str]:
    """Our columns' names in the report: 'status', or 'check_status' if the input has one."""
    return {n: (f"check_{n}" if n in columns else n) for n in ADDED}


def report_csv(batch: Batch) -> str:
    """Every input row with its cells, then the check's columns; formula-like cells escaped."""
    names = _names(batch.columns)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow([escape_cell(c) for c in batch.columns + list(names.values())])
    for row in batch.rows:
        added = _added(row)
        cells = [row.cells.get(c, "") for c in batch.columns] + [added[n] for n in ADDED]
        writer.writerow([escape_cell(c) for c in cells])
    from .working.batch import with_working_columns  # the optional 'working' column (#13)

    return with_working_columns(batch, out.getvalue())


def report_json(batch: Batch) -> str:
    return json.dumps(report_object(batch), indent=2, ensure_ascii=False) + "\n"


def report_object(batch: Batch) -> dict[str, Any]:
    rows = []
    for row in batch.rows:
        item: dict[str, Any] = {"line": row.line, "cells": row.cells, "status": row.status}
        item["check"] = verdict_json(row.verdict) if row.verdict else None
        item["error"] = row.error
        rows.append(item)
    from .working.batch import with_working  # the optional 'working' column (#13)

    return with_working(batch, {"rows": rows, "summary": summary(batch)})
