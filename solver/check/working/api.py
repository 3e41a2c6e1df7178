"""The entry points: a working (text) checked against a solved problem or a catalogue exercise."""

from __future__ import annotations

import sys
from collections.abc import Iterable
from pathlib import Path

from ...core.results import Solution
from ...errors import RaysolveError
from ...tutor.transcript import working_of
from ..engine import check_exercise, check_solution, solved
from ..rules import Rules, relative_option
from ..settings import NO_COURSE, Course, settings_for
from .answer import answer_text
from .findings import WorkingCheck, say
from .judge import judge_lines


class WorkingError(RaysolveError):
    """A working that cannot be checked at all: no file, not text, or no line in it."""


def read_working(source: str) -> str:
    """The text of ``--working FILE`` (``-`` for standard input)."""
    if source == "-":
        text = sys.stdin.read()
    else:
        path = Path(source)
        try:
            text = path.read_text(encoding="utf-8-sig")
        except FileNotFoundError:
            raise WorkingError(f"cannot read the working {source}: there is no such file") from None
        except IsADirectoryError:
            raise WorkingError(f"cannot read the working {source}: it is a folder") from None
        except UnicodeDecodeError:
            raise WorkingError(f"the working {source} is not a UTF-8 text file") from None
        except OSError as err:
            raise WorkingError(f"cannot read the working {source}: {err.strerror or err}") from None
    if "\x00" in text:
        raise WorkingError("the working is not plain text (it has NUL bytes in it)")
    text = working_of(text)  # a tutor's transcript (raysolve tutor --transcript) is its lines
    if not text.strip():
        raise WorkingError("the working is empty: write one step a line")
    return text


def check_working(
    solution: Solution,
    text: str,
    *,
    answer: str | None = None,
    tolerance: float | None = None,
    require: Iterable[str] = (),
    exercise: str | None = None,
    course: Course = NO_COURSE,
) -> WorkingCheck:
    """Check every line of ``text`` against ``solution``, and mark the final answer (``answer``,
    or the one the working reaches) as ``check_solution`` marks it: the lines and the answer
    under one number rule (the course's, the exercise's, or ``tolerance``)."""
    if not text.strip():
        raise WorkingError("the working is empty: write one step a line")
    settings = settings_for(exercise, solution.kind, course)
    lines, state = judge_lines(solution, text, relative_option(tolerance, settings.rules))
    final = answer if answer is not None else answer_text(state)
    if final is None:
        return WorkingCheck(solution.kind, lines, None, None, say("no-answer", {}), exercise)
    try:
        verdict = check_solution(
            solution, final, tolerance, require=require, exercise=exercise, settings=settings
        )
    except (ValueError, TypeError) as err:  # ParseError, and anything else the marker refuses
        return WorkingCheck(solution.kind, lines, None, final, str(err), exercise)
    return WorkingCheck(solution.kind, lines, verdict, final, None, exercise)


def rules_in_force(
    kind: str, exercise: str | None, tolerance: float | None, course: Course = NO_COURSE
) -> Rules:
    """The number rule that marks an answer to this exercise (or problem): the same for its
    working's lines."""
    return relative_option(tolerance, settings_for(exercise, kind, course).rules)


def check_exercise_working(
    exercise_id: str,
    text: str,
    answer: str | None = None,
    tolerance: float | None = None,
    course: Course = NO_COURSE,
) -> WorkingCheck:
    """Check a working of a catalogue exercise (``raysolve check ID --working FILE``); the final
    answer is marked by :func:`solver.check.check_exercise`, the lines under its rule."""
    ex, solution = solved(exercise_id)
    if not text.strip():
        raise WorkingError("the working is empty: write one step a line")
    rules = rules_in_force(solution.kind, ex.id, tolerance, course)
    lines, state = judge_lines(solution, text, rules)
    final = answer if answer is not None else answer_text(state)
    if final is None:
        return WorkingCheck(solution.kind, lines, None, None, say("no-answer", {}), ex.id)
    try:
        verdict = check_exercise(ex.id, final, tolerance, course=course)
    except (ValueError, TypeError) as err:  # ParseError, and anything else the marker refuses
        return WorkingCheck(solution.kind, lines, None, final, str(err), ex.id)
    return WorkingCheck(solution.kind, lines, verdict, final, None, ex.id)
