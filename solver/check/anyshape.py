"""Marking an answer to a question about any registered shape, from its
:class:`~solver.core.crossings.Crossings` alone: the points (or t values) where the line meets
it, as a set in any order, under the line's and the ray's readings; "no intersection" for a ray
that meets nothing ahead; which point is met first (``first …``); and the part of the shape
each point is on (``side``, ``base``, ``top``, ``cap``) when the answer names it.

A cylinder or a triangle is marked so with no code of its own: what the line does there is the
engine's fact, decided once in the shape's module.
"""

from __future__ import annotations

import sympy as sp

from ..core.crossings import Crossing
from ..core.vector import Vec3
from ..parse.answer.pieces import Answer, Piece
from ..words import noun, wording
from . import kindhooks
from .marks import Context, Item, Marked, has_surface_test, items_of, on_surface, parallel
from .points import SHAPE, Target, mark_points
from .why import normal_way

LABELS = (None, "point", "entry", "exit", "first")


def target(ctx: Context) -> Target:
    """Any shape as the points marker reads it: its crossings; the test of a point on its
    surface, when it has one (:func:`~solver.check.marks.on_surface`); its sentences, its own
    where its registry line names them (``Kind.words``), else any shape's with its name in
    them; and what the answer is when the line meets it nowhere (the crossings' fate). Made
    once per exercise and number rule (``Context.kept``)."""
    return ctx.kept(("target", ctx.rules), lambda: _target(ctx))


def _target(ctx: Context) -> Target:
    shape, rules = ctx.shape, ctx.rules
    on = None
    if has_surface_test(shape):

        def on(piece: Piece, tight: bool = False) -> bool:
            return on_surface(piece, shape, rules, tight)

    words, roots = ctx.graph.words, ctx.graph.crossings.items
    values = {"shape": noun(shape.kind), "surface": shape}
    if roots:
        values["t_last"] = roots[-1].t  # where the line leaves it
    status = "contained" if ctx.graph.fate() == "lies-in" else "miss"
    apart, crossings = ctx.graph.own.apart, getattr(shape, "off_crossings", None)
    off = None
    if crossings is not None:  # the line's crossings of the faces' planes: the exercise's own
        kept: dict = {}

        def off(ray) -> tuple:
            if ray not in kept:
                kept[ray] = tuple(crossings(ray))
            return kept[ray]

    return Target(roots, shape.solid, on, words or SHAPE, values, status, apart, off)


def mark_any(answer: Answer, ctx: Context) -> list[Marked]:
    """The points of any shape; the part each is on, where the answer names it; then what is
    the kind's own (``Kind.own_marks``: the plane's side)."""
    tg = target(ctx)  # a point given as the first hit is one of the points too
    given = items_of(answer, ctx.ray, LABELS)
    marked = mark_points(answer, ctx, tg, given)
    own = ctx.graph.own.own_marks
    for m in marked:
        _parts(m, answer, given[0], tg, ctx)
        if own is not None:
            own(m, answer, ctx)
        else:
            kindhooks.side_said(m, answer, ctx)
        _normal_said(m, answer, ctx)
        for piece in (p for p in answer.pieces if _NAMES.get(p.label) in ("L", "R")):
            m.extra(piece)  # L or R where nothing reflects: a vector too many, not dropped
            what = _NAMES[piece.label]
            m.add("extra-root", "extra", "no-reflection", given=piece.text, what=what)
    return marked


#: the name of each vector an answer's label gives (L and R: a reflection's)
_NAMES = {"normal": "n", "light": "L", "reflected": "R"}


