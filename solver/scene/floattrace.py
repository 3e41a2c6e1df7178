"""``trace --mode float|adaptive``: one ray's path with the float path, and when to distrust it.

float: the renderer's own stages (:mod:`solver.scene.render`) on a single ray, segment by
segment. adaptive: the same, and each segment's decisions (which object is nearest, hit or
miss, total internal reflection or not, each light lit or in shadow) are re-made for the start
and direction nudged by a relative ``NUDGE``; if any decision changes, the float answer is within
that margin of flipping, so the whole path is traced again exactly (an exact segment needs an
exact start, so the fallback starts from the beginning). This is an empirical margin, not a
proven bound: it catches ties, tangents and grazing angles, and it is stated as such.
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
    GLASS,
    MATTE,
    MIRROR,
    _blocked,
    _dot,
    float_scene,
    nearest,
    normals_at,
    reflect_dirs,
    refract_dirs,
)

NUDGE = 1e-9
_NUDGES = np.array(
    [[0, 0, 0]] + [[s if i == j else 0 for j in range(3)] for i in range(3) for s in (1, -1)],
    dtype=np.float64,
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


@dataclass
class FloatTrace:
    segments: list[FloatSegment]
    colour: np.ndarray
    counts: fx.Counts
    uncertain: list[tuple[int, str]]  # (segment, which decision) that the nudge flipped


def _decisions(fs, scene, O: np.ndarray, D: np.ndarray, counts) -> list[tuple]:
    """For each of the rays (the ray and its nudged twins): (object, outcome) as plain values."""
    t, k = nearest(fs, O, D, counts)
    out = []
    for i in range(len(O)):
        if k[i] < 0:
            out.append((-1, ()))
            continue
        P = O[i : i + 1] + t[i] * D[i : i + 1]
        N = normals_at(fs, P, k[i : i + 1])
        mat = fs.material[k[i]]
        if mat == GLASS:
            tir = refract_dirs(fs, D[i : i + 1], N, k[i : i + 1])[2]
            out.append((int(k[i]), ("tir",) if tir[0] else ("refract",)))
        elif mat == MATTE and fx.SHADOW in fs.effects:
            nf = -N if _dot(N, D[i : i + 1])[0] > 0 else N
            lit = []
            for pos in fs.light_pos:
                Lv = pos - P
                facing = _dot(nf, Lv)[0] > 0
                lit.append(bool(facing and not _blocked(fs, P, Lv, fx.Counts())[0]))
            out.append((int(k[i]), tuple(lit)))
        else:
            out.append((int(k[i]), ()))
    return out


def trace_float(scene: Scene, ray: Ray, adaptive: bool = False) -> FloatTrace:
    fs = float_scene(scene)
    names = [p.name for p in scene.primitives]
    counts = fx.Counts()
    O0 = np.array([float(c) for c in ray.origin])
    D0 = np.array([float(c) for c in ray.direction])
    pending = [FloatSegment(0, None, 0, O0, D0 / np.linalg.norm(D0), np.ones(3))]
    segments: list[FloatSegment] = []
    uncertain: list[tuple[int, str]] = []
    total = np.zeros(3)
    while pending:
        seg = pending.pop(0)
        seg.index = len(segments)
        segments.append(seg)
        if adaptive:
            # the first start is free to move; a later one is on a surface, so only turn it
            scale = max(1.0, float(np.abs(seg.origin).max())) if seg.depth == 0 else 0.0
            O = seg.origin + NUDGE * scale * _NUDGES
            D = seg.direction + NUDGE * _NUDGES[:, ::-1]
            got = _decisions(fs, scene, O, D, fx.Counts())
            if any(g[0] != got[0][0] for g in got[1:]):
                uncertain.append((seg.index, "which object is hit first (or whether any is)"))
            elif any(g[1] != got[0][1] for g in got[1:]):
                what = (
                    "total internal reflection or not"
                    if got[0][1][:1] in (("tir",), ("refract",))
                    else "lit or in shadow"
                )
                uncertain.append((seg.index, what))
        children = _step(fs, scene, seg, names, counts)
        total += seg.weight * seg.colour
        for c in children:
            c.parent = seg.index
        pending[:0] = children
    return FloatTrace(segments, total, counts, uncertain)


def _step(fs, scene, seg: FloatSegment, names, counts) -> list[FloatSegment]:
    O, D = seg.origin[None, :], seg.direction[None, :]
    t, k = nearest(fs, O, D, counts)
    if k[0] < 0:
        seg.colour = fs.background.copy()
        return []
    kk = int(k[0])
    seg.hit, seg.t = names[kk], float(t[0])
    P = O + t[0] * D
    seg.point = P[0]
    N = normals_at(fs, P, k)
    mat = fs.material[kk]
    more = seg.depth < fs.max_bounces
    colour = fs.colour[kk]

    def child(direction, weight):
        return FloatSegment(0, seg.index, seg.depth + 1, P[0], direction, weight)

    if mat == MATTE:
        from .render import shade_matte

        seg.effect = "matte"
        seg.colour = shade_matte(fs, P, N, D, k, counts, fx.SHADOW in fs.effects)[0]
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
                "effect": s.effect,
                "colour_float": lst(s.colour),
            }
            for s in result.segments
        ],
        "colour_float": lst(result.colour),
        "effect_counts": result.counts.effects(),
        "uncertain": [{"segment": i, "decision": d} for i, d in result.uncertain],
    }
