"""Marking an answer to a ray-and-sphere question (§1.3): the points, as a set, in any order.

The notes solve for every real t and then say which point the ray meets first, so two readings
are accepted where they differ: the line's points (every root) and the ray's (t ≥ 0). Which
roots are behind the start, and whether the ray crosses or only touches, are the engine's facts.
"""

from __future__ import annotations

from decimal import Decimal

import sympy as sp

from ..core.crossings import Event
from ..core.exact import compare
from ..core.results import Hit
from .diagnose import coordinate, wrong_point
from .follow import point_from_t
from .items import Item, items_of
from .marks import Context, Marked, approx, near_zero, number_how, point_how, slack, value_of
from .nearly import early, rounded
from .pieces import Answer, Piece

LABELS = (None, "point", "entry", "exit")


#: the roots of each mirror sphere's line, found once per solution (the solution kept alive,
#: so its id is never reused while it is here)
_ROOTS: dict[int, tuple[object, tuple[Hit, ...]]] = {}


def roots_of(ctx: Context) -> tuple[Hit, ...]:
    """Every root of the line and the sphere: the sphere's own result, or (off a mirror sphere,
    whose result keeps only the hit) the sphere solved once for that solution."""
    from ..core.shapes.sphere_working import solve_sphere

    s = ctx.solution
    if s.kind == "sphere":
        return s.result.roots
    found = _ROOTS.get(id(s))
    if found is not None and found[0] is s:
        return found[1]
    roots = solve_sphere(s.problem["ray"], s.problem["sphere"]).result.roots
    if len(_ROOTS) >= 256:
        _ROOTS.clear()
    _ROOTS[id(s)] = (s, roots)
    return roots


def mark_sphere(answer: Answer, ctx: Context) -> list[Marked]:
    roots = roots_of(ctx)
    ahead = tuple(h for h in roots if h.ahead)
    given = items_of(answer, ctx.ray, LABELS)  # read once, for either reading
    if len(ahead) == len(roots):
        return [_points(answer, ctx, None, roots, given)]
    return [_points(answer, ctx, "line", roots, given), _points(answer, ctx, "ray", ahead, given)]


def on_sphere(piece: Piece, ctx: Context, tight: bool = False) -> bool:
    sphere = ctx.solution.problem["sphere"]
    bound = Decimal(0)
    for w, c in zip(piece.comps, sphere.centre, strict=True):
        u = slack(w, ctx.rules, tight)
        bound += (2 * abs(value_of(w) - approx(c)) + u) * u
    return near_zero(piece, sphere.value_at, bound)


def _on(ctx: Context):
    """``on_sphere`` for this problem, as :func:`~solver.check.diagnose.wrong_point` takes it."""

    def on(piece: Piece, tight: bool = False) -> bool:
        return on_sphere(piece, ctx, tight)

    return on


def touches(crossings) -> bool:
    """Whether the line only touches the shape: every crossing the engine found is a touch."""
    items = list(crossings)
    return bool(items) and all(getattr(c, "event", None) is Event.TOUCH for c in items)


def _name(i: int, count: int) -> str:
    return f"point {i}" if count > 1 else "point"


def _points(
    answer: Answer, ctx: Context, reading: str | None, want: tuple[Hit, ...], given
) -> Marked:
    roots = roots_of(ctx)
    m = Marked(reading, [("points", [h.point for h in want])] if want else [("status", "miss")])
    items, ts = given
    words = answer.words()
    _first(answer, ctx, m, roots)
    if not items and m.parts:
        m.expected = [e for e in m.expected if e[0] == "first"]
        m.replace_part("first", asked=True)  # only the first point was asked for
        return m
    if not want:
        return _none_expected(answer, ctx, m, items, roots)
    if not items and "miss" in words:
        for i, hit in enumerate(want, 1):
            m.part(_name(i, len(want)), hit.point, None, None)
        ahead = [h for h in roots if h.ahead]  # the ray's points, whichever the reading
        variant, met = ("sphere", ahead) if ahead else ("line", list(want))
        m.add("miss-claimed", None, variant, points=tuple(h.point for h in met))
        return m
    tangent = touches(roots)
    claimed_touch = bool(roots) and not tangent and "touch" in words
    left = list(items)
    unmatched: list[tuple[int, Hit]] = []
    matched: list[Hit] = []
    for i, hit in enumerate(want, 1):
        found = next((g for g in left if g.matches(hit.t, hit.point, ctx.rules)), None)
        if found is not None:
            left.remove(found)
            matched.append(hit)
            m.part(
                _name(i, len(want)),
                hit.point,
                found.piece,
                found.matches(hit.t, hit.point, ctx.rules),
            )
        else:
            unmatched.append((i, hit))
    said_behind_only = False
    for i, hit in unmatched:
        name = _name(i, len(want))
        wrong = _nearest([g for g in left if not _behind(g, roots, want, ctx)], hit)
        if wrong is not None:
            left.remove(wrong)
            m.part(name, hit.point, wrong.piece, None)
            t_piece = _paired_t(wrong, items, ts)
            if wrong.as_t is not None or not point_from_t(
                m, ctx, name, wrong.piece, t_piece, hit.t
            ):
                _wrong_point(m, wrong, hit, name, ctx, roots)
            continue
        m.part(name, hit.point, None, None)
        if not said_behind_only and _behind_only(m, matched, unmatched, ctx):
            said_behind_only = True
        elif said_behind_only or claimed_touch:
            pass
        elif len(want) > 1:
            m.add("missing-root", name, "sphere", point=hit.point, t=hit.t)
        else:
            touch = tangent and "touch" in words
            m.add("missing-part", name, "touch" if touch else "point", expected=hit.point)
    m.parts.sort(key=lambda p: p.name)  # point 1, point 2 … in the order of t
    _t_values(m, ts, roots, ctx)
    for extra in left:
        m.extra(extra.piece)
        behind = _behind(extra, roots, want, ctx)
        if behind is not None:
            start = ctx.solution.problem["ray"].origin
            m.add("behind-start", "extra", "sphere", given=behind.point, t=behind.t, start=start)
        elif tangent:
            m.add("cross-claimed", "extra", "sphere", point=roots[0].point, t=roots[0].t)
        else:
            m.add("extra-root", "extra", "sphere", given=extra.piece.text, count=len(want))
    if claimed_touch:
        _claim(m, answer, "touch-claimed", points=tuple(h.point for h in roots))
    elif tangent and "cross" in words and not left:
        _claim(m, answer, "cross-claimed", point=roots[0].point, t=roots[0].t)
    return m


