"""Tracing one ray through a scene, in any mode, with the path and (exact) its working.

The tracer is :class:`~solver.scene.tracer.Tracer`, the same loop ``render`` runs for a whole
picture; here it follows one ray and keeps every segment. In 'adaptive' mode a decision the
bounds cannot make raises :class:`~solver.scene.tracer.Unsure`, naming it; the caller then
traces the ray exactly.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..core import Ray
from ..core.derivation import Derivation
from ..errors import RaysolveError
from . import effects as fx
from .model import Scene
from .tracer import Segment, Tracer, Unsure
from .working import derivation


@dataclass
class TraceResult:
    """A traced path: its segments (depth first), the colour brought back, the effects the
    scene calls for and how often each ran, and (exact) the working."""

    segments: list[Segment]
    colour: tuple
    effects: tuple[str, ...]
    counts: fx.Counts
    derivation: Derivation | None
    mode: str = "exact"
    fallback: Unsure | None = None  # adaptive: the decision its bounds could not make
    uncertain: list[tuple[int, str]] = field(default_factory=list)  # float: (segment, why)


def trace_ray(
    scene: Scene, ray: Ray, mode: str = "exact", counts: fx.Counts | None = None, **title: Any
) -> TraceResult:
    """Follow ``ray`` through ``scene`` in ``mode`` ('exact', 'float' or 'adaptive')."""
    tracer = Tracer(scene, mode, counts)
    O, D = tracer.ar.rays([ray])
    colour = tuple(tracer.run(O, D, record=True)[0])
    segments = tracer.records or []
    work = (
        derivation(scene, ray, segments, colour, tracer.effects, **title)
        if mode == "exact"
        else None
    )
    result = TraceResult(segments, colour, tracer.effects, tracer.counts, work, mode)
    result.uncertain = list(dict.fromkeys(tracer.near))
    return result


def trace(scene: Scene, ray: Ray, mode: str = "exact", **title: Any) -> TraceResult:
    """Follow ``ray`` in ``mode``; in 'adaptive' mode a decision the bounds cannot make sends
    the ray, whole, to the exact tracer (an exact segment needs an exact start), and the result
    says which decision (``fallback``)."""
    try:
        return trace_ray(scene, ray, mode, **title)
    except Unsure as err:
        result = trace_ray(scene, ray, "exact", **title)
        result.fallback = err
        return result


def trace_scene(scene: Scene, ray: Ray | None = None, counts: fx.Counts | None = None):
    """Trace ``ray`` (default: the scene's own ray) exactly through ``scene``."""
    ray = ray or scene.ray
    if ray is None:
        raise RaysolveError('the scene has no ray: add ray = "…" or trace a camera pixel')
    return trace_ray(scene, ray, "exact", counts)


def pixel_ray(scene: Scene, x: int, y: int, size: tuple[int, int]) -> Ray:
    """The camera's exact ray through the centre of pixel (x, y) of a w×h picture."""
    if scene.camera is None:
        raise RaysolveError(f"{scene.source or 'the scene'} has no [camera], so it has no pixels")
    w, h = size
    if not (0 <= x < w and 0 <= y < h):
        raise RaysolveError(f"pixel {x},{y} is outside a {w}x{h} picture")
    return scene.camera.pixel_ray(x, y, w, h)


def trace_pixel(scene: Scene, x: int, y: int, size: tuple[int, int], counts=None, mode="exact"):
    """Trace the camera's ray through the centre of pixel (x, y) of a w×h picture."""
    return trace_ray(scene, pixel_ray(scene, x, y, size), mode, counts)
