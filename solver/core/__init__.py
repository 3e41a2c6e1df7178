"""The exact engine: entities, the shapes and their crossings, reflection, and the working.

Imports sympy only (never rich, typer, jinja2 or numpy; a shape's float forms import numpy
when they are asked for), so it is cheap and safe to embed.
"""

from .crossings import Crossing, Crossings, Event, Line, Start, Where
from .derivation import Derivation, Step
from .entities import Ray
from .reflect import reflect_direction, reflect_off, reflect_off_sphere, sphere_normal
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
from .shapes import SHAPES, Box, Cylinder, Plane, Sphere, Triangle
from .shapes.box_working import solve_box
from .shapes.plane import solve_plane
from .shapes.sphere_working import solve_sphere
from .vector import Vec3

__all__ = [
    "SHAPES",
    "Box",
    "BoxEvent",
    "BoxResult",
    "Crossing",
    "Crossings",
    "Cylinder",
    "Derivation",
    "Event",
    "Face",
    "Hit",
    "Line",
    "NormalResult",
    "Plane",
    "PlaneResult",
    "Ray",
    "ReflectResult",
    "Solution",
    "Sphere",
    "SphereResult",
    "Start",
    "Step",
    "Triangle",
    "Vec3",
    "Where",
    "reflect_direction",
    "reflect_off",
    "reflect_off_sphere",
    "solve_box",
    "solve_plane",
    "solve_sphere",
    "sphere_normal",
]
