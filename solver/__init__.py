"""raysolve: the maths of ray tracing, solved exactly, with the working shown as the notes show it.

Library first: everything the CLI prints comes from these functions.

>>> from solver import solve_text
>>> solve_text("plane", ray="(1, 0, 0) + t(1, 0, -2)", plane="x + 2y - z - 3 = 0").result.hit.t
2/3
"""

from . import notebook as _notebook  # noqa: F401  (Jupyter reprs of a Solution)
from .api import solve_text
from .core import (
    Box,
    Plane,
    Ray,
    Solution,
    Sphere,
    Vec3,
    reflect_direction,
    reflect_off_sphere,
    solve_box,
    solve_plane,
    solve_sphere,
    sphere_normal,
)

__version__ = "0.1.0"

__all__ = [
    "Box",
    "Plane",
    "Ray",
    "Solution",
    "Sphere",
    "Vec3",
    "__version__",
    "reflect_direction",
    "reflect_off_sphere",
    "solve_box",
    "solve_plane",
    "solve_sphere",
    "solve_text",
    "sphere_normal",
]
