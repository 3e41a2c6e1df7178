"""Marking an answer to a ray-and-sphere question (§1.3): the points, as a set, in any order.

The notes solve for every real t and then say which point the ray meets first, so two readings
are accepted where they differ: the line's points (every root) and the ray's (t ≥ 0). Which
roots are behind the start, and whether the ray crosses or only touches, are the engine's facts.
"""

from __future__ import annotations

from decimal import Decimal

from .items import items_of
from .marks import Context, Marked, approx, near_zero, slack, value_of
from .pieces import Answer, Piece
from .points import Target, mark_points, touches

LABELS = (None, "point", "entry", "exit")


def roots_of(ctx: Context) -> tuple:
    """Every root of the line and the sphere: the sphere's own crossings, or (off a mirror
    sphere) the crossings its reflection keeps."""
    return ctx.solution.result.crossings.items


def target(ctx: Context) -> Target:
    """The sphere as the points marker reads it: its roots, its own test and its own words."""
    return Target(roots_of(ctx), True, _on(ctx))


def mark_sphere(answer: Answer, ctx: Context) -> list[Marked]:
    given = items_of(answer, ctx.ray, LABELS)  # read once, for either reading
    return mark_points(answer, ctx, target(ctx), given)


def on_sphere(piece: Piece, ctx: Context, tight: bool = False) -> bool:
    sphere = ctx.shape
    bound = Decimal(0)
    for w, c in zip(piece.comps, sphere.centre, strict=True):
        u = slack(w, ctx.rules, tight)
        bound += (2 * abs(value_of(w) - approx(c)) + u) * u
    return near_zero(piece, sphere.value_at, bound)


def _on(ctx: Context):
    """``on_sphere`` for this problem, as :func:`~solver.check.diagnose.wrong_point` takes it."""

    def on(piece: Piece, tight: bool = False) -> bool:
        return on_sphere(piece, ctx, tight)

    return on


__all__ = ["mark_sphere", "on_sphere", "roots_of", "target", "touches"]
