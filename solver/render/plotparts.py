"""The parts of a problem's picture (see :mod:`.plot`): the ray with its arrow, the points found
labelled with their exact values, arrows for normals and reflections, and a shape's outline as
the shape gives it (:meth:`outline`, in :mod:`solver.core.outline`); and what each family of
problem draws, collecting in a :class:`_Scene` what the view must show well. The parts are
recorded in 3-D in a :class:`Drawing` (lines, segments, dots, polygons, labels, in the order
drawn), which :mod:`.svgview` projects and :mod:`.svgwrite` writes. No kind of shape is named
here: the problem's family comes from :mod:`solver.problems`, its shape from
:mod:`solver.registry`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import registry
from ..core import outline as o
from ..core.crossings import Line, Where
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
    # what the picture shows, in words: each a key of templates/steps-diagram.toml and its
    # values as the labels write them (the SVG's <desc>)
    said: list[tuple[str, dict[str, str]]] = field(default_factory=list)

    def say(self, key: str, **values: Any) -> None:
        self.said.append(
            (key, {k: v if isinstance(v, str) else _show(v) for k, v in values.items()})
        )

    def see(self, *pts: np.ndarray) -> None:
        self.points.extend(pts)

    def label(
        self, at: np.ndarray, text: str, color: str = "black", away: np.ndarray | None = None
    ) -> None:
        self.labels.append((at, text, color, away))


@dataclass(frozen=True)
class Part:
    """One thing drawn, in 3-D: ``kind`` is line (a polyline, k×3), segments (several
    polylines: a wireframe or an arrow), dot, polygons (a shaded surface, its cells) or label.
    Widths are in points; ``role`` says what it is (ray, edge, normal …) for the SVG's class."""

    kind: str
    points: tuple[np.ndarray, ...]
    color: str
    width: float = 1.0
    alpha: float = 1.0
    dashed: bool = False
    role: str = ""
    text: str = ""
    align: str = "left"  # a label's side of its point: left (text to the right) or right
    at: np.ndarray | None = None  # a label's point (its text may sit apart from it)


@dataclass
class Drawing:
    """The parts of a picture in the order they are drawn (3-D, the problem's coordinates)."""

    parts: list[Part] = field(default_factory=list)

    def line(self, pts, color: str, width: float, *, dashed=False, alpha=1.0, role="") -> None:
        pts = np.asarray(pts, dtype=float)
        self.parts.append(Part("line", (pts,), color, width, alpha, dashed, role))

    def segments(self, lines, color: str, width: float, alpha: float = 1.0, role="") -> None:
        pts = tuple(np.asarray(x, dtype=float) for x in lines)
        self.parts.append(Part("segments", pts, color, width, alpha, role=role))

    def dot(self, p: np.ndarray, color: str, area: float, role: str = "") -> None:
        self.parts.append(Part("dot", (np.asarray(p, float),), color, math.sqrt(area), role=role))

    def polygons(self, faces, color: str, alpha: float, role: str = "") -> None:
        pts = tuple(np.asarray(f, dtype=float) for f in faces)
        self.parts.append(Part("polygons", pts, color, 0.0, alpha, role=role))

    def label(self, pos, text: str, color: str, align: str, at: np.ndarray) -> None:
        part = Part("label", (np.asarray(pos, float),), color, text=text, align=align, at=at)
        self.parts.append(part)

    def of(self, kind: str) -> list[Part]:
        return [p for p in self.parts if p.kind == kind]


def arrow_lines(at: np.ndarray, d: np.ndarray, ratio: float) -> list[np.ndarray]:
    """An arrow from ``at`` along ``d`` as matplotlib's 3-D quiver draws it: the shaft (tip
    first) and two head lines from the tip, each ``ratio`` of the arrow long and turned 15°
    about the horizontal line at right angles to the arrow."""
    x, y = float(d[0]), float(d[1])
    norm = math.hypot(x, y)
    xp, yp = (y / norm, -x / norm) if norm != 0 else (0.0, 1.0)
    c, s = math.cos(math.radians(15)), math.sin(math.radians(15))
    turn = np.array(
        [
            [c + xp * xp * (1 - c), xp * yp * (1 - c), yp * s],
            [xp * yp * (1 - c), c + yp * yp * (1 - c), -xp * s],
            [-yp * s, xp * s, c],
        ]
    )
    back = turn.copy()
    back[[0, 1, 2, 2], [2, 2, 0, 1]] *= -1
    tip = at + d
    heads = [np.array([tip, tip - ratio * (m @ d)]) for m in (turn, back)]
    return [np.array([tip, at]), *heads]


