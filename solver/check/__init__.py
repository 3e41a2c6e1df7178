"""Checking answers: the answer grammar, number rules, diagnoses, follow-through and scoring.

Library first: ``check_solution(solution, answer_text, tolerance=None) -> Verdict`` for a problem
typed in (``--check ANSWER``), ``check_exercise(id, answer_text, course=...)`` for the catalogue,
``verdict_json(verdict)`` for ``--json``, :func:`load_course` for a teacher's course file, and
:mod:`solver.classwork.batch` for a class at once.
"""

from ..parse.answer.grammar import Answer, Piece, parse_answer
from .engine import check_exercise, check_solution, rules_for
from .feedback import expected_text, rule_sentence, sentences
from .jsonout import verdict_json
from .rules import Rules
from .settings import Course, CourseError, Settings, load_course, settings_for
from .verdict import CODES, Diagnosis, Part, Remark, Verdict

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
