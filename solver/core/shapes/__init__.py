"""The shapes: one module each, holding everything about that shape — its exact crossings with
a line (a :class:`~solver.core.crossings.Crossings`), its normal (and the edge rule), the notes'
working, and its float64 and bounded forms (``floats()``, ``bounded()``) beside them.

Every shape answers the same small interface (as pbrt's shapes do): ``kind``, ``crossings(ray)``,
``normal_at(point, part)``, ``solve(ray)`` (a Solution with the working), ``math()`` (as the
notes write it), ``floats()`` and ``bounded()``. The registry of kinds is :mod:`solver.registry`.
"""

from .box import Box
from .cylinder import Cylinder
from .plane import Plane
from .sphere import Sphere
from .triangle import Triangle

SHAPES = (Plane, Box, Sphere, Cylinder, Triangle)

__all__ = ["SHAPES", "Box", "Cylinder", "Plane", "Sphere", "Triangle"]
