"""Float64 values carried with a rigorous bound on their distance from the exact value.

A :class:`Bounded` is an array ``v`` of doubles and an array ``e`` with |exact − v| ≤ e, where
"exact" is the value the exact engine would compute from the problem as typed (a decimal 0.1
is 1/10, not the double nearest it). Each operation adds the error it inherits (first-order
and second-order terms, as in Higham ch. 3) and its own rounding, u|result| with u = 2⁻⁵³.
The bounds are themselves computed in floats, rounded to nearest; :meth:`Bounded.certain_sign`
inflates them by 2⁻⁴⁰ (far more than the few hundred roundings of any expression here can
lose) before it decides anything, so a decision it makes is the exact engine's decision.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import sympy as sp

U = 2.0**-53
_INFLATE = 1 + 2.0**-40
_TINY = 2.0**-1000  # covers underflow of any bound term to zero


def to_float(value: sp.Expr) -> tuple[float, float]:
    """The double nearest an exact value, and a bound on the difference (0 when it is exact)."""
    if value.is_Rational:
        f = float(Fraction(int(value.p), int(value.q)))  # correctly rounded
        if sp.Rational(f) == value:
            return f, 0.0
        return f, U * abs(f) * _INFLATE + 2.0**-1074
    f = float(value.evalf(40))
    return f, 2 * U * abs(f) + 2.0**-1074


def _times(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a·b for the terms of an error bound, with 0·∞ = 0: an exact zero times a value whose
    error is unbounded (∞, but the value itself finite) adds no error, where a plain 0·∞ would
    make the whole bound NaN."""
    with np.errstate(invalid="ignore"):
        return np.where((a == 0) | (b == 0), 0.0, a * b)


class Bounded:
    """An array of doubles ``v`` with a bound ``e`` on each one's error (see the module)."""

    __slots__ = ("v", "e")

    def __init__(self, v: object, e: object = 0.0) -> None:
        self.v = np.asarray(v, dtype=np.float64)
        e = np.asarray(e, dtype=np.float64)
        # an operation's bound has the value's shape already: broadcast only a scalar bound
        self.e = e if e.shape == self.v.shape else np.broadcast_to(e, self.v.shape)

    @staticmethod
    def of(x: object) -> Bounded:
        return x if isinstance(x, Bounded) else Bounded(x, 0.0)

    def __add__(self, other: object) -> Bounded:
        o = Bounded.of(other)
        z = self.v + o.v
        return Bounded(z, self.e + o.e + U * np.abs(z))

    __radd__ = __add__

    def __sub__(self, other: object) -> Bounded:
        o = Bounded.of(other)
        z = self.v - o.v
        return Bounded(z, self.e + o.e + U * np.abs(z))

    def __rsub__(self, other: object) -> Bounded:
        return Bounded.of(other) - self

    def __neg__(self) -> Bounded:
        return Bounded(-self.v, self.e)

    def __mul__(self, other: object) -> Bounded:
        o = Bounded.of(other)
        with np.errstate(over="ignore", invalid="ignore"):  # an overflow's bound is ∞: undecided
            z = self.v * o.v
            e = np.abs(self.v) * o.e + np.abs(o.v) * self.e + self.e * o.e + U * np.abs(z)
        bad = np.isnan(e)
        if bad.any():  # 0·∞ in a term: recompute those with 0·∞ = 0 (see _times)
            x, y = np.abs(self.v), np.abs(o.v)
            safe = _times(x, o.e) + _times(y, self.e) + _times(self.e, o.e) + U * np.abs(z)
            e = np.where(bad, safe, e)
        return Bounded(z, e)

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> Bounded:
        o = Bounded.of(other)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            z = self.v / o.v
            room = np.abs(o.v) - o.e  # the divisor is at least this far from 0
            e = (np.abs(self.v) * o.e + np.abs(o.v) * self.e) / (np.abs(o.v) * room)
            e = np.where(room > 0, e + U * np.abs(z), np.inf)
        return Bounded(z, e)

    def __rtruediv__(self, other: object) -> Bounded:
        return Bounded.of(other) / self

    def sqrt(self) -> Bounded:
        """√x with |√X − √x| ≤ min(e/√x, √e); the caller makes sure X ≥ 0."""
        x = np.maximum(self.v, 0.0)
        z = np.sqrt(x)
        with np.errstate(divide="ignore", invalid="ignore"):
            e = np.minimum(np.where(x > 0, self.e / z, np.inf), np.sqrt(self.e))
        return Bounded(z, e + U * z)

    def abs_bound(self) -> np.ndarray:
        return self.e * _INFLATE + _TINY

    def certain_sign(self) -> np.ndarray:
        """−1 or 1 where the sign of the exact value is certain, 0 where it is not."""
        b = self.abs_bound()
        return np.where(self.v > b, 1, np.where(self.v < -b, -1, 0))

    def lo(self) -> np.ndarray:
        """The lower end; NaN where there is no bound (an infinite value with an infinite
        error), and every comparison with NaN is False, so callers count it as uncertain."""
        with np.errstate(invalid="ignore"):
            return self.v - self.abs_bound()

    def hi(self) -> np.ndarray:
        """The upper end; NaN where there is no bound (see :meth:`lo`)."""
        with np.errstate(invalid="ignore"):
            return self.v + self.abs_bound()

    def __getitem__(self, key: object) -> Bounded:
        return Bounded(self.v[key], self.e[key])

    @staticmethod
    def join(parts: list[Bounded]) -> Bounded:
        return Bounded(np.concatenate([p.v for p in parts]), np.concatenate([p.e for p in parts]))


