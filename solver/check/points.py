"""Marking the points where a ray meets a shape, as a set, in any order, from its
:class:`~solver.core.crossings.Crossings` (:func:`solver.check.anyshape.target` says what of the
shape the marker reads: its crossings, its test of a point on it, its words).

The notes solve for every real t and then say which point the ray meets first, so two readings
are accepted where they differ: the line's points (every crossing) and the ray's (t ≥ 0). Which
crossings are behind the start, and whether the line crosses or only touches, are the engine's
facts (each crossing's ``where`` and ``event``), never decided here.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import field, replace
from typing import Any

from ..core.crossings import Crossing, Event
from ..core.exact import compare
from ..parse.answer.pieces import Answer, Piece
from ..record import frozen
from .diagnose import (
    at_another_t,
    coordinate,
    early,
    nearly,
    point_from_t,
    rounded,
    wrong_point,
    wrong_t,
)
from .labels import SET, behind, repeats
from .marks import Context, Item, Marked, number_how, point_how
from .why import not_first, on_ray

#: the sentences' variants of any shape ({shape} in them); a kind may have its own
#: (``Kind.words`` in the registry)
SHAPE = {"object": "shape", "line": "shape-line", "first": "shape-first"}

#: the words an answer says the line meets the shape nowhere with
STATUS = ("miss", "contained")


@frozen
class Target:
    """What the points marker needs of the shape: every crossing of the line (in order of t),
    whether the line may only touch it (a solid), the test of a point on it to the digits
    written (None where the checker has none: then a point is only tested against the ray),
    and the variants and values of its sentences."""

    roots: tuple[Crossing, ...]
    solid: bool
    on: Callable[..., bool] | None
    names: Mapping[str, str] = field(default_factory=lambda: SHAPE)
    values: Mapping[str, Any] = field(default_factory=dict)
    status: str = "miss"  # the answer when the line meets it nowhere: 'contained' in it
    apart: Any = None  # how the kind tells its points apart (the box: entry, exit), else a set
    off: Callable[..., tuple] | None = None  # the line's crossings of its faces' planes, off it

    def off_face(self, piece: Piece, ctx: Context):
        """The face whose plane the point is where the line crosses, outside the shape."""
        for face, point in self.off(ctx.ray) if self.off is not None else ():
            if point_how(piece, point, ctx.rules) is not None:
                return face
        return None

    def add(self, m: Marked, code: str, part: str | None, which: str = "object", **values):
        """A diagnosis in this shape's words (``which`` of its variants)."""
        m.add(code, part, self.names[which], **values, **self.values)

    def wrong_point(self, m: Marked, piece: Piece, target, part: str, ctx: Context) -> None:
        """Off the shape, or on it but off the ray; then the wrong coordinates, then rounding."""
        if self.on is not None:
            wrong_point(m, piece, target, part, ctx, self.on, self.names["object"], **self.values)
        elif not nearly(m, piece, target, part, ctx.rules):
            if not on_ray(piece, ctx):
                self.add(m, "not-on-ray", part, given=piece.text, start=ctx.ray.origin)
            else:
                at_another_t(m, piece, target, part, ctx)
            coordinate(m, piece, target, part, ctx.rules)


def touches(crossings) -> bool:
    """Whether the line only touches the shape: every crossing the engine found is a touch."""
    items = list(crossings)
    return bool(items) and all(getattr(c, "event", None) is Event.TOUCH for c in items)


def mark_points(answer: Answer, ctx: Context, tg: Target, given) -> list[Marked]:
    """One reading when every crossing is ahead of the start, else the line's and the ray's."""
    ahead = tuple(h for h in tg.roots if h.ahead)
    if len(ahead) == len(tg.roots):
        return [points(answer, ctx, None, tg.roots, given, tg)]
    return [
        points(answer, ctx, "line", tg.roots, given, tg),
        points(answer, ctx, "ray", ahead, given, tg),
    ]


