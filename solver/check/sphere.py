"""Marking an answer to a ray-and-sphere question (§1.3): the points, as a set, in any order.

The notes solve for every real t and then say which point the ray meets first, so two readings
are accepted where they differ: the line's points (every root) and the ray's (t ≥ 0). Which
roots are behind the start, and whether the ray crosses or only touches, are the engine's facts.
"""

from __future__ import annotations

from decimal import Decimal

from ..core.results import Hit
from .items import items_of
from .marks import Context, Marked, approx, near_zero, slack, value_of
from .pieces import Answer, Piece
from .points import Target, mark_points, touches

LABELS = (None, "point", "entry", "exit")


#: the roots of each mirror sphere's line, found once per solution (the solution kept alive,
#: so its id is never reused while it is here)
_ROOTS: dict[int, tuple[object, tuple[Hit, ...]]] = {}


def roots_of(ctx: Context) -> tuple[Hit, ...]:
    """Every root of the line and the sphere: the sphere's own result, or (off a mirror sphere,
    whose result keeps only the hit) the sphere solved once for that solution."""
    from ..core.shapes.sphere_working import solve_sphere

    s = ctx.solution
    if s.kind == "sphere":
        return s.result.roots
    found = _ROOTS.get(id(s))
    if found is not None and found[0] is s:
        return found[1]
    roots = solve_sphere(s.problem["ray"], s.problem["sphere"]).result.roots
    if len(_ROOTS) >= 256:
        _ROOTS.clear()
    _ROOTS[id(s)] = (s, roots)
    return roots


def target(ctx: Context) -> Target:
    """The sphere as the points marker reads it: its roots, its own test and its own words."""
    return Target(roots_of(ctx), True, _on(ctx))


def mark_sphere(answer: Answer, ctx: Context) -> list[Marked]:
    given = items_of(answer, ctx.ray, LABELS)  # read once, for either reading
    return mark_points(answer, ctx, target(ctx), given)


def on_sphere(piece: Piece, ctx: Context, tight: bool = False) -> bool:
    sphere = ctx.solution.problem["sphere"]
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
