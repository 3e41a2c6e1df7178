"""The working of a ray against a box, the way §1.2 of the notes sets it out.

For each axis the signs of v say which face the LINE meets first and which last; each is
solved for t and its point checked against the box; the slabs' ranges of t overlap from the
largest entry t to the smallest exit t. Every decision read here (miss or touch, entry and exit
faces, where the ray starts) comes from :meth:`Box.interval`; the sentences say what the line
does, then what the ray itself does.
"""

from __future__ import annotations

import sympy as sp

from ..crossings import Crossing, Event, Line, Start
from ..derivation import Working
from ..entities import Ray
from ..exact import T, compare, sign
from ..raylines import P, coordinates, parametric_point
from ..results import BoxResult, Solution
from ..vector import AXES, Vec3
from ..working import Applied, Eq, Listing, Math, Phrase, Range, Relation, eq, sym
from .box import Box, Slab, overlap
from .box import faces_math as _faces


def part(c: Crossing) -> Phrase:
    """'the face x = 5', 'the edge where x = 5 and z = −2 meet', 'the corner where …'."""
    return Box.part_phrase(c.part)


def _on(result: BoxResult, t: sp.Expr) -> bool:
    """Whether the line's point at t (where it meets a face plane) is on the box: t between
    the line's entry and exit, as a point of the line is in the box exactly when it is between
    every pair of faces (the slab method; no entry: the line misses, so no point is on it)."""
    entry = result.entry
    return entry is not None and compare(t, entry.t) >= 0 and compare(result.exit.t, t) >= 0


def _face_step(w: Working, face: Eq, coord: Math, t: sp.Expr, point: Vec3, on: bool) -> None:
    """Solve coordinate(t) = face value for t, give P(t) and say if it is on the box (``face``:
    x = 5, as the box's planes were listed; ``point``: P(t), from the slab)."""
    value = face.items[1]
    where = "on" if on else "off"
    behind = "-behind" if sign(t) < 0 else ""
    solve_for_t = [eq(coord, value), eq(T, t)]
    if coord is T and t == value:  # the coordinate is t itself: t = 1 once, not twice
        solve_for_t.pop()
    w.step(f"box-face-{where}{behind}", *solve_for_t, eq(Applied(P, t), point), face=face)


def _slab_steps(
    w: Working, ray: Ray, box: Box, s: Slab, coord: Math, planes: tuple, result: BoxResult
) -> Listing:
    """The working of one axis, and the range of t over which the line is between its faces
    (``coord``: the ray's coordinate along it; ``planes``: its two faces' x = lo, x = hi)."""
    axis, lo, hi = AXES[s.axis], box.lo[s.axis], box.hi[s.axis]
    if s.near is None:
        p = ray.origin[s.axis]
        inside = s.below >= 0 and s.above >= 0
        key = (
            "box-slab-never"
            if not inside
            else "box-slab-in-face"
            if 0 in (s.below, s.above)
            else "box-slab-always"
        )
        w.step(
            key,
            Relation(lo, "≤", Relation(p, "≤", hi)) if inside else eq(sym(axis), p),
            axis=sym(axis),
            value=p,
            lo=lo,
            hi=hi,
        )
        return _range(axis, lo, hi, Range(-sp.oo, sp.oo))
    positive = sign(s.v) > 0  # the near face is the low one (as Box.slabs chose it)
    near, far = planes if positive else planes[::-1]
    w.step(
        "box-axis-positive" if positive else "box-axis-negative",
        component=eq(sym(f"v_{axis}"), s.v),
        near=near,
        far=far,
    )
    _face_step(w, near, coord, s.t_near, s.at_near, _on(result, s.t_near))
    _face_step(w, far, coord, s.t_far, s.at_far, _on(result, s.t_far))
    return _range(axis, lo, hi, Range(s.t_near, s.t_far))


def _range(axis: str, lo: sp.Expr, hi: sp.Expr, when: Range) -> Listing:
    """0 ≤ x ≤ 5, t ∈ [−2, 8]: where the line is between one pair of faces."""
    return Listing((Relation(lo, "≤", Relation(sym(axis), "≤", hi)), Relation(T, "∈", when)))


def solve_box(ray: Ray, box: Box) -> Solution:
    """Which faces the line crosses, where it enters and leaves the box, and what the ray
    itself does (misses, starts inside, starts on the surface, meets it ahead or behind)."""
    slabs = box.slabs(ray)
    result = BoxResult(*box.interval(ray, slabs))
    found = result.crossings
    w = Working("box", ray=ray, box=box)
    planes = [(eq(sym(a), box.lo[i]), eq(sym(a), box.hi[i])) for i, a in enumerate(AXES)]
    w.step("box-planes", *planes[0], *planes[1], *planes[2], box=box)
    coords = coordinates(ray)
    w.step("box-parametric", parametric_point(ray, coords))
    ranges = [_slab_steps(w, ray, box, s, coords[s.axis], planes[s.axis], result) for s in slabs]
    problem = {"ray": ray, "box": box}
    if any(s.below < 0 or s.above < 0 for s in slabs if s.near is None):
        w.step("box-miss-slab")
        return Solution("box", problem, result, w.done())
    w.step("box-ranges", *ranges)
    entry, exit_ = result.entry, result.exit  # None when t_in > t_out
    t_in, t_out = (entry.t, exit_.t) if entry is not None else overlap(slabs)
    w.step("box-overlap", eq(sym("t_in"), t_in), eq(sym("t_out"), t_out))
    if found.line is Line.MISSES:
        w.step("box-miss", Relation(t_in, ">", t_out))
        ray_step(w, found, result)
        return Solution("box", problem, result, w.done())
    _conclusion(w, result)
    return Solution("box", problem, result, w.done())


