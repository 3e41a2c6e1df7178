"""The ray, and the checks every entity makes of its numbers when it is made.

Every number is a real sympy value (``16.5`` typed by a student is ``33/2``). A constructor
that is handed something that cannot exist raises :class:`GeometryError` with a sentence a
student understands.
"""

from __future__ import annotations

import sympy as sp

from ..errors import GeometryError
from ..record import frozen, once
from .scalar import one_surd
from .vector import AXES, Vec3, exact


def real(value: object, what: str) -> sp.Expr:
    v = exact(value)
    if v.is_Rational or one_surd(v) is not None:  # finite and real: sympy's checks not needed
        return v
    if not isinstance(v, sp.Expr) or v.free_symbols or v.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise GeometryError(f"{what} must be a finite real number, not {v}")
    if v.is_real is False:
        raise GeometryError(f"{what} must be a real number, not {v}")
    return v


def vector(value: object, what: str) -> Vec3:
    v = Vec3.of(value)
    for a, c in zip(AXES, v, strict=True):
        if not (c.is_Rational or one_surd(c) is not None):  # real(c) is c, or it raises
            real(c, f"{what}'s {a}-component")
    return v


@frozen
class Ray:
    """P = P0 + t·v: ``origin`` is P0, ``direction`` is v (any non-zero length)."""

    origin: Vec3
    direction: Vec3

    def __post_init__(self) -> None:
        object.__setattr__(self, "origin", vector(self.origin, "the ray's start"))
        object.__setattr__(self, "direction", vector(self.direction, "the ray's direction"))
        if self.direction.is_zero():
            raise GeometryError("the ray's direction is the zero vector (0, 0, 0): it goes nowhere")

    @once
    def rational(self) -> bool:
        """Whether every number of the ray is rational (then P(t) is worked out in whole
        numbers); found at the first question and kept, as the ray is immutable."""
        o, d = self.origin, self.direction
        return all(c.is_Rational for c in (o.x, o.y, o.z, d.x, d.y, d.z))

    def at(self, t: object) -> Vec3:
        """The point P(t) = P0 + t·v."""
        return self.origin + self.direction * exact(t)
