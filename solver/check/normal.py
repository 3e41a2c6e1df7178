"""Marking the normal to a sphere at a point (§1.4, the remark): n = P − C (any positive multiple
is a normal) and, if given after it, the unit normal."""

from __future__ import annotations

from ..core.vector import Vec3
from ..parse.answer.pieces import Answer, Piece
from .diagnose import coordinate, named, nearly_right, rounded
from .follow import unit_from
from .marks import Context, Marked, claim, parallel, point_how
from .reflect import near_vector


def mark_normal(answer: Answer, ctx: Context) -> list[Marked]:
    """The normal P − C (any positive multiple is a normal) and, if given, the unit normal."""
    r, rules = _Normal(ctx), ctx.rules
    points = [p for p in answer.pieces if p.kind == "point"]
    m = Marked(None, [("normal", r.normal), ("unit_normal", r.unit_normal)])
    if not points:
        m.part("normal", r.normal, None, None)
        m.add("missing-part", "normal", "normal", expected=r.normal)
        return [m]
    first = points[0]
    how = point_how(first, r.normal, rules) or point_how(first, r.unit_normal, rules)
    if how is None and parallel(first, r.normal, rules) == 1:
        how = "exact"
        m.remarks.append(_multiple(first, r.normal))
    if not m.part("normal", r.normal, first, how):
        if parallel(first, r.normal, rules) == -1:
            m.add("inward-normal", "normal", given=first.text, unit=r.normal)
        elif not _nearly_normal(m, first, r, ctx):
            coordinate(m, first, r.normal, "normal", rules)
    second = points[1] if len(points) > 1 else None
    if second is not None and not claim(m, ctx, "n", second, "unit_normal"):
        _wrong_unit(m, second, first, r, ctx)
    return [m]


class _Normal:
    """What the answer is marked against, read from the solution graph: ``normal`` (P − C) and
    ``unit_normal`` (n)."""

    def __init__(self, ctx: Context) -> None:
        self.normal, self.unit_normal = ctx.graph.get("P − C"), ctx.graph.get("n")


def _nearly_normal(m: Marked, piece: Piece, r, ctx: Context) -> bool:
    """A normal given as a rounded unit normal: judged against the unit normal's digits."""
    if not nearly_right(piece, r.unit_normal, ctx.rules):
        return False
    rounded(m, piece, r.unit_normal, "normal", ctx.rules)
    return True


def _wrong_unit(m: Marked, second: Piece, first: Piece, r, ctx: Context) -> None:
    rules = ctx.rules
    normal = m.get("normal")
    if normal is not None and not normal.correct and unit_from(m, ctx, second, first):
        return
    if not named(m, second, "n", "unit_normal", ctx) and not near_vector(
        m, second, r.unit_normal, "unit_normal", ctx
    ):
        coordinate(m, second, r.unit_normal, "unit_normal", rules)


def _multiple(piece: Piece, normal: Vec3):
    from .verdict import Remark

    return Remark("accepted-multiple", {"given": piece.text, "normal": normal})