def points(
    answer: Answer, ctx: Context, reading: str | None, want: tuple, given, tg: Target
) -> Marked:
    """One reading's marks: the points ``want`` (the line's, or the ray's), in any order (or
    told apart, as the kind tells them: ``Target.apart``)."""
    roots, (items, ts), words = tg.roots, given, answer.words()
    if not want:
        shown = [("status", tg.status)]
    elif tg.apart:  # each part by its name (entry, exit), whichever item is given for it
        shown = [(n, h.point) for n, h in tg.apart.pair([], want, roots, ctx)[0]]
    else:
        shown = [("points", [h.point for h in want])]
    m = Marked(reading, shown)
    if tg.apart is None:
        _first(answer, ctx, m, tg)
    if not want:
        return _none_expected(answer, ctx, m, items, tg)
    tangent = tg.solid and touches(roots)
    pairing = tg.apart or SET
    names, slots, left = pairing.pair(items, want, roots, ctx)
    if not items and words == ["meet"] and not any(h.ahead for h in roots):
        for name, hit in names:  # 'the ray does meet it', where it meets it only behind
            m.part(name, hit.point, None, None)
        m.add("missing-part", None, "miss")
        return m
    if not items and "miss" in words:
        for name, hit in names:
            m.part(name, hit.point, None, None)
        tg.add(m, "miss-claimed", names[0][0] if len(names) == 1 else None, **met_at(tg, want))
        return m
    claimed_touch = tg.solid and bool(roots) and not tangent and "touch" in words
    found = [(n, slots[n], h) for n, h in names if n in slots]
    found = [(n, g, h) for n, g, h in found if g.matches(h.t, h.point, ctx.rules)]
    mislabelled = [(n, g, h) for n, g, h in found if not pairing.fits(g, n, h, names)]
    wrong_label = {n for n, _, _ in mislabelled} if pairing.asks_labels else set()
    right = {n for n, _, _ in found if n not in wrong_label}
    matched = [h for n, h in names if n in right]
    unmatched = [(n, h) for n, h in names if n not in right]
    said_behind_only = False
    for name, hit in names:
        item = slots.get(name)
        how = item.matches(hit.t, hit.point, ctx.rules) if item is not None else None
        said = len(m.remarks)
        if name in wrong_label:  # the point, under the other part's label: the part is wrong
            m.part(name, hit.point, item.piece, None)
        elif m.part(name, hit.point, item.piece if item else None, how):
            if item.as_t is not None and len(m.remarks) > said:  # a t accepted as t, to its digits
                m.remarks[-1] = replace(
                    m.remarks[-1], values={"given": item.piece.text, "exact": hit.t}
                )
        elif item is not None:
            if pairing.misplaced(m, name, item, names, slots, ctx):
                continue
            t_piece = _paired_t(item, items, ts)
            if item.as_t is not None or not point_from_t(m, ctx, name, item.piece, t_piece, hit.t):
                _wrong_point(m, item, hit, name, ctx, tg)
        elif not said_behind_only and _behind_only(m, matched, unmatched, ctx, tg):
            said_behind_only = True
        elif said_behind_only or claimed_touch or _given_elsewhere(hit, slots, ctx):
            pass
        elif len(names) > 1:
            if tg.apart is not None:  # said by the part's own name: entry, exit
                m.add("missing-root", name, name, point=hit.point, t=hit.t)
            else:
                tg.add(m, "missing-root", name, point=hit.point, t=hit.t, count=len(want))
        else:
            touch = tangent and "touch" in words
            m.add("missing-part", name, "touch" if touch else "point", expected=hit.point)
    m.parts.sort(key=lambda p: p.name)  # point 1, point 2 … in the order of t
    if mislabelled:
        pairing.labelled(m, mislabelled, ctx)
    right_points = [g for _, g, _ in found]  # right as points (under a wrong label too)
    slotted = [(slots[n], h) for n, h in names if n in slots and slots[n].piece.at is not None]
    given_with = {g.piece.at.column: (h, g in right_points) for g, h in slotted}
    t_values(m, ts, [h for _, h in names], ctx, tg, items, given_with)
    left = [g for g in left if not repeats(g, slots)]  # a point again, another label: one point
    for extra in left:
        m.extra(extra.piece)
        back = behind(extra, roots, want, ctx)
        off = tg.off_face(extra.piece, ctx) if extra.as_t is None else None
        if back is not None:
            start = ctx.solution.problem["ray"].origin
            at = dict(given=back.point, t=back.t, start=start)
            tg.add(m, "behind-start", "extra", "behind" if "behind" in tg.names else "object", **at)
        elif tangent:
            at = dict(point=roots[0].point, t=roots[0].t, given=extra.piece.text)
            tg.add(m, "cross-claimed", "extra", **at)
        elif off is not None:
            tg.add(m, "extra-root", "extra", "off", given=extra.piece.text, face=off)
        else:
            variant = "t" if extra.as_t is not None and "t" in tg.names else "object"
            values = dict(given=extra.piece.text, count=len(want), point=want[0].point)
            tg.add(m, "extra-root", "extra", variant, t=want[0].t, **values)
    ends = dict(entry=roots[0].point, exit=roots[-1].point)
    if claimed_touch:
        claim_wrong(m, answer, tg, "touch-claimed", points=tuple(h.point for h in roots), **ends)
    elif tangent and "cross" in words and not left:
        claim_wrong(m, answer, tg, "cross-claimed", point=roots[0].point, t=roots[0].t, given=None)
    if "miss" in words:  # '(…), (…), no intersection': the points say it does meet it
        claim_wrong(m, answer, tg, "miss-claimed", **met_at(tg, want))
    return m


