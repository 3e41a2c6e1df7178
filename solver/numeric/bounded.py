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


class Bounded:
    """An array of doubles ``v`` with a bound ``e`` on each one's error (see the module)."""

    __slots__ = ("v", "e")

    def __init__(self, v: object, e: object = 0.0) -> None:
        self.v = np.asarray(v, dtype=np.float64)
        self.e = np.broadcast_to(np.asarray(e, dtype=np.float64), self.v.shape)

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
        z = self.v * o.v
        e = np.abs(self.v) * o.e + np.abs(o.v) * self.e + self.e * o.e + U * np.abs(z)
        return Bounded(z, e)

    __rmul__ = __mul__

    def __truediv__(self, other: object) -> Bounded:
        o = Bounded.of(other)
        with np.errstate(divide="ignore", invalid="ignore"):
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

    def bounds(self) -> np.ndarray:
        return np.stack([c.abs_bound() for c in self], axis=-1)
