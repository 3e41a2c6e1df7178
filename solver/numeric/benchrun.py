"""The runs of ``raysolve bench``: every kind, mode and workload, measured in one go."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from functools import cache

import numpy as np
import sympy as sp

from ..core import Box, Plane, Ray, Sphere, Vec3, reflect_off_sphere
from ..core.exact import sign
from ..core.results import BoxResult, PlaneResult, ReflectResult, Solution, SphereResult
from ..modes import floats, mode_info, solve_in_mode
from . import benchcompiled, study
from .study import Batch, Row
from .study import best_seconds as _best

FLOAT_MODES = ("f64 stable", "f64 naive", "f32 stable")
_RAW = {"f64 stable": "stable", "f64 naive": "naive", "f32 stable": "float32"}


def codes_from_solution(sol: Solution) -> tuple[int, list[float]]:
    """A solution's decisions and numbers in the form of :func:`study._exact_one`."""
    r = sol.result
    if isinstance(r, PlaneResult):
        if r.hit is None:
            return 0, [math.nan]
        return 10 * sign(r.n_dot_v) + sign(r.hit.t) + 2, [float(sp.N(r.hit.t, 20))]
    if isinstance(r, BoxResult):
        if r.entry is None:
            return 0, [math.nan, math.nan]
        status = 1 if r.status == "touch" else 2
        ts = [float(sp.N(r.entry.t, 20)), float(sp.N(r.exit.t, 20))]
        faces = sum(
            scale * (e.faces[0].axis if len(e.faces) == 1 else 3)
            for e, scale in ((r.entry, 100), (r.exit, 1000))
        )
        return 10 * status + sign(r.entry.t) + 2 + faces, ts
    if isinstance(r, SphereResult):
        if not r.roots:
            return 0, [math.nan, math.nan]
        ts = [float(sp.N(h.t, 20)) for h in r.roots]
        first = next((i for i, h in enumerate(r.roots) if sign(h.t) >= 0), 2)
        return 10 * (2 if len(ts) == 2 else 1) + first, (ts * 2)[:2]
    if isinstance(r, ReflectResult) and sol.kind == "reflect-sphere":
        # as reference._exact_reflect_sphere: 0 when nothing ahead, else the sphere's code
        if r.reflected is None:
            return 0, [math.nan] * 3
        first = 0 if sign(r.n_dot_l) >= 0 else 1  # entering: n·L > 0; leaving: n·L < 0
        code = 10 * (1 if r.grazing else 2) + first
        return code, [float(sp.N(c, 20)) for c in r.reflected]
    if isinstance(r, ReflectResult):
        return sign(r.n_dot_l), [float(sp.N(c, 20)) for c in r.reflected]
    raise TypeError(type(r).__name__)


def _batch_of(kind: str, problem: dict) -> Batch:
    """One problem as a one-ray batch of the doubles nearest its exact inputs."""
    if kind == "reflect":
        n = floats(problem["normal"])[0]
        return Batch(
            kind, np.zeros((1, 3)), floats(problem["direction"]), {"normal": n / np.sqrt(n @ n)}
        )
    O, D = floats(problem["ray"].origin), floats(problem["ray"].direction)  # noqa: E741
    if kind == "plane":
        pl = problem["plane"]
        obj = {"normal": floats(pl.normal)[0], "offset": float(sp.N(pl.offset, 20))}
    elif kind == "box":
        obj = {"lo": floats(problem["box"].lo)[0], "hi": floats(problem["box"].hi)[0]}
    else:
        s = problem["sphere"]
        obj = {"centre": floats(s.centre)[0], "r2": float(sp.N(s.r2, 20))}
    return Batch(kind, O, D, obj)


def _entities(b: Batch, i: int) -> dict:
    """Problem i of a random batch as exact core entities (the doubles, exactly)."""

    def v(a) -> Vec3:
        return Vec3(*(sp.Rational(float(x)) for x in a))

    if b.kind == "reflect":
        return {"direction": v(b.D[i]), "mirror": None, "normal": v(b.obj["normal"])}
    ray = Ray(v(b.O[i]), v(b.D[i]))
    if b.kind == "plane":
        return {"ray": ray, "plane": Plane(v(b.obj["normal"]), 0, sp.Rational(b.obj["offset"]))}
    if b.kind == "box":
        return {"ray": ray, "box": Box(v(b.obj["lo"]), v(b.obj["hi"]))}
    return {"ray": ray, "sphere": Sphere(v(b.obj["centre"]), sp.Rational(b.obj["r2"]))}


def notes_problems(kind: str) -> list[dict]:
    return [sol.problem for sol in _notes_solutions() if sol.kind == kind]


