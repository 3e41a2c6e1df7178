"""The notes' examples and exercises (``exercises/*.toml``): the problem as a student would type
it, what the notes print, the right answer, and every erratum with what is wrong and why."""

from __future__ import annotations

import tomllib
from functools import cache
from typing import Any

from .exercise import Erratum, Exercise, UnknownExercise
from .resources import exercises_dir
from .words import message

__all__ = ["Erratum", "Exercise", "UnknownExercise", "catalogue", "find", "get"]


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


def get(exercise_id: str, typed: str | None = None) -> Exercise:
    """An exercise of the notes by id, or a practice problem rebuilt from its id; an unknown id
    is named as ``typed`` when that is how someone typed it (:func:`find`)."""
    said = exercise_id if typed is None else typed
    if exercise_id.startswith("practice-"):
        from .practice import lookup

        return lookup(exercise_id, said)
    try:
        return catalogue()[exercise_id]
    except KeyError:
        raise _unknown(said) from None


def find(typed: str) -> Exercise:
    """An exercise by its id as someone typed it (any case, spaces around it ignored, as
    ``check`` reads ids); an id that names none is echoed as it was typed, not case-folded."""
    return get(typed.strip().lower(), typed)


#: how alike (difflib's ratio, 0 to 1) a mistyped id must be to an id to be offered in its place
NEAR = 0.75


def nearest(exercise_id: str) -> list[str]:
    """The catalogue's ids nearest a mistyped one (those tied for nearest), in the notes' order;
    none when no id is near enough to be what was meant."""
    import difflib

    typed = exercise_id.strip().lower()
    ratios = {i: difflib.SequenceMatcher(None, typed, i).ratio() for i in catalogue()}
    best = max(ratios.values(), default=0.0)
    if best < NEAR:
        return []
    return [i for i, r in ratios.items() if r >= best - 0.01][:3]


def _unknown(exercise_id: str) -> UnknownExercise:
    known = ", ".join(catalogue())
    near = nearest(exercise_id)
    if not near:
        return UnknownExercise(message("unknown-exercise", id=repr(exercise_id), known=known))
    said = near[0] if len(near) == 1 else ", ".join(near[:-1]) + " or " + near[-1]
    return UnknownExercise(
        message("unknown-exercise-near", id=repr(exercise_id), near=said, known=known)
    )
