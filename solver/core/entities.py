"""The objects of the notes, as immutable exact values validated when they are made.

Every number is a real sympy value (``16.5`` typed by a student is ``33/2``). A constructor
that is handed something that cannot exist raises :class:`GeometryError` with a sentence a
student understands.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..errors import GeometryError
from .exact import sign
from .vector import AXES, Scalar, Vec3, exact


def _real(value: object, what: str) -> sp.Expr:
    v = exact(value)
    if not isinstance(v, sp.Expr) or v.free_symbols or v.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise GeometryError(f"{what} must be a finite real number, not {v}")
    if v.is_real is False:
        raise GeometryError(f"{what} must be a real number, not {v}")
    return v


def _vec(value: object, what: str) -> Vec3:
    v = Vec3.of(value)
    return Vec3(*(_real(c, f"{what}'s {a}-component") for a, c in zip(AXES, v, strict=True)))


def _positive(value: sp.Expr) -> bool:
    return sign(value) > 0


@dataclass(frozen=True)
class Ray:
    """P = P0 + t·v: ``origin`` is P0, ``direction`` is v (any non-zero length)."""

    origin: Vec3
    direction: Vec3

    def __post_init__(self) -> None:
        object.__setattr__(self, "origin", _vec(self.origin, "the ray's start"))
        object.__setattr__(self, "direction", _vec(self.direction, "the ray's direction"))
        if self.direction.is_zero():
            raise GeometryError("the ray's direction is the zero vector (0, 0, 0): it goes nowhere")

    def at(self, t: object) -> Vec3:
        """The point P(t) = P0 + t·v."""
        return self.origin + self.direction * exact(t)


@dataclass(frozen=True)
class Plane:
    """a·x + b·y + c·z + ``constant`` = ``rhs``, kept in the form it was written.

    ``normal`` is (a, b, c). The front of the plane is the side the normal points to.
    """

    normal: Vec3
    constant: Scalar = sp.Integer(0)
    rhs: Scalar = sp.Integer(0)

    def __post_init__(self) -> None:
        object.__setattr__(self, "normal", _vec(self.normal, "the plane's normal"))
        object.__setattr__(self, "constant", _real(self.constant, "the plane's constant"))
        object.__setattr__(self, "rhs", _real(self.rhs, "the plane's right-hand side"))
        if self.normal.is_zero():
            raise GeometryError(
                "the plane's normal is the zero vector: "
                "an equation with no x, y or z in it is not a plane"
            )

    @classmethod
    def through(cls, point: Vec3, normal: Vec3) -> Plane:
        """The plane through ``point`` with ``normal``: n·P = n·P0."""
        normal = _vec(normal, "the plane's normal")
        return cls(normal, 0, normal.dot(_vec(point, "the plane's point")))

    @property
    def offset(self) -> Scalar:
        """k in n·P = k."""
        return self.rhs - self.constant

    def value_at(self, point: Vec3) -> Scalar:
        """n·P − k: zero on the plane, positive in front."""
        return self.normal.dot(point) - self.offset


@dataclass(frozen=True)
class Box:
    """An axis-aligned box lo ≤ P ≤ hi (each axis with positive thickness)."""

    lo: Vec3
    hi: Vec3

    def __post_init__(self) -> None:
        lo = _vec(self.lo, "the box's corner")
        hi = _vec(self.hi, "the box's corner")
        ordered = []
        for axis, a, b in zip(AXES, lo, hi, strict=True):
            if sign(a - b) == 0:
                raise GeometryError(
                    f"the box has zero thickness in {axis}: both {axis}-faces are {axis} = {a}"
                )
            ordered.append((a, b) if _positive(b - a) else (b, a))
        object.__setattr__(self, "lo", Vec3(*(p[0] for p in ordered)))
        object.__setattr__(self, "hi", Vec3(*(p[1] for p in ordered)))

    def contains(self, point: Vec3) -> bool:
        """True when the point is inside the box or on its surface."""
        return all(
            sign(p - a) >= 0 and sign(b - p) >= 0
            for p, a, b in zip(point, self.lo, self.hi, strict=True)
        )

    def faces(self) -> list[tuple[int, Scalar]]:
        """The six faces as (axis index, value): x = lo, x = hi, y = lo, …"""
        return [(i, v) for i in range(3) for v in (self.lo[i], self.hi[i])]


@dataclass(frozen=True)
class Sphere:
    """(x − a)² + (y − b)² + (z − c)² = r²: ``centre`` (a, b, c) and ``r2`` = r² > 0."""

    centre: Vec3
    r2: Scalar
    radius: Scalar = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "centre", _vec(self.centre, "the sphere's centre"))
        r2 = _real(self.r2, "the sphere's r²")
        if not _positive(r2):
            raise GeometryError(
                f"the sphere's r² must be positive, but it is {r2}: there is no sphere with r² ≤ 0"
            )
        object.__setattr__(self, "r2", r2)
        object.__setattr__(self, "radius", sp.sqrt(r2))

    @classmethod
    def with_radius(cls, centre: Vec3, radius: object) -> Sphere:
        r = _real(radius, "the sphere's radius")
        if not _positive(r):
            raise GeometryError(f"the sphere's radius must be positive, but it is {r}")
        return cls(centre, r**2)

    def value_at(self, point: Vec3) -> Scalar:
        """|P − C|² − r²: zero on the sphere, negative inside."""
        return (point - self.centre).norm2() - self.r2

    def at_origin(self) -> bool:
        return self.centre.is_zero()
