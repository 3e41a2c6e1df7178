"""Practice problems for a ray and a closed cylinder, built from the answer backwards.

Choose the cylinder (an axis along x, y or z from a whole-number base, a height, a radius), the
point Q where the ray first meets it (on the side, at a unit vector u from the axis with rational
components such as (3/5, 4/5), or on a cap), a direction that goes in there, and t; the start is
P0 = Q − t·v. Missing it, starting inside and meeting it only behind the start are built the
same way. The engine solves each draft and is the judge of what it meets.
"""

from __future__ import annotations

from fractions import Fraction

from . import text
from .draft import Draft, by_case, vec
from .ids import Draw
from .tuples import V, add, dot, scale, v3

CASES = {
    "easy": ("side", "side", "cap"),
    "notes": ("side", "side", "cap", "inside"),
    "hard": ("side", "cap", "miss", "inside", "behind"),
}
#: unit vectors in a plane, as (a, b): the axis directions at easy, Pythagorean ones above
UNITS = {
    "easy": ((1, 0), (0, 1), (-1, 0), (0, -1)),
    "notes": ((1, 0), (0, 1), (-1, 0), (0, -1), (Fraction(3, 5), Fraction(4, 5))),
    "hard": ((Fraction(3, 5), Fraction(4, 5)), (Fraction(-4, 5), Fraction(3, 5)), (0, -1)),
}
#: the largest coordinate of a start, as docs/practice.md says
LIMIT = 12


def _across(axis: int, a: Fraction, b: Fraction) -> V:
    """The vector a·e1 + b·e2, e1 and e2 the two axes other than ``axis``."""
    out = [Fraction(0)] * 3
    i, j = (k for k in range(3) if k != axis)
    out[i], out[j] = Fraction(a), Fraction(b)
    return v3(*out)


def _unit(d: Draw, level: str, axis: int) -> V:
    a, b = d.choice(UNITS[level])
    if d.chance(0.5):
        a, b = -a, -b
    return _across(axis, a, b)


def draw(d: Draw, level: str) -> Draft | None:
    """A draft of one of the level's cases (:func:`.draft.by_case`)."""
    return by_case(d, CASES[level], lambda d, case: _draft(d, level, case))


def _draft(d: Draw, level: str, case: str) -> Draft | None:
    axis = d.below(3)
    e = v3(*(1 if k == axis else 0 for k in range(3)))
    base = v3(*(d.between(-3, 3) for _ in range(3)))
    height = d.between(2, 5)
    u = _unit(d, level, axis)
    pythagorean = any(c.denominator == 5 for c in u)
    radius = 5 if pythagorean else d.between(1, 3)
    top = add(base, scale(height, e))
    inputs_cyl = f"from {text.vector(base)} to {text.vector(top)} radius {radius}"
    small = (-1, 0, 1) if level == "easy" else (-2, -1, 0, 1, 2)
    t = Fraction(d.between(1, 4)) if level != "hard" else Fraction(d.between(1, 6), 2)
    if case in ("side", "behind", "miss"):
        s = Fraction(d.between(1, height - 1))
        q = add(add(base, scale(s, e)), scale(radius, u))
        v = v3(*(d.choice(small) for _ in range(3)))
        inward = dot(v, u)
        if case == "miss":  # a line beside the cylinder, across its axis, never nearer than q
            q = add(q, scale(d.between(1, 3), u))
            v = scale(5 if pythagorean else d.choice((1, 2)), _tangent(axis, u))
        elif inward >= 0:
            return None
    elif case == "cap":
        end = d.chance(0.5)
        w = _across(axis, d.between(-radius + 1, radius - 1), 0) if radius > 1 else v3(0, 0, 0)
        q = add(top if end else base, w)
        v = v3(*(d.choice(small) for _ in range(3)))
        if v[axis] == 0 or (v[axis] > 0) == end:
            return None
    else:  # inside: a start strictly inside
        p0 = add(base, scale(Fraction(d.between(1, height - 1)), e))
        v = v3(*(d.choice(small) for _ in range(3)))
        if all(c == 0 for c in v):
            return None
        inputs = {"ray": text.ray(p0, v), "cylinder": inputs_cyl}
        return Draft(case, inputs, {"roots": lambda rs: min(rs) < 0 < max(rs)})
    if all(c == 0 for c in v):
        return None
    p0 = add(q, scale(-t, v))
    if case == "behind":  # the same line the other way: it meets the cylinder behind the start
        v = scale(-1, v)
    if any(abs(c) > LIMIT for c in p0):
        return None
    inputs = {"ray": text.ray(p0, v), "cylinder": inputs_cyl}
    if case == "miss":
        return Draft(case, inputs, {"first": "none", "status": "miss"})
    if case == "behind":
        return Draft(case, inputs, {"first": "none"})
    return Draft(case, inputs, {"first": vec(*q)})


def _tangent(axis: int, u: V) -> V:
    """A direction across the axis and along the circle at u (perpendicular to both)."""
    i, j = (k for k in range(3) if k != axis)
    return _across(axis, -u[j], u[i])
