"""The exact reference of the accuracy study, and mpmath as a peer.

Every decision and value that is rational is worked out in rational arithmetic (``fractions``)
from the doubles given; roots in mpmath at 60 digits. :func:`mp_solve` is the same problem in
mpmath throughout (a peer to compare, not the reference).
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np

from .batch import Batch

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
