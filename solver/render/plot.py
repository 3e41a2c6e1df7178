"""A 3-D picture of a solved problem (matplotlib, Agg): the object, the ray from its start with
an arrow, the points found labelled with their exact values, the normal at the hit and the
reflected ray. Imported only when a picture is asked for; pyplot is never touched, so a
notebook's own backend is left alone.
"""

from __future__ import annotations

import io
import math
import os
from dataclasses import dataclass, field
from typing import IO, Any

import numpy as np
import sympy as sp
from matplotlib import rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the "3d" projection)

from ..core.results import Solution
from ..printing import fmt
from .words import title

PLOT_FORMATS = ("png", "svg")
KINDS = ("plane", "box", "sphere", "reflect", "reflect-sphere", "normal")

_RAY = "#1f5fa8"
_OBJECT = "#6b7785"
_HIT = "#c0392b"
_NORMAL = "#2e8b57"
_REFLECTED = "#d35400"


def can_plot(solution: Solution) -> bool:
    return solution.kind in KINDS


def _v(vec: Any) -> np.ndarray:
    return np.array([float(sp.N(c, 17)) for c in vec], dtype=float)


def _unit(a: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(a))
    return a / n if n > 0 else a


def _perp(a: np.ndarray, prefer: np.ndarray | None = None) -> np.ndarray:
    """A unit vector at right angles to ``a``, as near ``prefer`` (default: up, z) as it can."""
    for p in ([prefer] if prefer is not None else []) + [np.array([0.0, 0, 1]), np.eye(3)[0]]:
        q = p - np.dot(p, _unit(a)) * _unit(a)
        if np.linalg.norm(q) > 1e-6:
            return _unit(q)
    return np.eye(3)[1]


def _show(value: Any) -> str:
    return fmt(value, "unicode")


@dataclass
class _Scene:
    """What to draw, in floats; labels are the exact values, printed by the project printer."""

    points: list[np.ndarray] = field(default_factory=list)  # everything that must be in view
    camera: np.ndarray = field(default_factory=lambda: np.array([1.0, -1.2, 0.8]))

    def see(self, *pts: np.ndarray) -> None:
        self.points.extend(pts)


def _ray(ax, scene: _Scene, p0: np.ndarray, v: np.ndarray, t_end: float, t_back: float = 0.0):
    """The ray from P0 (a dot) with an arrow along v; a dashed line behind the start if asked."""
    end = p0 + t_end * v
    ax.quiver(
        *p0,
        *(end - p0),
        color=_RAY,
        arrow_length_ratio=min(0.25, 0.6 / max(t_end, 1e-9) / max(np.linalg.norm(v), 1e-9)),
        linewidth=1.8,
    )
    ax.scatter(*p0, color=_RAY, s=18, depthshade=False)
    if t_back < 0:
        back = p0 + t_back * v
        ax.plot(*zip(back, p0, strict=True), color=_RAY, linestyle="--", linewidth=1)
        scene.see(back)
    scene.see(p0, end)


def _label(ax, at: np.ndarray, text: str, color: str = "black") -> None:
    ax.text(
        *at,
        " " + text,
        fontsize=8,
        color=color,
        zorder=20,
        bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.75},
    )


def _hit(ax, scene: _Scene, point: Any, t: Any) -> np.ndarray:
    p = _v(point)
    ax.scatter(*p, color=_HIT, s=30, depthshade=False, zorder=15)
    _label(ax, p, f"t = {_show(t)}: {_show(point)}", _HIT)
    scene.see(p)
    return p


def _arrow(ax, scene: _Scene, at: np.ndarray, d: np.ndarray, color: str, text: str) -> None:
    ax.quiver(*at, *d, color=color, arrow_length_ratio=0.2, linewidth=1.6)
    _label(ax, at + d, text, color)
    scene.see(at + d)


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


def _sphere(ax, scene: _Scene, sphere: Any) -> tuple[np.ndarray, float]:
    c = _v(sphere.centre)
    r = float(sp.N(sphere.radius, 17))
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
    k = float(sp.N(plane.offset, 17))
    foot = p0 - (np.dot(n, p0) - k) / np.dot(n, n) * n  # nearest point of the plane to P0
    if r.hit is not None:
        t = float(sp.N(r.hit.t, 17))
        centre = _hit(ax, scene, r.hit.point, r.hit.t)
        reach = max(abs(t) * 1.4, 2.0 / np.linalg.norm(v))
        _ray(ax, scene, p0, v, reach if t >= 0 else 2.0 / np.linalg.norm(v), min(t, 0.0))
    else:
        centre = foot
        _ray(ax, scene, p0, v, 4.0 / np.linalg.norm(v))
    half = max(1.5, 0.6 * float(np.linalg.norm(p0 - centre)))
    _plane_patch(ax, scene, centre, n, half)
    _arrow(ax, scene, centre, _unit(n) * half * 0.7, _NORMAL, f"n = {_show(plane.normal)}")
    scene.camera = _camera(p0 - centre if np.linalg.norm(p0 - centre) > 1e-9 else n, v)


