"""What accuracy costs: the measurements behind ``raysolve bench`` (timing and errors, not tests).

For each kind (plane, box, sphere, reflect) and each mode, on three workloads (the notes'
problems, random problems, the hard cases): median time per solve, rays per second for the
vectorised paths, the largest relative error against exact, and the number of wrong decisions.
Random problems use doubles as inputs, so the reference is exact: rational arithmetic
(``fractions``) for every decision and value that is rational, mpmath at 60 digits for roots.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from fractions import Fraction

import mpmath
import numpy as np

from . import adaptive, kernels

KINDS = ("plane", "box", "sphere", "reflect", "reflect-sphere")


@dataclass
class Row:
    kind: str
    mode: str
    workload: str
    seconds_per_solve: float | None  # median over single problems
    rays_per_second: float | None  # vectorised, over ``rays`` rays
    max_rel_error: float | None
    wrong_decisions: int | None
    problems: int
    fallbacks: int | None = None

    def as_dict(self) -> dict:
        return asdict(self)


# --- random problems (doubles, so exactly known) ------------------------------------------


@dataclass
class Batch:
    """N rays against one object of ``kind``: arrays of doubles."""

    kind: str
    O: np.ndarray  # noqa: E741
    D: np.ndarray
    obj: dict


def random_batches(kind: str, problems: int, rng: np.random.Generator) -> list[Batch]:
    """``problems`` problems as 100 objects × problems/100 rays, coordinates spread over decades."""
    per = max(1, problems // 100)

    def spread(shape) -> np.ndarray:
        return rng.normal(size=shape) * 10.0 ** rng.integers(-3, 4, size=shape)

    out = []
    for _ in range(problems // per):
        if kind in ("sphere", "reflect-sphere"):
            centre = spread(3)
            r = abs(spread(())) + 1e-3
            target = centre + rng.normal(size=(per, 3)) * r
            O = centre + spread((per, 3)) * 10  # noqa: E741
            obj = {"centre": centre, "r2": r * r}
        elif kind == "box":
            lo = spread(3)
            hi = lo + np.abs(spread(3)) + 1e-3
            target = lo + rng.random((per, 3)) * 1.4 * (hi - lo) - 0.2 * (hi - lo)
            O = lo + spread((per, 3)) * 10  # noqa: E741
            obj = {"lo": lo, "hi": hi}
        elif kind == "plane":
            n = rng.normal(size=3)
            O = spread((per, 3))  # noqa: E741
            target = spread((per, 3))
            obj = {"normal": n, "offset": float(spread(()))}
        else:
            n = rng.normal(size=3)
            O = np.zeros((per, 3))  # noqa: E741
            target = rng.normal(size=(per, 3))
            obj = {"normal": n / np.sqrt(n @ n)}
        out.append(Batch(kind, O, target - O, obj))
    return out


# --- the exact reference ------------------------------------------------------------------

mpmath.mp.dps = 60


def _fr(x) -> Fraction:
    return Fraction(float(x))


def _fdot(a, b) -> Fraction:
    return sum((_fr(x) * _fr(y) for x, y in zip(a, b, strict=True)), Fraction(0))


def exact_reference(b: Batch) -> tuple[np.ndarray, np.ndarray]:
    """(decision codes (N,), values (N, k) as 60-digit mpf rounded to float) for a batch."""
    codes, values = [], []
    for o, d in zip(b.O, b.D, strict=True):
        c, v = _exact_one(b.kind, o, d, b.obj)
        codes.append(c)
        values.append(v)
    return np.array(codes), np.array(values, dtype=np.float64)


def _sign(x: Fraction) -> int:
    return (x > 0) - (x < 0)


def _mp(x: Fraction) -> mpmath.mpf:
    return mpmath.mpf(x.numerator) / x.denominator


def _exact_sphere(o, d, obj) -> tuple[int, list]:
    """The sphere's decision code and its roots as 60-digit mpf ([] on a miss)."""
    f = [_fr(x) - _fr(c) for x, c in zip(o, obj["centre"], strict=True)]
    a = _fdot(d, d)
    bb = sum((x * _fr(y) for x, y in zip(f, d, strict=True)), Fraction(0))
    cc = sum((x * x for x in f), Fraction(0)) - _fr(obj["r2"])
    disc = bb * bb - a * cc
    if disc < 0:
        return 0, []
    root = mpmath.sqrt(_mp(disc))
    t0, t1 = (-_mp(bb) - root) / _mp(a), (-_mp(bb) + root) / _mp(a)
    # the first root ahead, from exact signs: t0 ≥ 0 ⇔ b ≤ 0 and c ≥ 0; t1 ≥ 0 ⇔ b ≤ 0 or c ≤ 0
    first = 0 if bb <= 0 and cc >= 0 else 1 if bb <= 0 or cc <= 0 else 2
    status = 1 if disc == 0 else 2
    return 10 * status + first, [t0, t1]


