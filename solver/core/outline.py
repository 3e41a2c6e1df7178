"""A shape as its picture draws it, in floats: what each shape's ``outline(ray, crossings)``
returns (numpy; imported only when a picture is drawn). The shape decides the geometry — its
edges, the pieces of surface to shade, the wireframe over a curved surface, where its middle
is, how far along the ray the picture runs and which side the eye should be on; the picture
draws it in :mod:`solver.render.plotparts` and knows no kind of shape.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
import sympy as sp

from ..record import frozen
from .crossings import Crossings
from .entities import Ray

Grid = tuple[np.ndarray, np.ndarray, np.ndarray]  # x, y, z over a rectangle of parameters


@frozen
class Patch:
    """A piece of surface, shaded: the grid of its points and its border (or none)."""

    grid: Grid
    border: np.ndarray | None = None  # k×3, a closed polyline


@frozen
class Arrow:
    """A surface's normal drawn at a point: where, the arrow, and the vector its label shows."""

    at: np.ndarray
    arrow: np.ndarray
    value: Any


@frozen
class Outline:
    """What the picture draws of a shape and how it frames the ray.

    ``centre`` and ``size`` are the middle of what is drawn and its radius, roughly (the
    arrows of a reflection are drawn that big); ``reach`` is the t the ray is drawn to;
    ``facing`` the direction the eye should be on (the side the ray comes from); ``faces``
    surface normals the eye should not see edge on; ``see`` points the view must hold;
    ``normal`` a surface's normal, drawn at its hit.
    """

    centre: np.ndarray
    size: float
    reach: float = 0.0
    edges: tuple[np.ndarray, ...] = ()  # polylines, k×3
    patches: tuple[Patch, ...] = ()
    wires: tuple[Grid, ...] = ()
    see: tuple[np.ndarray, ...] = ()
    faces: tuple[np.ndarray, ...] = ()
    facing: np.ndarray | None = None
    normal: Arrow | None = None


def floats(vec: Iterable[Any]) -> np.ndarray:
    """An exact vector as float64 (each component correctly rounded)."""
    return np.array([number(c) for c in vec], dtype=float)


def number(x: Any) -> float:
    return float(sp.N(x, 17))


def unit(a: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(a))
    return a / n if n > 0 else a


def perp(a: np.ndarray) -> np.ndarray:
    """A unit vector at right angles to ``a``."""
    for p in (np.array([0.0, 0, 1]), np.array([1.0, 0, 0])):
        q = p - np.dot(p, unit(a)) * unit(a)
        if np.linalg.norm(q) > 1e-6:
            return unit(q)
    return np.array([0.0, 1, 0])


def square(centre: np.ndarray, n: np.ndarray, half: float) -> tuple[Patch, list[np.ndarray]]:
    """The square of side 2·half about ``centre`` at right angles to ``n``, and its corners."""
    u = perp(n)
    w = np.cross(unit(n), u)
    s = np.array([-half, half])
    a, b = np.meshgrid(s, s)
    grid = tuple(centre[i] + a * u[i] + b * w[i] for i in range(3))
    corners = [centre + i * half * u + j * half * w for i in (-1, 1) for j in (-1, 1)]
    border = np.array([corners[k] for k in (0, 1, 3, 2, 0)])
    return Patch(grid, border), corners  # type: ignore[arg-type]


def ring(centre: np.ndarray, axis: np.ndarray, radius: float, steps: int = 49) -> np.ndarray:
    """The circle of ``radius`` about ``centre`` at right angles to ``axis``, closed."""
    u = perp(axis)
    w = np.cross(unit(axis), u)
    a = np.linspace(0, 2 * np.pi, steps)[:, None]
    return centre + radius * (np.cos(a) * u + np.sin(a) * w)


def ray_floats(ray: Ray) -> tuple[np.ndarray, np.ndarray]:
    return floats(ray.origin), floats(ray.direction)


def reach(
    ray: Ray, ts: Sequence[float], centre: np.ndarray, past: float, stretch: float, least: float
) -> float:
    """How far the picture's ray runs: ``stretch`` times the furthest of the crossings and
    ``past`` times the t nearest the shape's centre, and at least a length of ``least``."""
    p0, v = ray_floats(ray)
    closest = float(np.dot(centre - p0, v) / np.dot(v, v))
    t_end = max([*ts, past * closest, 0.0]) * stretch
    return max(t_end, least / np.linalg.norm(v))


def crossing_ts(found: Crossings) -> list[float]:
    return [number(c.t) for c in found]


def towards_start(ray: Ray, found: Crossings) -> np.ndarray | None:
    """The eye on the side the ray comes from: back along it from its first crossing."""
    if not found.items:
        return None
    p0, v = ray_floats(ray)
    first = found.items[0]
    return unit(p0 - floats(first.point)) if number(first.t) > 0 else -unit(v)


def surface_side(ray: Ray, centre: np.ndarray, n: np.ndarray) -> np.ndarray:
    """A flat surface's normal on the side the ray starts (or, from on it, comes from)."""
    p0, v = ray_floats(ray)
    side = np.sign(np.dot(p0 - centre, n)) or (-np.sign(np.dot(v, n)) or 1.0)
    return side * unit(n)
