"""What a batch gives: its summary (totals, per student and per exercise, the class's mistakes),
the report (every input row and the check's columns, as CSV or JSON) and the gradebook (one row
per student, one column per exercise, ready for a spreadsheet)."""

from __future__ import annotations

import csv
import io
import json
from collections import Counter
from typing import Any

from .jsonout import verdict_json
from .rows import Batch, Row

ADDED = ("status", "correct", "score", "diagnoses", "feedback", "expected", "reading", "error")
#: a cell starting with one of these could run as a formula in a spreadsheet
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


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


def gradebook(batch: Batch) -> tuple[list[str], list[dict[str, Any]]]:
    """The exercises (in the order first met) and, per student, the best score on each.

    An exercise a student answered several times counts its best answer (Moodle's "highest
    grade"); an answer not marked (not read, over budget) gives no score and is counted in
    the student's ``not read``; a bad row (no such exercise) is left out.
    """
    exercises: list[str] = []
    students: dict[str, dict[str, Any]] = {}
    for row in batch.rows:
        if row.status == "bad" or not row.student:
            continue
        ex = row.exercise.lower()
        if ex not in exercises:
            exercises.append(ex)
        entry = students.setdefault(row.student, {"scores": {}, "not_read": 0})
        if not row.marked:
            entry["not_read"] += 1
            continue
        score = float(row.verdict.score) if row.verdict else 0.0
        entry["scores"][ex] = max(score, entry["scores"].get(ex, 0.0))
    table = [{"student": name, **entry} for name, entry in students.items()]
    return exercises, table


def _two_places(x: float) -> str:
    """A score in a gradebook cell: at most two decimal places, no trailing zeros."""
    return f"{round(x, 2):.2f}".rstrip("0").rstrip(".")


def gradebook_csv(batch: Batch) -> str:
    """``student, <exercise>…, total, answered, not read``: scores 0 to 1, two places."""
    exercises, table = gradebook(batch)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["student", *exercises, "total", "answered", "not read"])
    for entry in table:
        scores = entry["scores"]
        cells = [_two_places(scores[ex]) if ex in scores else "" for ex in exercises]
        total = _two_places(sum(scores.values()))
        writer.writerow(
            [escape_cell(entry["student"]), *cells, total, len(scores), entry["not_read"]]
        )
    return out.getvalue()
