"""Checking a student's working line by line: the first line that goes wrong, and why.

Library first: ``check_working(solution, text)`` for a problem typed in, ``check_exercise_working(
id, text)`` for the catalogue, ``working_json(check)`` for ``--json``, :class:`WorkingView` for the
terminal. Each line of the working is read by the problem parser (never evaluated as text) and is
``follows`` (true of the problem, or following from the student's own earlier lines), ``wrong``
(with the slip named), ``unread`` (with how to write it) or a ``note``; the final answer is marked
by :func:`solver.check.check_solution`, exactly as ``raysolve check`` marks it. A tutor judges
one line at a time with :class:`Session` (``judge(line)``, ``next_unreached()``).
"""

from ..jsonout import working_json
from .api import Session, check_exercise_working, check_working, read_working, rules_in_force
from .findings import VERDICTS, Finding, LineCheck, WorkingCheck

__all__ = [
    "VERDICTS",
    "Finding",
    "LineCheck",
    "Session",
    "WorkingCheck",
    "check_exercise_working",
    "check_working",
    "read_working",
    "rules_in_force",
    "working_json",
]
