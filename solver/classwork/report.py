"""What a batch gives: its summary (totals, per student and per exercise, the class's mistakes),
the report (every input row and the check's columns, as CSV or JSON) and the gradebook (one row
per student, one column per exercise, ready for a spreadsheet)."""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Iterable, Iterator
from typing import Any

from ..check.jsonout import verdict_json
from ..errors import json_shown, shown
from .rows import Batch, Row
from .tally import Group

ADDED = ("status", "correct", "score", "diagnoses", "feedback", "expected", "reading", "error")
#: a cell starting with one of these could run as a formula in a spreadsheet
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
#: the characters from outside a file keeps as they are: they lay text out (a quoted cell
#: holds them), they drive no terminal
LAYOUT = "\t\n\r"


def summary(batch: Batch) -> dict[str, Any]:
    """Totals, per student, per exercise, and how often each mistake occurred. A blank answer
    is 'missing': it scores 0 in every mean and is counted apart; answers not read, over
    budget or bad weigh in no mark. A student's repeated answers to an exercise count once,
    by the batch's attempts rule (the best by default), in every view; a mean with no score
    to take it of (no row, or none marked or blank) is None. Read from the batch's tally, so
    the rows need not be kept."""
    t = batch.marks
    counts = t.statuses
    scores = batch.counted()
    return {
        "rows": t.rows,
        "checked": t.marked,
        "right": counts["right"],
        "partly": counts["partly"],
        "wrong": counts["wrong"],
        "missing": counts["missing"],
        "not_read": counts["not read"],
        "unreadable": counts["not read"],  # the name of earlier releases
        "over_budget": counts["over budget"],
        "bad": counts["bad"],
        "encoding": batch.encoding,
        "attempts": batch.attempts,
        "repeated": t.repeated,
        "mean_score": _mean(list(scores.values())),
        "students": _groups(t.groups[0], scores),
        "exercises": _groups(t.groups[1], scores),
        "mistakes": [
            {"code": code, "count": n, "share": round(n / t.marked, 4)}
            for code, n in sorted(t.mistakes.items(), key=lambda kv: (-kv[1], kv[0]))
        ],
    }


def _mean(scores: list[float]) -> float | None:
    """The mean of the counted scores; None when there is none (a mean of nothing is no 0)."""
    return round(sum(scores) / len(scores), 4) if scores else None


def top(codes: Counter[str]) -> list[str]:
    """The commonest of ``codes``, every one that ties for it, in order of name."""
    if not codes:
        return []
    most = max(codes.values())
    return sorted(c for c, n in codes.items() if n == most)


def _groups(groups: dict[str, Group], scores: dict[tuple[str, str], float]) -> list[dict]:
    """Per student or per exercise: answers marked, missing, not read, right, the total and
    mean of the counted scores (one per student and exercise), and the commonest mistakes
    (all that tie)."""
    out = []
    for name, g in groups.items():
        mine = [scores[p] for p in g.pairs]
        tied = top(g.codes)
        out.append(
            {
                "name": name,
                "answers": g.answers,
                "missing": g.missing,
                "not_read": g.not_read,
                "right": g.right,
                "score": round(sum(mine), 4),
                "mean_score": _mean(mine),
                "top_mistake": ", ".join(tied) if tied else None,
                "top_mistakes": tied,
            }
        )
    return out


def escape_cell(text: str) -> str:
    """A cell as every file the batch writes holds it: what a terminal would act on (escape
    sequences, other controls, bidi overrides, invisible characters) written as the terminal
    view writes it (:func:`~solver.errors.shown`: ``\\x1b``, ``\\u202e``), so ``cat`` of the
    file shows a student's cell and never obeys it; tabs and line breaks (\\n, \\r) are kept,
    since they lay text out and do not drive a terminal, and a quoted cell reads back as it was
    (a working spans lines); and a cell a spreadsheet would run as a formula (= + - @, a tab
    or a carriage return first) gets a leading '."""
    text = shown(text, keep=LAYOUT)
    return "'" + text if text.startswith(FORMULA_START) else text


def _added(row: Row) -> dict[str, str]:
    v = row.verdict
    return {
        "status": row.status,
        "correct": "" if v is None else str(v.correct).lower(),
        "score": "" if v is None else f"{v.share:.4g}",
        "diagnoses": "" if v is None else " ".join(v.codes),
        "feedback": row.feedback,
        "expected": row.expected,
        "reading": "" if v is None or v.reading is None else v.reading,
        "error": row.error or "",
    }


def _names(columns: list[str]) -> dict[str, str]:
    """Our columns' names in the report: 'status', or 'check_status' if the input has one."""
    return {n: (f"check_{n}" if n in columns else n) for n in ADDED}


def csv_line(cells: list[str]) -> str:
    """One CSV record: a cell with a comma, a quote, a newline or a carriage return in quotes
    (Python's csv writer leaves a lone carriage return bare, which no reader reads back)."""
    out = []
    for c in cells:
        if any(ch in c for ch in ',"\n\r'):
            c = '"' + c.replace('"', '""') + '"'
        out.append(c)
    return ",".join(out) + "\n"


