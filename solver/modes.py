"""One problem in the arithmetic a mode chooses: 'float' (float64, the stable formulas) or
'adaptive' (float64 with rigorous bounds, and the exact engine wherever a decision is too close).

The shape computes in that arithmetic (its ``floats()`` or ``bounded()`` form) and the answer
comes back as the same :class:`~solver.core.crossings.Crossings` the exact engine gives, with
sympy ``Float`` values holding the doubles exactly; the result and the conclusion sentences
are then the shape's own, as in exact mode. Nothing is solved twice: the exact engine runs only
when adaptive falls back, and then alone.

The working starts with one step (the words are in ``templates/steps-modes.toml``):
``mode-float``, ``mode-adaptive`` (with the ``bound``), or ``mode-adaptive-fallback-<reason>``
followed by the exact working. Reasons: tangent, first-root, ahead, parallel, slab, face,
touch, part, grazing.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from typing import Any

import numpy as np
import sympy as sp

from . import problems, registry
from .core import Ray, ReflectResult, Solution, Vec3
from .core.bounded import Bounded, bvec
from .core.crossings import Crossing, Crossings, Line, Start, where
from .core.derivation import Derivation, Step, Working
from .core.exact import T
from .core.floats import EVENTS, LINES
from .core.results import Hit
from .core.working import Dot, Scaled, Sym, eq
from .errors import RaysolveError
from .problems import Family, solve_exact

MODES = ("exact", "float", "adaptive")
REASONS = ("tangent", "first-root", "ahead", "parallel", "slab", "face", "touch", "part", "grazing")
# a float decision within the rounding (the float forms' ``why``): float's best guess, said so
UNCERTAIN = (
    *("parallel", "along", "tangent", "rim", "cap-plane", "ahead", "edge", "slab", "touch"),
    "shallow",
    "nearest",
)
_P, _R, _N = Sym("P", vector=True), Sym("R", vector=True), Sym("n", vector=True)
_NL = Dot(_N, Sym("L", vector=True))


def F(x: float) -> sp.Float:
    """A double as a sympy Float holding exactly that double."""
    return sp.Float(float(x), 17)


def fvec(v) -> Vec3:
    return Vec3(*(F(c) for c in np.asarray(v, dtype=np.float64).reshape(3)))


def floats(v: Vec3) -> np.ndarray:
    """The doubles nearest a vector's exact components, as a (1, 3) array."""
    return bvec(v).values()


def solve_in_mode(kind: str, problem: dict[str, Any], mode: str) -> Solution:
    """Solve ``problem`` (entities, as in ``Solution.problem``) of ``kind`` in ``mode``."""
    if mode not in MODES:
        raise ValueError(f"unknown mode {mode!r}; use one of {', '.join(MODES)}")
    family = problems.of(kind).family
    if mode == "exact" or family is Family.NORMAL:  # a normal has no decision for floats
        return solve_exact(kind, problem)
    return _BY_FAMILY[family](kind, problem, mode)


def mode_info(solution: Solution) -> dict[str, Any]:
    """{'mode', 'fell_back', 'reason', 'bound'} read from a solution's first step, for --json."""
    steps = solution.derivation.steps
    first = steps[0] if steps else Step("")
    if first.key == "mode-float":
        near = [s.key.removeprefix("mode-float-uncertain-") for s in steps[1:2]]
        near = [k for k in near if k in UNCERTAIN]
        return {
            "mode": "float",
            "fell_back": False,
            "reason": None,
            "bound": None,
            "uncertain": near,
        }
    if first.key in ("mode-adaptive", "mode-adaptive-intervals"):
        bits = first.values.get("bits")
        rung = {"rung": f"interval-{bits}"} if bits else {}  # decided by a finer rung
        return {
            "mode": "adaptive",
            "fell_back": False,
            "reason": None,
            "bound": float(first.values["bound"]),
            **rung,
        }
    if first.key.startswith("mode-adaptive-fallback-"):
        reason = first.key.removeprefix("mode-adaptive-fallback-")
        return {"mode": "adaptive", "fell_back": True, "reason": reason, "bound": None}
    return {"mode": "exact", "fell_back": False, "reason": None, "bound": None}


