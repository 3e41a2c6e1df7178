"""The reflection formula R = 2(n·L)n − L with any n: the engine's own reflection takes a unit
normal, and the checker needs the formula with the student's own vectors (a normal that is not a
unit vector, a rounded L, the sign of n·L confused) to recognise what they worked out."""

from __future__ import annotations

from functools import lru_cache

from ..core.exact import simplest
from ..core.vector import Vec3


def reflect_formula(normal: Vec3, light: Vec3, sign_of_dot: int = 1) -> Vec3:
    """R = 2(n·L)n − L (n need not be a unit vector: that is one of the mistakes).

    ``sign_of_dot=-1`` gives −2(n·L)n − L, what comes of the sign of n·L confused.
    """
    return _reflect(normal, light, sign_of_dot)


@lru_cache(maxsize=4096)
def _reflect(normal: Vec3, light: Vec3, sign_of_dot: int = 1) -> Vec3:
    k = 2 * sign_of_dot * normal.dot(light)
    return Vec3(*(simplest(k * a - b) for a, b in zip(normal, light, strict=True)))
