"""The study's sphere: rays against |p − c|² = r², every root (its float forms are the shape's
own); :mod:`.reflect` reflects off it."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import sympy as sp

from ...core import Ray, Sphere, Vec3
from ...core.exact import sign
from ...core.results import SphereResult
from ...modes import floats as doubles
from .draw import eps, scale, unit
from .entry import StudyKind, Workload, bv, float_inputs
from .exactnum import exact_tuple, fdot, fr, mp, ray_doubles, vec


def shape(obj: dict) -> Sphere:
    return Sphere(exact_tuple(obj["centre"]), sp.Rational(float(obj["r2"])))


def random(rng: np.random.Generator, per: int, spread) -> tuple:
    centre = spread(3)
    r = abs(spread(())) + 1e-3
    target = centre + rng.normal(size=(per, 3)) * r
    O = centre + spread((per, 3)) * 10
    return O, target, {"centre": centre, "r2": r * r}


def big_obj() -> dict:
    return {"centre": np.zeros(3), "r2": 1.0}


def pair(h) -> tuple[np.ndarray, np.ndarray]:
    """A sphere's two roots (a tangent's one twice)."""
    t0, t1 = h.t[:, 0], h.t[:, 1]
    return t0, np.where(np.isnan(t1), t0, t1)


def roots(b: Workload, mode: str) -> tuple:
    """The two roots in a float mode, and the rays they were computed from."""
    if mode == "naive":
        return (*b.shape.floats().naive(b.O, b.D), b.O, b.D)
    form, O, D = float_inputs(b, mode)
    return (*pair(form.hits(O, D)), O, D)


def _floats(b: Workload, mode: str) -> tuple:
    return roots(b, mode)[:2]


def bounded(b: Workload) -> tuple:
    h = b.shape.bounded().hits(bv(b.O), bv(b.D))
    t = h.t.v
    return (t[:, 0], np.where(np.isnan(t[:, 1]), t[:, 0], t[:, 1])), h.certain


def status_first(t0: np.ndarray, t1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The status (0 miss, 1 tangent, 2 two roots) and the first root ahead (2: none)."""
    status = np.where(np.isnan(t0), 0, np.where(t0 == t1, 1, 2))
    first = np.where(t0 >= 0, 0, np.where(t1 >= 0, 1, 2))
    return status, first


def _codes(vals: tuple, b: Workload) -> tuple:
    t0, t1 = vals
    status, first = status_first(t0, t1)
    code = np.where(status == 0, 0, 10 * status + first)
    return code.astype(int), np.stack([t0, t1], axis=1)


def exact_roots(o, d, obj) -> tuple[int, list]:
    """The sphere's decision code and its roots as 60-digit mpf ([] on a miss)."""
    f = [fr(x) - fr(c) for x, c in zip(o, obj["centre"], strict=True)]
    a = fdot(d, d)
    bb = sum((x * fr(y) for x, y in zip(f, d, strict=True)), Fraction(0))
    cc = sum((x * x for x in f), Fraction(0)) - fr(obj["r2"])
    disc = bb * bb - a * cc
    if disc < 0:
        return 0, []
    root = mpmath.sqrt(mp(disc))
    t0, t1 = (-mp(bb) - root) / mp(a), (-mp(bb) + root) / mp(a)
    # the first root ahead, from exact signs: t0 ≥ 0 ⇔ b ≤ 0 and c ≥ 0; t1 ≥ 0 ⇔ b ≤ 0 or c ≤ 0
    first = 0 if bb <= 0 and cc >= 0 else 1 if bb <= 0 or cc <= 0 else 2
    status = 1 if disc == 0 else 2
    return 10 * status + first, [t0, t1]


def _exact(o, d, obj) -> tuple:
    code, found = exact_roots(o, d, obj)
    return code, found or [math.nan, math.nan]


def peer_roots(o, d, obj) -> tuple[int, list] | None:
    """The code and roots in mpmath at the working precision (None on a miss)."""
    m = mpmath.mpf
    f = [m(x) - m(c) for x, c in zip(o, obj["centre"], strict=True)]
    a = sum(m(x) ** 2 for x in d)
    bb = sum(x * m(y) for x, y in zip(f, d, strict=True))
    cc = sum(x * x for x in f) - m(obj["r2"])
    disc = bb * bb - a * cc
    if disc < 0:
        return None
    found = [(-bb - mpmath.sqrt(disc)) / a, (-bb + mpmath.sqrt(disc)) / a]
    first = 0 if found[0] >= 0 else 1 if found[1] >= 0 else 2
    return 10 * (1 if disc == 0 else 2) + first, found


def _peer(o, d, obj) -> tuple:
    return peer_roots(o, d, obj) or (0, [math.nan] * 2)


def from_problem(problem: dict) -> tuple:
    s = problem["sphere"]
    return (*ray_doubles(problem), {"centre": doubles(s.centre)[0], "r2": float(sp.N(s.r2, 20))})


def to_problem(b: Workload, i: int) -> dict:
    ray = Ray(vec(b.O[i]), vec(b.D[i]))
    return {"ray": ray, "sphere": Sphere(vec(b.obj["centre"]), sp.Rational(b.obj["r2"]))}


def _solution_codes(r: SphereResult) -> tuple[int, list[float]]:
    if not r.roots:
        return 0, [math.nan, math.nan]
    ts = [float(sp.N(h.t, 20)) for h in r.roots]
    first = next((i for i, h in enumerate(r.roots) if sign(h.t) >= 0), 2)
    return 10 * (2 if len(ts) == 2 else 1) + first, (ts * 2)[:2]


def _hard() -> list[dict]:
    q = sp.Rational
    return [
        {
            "ray": Ray(Vec3(-(10**7), q(95, 1000), 0), Vec3(1, 0, 0)),
            "sphere": Sphere(Vec3(0, 0, 0), q(1, 100)),
        },
        {
            "ray": Ray(Vec3(-10, 1 - q(1, 10**9), 0), Vec3(1, 0, 0)),
            "sphere": Sphere(Vec3(0, 0, 0), 1),
        },
        {
            "ray": Ray(Vec3(0, 1, 0), Vec3(1 / sp.sqrt(2), -1 / sp.sqrt(2), 0)),
            "sphere": Sphere(Vec3(0, -(10**6), 0), 10**12),
        },
        {
            "ray": Ray(Vec3(q(7, 10), q(2, 10), -5), Vec3(0, 0, 1)),
            "sphere": Sphere(Vec3(0, 0, 0), 1),
        },
    ]


def _near_ties(rng: np.random.Generator, n: int) -> tuple:
    """Rays grazing the sphere: their distance from the centre r·(1 + ε)."""
    s = scale(rng)
    centre = rng.normal(size=3) * s
    r = abs(rng.normal()) * s + 1e-3 * s
    d = unit(rng.normal(size=(n, 3)))
    across = unit(np.cross(d, rng.normal(size=(n, 3))))  # at right angles to the ray
    back = (2 + rng.random((n, 1)) * 8) * r
    O = centre + across * (r * (1 + eps(rng, n)))[:, None] - back * d
    return O, d * rng.uniform(0.5, 2.0, size=(n, 1)), {"centre": centre, "r2": r * r}


SPHERE = StudyKind(
    name="sphere",
    exact_shape=shape,
    random=random,
    big_obj=big_obj,
    floats=_floats,
    bounded=bounded,
    codes=_codes,
    exact=_exact,
    peer=_peer,
    unit_values=False,
    from_problem=from_problem,
    to_problem=to_problem,
    solution_codes=_solution_codes,
    hard=_hard,
    near_ties=_near_ties,
)
