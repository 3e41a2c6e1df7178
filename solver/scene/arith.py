"""The arithmetics the one tracer runs in: exact (sympy), float64 (numpy, vectorised) and bounded
(float64 with rigorous error bounds). Each holds a batch of rays as arrays of its own kind —
object arrays of sympy values and Vec3 (exact), float arrays (float64), Bounded and BVec
(bounded); all of them index with a mask — and answers the same few questions: where each ray
first meets a shape ahead (t > 0; the surface it starts on excluded by algebra, never by a
tolerance), whether one t is certainly less than another, the normal there, and the
reflection and refraction. The tracer's loop is written once over them.

Colours are (n, 3) arrays: of sympy values in exact, of floats otherwise. In the bounded
arithmetic a decision the bounds cannot make marks the ray unsure, with the decision in words;
the exact arithmetic also hands back the core's working (Solutions) of each step.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..core import bounded as cb
from ..core import floats as cf
from ..core.bounded import Bounded, BVec, bvec
from ..core.crossings import Line
from ..core.entities import Ray
from ..core.exact import compare, sign, simplest, simplest_vec
from ..core.reflect import reflect_direction
from ..core.refract import fresnel_split, refract
from ..core.vector import Vec3, exact


def obj(values) -> np.ndarray:
    """A 1-D object array of these values (a Vec3 or a tuple stays one element)."""
    values = list(values)
    out = np.empty(len(values), dtype=object)
    for i, v in enumerate(values):
        out[i] = v
    return out


def put(where, sub, full):
    """``full`` with ``sub`` where ``where`` (a mask, or indices) picks (arrays, or Bounded):
    the answers for the rays of a batch that reach an object's box, among all of them."""
    if isinstance(full, Bounded):
        v, e = full.v.copy(), np.array(full.e, dtype=np.float64)
        v[where], e[where] = sub.v, sub.e
        return Bounded(v, e)
    out = full.copy()
    out[where] = sub
    return out


@lru_cache(maxsize=4096)
def _floats(values: tuple) -> tuple[float, ...]:
    """A colour's exact values as the nearest doubles, once (a picture asks at every batch)."""
    return tuple(float(x) for x in values)


class Exact:
    """sympy values: object arrays of sympy numbers, and of Vec3 for vectors."""

    name = "exact"
    #: ``ahead`` hands back each object's crossings, which a traced ray's working lists
    working = True

    def approx(self, V) -> np.ndarray:
        """Vectors as float64 (n, 3): for the bounding volumes, which widen for the rounding."""
        try:
            return np.array([[float(c) for c in v] for v in V], np.float64).reshape(-1, 3)
        except OverflowError:  # beyond float64: the tracer then tests every object
            return np.full((len(V), 3), np.inf)

    def rays(self, rays: list[Ray]):
        return obj(r.origin for r in rays), obj(r.direction for r in rays)

    def form(self, shape):
        return shape

    def ahead(self, shape, O, D, left, part):
        """(t, part, crossings) of the first crossing with t > 0 (None where there is none);
        the surface a ray starts on meets it at t = 0 exactly, which is not ahead; a surface of
        no thickness met edge-on (a triangle in whose plane the ray runs) is not seen, as the
        float and bounded forms do not see it."""
        found = [shape.crossings(Ray(o, d)) for o, d in zip(O, D, strict=True)]
        edge_on = not shape.solid
        firsts = [None if edge_on and f.line is Line.ALONG else f.next for f in found]
        t = obj(c.t if c else None for c in firsts)
        return t, obj(c.part if c else () for c in firsts), found

    def less(self, a, b):
        pairs = zip(a, b, strict=True)
        return np.array(
            [x is not None and (y is None or compare(x, y) < 0) for x, y in pairs], bool
        )

    def unsure(self, a, b):
        return np.zeros(len(a), bool)

    def none(self, n: int):
        return obj([None] * n)

    def no_part(self, n: int):
        return obj([()] * n)

    def where(self, mask, a, b):
        return obj(x if m else y for m, x, y in zip(mask, a, b, strict=True))

    def join(self, parts):
        return np.concatenate(parts) if parts else obj([])

    def points(self, O, D, t):
        return obj(simplest_vec(o + d * x) for o, d, x in zip(O, D, t, strict=True))

    def normals(self, shape, P, part):
        return obj(shape.normal_at(p, q) for p, q in zip(P, part, strict=True))

    def sign(self, x) -> np.ndarray:
        return np.array([sign(v) for v in x], int)

    def below(self, s, one) -> np.ndarray:
        """s < 1, where s exists: (certainly below, unsure)."""
        b = np.array([v is not None and compare(v, 1) < 0 for v in s], bool)
        return b, np.zeros(len(b), bool)

    def dot(self, A, B):
        return obj(simplest(a.dot(b)) for a, b in zip(A, B, strict=True))

    def flip(self, mask, V):
        return obj(-v if m else v for m, v in zip(mask, V, strict=True))

    def vwhere(self, mask, A, B):
        return self.where(mask, A, B)

    def towards(self, point: Vec3, P):
        return obj(simplest_vec(point - p) for p in P)

    def cosine(self, N, L):
        """n·L/|L| for unit n, and the unit L."""
        units = obj(simplest_vec(v / v.norm()) for v in L)
        return obj(simplest(n.dot(u)) for n, u in zip(N, units, strict=True)), units

    def colour(self, c, n: int) -> np.ndarray:
        out = np.empty((n, 3), dtype=object)
        out[:] = [exact(x) for x in c]
        return out

    def value(self, x):
        return x

    def plain(self, x):
        """A value as a record keeps it."""
        return x

    def tidy(self, colours: np.ndarray) -> np.ndarray:
        return np.vectorize(simplest, otypes=[object])(colours) if colours.size else colours

    def reflect(self, D, N):
        sols = [reflect_direction(d, normal=n) for d, n in zip(D, N, strict=True)]
        return obj(s.result.reflected for s in sols), np.ones(len(sols), bool), sols

    def refract(self, D, N, ior, fresnel):
        """(T, R, tir, reflectance, sure, working) with the core's refraction at each ray."""
        sols = [refract(d, n, ior) for d, n in zip(D, N, strict=True)]
        res = [s.result for s in sols]
        tir = np.array([r.total_internal_reflection for r in res], bool)
        splits = [fresnel_split(r, fresnel) if fresnel else None for r in res]
        refl = obj(
            f.result.reflectance if f else (1 if r.total_internal_reflection else 0)
            for f, r in zip(splits, res, strict=True)
        )
        T = obj(r.refracted for r in res)
        R = obj(r.reflected for r in res)
        return T, R, tir, refl, np.ones(len(res), bool), list(zip(sols, splits, strict=True))


