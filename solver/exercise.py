"""One exercise of the notes (or of a practice set): the problem as typed, what the notes print,
the right answer, and every erratum. Shared by the catalogue and practice sets."""

from __future__ import annotations

from dataclasses import field
from typing import TYPE_CHECKING

from .errors import RaysolveError
from .record import frozen

if TYPE_CHECKING:
    from .core.results import Solution


@frozen
class Erratum:
    """A misprint in the notes: which value, what they print, what is right, and why."""

    field: str
    printed: str
    correct: str
    why: str


@frozen
class Exercise:
    id: str
    kind: str
    section: str
    title: str
    question: str
    input: dict[str, str]
    printed: dict[str, str]
    answer: dict[str, str]
    errata: tuple[Erratum, ...] = ()
    notes: tuple[str, ...] = field(default=())

    def solve(self) -> Solution:
        from .api import solve_text  # sympy loads when an exercise is solved, not listed

        return solve_text(self.kind, **self.input)

    def erratum(self, name: str) -> Erratum | None:
        return next((e for e in self.errata if e.field == name), None)


class UnknownExercise(RaysolveError):
    pass
