"""Practice problems for a ray and a triangle, built from the answer backwards.

Choose the vertices A, B, C (a right triangle in a coordinate plane at the easy level, any
whole-number triangle above), the point Q = A + u(B − A) + w(C − A) where the ray meets it
(inside: u, w > 0 and u + w < 1; on an edge; at a vertex; or outside, u + w > 1, where the line
meets the plane beside it), a direction not parallel to its plane, and t; the start is
P0 = Q − t·v. The engine solves each draft and is the judge of what it meets.
"""

from __future__ import annotations

from fractions import Fraction

from . import text
from .draft import Draft, by_case, vec
from .ids import Draw
from .tuples import V, add, cross, dot, ints, is_zero, reduced, scale, v3

CASES = {
    "easy": ("inside",),
    "notes": ("inside", "inside", "edge"),
    "hard": ("inside", "edge", "vertex", "outside", "parallel", "behind"),
}
#: (u, w) of the point inside, on an edge, at a vertex, outside
WHERE = {
    "inside": ((Fraction(1, 4), Fraction(1, 4)), (Fraction(1, 2), Fraction(1, 4))),
    "edge": ((Fraction(1, 2), Fraction(0)), (Fraction(0), Fraction(1, 2))),
    "vertex": ((Fraction(0), Fraction(0)), (Fraction(1), Fraction(0))),
    "outside": ((Fraction(3, 4), Fraction(3, 4)), (Fraction(1), Fraction(1, 2))),
}
#: the largest coordinate of a start, as docs/practice.md says
LIMIT = 12


def _vertices(d: Draw, level: str) -> tuple[V, V, V]:
    a = ints(d, -3, 3, nonzero=False)
    if level == "easy":  # legs of 4 along two axes
        i, j = d.shuffled(range(3))[:2]
        b = list(a)
        c = list(a)
        b[i] += 4 * d.sign()
        c[j] += 4 * d.sign()
        return a, v3(*b), v3(*c)
    return a, add(a, scale(4, ints(d, -1, 1))), add(a, scale(4, ints(d, -1, 1)))


def draw(d: Draw, level: str) -> Draft | None:
    """A draft of one of the level's cases (:func:`.draft.by_case`)."""
    return by_case(d, CASES[level], lambda d, case: _draft(d, level, case))


def _draft(d: Draw, level: str, case: str) -> Draft | None:
    a, b, c = _vertices(d, level)
    n = cross(add(b, scale(-1, a)), add(c, scale(-1, a)))
    if is_zero(n):
        return None
    u, w = d.choice(WHERE.get(case, WHERE["inside"]))
    q = add(a, add(scale(u, add(b, scale(-1, a))), scale(w, add(c, scale(-1, a)))))
    v = ints(d, -1, 1) if level == "easy" else ints(d, -2, 2)
    if case == "parallel":  # a direction in the plane, a start off it
        v = reduced(cross(n, ints(d, -1, 1)))
        if is_zero(v):
            return None
        p0 = add(q, scale(d.nonzero(-2, 2), _unit_step(n)))
    else:
        if dot(n, v) == 0:
            return None
        t = Fraction(d.between(1, 4)) if level != "hard" else Fraction(d.between(1, 6), 2)
        p0 = add(q, scale(-t, v))
        if case == "behind":
            v = scale(-1, v)
    if any(abs(x) > LIMIT for x in p0) or any(abs(x) > 4 for x in v):
        return None
    inputs = {"ray": text.ray(p0, v), "triangle": ", ".join(text.vector(p) for p in (a, b, c))}
    if case in ("outside", "parallel", "behind"):
        return Draft(case, inputs, {"first": "none"})
    return Draft(case, inputs, {"first": vec(*q)})


def _unit_step(n: V) -> V:
    """A whole-number step off the plane: along the normal's largest component's axis."""
    i = max(range(3), key=lambda k: abs(n[k]))
    return v3(*(1 if k == i else 0 for k in range(3)))
