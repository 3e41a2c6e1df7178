"""Scenes: a ray through several objects with only the effects the scene calls for.

:func:`load_scene` reads a TOML scene file; :func:`trace_scene` follows a ray exactly with its
working; :mod:`solver.scene.render` draws the picture with numpy (imported only when used).
"""

from .effects import ALL_EFFECTS, Counts, effects_for
from .load import SceneError, load_scene, parse_scene, parse_size
from .model import Camera, Light, Material, Primitive, Scene
from .trace import Tracer, TraceResult, trace_pixel, trace_scene

__all__ = [
    "ALL_EFFECTS",
    "Camera",
    "Counts",
    "Light",
    "Material",
    "Primitive",
    "Scene",
    "SceneError",
    "TraceResult",
    "Tracer",
    "effects_for",
    "load_scene",
    "parse_scene",
    "parse_size",
    "trace_pixel",
    "trace_scene",
]