def met_at(tg: Target, want: tuple) -> dict:
    """``miss-claimed``'s variant and values: where the ray meets it ahead, else the line behind."""
    ahead = [h for h in tg.roots if h.ahead]  # the ray's points, whichever the reading
    which, met = ("object", ahead) if ahead else ("line", list(want))
    if tg.solid and touches(tg.roots) and "touch" in tg.names:
        which = "touch"
    elif ahead and ahead[0].event is Event.LEAVE and "inside" in tg.names:
        which = "inside"  # the ray starts inside: it only leaves (the engine's event)
    points = tuple(h.point for h in met)
    return dict(which=which, points=points, point=met[0].point, t=met[0].t)


def _given_elsewhere(hit: Crossing, slots: dict, ctx: Context) -> bool:
    """Whether the answer gives this crossing's point for another part (its sentence says
    which part the point is): then it is not said to be missing."""
    return any(g.matches(hit.t, hit.point, ctx.rules) for g in slots.values())


def _paired_t(item: Item, items: list[Item], ts: list[Piece]) -> Piece | None:
    """The t value given with the point (``P(2) = (…)``, ``(…) at t = 2``), else the one given
    in the same place as the point, among those given with none (when as many as points)."""
    if item.piece.at is not None:
        return item.piece.at
    taken = {i.piece.at.column for i in items if i.piece.at is not None}
    free = [i for i in items if i.piece.at is None]
    ts = [t for t in ts if t.column not in taken]
    if len(ts) != len(free) or item not in free:
        return None
    return ts[free.index(item)]


def t_values(
    m: Marked, ts: list[Piece], roots, ctx: Context, tg=None, items=(), given_with=None
) -> None:
    """t values given beside the points: marked, but not asked unless the question asks for t
    (a right one then weighs nothing); one t too many where the shape's words say so. A
    question that asks for t and an answer of t values alone: each is t too. A t given with a
    point (``given_with``: its column → the crossing the point is given for, and whether the
    point is right) is a claim that the point is P(t): with a right point it is marked against
    that point's t (``wrong-value.at-point``), and a wrong one is told that crossing's t."""
    if not ts and ctx.asks("t") and items and all(i.as_t is not None for i in items):
        ts = [i.piece for i in items]
    asked = ctx.asks("t")
    if tg is not None and "t" in tg.names:  # more t values than crossings: one too many
        for piece in ts[len(roots) :]:
            m.extra(piece)
            tg.add(m, "extra-root", "extra", "t", given=piece.text, t=roots[0].t)
        ts = ts[: len(roots)]
    for i, piece in enumerate(ts):
        name = "t" if len(ts) == 1 else f"t {i + 1}"
        hit, right_point = (given_with or {}).get(piece.column, (None, False))
        if right_point:
            right = m.part(name, hit.t, piece, number_how(piece, hit.t, ctx.rules), asked=asked)
            if not right and not rounded(m, piece, hit.t, name, ctx.rules):
                where = "at-point" if hit.ahead else "at-point-behind"
                m.add("wrong-value", name, where, given=piece.text, point=hit.point, t=hit.t)
            continue
        found = next((h for h in roots if number_how(piece, h.t, ctx.rules)), None)
        expected = found.t if found else (hit or roots[min(i, len(roots) - 1)]).t
        how = number_how(piece, found.t, ctx.rules) if found else None
        if not m.part(name, expected, piece, how, asked=asked) and not rounded(
            m, piece, expected, name, ctx.rules
        ):
            wrong_t(m, name, piece, expected, ctx.rules)
    if asked and not ts:
        for i, hit in enumerate(roots):
            name = "t" if len(roots) == 1 else f"t {i + 1}"
            m.part(name, hit.t, None, None)
            m.add("missing-part", name, "t", expected=hit.t)


def _behind_only(m: Marked, matched: list[Crossing], unmatched, ctx: Context, tg: Target) -> bool:
    """Only roots behind the ray's start are given, where the ray meets the shape ahead."""
    ahead = [h for _, h in unmatched if h.ahead]
    if m.reading != "line" or not matched or any(h.ahead for h in matched) or not ahead:
        return False
    behind, start = matched[0], ctx.ray.origin
    at = dict(given=behind.point, t=behind.t, point=ahead[0].point, t_ahead=ahead[0].t)
    tg.add(m, "behind-only", None, start=start, **at)
    return True


def claim_wrong(
    m: Marked, answer: Answer, tg: Target, code: str, which: str = "object", **values
) -> None:
    """A wrong claim about how the ray meets the shape (touches, crosses, misses): a wrong part."""
    claims = ("touch", "cross", "miss")
    word = next((p for p in answer.pieces if p.kind == "word" and p.value in claims), None)
    if word is not None:
        m.extra(word, "claim")
    tg.add(m, code, "claim", which, **values)


