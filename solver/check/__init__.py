"""Checking answers: the answer grammar, number rules, diagnoses, follow-through and scoring.

Library first: ``check_solution(solution, answer_text, tolerance=None) -> Verdict`` for a problem
typed in (``--check ANSWER``), ``check_exercise(id, answer_text, course=...)`` for the catalogue,
``verdict_json(verdict)`` for ``--json``, :func:`load_course` for a teacher's course file, and
:mod:`solver.check.batch` for a class at once.
"""

from .engine import check_exercise, check_solution, rules_for
from .feedback import expected_text, rule_sentence, sentences
from .grammar import Answer, Piece, parse_answer
from .jsonout import verdict_json
from .rules import Rules
from .settings import Course, CourseError, Settings, load_course, settings_for
from .verdict import Diagnosis, Part, Remark, Verdict

#: every diagnosis code, stable: a code is never renamed or given a new meaning (STACK's answer
#: notes); docs/checking.md says what each means
CODES = (
    "far-root",
    "behind-start",
    "behind-only",
    "missing-root",
    "extra-root",
    "wrong-side",
    "reflected-sign",
    "incoming-not-reflected",
    "not-unit",
    "normal-not-unit",
    "wrong-divisor",
    "inward-normal",
    "not-on-object",
    "not-on-ray",
    "entry-exit-swapped",
    "miss-claimed",
    "hit-claimed",
    "touch-claimed",
    "cross-claimed",
    "coordinate",
    "rounding",
    "wrong-value",
    "missing-part",
    "follow-through",
)

__all__ = [
    "CODES",
    "Answer",
    "Course",
    "CourseError",
    "Diagnosis",
    "Part",
    "Piece",
    "Remark",
    "Rules",
    "Settings",
    "Verdict",
    "check_exercise",
    "check_solution",
    "expected_text",
    "load_course",
    "parse_answer",
    "rule_sentence",
    "rules_for",
    "sentences",
    "settings_for",
    "verdict_json",
]