def _exact_reflect_sphere(code: int, roots: list, o, d, obj) -> tuple[int, list[float]]:
    """Reflection at the first hit ahead: code 0 when there is none, else the sphere's code."""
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
    k = 2 * sum(u * li for u, li in zip(unit, light, strict=True))
    return code, [k * u - li for u, li in zip(unit, light, strict=True)]


def _face(ts: dict, t) -> int:
    """The axis whose slab gives t, or 3 when two or three do (an edge or a corner)."""
    axes = [i for i, x in ts.items() if x == t]
    return axes[0] if len(axes) == 1 else 3


def box_code(status: int, sign_in: int, nears: dict, fars: dict, t_in, t_out) -> int:
    """A box's decisions as one number: status, the sign of t_in, the entry and exit faces."""
    return 10 * status + sign_in + 2 + 100 * _face(nears, t_in) + 1000 * _face(fars, t_out)


def _exact_one(kind: str, o, d, obj) -> tuple[int, list[float]]:
    code, values = exact_values(kind, o, d, obj)
    return code, [float(v) for v in values]


def exact_values(kind: str, o, d, obj) -> tuple[int, list]:
    """The decision code and the values, exact (Fraction) or 60-digit mpf; NaN where none."""
    if kind == "plane":
        nd = _fdot(obj["normal"], d)
        if nd == 0:
            return 0, [math.nan]
        t = (_fr(obj["offset"]) - _fdot(obj["normal"], o)) / nd
        return 10 * _sign(nd) + _sign(t) + 2, [t]
    if kind == "box":
        nears, fars = {}, {}
        for i in range(3):
            p, v, lo, hi = _fr(o[i]), _fr(d[i]), _fr(obj["lo"][i]), _fr(obj["hi"][i])
            if v == 0:
                if not lo <= p <= hi:
                    return 0, [math.nan, math.nan]
                continue
            ta, tb = (lo - p) / v, (hi - p) / v
            nears[i], fars[i] = min(ta, tb), max(ta, tb)
        t_in, t_out = max(nears.values()), min(fars.values())
        if t_in > t_out:
            return 0, [math.nan, math.nan]
        status = 1 if t_in == t_out else 2
        return box_code(status, _sign(t_in), nears, fars, t_in, t_out), [t_in, t_out]
    if kind in ("sphere", "reflect-sphere"):
        code, roots = _exact_sphere(o, d, obj)
        if kind == "sphere":
            return code, roots or [math.nan, math.nan]
        return _exact_reflect_sphere(code, roots, o, d, obj)
    n = obj["normal"]
    nl = -_fdot(n, d)
    dd = mpmath.sqrt(mpmath.mpf(_fdot(d, d).numerator) / _fdot(d, d).denominator)
    nn = mpmath.sqrt(mpmath.mpf(_fdot(n, n).numerator) / _fdot(n, n).denominator)
    light = [-mpmath.mpf(float(x)) / dd for x in d]
    unit = [mpmath.mpf(float(x)) / nn for x in n]
    k = 2 * sum(u * li for u, li in zip(unit, light, strict=True))
    return _sign(nl), [k * u - li for u, li in zip(unit, light, strict=True)]


