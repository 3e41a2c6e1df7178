"""Workings in a batch: an optional ``working`` column (the lines separated by newlines inside
the cell). For each row, the first wrong line and its step; for each exercise, the step the class
most often gets wrong. The batch's own rows and marks are untouched: these are added to them."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from ..check.working.api import check_exercise_working
from ..check.working.findings import WorkingCheck, say
from ..errors import RaysolveError
from ..limits import TimeLimitError, time_limit
from ..tutor.transcript import working_of
from ..words import wording

COLUMN = "working"
#: the columns a report gains when the batch has a working column
ADDED = ("first_wrong_line", "wrong_step", "working_why")


@dataclass(frozen=True)
class RowWorking:
    """The checked working of one batch row (``line``: the row's line in the CSV file)."""

    line: int
    student: str
    exercise: str
    first_wrong: int | None
    step: str | None
    why: str
    lines: int
    error: str | None = None


def column(columns: list[str]) -> str | None:
    """The batch file's working column (its name in any case), or None."""
    return next((c for c in columns if (c or "").strip().lower() == COLUMN), None)


def row_workings(batch: Any) -> list[RowWorking]:
    """Every row with a non-empty working cell, checked (each distinct one once)."""
    name = column(batch.columns)
    if name is None:
        return []
    out = []
    for row in batch.rows:
        text = working_of((row.cells.get(name) or "").replace("\r\n", "\n"))  # or a transcript
        if not text.strip() or not row.exercise:
            continue
        out.append(_row(row.line, row.student, row.exercise, text))
    return out


def answer_of(exercise: str, cell: str | None) -> str:
    """The answer a working cell reaches (the last lines' claims, as ``check ID --working``
    reads it), or '' when it reaches none or cannot be checked: what a row with a blank answer
    cell is marked on."""
    text = working_of((cell or "").replace("\r\n", "\n"))
    if not text.strip() or not exercise:
        return ""
    check, _ = _checked(exercise, text)
    return (check.answer_text or "") if check is not None else ""


def _row(line: int, student: str, exercise: str, text: str) -> RowWorking:
    check, error = _checked(exercise, text)
    if check is None:
        return RowWorking(line, student, exercise, None, None, "", 0, error)
    wrong = next((c for c in check.lines if c.verdict == "wrong"), None)
    return RowWorking(
        line,
        student,
        exercise,
        check.first_wrong,
        wrong.step if wrong else None,
        wrong.why() if wrong else "",
        len(check.lines),
    )


@lru_cache(maxsize=4096)
def _checked(exercise: str, text: str) -> tuple[WorkingCheck | None, str | None]:
    """A working checked against the exercise its row names (in any case; an unknown id is
    named as it was typed), or why it cannot be."""
    from ..catalogue import find

    try:
        with time_limit(what="working"):  # one slow working cannot stop the class
            find(exercise)
            return check_exercise_working(exercise.strip().lower(), text), None
    except RaysolveError as err:
        return None, str(err)
    except TimeLimitError as err:  # this working's own budget; the command's stops the command
        if err.what != "working":
            raise
        return None, str(err)


def added_cells(batch: Any) -> dict[int, dict[str, str]]:
    """The report's extra cells of each row with a working, by the row's line."""
    out = {}
    for w in row_workings(batch):
        out[w.line] = {
            "first_wrong_line": "" if w.first_wrong is None else str(w.first_wrong),
            "wrong_step": w.step or "",
            "working_why": w.error or w.why,
        }
    return out


def summary(batch: Any) -> dict[str, Any]:
    """Per row the first wrong line; per exercise the step the class most often gets wrong."""
    rows = row_workings(batch)
    exercises: dict[str, list[RowWorking]] = {}
    for w in rows:
        exercises.setdefault(w.exercise.lower(), []).append(w)
    return {
        "rows": [
            {
                "line": w.line,
                "student": w.student,
                "exercise": w.exercise,
                "first_wrong": w.first_wrong,
                "step": w.step,
                "why": w.error or w.why,
            }
            for w in rows
        ],
        "exercises": [_exercise(name, items) for name, items in exercises.items()],
    }


def _exercise(name: str, items: list[RowWorking]) -> dict[str, Any]:
    steps = Counter(w.step for w in items if w.step)
    top = steps.most_common(1)[0] if steps else (None, 0)
    return {
        "exercise": name,
        "workings": len(items),
        "with_a_wrong_line": sum(1 for w in items if w.first_wrong is not None),
        "top_step": top[0],
        "top_step_name": step_name(top[0]) if top[0] else None,
        "top_step_count": top[1],
        "steps": dict(steps.most_common()),
        "top_steps": sorted(s for s, n in steps.items() if n == top[1]),  # every tie for it
    }


def step_name(step: str) -> str:
    """A step's code in words (from [working-steps])."""
    return wording()["working-steps"].get(step, step)


def headline(rows: list[RowWorking]) -> str:
    right = sum(1 for w in rows if w.first_wrong is None and w.error is None)
    return say("batch-headline", {"count": len(rows), "right": right})


__all__ = ["ADDED", "COLUMN", "RowWorking", "added_cells", "column", "row_workings", "summary"]


def with_working(batch: Any, report: dict[str, Any]) -> dict[str, Any]:
    """A batch's JSON report with each row's working and the class's steps (unchanged without
    a working column)."""
    if column(batch.columns) is None:
        return report
    found = summary(batch)
    by_line = {w["line"]: w for w in found["rows"]}
    for item in report.get("rows", []):
        w = by_line.get(item.get("line"))
        item["working"] = (
            None
            if w is None
            else {"first_wrong": w["first_wrong"], "step": w["step"], "why": w["why"]}
        )
    report["working"] = {"exercises": found["exercises"]}
    return report