def _normal_said(m: Marked, answer: Answer, ctx: Context) -> None:
    """A normal the answer gives beside its points (``n = (1, 2, -1)``), on a shape with one
    normal (a plane, a triangle): not asked; right (weighing nothing) or wrong as
    :func:`~solver.check.why.normal_way` decides, the one rule the working's ``n = …`` line is
    marked by: a multiple of it, and on a shape with a front and a back the same way
    (``n = (-1, -2, 1)`` for x + 2y − z = 3 gives the wrong side)."""
    normal = getattr(ctx.graph.shape, "normal", None)
    if not isinstance(normal, Vec3):
        return
    for piece in (p for p in answer.pieces if p.kind == "point" and _NAMES.get(p.label) == "n"):
        along = 0 if piece.value.is_zero() else parallel(piece, normal, ctx.rules)
        way = normal_way(ctx.graph, along)
        if m.part("normal", normal, piece, "exact" if way == "right" else None, asked=False):
            continue
        plane = ctx.graph.plane
        if way == "reversed":
            variant = "normal-reversed" if plane is not None else "normal-reversed-corners"
            m.add("wrong-value", "normal", variant, given=piece.text, normal=normal, plane=plane)
            continue
        variant = "normal" if ctx.graph.sided else "normal-any"
        shape = noun(ctx.shape.kind)
        m.add("wrong-value", "normal", variant, given=piece.text, normal=normal, shape=shape)


def _parts(m: Marked, answer: Answer, items: list[Item], tg: Target, ctx: Context) -> None:
    """Each part the answer names, against the part of the crossing its point is (not asked:
    right, it weighs nothing; wrong, it counts against)."""
    named = [p for p in answer.pieces if p.kind == "word" and str(p.value).startswith("part-")]
    pairs = _paired(named, items, answer)
    for i, (word, item) in enumerate(pairs, 1):
        hit = _crossing(item, tg, m, ctx)
        if hit is None or not hit.part:
            continue
        name = "part" if len(pairs) == 1 else f"part {i}"
        expected = " and ".join(hit.part)
        said = str(word.value).removeprefix("part-")
        right = said in hit.part or (said == "cap" and bool({"base", "top"} & set(hit.part)))
        if not m.part(name, expected, word, "exact" if right else None, asked=False):
            parts = wording()["shape-parts"]
            m.add(
                "wrong-side",
                name,
                "part",
                point=hit.point,
                on=" and ".join(parts[p] for p in hit.part),
                named=parts[said],
                **tg.values,
            )


def _paired(named: list[Piece], items: list[Item], answer: Answer) -> list[tuple[Piece, Item]]:
    """Each part word with its point: the point after it when the answer names the part first
    (``the side at (…)``), else the point before it (``(…) on the side``)."""
    if not named or not items:
        return []
    order = sorted(named + [i.piece for i in items], key=lambda p: p.column)
    first_named = order[0].kind == "word"
    out = []
    for word in named:
        if first_named:
            after = [i for i in items if i.piece.column > word.column]
            item = min(after, key=lambda i: i.piece.column) if after else None
        else:
            before = [i for i in items if i.piece.column < word.column]
            item = max(before, key=lambda i: i.piece.column) if before else None
        if item is not None:
            out.append((word, item))
    return out


def _crossing(item: Item, tg: Target, m: Marked, ctx: Context) -> Crossing | None:
    """The crossing of this reading the item is (None when it is none of them)."""
    wanted = [p.expected for p in m.parts if p.name.startswith("point")]
    for c in tg.roots:
        if c.point in wanted and item.matches(c.t, c.point, ctx.rules):
            return c
    return None


def named_faces(m: Marked, answer: Answer, ctx: Context) -> None:
    """Each face an answer names beside a point (``(5, 4, 3) on x = 5``), against the faces of
    the crossing at that point, read from the crossings (not asked: right, it weighs nothing;
    wrong, it counts against). A face named by a word alone (the top z-plane) is its axis."""
    found = ctx.graph.crossings
    faces = [p for p in answer.pieces if p.kind == "face" and p.value.point is not None]
    if found is None or not faces:
        return
    for i, piece in enumerate(faces, 1):
        face = piece.value
        hit = next((c for c in found if _same_point(c.point, face.point)), None)
        parts = [f for f in (hit.part if hit is not None else ()) if hasattr(f, "axis")]
        if not parts:
            continue
        name = "face" if len(faces) == 1 else f"face {i}"
        right = any(
            f.name == face.axis and (face.at is None or sp.simplify(f.value - face.at) == 0)
            for f in parts
        )
        expected = " and ".join(f"{f.name} = {f.value}" for f in parts)
        if not m.part(name, expected, piece, "exact" if right else None, asked=False):
            m.add("wrong-side", name, "face", point=hit.point, on=expected, named=piece.text)


def _same_point(a, b) -> bool:
    return all(sp.simplify(x - y) == 0 for x, y in zip(a, b, strict=True))