def mp_solve(kind: str, o, d, obj, dps: int = 50) -> tuple[int, list]:
    """The same problem in mpmath at ``dps`` digits throughout (a peer, not the reference)."""
    m = mpmath.mpf
    with mpmath.workdps(dps):
        if kind == "plane":
            n = [m(x) for x in obj["normal"]]
            nd = sum(x * m(y) for x, y in zip(n, d, strict=True))
            if nd == 0:
                return 0, [math.nan]
            t = (m(obj["offset"]) - sum(x * m(y) for x, y in zip(n, o, strict=True))) / nd
            return 10 * _msign(nd) + _msign(t) + 2, [+t]
        if kind == "box":
            nears, fars = {}, {}
            for i in range(3):
                p, v, lo, hi = m(o[i]), m(d[i]), m(obj["lo"][i]), m(obj["hi"][i])
                if v == 0:
                    if not lo <= p <= hi:
                        return 0, [math.nan, math.nan]
                    continue
                ta, tb = (lo - p) / v, (hi - p) / v
                nears[i], fars[i] = min(ta, tb), max(ta, tb)
            t_in, t_out = max(nears.values()), min(fars.values())
            if t_in > t_out:
                return 0, [math.nan, math.nan]
            status = 1 if t_in == t_out else 2
            return box_code(status, _msign(t_in), nears, fars, t_in, t_out), [t_in, t_out]
        if kind in ("sphere", "reflect-sphere"):
            f = [m(x) - m(c) for x, c in zip(o, obj["centre"], strict=True)]
            a = sum(m(x) ** 2 for x in d)
            bb = sum(x * m(y) for x, y in zip(f, d, strict=True))
            cc = sum(x * x for x in f) - m(obj["r2"])
            disc = bb * bb - a * cc
            if disc < 0:
                return 0, [math.nan] * (2 if kind == "sphere" else 3)
            roots = [(-bb - mpmath.sqrt(disc)) / a, (-bb + mpmath.sqrt(disc)) / a]
            first = 0 if roots[0] >= 0 else 1 if roots[1] >= 0 else 2
            code = 10 * (1 if disc == 0 else 2) + first
            if kind == "sphere":
                return code, roots
            if first == 2:
                return 0, [math.nan] * 3
            t = roots[first]
            rel = [m(x) + t * m(v) - m(c) for x, v, c in zip(o, d, obj["centre"], strict=True)]
            n, light = _munit(rel), _munit([-m(x) for x in d])
        else:
            n, light = _munit([m(x) for x in obj["normal"]]), _munit([-m(x) for x in d])
            code = -_msign(sum(x * m(y) for x, y in zip(obj["normal"], d, strict=True)))
        k = 2 * sum(x * y for x, y in zip(n, light, strict=True))
        return code, [k * x - y for x, y in zip(n, light, strict=True)]


def _msign(x) -> int:
    return (x > 0) - (x < 0)


def _munit(v: list) -> list:
    norm = mpmath.sqrt(sum(x * x for x in v))
    return [x / norm for x in v]


def mp_errors(kind: str, b: Batch, count: int) -> tuple[float, int]:
    """mpmath at 50 digits on the first ``count`` problems of a batch against the reference:
    (largest relative error, computed at 60 digits; wrong decisions)."""
    worst, wrong = 0.0, 0
    for o, d in zip(b.O[:count], b.D[:count], strict=True):
        want_code, want = exact_values(kind, o, d, b.obj)
        code, got = mp_solve(kind, o, d, b.obj)
        if code != want_code:
            wrong += 1
            continue
        for g, w in zip(got, want, strict=True):
            if isinstance(w, float) and math.isnan(w):
                continue
            w = _mp(w) if isinstance(w, Fraction) else w
            err = (
                abs(g - w)
                if kind in ("reflect", "reflect-sphere") or w == 0
                else abs(g - w) / abs(w)
            )
            worst = max(worst, float(err))
    return worst, wrong


# --- the float modes, vectorised ----------------------------------------------------------


def _codes(kind: str, vals: tuple[np.ndarray, ...], b: Batch) -> tuple[np.ndarray, np.ndarray]:
    """Decision codes (as :func:`_exact_one` makes them) and values from float answers."""
    if kind == "plane":
        (t,) = vals
        nd = b.D @ np.asarray(b.obj["normal"], dtype=np.float64)
        code = np.where(np.isnan(t), 0, 10 * np.sign(nd) + np.sign(np.nan_to_num(t)) + 2)
        return code.astype(int), t[:, None]
    if kind == "box":
        t_in, t_out = vals
        status = np.where(np.isnan(t_in), 0, np.where(t_in == t_out, 1, 2))
        code = np.where(status == 0, 0, 10 * status + np.sign(np.nan_to_num(t_in)) + 2)
        code = code + np.where(status == 0, 0, _float_faces(b, t_in, t_out))
        return code.astype(int), np.stack([t_in, t_out], axis=1)
    if kind == "sphere":
        t0, t1 = vals
        status = np.where(np.isnan(t0), 0, np.where(t0 == t1, 1, 2))
        first = np.where(t0 >= 0, 0, np.where(t1 >= 0, 1, 2))
        code = np.where(status == 0, 0, 10 * status + first)
        return code.astype(int), np.stack([t0, t1], axis=1)
    if kind == "reflect-sphere":
        t0, t1, R = vals
        status = np.where(np.isnan(t0), 0, np.where(t0 == t1, 1, 2))
        first = np.where(t0 >= 0, 0, np.where(t1 >= 0, 1, 2))
        code = np.where((status == 0) | (first == 2), 0, 10 * status + first)
        return code.astype(int), np.where((code == 0)[:, None], np.nan, R)
    (R, nl) = vals
    return np.sign(nl).astype(int), R


