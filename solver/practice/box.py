"""Practice problems for §1.2: a ray and an axis-aligned box, built from the answer backwards.

Choose the box (x = 0, x = u1, …), the face (or edge) where the ray enters and the point Q
there, a direction that goes in through it, and t; the start is P0 = Q − t·v. Grazing an edge
(entry = exit), missing, starting inside and passing behind are built the same way.
"""

from __future__ import annotations

from fractions import Fraction

from . import text
from .draft import Draft, negative, positive, vec
from .ids import Draw
from .tuples import V, add, pick, scale, v3

CASES = {
    "easy": ("face",),
    "notes": ("face", "face", "edge", "touch"),
    "hard": ("miss", "corner", "inside", "behind", "never", "fraction"),
}
H = Fraction(1, 2)
STEPS = {
    "easy": (Fraction(-1), Fraction(0), Fraction(1)),
    "notes": (-2, -1, -H, 0, H, 1, 2),
    "hard": (-2, -Fraction(3, 2), -1, -Fraction(2, 3), -H, -Fraction(1, 3), 0)
    + (Fraction(1, 3), H, Fraction(2, 3), 1, Fraction(3, 2), 2),
}


def _box(d: Draw) -> tuple[V, V, V]:
    """The far corner u (the box is 0 ≤ x ≤ u1 … as the notes give it), and lo, hi."""
    u = v3(*(d.between(2, 8) * (1 if d.chance(0.8) else -1) for _ in range(3)))
    lo = v3(*(min(0, c) for c in u))
    hi = v3(*(max(0, c) for c in u))
    return u, lo, hi


def _inside(d: Draw, lo: Fraction, hi: Fraction) -> Fraction:
    """A whole number strictly between the faces (the box is at least 2 thick)."""
    return Fraction(d.between(int(lo) + 1, int(hi) - 1))


def _step(d: Draw, level: str, sign: int = 0) -> Fraction:
    """A component of v: of the given sign (non-zero), or any (0 allowed)."""
    values = [Fraction(c) for c in STEPS[level]]
    if sign:
        values = [c for c in values if c * sign > 0]
    return d.choice(values)


def draw(d: Draw, level: str) -> Draft | None:
    case = d.choice(CASES[level])
    u, lo, hi = _box(d)
    if case == "never":
        return _never(d, level, u, lo, hi)
    if case == "inside":
        return _start_inside(d, level, u, lo, hi)
    axes = d.shuffled(range(3))
    q: list[Fraction] = [Fraction(0)] * 3
    v: list[Fraction] = [Fraction(0)] * 3
    entering = {"edge": 2, "touch": 1, "corner": 1}.get(case, 1)
    faces = set()
    for n, i in enumerate(axes):
        far_face = d.chance(0.5)
        face = hi[i] if far_face else lo[i]
        if n < entering:  # a face the ray goes in through: v points into the box
            q[i], v[i] = face, _step(d, level, -1 if far_face else 1)
            faces.add((i, face))
        elif (case == "touch" and n == 1) or (case == "corner" and n >= 1):
            q[i], v[i] = face, _step(d, level, 1 if far_face else -1)  # on an edge, going out
        elif case == "miss" and n == 1:  # beyond the face, going further away
            off = Fraction(d.between(1, 3))
            q[i] = hi[i] + off if far_face else lo[i] - off
            v[i] = _step(d, level, 1 if far_face else -1) if d.chance(0.7) else Fraction(0)
        else:
            q[i], v[i] = _inside(d, lo[i], hi[i]), _step(d, level)
    t = Fraction(d.between(1, 4))
    if case == "fraction":
        t = Fraction(2 * d.between(1, 4) - 1, 2)
    if case == "behind":
        i = axes[0]
        t = -(abs((hi[i] - lo[i]) / v[i]) + d.between(1, 3))
    vv = v3(*v)
    p0 = add(v3(*q), scale(-t, vv))
    inputs = {"ray": text.ray(p0, vv, decimal=level == "notes"), "box": text.box((0, 0, 0), u)}
    point = vec(*q)
    if case == "miss":
        return Draft(case, inputs, {"status": "miss"})
    if case in ("touch", "corner"):
        return Draft(case, inputs, {"status": "touch", "entry_t": t, "entry": point})
    expect = {"status": "hit", "entry_t": t, "entry": point, "entry_faces": frozenset(faces)}
    if case == "behind":
        expect = {"status": "hit", "exit_t": negative}
    if case == "fraction":
        expect["exit_t"] = lambda x: not x.is_Integer
    return Draft(case, inputs, expect)


def _never(d: Draw, level: str, u: V, lo: V, hi: V) -> Draft:
    """One component of v is 0 and the start is outside that pair of faces: always a miss."""
    i = d.below(3)
    p0 = [_inside(d, lo[j], hi[j]) + d.between(-4, 4) for j in range(3)]
    p0[i] = hi[i] + d.between(1, 3) if d.chance(0.5) else lo[i] - d.between(1, 3)
    v = [_step(d, level, d.sign()) for _ in range(3)]
    v[i] = Fraction(0)
    inputs = {"ray": text.ray(p0, v), "box": text.box((0, 0, 0), u)}
    return Draft("never", inputs, {"status": "miss"})


def _start_inside(d: Draw, level: str, u: V, lo: V, hi: V) -> Draft:
    p0 = v3(*(_inside(d, lo[j], hi[j]) for j in range(3)))
    v = pick(d, tuple(Fraction(c) for c in STEPS[level]))
    inputs = {"ray": text.ray(p0, v), "box": text.box((0, 0, 0), u)}
    return Draft("inside", inputs, {"status": "hit", "entry_t": negative, "exit_t": positive})