class Float:
    """float64: scalars (n,), vectors (n, 3); directions kept unit. ``explain``: the forms
    also name their near decisions (a traced ray's, not a picture's)."""

    name = "float"
    explain = False
    working = False

    def approx(self, V) -> np.ndarray:
        return V

    def rays(self, rays: list[Ray]):
        O = np.array([cf.vec(r.origin) for r in rays]).reshape(-1, 3)
        D = np.array([cf.vec(r.direction) for r in rays]).reshape(-1, 3)
        return O, cf.unit(D)

    def form(self, shape):
        return shape.floats()

    def ahead(self, form, O, D, left, part):
        """(t, part, why): ``why`` names a decision of the shape's float form that was within
        the rounding ('' where none), for the trace's ``uncertain``."""
        form.near = self.explain
        h = form.hits(O, D, left, part)
        t, p = h.nearest_ahead()
        return t, p, h.why

    def less(self, a, b):
        return ~np.isnan(a) & (np.isnan(b) | (a < b))

    def unsure(self, a, b):
        return np.zeros(len(a), bool)

    def none(self, n: int):
        return np.full(n, np.nan)

    def no_part(self, n: int):
        return np.zeros(n, np.int64)

    def where(self, mask, a, b):
        return np.where(mask, a, b)

    def join(self, parts):
        return np.concatenate(parts) if parts else np.empty((0, 3))

    def points(self, O, D, t):
        return O + t[:, None] * D

    def normals(self, form, P, part):
        return form.normals(P, part)

    def sign(self, x) -> np.ndarray:
        return np.sign(x).astype(int)

    def below(self, s, one) -> tuple[np.ndarray, np.ndarray]:
        return s < 1.0, np.zeros(len(s), bool)  # NaN compares False

    def dot(self, A, B):
        return cf.dot(A, B)

    def flip(self, mask, V):
        return np.where(mask[:, None], -V, V)

    def vwhere(self, mask, A, B):
        return np.where(mask[:, None], A, B)

    def towards(self, point: Vec3, P):
        return cf.vec(point)[None] - P

    def cosine(self, N, L):
        units = cf.unit(L)
        return cf.dot(N, units), units

    def colour(self, c, n: int) -> np.ndarray:
        return np.broadcast_to(np.array(_floats(tuple(c))), (n, 3)).copy()

    def value(self, x):
        return x

    def tidy(self, colours):
        return colours

    def plain(self, x):
        return x

    def reflect(self, D, N):
        return cf.reflect(D, N), np.ones(len(D), bool), None

    def refract(self, D, N, ior, fresnel):
        T, R, tir, n1, n2, ci, ct = cf.refract(D, N, ior)
        refl = np.zeros(len(D)) if not fresnel else cf.fresnel(fresnel, n1, n2, ci, ct)
        return T, R, tir, np.where(tir, 1.0, refl), np.ones(len(D), bool), None


