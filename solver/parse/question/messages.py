"""The sentences of the question reader's messages, from ``templates/steps-question.toml``."""

from __future__ import annotations

from collections.abc import Sequence

from ...errors import ParseError, RaysolveError
from ...words import wording
from .found import Found


class QuestionError(RaysolveError):
    """A question that cannot be read: the message names what was found and what is missing."""


def say(key: str, **values: object) -> str:
    """The message ``key`` of [question-errors] with its {names} filled in."""
    return wording()["question-errors"][key].format(**values)


def joined(parts: Sequence[str], last: str = "and") -> str:
    """'a', 'a and b', 'a, b and c' (or 'or')."""
    if len(parts) <= 1:
        return "".join(parts)
    return f"{', '.join(parts[:-1])} {last} {parts[-1]}"


def describe(found: Found) -> str:
    """A piece named for a message: 'a ray (P = (−3, 0, 0) + t·(1, 1, 0))'."""
    name = found.role if found.what in ("vector", "number") else found.what
    noun = wording()["question-found"].get(name or "vector", "a vector")
    label = found.piece.label if found.piece is not None else ""
    if label:
        return f"{noun} ({label} = {found.source})"
    if found.what == "vector":  # a point (5, 1, 1)
        return f"{noun} {found.source}"
    return f"{noun} ({found.source})"


def missing_words(roles: Sequence[str]) -> str:
    """'plane, box or sphere', 'ray', 'direction for the ray'."""
    table = wording()["question-missing"]
    return joined([table[role] for role in roles], "or")


def error_text(err: RaysolveError) -> str:
    """A parser's complaint without its column (which counts in the piece, not the question)."""
    return err.message if isinstance(err, ParseError) else str(err)
