"""The ``--json`` object of a checked working (documented in docs/working.md; tests pin it)."""

from __future__ import annotations

from typing import Any

from ..jsonout import error_json, verdict_json
from .findings import WorkingCheck


def working_json(check: WorkingCheck) -> dict[str, Any]:
    """lines (line, text, verdict, why, step), first_wrong, and the answer as check --json gives."""
    if check.answer is not None:
        answer = verdict_json(check.answer)
    else:
        answer = error_json(check.answer_text or "", check.answer_error or "", check.exercise)
    return {
        "exercise": check.exercise,
        "kind": check.kind,
        "lines": [
            {
                "line": c.line,
                "text": c.text,
                "verdict": c.verdict,
                "why": c.why(),
                "step": c.step,
            }
            for c in check.lines
        ],
        "first_wrong": check.first_wrong,
        "answer": answer,
    }
