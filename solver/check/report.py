"""What a batch writes: the report (every input row and the check's columns, as CSV or JSON)
and the gradebook (one row per student, one column per exercise, ready for a spreadsheet)."""

from __future__ import annotations

import csv
import io
import json
from typing import TYPE_CHECKING, Any

from .jsonout import verdict_json

if TYPE_CHECKING:
    from .batch import Batch, Row

ADDED = ("status", "correct", "score", "diagnoses", "feedback", "expected", "reading", "error")
#: a cell starting with one of these could run as a formula in a spreadsheet
FORMULA_START = ("=", "+", "-", "@", "\t", "\r")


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
    return out.getvalue()


def report_json(batch: Batch) -> str:
    return json.dumps(report_object(batch), indent=2, ensure_ascii=False) + "\n"


def report_object(batch: Batch) -> dict[str, Any]:
    from .batch import summary

    rows = []
    for row in batch.rows:
        item: dict[str, Any] = {"line": row.line, "cells": row.cells, "status": row.status}
        item["check"] = verdict_json(row.verdict) if row.verdict else None
        item["error"] = row.error
        rows.append(item)
    return {"rows": rows, "summary": summary(batch)}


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