def _grid_lines(grid: o.Grid) -> list[np.ndarray]:
    """A wireframe over a grid of points: each row, then each column (as plot_wireframe)."""
    x, y, z = (np.asarray(a, dtype=float) for a in grid)
    pts = np.stack([x, y, z], -1)  # rows × cols × 3
    return [*pts, *pts.transpose(1, 0, 2)]


def _cells(grid: o.Grid) -> list[np.ndarray]:
    """A surface over a grid as its cells, each a quadrilateral (as plot_surface)."""
    x, y, z = (np.asarray(a, dtype=float) for a in grid)
    pts = np.stack([x, y, z], -1)
    rows, cols = pts.shape[:2]
    return [
        np.array([pts[i, j], pts[i, j + 1], pts[i + 1, j + 1], pts[i + 1, j]])
        for i in range(rows - 1)
        for j in range(cols - 1)
    ]


def _ray(d: Drawing, scene: _Scene, p0: np.ndarray, v: np.ndarray, t_end: float, t_back=0.0):
    """The ray from P0 (a dot, labelled) with an arrow along v; dashed behind its start."""
    end = p0 + t_end * v
    d.line([p0, end], _RAY, 1.8, role="ray")
    tip = 0.12 * (end - p0)
    d.segments(arrow_lines(end - tip, tip, 1.0), _RAY, 1.8, role="ray")
    d.dot(p0, _RAY, 18, role="start")
    scene.label(p0, "P₀", _RAY, away=-v)
    if t_back < 0:
        back = p0 + t_back * v
        d.line([back, p0], _RAY, 1.0, dashed=True, role="ray-behind")
        scene.see(back)
    scene.see(p0, end)
    scene.lines.append(_unit(v))


def _hit(d: Drawing, scene: _Scene, point: Any, t: Any) -> np.ndarray:
    p = _v(point)
    d.dot(p, _HIT, 30, role="hit")
    scene.label(p, f"t = {_show(t)}: {_show(point)}", _HIT)
    scene.see(p)
    return p


def _arrow(d: Drawing, scene: _Scene, at, a: np.ndarray, color: str, text: str, role: str):
    d.segments(arrow_lines(at, a, 0.18), color, 1.6, role=role)
    scene.label(at + a, text, color, away=a)
    scene.see(at + a)
    scene.lines.append(0.7 * _unit(a))  # an arrow seen end on is a dot


def _outline(d: Drawing, scene: _Scene, out: o.Outline) -> None:
    """A shape's wireframes and edges, drawn before the ray and the points on it."""
    for grid in out.wires:
        d.segments(_grid_lines(grid), _OBJECT, 0.45, alpha=0.45, role="wire")
    for edge in out.edges:
        d.line(edge, _OBJECT, 1.2, role="edge")
    scene.see(*out.see)
    scene.faces.extend(out.faces)


def _patches(d: Drawing, out: o.Outline) -> None:
    """A shape's shaded patches, each with its border, drawn after the ray (a patch's border
    crosses over the ray, as the pictures always had)."""
    for patch in out.patches:
        d.polygons(_cells(patch.grid), _OBJECT, 0.22, role="surface")
        if patch.border is not None:
            d.line(patch.border, _OBJECT, 0.8, role="edge")


# how the whole line meets the shape, when that is more than its crossings say
_LINE_SAID = {Line.LIES_IN: "lies-in", Line.ALONG: "along", Line.PARALLEL: "parallel"}


def _shape_name(problem: dict) -> str:
    """The name of the problem's kind of shape (the registry's), as the words say it."""
    return next(k for k in registry.SHAPES if problem.get(k) is not None)


def _draw_shape(d: Drawing, scene: _Scene, solution: Solution) -> None:
    """The shape, every crossing of the line labelled (those behind the start too, the ray
    dashed back to them), the ray past them, and a surface's normal."""
    ray, found = solution.problem["ray"], solution.result.crossings
    out = registry.shape_in(solution.problem).outline(ray, found)
    shape = _shape_name(solution.problem)
    _outline(d, scene, out)
    ts = [_n(c.t) for c in found]
    scene.say("ray", start=ray.origin, direction=ray.direction)
    for c in found:
        _hit(d, scene, c.point, c.t)
        scene.say(str(c.event), shape=shape, t=c.t, point=c.point)
        if c.where is Where.BEHIND:
            scene.say("behind", shape=shape)
    line = _LINE_SAID.get(found.line)
    if line is not None:
        scene.say(line, shape=shape)
    elif not found.items:
        scene.say("misses", shape=shape)
    _ray(d, scene, _v(ray.origin), _v(ray.direction), out.reach, min([*ts, 0.0]))
    _patches(d, out)
    if out.normal is not None:
        n = out.normal
        _arrow(d, scene, n.at, n.arrow, _NORMAL, f"n = {_show(n.value)}", "normal")
        scene.say("normal", shape=shape, normal=n.value)
    if out.facing is not None:
        scene.facing.append(out.facing)