def _float_faces(b: Batch, t_in: np.ndarray, t_out: np.ndarray) -> np.ndarray:
    """100·(entry axis) + 1000·(exit axis) as :func:`box_code` has them, from float answers.

    The face is the slab whose t (recomputed in float64) is nearest the answer; 3 where two
    slabs give the answer exactly (the float path then reports an edge).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        ta = (b.obj["lo"] - b.O) / b.D
        tb = (b.obj["hi"] - b.O) / b.D
    flat = b.D == 0
    near = np.where(flat, -np.inf, np.minimum(ta, tb))
    far = np.where(flat, np.inf, np.maximum(ta, tb))
    out = np.zeros(len(t_in), dtype=int)
    for ts, t, scale in ((near, t_in, 100), (far, t_out, 1000)):
        gap = np.abs(ts - t[:, None])
        axis = np.argmin(np.where(np.isnan(gap), np.inf, gap), axis=1)
        axis = np.where((gap == 0).sum(axis=1) > 1, 3, axis)
        out += scale * axis
    return out


def float_mode(mode: str, b: Batch) -> tuple[np.ndarray, ...]:
    """The raw answers of a float mode ('stable', 'naive', 'float32') for a batch."""
    O, D = b.O, b.D  # noqa: E741
    if mode == "float32":
        return _float32(b)
    naive = mode == "naive"
    if b.kind == "plane":
        f = kernels.naive_plane_hits if naive else kernels.plane_hits
        return (f(O, D, b.obj["normal"], b.obj["offset"]),)
    if b.kind == "box":
        f = kernels.naive_box_hits if naive else kernels.box_hits
        return f(O, D, b.obj["lo"], b.obj["hi"])
    if b.kind == "sphere":
        f = kernels.naive_sphere_hits if naive else kernels.sphere_hits
        return f(O, D, b.obj["centre"], b.obj["r2"])
    if b.kind == "reflect-sphere":
        return _reflect_sphere(b, naive)
    n = np.broadcast_to(b.obj["normal"], D.shape)
    f = kernels.naive_reflect_dirs if naive else kernels.reflect_dirs
    R = f(D, n)
    if naive:
        R = R / np.linalg.norm(D, axis=1)[:, None]  # the naive R has the length of D
    return R, -(D @ b.obj["normal"])


def _reflect_sphere(b: Batch, naive: bool = False) -> tuple[np.ndarray, ...]:
    """Roots, then the reflection at the first hit ahead (NaN where there is none)."""
    c, r2 = np.asarray(b.obj["centre"], dtype=b.O.dtype), b.obj["r2"]
    hits = kernels.naive_sphere_hits if naive else kernels.sphere_hits
    t0, t1 = hits(b.O, b.D, c, r2)
    t = kernels.first_hit_ahead(t0, t1, 0.0)
    n = b.O + t[:, None] * b.D - c if naive else (b.O - c) + t[:, None] * b.D
    if naive:
        n = n / np.sqrt(r2)
        R = kernels.naive_reflect_dirs(b.D, n)
        return t0, t1, R / np.linalg.norm(b.D, axis=1)[:, None]
    return t0, t1, kernels.reflect_dirs(b.D, n / np.sqrt((n * n).sum(axis=1))[:, None])


def reflect_sphere_adaptive(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """Sure roots, then the reflection there (:func:`.adaptive.reflect_sphere_bounds`)."""
    t0, t1, R, _, certain = adaptive.reflect_sphere_bounds(b.O, b.D, b.obj["centre"], b.obj["r2"])
    return (t0, t1, R), certain


def _float32(b: Batch) -> tuple[np.ndarray, ...]:
    """The stable formulas in float32 (the same block kernels, single precision throughout)."""
    O, D = b.O.astype(np.float32).T.copy(), b.D.astype(np.float32).T.copy()  # noqa: E741
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        if b.kind == "reflect-sphere":
            c = np.asarray(b.obj["centre"], dtype=np.float32)
            t0, t1 = kernels._sphere_block(*O, *D, *c, np.float32(b.obj["r2"]))
            t = kernels.first_hit_ahead(t0, t1, np.float32(0))
            d = D.T
            n = O.T + t[:, None] * d - c
            n = n / np.sqrt((n * n).sum(axis=1))[:, None]
            R = np.stack(kernels._reflect_block(*n.T.copy(), *D), axis=1)
            return t0.astype(np.float64), t1.astype(np.float64), R.astype(np.float64)
        if b.kind == "sphere":
            c = [np.float32(x) for x in b.obj["centre"]]
            out = kernels._sphere_block(*O, *D, *c, np.float32(b.obj["r2"]))
        elif b.kind == "box":
            lo = [np.float32(x) for x in b.obj["lo"]]
            hi = [np.float32(x) for x in b.obj["hi"]]
            out = kernels._box_block(*O, *D, lo, hi)
        elif b.kind == "plane":
            n = [np.float32(x) for x in b.obj["normal"]]
            out = kernels._plane_block(*O, *D, *n, np.float32(b.obj["offset"]))
        else:
            n = np.asarray(b.obj["normal"], dtype=np.float32)
            d = D.T
            light = -d / np.sqrt((d * d).sum(axis=1))[:, None]
            R = 2 * (light @ n)[:, None] * n - light
            return R.astype(np.float64), (light @ n).astype(np.float64)
    return tuple(x.astype(np.float64) for x in out)


def adaptive_mode(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """The adaptive answers (floats) and the mask of rays it is certain about.

    The blocked kernels of :mod:`.adaptive` (bounds as γ-terms, inputs exact doubles); the
    caller hands the uncertain rays to the exact engine.
    """
    if b.kind == "plane":
        t, _, certain = adaptive.plane_block_bounds(b.O, b.D, b.obj["normal"], b.obj["offset"])
        return (np.where(certain, t, np.nan),), certain
    if b.kind == "box":
        t_in, t_out, _, _, certain = adaptive.box_block_bounds(b.O, b.D, b.obj["lo"], b.obj["hi"])
        return (t_in, t_out), certain
    if b.kind == "sphere":
        t0, t1, _, _, certain = adaptive.sphere_block_bounds(b.O, b.D, b.obj["centre"], b.obj["r2"])
        return (t0, t1), certain
    if b.kind == "reflect-sphere":
        return reflect_sphere_adaptive(b)
    R, nl, certain = adaptive.reflect_block_bounds(b.D, b.obj["normal"])
    return (R, nl), certain


# --- measuring ----------------------------------------------------------------------------


def rays_per_second(
    fns: dict[str, Callable[[], object]], rays: int, repeats: int = 5
) -> dict[str, float]:
    """Rays per second of each path: the best of ``repeats`` runs, the paths interleaved.

    Interleaving (a, b, c, a, b, c, …) means a burst of load from another process falls on
    every path alike, so their ratios stay honest on a busy machine.
    """
    best = dict.fromkeys(fns, math.inf)
    for _ in range(repeats):
        for name, fn in fns.items():
            start = time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - start)
    return {name: rays / t for name, t in best.items()}


def median_seconds(fns: list[Callable[[], object]], repeats: int = 3) -> float:
    """The median over problems of each problem's best time out of ``repeats``."""
    times = []
    for fn in fns:
        best = math.inf
        for _ in range(repeats):
            start = time.perf_counter()
            fn()
            best = min(best, time.perf_counter() - start)
        times.append(best)
    return statistics.median(times)


