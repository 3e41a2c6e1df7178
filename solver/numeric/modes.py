"""One problem in any mode: 'exact' (the core engine), 'float' (float64, stable formulas) or
'adaptive' (float64 with rigorous bounds, and the exact engine wherever a decision is too close).

Every mode returns a core :class:`~solver.core.results.Solution` with the core result classes.
In 'float' and 'adaptive' the numbers are sympy ``Float``s holding the double exactly (never
python floats: the core would turn those into exact rationals); face values stay the box's
exact values, since they name a face rather than measure anything. When 'adaptive' falls back,
the result is the exact engine's, exact values and all, and the working says so first.

The derivation of a float or adaptive solution starts with one of these steps (the wording is
in ``templates/steps*.toml``):

- ``mode-float``: solved in float64 with the stable formulas; the lines give the values.
- ``mode-adaptive``: solved in float64 with a rigorous bound ``bound``; every decision is certain.
- ``mode-adaptive-fallback-<reason>``: the floats could not decide; the exact working follows.
  Reasons: tangent, first-root, ahead, parallel, slab, face, touch, grazing.
"""

# ruff: noqa: E741 - O and D are origins and directions, as in kernels.py
from __future__ import annotations

from typing import Any

import numpy as np
import sympy as sp

from ..core import (
    Hit,
    PlaneResult,
    ReflectResult,
    Solution,
    SphereResult,
    Vec3,
    reflect_direction,
    reflect_off_sphere,
    solve_box,
    solve_plane,
    solve_sphere,
)
from ..core.derivation import Derivation, Step, Working
from ..core.exact import T
from ..core.results import BoxEvent, BoxResult, Face
from ..core.working import Dot, Sym, eq
from . import adaptive, kernels
from .bounded import Bounded, BVec, to_float

MODES = ("exact", "float", "adaptive")
KINDS = ("plane", "box", "sphere", "reflect", "reflect-sphere")
REASONS = ("tangent", "first-root", "ahead", "parallel", "slab", "face", "touch", "grazing")

_P, _R, _N = Sym("P", vector=True), Sym("R", vector=True), Sym("n", vector=True)
_NV = Dot(_N, Sym("v", vector=True))  # printed n·v, or n.v in --plain
_NL = Dot(_N, Sym("L", vector=True))


def F(x: float) -> sp.Float:
    """A double as a sympy Float holding exactly that double."""
    return sp.Float(float(x), 17)


def _fvec(v: np.ndarray) -> Vec3:
    return Vec3(*(F(c) for c in np.asarray(v).reshape(3)))


def floats(v: Vec3) -> np.ndarray:
    """The doubles nearest a vector's exact components, as a (1, 3) array."""
    return np.array([[to_float(c)[0] for c in v]])


def bvec(v: Vec3) -> BVec:
    """A vector as one bounded ray-row: doubles nearest the exact values, and their errors."""
    pairs = [to_float(c) for c in v]
    return BVec(*(Bounded(np.array([f]), np.array([e])) for f, e in pairs))


def bscalar(x: sp.Expr) -> Bounded:
    f, e = to_float(x)
    return Bounded(np.array([f]), np.array([e]))


def _title(kind: str, problem: dict[str, Any]) -> Working:
    """The same title as the exact working: a mirror plane, or only its normal."""
    key = "reflect-normal" if kind == "reflect" and problem.get("mirror") is None else kind
    return Working(key, **problem)


def _exact(kind: str, problem: dict[str, Any]) -> Solution:
    if kind == "plane":
        return solve_plane(problem["ray"], problem["plane"])
    if kind == "box":
        return solve_box(problem["ray"], problem["box"])
    if kind == "sphere":
        return solve_sphere(problem["ray"], problem["sphere"])
    if kind == "reflect":
        if problem.get("mirror") is not None:
            return reflect_direction(problem["direction"], mirror=problem["mirror"])
        return reflect_direction(problem["direction"], normal=problem["normal"])
    if kind == "reflect-sphere":
        return reflect_off_sphere(problem["ray"], problem["sphere"])
    raise ValueError(f"unknown kind of problem {kind!r}; use one of {', '.join(KINDS)}")


