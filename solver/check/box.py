"""Marking an answer to a ray-and-box question (§1.2): entry and exit, a touch, or a miss.

Points are given labelled (``enters … leaves …``) or in that order; t values alone are read as
the points P(t), the smaller the entry. Whether the ray crosses the box or only touches it, and
which crossings are behind its start, are the engine's facts (the crossings, and each
event's ``ahead``), never decided here.
"""

from __future__ import annotations

from ..core.shapes.box import faces_math
from ..parse.answer.pieces import Answer, Piece
from . import marks
from .diagnose import early, wrong_point
from .follow import point_from_t
from .marks import (
    Context,
    Item,
    Marked,
    items_of,
    pieces_for,
    point_how,
)
from .points import claim_word, t_values, touches

LABELS = (None, "point", "entry", "exit", "first")


class _Events:
    """Where the line enters and leaves the box (``entry``, ``exit``: the first and the last of
    its crossings, as the solution graph holds them, one point when it only touches), and the
    crossings themselves."""

    def __init__(self, ctx: Context) -> None:
        self.crossings = ctx.graph.crossings
        items = self.crossings.items
        self.entry, self.exit = (items[0], items[-1]) if items else (None, None)


def mark_box(answer: Answer, ctx: Context) -> list[Marked]:
    r = _Events(ctx)
    if r.entry is None:
        return [_miss(answer, ctx, None)]
    entry, exit_ = r.entry, r.exit
    if not exit_.ahead:
        return [_events(answer, ctx, "line"), _miss(answer, ctx, "ray")]
    if not entry.ahead:
        return [_events(answer, ctx, "line"), _events(answer, ctx, "ray", ("exit",))]
    return [_events(answer, ctx, None)]


def face_crossing(piece: Piece, ctx: Context):
    """(face, point) when the piece is where the ray crosses the plane of a face, off the box."""
    for face, point in ctx.shape.off_crossings(ctx.ray):
        if point_how(piece, point, ctx.rules) is not None:
            return faces_math((face,))[0], point
    return None


def on_surface(piece: Piece, ctx: Context, tight: bool = False) -> bool:
    return marks.on_surface(piece, ctx.shape, ctx.rules, tight)


def _slots(items: list[Item], names: tuple[str, ...]) -> dict[str, Item]:
    """Labelled items to their slots, the rest in order (the first given is the entry)."""
    slots: dict[str, Item] = {}
    for item in items:
        name = "entry" if item.label == "first" else item.label
        if name in names and name not in slots:
            slots[name] = item
    rest = [item for item in items if item not in slots.values()]
    for name in names:
        if name not in slots and rest:
            slots[name] = rest.pop(0)
    return slots