def _box_edges(ax, scene: _Scene, box: Any) -> None:
    lo, hi = _v(box.lo), _v(box.hi)
    corners = {
        (i, j, k): np.where([i, j, k], hi, lo) for i in (0, 1) for j in (0, 1) for k in (0, 1)
    }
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
    ts = [float(sp.N(e.t, 17)) for e in events]
    for e in events:
        _hit(ax, scene, e.point, e.t)
    centre = (_v(box.lo) + _v(box.hi)) / 2
    closest = float(np.dot(centre - p0, v) / np.dot(v, v))
    t_end = max([*ts, closest, 0.0]) * 1.25 or 2.0 / np.linalg.norm(v)
    _ray(ax, scene, p0, v, max(t_end, 1.0 / np.linalg.norm(v)), min([*ts, 0.0]))
    focus = _v(events[0].point) if events else centre
    scene.camera = _camera(p0 - focus if np.linalg.norm(p0 - focus) > 1e-9 else -v, v)


def _camera(towards: np.ndarray, v: np.ndarray, lift: np.ndarray | None = None) -> np.ndarray:
    """Look from ``towards`` (from the point of interest to the eye), turned off the ray's line
    so that it is not seen end on."""
    d = _unit(towards)
    return _unit(d + 0.75 * _perp(v if np.linalg.norm(v) > 0 else d, lift))


def _draw_sphere(ax, scene: _Scene, solution: Solution) -> None:
    ray, sphere, r = solution.problem["ray"], solution.problem["sphere"], solution.result
    p0, v = _v(ray.origin), _v(ray.direction)
    c, radius = _sphere(ax, scene, sphere)
    ts = [float(sp.N(h.t, 17)) for h in r.roots]
    for h in r.roots:
        _hit(ax, scene, h.point, h.t)
    closest = float(np.dot(c - p0, v) / np.dot(v, v))
    t_end = max([*ts, 2 * closest, 0.0]) * 1.15
    _ray(ax, scene, p0, v, max(t_end, 2 * radius / np.linalg.norm(v)), min([*ts, 0.0]))
    first = r.first_hit or (r.roots[0] if r.roots else None)
    if first is not None:
        h = _v(first.point)
        scene.camera = _camera(_unit(h - c) + _unit(p0 - h), v, h - c)
    else:
        scene.camera = _camera(p0 - c, v)


def _draw_reflect_sphere(ax, scene: _Scene, solution: Solution) -> None:
    ray, sphere, r = solution.problem["ray"], solution.problem["sphere"], solution.result
    if r.hit is None:
        p0, v = _v(ray.origin), _v(ray.direction)
        c, radius = _sphere(ax, scene, sphere)
        _ray(ax, scene, p0, v, 2 * max(np.linalg.norm(p0 - c), radius) / np.linalg.norm(v))
        scene.camera = _camera(p0 - c, v)
        return
    p0, v = _v(ray.origin), _v(ray.direction)
    c, radius = _sphere(ax, scene, sphere)
    h = _hit(ax, scene, r.hit.point, r.hit.t)
    _ray(ax, scene, p0, v, float(sp.N(r.hit.t, 17)))
    size = max(radius * 0.6, 1.0)
    _arrow(ax, scene, h, _v(r.normal) * size, _NORMAL, f"n = {_show(r.normal)}")
    _arrow(ax, scene, h, _v(r.reflected) * size * 1.6, _REFLECTED, f"R = {_show(r.reflected)}")
    scene.camera = _camera(_unit(h - c) + _unit(p0 - h), v, h - c)


def _draw_normal(ax, scene: _Scene, solution: Solution) -> None:
    sphere, r = solution.problem["sphere"], solution.result
    c, radius = _sphere(ax, scene, sphere)
    p = _v(r.point)
    ax.scatter(*p, color=_HIT, s=30, depthshade=False)
    _label(ax, p - _unit(p - c) * 0.15 * radius, _show(r.point), _HIT)
    _arrow(ax, scene, p, _v(r.unit_normal) * radius * 0.7, _NORMAL, f"n = {_show(r.unit_normal)}")
    scene.camera = _camera(p - c, p - c, np.array([0.0, 0, 1]))


