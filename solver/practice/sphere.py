"""Practice problems for §1.3 (a ray and a sphere) and §1.4 (a beam off a mirror sphere),
built from the answer backwards.

Choose a whole-number point A on the sphere (so r² = ‖A‖²) and a direction v going in at A
(A·v < 0); the line meets the sphere again at A + s·v with s = −2(A·v)/‖v‖², and the start is
P0 = A − t·v, so the roots are t and t + s. A tangent has A·v = 0; a miss passes a point M with
‖M‖² > r² square to v. At ``hard`` the sphere may be moved to a centre C (add C throughout).
"""

from __future__ import annotations

from fractions import Fraction

from . import text
from .draft import Draft, vec
from .ids import Draw
from .tuples import V, add, cross, dot, ints, is_zero, norm2, reduced, scale, sphere_points, square

POINTS = sphere_points(36)
WHOLE_R = sphere_points(49, squares=True)  # ‖A‖ whole: the unit normal A/r is rational
SURD_R = sphere_points(30, squares=False)
AXIS = tuple(a for a in WHOLE_R if sum(1 for c in a if c) == 1)

CASES = {
    "easy": ("two",),
    "notes": ("two", "two", "two", "tangent", "behind", "miss"),
    "hard": ("surd", "inside", "on", "tangent-behind", "miss", "centre"),
}
REFLECT_CASES = {
    "easy": ("axis",),
    "notes": ("whole",),
    # the light always outside the mirror sphere; a graze and a miss one problem in five each
    "hard": ("surd-normal", "surd-normal", "surd-normal", "grazing", "miss"),
}
MAX_DEN = {"easy": 1, "notes": 4, "hard": 6}


def _going_in(d: Draw, a: V, size: int = 2) -> V | None:
    """A direction entering the sphere at A (A·v < 0), or None."""
    v = ints(d, -size, size)
    av = dot(a, v)
    if av == 0:
        return None
    return v if av < 0 else scale(-1, v)


def _second(a: V, v: V) -> Fraction:
    """s: the line through A along v meets the sphere again at A + s·v."""
    return -2 * dot(a, v) / norm2(v)


def _tangent(d: Draw, a: V) -> V | None:
    """A small direction square to A (so the line through A touches the sphere there)."""
    v = reduced(cross(a, ints(d, -2, 2)))
    return None if is_zero(v) or max(abs(c) for c in v) > 3 else v


def _shifted(d: Draw, level: str, case: str) -> V:
    if level == "hard" and (case == "centre" or d.chance(0.4)):
        return ints(d, -3, 3)
    return (Fraction(0),) * 3


def _draft(case, c, r2, p0, v, expect, surds=None) -> Draft:
    inputs = {"ray": text.ray(add(p0, c), v), "sphere": text.sphere(c, r2)}
    moved = {}
    for name, want in expect.items():
        if name == "first" and not isinstance(want, str) and not callable(want):
            want = vec(*add(want, c))
        if name == "points":
            want = [vec(*add(p, c)) for p in want]
        moved[name] = want
    return Draft(case, inputs, moved, surds)


def draw(d: Draw, level: str) -> Draft | None:
    case = d.choice(CASES[level])
    c = _shifted(d, level, case)
    if case == "miss":
        return _miss(d, c, level)
    if case == "surd":
        return _surd(d, c, level)
    a = d.choice(POINTS)
    r2 = norm2(a)
    if case in ("tangent", "tangent-behind"):
        v = _tangent(d, a)
        if v is None:
            return None
        t = Fraction(d.between(1, 3)) * (-1 if case == "tangent-behind" else 1)
        first = a if t > 0 else "none"
        expect = {"status": "tangent", "roots": [t], "first": first}
        return _draft(case, c, r2, add(a, scale(-t, v)), v, expect)
    v = _going_in(d, a)
    if v is None:
        return None
    s = _second(a, v)
    if s.denominator > MAX_DEN[level]:
        return None
    b = add(a, scale(s, v))
    t = Fraction(d.between(1, 3))
    if case == "behind":  # both points behind the start
        if s.denominator != 1:
            return None  # keep the start whole
        t = -(s + d.between(1, 3))
    elif case == "on":
        t = Fraction(0)
    elif case == "inside":
        t = -s / 2
    roots = [t, t + s]
    first = {"behind": "none", "inside": b}.get(case, a)
    expect = {"status": "two", "roots": roots, "first": first}
    return _draft(case, c, r2, add(a, scale(-t, v)), v, expect)


def _miss(d: Draw, c: V, level: str) -> Draft | None:
    """The line passes M, its nearest point to the centre, outside the sphere."""
    m = ints(d, -4, 4)
    r2 = Fraction(d.between(1, int(norm2(m)) - 1)) if norm2(m) > 1 else None
    v = _tangent(d, m)
    if r2 is None or v is None:
        return None
    p0 = add(m, scale(-d.between(1, 3), v))
    return _draft("miss", c, r2, p0, v, {"status": "miss", "first": "none"})


def _surd(d: Draw, c: V, level: str) -> Draft | None:
    """The line passes M inside the sphere; t = t_M ± √(h/‖v‖²) with h/‖v‖² not a square."""
    m = ints(d, -3, 3, nonzero=False)
    v = _tangent(d, m) if not is_zero(m) else ints(d, -2, 2)
    if v is None:
        return None
    h = Fraction(d.between(1, 12))
    if square(h * norm2(v)):  # then √(h/‖v‖²) is rational
        return None
    p0 = add(m, scale(-d.between(2, 4), v))
    return _draft("surd", c, norm2(m) + h, p0, v, {"status": "two"}, surds=True)


def draw_reflect(d: Draw, level: str) -> Draft | None:
    """A narrow beam from P0 along v off the mirror sphere: where it hits, and R."""
    case = d.choice(REFLECT_CASES[level])
    c = _shifted(d, level, case)
    if case == "miss":
        return _miss(d, c, level)
    a = d.choice({"axis": AXIS, "whole": WHOLE_R, "surd-normal": SURD_R}.get(case, POINTS))
    r2 = norm2(a)
    if case == "grazing":
        v = _tangent(d, a)
        if v is None:
            return None
        t = Fraction(d.between(1, 3))
        expect = {"roots": [t], "first": a, "n_dot_l": lambda x: x == 0}
        return _draft(case, c, r2, add(a, scale(-t, v)), v, expect)
    v = _going_in(d, a)
    if v is None or (level != "hard" and sum(1 for x in v if x) < 2):
        return None
    s = _second(a, v)
    if s.denominator > MAX_DEN[level] + (2 if level == "notes" else 0):
        return None
    # R = (v − 2(A·v)/r² A)/‖v‖: keep the whole-number part small at easy and notes
    bent = add(v, scale(-2 * dot(a, v) / r2, a))
    if level != "hard" and max(x.denominator for x in bent) > (1 if level == "easy" else 3):
        return None
    t = Fraction(d.between(1, 3))
    if case == "inside":
        t = -s / 2
    hit = a if case != "inside" else add(a, scale(s, v))
    expect = {"roots": [t, t + s], "first": hit}
    return _draft(case, c, r2, add(a, scale(-t, v)), v, expect)