def fallback(kind: str, problem: dict, reason: str) -> Solution:
    """The exact engine's solution, its working led by the step that says why."""
    exact = solve_exact(kind, problem)
    steps = (Step(f"mode-adaptive-fallback-{reason}"), *exact.derivation.steps)
    d = Derivation(exact.derivation.key, exact.derivation.values, steps)
    return Solution(exact.kind, exact.problem, exact.result, d)


# --- crossings in floats ------------------------------------------------------------------


def _rays(ray: Ray, mode: str):
    if mode == "float":
        return floats(ray.origin), floats(ray.direction)
    return bvec(ray.origin), bvec(ray.direction)


def found_in(shape, ray: Ray, mode: str) -> tuple[Crossings | None, str, float]:
    """The shape's crossings with the ray in ``mode`` ('float' or 'adaptive'); the reason when
    adaptive cannot certify them (then None), or when a float decision was within the rounding
    (the crossings are float's best guess); and the largest bound on a value (adaptive)."""
    O, D = _rays(ray, mode)
    make = getattr(shape, "floats" if mode == "float" else "bounded", None)
    if make is None:  # a shape added without its float forms (docs/adding-a-shape.md)
        raise RaysolveError(f"a {shape.kind} has no {mode} form: solve it with --mode exact")
    h = make().hits(O, D)
    if mode == "adaptive" and not h.certain[0]:
        return None, str(h.why[0]), 0.0
    near = str(h.why[0]) if mode == "float" and h.why is not None else ""
    t = h.t if mode == "float" else h.t.v
    items, worst = [], 0.0
    for j in range(t.shape[1]):
        if h.event[0, j] < 0:
            continue
        if mode == "float":
            point = O[0] + t[0, j] * D[0]
        else:
            tb = Bounded(h.t.v[:, j], h.t.e[:, j])
            p = O + D.scale(tb)
            point = p.values()[0]
            worst = max(worst, float(tb.abs_bound()[0]), float(p.bounds().max()))
        part = shape_part(shape, int(h.part[0, j]))
        event = EVENTS[h.event[0, j]]
        items.append(Crossing(F(t[0, j]), fvec(point), event, part, where(F(t[0, j]))))
    line = LINES[h.line[0]]
    along = None
    if line is Line.ALONG:  # the stretch in the surface: between its ends, or all of the line
        along = (items[0].t, items[-1].t) if items else (-sp.oo, sp.oo)
    start = start_of(shape, line, items)
    return Crossings(shape.kind, line, tuple(items), start, along), near, worst


def shape_part(shape, code: int) -> tuple:
    """A float form's part code as the exact part: a box's faces, a cylinder's parts."""
    decode = getattr(shape, "part_of", None)
    return decode(code) if decode else ()


def start_of(shape, line: Line, items: list[Crossing]) -> Start | None:
    """Where the ray starts, from the crossings of a convex solid (None for a surface)."""
    if not getattr(shape, "solid", False):
        return None
    signs = [int(np.sign(float(c.t))) for c in items]
    if 0 in signs or (line is Line.ALONG and not items):  # on the surface (a tube: all of it)
        return Start.ON
    if line is Line.ALONG and len(signs) == 2 and signs[0] < 0 < signs[1]:
        return Start.ON
    return Start.INSIDE if signs and signs[0] < 0 < signs[-1] else Start.OUTSIDE


def _title(kind: str, problem: dict) -> Working:
    return Working(problems.of(kind).title(problem), **problem)


def _lines(found: Crossings) -> list:
    return [x for c in found.items for x in (eq(T, c.t), eq(_P, c.point))]


def _intersect(kind: str, problem: dict, mode: str) -> Solution:
    shape, ray = problem[kind], problem["ray"]
    found, why, bound = found_in(shape, ray, mode)
    bits = 0
    if found is None:  # float64's bounds cannot decide: intervals at 106, 212, 424 bits
        from .ladder import crossings

        finer = crossings(shape, ray, shape_part, start_of)
        if finer is None:
            return fallback(kind, problem, why)
        found, bound, bits = finer
    w = _title(kind, problem)
    result = shape.result(ray, found)
    if mode == "float":
        w.step("mode-float", *_lines(found))
        if why:
            w.step(f"mode-float-uncertain-{why}")
    elif bits:
        w.step("mode-adaptive-intervals", *_lines(found), bound=F(bound), bits=bits)
    else:
        w.step("mode-adaptive", *_lines(found), bound=F(bound))
    registry.of(shape).conclude(w, ray, shape, result)
    return Solution(kind, problem, result, w.done())


