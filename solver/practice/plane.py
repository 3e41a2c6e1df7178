"""Practice problems for §1.1: a ray and a plane, built from the answer backwards.

Choose the plane's normal n and the ray's direction v (so n·v, and with it the side, is known),
then t, then the start P0; the plane is n·P = n·P0 + (n·v)t, so the ray meets it at that t.
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp

from . import text
from .draft import Draft, negative, vec
from .ids import Draw
from .tuples import add, cross, dot, ints, is_zero, reduced, scale, v3

CASES = {
    "easy": ("front", "behind"),
    "notes": ("front", "behind", "front", "behind", "fraction"),
    "hard": ("parallel", "contained", "behind-start", "at-start", "surd", "fraction"),
}


def _normal(d: Draw, level: str):
    if level == "easy":  # an axis plane such as z = 2, or x + y = k
        n = [0, 0, 0]
        n[d.below(3)] = 1
        if d.chance(0.3):
            n[d.below(3)] = 1
        return v3(*n)
    size = 2 if level == "notes" else 3
    n = ints(d, -size, size)
    lead = next(c for c in n if c != 0)
    return n if lead > 0 else scale(-1, n)  # x + 2y − z, as the notes write planes


def _plane_text(d: Draw, n, k, level: str) -> str:
    return text.plane(n, k, zero_form=level != "easy" and d.chance(0.4))


def draw(d: Draw, level: str) -> Draft | None:
    case = d.choice(CASES[level])
    n = _normal(d, level)
    p0 = ints(d, -5, 5, nonzero=False)
    if case in ("parallel", "contained"):
        v = reduced(cross(n, ints(d, -2, 2)))
        if is_zero(v):
            return None
        k = dot(n, p0) + (0 if case == "contained" else d.nonzero(-5, 5))
        return Draft(case, {"ray": text.ray(p0, v), "plane": text.plane(n, k)}, {"status": case})
    v = ints(d, -1 if level == "easy" else -3, 1 if level == "easy" else 3)
    nv = dot(n, v)
    if nv == 0:
        return None
    if case in ("front", "behind") and (nv < 0) != (case == "front"):
        v, nv = scale(-1, v), -nv
    if case == "surd":
        return _surd(d, n, p0, v)
    if level == "easy":
        t = Fraction(d.between(1, 4))
    else:  # t = j/q with q dividing n·v keeps the plane's constant whole
        q = d.choice([q for q in (1, 2, 3, 4) if int(nv) % q == 0])
        t = Fraction(d.between(1, 4 * q), q)
    if case == "fraction" and t.denominator == 1:
        return None
    if case == "behind-start":
        t = -t
    if case == "at-start":
        t = Fraction(0)
    k = dot(n, p0) + nv * t
    expect = {"t": t, "point": vec(*add(p0, scale(t, v)))}
    expect["side"] = "front" if nv < 0 else "behind"
    if case == "behind-start":
        expect["t"] = negative
    inputs = {"ray": text.ray(p0, v), "plane": _plane_text(d, n, k, level)}
    return Draft(case, inputs, expect)


def _surd(d: Draw, n, p0, v) -> Draft | None:
    """A direction with a surd in it, (1, √2, −1): t and the point then have surds too."""
    i = next((i for i in d.shuffled(range(3)) if n[i] != 0), None)
    m = d.choice((2, 3, 5))
    direction = [sp.Rational(c.numerator, c.denominator) for c in v]
    direction[i] = direction[i] * sp.sqrt(m) if direction[i] else sp.sqrt(m)
    k = dot(n, p0) + d.nonzero(-6, 6)
    nv = sum(a * b for a, b in zip(n, direction, strict=True))
    if nv == 0:
        return None
    t = sp.radsimp((sp.Rational(k.numerator, k.denominator) - sp.Rational(dot(n, p0))) / nv)
    ray = f"{text.vector(p0)} + t{text.vector(direction)}"
    return Draft("surd", {"ray": ray, "plane": text.plane(n, k)}, {"t": t}, surds=True)