@cache
def _notes_solutions() -> tuple[Solution, ...]:
    """The catalogue's problems of the study's kinds, solved once for every kind's rows."""
    from ..catalogue import catalogue

    return tuple(ex.solve() for ex in catalogue().values() if ex.kind in study.KINDS)


def hard_problems(kind: str) -> list[dict]:
    """The issue's eight hard cases, by kind (case 8 gives the reflect problem at its hit)."""
    q = sp.Rational
    unit_box = Box(Vec3(0, 0, 0), Vec3(1, 1, 1))
    unit_sphere = Sphere(Vec3(0, 0, 0), 1)
    if kind == "sphere":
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
    if kind == "box":
        face = Box(
            Vec3(q(3223, 1000), q(241, 1000), q(2119, 1000)),
            Vec3(q(3225, 1000), q(243, 1000), q(2121, 1000)),
        )
        return [
            {
                "ray": Ray(Vec3(q(3225, 1000), q(243, 1000), q(2221, 1000)), Vec3(0, 0, -1)),
                "box": face,
            },
            {"ray": Ray(Vec3(q(1, 2), -1, q(1, 2)), Vec3(0, 1, 0)), "box": unit_box},
            {"ray": Ray(Vec3(-1, 0, q(1, 2)), Vec3(1, 1, 0)), "box": unit_box},
        ]
    if kind == "reflect-sphere":
        return [{"ray": Ray(Vec3(q(7, 10), q(2, 10), -5), Vec3(0, 0, 1)), "sphere": unit_sphere}]
    if kind == "plane":
        return [
            {
                "ray": Ray(Vec3(0, 0, 0), Vec3(q(1, 10), q(2, 10), q(-3, 10))),
                "plane": Plane(Vec3(1, 1, 1), 0, 1),
            }
        ]
    mirror = reflect_off_sphere(
        Ray(Vec3(q(7, 10), q(2, 10), -5), Vec3(0, 0, 1)), Sphere(Vec3(0, 0, 0), 1)
    )
    n = mirror.result.normal
    return [
        {"direction": Vec3(0, 0, 1), "mirror": None, "normal": n},
        {
            "direction": Vec3(1, q(1, 10**12), 0),
            "mirror": None,
            "normal": Vec3(0, 1, 0),
        },  # near-grazing
    ]


def _median(xs: list[float]) -> float | None:
    return float(np.median(xs)) if xs else None


def _score(
    kind: str, codes: list[int], values: list[list[float]], ref_codes: list[int], ref_values
) -> tuple[float, int]:
    codes_a, ref_a = np.array(codes), np.array(ref_codes)
    same = codes_a == ref_a
    err = study.rel_errors(
        np.array(values, dtype=float), np.array(ref_values, dtype=float), same, kind
    )
    return err, int((~same).sum())


def problem_rows(
    kind: str, workload: str, problems: list[dict], geometry: bool = True
) -> Iterator[Row]:
    """Rows for a list of exact problems (the notes', the hard cases); ``geometry``: also
    time sympy.geometry's plane intersection (about 0.5 s a problem), once each."""
    exact = [solve_in_mode(kind, p, "exact") for p in problems]
    ref = [codes_from_solution(s) for s in exact]
    ref_c, ref_v = [c for c, _ in ref], [v for _, v in ref]
    n = len(problems)
    t_exact = [_best(lambda p=p: solve_in_mode(kind, p, "exact"), 2, cold=True) for p in problems]
    yield Row(kind, "exact", workload, _median(t_exact), None, 0.0, 0, n)
    if kind == "plane" and geometry:
        yield Row(
            kind,
            "sympy.geometry",
            workload,
            _median([_best(lambda p=p: _sympy_plane(p), 1, cold=True) for p in problems]),
            None,
            None,
            None,
            n,
        )
    for mode, label in (("adaptive", "adaptive"), ("float", "f64 (solve)")):
        sols = [solve_in_mode(kind, p, mode) for p in problems]
        got = [codes_from_solution(s) for s in sols]
        err, wrong = _score(kind, [c for c, _ in got], [v for _, v in got], ref_c, ref_v)
        times = [_best(lambda p=p, m=mode: solve_in_mode(kind, p, m), cold=True) for p in problems]
        falls = sum(mode_info(s)["fell_back"] for s in sols) if mode == "adaptive" else None
        yield Row(kind, label, workload, _median(times), None, err, wrong, n, falls)
    for label in FLOAT_MODES:
        got = []
        times = []
        for p in problems:
            b = _batch_of(kind, p)
            codes, vals = study._codes(kind, study.float_mode(_RAW[label], b), b)
            got.append((int(codes[0]), list(vals[0])))
            times.append(_best(lambda b=b, m=_RAW[label]: study.float_mode(m, b)))
        err, wrong = _score(kind, [c for c, _ in got], [v for _, v in got], ref_c, ref_v)
        yield Row(kind, label, workload, _median(times), None, err, wrong, n)


