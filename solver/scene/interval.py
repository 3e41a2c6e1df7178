"""The middle rungs of adaptive's ladder for a traced ray: the certified path again in mpmath
intervals at 106, 212 and 424 bits (:data:`~solver.core.intervals.PRECISIONS`), tried when
float64's error bounds cannot make a decision and before the exact tracer.

:class:`Intervals` is an arithmetic of :mod:`.arith` (the same questions, the same loop in
:class:`~.tracer.Tracer`): scalars are object arrays of intervals (None: no value), vectors
:class:`IVecs` of rows of three. A decision an interval cannot make marks the ray unsure, as
in bounded floats; the next rung then tries the whole ray again at twice the precision.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import numpy as np

from ..core import intervals as ci
from ..core.entities import Ray
from .arith import FRESNEL_BOUND, obj


class IVecs:
    """A batch of vectors, each a row of three intervals."""

    def __init__(self, rows) -> None:
        self.rows = list(rows)

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, key):
        if isinstance(key, (int, np.integer)):
            return self.rows[int(key)]
        idx = np.arange(len(self.rows))[key]
        return IVecs(self.rows[i] for i in idx)

    def values(self) -> np.ndarray:
        return np.array([[ci.mid(c) for c in r] for r in self.rows], np.float64).reshape(-1, 3)

    def bounds(self) -> np.ndarray:
        return np.array([[ci.width(c) for c in r] for r in self.rows], np.float64).reshape(-1, 3)


#: the case analysis's names for its decisions as the trace's decisions name them
_DECISIONS = {"rim": "part", "cap-plane": "part", "along": "parallel", "edge": "part"}


def _decision(why: str) -> str:
    return _DECISIONS.get(why, why)


def _map(f, *batches) -> IVecs:
    return IVecs(f(*rows) for rows in zip(*(b.rows for b in batches), strict=True))


class Intervals:
    """Intervals at one precision (``iv.prec`` set by the caller); see the module."""

    name = "adaptive"
    working = False

    def __init__(self, prec: int) -> None:
        self.prec = prec

    def approx(self, V: IVecs) -> np.ndarray:
        return V.values()

    def rays(self, rays: list[Ray]):
        return IVecs(ci.vec(r.origin) for r in rays), IVecs(ci.vec(r.direction) for r in rays)

    def form(self, shape):
        return ci.form(shape)

    def ahead(self, form, O: IVecs, D: IVecs, left, part):
        n = len(D)
        t, p = self.none(n), np.zeros(n, np.int64)
        unsure, why = np.zeros(n, bool), np.full(n, "", dtype=object)
        for i in range(n):
            try:
                found = form.hits(O.rows[i], D.rows[i], bool(left[i]), int(part[i]))
            except ci.Unsure as err:
                unsure[i], why[i] = True, _decision(str(err))
                continue
            signs = [ci.sign(x) for x, _ in found]
            if 2 in signs:
                unsure[i], why[i] = True, "ahead"
                continue
            ahead = [c for c, s in zip(found, signs, strict=True) if s == 1]
            if ahead:
                t[i], p[i] = min(ahead, key=lambda c: c[0].mid)
        return t, p, (unsure, why)

    def less(self, a, b):
        return np.array(
            [x is not None and (y is None or x.b < y.a) for x, y in zip(a, b, strict=True)], bool
        )

    def unsure(self, a, b):
        def one(x, y) -> bool:
            if x is None or y is None or x.b < y.a or y.b < x.a:
                return False
            return not (x.a == x.b == y.a == y.b)

        return np.array([one(x, y) for x, y in zip(a, b, strict=True)], bool)

    def none(self, n: int):
        return obj([None] * n)

    def no_part(self, n: int):
        return np.zeros(n, np.int64)

    def where(self, mask, a, b):
        return obj(x if m else y for m, x, y in zip(mask, a, b, strict=True))

    def join(self, parts):
        if not parts or isinstance(parts[0], IVecs):
            return IVecs(r for p in parts for r in p.rows)
        return obj(x for p in parts for x in p)

    def points(self, O: IVecs, D: IVecs, t):
        return IVecs(ci.add(o, ci.scale(d, s)) for o, d, s in zip(O.rows, D.rows, t, strict=True))

    def normals(self, form, P: IVecs, part):
        return IVecs(form.normal(p, int(k)) for p, k in zip(P.rows, part, strict=True))

    def sign(self, x) -> np.ndarray:
        return np.array([ci.sign(v) for v in x], np.int64)

    def below(self, s, one) -> tuple[np.ndarray, np.ndarray]:
        d = np.array([2 if v is None else ci.sign(v - 1) for v in s], np.int64)
        has = np.array([v is not None for v in s], bool)
        return has & (d == -1), has & (d == 2)

    def dot(self, A: IVecs, B: IVecs):
        return obj(ci.dot(a, b) for a, b in zip(A.rows, B.rows, strict=True))

    def flip(self, mask, V: IVecs):
        return IVecs(ci.scale(v, -1) if m else v for m, v in zip(mask, V.rows, strict=True))

    def vwhere(self, mask, A: IVecs, B: IVecs):
        return IVecs(a if m else b for m, a, b in zip(mask, A.rows, B.rows, strict=True))

    def towards(self, point, P: IVecs):
        q = ci.vec(point)
        return IVecs(ci.sub(q, p) for p in P.rows)

    def cosine(self, N: IVecs, L: IVecs):
        units = _map(ci.unit, L)
        return self.dot(N, units), units

    def colour(self, c, n: int) -> np.ndarray:
        return np.broadcast_to(np.array([float(x) for x in c]), (n, 3)).copy()

    def value(self, x):
        return np.array([np.nan if v is None else ci.mid(v) for v in x], np.float64)

    def tidy(self, colours):
        return colours

    def plain(self, x):
        if isinstance(x, IVecs):
            return x.values()
        if isinstance(x, tuple):
            return np.array([ci.mid(c) for c in x], np.float64)
        return None if x is None else ci.mid(x) if hasattr(x, "delta") else x

    def reflect(self, D: IVecs, N: IVecs):
        """R = 2(n·L)n − L, certain unless n·L may be 0 (as :func:`bounded.reflect`)."""
        R, sure = [], []
        for d, N_ in zip(D.rows, N.rows, strict=True):
            light, n = ci.unit(ci.scale(d, -1)), ci.unit(N_)
            nl = ci.dot(n, light)
            R.append(ci.sub(ci.scale(n, nl * 2), light))
            sure.append(ci.sign(nl) != 2)
        return IVecs(R), np.array(sure, bool), None

    def refract(self, D: IVecs, N: IVecs, ior, fresnel):
        """Snell's law and the Fresnel share as :func:`bounded.refract` and
        :func:`bounded.fresnel` decide them; a split is certain when the share's bound is at most
        :data:`~.arith.FRESNEL_BOUND`."""
        inside, one = ci.num(ior), ci.num(1)
        T, R, tir, refl, sure = [], [], [], [], []
        for d_, N_ in zip(D.rows, N.rows, strict=True):
            d = ci.unit(d_)
            nd = ci.dot(N_, d)
            side = ci.sign(nd)
            entering = side == -1
            n1, n2 = (one, inside) if entering else (inside, one)
            n = N_ if entering else ci.scale(N_, -1)
            eta = n1 / n2
            cos_i = -ci.dot(n, d)
            k = one - eta * eta * (one - cos_i * cos_i)
            sk = ci.sign(k)
            cos_t = ci.sqrt(k) if k.b >= 0 else ci.num(0)
            T.append(ci.add(ci.scale(d, eta), ci.scale(n, eta * cos_i - cos_t)))
            R.append(ci.sub(d, ci.scale(n, ci.dot(n, d) * 2)))
            tir.append(sk <= 0)
            ok = side not in (0, 2) and sk != 2
            share = 0.0
            if fresnel and ok and sk == 1:
                s = _fresnel(fresnel, n1, n2, cos_i, cos_t, one)
                share, ok = ci.mid(s), ci.width(s) <= FRESNEL_BOUND
            refl.append(share)
            sure.append(ok)
        tir = np.array(tir, bool)
        return IVecs(T), IVecs(R), tir, np.where(tir, 1.0, np.array(refl)), np.array(sure), None


def _fresnel(method: str, n1, n2, cos_i, cos_t, one):
    if method == "schlick":
        r0 = ((n1 - n2) / (n1 + n2)) ** 2
        m = one - (cos_i if n1.mid <= n2.mid else cos_t)
        return r0 + (one - r0) * m**5
    rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t)
    rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i)
    return (rs * rs + rp * rp) / 2
