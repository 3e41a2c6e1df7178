"""The exact engine: entities, one solver per kind of object, reflection, and the working.

Imports sympy only (never rich, typer, jinja2 or numpy), so it is cheap and safe to embed.
"""

from .box import solve_box
from .derivation import Derivation, Step
from .entities import Box, Plane, Ray, Sphere
from .plane import solve_plane
from .reflect import reflect_direction, reflect_off_sphere, sphere_normal
from .results import (
    BoxEvent,
    BoxResult,
    Face,
    Hit,
    NormalResult,
    PlaneResult,
    ReflectResult,
    Solution,
    SphereResult,
)
from .sphere import solve_sphere
from .vector import Vec3

__all__ = [
    "Box",
    "BoxEvent",
    "BoxResult",
    "Derivation",
    "Face",
    "Hit",
    "NormalResult",
    "Plane",
    "PlaneResult",
    "Ray",
    "ReflectResult",
    "Solution",
    "Sphere",
    "SphereResult",
    "Step",
    "Vec3",
    "reflect_direction",
    "reflect_off_sphere",
    "solve_box",
    "solve_plane",
    "solve_sphere",
    "sphere_normal",
]