def _events(answer: Answer, ctx: Context, reading: str | None, names=("entry", "exit")) -> Marked:
    r, rules = _Events(ctx), ctx.rules
    touch = touches(r.crossings)  # the engine's fact: the line only touches the box
    events = {"entry": r.entry, "exit": r.exit}
    if touch:
        names, events = ("point",), {"point": r.entry}
    items, ts = items_of(answer, ctx.ray, LABELS)
    m = Marked(reading, [(n, events[n].point) for n in names])
    words = answer.words()
    if not items and "miss" in words:
        m.part(names[0], events[names[0]].point, None, None)
        m.add("miss-claimed", names[0], "touch" if touch else "box", point=r.entry.point)
        return m
    slots = _slots(items, names)
    other = {"entry": "exit", "exit": "entry"}
    swapped = (
        not touch
        and len(names) == 2
        and all(n in slots for n in names)
        and slots["entry"].matches(r.exit.t, r.exit.point, rules) is not None
        and slots["exit"].matches(r.entry.t, r.entry.point, rules) is not None
    )
    claimed_touch = not touch and "touch" in words
    for i, name in enumerate(names):
        event, item = events[name], slots.get(name)
        how = item.matches(event.t, event.point, rules) if item else None
        if m.part(name, event.point, item.piece if item else None, how):
            continue
        if item is None and touch:
            variant = "touch" if "touch" in words else "point"
            m.add("missing-part", name, variant, expected=event.point)
        elif item is None:
            if _behind_only(m, slots, names, events, ctx):
                continue
            if not claimed_touch:
                m.add("missing-root", name, name, point=event.point, t=event.t)
        elif swapped:
            if name == "entry":
                m.add("entry-exit-swapped", None, entry=r.entry.point, exit=r.exit.point)
        elif (
            not touch
            and name in other
            and item.matches(events[other[name]].t, events[other[name]].point, rules)
        ):
            variant = "one" if name == "entry" else "one-exit"
            m.add("entry-exit-swapped", name, variant, entry=r.entry.point, exit=r.exit.point)
        elif item.as_t is None and not point_from_t(
            m, ctx, name, item.piece, ts[i] if len(ts) == len(names) else None, event.t
        ):
            _wrong_point(m, item.piece, event, name, ctx)
        elif item.as_t is not None:
            m.add("wrong-value", name, "t", given=item.piece.text, expected=event.t)
    t_values(m, ts, [events[n] for n in names], ctx)
    for extra in items:
        if extra not in slots.values():
            m.extra(extra.piece)
            crossing = face_crossing(extra.piece, ctx) if extra.as_t is None else None
            if touch:
                m.add("cross-claimed", "extra", "box", point=r.entry.point, given=extra.piece.text)
            elif crossing:
                m.add("extra-root", "extra", "box-plane", given=extra.piece.text, face=crossing[0])
            else:
                m.add("extra-root", "extra", "box", given=extra.piece.text)
    if claimed_touch:
        claim_word(m, answer, "touch-claimed", "box", entry=r.entry.point, exit=r.exit.point)
    elif touch and "cross" in words and len(slots) == len(items):
        claim_word(m, answer, "cross-claimed", "box", point=r.entry.point, given=None)
    return m


def _behind_only(m: Marked, slots, names, events, ctx: Context) -> bool:
    """Only the crossing behind the ray's start is given, where the ray meets the box ahead."""
    given = [n for n in names if n in slots and m.get(n) is not None and m.get(n).correct]
    if not given or any(events[n].ahead for n in given):
        return False
    ahead = [events[n] for n in names if events[n].ahead]
    if not ahead:
        return False
    behind = events[given[0]]
    m.add(
        "behind-only",
        None,
        "box",
        given=behind.point,
        t=behind.t,
        start=ctx.ray.origin,
        point=ahead[0].point,
        t_ahead=ahead[0].t,
    )
    return True


def _wrong_point(m: Marked, piece: Piece, event, name: str, ctx: Context) -> None:
    ray = ctx.solution.problem["ray"]
    if early(m, piece, ray, [event.t], name, ctx.rules):
        return
    crossing = face_crossing(piece, ctx)
    if crossing:
        m.add("not-on-object", name, "box-plane", given=piece.text, face=crossing[0])
        return

    def on(p: Piece, tight: bool = False) -> bool:
        return on_surface(p, ctx, tight)

    wrong_point(m, piece, event.point, name, ctx, on, "box")


def _miss(answer: Answer, ctx: Context, reading: str | None) -> Marked:
    r = _Events(ctx)
    m = Marked(reading, [("status", "miss")])
    points = pieces_for(answer, "point", LABELS)
    said = "miss" in answer.words() and not points
    given = next((p for p in answer.pieces if p.kind == "word"), points[0] if points else None)
    m.part("status", "miss", given, "exact" if said else None)
    if said:
        return m
    if points:
        behind = r.entry is not None and any(
            point_how(points[0], e.point, ctx.rules) for e in (r.entry, r.exit)
        )
        if behind:
            m.add(
                "behind-start",
                "status",
                "box",
                given=points[0].text,
                t=r.exit.t,
                start=ctx.solution.problem["ray"].origin,
            )
        else:
            m.add("hit-claimed", "status", "box", given=points[0].text)
            if not on_surface(points[0], ctx):
                m.add("not-on-object", "status", "box", given=points[0].text)
    else:
        m.add("missing-part", "status", "miss")
    return m
