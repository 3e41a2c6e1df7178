"""Scenes: a ray through several objects with only the effects the scene calls for.

:func:`load_scene` reads a TOML scene file; :func:`trace_scene` follows a ray exactly with its
working (:func:`trace_ray` in any mode); :mod:`solver.scene.picture` draws the picture with
numpy (imported only when used). All of them run the one tracer, :mod:`solver.scene.tracer`.
"""

from .effects import ALL_EFFECTS, Counts, effects_for
from .load import SceneError, load_scene, parse_scene, parse_size
from .model import Camera, Light, Material, Primitive, Scene

_TRACE = ("TraceResult", "pixel_ray", "trace_pixel", "trace_ray", "trace_scene")


def __getattr__(name: str):
    """The tracing functions, imported when first asked for (they need numpy; loading a
    scene does not)."""
    if name in _TRACE:
        from . import trace

        return getattr(trace, name)
    raise AttributeError(name)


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
    "effects_for",
    "load_scene",
    "parse_scene",
    "parse_size",
    "pixel_ray",
    "trace_pixel",
    "trace_ray",
    "trace_scene",
]