def report_csv(batch: Batch) -> str:
    """Every input row with its cells, then the check's columns (and the working's, when the
    file has a working column); formula-like cells escaped."""
    return "".join(report_csv_lines(batch, batch.rows))


def report_csv_lines(batch: Batch, rows: Iterable[Row]) -> Iterator[str]:
    """:func:`report_csv` one line at a time, each row's as it is taken from ``rows`` (a
    streamed batch's: the header is known before any row is checked)."""
    from .workings import ADDED as WORKING  # the optional 'working' column (#13)
    from .workings import added_cells, column

    names = _names(batch.columns)
    header = batch.columns + list(names.values())
    working = column(batch.columns) is not None
    found = added_cells(batch) if working else {}  # a batch with workings keeps its rows
    if working:
        header += [f"check_{n}" if n in header else n for n in WORKING]
    yield csv_line([escape_cell(c) for c in header])
    for row in rows:
        added = _added(row)
        cells = [row.cells.get(c, "") for c in batch.columns] + [added[n] for n in ADDED]
        if working:
            cells += [found.get(row.line, {}).get(n, "") for n in WORKING]
        yield csv_line([escape_cell(c) for c in cells])


def report_json_chunks(batch: Batch, rows: Iterable[Row]) -> Iterator[str]:
    """:func:`report_json` of a batch without a working column, each row's part as it is
    taken from ``rows``, the summary (made from the tally) last."""
    return json_chunks(batch, (_item(row) for row in rows))


def json_chunks(batch: Batch, items: Iterable[dict[str, Any]]) -> Iterator[str]:
    """:func:`report_json_chunks` of the rows' items (each row's ``line``, ``cells``,
    ``status``, ``check`` and ``error``)."""
    yield '{\n  "rows": ['
    n = 0
    for item in items:
        text = json_shown(json.dumps(item, indent=2, ensure_ascii=False))  # split at \n alone
        yield ("," if n else "") + "\n" + "\n".join("    " + line for line in text.split("\n"))
        n += 1
    yield "\n  ]" if n else "]"
    tail = json_shown(json.dumps({"summary": summary(batch)}, indent=2, ensure_ascii=False))
    yield "," + tail[1:] + "\n"


def row_item(row: Row) -> dict[str, Any]:
    """A row in the JSON report."""
    return _item(row)


def _item(row: Row) -> dict[str, Any]:
    item: dict[str, Any] = {"line": row.line, "cells": row.cells, "status": row.status}
    item["check"] = verdict_json(row.verdict) if row.verdict else None
    item["error"] = row.error
    return item


def report_json(batch: Batch) -> str:
    return json_shown(json.dumps(report_object(batch), indent=2, ensure_ascii=False)) + "\n"


def report_object(batch: Batch) -> dict[str, Any]:
    rows = [_item(row) for row in batch.rows]
    from .workings import with_working  # the optional 'working' column (#13)

    return with_working(batch, {"rows": rows, "summary": summary(batch)})


def gradebook(batch: Batch) -> tuple[list[str], list[dict[str, Any]]]:
    """The exercises (in the order first met) and, per student, the score on each counted by
    the batch's attempts rule (the best by default, Moodle's "highest grade"), as every view
    counts it; a blank answer (missing) scores 0 and is counted in ``missing``; an answer not
    read or over budget gives no score and is counted in ``not read``; a bad row is left out.
    """
    t = batch.marks
    scores = batch.counted()
    table = []
    for name, p in t.pupils.items():
        mine = {ex: scores[(name, ex)] for ex in p.seen if (name, ex) in scores}
        entry = {"scores": mine, "not_read": p.not_read, "missing": p.missing}
        table.append({"student": name, **entry, "answered": p.answered})
    return list(t.exercises), table


def _two_places(x: float) -> str:
    """A score in a gradebook cell: at most two decimal places, no trailing zeros."""
    return f"{round(x, 2):.2f}".rstrip("0").rstrip(".")


def gradebook_csv(batch: Batch) -> str:
    """``student, <exercise>…, total, answered, not read, missing``: scores 0 to 1, two
    places (a blank answer is a 0 and counted in ``missing``); every cell escaped as the
    report's are (:func:`escape_cell`)."""
    exercises, table = gradebook(batch)
    head = ["student", *exercises, "total", "answered", "not read", "missing"]
    out = [csv_line([escape_cell(c) for c in head])]
    for entry in table:
        scores = entry["scores"]
        cells = [_two_places(scores[ex]) if ex in scores else "" for ex in exercises]
        total = _two_places(sum(scores.values()))
        answered = str(len(entry["answered"]))
        row = [entry["student"], *cells, total, answered, str(entry["not_read"])]
        out.append(csv_line([escape_cell(c) for c in [*row, str(entry["missing"])]]))
    return "".join(out)
