"""What a session is marked by: the course file ``check`` reads (its number rule and weights), and
its ``[tutor]`` table, what each level of hint costs (nothing by default)::

    [tutor]
    hints = { pointing = 0, teaching = 0.1, bottom-out = 0.25 }

A session's score is the answer's score by the course's rule, less the hints' costs, at least 0.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sympy as sp

from ..words import tutor_line as _say
from .judge import TutorError

LEVELS = ("pointing", "teaching", "bottom-out")


@dataclass(frozen=True)
class HintCosts:
    """What one hint of each level takes off the score (a share of full marks)."""

    costs: dict[str, sp.Rational] = field(default_factory=dict)

    def total(self, used: dict[str, int]) -> sp.Rational:
        return sum(
            (self.costs.get(level, sp.Integer(0)) * n for level, n in used.items()),
            sp.Integer(0),
        )


def load(path: str | Path) -> tuple[Any, HintCosts]:
    """The course of ``--course FILE`` (checked as ``check --course`` checks it) and its hint
    costs; a bad file is one clear line."""
    from ..check.settings import CourseError, load_course

    course = load_course(path)  # cannot be read, not TOML, a bad table: check's own message
    with open(path, "rb") as f:
        table = tomllib.load(f).get("tutor", {})
    where = f"{path}: [tutor]"
    if not isinstance(table, dict) or set(table) - {"hints"}:
        raise CourseError(_say("course-bad", where=where))
    hints = table.get("hints", {})
    if not isinstance(hints, dict):
        raise CourseError(_say("course-bad", where=where))
    costs: dict[str, sp.Rational] = {}
    for level, value in hints.items():
        if level not in LEVELS:
            raise CourseError(_say("course-level", where=where, level=level))
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value <= 1:
            raise CourseError(_say("course-cost", where=where, level=level, value=repr(value)))
        costs[level] = sp.Rational(str(value))
    return course, HintCosts(costs)


__all__ = ["HintCosts", "TutorError", "load"]