class BVec:
    """Three :class:`Bounded` components, for the few vector steps of the adaptive solvers."""

    __slots__ = ("x", "y", "z")

    def __init__(self, x: Bounded, y: Bounded, z: Bounded) -> None:
        self.x, self.y, self.z = x, y, z

    @classmethod
    def of_arrays(cls, v: np.ndarray, e: np.ndarray) -> BVec:
        """From (N, 3) values and (N, 3) bounds (or (3,) for one vector shared by every ray)."""
        v, e = np.asarray(v, dtype=np.float64), np.asarray(e, dtype=np.float64)
        return cls(*(Bounded(v[..., i], e[..., i]) for i in range(3)))

    def __iter__(self):
        yield self.x
        yield self.y
        yield self.z

    def __add__(self, o: BVec) -> BVec:
        return BVec(self.x + o.x, self.y + o.y, self.z + o.z)

    def __sub__(self, o: BVec) -> BVec:
        return BVec(self.x - o.x, self.y - o.y, self.z - o.z)

    def __neg__(self) -> BVec:
        return BVec(-self.x, -self.y, -self.z)

    def scale(self, k: Bounded) -> BVec:
        return BVec(self.x * k, self.y * k, self.z * k)

    def dot(self, o: BVec) -> Bounded:
        return self.x * o.x + self.y * o.y + self.z * o.z

    def cross(self, o: BVec) -> BVec:
        return BVec(
            self.y * o.z - self.z * o.y, self.z * o.x - self.x * o.z, self.x * o.y - self.y * o.x
        )

    def unit(self) -> BVec:
        """This vector over its length (the length's bound carried through)."""
        return self.scale(1 / self.dot(self).sqrt())

    def values(self) -> np.ndarray:
        return np.stack([c.v for c in self], axis=-1)

    def __getitem__(self, key) -> BVec:
        return BVec(self.x[key], self.y[key], self.z[key])

    def __len__(self) -> int:
        return len(self.x.v)

    @staticmethod
    def join(parts: list[BVec]) -> BVec:
        return BVec(*(Bounded.join([getattr(p, a) for p in parts]) for a in "xyz"))

    def bounds(self) -> np.ndarray:
        return np.stack([c.abs_bound() for c in self], axis=-1)


def bounded(value) -> Bounded:
    """An exact scalar as a one-row Bounded: the nearest double and its error."""
    f, e = to_float(value if isinstance(value, sp.Basic) else sp.Integer(value))
    return Bounded(np.array([f]), np.array([e]))


