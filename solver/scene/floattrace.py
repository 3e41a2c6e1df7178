"""``trace --mode float|adaptive``: one ray's path with the float path, and when to distrust it.

float: the renderer's own stages (:mod:`solver.scene.render`) on a single ray, segment by
segment. adaptive: :mod:`solver.scene.certified`, the same path in floats carrying rigorous
error bounds, with every decision (which object is nearest, hit or miss, total internal
reflection or not, each light lit or in shadow) certified from the bounds; the first decision
they cannot make sends the whole ray to the exact tracer (an exact segment needs an exact start).
"""

# ruff: noqa: E741
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core import Ray
from . import effects as fx
from .model import Scene
from .render import (
    MATTE,
    MIRROR,
    float_scene,
    nearest,
    normals_at,
    reflect_dirs,
    refract_dirs,
)


@dataclass
class FloatSegment:
    index: int
    parent: int | None
    depth: int
    origin: np.ndarray
    direction: np.ndarray
    weight: np.ndarray
    hit: str | None = None
    t: float | None = None
    point: np.ndarray | None = None
    effect: str = "leaves-scene"
    colour: np.ndarray = field(default_factory=lambda: np.zeros(3))
    lit: tuple[bool, ...] = ()
    point_bound: float | None = None  # adaptive: |exact − point| ≤ this in every coordinate
    left: tuple[int, int] = (-1, 0)  # float: the object (and part) the segment starts on


@dataclass
class FloatTrace:
    segments: list[FloatSegment]
    colour: np.ndarray
    counts: fx.Counts
    uncertain: list[tuple[int, str]]  # adaptive: (segment, the decision the bounds cannot make)


def trace_float(scene: Scene, ray: Ray, adaptive: bool = False) -> FloatTrace:
    """The path in floats: the renderer's stages, or (``adaptive``) the certified tracer, whose
    ``uncertain`` names the first decision its bounds could not make (then nothing else ran)."""
    if adaptive:
        from .certified import Uncertain, trace_certified

        try:
            return trace_certified(scene, ray)
        except Uncertain as err:
            return FloatTrace([], np.zeros(3), fx.Counts(), [(err.segment, err.decision)])
    fs = float_scene(scene)
    names = [p.name for p in scene.primitives]
    counts = fx.Counts()
    O0 = np.array([float(c) for c in ray.origin])
    D0 = np.array([float(c) for c in ray.direction])
    pending = [FloatSegment(0, None, 0, O0, D0 / np.linalg.norm(D0), np.ones(3))]
    segments: list[FloatSegment] = []
    total = np.zeros(3)
    while pending:
        seg = pending.pop(0)
        seg.index = len(segments)
        segments.append(seg)
        children = _step(fs, seg, names, counts)
        total += seg.weight * seg.colour
        for c in children:
            c.parent = seg.index
        pending[:0] = children
    return FloatTrace(segments, total, counts, [])


def _step(fs, seg: FloatSegment, names, counts) -> list[FloatSegment]:
    O, D = seg.origin[None, :], seg.direction[None, :]
    left = np.array([seg.left[0]]), np.array([seg.left[1]], dtype=np.int8)
    t, k, part = nearest(fs, O, D, counts, *left)
    if k[0] < 0:
        seg.colour = fs.background.copy()
        return []
    kk = int(k[0])
    seg.hit, seg.t = names[kk], float(t[0])
    P = O + t[0] * D
    seg.point = P[0]
    N = normals_at(fs, P, k, part)
    mat = fs.material[kk]
    more = seg.depth < fs.max_bounces
    colour = fs.colour[kk]

    def child(direction, weight):
        here = (kk, int(part[0]))
        return FloatSegment(0, seg.index, seg.depth + 1, P[0], direction, weight, left=here)

    if mat == MATTE:
        from .render import shade_matte

        seg.effect = "matte"
        seg.colour = shade_matte(fs, P, N, D, k, counts, fx.SHADOW in fs.effects, part)[0]
        return []
    if not more:
        seg.effect = "max-bounces"
        return []
    if mat == MIRROR:
        counts[fx.REFLECTION] += 1
        seg.effect = "reflection"
        return [child(reflect_dirs(D, N)[0], seg.weight * colour)]
    T, R, tir, refl = refract_dirs(fs, D, N, k)
    w = seg.weight * colour
    if tir[0]:
        counts[fx.TIR] += 1
        seg.effect = "total-internal-reflection"
        return [child(R[0], w)]
    counts[fx.REFRACTION] += 1
    if not fs.fresnel[kk]:
        seg.effect = "refraction"
        return [child(T[0], w)]
    counts[fx.FRESNEL] += 1
    seg.effect = "fresnel-split"
    return [child(R[0], w * refl[0]), child(T[0], w * (1 - refl[0]))]


def float_json(result: FloatTrace, mode: str, **extra: Any) -> dict[str, Any]:
    def lst(a):
        return None if a is None else [float(x) for x in a]

    return {
        "kind": "trace",
        "mode": mode,
        **extra,
        "segments": [
            {
                "index": s.index,
                "parent": s.parent,
                "bounces": s.depth,
                "origin_float": lst(s.origin),
                "direction_float": lst(s.direction),
                "weight_float": lst(s.weight),
                "hit": s.hit,
                "t_float": s.t,
                "point_float": lst(s.point),
                **({"point_bound": s.point_bound} if s.point_bound is not None else {}),
                "effect": s.effect,
                "colour_float": lst(s.colour),
            }
            for s in result.segments
        ],
        "colour_float": lst(result.colour),
        "effect_counts": result.counts.effects(),
        "uncertain": [{"segment": i, "decision": d} for i, d in result.uncertain],
    }
