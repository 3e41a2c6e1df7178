"""The study's reflections R = 2(n·L)n − L: off a given unit normal ('reflect'), and off a
sphere at the first hit ahead ('reflect-sphere', whose roots are :mod:`.sphere`'s)."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import math

import mpmath
import numpy as np
import sympy as sp

from ...core import Ray, Sphere, Vec3, reflect_off_sphere
from ...core import bounded as cb
from ...core import floats as cf
from ...core.exact import sign
from ...core.results import ReflectResult
from ...modes import floats as doubles
from . import sphere
from .entry import StudyKind, Workload, bv, first_ahead
from .exactnum import fdot, mirror, mp, munit, vec
from .exactnum import sign as xsign

# --- off a given normal --------------------------------------------------------------------


def _random(rng: np.random.Generator, per: int, spread) -> tuple:
    n = rng.normal(size=3)
    O = np.zeros((per, 3))
    target = rng.normal(size=(per, 3))
    return O, target, {"normal": n / np.sqrt(n @ n)}


def _naive(D: np.ndarray, n: np.ndarray) -> np.ndarray:
    """R = D − 2(D·n)n, not renormalised, over |D|."""
    D = cf.rows(D)
    R = D - 2 * cf.dot(D, n)[:, None] * n
    return R / np.linalg.norm(D, axis=1)[:, None]


def _floats(b: Workload, mode: str) -> tuple:
    if mode == "float32":
        D = b.D.astype(np.float32)
        n = np.broadcast_to(np.asarray(b.obj["normal"], dtype=np.float32), D.shape)
        return cf.reflect(D, n), -(D @ n[0])
    n = np.broadcast_to(b.obj["normal"], b.D.shape)
    if mode == "naive":
        return _naive(b.D, n), -(b.D @ b.obj["normal"])
    return cf.reflect(b.D, n), -(b.D @ b.obj["normal"])


def _bounded(b: Workload) -> tuple:
    n = np.broadcast_to(b.obj["normal"], b.D.shape)
    _, _, nl, R, certain = cb.reflect(bv(b.D), bv(np.ascontiguousarray(n)))
    return (R.values(), nl.v), certain


def _codes(vals: tuple, b: Workload) -> tuple:
    (R, nl) = vals
    return np.sign(nl).astype(int), R


def _exact(o, d, obj) -> tuple:
    n = obj["normal"]
    nl = -fdot(n, d)
    dd = mpmath.sqrt(mp(fdot(d, d)))
    nn = mpmath.sqrt(mp(fdot(n, n)))
    light = [-mpmath.mpf(float(x)) / dd for x in d]
    unit = [mpmath.mpf(float(x)) / nn for x in n]
    return xsign(nl), mirror(unit, light)


def _peer(o, d, obj) -> tuple:
    m = mpmath.mpf
    n, light = munit([m(x) for x in obj["normal"]]), munit([-m(x) for x in d])
    code = -xsign(sum(x * m(y) for x, y in zip(obj["normal"], d, strict=True)))
    return code, mirror(n, light)


def _from_problem(problem: dict) -> tuple:
    n = doubles(problem["normal"])[0]
    return np.zeros((1, 3)), doubles(problem["direction"]), {"normal": n / np.sqrt(n @ n)}


def _to_problem(b: Workload, i: int) -> dict:
    return {"direction": vec(b.D[i]), "mirror": None, "normal": vec(b.obj["normal"])}


def _solution_codes(r: ReflectResult) -> tuple[int, list[float]]:
    return sign(r.n_dot_l), [float(sp.N(c, 20)) for c in r.reflected]


def _hard() -> list[dict]:
    """Case 8 of the hard cases: the reflection at the sphere's hit, and a near-grazing one."""
    q = sp.Rational
    at = reflect_off_sphere(
        Ray(Vec3(q(7, 10), q(2, 10), -5), Vec3(0, 0, 1)), Sphere(Vec3(0, 0, 0), 1)
    )
    n = at.result.normal
    return [
        {"direction": Vec3(0, 0, 1), "mirror": None, "normal": n},
        {
            "direction": Vec3(1, q(1, 10**12), 0),
            "mirror": None,
            "normal": Vec3(0, 1, 0),
        },  # near-grazing
    ]


REFLECT = StudyKind(
    name="reflect",
    exact_shape=lambda obj: None,
    random=_random,
    big_obj=None,
    floats=_floats,
    bounded=_bounded,
    codes=_codes,
    exact=_exact,
    peer=_peer,
    unit_values=True,
    from_problem=_from_problem,
    to_problem=_to_problem,
    solution_codes=_solution_codes,
    hard=_hard,
)