def _draw_reflect_off(d: Drawing, scene: _Scene, solution: Solution) -> None:
    """The shape, the ray up to its first hit, the unit normal there and the reflected ray."""
    ray, r = solution.problem["ray"], solution.result
    shape, name = registry.shape_in(solution.problem), _shape_name(solution.problem)
    out = shape.outline(ray, shape.crossings(ray))
    _outline(d, scene, out)
    p0, v = _v(ray.origin), _v(ray.direction)
    scene.say("ray", start=ray.origin, direction=ray.direction)
    if r.hit is None:
        far = 2 * max(np.linalg.norm(p0 - out.centre), out.size)
        _ray(d, scene, p0, v, far / np.linalg.norm(v))
        _patches(d, out)
        scene.say("reflect-miss", shape=name)
        return
    scene.say(
        "reflect-hit",
        shape=name,
        t=r.hit.t,
        point=r.hit.point,
        normal=r.normal,
        reflected=r.reflected,
    )
    h = _hit(d, scene, r.hit.point, r.hit.t)
    _ray(d, scene, p0, v, _n(r.hit.t))
    _patches(d, out)
    size = max(out.size * 0.6, 1.0)
    _arrow(d, scene, h, _v(r.normal) * size, _NORMAL, f"n = {_show(r.normal)}", "normal")
    _arrow(
        d,
        scene,
        h,
        _v(r.reflected) * size * 1.6,
        _REFLECTED,
        f"R = {_show(r.reflected)}",
        "reflected",
    )
    if out.facing is not None:
        scene.facing.append(out.facing)


def _draw_normal(d: Drawing, scene: _Scene, solution: Solution) -> None:
    sphere, r = solution.problem["sphere"], solution.result
    out = sphere.outline()
    _outline(d, scene, out)
    c, radius = out.centre, out.size
    p = _v(r.point)
    d.dot(p, _HIT, 30, role="hit")
    scene.label(p, _show(r.point), _HIT)
    _arrow(
        d,
        scene,
        p,
        _v(r.unit_normal) * radius * 0.7,
        _NORMAL,
        f"n = {_show(r.unit_normal)}",
        "normal",
    )
    scene.facing.append(_unit(p - c))
    scene.say(
        "surface-normal", shape=_shape_name(solution.problem), point=r.point, normal=r.unit_normal
    )


def _draw_reflect(d: Drawing, scene: _Scene, solution: Solution) -> None:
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
    d.segments(arrow_lines(start, at - start, 0.15), _RAY, 1.8, role="ray")
    scene.label(start, f"v = {_show(solution.problem['direction'])}", _RAY, away=-v)
    d.dot(at, _HIT, 30, role="hit")
    scene.see(start, at)
    patch, corners = o.square(at, n, size)
    mirror_patch = o.Outline(at, size, patches=(patch,), see=tuple(corners), faces=(_unit(n),))
    _outline(d, scene, mirror_patch)
    _patches(d, mirror_patch)
    side = n if np.dot(n, -v) >= 0 else -n  # the normal on the side the light comes from
    _arrow(d, scene, at, side * size * 0.8, _NORMAL, f"n = {_show(r.normal)}", "normal")
    _arrow(
        d,
        scene,
        at,
        _v(r.reflected) * size * 1.3,
        _REFLECTED,
        f"R = {_show(r.reflected)}",
        "reflected",
    )
    scene.lines.append(v)
    scene.facing.append(_unit(side))
    direction = solution.problem["direction"]
    scene.say("light", direction=direction, normal=r.normal, reflected=r.reflected)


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


def draw(d: Drawing, scene: _Scene, solution: Solution) -> None:
    """Draw ``solution`` into ``d``, noting in ``scene`` what the view must show."""
    _FAMILIES[of(solution.kind).family](d, scene, solution)