def _draw_reflect(ax, scene: _Scene, solution: Solution) -> None:
    """Light along v meets the mirror at a point of it (where is not asked), and leaves along R."""
    r, mirror = solution.result, solution.problem.get("mirror")
    n = _v(r.normal)
    if mirror is not None:
        nm = _v(mirror.normal)
        at = nm * float(sp.N(mirror.offset, 17)) / float(np.dot(nm, nm))
    else:
        at = np.zeros(3)
    v = _unit(_v(solution.problem["direction"]))
    size = 2.0
    start = at - v * size * 1.3
    ax.quiver(*start, *(at - start), color=_RAY, arrow_length_ratio=0.15, linewidth=1.8)
    _label(ax, start, f"v = {_show(solution.problem['direction'])}", _RAY)
    ax.scatter(*at, color=_HIT, s=30, depthshade=False)
    scene.see(start, at)
    _plane_patch(ax, scene, at, n, size)
    side = n if np.dot(n, -v) >= 0 else -n  # the normal on the side the light comes from
    _arrow(ax, scene, at, side * size * 0.8, _NORMAL, f"n = {_show(r.normal)}")
    _arrow(ax, scene, at, _v(r.reflected) * size * 1.3, _REFLECTED, f"R = {_show(r.reflected)}")
    across = np.cross(n, v)
    eye = across if np.linalg.norm(across) > 1e-9 else _perp(n)
    scene.camera = _unit(_unit(eye) + 0.6 * side)


_DRAW = {
    "plane": _draw_plane,
    "box": _draw_box,
    "sphere": _draw_sphere,
    "reflect": _draw_reflect,
    "reflect-sphere": _draw_reflect_sphere,
    "normal": _draw_normal,
}


def _frame(ax, scene: _Scene) -> None:
    """Equal scales on x, y, z around everything drawn, seen from the scene's camera."""
    pts = np.array(scene.points)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2 * 1.1, 1.0)
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    cam = _unit(scene.camera)
    elev = max(-70.0, min(70.0, math.degrees(math.asin(max(-1.0, min(1.0, cam[2]))))))
    ax.view_init(elev=elev, azim=math.degrees(math.atan2(cam[1], cam[0])))
    ax.tick_params(labelsize=7)


def figure(solution: Solution) -> Figure:
    """The picture of ``solution`` as a matplotlib Figure (never shown, unknown to pyplot)."""
    if not can_plot(solution):
        raise ValueError(f"no picture for a {solution.kind!r} problem")
    fig = Figure(figsize=(6.0, 5.4), layout="tight")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    scene = _Scene()
    _DRAW[solution.kind](ax, scene, solution)
    _frame(ax, scene)
    fig.suptitle(title(solution.derivation, _show), fontsize=9, wrap=True)
    return fig


def _save(solution: Solution, target: Any, fmt_: str) -> None:
    if fmt_ not in PLOT_FORMATS:
        raise ValueError(f"unknown picture format {fmt_!r}; use png or svg")
    fig = figure(solution)
    with rc_context({"svg.hashsalt": "raysolve", "svg.fonttype": "path"}):
        metadata = {"Date": None} if fmt_ == "svg" else {"Software": None}
        fig.savefig(target, format=fmt_, dpi=110, metadata=metadata)


def plot_solution(
    solution: Solution, path_or_fileobj: str | os.PathLike | IO[bytes], fmt: str = "png"
) -> None:
    """Draw ``solution`` as a PNG or SVG into a file path or a binary file object.

    A path is written as it is given; use :func:`solver.render.documents.write_document` with
    :func:`solution_png`/:func:`solution_svg` for the never-overwrite, atomic write.
    """
    _save(solution, path_or_fileobj, fmt)


def solution_png(solution: Solution) -> bytes:
    buf = io.BytesIO()
    _save(solution, buf, "png")
    return buf.getvalue()


def solution_svg(solution: Solution) -> str:
    """The picture as an <svg> element to put inside HTML (no XML declaration or DOCTYPE)."""
    buf = io.BytesIO()
    _save(solution, buf, "svg")
    text = buf.getvalue().decode("utf-8")
    start = text.find("<svg")
    svg = text[start:]
    return svg.replace(
        "<svg ", '<svg role="img" aria-label="Diagram of the ray and the object" ', 1
    )
