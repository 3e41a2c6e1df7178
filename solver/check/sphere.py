"""Marking an answer to a ray-and-sphere question (§1.3): the points, as a set, in any order.

The notes solve for every real t and then say which point the ray meets first, so two readings
are accepted where they differ: the line's points (every root) and the ray's (t ≥ 0).
"""

from __future__ import annotations

from decimal import Decimal

import sympy as sp

from ..core.exact import compare
from ..core.results import Hit
from .grammar import Answer, Piece
from .marks import (
    Context,
    Marked,
    approx,
    coordinate,
    dedupe,
    early,
    near_zero,
    number_how,
    pieces_for,
    point_how,
    rounded,
    slack,
)

LABELS = (None, "point", "entry", "exit")


def roots_of(ctx: Context) -> tuple[Hit, ...]:
    from ..core.shapes.sphere_working import solve_sphere

    s = ctx.solution
    if s.kind == "sphere":
        return s.result.roots
    return solve_sphere(s.problem["ray"], s.problem["sphere"]).result.roots


def mark_sphere(answer: Answer, ctx: Context) -> list[Marked]:
    roots = roots_of(ctx)
    ahead = tuple(h for h in roots if h.ahead)
    if len(ahead) == len(roots):
        return [_points(answer, ctx, None, roots)]
    return [_points(answer, ctx, "line", roots), _points(answer, ctx, "ray", ahead)]


def on_sphere(piece: Piece, ctx: Context) -> bool:
    sphere = ctx.solution.problem["sphere"]
    bound = Decimal(0)
    for w, g, c in zip(piece.comps, piece.value, sphere.centre, strict=True):  # type: ignore[arg-type]
        u = slack(w, ctx.rules)
        bound += (2 * abs(approx(g - c)) + u) * u
    return near_zero(piece, sphere.value_at, bound)


def _given(answer: Answer, ctx: Context) -> list[tuple[Piece, Hit | None]]:
    """The points given, or (when there are none) the t values given, as points P(t)."""
    ray = ctx.solution.problem["ray"]
    points = dedupe(pieces_for(answer, "point", LABELS))
    if points:
        return [(p, None) for p in points]
    numbers = dedupe(pieces_for(answer, "number", (None, "t")))
    return [(p, Hit(p.value, ray.at(p.value))) for p in numbers]  # type: ignore[arg-type]


def _matches(item: tuple[Piece, Hit | None], hit: Hit, ctx: Context) -> str | None:
    piece, as_t = item
    if as_t is not None:
        return number_how(piece, hit.t, ctx.rules)
    return point_how(piece, hit.point, ctx.rules)


def _points(answer: Answer, ctx: Context, reading: str | None, want: tuple[Hit, ...]) -> Marked:
    roots = roots_of(ctx)
    m = Marked(reading, [("points", [h.point for h in want])] if want else [("status", "miss")])
    given = _given(answer, ctx)
    _first(answer, ctx, m, roots)
    if not given and m.parts:
        m.expected = [e for e in m.expected if e[0] == "first"]
        return m  # only the first point was asked for
    if not want:
        return _none_expected(answer, ctx, m, given, roots)
    if not given and "miss" in answer.words():
        for i, hit in enumerate(want, 1):
            m.part(f"point {i}" if len(want) > 1 else "point", hit.point, None, None)
        ahead = [h for h in roots if h.ahead]  # the ray's points, whichever the reading
        variant, met = ("sphere", ahead) if ahead else ("line", list(want))
        m.add("miss-claimed", None, variant, points=tuple(h.point for h in met))
        return m
    weight = sp.Integer(1) / len(want)
    left = list(given)
    unmatched: list[tuple[int, Hit]] = []
    for i, hit in enumerate(want, 1):
        name = f"point {i}" if len(want) > 1 else "point"
        found = next((g for g in left if _matches(g, hit, ctx)), None)
        if found is not None:
            left.remove(found)
            m.part(name, hit.point, found[0], _matches(found, hit, ctx), weight=weight)
        else:
            unmatched.append((i, hit))
    for i, hit in unmatched:
        name = f"point {i}" if len(want) > 1 else "point"
        wrong = _nearest([g for g in left if not _behind(g, roots, want, ctx)], hit)
        if wrong is not None:
            left.remove(wrong)
            m.part(name, hit.point, wrong[0], None, weight=weight)
            _wrong_point(m, wrong, hit, name, ctx, roots)
        else:
            m.part(name, hit.point, None, None, weight=weight)
            if len(want) > 1:
                m.add("missing-root", name, "sphere", point=hit.point, t=hit.t)
            else:
                touch = len(roots) == 1 and "touch" in answer.words()
                m.add("missing-part", name, "touch" if touch else "point", expected=hit.point)
    m.parts.sort(key=lambda p: p.name)  # point 1, point 2 … in the order of t
    for extra in left:
        m.extra(extra[0], weight)
        behind = _behind(extra, roots, want, ctx)
        if behind is not None:
            start = ctx.solution.problem["ray"].origin
            m.add("behind-start", "extra", "sphere", given=behind.point, t=behind.t, start=start)
        else:
            m.add("extra-root", "extra", "sphere", given=extra[0].text, count=len(want))
    return m


