"""The notes' examples and exercises (``exercises/*.toml``): the problem as a student would type
it, what the notes print, the right answer, and every erratum with what is wrong and why."""

from __future__ import annotations

import tomllib
from functools import cache
from typing import Any

from .exercise import Erratum, Exercise, UnknownExercise
from .resources import exercises_dir

__all__ = ["Erratum", "Exercise", "UnknownExercise", "catalogue", "get"]


def _load(path) -> Exercise:
    with open(path, "rb") as f:
        data: dict[str, Any] = tomllib.load(f)
    return Exercise(
        id=data["id"],
        kind=data["kind"],
        section=data["section"],
        title=data["title"],
        question=" ".join(data["question"].split()),
        input=dict(data["input"]),
        printed=dict(data.get("printed", {})),
        answer=dict(data["answer"]),
        errata=tuple(Erratum(**e) for e in data.get("errata", [])),
        notes=tuple(data.get("notes", [])),
    )


_ORDER = ("plane", "box", "sphere", "reflect", "normal", "reflect-sphere")


@cache
def catalogue() -> dict[str, Exercise]:
    """Every exercise by id, in the order of the notes."""
    items = [_load(p) for p in sorted(exercises_dir().glob("*.toml"))]
    items.sort(key=lambda e: (e.section, _ORDER.index(e.kind), e.id))
    return {e.id: e for e in items}


def get(exercise_id: str) -> Exercise:
    """An exercise of the notes by id, or a practice problem rebuilt from its id."""
    if exercise_id.startswith("practice-"):
        from .practice import lookup

        return lookup(exercise_id)
    try:
        return catalogue()[exercise_id]
    except KeyError:
        known = ", ".join(catalogue())
        raise UnknownExercise(f"no exercise {exercise_id!r}; the catalogue has: {known}") from None
