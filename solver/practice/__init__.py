"""Practice sets: new problems in the notes' style, with an id that rebuilds each one.

Problems are built backwards from a nice answer (the answer first, then the ray and the
object), solved by the exact engine, and drawn again unless the engine's answer is of the
level's form (:mod:`solver.practice.forms`). ``easy`` is whole numbers, ``notes`` the notes'
small fractions and 1/√6 forms, ``hard`` surds and edge cases (tangents, misses, grazes).

Reproducible: the same (seed, kind, level, problem number, student) gives the same problem on
every machine and every release; ``tests/test_practice.py`` pins a few sets exactly.

>>> lookup("practice-plane-easy-s1-1").input
{'ray': '(-2, 2, -1) + t(1, 1, 1)', 'plane': 'y = 4'}
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .ids import LEVELS, MAX_INDEX, MAX_SEED, PracticeId, kinds, parse_id, student_tag

if TYPE_CHECKING:
    from ..exercise import Exercise

__all__ = [
    "KINDS",
    "LEVELS",
    "MAX_INDEX",
    "MAX_SEED",
    "GenerationError",
    "PracticeId",
    "kinds",
    "lookup",
    "parse_id",
    "practice_set",
    "problem",
    "student_tag",
]


def problem(kind: str, level: str, seed: int, index: int, student: str | None = None) -> Exercise:
    """Problem ``index`` (from 1) of the set (``kind``, ``level``, ``seed``), for ``student``."""
    from .build import exercise  # the generators load only when a problem is made

    return exercise(PracticeId(kind, level, seed, index, student_tag(student)))


def practice_set(
    kind: str, level: str = "notes", seed: int = 0, count: int = 5, student: str | None = None
) -> list[Exercise]:
    """Problems 1 … ``count`` of a set: each a catalogue Exercise with its id and answer key."""
    return [problem(kind, level, seed, i, student) for i in range(1, count + 1)]


def lookup(practice_id: str, typed: str | None = None) -> Exercise:
    """The practice problem an id names, rebuilt from the id alone.

    Raises :class:`solver.catalogue.UnknownExercise` for a malformed id, naming it as ``typed``
    when that is how someone typed it (before its case was folded).
    """
    from .build import exercise

    return exercise(parse_id(practice_id, typed))


def __getattr__(name: str) -> Any:
    if name == "KINDS":  # the kinds as the registry has them now (:func:`kinds`)
        return kinds()
    if name == "GenerationError":
        from .build import GenerationError

        return GenerationError
    raise AttributeError(name)
