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
from ..core import intervals as ci
from ..core.derivation import Derivation
from ..errors import RaysolveError
from . import effects as fx
from .interval import Intervals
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
    #: adaptive: the rung that decided ('float64', 'interval-106', …, 'exact'), and each rung
    #: tried below it with the decision it could not make
    rung: str = ""
    ladder: list[tuple[str, Unsure]] = field(default_factory=list)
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
        result = trace_ray(scene, ray, mode, **title)
        result.rung = "float64" if mode == "adaptive" else ""
        return result
    except Unsure as err:
        ladder = [("float64", err)]
        for prec in ci.PRECISIONS:  # the interval rungs, each at twice the last's precision
            try:
                result = trace_intervals(scene, ray, prec)
            except Unsure as finer:
                ladder.append((f"interval-{prec}", finer))
                continue
            if result is None:  # a shape this rung has no form for
                break
            result.ladder = ladder
            return result
        result = trace_ray(scene, ray, "exact", **title)
        result.fallback, result.rung, result.ladder = err, "exact", ladder
        return result


def trace_intervals(scene: Scene, ray: Ray, prec: int) -> TraceResult | None:
    """The certified path in intervals of ``prec`` bits (None where a shape of the scene has no
    interval form); :class:`Unsure` where a decision is still too close."""
    with ci.at(prec):  # the shapes' own numbers enclosed at this precision too
        tracer = Tracer(scene, "adaptive", arithmetic=Intervals(prec))
        if any(f is None for f in tracer.forms):
            return None
        O, D = tracer.ar.rays([ray])
        colour = tuple(tracer.run(O, D, record=True)[0])
    result = TraceResult(tracer.records or [], colour, tracer.effects, tracer.counts, None)
    result.mode, result.rung = "adaptive", f"interval-{prec}"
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