def _sympy_plane(p: dict):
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


def random_rows(
    kind: str,
    problems: int,
    rays: int,
    rng: np.random.Generator,
    tick: Callable[[], None],
    sample: int = 10,
    geometry: bool = True,
    repeats: int = 3,
) -> Iterator[Row]:
    """Rows for the random workload, and rays per second over ``rays`` rays. The engines that
    take milliseconds a problem (exact, sympy.geometry, one-problem adaptive and float) are
    timed on ``sample`` of the problems, sympy.geometry (about 0.5 s each) on a third of them,
    each the best of ``repeats`` runs from cold."""
    batches = study.random_batches(kind, problems, rng)
    ref = [study.exact_reference(b) for b in batches]
    tick()
    ref_c = np.concatenate([c for c, _ in ref])
    ref_v = np.concatenate([v for _, v in ref])
    n = len(ref_c)
    big = study.big_batch(kind, rays, rng)
    sample = [_entities(b, 0) for b in batches[:sample]]
    t_exact = [_best(lambda p=p: solve_in_mode(kind, p, "exact"), 1, cold=True) for p in sample]
    yield Row(kind, "exact", "random", _median(t_exact), None, 0.0, 0, len(sample))
    if kind == "plane" and geometry:
        few = sample[: max(1, len(sample) // 3)]
        t_geo = [_best(lambda p=p: _sympy_plane(p), 1, cold=True) for p in few]
        yield Row(kind, "sympy.geometry", "random", _median(t_geo), None, None, None, len(few))
    tick()
    # adaptive: vectorised floats with bounds; uncertain rays take the exact reference
    codes, vals, falls = [], [], 0
    for b, (rc, rv) in zip(batches, ref, strict=True):
        out, certain = study.adaptive_mode(b)
        c, v = study._codes(kind, out, b)
        c = np.where(certain, c, rc)
        v = np.where(certain[:, None], v, rv)
        falls += int((~certain).sum())
        codes.append(c)
        vals.append(v)
    c, v = np.concatenate(codes), np.concatenate(vals)
    same = c == ref_c
    per = [
        _best(lambda p=p: solve_in_mode(kind, p, "adaptive"), repeats, cold=True) for p in sample
    ]
    rates = study.rays_per_second(
        {
            "adaptive": lambda: study.blocked_adaptive(big),
            **{label: lambda m=_RAW[label]: study.float_mode(m, big) for label in FLOAT_MODES},
            **benchcompiled.paths(kind, big),  # numba's sphere kernel, when installed
        },
        rays,
    )
    yield Row(
        kind,
        "adaptive",
        "random",
        _median(per),
        rates["adaptive"],
        study.rel_errors(v, ref_v, same, kind),
        int((~same).sum()),
        n,
        falls,
    )
    tick()
    per_float = [
        _best(lambda p=p: solve_in_mode(kind, p, "float"), repeats, cold=True) for p in sample
    ]
    for label in FLOAT_MODES:
        codes, vals = [], []
        for b in batches:
            cc, vv = study._codes(kind, study.float_mode(_RAW[label], b), b)
            codes.append(cc)
            vals.append(vv)
        c, v = np.concatenate(codes), np.concatenate(vals)
        same = c == ref_c
        one = _batch_of_first(batches[0])
        t1 = _best(lambda m=_RAW[label], one=one: study.float_mode(m, one), 5)
        yield Row(
            kind,
            label,
            "random",
            t1,
            rates[label],
            study.rel_errors(v, ref_v, same, kind),
            int((~same).sum()),
            n,
        )
        tick()
    yield from benchcompiled.rows(kind, batches, ref_c, ref_v, rates)
    yield Row(kind, "f64 (solve)", "random", _median(per_float), None, None, None, len(sample))
    few = min(10, len(batches[0].O))
    mp_err, mp_wrong = study.mp_errors(kind, batches[0], few)
    mp_times = [
        _best(lambda o=o, d=d: study.mp_solve(kind, o, d, batches[0].obj))
        for o, d in zip(batches[0].O[:few], batches[0].D[:few], strict=True)
    ]
    yield Row(kind, "mpmath 50d", "random", _median(mp_times), None, mp_err, mp_wrong, few)


def _batch_of_first(b: Batch) -> Batch:
    return Batch(b.kind, b.O[:1], b.D[:1], b.obj)