def _nearest(left: list, hit: Hit):
    def distance(item) -> Decimal:
        piece, as_t = item
        point = as_t.point if as_t else piece.value
        return sum((abs(approx(a - b)) for a, b in zip(point, hit.point, strict=True)), Decimal(0))

    return min(left, key=distance) if left else None


def _behind(item, roots: tuple[Hit, ...], want: tuple[Hit, ...], ctx: Context) -> Hit | None:
    """The root behind the ray's start that the item is, when the reading leaves it out."""
    for hit in roots:
        if hit not in want and not hit.ahead and _matches(item, hit, ctx):
            return hit
    return None


def _wrong_point(m: Marked, item, hit: Hit, name: str, ctx: Context, roots) -> None:
    piece, as_t = item
    ray = ctx.solution.problem["ray"]
    if as_t is not None:
        if not rounded(m, piece, hit.t, name, ctx.rules):
            m.add("wrong-value", name, "t", given=piece.text, expected=hit.t)
        return
    if early(m, piece, ray, [h.t for h in roots], name, ctx.rules):
        return
    if not on_sphere(piece, ctx):
        m.add("not-on-object", name, "sphere", given=piece.text)
    coordinate(m, piece, hit.point, name, ctx.rules)
    rounded(m, piece, hit.point, name, ctx.rules)


def _none_expected(answer: Answer, ctx: Context, m: Marked, given, roots) -> Marked:
    """The ray (or the line) never meets the sphere: 'no intersection' is the answer."""
    said = "miss" in answer.words() and not given
    word = next((p for p in answer.pieces if p.kind == "word"), None)
    m.part("status", "miss", word or (given[0][0] if given else None), "exact" if said else None)
    if said:
        return m
    if not given:
        m.add("missing-part", "status", "miss")
        return m
    item = given[0]
    behind = next((h for h in roots if not h.ahead and _matches(item, h, ctx)), None)
    if behind is not None:
        start = ctx.solution.problem["ray"].origin
        m.add("behind-start", "status", "sphere", given=behind.point, t=behind.t, start=start)
        return m
    m.add("hit-claimed", "status", "sphere", given=item[0].text)
    if item[1] is None and not on_sphere(item[0], ctx):
        m.add("not-on-object", "status", "sphere", given=item[0].text)
    return m


def _first(answer: Answer, ctx: Context, m: Marked, roots: tuple[Hit, ...]) -> None:
    """A point labelled 'first' is marked against where the ray meets the sphere first."""
    piece = next((p for p in answer.pieces if p.kind == "point" and p.label == "first"), None)
    if piece is None:
        return
    first = next((h for h in roots if h.ahead), None)
    target = first.point if first else "none"
    how = point_how(piece, first.point, ctx.rules) if first else None
    m.expected.append(("first", target))
    if m.part("first", target, piece, how, weight=sp.Rational(1, 2)):
        return
    diagnose_first(m, piece, first, roots, "first", ctx)


def diagnose_first(m: Marked, piece: Piece, first: Hit | None, roots, name: str, ctx: Context):
    """Why a point given as the first hit is not it: the far root, behind the start, off …"""
    ray = ctx.solution.problem["ray"]
    start = ray.origin
    for hit in roots:
        if hit is first or not point_how(piece, hit.point, ctx.rules):
            continue
        if not hit.ahead:
            m.add("behind-start", name, "first", given=hit.point, t=hit.t, start=start)
        elif first is not None:
            _far_root(m, name, start, first, hit)
        return
    if first is None:
        m.add("hit-claimed", name, "sphere", given=piece.text)
        return
    found = early(m, piece, ray, [h.t for h in roots], name, ctx.rules)
    if found is not None:
        if compare(found[1], first.t) != 0:
            _far_root(m, name, start, first, next(h for h in roots if compare(h.t, found[1]) == 0))
        return
    if not on_sphere(piece, ctx):
        m.add("not-on-object", name, "sphere", given=piece.text)
    coordinate(m, piece, first.point, name, ctx.rules)
    rounded(m, piece, first.point, name, ctx.rules)


def _far_root(m: Marked, name: str, start, first: Hit, given: Hit) -> None:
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
