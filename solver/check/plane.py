"""Marking an answer to a ray-and-plane question (§1.1): the point, the side, and t."""

from __future__ import annotations

from decimal import Decimal

import sympy as sp

from ..core.exact import sign
from .grammar import Answer, Piece
from .marks import (
    Context,
    Marked,
    coordinate,
    early,
    near_zero,
    number_how,
    pieces_for,
    point_how,
    rounded,
    slack,
)

HALF = sp.Rational(1, 2)


def mark_plane(answer: Answer, ctx: Context) -> list[Marked]:
    r = ctx.solution.result
    if r.status == "hit":
        out = [_hit(answer, ctx, "line" if sign(r.hit.t) < 0 else None)]
        if sign(r.hit.t) < 0:
            out.append(_no_hit(answer, ctx, "ray"))
        return out
    return [_no_hit(answer, ctx, None)]


def _on_plane(piece: Piece, ctx: Context) -> bool:
    plane = ctx.solution.problem["plane"]
    bound = sum(
        (
            abs(Decimal(str(sp.N(n, 30)))) * slack(w, ctx.rules)
            for n, w in zip(plane.normal, piece.comps, strict=True)
        ),
        Decimal(0),
    )
    return near_zero(piece, plane.value_at, bound)


def _hit(answer: Answer, ctx: Context, reading: str | None) -> Marked:
    r, rules = ctx.solution.result, ctx.rules
    hit = r.hit
    points = pieces_for(answer, "point", (None, "point", "first"))
    numbers = pieces_for(answer, "number", (None, "t"))
    sides = [w for w in answer.words() if w in ("front", "behind")]
    ask_side = "side" in ctx.require or bool(sides)
    expected = [("point", hit.point), ("t", hit.t)] + ([("side", r.side)] if ask_side else [])
    m = Marked(reading, expected)
    weight = HALF if ask_side else sp.Integer(1)
    given = points[0] if points else None
    how = point_how(given, hit.point, rules) if given else None
    if not m.part("point", hit.point, given, how, weight=weight):
        if given is None:
            if "miss" in answer.words():
                m.add("miss-claimed", "point", "plane", point=hit.point, t=hit.t)
            else:
                m.add("missing-part", "point", "point", expected=hit.point)
        else:
            _wrong_point(m, given, ctx)
    for extra in points[1:]:
        m.extra(extra, weight)
        m.add("extra-root", "extra", "plane", given=extra.text, point=hit.point)
    if numbers:
        t_how = number_how(numbers[0], hit.t, rules)
        right = m.part("t", hit.t, numbers[0], t_how, weight=weight / 2)
        if not right and not rounded(m, numbers[0], hit.t, "t", ctx.rules):
            m.add("wrong-value", "t", "t", given=numbers[0].text, expected=hit.t)
    if ask_side:
        side_piece = next(
            (p for p in answer.pieces if p.kind == "word" and p.value in ("front", "behind")), None
        )
        right = side_piece is not None and side_piece.value == r.side
        m.part("side", r.side, side_piece, "exact" if right else None, weight=weight)
        if side_piece is None and (given is not None or "miss" not in answer.words()):
            m.add("missing-part", "side", "side")
        elif side_piece is not None and not right:
            m.add("wrong-side", "side", r.side, given=side_piece.text, n_dot_v=r.n_dot_v)
    return m


def _wrong_point(m: Marked, piece: Piece, ctx: Context) -> None:
    r, ray = ctx.solution.result, ctx.solution.problem["ray"]
    if early(m, piece, ray, [r.hit.t], "point", ctx.rules):
        return
    if not _on_plane(piece, ctx):
        m.add(
            "not-on-object", "point", "plane", given=piece.text, plane=ctx.solution.problem["plane"]
        )
    coordinate(m, piece, r.hit.point, "point", ctx.rules)
    rounded(m, piece, r.hit.point, "point", ctx.rules)


def _no_hit(answer: Answer, ctx: Context, reading: str | None) -> Marked:
    """The ray never meets the plane: parallel, behind its start (the ray's reading), or in it."""
    r, rules = ctx.solution.result, ctx.rules
    want = "contained" if r.status == "contained" else "miss"
    m = Marked(reading, [("status", want)])
    words = [p for p in answer.pieces if p.kind == "word" and p.value in ("miss", "contained")]
    points = pieces_for(answer, "point", (None, "point", "first"))
    said = words[0] if words else None
    right = said is not None and said.value == want and not points
    m.part("status", want, said or (points[0] if points else None), "exact" if right else None)
    if right:
        return m
    if points:
        hit = r.hit
        if hit is not None and point_how(points[0], hit.point, rules):
            m.add(
                "behind-start",
                "status",
                "plane",
                given=hit.point,
                t=hit.t,
                start=ctx.solution.problem["ray"].origin,
            )
        elif want == "miss":
            m.add("hit-claimed", "status", "plane", given=points[0].text)
            if not _on_plane(points[0], ctx):
                m.add(
                    "not-on-object",
                    "status",
                    "plane",
                    given=points[0].text,
                    plane=ctx.solution.problem["plane"],
                )
        else:
            m.add("wrong-value", "status", "contained")
    elif said is not None and want == "contained":
        m.add("miss-claimed", "status", "contained")
    else:
        m.add("missing-part", "status", want)
    return m
