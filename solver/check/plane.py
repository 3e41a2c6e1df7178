"""Marking an answer to a ray-and-plane question (§1.1): the point, the side, and t, each claim
against the solution graph's quantity (``points``, ``t``, ``side``, ``n·v``; what the ray does
from ``fate``) under the number rule; the plane's own diagnoses on top."""

from __future__ import annotations

from dataclasses import replace

from ..parse.answer.pieces import Answer, Piece
from .diagnose import early, rounded, wrong_point, wrong_t
from .follow import point_from_t
from .marks import (
    Context,
    Marked,
    claim,
    graph_value,
    number_how,
    on_surface,
    pieces_for,
    point_how,
)


def mark_plane(answer: Answer, ctx: Context) -> list[Marked]:
    fate = ctx.graph.fate()
    if fate not in ("parallel", "lies-in"):  # the line crosses the plane
        behind = fate == "behind"
        out = [_hit(answer, ctx, "line" if behind else None)]
        if behind:
            out.append(_no_hit(answer, ctx, "ray"))
        return out
    return [_no_hit(answer, ctx, None)]


def _on_plane(piece: Piece, ctx: Context, tight: bool = False) -> bool:
    return on_surface(piece, ctx.shape, ctx.rules, tight)


def _hit(answer: Answer, ctx: Context, reading: str | None) -> Marked:
    rules = ctx.rules
    point, t, side = graph_value(ctx, "points", 0), graph_value(ctx, "t", 0), ctx.graph.get("side")
    points = pieces_for(answer, "point", (None, "point", "first"))
    numbers = pieces_for(answer, "number", (None, "t"))
    side_piece = next(
        (p for p in answer.pieces if p.kind == "word" and p.value in ("front", "behind")), None
    )
    ask_side = ctx.asks("side")
    show_side = ask_side or side_piece is not None
    expected = [("point", point), ("t", t)] + ([("side", side)] if show_side else [])
    m = Marked(reading, expected)
    given = points[0] if points else None
    t_piece = numbers[0] if numbers else None
    t_right = t_piece is not None and number_how(t_piece, t, rules) is not None
    how = point_how(given, point, rules)
    from_t = given is None and t_piece is not None  # t only: read as the point P(t), as for
    if from_t:  # every kind (the question asks for the point; the feedback says how it was read)
        given, how = t_piece, number_how(t_piece, t, rules)
    said = len(m.remarks)
    if not m.part("point", point, given, how, asked=ctx.asks("point")):
        if from_t:  # the t alone: a near miss, or a wrong t
            if not rounded(m, t_piece, t, "point", rules):
                wrong_t(m, "point", t_piece, t, rules)
        elif given is None:
            if "miss" in answer.words():
                m.add("miss-claimed", "point", "plane", point=point, t=t)
            else:
                m.add("missing-part", "point", "point", expected=point)
        elif t_right or not point_from_t(m, ctx, "point", given, t_piece, t):
            _wrong_point(m, given, ctx)
    if from_t and len(m.remarks) > said:  # the t was accepted as t, to its digits
        m.remarks[-1] = replace(m.remarks[-1], values={"given": t_piece.text, "exact": t})
    for extra in points[1:]:
        m.extra(extra)
        m.add("extra-root", "extra", "plane", given=extra.text, point=point)
    for extra in numbers[1:]:
        m.extra(extra)
        m.add("extra-root", "extra", "plane-t", given=extra.text, t=t)
    if ((t_piece is not None and not from_t) or ctx.asks("t")) and not claim(
        m, ctx, "t", t_piece, at=0
    ):
        if t_piece is None:
            m.add("missing-part", "t", "t", expected=t)
        elif not rounded(m, t_piece, t, "t", rules):
            wrong_t(m, "t", t_piece, t, rules)
    if show_side and not claim(m, ctx, "side", side_piece, asked=ask_side):
        if side_piece is None and (given is not None or "miss" not in answer.words()):
            m.add("missing-part", "side", "side")
        elif side_piece is not None:
            m.add("wrong-side", "side", side, given=side_piece.text, n_dot_v=ctx.graph.get("n·v"))
    return m


def _wrong_point(m: Marked, piece: Piece, ctx: Context) -> None:
    ray, t = ctx.solution.problem["ray"], graph_value(ctx, "t", 0)
    if early(m, piece, ray, [t], "point", ctx.rules):
        return
    plane = ctx.shape
    on = lambda p, tight=False: _on_plane(p, ctx, tight)  # noqa: E731
    wrong_point(m, piece, graph_value(ctx, "points", 0), "point", ctx, on, "plane", plane=plane)


def _no_hit(answer: Answer, ctx: Context, reading: str | None) -> Marked:
    """The ray never meets the plane: parallel, behind its start (the ray's reading), or in it."""
    rules = ctx.rules
    want = "contained" if ctx.graph.fate() == "lies-in" else "miss"
    m = Marked(reading, [("status", want)])
    words = [p for p in answer.pieces if p.kind == "word" and p.value in ("miss", "contained")]
    points = pieces_for(answer, "point", (None, "point", "first"))
    said = words[0] if words else None
    right = said is not None and said.value == want and not points
    m.part("status", want, said or (points[0] if points else None), "exact" if right else None)
    if right:
        return m
    if points:
        behind = graph_value(ctx, "points", 0) if ctx.graph.get("points") else None
        if behind is not None and point_how(points[0], behind, rules):
            m.add(
                "behind-start",
                "status",
                "plane",
                given=behind,
                t=graph_value(ctx, "t", 0),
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
