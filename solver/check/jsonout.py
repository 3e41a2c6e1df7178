"""The ``--json`` object of a check, and of a checked working (its lines, and its answer as a
check gives it). Field names are documented in the README and docs/working.md; tests pin them."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ..core.vector import Vec3
from ..printing import to_sympy_str
from .feedback import expected_text, rule_sentence, say, sentences
from .verdict import Verdict


def exact(value: Any) -> Any:
    """Exact values as sympy strings ("5/3", ["0", "-1/2", "2"]); words stay words."""
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, list):
        return [exact(v) for v in value]
    if isinstance(value, frozenset):
        return sorted(str(v) for v in value)
    return to_sympy_str(value)


def _expected(items) -> dict[str, Any]:
    return {name: exact(value) for name, value in items}


def verdict_json(verdict: Verdict) -> dict[str, Any]:
    """correct, score, parts, diagnoses (codes), feedback (sentences), expected, and the rest."""
    out: dict[str, Any] = {
        "exercise": verdict.exercise,
        "kind": verdict.kind,
        "answer": verdict.answer,
        "correct": verdict.correct,
        "score": float(verdict.score),
        "score_exact": sp.sstr(verdict.score),
        "parts": [
            {
                "name": p.name,
                "given": p.given,
                "expected": exact(p.expected),
                "correct": p.correct,
                "how": p.how,
                "weight": sp.sstr(p.weight),
                "asked": p.asked,
                "credit": p.credit,
            }
            for p in verdict.parts
        ],
        "diagnoses": verdict.codes,
        "details": [
            {
                "code": d.code,
                "part": d.part,
                "variant": d.variant or None,
                "text": say("diagnosis", d.key, d.values),
            }
            for d in verdict.diagnoses
        ],
        "feedback": sentences(verdict),
        "expected": _expected(verdict.expected),
        "expected_text": expected_text(verdict),
        "reading": verdict.reading,
        "readings": {name: _expected(items) for name, items in verdict.readings},
        "tolerance": {"mode": verdict.rules.mode, "relative": verdict.rules.relative},
        "rule": verdict.rules.as_json(),
        "rule_text": rule_sentence(verdict.rules),
        "follow_through": verdict.follow_through,
        "teacher_feedback": list(verdict.teacher),
    }
    return out


def error_json(answer: str, message: str, exercise: str | None = None) -> dict[str, Any]:
    """The JSON of an answer that could not be checked (exit code 2)."""
    return {"exercise": exercise, "answer": answer, "error": message}


__all__ = ["Vec3", "error_json", "verdict_json"]


def line_json(check: Any) -> dict[str, Any]:
    """One checked line of a working (a ``LineCheck``), as ``check --working --json`` and the
    tutor's transcript write it."""
    return {
        "line": check.line,
        "text": check.text,
        "verdict": check.verdict,
        "why": check.why(),
        "step": check.step,
        "mistakes": check.mistakes,
    }


def working_json(check) -> dict[str, Any]:
    """lines (line, text, verdict, why, step, mistakes), first_wrong, and the answer as check
    --json gives. ``mistakes``: the codes of a wrong line's slips, the same codes the answer's
    ``diagnoses`` give for the same mistake (the catalogue's, :mod:`solver.check.mistakes`)."""
    if check.answer is not None:
        answer = verdict_json(check.answer)
    else:
        answer = error_json(check.answer_text or "", check.answer_error or "", check.exercise)
    return {
        "exercise": check.exercise,
        "kind": check.kind,
        "lines": [line_json(c) for c in check.lines],
        "first_wrong": check.first_wrong,
        "answer": answer,
    }