def _wrong_point(m: Marked, item: Item, hit: Crossing, name: str, ctx: Context, tg: Target):
    piece = item.piece
    if item.as_t is not None:
        if not rounded(m, piece, hit.t, name, ctx.rules):
            wrong_t(m, name, piece, hit.t, ctx.rules)
        return
    if early(m, piece, ctx.ray, [h.t for h in tg.roots], name, ctx.rules):
        return
    off = tg.off_face(piece, ctx)
    if off is not None:  # on the plane of a face, outside the shape
        tg.add(m, "not-on-object", name, "off", given=piece.text, face=off)
        return
    tg.wrong_point(m, piece, hit.point, name, ctx)


def _none_expected(answer: Answer, ctx: Context, m: Marked, items: list[Item], tg: Target):
    """The ray (or the line) never meets the shape: 'no intersection' is the answer, or, for a
    line that lies in it (``lies-in``, the crossings' fact), 'contained'."""
    roots, want = tg.roots, tg.status
    said = next((p for p in answer.pieces if p.kind == "word" and p.value in STATUS), None)
    # the line's points behind the start beside 'no intersection': the ray misses it too
    back = all(
        any(not h.ahead and i.matches(h.t, h.point, ctx.rules) for h in roots) for i in items
    )
    right = said is not None and said.value == want and back
    word = next((p for p in answer.pieces if p.kind == "word"), None)
    m.part("status", want, said or (items[0].piece if items else word), "exact" if right else None)
    if right:
        return m
    if not items:
        if said is not None and want == "contained":
            m.add("miss-claimed", "status", "contained")
        else:
            m.add("missing-part", "status", want)
        return m
    item = items[0]
    behind = next((h for h in roots if not h.ahead and item.matches(h.t, h.point, ctx.rules)), None)
    if behind is not None:
        start = ctx.solution.problem["ray"].origin
        tg.add(m, "behind-start", "status", given=behind.point, t=behind.t, start=start)
        return m
    if want == "contained":
        m.add("wrong-value", "status", "contained")
        return m
    tg.add(m, "hit-claimed", "status", given=item.piece.text)
    if item.as_t is None and tg.on is not None and not tg.on(item.piece):
        tg.add(m, "not-on-object", "status", given=item.piece.text)
    return m


def _first(answer: Answer, ctx: Context, m: Marked, tg: Target) -> None:
    """A point labelled 'first' is marked against where the ray meets the shape first (a solid:
    a surface that a line meets at one point at most has that point only, and 'first' says
    nothing more than the point)."""
    piece = next((p for p in answer.pieces if p.kind == "point" and p.label == "first"), None)
    first = next((h for h in tg.roots if h.ahead), None)
    if not tg.solid or (piece is None and (first is None or not ctx.asks("first"))):
        return  # asked by the question and not given: missing (an unlabelled list has no order)
    target = first.point if first else "none"
    if first is not None:  # no first hit: the status says so once
        m.expected.append(("first", target))
    how = point_how(piece, first.point, ctx.rules) if first else None
    if m.part("first", target, piece, how, asked=ctx.asks("first")):
        return
    if piece is None:
        return m.add("missing-part", "first", "first", expected=target)
    diagnose_first(m, piece, first, tg, "first", ctx)


def diagnose_first(m: Marked, piece: Piece, first, tg: Target, name: str, ctx: Context) -> None:
    """Why a point given as the first hit is not it: the far root, behind the start, off …"""
    roots, ray = tg.roots, ctx.solution.problem["ray"]
    start, at = ray.origin, first.point if first is not None else None
    why = not_first(roots, at, lambda p: point_how(piece, p, ctx.rules) is not None)
    if why is not None:
        which, hit = why
        if hit is not None and not hit.ahead:
            tg.add(m, "behind-start", name, "first", given=hit.point, t=hit.t, start=start)
        elif which == "far":
            _far_root(m, name, start, first, hit)
        else:
            tg.add(m, "hit-claimed", name, given=piece.text)
        return
    found = early(m, piece, ray, [h.t for h in roots], name, ctx.rules)
    if found is not None:
        if compare(found[1], first.t) != 0:
            _far_root(m, name, start, first, next(h for h in roots if compare(h.t, found[1]) == 0))
        return
    tg.wrong_point(m, piece, first.point, name, ctx)


def _far_root(m: Marked, name: str, start, first: Crossing, given: Crossing) -> None:
    """The point given is the line's other root, not the one the ray meets first."""
    m.add(
        "far-root",
        name,
        start=start,
        first=first.point,
        t_first=first.t,
        given=given.point,
        t_given=given.t,
    )


__all__ = ["Target", "diagnose_first", "mark_points", "t_values", "touches"]
