"""The points of an answer as items to match against the engine's crossings: each point given,
or, when the answer gives no point, each t value read as the point P(t) (``t = 3, t = 6``)."""

from __future__ import annotations

from functools import cached_property

import sympy as sp

from ..core.vector import Vec3
from .marks import dedupe, number_how, pieces_for, point_how
from .pieces import Answer, Piece
from .rules import Rules

T_LABELS = (None, "t", "entry", "exit", "first")


class Item:
    """A point of the answer: a point piece, or a t value (``as_t`` is then that t, and
    ``point`` the point P(t), worked out only when it is needed)."""

    def __init__(self, piece: Piece, ray=None) -> None:
        self.piece = piece
        self.as_t: sp.Expr | None = piece.value if ray is not None else None  # type: ignore[assignment]
        self._ray = ray

    @cached_property
    def point(self) -> Vec3:
        if self.as_t is None:
            return self.piece.value  # type: ignore[return-value]
        return self._ray.at(self.as_t)

    @property
    def label(self) -> str | None:
        return self.piece.label

    def matches(self, t: sp.Expr, point: Vec3, rules: Rules) -> str | None:
        """How the item is the crossing at ``t`` (``point``): its t, or its point."""
        if self.as_t is not None:
            return number_how(self.piece, t, rules)
        return point_how(self.piece, point, rules)


def items_of(answer: Answer, ray, labels: tuple[str | None, ...]) -> tuple[list[Item], list[Piece]]:
    """The items of an answer, and the t values it gives beside its points (for follow-through).

    With no point given, the t values are the items, in increasing order of t.
    """
    points = dedupe(pieces_for(answer, "point", labels))
    numbers = dedupe(pieces_for(answer, "number", T_LABELS))
    if points:
        return [Item(p) for p in points], numbers
    ordered = sorted(numbers, key=lambda p: float(p.value))  # type: ignore[arg-type]
    return [Item(p, ray) for p in ordered], []
