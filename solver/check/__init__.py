"""Checking answers: the answer grammar, equivalence and tolerance, and the known mistakes.

Library first: ``check_solution(solution, answer_text, tolerance=None) -> Verdict`` for a problem
typed in (``--check ANSWER``), ``check_exercise(id, answer_text)`` for the catalogue,
``verdict_json(verdict)`` for ``--json``, and :mod:`solver.check.batch` for a class at once.
"""

from .engine import check_exercise, check_solution, rules_for
from .feedback import expected_text, sentences
from .grammar import Answer, Piece, parse_answer
from .jsonout import verdict_json
from .numbers import Rules
from .verdict import Diagnosis, Part, Remark, Verdict

CODES = (
    "far-root",
    "behind-start",
    "missing-root",
    "extra-root",
    "wrong-side",
    "reflected-sign",
    "incoming-not-reflected",
    "not-unit",
    "normal-not-unit",
    "inward-normal",
    "not-on-object",
    "entry-exit-swapped",
    "miss-claimed",
    "hit-claimed",
    "coordinate",
    "rounding",
    "wrong-value",
    "missing-part",
)

__all__ = [
    "CODES",
    "Answer",
    "Diagnosis",
    "Part",
    "Piece",
    "Remark",
    "Rules",
    "Verdict",
    "check_exercise",
    "check_solution",
    "expected_text",
    "parse_answer",
    "rules_for",
    "sentences",
    "verdict_json",
]