def bvec(vec) -> BVec:
    """An exact vector as a one-row BVec."""
    return BVec(*(bounded(c) for c in vec))


def is_exact_zero(x: Bounded) -> np.ndarray:
    """Exactly zero: the value and its bound are both 0 (inputs and every step were exact)."""
    return (x.v == 0) & (x.e == 0)


def sign3(x: Bounded) -> np.ndarray:
    """The exact value's sign where it is certain (an exact zero is 0), else 2."""
    s = x.certain_sign()
    return np.where(is_exact_zero(x), 0, np.where(s == 0, 2, s))


@dataclass
class BoundedHits:
    """:class:`~solver.core.floats.FloatHits` with bounds: ``t`` a Bounded of shape (N, m);
    ``certain`` (N,) where every decision (the line's, each crossing's event and part, and the
    sign of each t against the ray's start) is certain; ``why`` names the first one that is not
    ('' where certain): tangent, first-root, ahead, parallel, slab, face, touch, part."""

    t: Bounded
    event: np.ndarray
    part: np.ndarray
    line: np.ndarray
    certain: np.ndarray
    why: np.ndarray


# --- reflection and refraction, bounded (the formulas of core/reflect.py and core/refract.py) ---


def reflect(D: BVec, N: BVec) -> tuple[BVec, BVec, Bounded, BVec, np.ndarray]:
    """(unit n, L = −v/|v|, n·L, R = 2(n·L)n − L, certain): certain unless n·L may be 0."""
    light = (-D).unit()
    n = N.unit()
    nl = n.dot(light)
    R = n.scale(nl * 2.0) - light
    return n, light, nl, R, sign3(nl) != 2


def refract(D: BVec, N: BVec, inside: Bounded, outside: Bounded | None = None):
    """Snell's law as :func:`solver.core.refract.refract` decides it, bounded: (T, R, tir, n1,
    n2, cos_i, cos_t, certain). Entering when N·d < 0; total internal reflection when
    k = 1 − η²(1 − cos²θi) ≤ 0 (the critical angle included); ``certain`` where both signs are
    certain (an exact zero is certain only when every step was exact)."""
    one = Bounded(np.ones(len(D.x.v)))
    outside = one if outside is None else outside
    d = D.unit()
    nd = N.dot(d)
    side = sign3(nd)
    entering = side == -1
    n1 = Bounded(np.where(entering, outside.v, inside.v), np.where(entering, outside.e, inside.e))
    n2 = Bounded(np.where(entering, inside.v, outside.v), np.where(entering, inside.e, outside.e))
    flip = Bounded(np.where(entering, 1.0, -1.0))
    n = N.scale(flip)
    eta = n1 / n2
    cos_i = -n.dot(d)
    k = one - eta * eta * (one - cos_i * cos_i)
    sk = sign3(k)
    tir = sk <= 0
    cos_t = Bounded(np.maximum(k.v, 0.0), k.e).sqrt()
    T = d.scale(eta) + n.scale(eta * cos_i - cos_t)
    R = d - n.scale(n.dot(d) * 2.0)
    certain = (side != 2) & (side != 0) & (sk != 2)
    return T, R, tir, n1, n2, cos_i, cos_t, certain


def fresnel(method: str, n1: Bounded, n2: Bounded, cos_i: Bounded, cos_t: Bounded) -> Bounded:
    """The reflected share R of :func:`solver.core.floats.fresnel`, bounded: Schlick's
    R0 + (1 − R0)(1 − cos θ)⁵, or the full equations for unpolarised light."""
    one = Bounded(np.ones(len(n1.v)))
    if method == "schlick":
        r0 = (n1 - n2) / (n1 + n2)
        r0 = r0 * r0
        denser = n1.v <= n2.v
        cos = Bounded(np.where(denser, cos_i.v, cos_t.v), np.where(denser, cos_i.e, cos_t.e))
        m = one - cos
        return r0 + (one - r0) * (m * m * m * m * m)
    rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t)
    rp = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i)
    return (rs * rs + rp * rp) * 0.5
