"""The parts of a problem's picture (see :mod:`.plot`): the ray with its arrow, the points found
labelled with their exact values, arrows for normals and reflections, and a shape's outline as
the shape gives it (:meth:`outline`, in :mod:`solver.core.outline`); and what each family of
problem draws, collecting in a :class:`_Scene` what the view must show well. No kind of shape
is named here: the problem's family comes from :mod:`solver.problems`, its shape from
:mod:`solver.registry`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import registry
from ..core import outline as o
from ..core.results import Solution
from ..printing import fmt
from ..problems import KINDS as KINDS_OF_PROBLEM
from ..problems import Family, of

_RAY = "#1f5fa8"
_OBJECT = "#6b7785"
_HIT = "#c0392b"
_NORMAL = "#2e8b57"
_REFLECTED = "#d35400"


_v, _n, _unit = o.floats, o.number, o.unit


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


def _outline(ax, scene: _Scene, out: o.Outline) -> None:
    """A shape's wireframes and edges, drawn before the ray and the points on it."""
    for x, y, z in out.wires:
        ax.plot_wireframe(x, y, z, color=_OBJECT, linewidth=0.45, alpha=0.45)
    for edge in out.edges:
        ax.plot(*edge.T, color=_OBJECT, linewidth=1.2)
    scene.see(*out.see)
    scene.faces.extend(out.faces)


def _patches(ax, out: o.Outline) -> None:
    """A shape's shaded patches, each with its border, drawn after the ray (lines are drawn in
    order, not by depth: a patch's border crosses over the ray, as the pictures always had)."""
    for patch in out.patches:
        ax.plot_surface(*patch.grid, color=_OBJECT, alpha=0.22, linewidth=0, shade=False)
        if patch.border is not None:
            ax.plot(*patch.border.T, color=_OBJECT, lw=0.8)


def _draw_shape(ax, scene: _Scene, solution: Solution) -> None:
    """The shape, every crossing of the line labelled (those behind the start too, the ray
    dashed back to them), the ray past them, and a surface's normal."""
    ray, found = solution.problem["ray"], solution.result.crossings
    out = registry.shape_in(solution.problem).outline(ray, found)
    _outline(ax, scene, out)
    ts = [_n(c.t) for c in found]
    for c in found:
        _hit(ax, scene, c.point, c.t)
    _ray(ax, scene, _v(ray.origin), _v(ray.direction), out.reach, min([*ts, 0.0]))
    _patches(ax, out)
    if out.normal is not None:
        n = out.normal
        _arrow(ax, scene, n.at, n.arrow, _NORMAL, f"n = {_show(n.value)}")
    if out.facing is not None:
        scene.facing.append(out.facing)


def _draw_reflect_off(ax, scene: _Scene, solution: Solution) -> None:
    """The shape, the ray up to its first hit, the unit normal there and the reflected ray."""
    ray, r = solution.problem["ray"], solution.result
    shape = registry.shape_in(solution.problem)
    out = shape.outline(ray, shape.crossings(ray))
    _outline(ax, scene, out)
    p0, v = _v(ray.origin), _v(ray.direction)
    if r.hit is None:
        far = 2 * max(np.linalg.norm(p0 - out.centre), out.size)
        _ray(ax, scene, p0, v, far / np.linalg.norm(v))
        _patches(ax, out)
        return
    h = _hit(ax, scene, r.hit.point, r.hit.t)
    _ray(ax, scene, p0, v, _n(r.hit.t))
    _patches(ax, out)
    size = max(out.size * 0.6, 1.0)
    _arrow(ax, scene, h, _v(r.normal) * size, _NORMAL, f"n = {_show(r.normal)}")
    _arrow(ax, scene, h, _v(r.reflected) * size * 1.6, _REFLECTED, f"R = {_show(r.reflected)}")
    if out.facing is not None:
        scene.facing.append(out.facing)


def _draw_normal(ax, scene: _Scene, solution: Solution) -> None:
    sphere, r = solution.problem["sphere"], solution.result
    out = sphere.outline()
    _outline(ax, scene, out)
    c, radius = out.centre, out.size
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
    patch, corners = o.square(at, n, size)
    mirror_patch = o.Outline(at, size, patches=(patch,), see=tuple(corners), faces=(_unit(n),))
    _outline(ax, scene, mirror_patch)
    _patches(ax, mirror_patch)
    side = n if np.dot(n, -v) >= 0 else -n  # the normal on the side the light comes from
    _arrow(ax, scene, at, side * size * 0.8, _NORMAL, f"n = {_show(r.normal)}")
    _arrow(ax, scene, at, _v(r.reflected) * size * 1.3, _REFLECTED, f"R = {_show(r.reflected)}")
    scene.lines.append(v)
    scene.facing.append(_unit(side))


# what each family of problem draws (the family from solver.problems, never the kind's name)
_FAMILIES = {
    Family.SHAPE: _draw_shape,
    Family.REFLECT_OFF: _draw_reflect_off,
    Family.REFLECT: _draw_reflect,
    Family.NORMAL: _draw_normal,
}


def can_draw(solution: Solution) -> bool:
    """True for every kind of problem (each family has a picture)."""
    return solution.kind in KINDS_OF_PROBLEM and of(solution.kind).family in _FAMILIES


def draw(ax, scene: _Scene, solution: Solution) -> None:
    """Draw ``solution`` on the 3-D axes, noting in ``scene`` what the view must show."""
    _FAMILIES[of(solution.kind).family](ax, scene, solution)