class Adaptive:
    """Bounded floats: every value with a rigorous bound; each decision certain, or the ray is
    unsure (``why`` names the decision)."""

    name = "adaptive"
    working = False

    def approx(self, V: BVec) -> np.ndarray:
        return V.values()

    def rays(self, rays: list[Ray]):
        parts = [(bvec(r.origin), bvec(r.direction)) for r in rays]
        return BVec.join([p[0] for p in parts]), BVec.join([p[1] for p in parts])

    def form(self, shape):
        return shape.bounded()

    def ahead(self, form, O, D, left, part):
        """The first crossing certainly ahead; ``unsure`` (with ``why``) where the form's
        decisions or the sign of a crossing's t are not certain."""
        h = form.hits(O, D, left, part)
        s = np.stack([cb.sign3(h.t[:, j]) for j in range(h.t.v.shape[1])], axis=1)
        exists = h.event >= 0
        sign_unsure = (exists & (s == 2)).any(axis=1)
        unsure = ~h.certain | sign_unsure
        key = np.where(exists & (s == 1), h.t.v, np.inf)
        col = key.argmin(axis=1)
        idx = np.arange(len(col))
        found = np.isfinite(key[idx, col])
        t = Bounded(np.where(found, h.t.v[idx, col], np.nan), np.where(found, h.t.e[idx, col], 0.0))
        why = np.where(~h.certain, h.why, np.where(sign_unsure, "ahead", ""))
        return t, np.where(found, h.part[idx, col], 0), (unsure, why)

    def less(self, a: Bounded, b: Bounded):
        with np.errstate(invalid="ignore"):
            return ~np.isnan(a.v) & (np.isnan(b.v) | (a.hi() < b.lo()))

    def unsure(self, a: Bounded, b: Bounded):
        """Both exist, and neither is certainly less nor are they exactly equal."""
        both = ~np.isnan(a.v) & ~np.isnan(b.v)
        with np.errstate(invalid="ignore"):
            apart = (a.hi() < b.lo()) | (b.hi() < a.lo())
        exact_tie = (a.v == b.v) & (a.e == 0) & (b.e == 0)
        return both & ~apart & ~exact_tie

    def none(self, n: int):
        return Bounded(np.full(n, np.nan), np.zeros(n))

    def no_part(self, n: int):
        return np.zeros(n, np.int64)

    def where(self, mask, a: Bounded, b: Bounded):
        return Bounded(np.where(mask, a.v, b.v), np.where(mask, a.e, b.e))

    def join(self, parts):
        if parts and isinstance(parts[0], BVec):
            return BVec.join(parts)
        return Bounded.join(parts) if parts else Bounded(np.empty(0))

    def points(self, O: BVec, D: BVec, t: Bounded):
        return O + D.scale(t)

    def normals(self, form, P, part):
        return form.normals(P, part)

    def sign(self, x: Bounded) -> np.ndarray:
        return cb.sign3(x)

    def below(self, s: Bounded, one) -> tuple[np.ndarray, np.ndarray]:
        """s < 1: (certainly, unsure)."""
        d = cb.sign3(s - 1.0)
        has = ~np.isnan(s.v)
        return has & (d == -1), has & (d == 2)

    def dot(self, A: BVec, B: BVec):
        return A.dot(B)

    def flip(self, mask, V: BVec):
        return V.scale(Bounded(np.where(mask, -1.0, 1.0)))

    def vwhere(self, mask, A: BVec, B: BVec):
        return BVec(*(self.where(mask, a, c) for a, c in zip(A, B, strict=True)))

    def towards(self, point: Vec3, P: BVec):
        one = bvec(point)
        n = len(P)
        return BVec(*(Bounded(np.repeat(c.v, n), np.repeat(c.e, n)) for c in one)) - P

    def cosine(self, N: BVec, L: BVec):
        units = L.unit()
        return N.dot(units), units

    def colour(self, c, n: int) -> np.ndarray:
        return np.broadcast_to(np.array(_floats(tuple(c))), (n, 3)).copy()

    def value(self, x: Bounded):
        return x.v

    def tidy(self, colours):
        return colours

    def plain(self, x):
        """A bounded value as plain floats (its bound goes to the record separately)."""
        if isinstance(x, BVec):
            return x.values()
        return float(x.v) if isinstance(x, Bounded) else x

    def reflect(self, D: BVec, N: BVec):
        _, _, _, R, certain = cb.reflect(D, N)
        return R, certain, None

    def refract(self, D: BVec, N: BVec, ior, fresnel):
        inside = Bounded(np.full(len(D), float(ior)), np.full(len(D), cb.to_float(ior)[1]))
        T, R, tir, n1, n2, ci, ct, certain = cb.refract(D, N, inside)
        refl = np.zeros(len(D))
        if fresnel:
            # the split's weights carry R's bound: near the critical angle cos θt = √k is known
            # only to √(k's bound), and a colour weighted by it would not be certain
            with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
                share = cb.fresnel(fresnel, n1, n2, ci, ct)
            refl = share.v
            certain = certain & (tir | (share.abs_bound() <= FRESNEL_BOUND))
        return T, R, tir, np.where(tir, 1.0, refl), certain, None


#: the largest bound on a Fresnel share that adaptive certifies a split's weights with: a
#: colour then moves by at most this (relative) from the exact one
FRESNEL_BOUND = 2.0**-40

ARITHMETICS = {"exact": Exact, "float": Float, "adaptive": Adaptive}
