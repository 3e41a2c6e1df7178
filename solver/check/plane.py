"""The plane's own part of an answer (§1.1): the side the ray hits, front or back, read from the
solution graph (``side``, from the sign of ``n·v``), and the answer's layout (its point, its t,
its side). The point, t, "no intersection" and "the line lies in it" are any shape's, marked
from the crossings (:mod:`solver.check.points`); this is named on the plane's registry line
(``Kind.own_marks``)."""

from __future__ import annotations

from ..parse.answer.pieces import Answer
from .marks import Context, Marked, claim


def side(m: Marked, answer: Answer, ctx: Context) -> None:
    """The side, where the question asks it or the answer says it; the expected answer laid
    out as the notes give it: the point, t = …, the side."""
    if not m.expected or m.expected[0][0] != "points":  # the line meets the plane nowhere
        return
    point, t, side = ctx.graph.get("points")[0], ctx.graph.get("t")[0], ctx.graph.get("side")
    m.expected[:1] = [("point", point), ("t", t)]
    piece = next(
        (p for p in answer.pieces if p.kind == "word" and p.value in ("front", "behind")), None
    )
    ask = ctx.asks("side")
    if not ask and piece is None:
        return
    m.expected.append(("side", side))
    if claim(m, ctx, "side", piece, asked=ask):
        return
    if piece is not None:
        m.add("wrong-side", "side", side, given=piece.text, n_dot_v=ctx.graph.get("n·v"))
    elif any(p.kind in ("point", "number") for p in answer.pieces) or "miss" not in answer.words():
        m.add("missing-part", "side", "side")