def rel_errors(got: np.ndarray, want: np.ndarray, same: np.ndarray, kind: str = "") -> float:
    """The largest relative error over rows whose decisions agree (absolute where exact is 0).

    For reflections the error is |R − R_exact| per component against |R_exact| = 1.
    """
    got, want = got[same], want[same]
    ok = ~np.isnan(want)
    if not ok.any():
        return 0.0
    scale = (
        np.where(want[ok] != 0, np.abs(want[ok]), 1.0)
        if kind not in ("reflect", "reflect-sphere")
        else 1.0
    )
    return float(np.nanmax(np.abs(got[ok] - want[ok]) / scale))


def big_batch(kind: str, rays: int, rng: np.random.Generator) -> Batch:
    """One object and ``rays`` random rays, for rays-per-second figures."""
    b = random_batches(kind, 100, rng)[0]
    O = rng.normal(size=(rays, 3)) * 5  # noqa: E741
    target = rng.normal(size=(rays, 3))
    if kind in ("sphere", "reflect-sphere"):
        b.obj = {"centre": np.zeros(3), "r2": 1.0}
    if kind == "box":
        b.obj = {"lo": -np.ones(3), "hi": np.ones(3)}
    return Batch(kind, O, target - O, b.obj)


def blocked_adaptive(b: Batch) -> None:
    """The adaptive kernels over a whole batch (they block it themselves)."""
    adaptive_mode(b)
