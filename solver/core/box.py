"""Ray against an axis-aligned box, as in §1.2 of the notes.

The signs of v pick, for each axis, the face that faces the ray (met first) and the face that
faces away (met last); each is solved for t and its point checked against the box. The line is
inside the box exactly where it is inside all three slabs: entry at the largest first-face t,
exit at the smallest last-face t (the slab method, done exactly).
"""

from __future__ import annotations

import sympy as sp

from .derivation import Working
from .entities import Box, Ray
from .exact import T, compare, sign, simplest
from .raylines import P, coordinate, parametric_point, point_at
from .results import BoxEvent, BoxResult, Face, Solution
from .vector import AXES
from .working import Applied, Listing, Range, Relation, Sym, eq


def _face_step(w: Working, ray: Ray, box: Box, face: Face) -> sp.Expr:
    """Solve coordinate(t) = face value for t, give P(t) and say if it is on the box."""
    i = face.axis
    t = simplest((face.value - ray.origin[i]) / ray.direction[i])
    point = point_at(ray, t)
    on = "on" if box.contains(point) else "off"
    solve_for_t = [eq(coordinate(ray.origin[i], ray.direction[i]), face.value), eq(T, t)]
    if solve_for_t[0] == solve_for_t[1]:  # the coordinate is t itself: t = 1 once, not twice
        solve_for_t.pop()
    w.step(
        f"box-face-{on}",
        *solve_for_t,
        eq(Applied(P, t), point),
        face=eq(Sym(face.name), face.value),
    )
    return t


def facing_faces(ray: Ray, box: Box) -> tuple[Face, ...]:
    """The (at most three) faces that face the ray: x = lo when v_x > 0, x = hi when v_x < 0 …"""
    faces = []
    for i in range(3):
        s = sign(ray.direction[i])
        if s:
            faces.append(Face(i, box.lo[i] if s > 0 else box.hi[i]))
    return tuple(faces)


def solve_box(ray: Ray, box: Box) -> Solution:
    """Which faces the line crosses, where it enters and leaves the box, or that it misses."""
    w = Working("box", ray=ray, box=box)
    w.step(
        "box-planes",
        *(eq(Sym(a), v) for i, a in enumerate(AXES) for v in (box.lo[i], box.hi[i])),
        box=box,
    )
    w.step("box-parametric", parametric_point(ray))
    enter: list[tuple[sp.Expr, Face]] = []
    leave: list[tuple[sp.Expr, Face]] = []
    ranges, never = [], False
    for i, axis in enumerate(AXES):
        p, v, lo, hi = ray.origin[i], ray.direction[i], box.lo[i], box.hi[i]
        if sign(v) == 0:
            inside = compare(p, lo) >= 0 and compare(hi, p) >= 0
            never = never or not inside
            w.step(
                "box-slab-always" if inside else "box-slab-never",
                Relation(lo, "≤", Relation(p, "≤", hi)) if inside else eq(Sym(axis), p),
                axis=Sym(axis),
                value=p,
                lo=lo,
                hi=hi,
            )
            ranges.append(_slab(axis, lo, hi, Range(-sp.oo, sp.oo)))
            continue
        near, far = (Face(i, lo), Face(i, hi)) if sign(v) > 0 else (Face(i, hi), Face(i, lo))
        w.step(
            "box-axis-positive" if sign(v) > 0 else "box-axis-negative",
            component=eq(Sym(f"v_{axis}"), v),
            near=eq(Sym(axis), near.value),
            far=eq(Sym(axis), far.value),
        )
        t_near = _face_step(w, ray, box, near)
        t_far = _face_step(w, ray, box, far)
        enter.append((t_near, near))
        leave.append((t_far, far))
        ranges.append(_slab(axis, lo, hi, Range(t_near, t_far)))
    problem = {"ray": ray, "box": box}
    if never:  # a zero component keeps the ray outside one pair of faces for every t
        w.step("box-miss-slab")
        return Solution("box", problem, BoxResult("miss"), w.done())
    first, last = _extreme(enter, largest=True), _extreme(leave, largest=False)
    result = _conclude(ray, first, last)
    _conclusion_steps(w, result, ranges, first[0], last[0])
    return Solution("box", problem, result, w.done())


def _slab(axis: str, lo: sp.Expr, hi: sp.Expr, when: Range) -> Listing:
    """0 ≤ x ≤ 5, t ∈ [−2, 8]: where the line is between one pair of faces."""
    return Listing((Relation(lo, "≤", Relation(Sym(axis), "≤", hi)), Relation(T, "∈", when)))


def _extreme(items: list[tuple[sp.Expr, Face]], largest: bool) -> tuple[sp.Expr, tuple[Face, ...]]:
    best = items[0][0]
    for t, _ in items[1:]:
        if compare(t, best) * (1 if largest else -1) > 0:
            best = t
    return best, tuple(f for t, f in items if compare(t, best) == 0)


def _conclude(ray: Ray, first: tuple, last: tuple) -> BoxResult:
    """Hit, touch or miss from the latest entry and the earliest exit (t, faces)."""
    (t_in, faces_in), (t_out, faces_out) = first, last
    order = compare(t_in, t_out)
    if order > 0:
        return BoxResult("miss")
    status = "touch" if order == 0 else "hit"
    entry = BoxEvent(t_in, point_at(ray, t_in), faces_in)
    return BoxResult(status, entry, BoxEvent(t_out, point_at(ray, t_out), faces_out))


def _faces(faces: tuple[Face, ...]) -> tuple:
    return tuple(eq(Sym(f.name), f.value) for f in faces)


def _conclusion_steps(w: Working, result: BoxResult, ranges: list, t_in, t_out) -> None:
    w.step("box-ranges", *ranges)
    w.step("box-overlap", eq(Sym("t_in"), t_in), eq(Sym("t_out"), t_out))
    if result.status == "miss":
        w.step("box-miss", Relation(t_in, ">", t_out))
        return
    entry, exit_ = result.entry, result.exit
    if result.status == "touch":
        w.step(
            "box-touch",
            eq(Applied(P, entry.t), entry.point),
            faces=_faces(tuple(dict.fromkeys(entry.faces + exit_.faces))),
        )
    else:
        w.step("box-entry", eq(Applied(P, entry.t), entry.point), faces=_faces(entry.faces))
        w.step("box-exit", eq(Applied(P, exit_.t), exit_.point), faces=_faces(exit_.faces))
    if sign(exit_.t) < 0:
        w.step("box-behind-start")
    elif sign(entry.t) < 0:
        w.step("box-starts-inside", t=exit_.t)
    elif sign(entry.t) == 0:
        w.step("box-starts-on-surface")
