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
from .bounded import Bounded, BVec

KINDS = ("plane", "box", "sphere", "reflect")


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
        if kind == "sphere":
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


def _exact_one(kind: str, o, d, obj) -> tuple[int, list[float]]:
    if kind == "plane":
        nd = _fdot(obj["normal"], d)
        if nd == 0:
            return 0, [math.nan]
        t = (_fr(obj["offset"]) - _fdot(obj["normal"], o)) / nd
        return 10 * _sign(nd) + _sign(t) + 2, [float(t)]
    if kind == "box":
        t_in, t_out = Fraction(-(10**400)), Fraction(10**400)
        for i in range(3):
            p, v, lo, hi = _fr(o[i]), _fr(d[i]), _fr(obj["lo"][i]), _fr(obj["hi"][i])
            if v == 0:
                if not lo <= p <= hi:
                    return 0, [math.nan, math.nan]
                continue
            ta, tb = (lo - p) / v, (hi - p) / v
            t_in, t_out = max(t_in, min(ta, tb)), min(t_out, max(ta, tb))
        if t_in > t_out:
            return 0, [math.nan, math.nan]
        status = 1 if t_in == t_out else 2
        return 10 * status + _sign(t_in) + 2, [float(t_in), float(t_out)]
    if kind == "sphere":
        f = [_fr(x) - _fr(c) for x, c in zip(o, obj["centre"], strict=True)]
        a = _fdot(d, d)
        bb = sum((x * _fr(y) for x, y in zip(f, d, strict=True)), Fraction(0))
        cc = sum((x * x for x in f), Fraction(0)) - _fr(obj["r2"])
        disc = bb * bb - a * cc
        if disc < 0:
            return 0, [math.nan, math.nan]
        root = mpmath.sqrt(mpmath.mpf(disc.numerator) / disc.denominator)
        mb, ma = mpmath.mpf(-bb.numerator) / bb.denominator, mpmath.mpf(a.numerator) / a.denominator
        t0, t1 = (mb - root) / ma, (mb + root) / ma
        # the first root ahead, from exact signs: t0 ≥ 0 ⇔ b ≤ 0 and c ≥ 0; t1 ≥ 0 ⇔ b ≤ 0 or c ≤ 0
        first = 0 if bb <= 0 and cc >= 0 else 1 if bb <= 0 or cc <= 0 else 2
        status = 1 if disc == 0 else 2
        return 10 * status + first, [float(t0), float(t1)]
    n = obj["normal"]
    nl = -_fdot(n, d)
    dd = mpmath.sqrt(mpmath.mpf(_fdot(d, d).numerator) / _fdot(d, d).denominator)
    nn = mpmath.sqrt(mpmath.mpf(_fdot(n, n).numerator) / _fdot(n, n).denominator)
    light = [-mpmath.mpf(float(x)) / dd for x in d]
    unit = [mpmath.mpf(float(x)) / nn for x in n]
    k = 2 * sum(u * li for u, li in zip(unit, light, strict=True))
    return _sign(nl), [float(k * u - li) for u, li in zip(unit, light, strict=True)]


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
        return code.astype(int), np.stack([t_in, t_out], axis=1)
    if kind == "sphere":
        t0, t1 = vals
        status = np.where(np.isnan(t0), 0, np.where(t0 == t1, 1, 2))
        first = np.where(t0 >= 0, 0, np.where(t1 >= 0, 1, 2))
        code = np.where(status == 0, 0, 10 * status + first)
        return code.astype(int), np.stack([t0, t1], axis=1)
    (R, nl) = vals
    return np.sign(nl).astype(int), R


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
    n = np.broadcast_to(b.obj["normal"], D.shape)
    f = kernels.naive_reflect_dirs if naive else kernels.reflect_dirs
    R = f(D, n)
    if naive:
        R = R / np.linalg.norm(D, axis=1)[:, None]  # the naive R has the length of D
    return R, -(D @ b.obj["normal"])


def _float32(b: Batch) -> tuple[np.ndarray, ...]:
    """The stable formulas in float32 (the same block kernels, single precision throughout)."""
    O, D = b.O.astype(np.float32).T.copy(), b.D.astype(np.float32).T.copy()  # noqa: E741
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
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
    """The adaptive answers (floats) and the mask of rays it is certain about."""
    z = np.zeros_like(b.O)
    O, D = BVec.of_arrays(b.O, z), BVec.of_arrays(b.D, z)  # noqa: E741
    zero3 = np.zeros(3)
    if b.kind == "plane":
        g = adaptive.plane(O, D, BVec.of_arrays(b.obj["normal"], zero3), Bounded(b.obj["offset"]))
        t = np.where(g.certain, g.t.v, np.nan)
        return (t,), g.certain
    if b.kind == "box":
        lo, hi = BVec.of_arrays(b.obj["lo"], zero3), BVec.of_arrays(b.obj["hi"], zero3)
        g = adaptive.box(O, D, lo, hi)
        hit = g.status == "hit"
        return (np.where(hit, g.t_in.v, np.nan), np.where(hit, g.t_out.v, np.nan)), g.certain
    if b.kind == "sphere":
        g = adaptive.sphere(O, D, BVec.of_arrays(b.obj["centre"], zero3), Bounded(b.obj["r2"]))
        two = g.status == "two"
        return (np.where(two, g.t0.v, np.nan), np.where(two, g.t1.v, np.nan)), g.certain
    n = np.broadcast_to(b.obj["normal"], b.D.shape)
    g = adaptive.reflect(D, BVec.of_arrays(n, z))
    return (g.reflected.values(), g.n_dot_l.v), g.certain


# --- measuring ----------------------------------------------------------------------------


def rays_per_second(fn: Callable[[], object], rays: int, repeats: int = 3) -> float:
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return rays / best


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

    For reflect the error is |R − R_exact| per component against |R_exact| = 1.
    """
    got, want = got[same], want[same]
    ok = ~np.isnan(want)
    if not ok.any():
        return 0.0
    scale = np.where(want[ok] != 0, np.abs(want[ok]), 1.0) if kind != "reflect" else 1.0
    return float(np.nanmax(np.abs(got[ok] - want[ok]) / scale))


def big_batch(kind: str, rays: int, rng: np.random.Generator) -> Batch:
    """One object and ``rays`` random rays, for rays-per-second figures."""
    b = random_batches(kind, 100, rng)[0]
    O = rng.normal(size=(rays, 3)) * 5  # noqa: E741
    target = rng.normal(size=(rays, 3))
    if kind == "sphere":
        b.obj = {"centre": np.zeros(3), "r2": 1.0}
    if kind == "box":
        b.obj = {"lo": -np.ones(3), "hi": np.ones(3)}
    return Batch(kind, O, target - O, b.obj)


def blocked_adaptive(b: Batch, block: int = 1 << 14) -> None:
    for i in range(0, len(b.O), block):
        adaptive_mode(Batch(b.kind, b.O[i : i + block], b.D[i : i + block], b.obj))