def solve_in_mode(kind: str, problem: dict[str, Any], mode: str) -> Solution:
    """Solve ``problem`` (core entities, as in ``Solution.problem``) of ``kind`` in ``mode``."""
    if mode not in MODES:
        raise ValueError(f"unknown mode {mode!r}; use one of {', '.join(MODES)}")
    if kind not in KINDS:
        raise ValueError(f"unknown kind of problem {kind!r}; use one of {', '.join(KINDS)}")
    if mode == "exact":
        return _exact(kind, problem)
    if kind == "reflect" and problem.get("normal") is None:
        problem = {**problem, "normal": problem["mirror"].normal}
    solver = _FLOAT[kind] if mode == "float" else _ADAPTIVE[kind]
    return solver(problem)


def mode_info(solution: Solution) -> dict[str, Any]:
    """{'mode', 'fell_back', 'reason', 'bound'} read from a solution's first step, for --json."""
    first = solution.derivation.steps[0].key if solution.derivation.steps else ""
    if first == "mode-float":
        return {"mode": "float", "fell_back": False, "reason": None, "bound": None}
    if first == "mode-adaptive":
        bound = float(solution.derivation.steps[0].values["bound"])
        return {"mode": "adaptive", "fell_back": False, "reason": None, "bound": bound}
    if first.startswith("mode-adaptive-fallback-"):
        reason = first.removeprefix("mode-adaptive-fallback-")
        return {"mode": "adaptive", "fell_back": True, "reason": reason, "bound": None}
    return {"mode": "exact", "fell_back": False, "reason": None, "bound": None}


def _done(kind: str, problem: dict, result: Any, key: str, lines: list, **values: Any):
    w = _title(kind, problem)
    w.step(key, *lines, **values)
    edge = _edge_case(result)
    if edge:  # say in words what the numbers mean when it is an edge case (R = v, n·v = 0)
        w.step(edge)
    return Solution(kind, problem, result, w.done())


def _edge_case(result: Any) -> str | None:
    """The exact engine's sentence for a float result's edge case, if it is one."""
    if isinstance(result, ReflectResult) and result.reflected is not None and result.grazing:
        return "reflect-grazing"
    if isinstance(result, PlaneResult) and result.status in ("parallel", "contained"):
        return f"plane-{result.status}"
    return None


def _fallback(kind: str, problem: dict, reason: str) -> Solution:
    """The exact engine's solution, its working led by the step that says why."""
    exact = _exact(kind, problem)
    steps = (Step(f"mode-adaptive-fallback-{reason}"), *exact.derivation.steps)
    d = Derivation(exact.derivation.key, exact.derivation.values, steps)
    return Solution(exact.kind, exact.problem, exact.result, d)


# --- results from floats ------------------------------------------------------------------


def _plane_lines(r: PlaneResult) -> list:
    lines = [eq(_NV, r.n_dot_v)]
    if r.hit:
        lines = [eq(T, r.hit.t), eq(_P, r.hit.point), *lines]
    return lines


def _sphere_lines(r: SphereResult) -> list:
    return [x for h in r.roots for x in (eq(T, h.t), eq(_P, h.point))]


def _box_lines(r: BoxResult) -> list:
    if r.entry is None:
        return []
    return [
        eq(Sym("t_in"), r.entry.t),
        eq(_P, r.entry.point),
        eq(Sym("t_out"), r.exit.t),
        eq(_P, r.exit.point),
    ]


def _reflect_lines(r: ReflectResult) -> list:
    if r.reflected is None:
        return []
    lines = [eq(_N, r.normal), eq(_NL, r.n_dot_l), eq(_R, r.reflected)]
    if r.hit:
        lines = [eq(T, r.hit.t), eq(_P, r.hit.point), *lines]
    return lines


def _hit(ray_o: np.ndarray, ray_d: np.ndarray, t: float) -> Hit:
    return Hit(F(t), _fvec(ray_o + t * ray_d))


# --- float mode ---------------------------------------------------------------------------


def _float_plane(problem: dict) -> Solution:
    ray, plane = problem["ray"], problem["plane"]
    o, d, n = floats(ray.origin), floats(ray.direction), floats(plane.normal)[0]
    k = to_float(plane.offset)[0]
    t = kernels.plane_hits(o, d, n, k)[0]
    nd = float(n @ d[0])
    if np.isnan(t):
        num = k - float(n @ o[0])
        contained = abs(num) <= kernels.gamma(5) * (abs(k) + float(np.abs(n) @ np.abs(o[0])))
        result = PlaneResult("contained" if contained else "parallel", F(nd))
    else:
        result = PlaneResult("hit", F(nd), _hit(o[0], d[0], t))
    return _done("plane", problem, result, "mode-float", _plane_lines(result))


