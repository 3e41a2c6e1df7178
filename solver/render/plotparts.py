"""The parts of a problem's picture (see :mod:`.plot`): the ray with its arrow, the points found
labelled with their exact values, arrows for normals and reflections, a plane's patch, a box's
edges, a sphere's wireframe; and what each kind of problem draws, collecting in a :class:`_Scene`
what the view must show well.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from ..core.results import Solution
from ..printing import fmt

_RAY = "#1f5fa8"
_OBJECT = "#6b7785"
_HIT = "#c0392b"
_NORMAL = "#2e8b57"
_REFLECTED = "#d35400"


def _v(vec: Any) -> np.ndarray:
    return np.array([float(sp.N(c, 17)) for c in vec], dtype=float)


def _n(x: Any) -> float:
    return float(sp.N(x, 17))


def _unit(a: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(a))
    return a / n if n > 0 else a


def _perp(a: np.ndarray) -> np.ndarray:
    """A unit vector at right angles to ``a``."""
    for p in (np.array([0.0, 0, 1]), np.array([1.0, 0, 0])):
        q = p - np.dot(p, _unit(a)) * _unit(a)
        if np.linalg.norm(q) > 1e-6:
            return _unit(q)
    return np.array([0.0, 1, 0])


def _show(value: Any) -> str:
    return fmt(value, "unicode")


@dataclass
class _Scene:
    """What the view must show well: every point drawn, the lines not to see end on, the
    directions that should face the eye (the side a hit is on), and the labels to place."""

    points: list[np.ndarray] = field(default_factory=list)
    lines: list[np.ndarray] = field(default_factory=list)
    facing: list[np.ndarray] = field(default_factory=list)
    faces: list[np.ndarray] = field(default_factory=list)  # plane normals: not seen edge on
    # each label: where, what, its colour, and the direction it should sit away from (an
    # arrow's label goes past the tip, P₀'s behind the ray), or None
    labels: list[tuple[np.ndarray, str, str, np.ndarray | None]] = field(default_factory=list)

    def see(self, *pts: np.ndarray) -> None:
        self.points.extend(pts)

    def label(
        self, at: np.ndarray, text: str, color: str = "black", away: np.ndarray | None = None
    ) -> None:
        self.labels.append((at, text, color, away))


def _ray(ax, scene: _Scene, p0: np.ndarray, v: np.ndarray, t_end: float, t_back: float = 0.0):
    """The ray from P0 (a dot, labelled) with an arrow along v; dashed behind its start."""
    end = p0 + t_end * v
    ax.plot(*zip(p0, end, strict=True), color=_RAY, linewidth=1.8)
    tip = 0.12 * (end - p0)
    ax.quiver(*(end - tip), *tip, color=_RAY, arrow_length_ratio=1.0, linewidth=1.8)
    ax.scatter(*p0, color=_RAY, s=18, depthshade=False)
    scene.label(p0, "P₀", _RAY, away=-v)
    if t_back < 0:
        back = p0 + t_back * v
        ax.plot(*zip(back, p0, strict=True), color=_RAY, linestyle="--", linewidth=1)
        scene.see(back)
    scene.see(p0, end)
    scene.lines.append(_unit(v))


def _hit(ax, scene: _Scene, point: Any, t: Any) -> np.ndarray:
    p = _v(point)
    ax.scatter(*p, color=_HIT, s=30, depthshade=False, zorder=15)
    scene.label(p, f"t = {_show(t)}: {_show(point)}", _HIT)
    scene.see(p)
    return p


def _arrow(ax, scene: _Scene, at: np.ndarray, d: np.ndarray, color: str, text: str) -> None:
    ax.quiver(*at, *d, color=color, arrow_length_ratio=0.18, linewidth=1.6)
    scene.label(at + d, text, color, away=d)
    scene.see(at + d)
    scene.lines.append(0.7 * _unit(d))  # an arrow seen end on is a dot


def _plane_patch(ax, scene: _Scene, centre: np.ndarray, n: np.ndarray, half: float) -> None:
    u = _perp(n)
    w = np.cross(_unit(n), u)
    s = np.array([-half, half])
    a, b = np.meshgrid(s, s)
    xyz = [centre[i] + a * u[i] + b * w[i] for i in range(3)]
    ax.plot_surface(*xyz, color=_OBJECT, alpha=0.22, linewidth=0, shade=False)
    corners = [centre + i * half * u + j * half * w for i in (-1, 1) for j in (-1, 1)]
    ax.plot(*zip(*[corners[k] for k in (0, 1, 3, 2, 0)], strict=True), color=_OBJECT, lw=0.8)
    scene.see(*corners)
    scene.faces.append(_unit(n))


def _sphere(ax, scene: _Scene, sphere: Any) -> tuple[np.ndarray, float]:
    c = _v(sphere.centre)
    r = _n(sphere.radius)
    uu, vv = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    xs = c[0] + r * np.cos(uu) * np.sin(vv)
    ys = c[1] + r * np.sin(uu) * np.sin(vv)
    zs = c[2] + r * np.cos(vv)
    ax.plot_wireframe(xs, ys, zs, color=_OBJECT, linewidth=0.45, alpha=0.45)
    scene.see(c - r, c + r)
    return c, r


def _draw_plane(ax, scene: _Scene, solution: Solution) -> None:
    ray, plane, r = solution.problem["ray"], solution.problem["plane"], solution.result
    p0, v, n = _v(ray.origin), _v(ray.direction), _v(plane.normal)
    unit_t = 1.0 / float(np.linalg.norm(v))
    foot = p0 - (np.dot(n, p0) - _n(plane.offset)) / np.dot(n, n) * n  # nearest point to P0
    if r.hit is not None:
        t = _n(r.hit.t)
        centre = _hit(ax, scene, r.hit.point, r.hit.t)
        _ray(ax, scene, p0, v, max(t * 1.4, 2 * unit_t) if t >= 0 else 2 * unit_t, min(t, 0.0))
    else:
        centre = foot
        _ray(ax, scene, p0, v, 4 * unit_t)
    half = max(1.5, 0.6 * float(np.linalg.norm(p0 - centre)))
    _plane_patch(ax, scene, centre, n, half)
    _arrow(ax, scene, centre, _unit(n) * half * 0.7, _NORMAL, f"n = {_show(plane.normal)}")
    side = np.sign(np.dot(p0 - centre, n)) or (-np.sign(np.dot(v, n)) or 1.0)
    scene.facing.append(side * _unit(n))  # the eye on the side the ray comes from


def _box_edges(ax, scene: _Scene, box: Any) -> None:
    lo, hi = _v(box.lo), _v(box.hi)
    corners = {k: np.where(k, hi, lo) for k in itertools.product((0, 1), repeat=3)}
    for a, pa in corners.items():
        for axis in range(3):
            if a[axis] == 0:
                b = tuple(1 if i == axis else a[i] for i in range(3))
                ax.plot(*zip(pa, corners[b], strict=True), color=_OBJECT, linewidth=1.2)
    scene.see(lo, hi)


def _draw_box(ax, scene: _Scene, solution: Solution) -> None:
    ray, box, r = solution.problem["ray"], solution.problem["box"], solution.result
    p0, v = _v(ray.origin), _v(ray.direction)
    _box_edges(ax, scene, box)
    events = [e for e in (r.entry, r.exit) if e is not None]
    if r.status == "touch":
        events = events[:1]
    ts = [_n(e.t) for e in events]
    for e in events:
        _hit(ax, scene, e.point, e.t)
    centre = (_v(box.lo) + _v(box.hi)) / 2
    closest = float(np.dot(centre - p0, v) / np.dot(v, v))
    t_end = max([*ts, closest, 0.0]) * 1.25
    _ray(ax, scene, p0, v, max(t_end, 1.0 / np.linalg.norm(v)), min([*ts, 0.0]))
    if events:
        scene.facing.append(_unit(p0 - _v(events[0].point)) if ts[0] > 0 else -_unit(v))


def _draw_sphere(ax, scene: _Scene, solution: Solution) -> None:
    ray, sphere, r = solution.problem["ray"], solution.problem["sphere"], solution.result
    p0, v = _v(ray.origin), _v(ray.direction)
    c, radius = _sphere(ax, scene, sphere)
    ts = [_n(h.t) for h in r.roots]
    for h in r.roots:
        _hit(ax, scene, h.point, h.t)
    closest = float(np.dot(c - p0, v) / np.dot(v, v))
    t_end = max([*ts, 2 * closest, 0.0]) * 1.15
    _ray(ax, scene, p0, v, max(t_end, 2 * radius / np.linalg.norm(v)), min([*ts, 0.0]))
    first = r.first_hit or (r.roots[0] if r.roots else None)
    if first is not None:
        scene.facing.append(_unit(_v(first.point) - c))


def _draw_reflect_sphere(ax, scene: _Scene, solution: Solution) -> None:
    ray, sphere, r = solution.problem["ray"], solution.problem["sphere"], solution.result
    p0, v = _v(ray.origin), _v(ray.direction)
    c, radius = _sphere(ax, scene, sphere)
    if r.hit is None:
        _ray(ax, scene, p0, v, 2 * max(np.linalg.norm(p0 - c), radius) / np.linalg.norm(v))
        return
    h = _hit(ax, scene, r.hit.point, r.hit.t)
    _ray(ax, scene, p0, v, _n(r.hit.t))
    size = max(radius * 0.6, 1.0)
    _arrow(ax, scene, h, _v(r.normal) * size, _NORMAL, f"n = {_show(r.normal)}")
    _arrow(ax, scene, h, _v(r.reflected) * size * 1.6, _REFLECTED, f"R = {_show(r.reflected)}")
    scene.facing.append(_unit(h - c))


def _draw_normal(ax, scene: _Scene, solution: Solution) -> None:
    sphere, r = solution.problem["sphere"], solution.result
    c, radius = _sphere(ax, scene, sphere)
    p = _v(r.point)
    ax.scatter(*p, color=_HIT, s=30, depthshade=False)
    scene.label(p, _show(r.point), _HIT)
    _arrow(ax, scene, p, _v(r.unit_normal) * radius * 0.7, _NORMAL, f"n = {_show(r.unit_normal)}")
    scene.facing.append(_unit(p - c))


def _draw_reflect(ax, scene: _Scene, solution: Solution) -> None:
    """Light along v meets the mirror at a point of it (where is not asked), and leaves along R."""
    r, mirror = solution.result, solution.problem.get("mirror")
    n = _v(r.normal)
    at = np.zeros(3)
    if mirror is not None:
        nm = _v(mirror.normal)
        at = nm * _n(mirror.offset) / float(np.dot(nm, nm))
    v = _unit(_v(solution.problem["direction"]))
    size = 2.0
    start = at - v * size * 1.3
    ax.quiver(*start, *(at - start), color=_RAY, arrow_length_ratio=0.15, linewidth=1.8)
    scene.label(start, f"v = {_show(solution.problem['direction'])}", _RAY, away=-v)
    ax.scatter(*at, color=_HIT, s=30, depthshade=False)
    scene.see(start, at)
    _plane_patch(ax, scene, at, n, size)
    side = n if np.dot(n, -v) >= 0 else -n  # the normal on the side the light comes from
    _arrow(ax, scene, at, side * size * 0.8, _NORMAL, f"n = {_show(r.normal)}")
    _arrow(ax, scene, at, _v(r.reflected) * size * 1.3, _REFLECTED, f"R = {_show(r.reflected)}")
    scene.lines.append(v)
    scene.facing.append(_unit(side))


_DRAW = {
    "plane": _draw_plane,
    "box": _draw_box,
    "sphere": _draw_sphere,
    "reflect": _draw_reflect,
    "reflect-sphere": _draw_reflect_sphere,
    "normal": _draw_normal,
}
