"""Practice problems for §1.4: light off a mirror plane, built from the answer backwards.

Light travels along a unit v = w/√k (w whole, k = ‖w‖²); a mirror with whole normal m gives
R = (w − 2(m·w)/‖m‖² m)/√k, so choosing w and m with small 2(m·w)/‖m‖² makes R come out as
the notes' 1/√6 forms. Grazing light (m·w = 0), head-on light (w ∥ m), a direction that is not
a unit vector and the notes' mixed forms (1/2, −1/√2, 1/2) are the hard cases.
"""

from __future__ import annotations

import math

import sympy as sp

from ..core.vector import exact
from . import text
from .draft import Draft, vec
from .ids import Draw
from .tuples import V, add, cross, dot, ints, is_zero, norm2, reduced, scale, v3

CASES = {
    "easy": ("axis",),
    "notes": ("plane",),
    # each edge case twice, grazing (n·L = 0, R = v) once: one hard problem in nine grazes
    "hard": ("head-on", "non-unit", "mixed", "given-normal") * 2 + ("grazing",),
}
# Unit vectors with mixed forms, as in the notes' exercise: (1/2, −1/√2, 1/2) and kin.
_R2, _R3 = sp.sqrt(2), sp.sqrt(3)
MIXED = (
    (sp.Rational(1, 2), -1 / _R2, sp.Rational(1, 2)),
    (sp.Rational(1, 2), sp.Rational(1, 2), 1 / _R2),
    (_R3 / 2, sp.Rational(1, 2), 0),
    (sp.Rational(1, 2), 0, -_R3 / 2),
)


def _unit_text(w: V) -> str:
    """w/‖w‖ written the notes' way: (1/√6, 1/√6, 2/√6), or (0, 3/5, 4/5) for a whole ‖w‖."""
    k = int(norm2(w))
    r = math.isqrt(k)
    if r * r == k:
        return text.vector([x / r for x in w])
    return "(" + ", ".join("0" if x == 0 else f"{int(x)}/sqrt({k})" for x in w) + ")"


def _mirror(d: Draw, m: V) -> str:
    return text.plane(m, d.between(-5, 5))


def _unit(v) -> sp.Expr:
    norm = sp.sqrt(sum(exact(x) ** 2 for x in v))
    return vec(*(exact(x) / norm for x in v))


def draw(d: Draw, level: str) -> Draft | None:
    case = d.choice(CASES[level])
    if case == "axis":
        i = d.below(3)
        m = v3(*(1 if j == i else 0 for j in range(3)))
        w = reduced(ints(d, -2, 2))
        if w[i] == 0 or sum(1 for c in w if c) < 2:
            return None
    else:
        m = reduced(ints(d, -2, 2) if level == "hard" else _two_terms(d))
        w = reduced(ints(d, -2, 2))
    lead = next(c for c in m if c != 0)
    m = m if lead > 0 else scale(-1, m)  # the notes' way: 2x − z = −2, not −2x + z = 2
    if case == "grazing":
        w = reduced(cross(m, w))
        if is_zero(w):
            return None
    if case == "head-on":
        w = scale(d.sign(), m)
    if case == "mixed":
        return _mixed(d, m)
    mw = dot(m, w)
    if case != "grazing" and mw == 0:
        return None
    bent = add(w, scale(-2 * mw / norm2(m), m))  # ‖w‖ R
    if level != "hard" and max(x.denominator for x in bent) > (1 if level == "easy" else 10):
        return None
    direction = text.vector(w) if case == "non-unit" else _unit_text(w)
    inputs = {"direction": direction}
    if case == "given-normal":
        inputs["normal"] = text.vector(scale(d.between(1, 2), m))
    else:
        inputs["mirror"] = _mirror(d, m)
    expect = {"normal": _unit(m), "reflected": _unit(bent)}
    if case == "grazing":
        expect["n_dot_l"] = lambda x: x == 0
    if case == "head-on":
        expect["reflected"] = _unit(scale(-1, w))
    return Draft(case, inputs, expect)


def _two_terms(d: Draw) -> V:
    """A normal with one or two small whole components, as 2x − z = −2 has."""
    while True:
        m = [0, 0, 0]
        for i in d.shuffled(range(3))[:2]:
            m[i] = d.between(-2, 2)
        if any(m):
            return v3(*m)


def _mixed(d: Draw, m: V) -> Draft | None:
    v = d.choice(MIXED)
    order = d.shuffled(range(3))
    v = tuple(v[i] * d.sign() for i in order)
    ms = vec(*m)
    if sum(a * b for a, b in zip(ms, v, strict=True)) == 0:
        return None
    inputs = {"direction": text.vector(v), "mirror": _mirror(d, m)}
    return Draft("mixed", inputs, {}, surds=True)