def _float_box(problem: dict) -> Solution:
    ray, box = problem["ray"], problem["box"]
    o, d = floats(ray.origin), floats(ray.direction)
    lo, hi = floats(box.lo)[0], floats(box.hi)[0]
    t_in, t_out = (x[0] for x in kernels.box_hits(o, d, lo, hi))
    if np.isnan(t_in):
        result = BoxResult("miss")
    else:
        o, d = o[0], d[0]

        def faces(t: float, entering: bool) -> tuple[Face, ...]:
            out = []
            for i in range(3):
                if d[i] == 0:
                    continue
                first = (d[i] > 0) == entering
                value, face_value = (lo[i], box.lo[i]) if first else (hi[i], box.hi[i])
                if (value - o[i]) / d[i] == t:
                    out.append(Face(i, face_value))
            return tuple(out)

        entry = BoxEvent(F(t_in), _fvec(o + t_in * d), faces(t_in, True))
        exit_ = BoxEvent(F(t_out), _fvec(o + t_out * d), faces(t_out, False))
        result = BoxResult("touch" if t_in == t_out else "hit", entry, exit_)
    return _done("box", problem, result, "mode-float", _box_lines(result))


def _float_sphere_result(ray, sphere) -> tuple[SphereResult, np.ndarray, np.ndarray]:
    o, d, c = floats(ray.origin), floats(ray.direction), floats(sphere.centre)[0]
    t0, t1 = (x[0] for x in kernels.sphere_hits(o, d, c, to_float(sphere.r2)[0]))
    if np.isnan(t0):
        return SphereResult("miss"), o[0], d[0]
    if t0 == t1:
        return SphereResult("tangent", (_hit(o[0], d[0], t0),)), o[0], d[0]
    return SphereResult("two", (_hit(o[0], d[0], t0), _hit(o[0], d[0], t1))), o[0], d[0]


def _float_sphere(problem: dict) -> Solution:
    result, _, _ = _float_sphere_result(problem["ray"], problem["sphere"])
    return _done("sphere", problem, result, "mode-float", _sphere_lines(result))


def _float_reflect_result(d: np.ndarray, n_raw: np.ndarray, hit: Hit | None) -> ReflectResult:
    n = n_raw / np.sqrt(n_raw @ n_raw)
    light = -d / np.sqrt(d @ d)
    R = kernels.reflect_dirs(d[None], n[None])[0]
    return ReflectResult("reflected", _fvec(n), _fvec(light), F(n @ light), _fvec(R), hit)


def _float_reflect(problem: dict) -> Solution:
    d, n = floats(problem["direction"])[0], floats(problem["normal"])[0]
    result = _float_reflect_result(d, n, None)
    return _done("reflect", problem, result, "mode-float", _reflect_lines(result))


def _float_reflect_sphere(problem: dict) -> Solution:
    ray, sphere = problem["ray"], problem["sphere"]
    hits, o, d = _float_sphere_result(ray, sphere)
    first = hits.first_hit
    if first is None:
        result = ReflectResult("miss")
    else:
        t = float(first.t)
        c = floats(sphere.centre)[0]
        p = o + t * d
        result = _float_reflect_result(d, p - c, Hit(first.t, first.point))
    return _done("reflect-sphere", problem, result, "mode-float", _reflect_lines(result))


_FLOAT = {
    "plane": _float_plane,
    "box": _float_box,
    "sphere": _float_sphere,
    "reflect": _float_reflect,
    "reflect-sphere": _float_reflect_sphere,
}


# --- adaptive mode ------------------------------------------------------------------------


def _bound_of(*values: Bounded | BVec) -> sp.Float:
    worst = 0.0
    for v in values:
        parts = list(v) if isinstance(v, BVec) else [v]
        worst = max(worst, *(float(p.abs_bound().max()) for p in parts))
    return F(worst)


def _point(O: BVec, D: BVec, t: Bounded) -> BVec:
    return O + D.scale(t)


def _bhit(O: BVec, D: BVec, t: Bounded) -> tuple[Hit, BVec]:
    p = _point(O, D, t)
    return Hit(F(t.v[0]), _fvec(p.values())), p


def _adaptive_plane(problem: dict) -> Solution:
    ray, plane = problem["ray"], problem["plane"]
    O, D = bvec(ray.origin), bvec(ray.direction)
    got = adaptive.plane(O, D, bvec(plane.normal), bscalar(plane.offset))
    if not got.certain[0]:
        return _fallback("plane", problem, str(got.why[0]))
    hit, p = _bhit(O, D, got.t)
    result = PlaneResult("hit", F(got.n_dot_v.v[0]), hit)
    bound = _bound_of(got.t, got.n_dot_v, p)
    return _done("plane", problem, result, "mode-adaptive", _plane_lines(result), bound=bound)