def _conclusion(w: Working, result: BoxResult) -> None:
    """What the line does (enters and leaves, touches, runs along a face), then the ray."""
    found, entry, exit_ = result.crossings, result.entry, result.exit
    if found.line is Line.ALONG:
        first = found.items[0]
        w.step(
            "box-along",
            eq(Applied(P, entry.t), entry.point),
            eq(Applied(P, exit_.t), exit_.point),
            faces=_faces(tuple(f for f in first.part if f not in entry.faces)),
        )
    elif found.items[0].event is Event.TOUCH:
        c = found.items[0]
        w.step("box-touch", eq(Applied(P, c.t), c.point), part=part(c))
    else:
        w.step("box-entry", eq(Applied(P, entry.t), entry.point), faces=_faces(entry.faces))
        w.step("box-exit", eq(Applied(P, exit_.t), exit_.point), faces=_faces(exit_.faces))
    ray_step(w, found, result)


def ray_step(w: Working, found, result: BoxResult) -> None:
    """The one sentence that says what the ray itself does, read from the crossings."""
    fate = found.fate()
    if fate == "misses":
        return
    first, nxt = found.first_hit, found.next
    touch = found.line is Line.MEETS and found.items[0].event is Event.TOUCH
    if touch:
        c = found.items[0]
        w.step(f"box-touch-{c.where.value}", point=c.point, t=c.t, part=part(c))
    elif fate == "behind":
        w.step("box-behind-start", t=result.exit.t)
    elif fate == "starts-inside":
        w.step("box-starts-inside", point=nxt.point, t=nxt.t, part=part(nxt))
    elif fate == "starts-on":
        here = found.at_start or found.items[0]
        if nxt is not None and found.line is not Line.ALONG:
            w.step("box-starts-on-going-in", part=part(here), point=nxt.point, t=nxt.t)
        elif found.line is Line.ALONG and sign(result.exit.t) > 0:
            w.step("box-starts-on-along", point=result.exit.point, t=result.exit.t)
        else:
            w.step("box-starts-on-leaving", part=part(here), t=result.entry.t)
    elif found.start is Start.OUTSIDE and first is not None:
        key = "box-along-ahead" if found.line is Line.ALONG else "box-ahead"
        w.step(key, point=first.point, t=first.t, part=part(first))


def conclude(w: Working, ray: Ray, box: Box, result: BoxResult) -> None:
    """What the ray itself does: the end of the working, and all a float mode says."""
    found = result.crossings
    if found.line is Line.MISSES:
        w.step("box-misses")
    elif found.line is Line.MEETS and found.items[0].event is Event.TOUCH:
        w.step("box-touch", part=part(found.items[0]))
    ray_step(w, found, result)


def graph(g) -> None:
    """The box's own quantities in its solution graph (``Kind.graph``): every t its working
    finds (``t tried``: where the line crosses each face's plane, on the box or not) and the
    point of each (``points tried``)."""
    ray = g.ray
    if ray is None:
        return
    slabs = g.shape.slabs(ray)
    found: dict = {}  # each t once (the first slab's), with P(t)
    for s in slabs:
        if s.near is not None:
            found.setdefault(s.t_near, s.at_near)
            found.setdefault(s.t_far, s.at_far)
    tried = tuple(sorted(found, key=lambda t: t.evalf(30)))
    g.add("t tried", tried, ("P(t)",), optional=True)
    g.add("points tried", tuple(found[t] for t in tried), ("t tried",), optional=True)
    if any(s.below < 0 or s.above < 0 for s in slabs if s.near is None) or all(
        s.near is None for s in slabs
    ):
        return  # between a pair of faces never (or always): no t_in, no t_out
    ranges = tuple((s.t_near, s.t_far) if s.near is not None else None for s in slabs)
    g.add("slabs", ranges, ("P(t)",), optional=True)  # each axis's t ∈ [t_near, t_far]
    t_in, t_out = overlap(slabs)
    g.add("t_in", t_in, ("slabs",), lambda q: _extreme(q("slabs"), 0), optional=True)
    g.add("t_out", t_out, ("slabs",), lambda q: _extreme(q("slabs"), 1), optional=True)


def _extreme(ranges: tuple, end: int) -> sp.Expr:
    """The largest entry t (``end`` 0) or the smallest exit t (1) of the slabs' ranges of t:
    t_in and t_out, from the student's own ranges too."""
    ts = [r[end] for r in ranges if r is not None]
    return (sp.Max if end == 0 else sp.Min)(*ts)