# --- off a sphere, at the first hit ahead ---------------------------------------------------


def _sphere_floats(b: Workload, mode: str) -> tuple:
    """Roots, then the reflection at the first hit ahead (NaN where there is none)."""
    t0, t1, O, D = sphere.roots(b, mode)
    t = first_ahead(t0, t1)
    dtype = np.float32 if mode == "float32" else np.float64
    if mode == "float32":
        t = t.astype(np.float32)
    c = np.asarray(b.obj["centre"], dtype=dtype)
    n = O + t[:, None] * D - c
    if mode == "naive":
        return t0, t1, _naive(D, n / np.sqrt(b.obj["r2"]))
    return t0, t1, cf.reflect(D, cf.unit(n))


def sphere_bounded(b: Workload) -> tuple:
    """Sure roots, then the reflection there."""
    (t0, t1), certain = sphere.bounded(b)
    t = first_ahead(t0, t1)
    form = b.shape.bounded()
    O, D = bv(b.O), bv(b.D)
    ok = ~np.isnan(t)
    R = np.full((len(t), 3), np.nan)
    if ok.any():
        tb = cb.Bounded(t[ok], 0.0)
        P = O[ok] + D[ok].scale(tb)
        _, _, nl, Rb, sure = cb.reflect(D[ok], form.normals(P, None))
        R[ok] = Rb.values()
        certain = certain.copy()
        certain[ok] &= sure
    return (t0, t1, R), certain


def _sphere_codes(vals: tuple, b: Workload) -> tuple:
    t0, t1, R = vals
    status, first = sphere.status_first(t0, t1)
    code = np.where((status == 0) | (first == 2), 0, 10 * status + first)
    return code.astype(int), np.where((code == 0)[:, None], np.nan, R)


def _sphere_exact(o, d, obj) -> tuple:
    """Reflection at the first hit ahead: code 0 when there is none, else the sphere's code."""
    code, roots = sphere.exact_roots(o, d, obj)
    if code == 0 or code % 10 == 2:
        return 0, [math.nan] * 3
    t = roots[code % 10]
    rel = [
        mpmath.mpf(float(x)) + t * float(v) - float(c)
        for x, v, c in zip(o, d, obj["centre"], strict=True)
    ]
    norm = mpmath.sqrt(sum(x * x for x in rel))
    unit = [x / norm for x in rel]
    dd = mpmath.sqrt(sum(mpmath.mpf(float(x)) ** 2 for x in d))
    light = [-mpmath.mpf(float(x)) / dd for x in d]
    return code, mirror(unit, light)


def _sphere_peer(o, d, obj) -> tuple:
    found = sphere.peer_roots(o, d, obj)
    if found is None or found[0] % 10 == 2:
        return 0, [math.nan] * 3
    code, roots = found
    m = mpmath.mpf
    t = roots[code % 10]
    rel = [m(x) + t * m(v) - m(c) for x, v, c in zip(o, d, obj["centre"], strict=True)]
    return code, mirror(munit(rel), munit([-m(x) for x in d]))


def _sphere_solution_codes(r: ReflectResult) -> tuple[int, list[float]]:
    """0 when nothing is ahead, else the sphere's code (entering: n·L > 0; leaving: n·L < 0)."""
    if r.reflected is None:
        return 0, [math.nan] * 3
    first = 0 if sign(r.n_dot_l) >= 0 else 1
    code = 10 * (1 if r.grazing else 2) + first
    return code, [float(sp.N(c, 20)) for c in r.reflected]


def _sphere_hard() -> list[dict]:
    q = sp.Rational
    return [
        {
            "ray": Ray(Vec3(q(7, 10), q(2, 10), -5), Vec3(0, 0, 1)),
            "sphere": Sphere(Vec3(0, 0, 0), 1),
        }
    ]


REFLECT_SPHERE = StudyKind(
    name="reflect-sphere",
    exact_shape=sphere.shape,
    random=sphere.random,
    big_obj=sphere.big_obj,
    floats=_sphere_floats,
    bounded=sphere_bounded,
    codes=_sphere_codes,
    exact=_sphere_exact,
    peer=_sphere_peer,
    unit_values=True,
    from_problem=sphere.from_problem,
    to_problem=sphere.to_problem,
    solution_codes=_sphere_solution_codes,
    hard=_sphere_hard,
)