# --- reflection ---------------------------------------------------------------------------


def _reflected(D, N, mode: str):
    """(n, L, n·L, R, certain, bound) in ``mode``, from one direction and one normal."""
    from .core import bounded as cb
    from .core import floats as cf

    if mode == "float":
        n = N / np.sqrt((N * N).sum())
        L = -D / np.sqrt((D * D).sum())
        R = cf.reflect(D, n)[0]
        return fvec(n), fvec(L), F(n @ L), fvec(R), True, 0.0
    n, L, nl, R, certain = cb.reflect(D, N)
    bound = max(float(x.bounds().max()) for x in (n, L, R))
    bound = max(bound, float(nl.abs_bound()[0]))
    return fvec(n.values()), fvec(L.values()), F(nl.v[0]), fvec(R.values()), bool(certain[0]), bound


def _reflect_lines(r: ReflectResult) -> list:
    if r.reflected is None:
        return []
    lines = [eq(_N, r.normal), eq(_NL, r.n_dot_l), eq(_R, r.reflected)]
    if r.hit:
        lines = [eq(T, r.hit.t), eq(_P, r.hit.point), *lines]
    return lines


def _done(
    kind: str, problem: dict, result: ReflectResult, mode: str, bound: float, why: str = ""
) -> Solution:
    w = _title(kind, problem)
    lines = _reflect_lines(result)
    if mode == "float":
        w.step("mode-float", *lines)
        if why:
            w.step(f"mode-float-uncertain-{why}")
    else:
        w.step("mode-adaptive", *lines, bound=F(bound))
    if result.grazing:
        w.step("reflect-grazing", eq(_R, Scaled(-1, Sym("L", vector=True))))
    return Solution(kind, problem, result, w.done())


def _reflect(kind: str, problem: dict, mode: str) -> Solution:
    normal = problem.get("normal")
    raw = problem["mirror"].normal if normal is None else normal
    D = floats(problem["direction"]) if mode == "float" else bvec(problem["direction"])
    N = floats(raw)[0] if mode == "float" else bvec(raw)
    n, L, nl, R, certain, bound = _reflected(D[0] if mode == "float" else D, N, mode)
    if not certain:
        return fallback("reflect", problem, "grazing")
    return _done("reflect", problem, ReflectResult("reflected", n, L, nl, R), mode, bound)


def _reflect_off(kind: str, problem: dict, mode: str) -> Solution:
    shape, ray = registry.shape_in(problem), problem["ray"]
    found, why, bound = found_in(shape, ray, mode)
    if found is None:
        return fallback(kind, problem, why)
    first = found.first_hit
    if first is None:
        return _done(kind, problem, ReflectResult("miss", crossings=found), mode, 0.0, why)
    O, D = _rays(ray, mode)
    form = shape.floats() if mode == "float" else shape.bounded()
    code = np.array([part_code(shape, first.part)])
    if mode == "float":
        N = form.normals(O + float(first.t) * D, code)[0]
        n, L, nl, R, certain, b = _reflected(D[0], N, mode)
    else:
        t = Bounded(np.array([float(first.t)]), np.array([bound]))
        N = form.normals(O + D.scale(t), code)
        n, L, nl, R, certain, b = _reflected(D, N, mode)
        if not certain:
            return fallback(kind, problem, "grazing")
    result = ReflectResult("reflected", n, L, nl, R, Hit(first.t, first.point), found)
    return _done(kind, problem, result, mode, max(bound, b), why if mode == "float" else "")


def part_code(shape, part: tuple) -> int:
    """The float forms' code of an exact part (the inverse of ``shape.part_of``)."""
    encode = getattr(shape, "part_code", None)
    return encode(part) if encode else 0


_BY_FAMILY = {Family.SHAPE: _intersect, Family.REFLECT_OFF: _reflect_off, Family.REFLECT: _reflect}
