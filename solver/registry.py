"""The one table of shapes: how each kind is named, read from text and offered on the command
line. Everything else about a shape (its crossings, normal, working, float and bounded forms)
is its own module's, in :mod:`solver.core.shapes`; the CLI, the API, the checker, practice,
documents, plots, JSON and scenes find a kind here, and nothing else tests a kind's name.

Adding a shape: its module in ``solver/core/shapes/``, its words in ``templates/``, a reader
in ``solver/parse/`` if it needs a new syntax, and one line in :data:`SHAPES` below.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .core import shapes as s
from .core.shapes import box_working, cylinder, plane, sphere_working, triangle
from .errors import RaysolveError
from .parse import parse_box, parse_plane, parse_sphere
from .parse.solids import parse_cylinder, parse_triangle


@dataclass(frozen=True)
class Kind:
    """One kind of shape: ``name`` (the command, the option, the JSON kind and the scene
    file's key), its class, its reader, and the help a student sees."""

    name: str
    shape: type
    read: Callable[[str], Any]
    solve: Callable[[Any, Any], Any]  # (ray, shape) → Solution: the notes' working, exactly
    conclude: Callable[..., None]  # (working, ray, shape, result): what the ray itself does
    example: str  # the shape as typed, for --help
    ray: str  # a ray that meets it, for the command's example
    summary: str  # what the command finds
    section: str = ""  # where the notes teach it

    @property
    def option(self) -> str:
        return f"--{self.name}"


SHAPES: dict[str, Kind] = {
    k.name: k
    for k in (
        Kind(
            "plane",
            s.Plane,
            parse_plane,
            plane.solve_plane,
            plane.conclude,
            "x + 2y - z - 3 = 0",
            "(1, 0, 0) + t(1, 0, -2)",
            "Where a ray meets a plane, and whether it hits the front or the back",
            "§1.1",
        ),
        Kind(
            "box",
            s.Box,
            parse_box,
            box_working.solve_box,
            box_working.conclude,
            "x=0, x=5, y=0, y=4, z=0, z=-2",
            "(9, 0, 0) + t(-1, 0.5, -0.5)",
            "Which faces of an axis-aligned box a ray crosses: entry and exit",
            "§1.2",
        ),
        Kind(
            "sphere",
            s.Sphere,
            parse_sphere,
            sphere_working.solve_sphere,
            sphere_working.conclude,
            "x^2 + y^2 + z^2 = 5",
            "(-3, 0, 0) + t(1, 1, 0)",
            "Every point where a ray meets a sphere, and which it meets first",
            "§1.3",
        ),
        Kind(
            "cylinder",
            s.Cylinder,
            parse_cylinder,
            cylinder.solve_cylinder,
            cylinder.conclude,
            "from (0, 0, 0) to (0, 2, 0) radius 1",
            "(-5, 1, 0) + t(1, 0, 0)",
            "Every point where a ray meets a cylinder (its side and caps), and which comes first",
        ),
        Kind(
            "triangle",
            s.Triangle,
            parse_triangle,
            triangle.solve_triangle,
            triangle.conclude,
            "(0, 0, 0), (1, 0, 0), (0, 1, 0)",
            "(1/4, 1/4, 5) + t(0, 0, -1)",
            "Where a ray meets a triangle: its plane, then inside or outside",
        ),
    )
}


def kind(name: str) -> Kind:
    """The kind called ``name``; an unknown name gets the list of the known ones."""
    try:
        return SHAPES[name]
    except KeyError:
        known = ", ".join(SHAPES)
        raise RaysolveError(f"no kind of shape {name!r}; the kinds are {known}") from None


def of(shape: object) -> Kind:
    """The kind of a shape object."""
    return SHAPES[shape.kind]  # type: ignore[attr-defined]


def solve(ray, shape):
    """The shape's exact Solution for the ray, with the notes' working."""
    return of(shape).solve(ray, shape)


def shape_in(problem: dict) -> object | None:
    """The shape of a problem (``Solution.problem``), whichever kind it is."""
    return next((problem[k] for k in SHAPES if problem.get(k) is not None), None)
