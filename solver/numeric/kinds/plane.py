"""The study's plane: rays against a plane n·p = k (its float forms are the shape's own)."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import math

import mpmath
import numpy as np
import sympy as sp

from ...core import Plane, Ray, Vec3
from ...core.exact import sign
from ...core.results import PlaneResult
from ...modes import floats as doubles
from .draw import eps, scale, unit
from .entry import StudyKind, Workload, bv, float_inputs
from .exactnum import exact_tuple, fdot, fr, ray_doubles, vec
from .exactnum import sign as xsign


def _shape(obj: dict) -> Plane:
    return Plane(exact_tuple(obj["normal"]), 0, sp.Rational(float(obj["offset"])))


def _random(rng: np.random.Generator, per: int, spread) -> tuple:
    n = rng.normal(size=3)
    O = spread((per, 3))
    target = spread((per, 3))
    return O, target, {"normal": n, "offset": float(spread(()))}


def _floats(b: Workload, mode: str) -> tuple:
    if mode == "naive":
        return b.shape.floats().naive(b.O, b.D)
    form, O, D = float_inputs(b, mode)
    return (form.hits(O, D).t[:, 0],)


def _bounded(b: Workload) -> tuple:
    h = b.shape.bounded().hits(bv(b.O), bv(b.D))
    return (h.t.v[:, 0],), h.certain


def _codes(vals: tuple, b: Workload) -> tuple:
    (t,) = vals
    nd = b.D @ np.asarray(b.obj["normal"], dtype=np.float64)
    code = np.where(np.isnan(t), 0, 10 * np.sign(nd) + np.sign(np.nan_to_num(t)) + 2)
    return code.astype(int), t[:, None]


def _exact(o, d, obj) -> tuple:
    nd = fdot(obj["normal"], d)
    if nd == 0:
        return 0, [math.nan]
    t = (fr(obj["offset"]) - fdot(obj["normal"], o)) / nd
    return 10 * xsign(nd) + xsign(t) + 2, [t]


def _peer(o, d, obj) -> tuple:
    m = mpmath.mpf
    n = [m(x) for x in obj["normal"]]
    nd = sum(x * m(y) for x, y in zip(n, d, strict=True))
    if nd == 0:
        return 0, [math.nan]
    t = (m(obj["offset"]) - sum(x * m(y) for x, y in zip(n, o, strict=True))) / nd
    return 10 * xsign(nd) + xsign(t) + 2, [+t]


def _from_problem(problem: dict) -> tuple:
    pl = problem["plane"]
    obj = {"normal": doubles(pl.normal)[0], "offset": float(sp.N(pl.offset, 20))}
    return (*ray_doubles(problem), obj)


def _to_problem(b: Workload, i: int) -> dict:
    ray = Ray(vec(b.O[i]), vec(b.D[i]))
    return {"ray": ray, "plane": Plane(vec(b.obj["normal"]), 0, sp.Rational(b.obj["offset"]))}


def _solution_codes(r: PlaneResult) -> tuple[int, list[float]]:
    if r.hit is None:
        return 0, [math.nan]
    return 10 * sign(r.n_dot_v) + sign(r.hit.t) + 2, [float(sp.N(r.hit.t, 20))]


def _hard() -> list[dict]:
    q = sp.Rational
    return [
        {
            "ray": Ray(Vec3(0, 0, 0), Vec3(q(1, 10), q(2, 10), q(-3, 10))),
            "plane": Plane(Vec3(1, 1, 1), 0, 1),
        }
    ]


def _sympy_plane(p: dict):
    """The plane problem in sympy.geometry (about 0.5 s a problem)."""
    from sympy.geometry import Line3D, Point3D
    from sympy.geometry import Plane as GPlane

    ray, plane = p["ray"], p["plane"]
    o, d, n = ray.origin, ray.direction, plane.normal
    k = plane.offset
    i = max(range(3), key=lambda j: abs(n[j]))
    point = [0, 0, 0]
    point[i] = k / n[i]
    return GPlane(Point3D(*point), normal_vector=tuple(n)).intersection(
        Line3D(Point3D(*o), direction_ratio=tuple(d))
    )


def _near_ties(rng: np.random.Generator, n: int) -> tuple:
    """Directions almost in the plane, half of them from origins a hair from it."""
    s = scale(rng)
    normal = rng.normal(size=3)
    offset = float(rng.normal() * s)
    u = unit(normal)
    in_plane = unit(np.cross(u, rng.normal(size=(n, 3))))
    d = in_plane + eps(rng, n)[:, None] * u  # almost parallel
    foot = u * offset / np.linalg.norm(normal) + np.cross(u, rng.normal(size=(n, 3))) * s
    height = np.where(rng.random(n) < 0.5, eps(rng, n) * s, rng.normal(size=n) * s)
    O = foot + height[:, None] * u
    return O, d, {"normal": normal, "offset": offset}


PLANE = StudyKind(
    name="plane",
    exact_shape=_shape,
    random=_random,
    big_obj=None,
    floats=_floats,
    bounded=_bounded,
    codes=_codes,
    exact=_exact,
    peer=_peer,
    unit_values=False,
    from_problem=_from_problem,
    to_problem=_to_problem,
    solution_codes=_solution_codes,
    hard=_hard,
    geometry=_sympy_plane,
    near_ties=_near_ties,
)