def _adaptive_box(problem: dict) -> Solution:
    ray, box = problem["ray"], problem["box"]
    O, D = bvec(ray.origin), bvec(ray.direction)
    got = adaptive.box(O, D, bvec(box.lo), bvec(box.hi))
    if not got.certain[0]:
        return _fallback("box", problem, str(got.why[0]))
    if got.status[0] == "miss":
        return _done("box", problem, BoxResult("miss"), "mode-adaptive", [], bound=F(0.0))
    d = [c.v[0] for c in D]

    def event(t: Bounded, axis: int, entering: bool) -> tuple[BoxEvent, BVec]:
        first = (d[axis] > 0) == entering
        face = Face(axis, box.lo[axis] if first else box.hi[axis])
        p = _point(O, D, t)
        return BoxEvent(F(t.v[0]), _fvec(p.values()), (face,)), p

    entry, p_in = event(got.t_in, int(got.axis_in[0]), True)
    exit_, p_out = event(got.t_out, int(got.axis_out[0]), False)
    result = BoxResult("hit", entry, exit_)
    bound = _bound_of(got.t_in, got.t_out, p_in, p_out)
    return _done("box", problem, result, "mode-adaptive", _box_lines(result), bound=bound)


def _adaptive_sphere_hits(ray, sphere):
    O, D = bvec(ray.origin), bvec(ray.direction)
    got = adaptive.sphere(O, D, bvec(sphere.centre), bscalar(sphere.r2))
    return O, D, got


def _adaptive_sphere(problem: dict) -> Solution:
    O, D, got = _adaptive_sphere_hits(problem["ray"], problem["sphere"])
    if not got.certain[0]:
        return _fallback("sphere", problem, str(got.why[0]))
    if got.status[0] == "miss":
        return _done("sphere", problem, SphereResult("miss"), "mode-adaptive", [], bound=F(0.0))
    (h0, p0), (h1, p1) = _bhit(O, D, got.t0), _bhit(O, D, got.t1)
    result = SphereResult("two", (h0, h1))
    bound = _bound_of(got.t0, got.t1, p0, p1)
    return _done("sphere", problem, result, "mode-adaptive", _sphere_lines(result), bound=bound)


def _reflected(got: adaptive.ReflectFloats, hit: Hit | None) -> ReflectResult:
    return ReflectResult(
        "reflected",
        _fvec(got.normal.values()),
        _fvec(got.light.values()),
        F(got.n_dot_l.v[0]),
        _fvec(got.reflected.values()),
        hit,
    )


def _adaptive_reflect(problem: dict) -> Solution:
    got = adaptive.reflect(bvec(problem["direction"]), bvec(problem["normal"]))
    if not got.certain[0]:
        return _fallback("reflect", problem, str(got.why[0]))
    result = _reflected(got, None)
    bound = _bound_of(got.normal, got.light, got.n_dot_l, got.reflected)
    return _done("reflect", problem, result, "mode-adaptive", _reflect_lines(result), bound=bound)


def _adaptive_reflect_sphere(problem: dict) -> Solution:
    ray, sphere = problem["ray"], problem["sphere"]
    O, D, got = _adaptive_sphere_hits(ray, sphere)
    if not got.certain[0]:
        return _fallback("reflect-sphere", problem, str(got.why[0]))
    first = None
    if got.status[0] == "two":
        first = got.t0 if got.t0.v[0] >= 0 else got.t1 if got.t1.v[0] >= 0 else None
    if first is None:
        result = ReflectResult("miss")
        return _done("reflect-sphere", problem, result, "mode-adaptive", [], bound=F(0.0))
    hit, p = _bhit(O, D, first)
    refl = adaptive.reflect(D, p - bvec(sphere.centre))
    if not refl.certain[0]:
        return _fallback("reflect-sphere", problem, str(refl.why[0]))
    result = _reflected(refl, hit)
    bound = _bound_of(first, p, refl.normal, refl.light, refl.n_dot_l, refl.reflected)
    lines = _reflect_lines(result)
    return _done("reflect-sphere", problem, result, "mode-adaptive", lines, bound=bound)


_ADAPTIVE = {
    "plane": _adaptive_plane,
    "box": _adaptive_box,
    "sphere": _adaptive_sphere,
    "reflect": _adaptive_reflect,
    "reflect-sphere": _adaptive_reflect_sphere,
}
