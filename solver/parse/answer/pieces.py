"""The pieces of an answer: what the answer grammar (:mod:`solver.parse.answer.grammar`) reads a
student's text into — points, numbers and words, each with the text it was written as."""

from __future__ import annotations

import sympy as sp

from ...core.vector import Vec3
from ...record import frozen
from .written import Written


@frozen
class Piece:
    """One item of an answer: a ``point`` (Vec3), a ``number`` or a ``word``.

    ``label`` names the part it answers when the student said so (``t``, ``entry``, ``exit``,
    ``first``, ``point``, ``reflected``, ``normal``, ``light``, ``incoming``), else None.
    ``comps`` are its numbers as written (three for a point, one for a number; a component
    written as an expression such as ``1/√2`` is exact). ``text`` is the source of the piece.
    ``at`` is the t a point is given with (``P(2) = (…)``, ``(…) at t = 2``, ``at t = 2, (…)``,
    ``t = 2: (…)``): the answer's claim that the point is the ray's point P(t) there.
    ``unit``: the student called the vector a unit vector (``unit normal (…)``): a claim that
    its length is 1, judged whatever else the answer gives.
    """

    kind: str
    value: Vec3 | sp.Expr | str
    text: str
    column: int
    label: str | None = None
    comps: tuple[Written, ...] = ()
    at: Piece | None = None
    unit: bool = False


@frozen
class Answer:
    """The pieces of an answer, and the reasons given with it (read, never marked)."""

    text: str
    pieces: tuple[Piece, ...]
    reasons: tuple[str, ...] = ()

    def of(self, kind: str) -> list[Piece]:
        return [p for p in self.pieces if p.kind == kind]

    def words(self) -> list[str]:
        return [p.value for p in self.pieces if p.kind == "word"]  # type: ignore[misc]
