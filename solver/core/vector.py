"""Exact 3-vectors of sympy numbers."""

from __future__ import annotations

from collections.abc import Iterator

import sympy as sp

from ..record import frozen
from .scalar import Scalar, exact, sign

__all__ = ["AXES", "ORIGIN", "Scalar", "Vec3", "exact"]


@frozen
class Vec3:
    """An exact vector (x, y, z); immutable, hashable, and iterable as three sympy values."""

    x: Scalar
    y: Scalar
    z: Scalar

    def __post_init__(self) -> None:
        x, y, z = self.x, self.y, self.z
        if not (isinstance(x, sp.Basic) and isinstance(y, sp.Basic) and isinstance(z, sp.Basic)):
            for name, value in zip(("x", "y", "z"), (x, y, z), strict=True):
                object.__setattr__(self, name, exact(value))  # sympy values are kept as they are

    @classmethod
    def of(cls, values: object) -> Vec3:
        if isinstance(values, Vec3):
            return values
        x, y, z = values  # type: ignore[misc]
        return cls(x, y, z)

    def __iter__(self) -> Iterator[Scalar]:
        return iter((self.x, self.y, self.z))  # a tuple's iterator: no generator to resume

    def __getitem__(self, i: int) -> Scalar:
        return (self.x, self.y, self.z)[i]

    def __add__(self, other: Vec3) -> Vec3:
        return Vec3(self.x + other.x, self.y + other.y, self.z + other.z)

    def __sub__(self, other: Vec3) -> Vec3:
        return Vec3(self.x - other.x, self.y - other.y, self.z - other.z)

    def __neg__(self) -> Vec3:
        return Vec3(-self.x, -self.y, -self.z)

    def __mul__(self, k: object) -> Vec3:
        k = exact(k)
        return Vec3(k * self.x, k * self.y, k * self.z)

    __rmul__ = __mul__

    def __truediv__(self, k: object) -> Vec3:
        k = exact(k)
        return Vec3(self.x / k, self.y / k, self.z / k)

    def dot(self, other: Vec3) -> Scalar:
        return self.x * other.x + self.y * other.y + self.z * other.z

    def cross(self, other: Vec3) -> Vec3:
        return Vec3(
            self.y * other.z - self.z * other.y,
            self.z * other.x - self.x * other.z,
            self.x * other.y - self.y * other.x,
        )

    def norm2(self) -> Scalar:
        return self.dot(self)

    def norm(self) -> Scalar:
        return sp.sqrt(self.norm2())

    def is_zero(self) -> bool:
        return all(sign(c) == 0 for c in self)

    def unit(self) -> Vec3:
        """This vector over its length, each component simplified."""
        n = self.norm()
        return Vec3(*(sp.radsimp(c / n) for c in self))

    def as_tuple(self) -> tuple[Scalar, Scalar, Scalar]:
        return (self.x, self.y, self.z)


ORIGIN = Vec3(0, 0, 0)
AXES = ("x", "y", "z")
