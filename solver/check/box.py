"""Marking an answer to a ray-and-box question (§1.2): entry and exit, a touch, or a miss."""

from __future__ import annotations

from decimal import Decimal

import sympy as sp

from ..core.exact import sign
from ..core.vector import AXES
from ..core.working import Eq, Sym
from .grammar import Answer, Piece
from .marks import (
    Context,
    Marked,
    approx,
    coordinate,
    dedupe,
    early,
    pieces_for,
    point_how,
    rounded,
    slack,
)

LABELS = (None, "point", "entry", "exit", "first")


def mark_box(answer: Answer, ctx: Context) -> list[Marked]:
    r = ctx.solution.result
    if r.status == "miss":
        return [_miss(answer, ctx, None)]
    entry, exit_ = r.entry, r.exit
    if sign(exit_.t) < 0:
        return [_events(answer, ctx, "line"), _miss(answer, ctx, "ray")]
    if sign(entry.t) < 0:
        return [_events(answer, ctx, "line"), _events(answer, ctx, "ray", ("exit",))]
    return [_events(answer, ctx, None)]


def face_crossing(piece: Piece, ctx: Context):
    """(face, point) when the piece is where the ray crosses the plane of a face, off the box."""
    ray, box = ctx.solution.problem["ray"], ctx.solution.problem["box"]
    for axis, value in box.faces():
        v = ray.direction[axis]
        if sign(v) == 0:
            continue
        point = ray.at((value - ray.origin[axis]) / v)
        if point_how(piece, point, ctx.rules) is not None and not box.contains(point):
            return Eq((Sym(AXES[axis]), value)), point
    return None


def on_surface(piece: Piece, ctx: Context) -> bool:
    box = ctx.solution.problem["box"]
    g = [approx(c) for c in piece.value]  # type: ignore[union-attr]
    u = [slack(w, ctx.rules) for w in piece.comps]
    lo, hi = [approx(c) for c in box.lo], [approx(c) for c in box.hi]
    tiny = Decimal("1e-40")
    inside = all(lo[i] - u[i] - tiny <= g[i] <= hi[i] + u[i] + tiny for i in range(3))
    touching = any(min(abs(g[i] - lo[i]), abs(g[i] - hi[i])) <= u[i] + tiny for i in range(3))
    return inside and touching


def _slots(points: list[Piece], names: tuple[str, ...]) -> dict[str, Piece]:
    """Labelled points to their slots, the rest in order (the first given is the entry)."""
    slots: dict[str, Piece] = {}
    for p in points:
        name = "entry" if p.label == "first" else p.label
        if name in names and name not in slots:
            slots[name] = p
    rest = [p for p in points if p not in slots.values()]
    for name in names:
        if name not in slots and rest:
            slots[name] = rest.pop(0)
    return slots


def _events(answer: Answer, ctx: Context, reading: str | None, names=("entry", "exit")) -> Marked:
    r, rules = ctx.solution.result, ctx.rules
    touch = r.status == "touch"
    events = {"entry": r.entry, "exit": r.exit}
    if touch:
        names, events = ("point",), {"point": r.entry}
    points = dedupe(pieces_for(answer, "point", LABELS))
    m = Marked(reading, [(n, events[n].point) for n in names])
    weight = sp.Integer(1) / len(names)
    if not points and "miss" in answer.words():
        m.part(names[0], events[names[0]].point, None, None, weight=sp.Integer(1))
        m.add("miss-claimed", names[0], "touch" if touch else "box", point=r.entry.point)
        return m
    slots = _slots(points, names)
    swapped = (
        not touch
        and len(names) == 2
        and all(n in slots for n in names)
        and point_how(slots["entry"], r.exit.point, rules) is not None
        and point_how(slots["exit"], r.entry.point, rules) is not None
    )
    for name in names:
        event, piece = events[name], slots.get(name)
        how = point_how(piece, event.point, rules) if piece else None
        if m.part(name, event.point, piece, how, weight=weight):
            continue
        if piece is None and touch:
            variant = "touch" if "touch" in answer.words() else "point"
            m.add("missing-part", name, variant, expected=event.point)
        elif piece is None:
            m.add("missing-root", name, name, point=event.point, t=event.t)
        elif swapped:
            if name == "entry":
                m.add("entry-exit-swapped", None, entry=r.entry.point, exit=r.exit.point)
        elif not touch and point_how(
            piece, events["exit" if name == "entry" else "entry"].point, rules
        ):
            variant = "one" if name == "entry" else "one-exit"
            m.add("entry-exit-swapped", name, variant, entry=r.entry.point, exit=r.exit.point)
        else:
            _wrong_point(m, piece, event, name, ctx)
    for extra in points:
        if extra not in slots.values():
            m.extra(extra, weight)
            crossing = face_crossing(extra, ctx)
            if crossing:
                m.add("extra-root", "extra", "box-plane", given=extra.text, face=crossing[0])
            else:
                m.add("extra-root", "extra", "box", given=extra.text)
    return m


def _wrong_point(m: Marked, piece: Piece, event, name: str, ctx: Context) -> None:
    ray = ctx.solution.problem["ray"]
    if early(m, piece, ray, [event.t], name, ctx.rules):
        return
    crossing = face_crossing(piece, ctx)
    if crossing:
        m.add("not-on-object", name, "box-plane", given=piece.text, face=crossing[0])
        return
    if not on_surface(piece, ctx):
        m.add("not-on-object", name, "box", given=piece.text)
    coordinate(m, piece, event.point, name, ctx.rules)
    rounded(m, piece, event.point, name, ctx.rules)


def _miss(answer: Answer, ctx: Context, reading: str | None) -> Marked:
    r = ctx.solution.result
    m = Marked(reading, [("status", "miss")])
    points = pieces_for(answer, "point", LABELS)
    said = "miss" in answer.words() and not points
    given = next((p for p in answer.pieces if p.kind == "word"), points[0] if points else None)
    m.part("status", "miss", given, "exact" if said else None)
    if said:
        return m
    if points:
        behind = r.status != "miss" and any(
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
