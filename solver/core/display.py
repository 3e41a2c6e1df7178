"""The notes' way of writing the ray, and any entity as working values (printed later by any
format). Each shape writes itself (its ``math()``, in its own module)."""

from __future__ import annotations

from typing import Any

from .entities import Ray
from .exact import T
from .working import Eq, Implicit, Math, Sym, Terms, eq


def ray_math(ray: Ray) -> Eq:
    """P = (1, 0, 0) + t(1, 0, −2)."""
    return eq(Sym("P", vector=True), Terms((ray.origin, Implicit((T, ray.direction)))))


def as_math(value: Any) -> Math:
    """An entity as the notes write it (a ray, or any shape through its ``math()``); any other
    value unchanged."""
    if isinstance(value, Ray):
        return ray_math(value)
    shown = getattr(value, "math", None)
    return shown() if callable(shown) and hasattr(value, "crossings") else value