def _paired_t(item: Item, items: list[Item], ts: list[Piece]) -> Piece | None:
    """The t value given in the same place as the point (when as many t values as points)."""
    if len(ts) != len(items) or item not in items:
        return None
    return ts[items.index(item)]


def _t_values(m: Marked, ts: list[Piece], roots: tuple[Hit, ...], ctx: Context) -> None:
    """t values given beside the points: marked, but not asked (a right one weighs nothing)."""
    for i, piece in enumerate(ts):
        name = "t" if len(ts) == 1 else f"t {i + 1}"
        found = next((h for h in roots if number_how(piece, h.t, ctx.rules)), None)
        expected = found.t if found else roots[min(i, len(roots) - 1)].t
        how = number_how(piece, found.t, ctx.rules) if found else None
        if not m.part(name, expected, piece, how, asked=False):
            m.add("wrong-value", name, "t", given=piece.text, expected=expected)


def _behind_only(m: Marked, matched: list[Hit], unmatched, ctx: Context) -> bool:
    """Only roots behind the ray's start are given, where the ray meets the sphere ahead."""
    ahead = [h for _, h in unmatched if h.ahead]
    if m.reading != "line" or not matched or any(h.ahead for h in matched) or not ahead:
        return False
    behind = matched[0]
    m.add(
        "behind-only",
        None,
        "sphere",
        given=behind.point,
        t=behind.t,
        start=ctx.ray.origin,
        point=ahead[0].point,
        t_ahead=ahead[0].t,
    )
    return True


def _claim(m: Marked, answer: Answer, code: str, **values) -> None:
    """A wrong claim about how the ray meets the sphere (touches, crosses): a wrong part."""
    word = next(
        (p for p in answer.pieces if p.kind == "word" and p.value in ("touch", "cross")), None
    )
    if word is not None:
        m.extra(word, "claim")
    m.add(code, "claim", "sphere", **values)


def _nearest(left: list[Item], hit: Hit) -> Item | None:
    def distance(item: Item) -> Decimal:
        return sum(
            (abs(approx(a) - approx(b)) for a, b in zip(item.point, hit.point, strict=True)),
            Decimal(0),
        )

    return min(left, key=distance) if left else None


def _behind(item: Item, roots: tuple[Hit, ...], want: tuple[Hit, ...], ctx: Context) -> Hit | None:
    """The root behind the ray's start that the item is, when the reading leaves it out."""
    for hit in roots:
        if hit not in want and not hit.ahead and item.matches(hit.t, hit.point, ctx.rules):
            return hit
    return None


def _wrong_point(m: Marked, item: Item, hit: Hit, name: str, ctx: Context, roots) -> None:
    piece = item.piece
    if item.as_t is not None:
        if not rounded(m, piece, hit.t, name, ctx.rules):
            m.add("wrong-value", name, "t", given=piece.text, expected=hit.t)
        return
    if early(m, piece, ctx.ray, [h.t for h in roots], name, ctx.rules):
        return
    wrong_point(m, piece, hit.point, name, ctx, _on(ctx), "sphere")


def _none_expected(answer: Answer, ctx: Context, m: Marked, items: list[Item], roots) -> Marked:
    """The ray (or the line) never meets the sphere: 'no intersection' is the answer."""
    said = "miss" in answer.words() and not items
    word = next((p for p in answer.pieces if p.kind == "word"), None)
    m.part("status", "miss", word or (items[0].piece if items else None), "exact" if said else None)
    if said:
        return m
    if not items:
        m.add("missing-part", "status", "miss")
        return m
    item = items[0]
    behind = next((h for h in roots if not h.ahead and item.matches(h.t, h.point, ctx.rules)), None)
    if behind is not None:
        start = ctx.solution.problem["ray"].origin
        m.add("behind-start", "status", "sphere", given=behind.point, t=behind.t, start=start)
        return m
    m.add("hit-claimed", "status", "sphere", given=item.piece.text)
    if item.as_t is None and not on_sphere(item.piece, ctx):
        m.add("not-on-object", "status", "sphere", given=item.piece.text)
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
    if m.part("first", target, piece, how, asked=ctx.asks("first")):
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
    wrong_point(m, piece, first.point, name, ctx, _on(ctx), "sphere")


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


__all__ = ["coordinate", "diagnose_first", "mark_sphere", "on_sphere", "roots_of", "sp"]
