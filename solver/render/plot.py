"""A 3-D picture of a solved problem (matplotlib, Agg): the object, the ray from its start with
an arrow, the points found labelled with their exact values, the normal at the hit and the
reflected ray. Imported only when a picture is asked for; pyplot is never touched, so a
notebook's own backend is left alone.
"""

from __future__ import annotations

import hashlib
import io
import itertools
import math
import os
import re
import textwrap
from dataclasses import dataclass, field
from typing import IO, Any

import numpy as np
import sympy as sp
from matplotlib import rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import Axes3D, proj3d  # noqa: F401  (Axes3D registers "3d")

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


def _eye(elev: float, azim: float) -> np.ndarray:
    e, a = math.radians(elev), math.radians(azim)
    return np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])


def _screen(eye: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The directions that are right and up on the screen for an orthographic eye."""
    right = _unit(np.cross(np.array([0.0, 0, 1]), eye))
    return right, np.cross(eye, right)


def _score(eye: np.ndarray, elev: float, scene: _Scene, size: float) -> float:
    """How well this eye shows the scene: lines across the view, hits on the near side, planes
    not edge on, the labelled points apart, and a comfortable elevation."""
    s = sum(float(np.linalg.norm(np.cross(d, eye))) for d in scene.lines)
    s += 1.5 * sum(float(np.dot(f, eye)) for f in scene.facing)
    s += 0.5 * sum(abs(float(np.dot(f, eye))) for f in scene.faces)
    right, up = _screen(eye)
    flat = [np.array([np.dot(p, right), np.dot(p, up)]) for p, *_ in scene.labels]
    gaps = [float(np.linalg.norm(a - b)) for a, b in itertools.combinations(flat, 2)]
    if gaps:
        s += 2.0 * min(min(gaps) / size, 0.25)
    s -= 3.0 * _axes_overlap(right, up)
    return s - abs(elev - 25) / 45


def _axes_overlap(right: np.ndarray, up: np.ndarray) -> float:
    """How nearly two of the x, y, z axes lie along one line on the screen (0 when every pair
    is at least 30° apart): seen from straight along x, the x and z ticks pile up together."""
    flat = [np.array([right[i], up[i]]) for i in range(3)]
    worst = 0.0
    for a, b in itertools.combinations(flat, 2):
        la, lb = float(np.linalg.norm(a)), float(np.linalg.norm(b))
        sine = abs(float(a[0] * b[1] - a[1] * b[0])) / (la * lb) if la * lb > 1e-9 else 0.0
        worst = max(worst, 0.5 - sine)
    return worst


def _view(scene: _Scene, size: float) -> tuple[float, float]:
    candidates = [(e, a) for e in (10, 25, 40, 55) for a in range(-180, 180, 15)]
    return max(candidates, key=lambda ea: _score(_eye(*ea), ea[0], scene, size))


def _place_labels(
    ax, scene: _Scene, eye: np.ndarray, half: float, mid: np.ndarray
) -> list[tuple[Any, np.ndarray]]:
    """Each label beside its point (past an arrow's tip, else on the side away from the edge
    of the picture), moved up or down the screen until it clears the others. Returns each
    text with its point, for :func:`_fit_labels`."""
    right, up = _screen(eye)
    h, per_char = 0.11 * half, 0.05 * half
    centre = float(np.dot(mid, right))
    placed: list[tuple[float, float, float, float]] = []
    texts: list[tuple[Any, np.ndarray]] = []
    for at, text, color, away in scene.labels:
        x0, y0 = float(np.dot(at, right)), float(np.dot(at, up))
        w = per_char * (len(text) + 1)
        leftward = x0 > centre + 0.2 * half
        if away is not None:
            across, along = float(np.dot(away, right)), float(np.dot(away, up))
            if abs(across) > 0.3 * math.hypot(across, along):  # not straight up or down
                leftward = across < 0
        for k in (0, 1, -1, 2, -2, 3, -3, 4, -4):
            x, y = x0 + (-0.04 if leftward else 0.04) * half, y0 + k * h
            box = (x - w, y - h / 2, x, y + h / 2) if leftward else (x, y - h / 2, x + w, y + h / 2)
            if all(
                box[2] < b[0] or b[2] < box[0] or box[3] < b[1] or b[3] < box[1] for b in placed
            ):
                break
        placed.append(box)
        pos = at + (x - x0) * right + (y - y0) * up
        if k:
            ax.plot(*zip(at, pos, strict=True), color=color, linewidth=0.5, alpha=0.6)
        artist = ax.text(
            *pos,
            text,
            fontsize=8,
            color=color,
            zorder=20,
            va="center",
            ha="right" if leftward else "left",
            bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8},
        )
        texts.append((artist, at))
    return texts


_MARGIN = 4.0  # pixels a label keeps from the edge of the picture


def _label_box(fig, ax, text, renderer) -> tuple[float, float, float, float]:
    """Where a 3-D label lands in the picture, in pixels (x0, y0, x1, y1)."""
    x, y, _ = proj3d.proj_transform(*text.get_position_3d(), ax.get_proj())
    px, py = ax.transData.transform((x, y))
    ext = text.get_window_extent(renderer)  # its size; a Text3D's own position is not 2-D
    w, hgt = ext.width, ext.height
    x0 = {"left": px, "right": px - w, "center": px - w / 2}[text.get_ha()]
    return x0, py - hgt / 2, x0 + w, py + hgt / 2


def _overrun(fig, box: tuple[float, float, float, float]) -> tuple[float, float]:
    """How far (pixels, signed) a box must move to lie inside the picture."""
    width, height = fig.bbox.width, fig.bbox.height
    dx = max(0.0, _MARGIN - box[0]) - max(0.0, box[2] - (width - _MARGIN))
    dy = max(0.0, _MARGIN - box[1]) - max(0.0, box[3] - (height - _MARGIN))
    return dx, dy


def _two_lines(text: str) -> str:
    """'t = 4: (…)' as 't = 4:' over '(…)'; 'R = (…)' as 'R =' over '(…)'."""
    for sep in (": ", " = "):
        head, found, rest = text.partition(sep)
        if found and rest:
            return f"{head}{found.rstrip()}\n{rest}"
    return text


def _fit_labels(fig, ax, texts: list[tuple[Any, np.ndarray]]) -> None:
    """Bring back any label that runs off the picture (long exact values such as
    R = (−27/(19√14), …) can): onto two lines where it is, else to the other side of its
    point, else slid along the screen until it is inside."""
    fig.canvas.draw()  # the layout fixes where the axes, and so the labels, are
    renderer = fig.canvas.get_renderer()
    right, up = _screen(_eye(ax.elev, ax.azim))
    flip = {"left": "right", "right": "left", "center": "center"}
    for text, at in texts:
        if _overrun(fig, _label_box(fig, ax, text, renderer)) == (0.0, 0.0):
            continue
        pos, ha, words = np.array(text.get_position_3d()), text.get_ha(), text.get_text()
        mirrored = 2 * at - pos + 2 * float(np.dot(pos - at, up)) * up  # across the point
        tries = [(pos, ha, _two_lines(words)), (mirrored, flip[ha], words)]
        tries.append((mirrored, flip[ha], _two_lines(words)))
        for where, align, shown in [*tries, tries[0]]:
            text.set_position_3d(where)
            text.set_ha(align)
            text.set_text(shown)
            if _overrun(fig, _label_box(fig, ax, text, renderer)) == (0.0, 0.0):
                break
        else:  # on two lines where it was, slid inside
            dx, dy = _overrun(fig, _label_box(fig, ax, text, renderer))
            base = _label_box(fig, ax, text, renderer)
            text.set_position_3d(pos + right)
            per_right = _label_box(fig, ax, text, renderer)[0] - base[0]  # pixels per unit
            text.set_position_3d(pos + up)
            per_up = _label_box(fig, ax, text, renderer)[1] - base[1]
            shift = pos.copy()
            if abs(per_right) > 1e-9:
                shift = shift + (dx / per_right) * right
            if abs(per_up) > 1e-9:
                shift = shift + (dy / per_up) * up
            text.set_position_3d(shift)


def _frame(ax, scene: _Scene) -> list[tuple[Any, np.ndarray]]:
    """Equal scales on x, y, z around everything drawn, seen from the best of a few eyes."""
    pts = np.array(scene.points)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2 * 1.1, 1.0)
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_proj_type("ortho")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.tick_params(labelsize=7)
    elev, azim = _view(scene, 2 * half)
    ax.view_init(elev=elev, azim=azim)
    return _place_labels(ax, scene, _eye(elev, azim), half, mid)


def figure(solution: Solution, titled: bool = True) -> Figure:
    """The picture of ``solution`` as a matplotlib Figure (never shown, unknown to pyplot)."""
    if not can_plot(solution):
        raise ValueError(f"no picture for a {solution.kind!r} problem")
    fig = Figure(figsize=(5.6, 5.2), layout="tight")
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    scene = _Scene()
    _DRAW[solution.kind](ax, scene, solution)
    texts = _frame(ax, scene)
    if titled:
        fig.suptitle(textwrap.fill(title(solution.derivation, _show), 80), fontsize=9)
    _fit_labels(fig, ax, texts)
    return fig


def _save(solution: Solution, target: Any, kind: str, titled: bool = True) -> None:
    if kind not in PLOT_FORMATS:
        raise ValueError(f"unknown picture format {kind!r}; use png or svg")
    fig = figure(solution, titled)
    with rc_context({"svg.hashsalt": "raysolve", "svg.fonttype": "path"}):
        metadata = {"Date": None} if kind == "svg" else {"Software": None}
        fig.savefig(target, format=kind, dpi=100, metadata=metadata)


def plot_solution(
    solution: Solution, path_or_fileobj: str | os.PathLike | IO[bytes], fmt: str = "png"
) -> None:
    """Draw ``solution`` as a PNG or SVG into a file path or a binary file object.

    A path is written as given; ``solver.render.documents.save_plot`` is the atomic,
    never-overwrite-unasked write that ``--plot`` uses.
    """
    _save(solution, path_or_fileobj, fmt)


def solution_png(solution: Solution, titled: bool = True) -> bytes:
    buf = io.BytesIO()
    _save(solution, buf, "png", titled)
    return buf.getvalue()


def solution_svg(solution: Solution, titled: bool = True) -> str:
    """The picture as an <svg> element to put inside HTML (no XML declaration or DOCTYPE)."""
    buf = io.BytesIO()
    _save(solution, buf, "svg", titled)
    text = buf.getvalue().decode("utf-8")
    svg = _own_ids(text[text.find("<svg") :])
    label = 'role="img" aria-label="Diagram of the ray and the object"'
    return svg.replace("<svg ", f"<svg {label} ", 1)


_ID_REFS = re.compile(r'(\bid="|xlink:href="#|href="#|url\(#)([^")]+)')


def _own_ids(svg: str) -> str:
    """The SVG's ids (figure_1, its glyphs and clip paths) prefixed by a hash of the picture,
    so that several pictures in one HTML page never share an id (or borrow another's glyph)."""
    prefix = "rs" + hashlib.sha256(svg.encode("utf-8")).hexdigest()[:8] + "-"
    return _ID_REFS.sub(lambda m: m[1] + prefix + m[2], svg)
