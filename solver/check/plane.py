"""Marking an answer to a ray-and-plane question (§1.1): the point, the side, and t."""

from __future__ import annotations

from dataclasses import replace
from decimal import Decimal

from .diagnose import wrong_point
from .follow import point_from_t
from .marks import Context, Marked, approx, near_zero, number_how, pieces_for, point_how, slack
from .nearly import early, rounded
from .pieces import Answer, Piece


def mark_plane(answer: Answer, ctx: Context) -> list[Marked]:
    r = ctx.solution.result
    if r.status == "hit":
        behind = not r.hit.ahead
        out = [_hit(answer, ctx, "line" if behind else None)]
        if behind:
            out.append(_no_hit(answer, ctx, "ray"))
        return out
    return [_no_hit(answer, ctx, None)]


def _on_plane(piece: Piece, ctx: Context, tight: bool = False) -> bool:
    plane = ctx.shape
    bound = sum(
        (
            abs(approx(n)) * slack(w, ctx.rules, tight)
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
    side_piece = next(
        (p for p in answer.pieces if p.kind == "word" and p.value in ("front", "behind")), None
    )
    ask_side = ctx.asks("side")
    show_side = ask_side or side_piece is not None
    expected = [("point", hit.point), ("t", hit.t)] + ([("side", r.side)] if show_side else [])
    m = Marked(reading, expected)
    given = points[0] if points else None
    t_piece = numbers[0] if numbers else None
    t_right = t_piece is not None and number_how(t_piece, hit.t, rules) is not None
    how = point_how(given, hit.point, rules)
    from_t = given is None and t_piece is not None  # t only: read as the point P(t), as for
    if from_t:  # every kind (the question asks for the point; the feedback says how it was read)
        given, how = t_piece, number_how(t_piece, hit.t, rules)
    said = len(m.remarks)
    if not m.part("point", hit.point, given, how, asked=ctx.asks("point")):
        if from_t:  # the t alone: a near miss, or a wrong t
            if not rounded(m, t_piece, hit.t, "point", rules):
                m.add("wrong-value", "point", "t", given=t_piece.text, expected=hit.t)
        elif given is None:
            if "miss" in answer.words():
                m.add("miss-claimed", "point", "plane", point=hit.point, t=hit.t)
            else:
                m.add("missing-part", "point", "point", expected=hit.point)
        elif t_right or not point_from_t(m, ctx, "point", given, t_piece, hit.t):
            _wrong_point(m, given, ctx)
    if from_t and len(m.remarks) > said:  # the t was accepted as t, to its digits
        m.remarks[-1] = replace(m.remarks[-1], values={"given": t_piece.text, "exact": hit.t})
    for extra in points[1:]:
        m.extra(extra)
        m.add("extra-root", "extra", "plane", given=extra.text, point=hit.point)
    for extra in numbers[1:]:
        m.extra(extra)
        m.add("extra-root", "extra", "plane-t", given=extra.text, t=hit.t)
    if (t_piece is not None and not from_t) or ctx.asks("t"):
        t_how = number_how(t_piece, hit.t, rules)
        if not m.part("t", hit.t, t_piece, t_how, asked=ctx.asks("t")):
            if t_piece is None:
                m.add("missing-part", "t", "t", expected=hit.t)
            elif not rounded(m, t_piece, hit.t, "t", rules):
                m.add("wrong-value", "t", "t", given=t_piece.text, expected=hit.t)
    if show_side:
        right = side_piece is not None and side_piece.value == r.side
        m.part("side", r.side, side_piece, "exact" if right else None, asked=ask_side)
        if side_piece is None and (given is not None or "miss" not in answer.words()):
            m.add("missing-part", "side", "side")
        elif side_piece is not None and not right:
            m.add("wrong-side", "side", r.side, given=side_piece.text, n_dot_v=r.n_dot_v)
    return m


def _wrong_point(m: Marked, piece: Piece, ctx: Context) -> None:
    r, ray = ctx.solution.result, ctx.solution.problem["ray"]
    if early(m, piece, ray, [r.hit.t], "point", ctx.rules):
        return
    plane = ctx.shape
    on = lambda p, tight=False: _on_plane(p, ctx, tight)  # noqa: E731
    wrong_point(m, piece, r.hit.point, "point", ctx, on, "plane", plane=plane)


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
                    plane=ctx.shape,
                )
        else:
            m.add("wrong-value", "status", "contained")
    elif said is not None and want == "contained":
        m.add("miss-claimed", "status", "contained")
    else:
        m.add("missing-part", "status", want)
    return m
