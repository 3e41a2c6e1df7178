"""The view of a problem's picture (see :mod:`.plot`): the eye that shows the scene best, equal
scales around it, and the labels placed beside their points, clear of each other and inside
the picture.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import numpy as np
from matplotlib.layout_engine import TightLayoutEngine
from mpl_toolkits.mplot3d import proj3d

from .plotparts import _Scene, _unit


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


_CANDIDATES = [(e, a) for e in (10, 25, 40, 55) for a in range(-180, 180, 15)]


def _view(scene: _Scene, size: float) -> tuple[float, float]:
    """The candidate eye with the best :func:`_score` (the first of equals). All 96 are
    scored at once in arrays; only those within a hair of the best are scored again one by
    one, so the choice is exactly the one-by-one choice (rounding differs in the last bits)."""
    approx = _scores(scene, size)
    best = float(approx.max())
    near = [
        ea for ea, s in zip(_CANDIDATES, approx, strict=True) if s >= best - 1e-9 * (1 + abs(best))
    ]
    return max(near, key=lambda ea: _score(_eye(*ea), ea[0], scene, size))


def _rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise dot products."""
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def _scores(scene: _Scene, size: float) -> np.ndarray:
    """:func:`_score` of every candidate eye, computed over all of them at once."""
    elev = np.radians([e for e, _ in _CANDIDATES])
    azim = np.radians([a for _, a in _CANDIDATES])
    eye = np.stack([np.cos(elev) * np.cos(azim), np.cos(elev) * np.sin(azim), np.sin(elev)], 1)
    right = np.cross(np.array([0.0, 0, 1]), eye)
    right = right / np.sqrt(_rows(right, right))[:, None]
    up = np.cross(eye, right)
    s = np.zeros(len(_CANDIDATES))
    for d in scene.lines:
        c = np.cross(d, eye)
        s = s + np.sqrt(_rows(c, c))
    for f in scene.facing:
        s = s + 1.5 * (eye @ f)
    for f in scene.faces:
        s = s + 0.5 * np.abs(eye @ f)
    flat = [np.stack([right @ p, up @ p], 1) for p, *_ in scene.labels]
    if len(flat) > 1:
        gaps = np.min([np.hypot(*(a - b).T) for a, b in itertools.combinations(flat, 2)], axis=0)
        s = s + 2.0 * np.minimum(gaps / size, 0.25)
    worst = np.zeros(len(_CANDIDATES))
    for i, j in itertools.combinations(range(3), 2):
        a, b = np.stack([right[:, i], up[:, i]], 1), np.stack([right[:, j], up[:, j]], 1)
        la, lb = np.hypot(*a.T), np.hypot(*b.T)
        cross = np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
        with np.errstate(divide="ignore", invalid="ignore"):
            sine = np.where(la * lb > 1e-9, cross / (la * lb), 0.0)
        worst = np.maximum(worst, 0.5 - sine)
    s = s - 3.0 * worst
    return s - np.abs(np.degrees(elev) - 25) / 45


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


def _lay_out(fig, ax) -> None:
    """Run the figure's (tight) layout now, so that where the axes are, and so where the labels
    land, is known without drawing the picture (a draw is the expensive part).

    The tight layout measures the axes twice over without moving them (once for the margins,
    once inside them); the 3-D axes' measure (every tick label placed) is most of a layout, so
    the first measure is kept for the second."""
    measure = ax.get_tightbbox
    kept: dict[tuple, Any] = {}

    def measured(renderer=None, *args: Any, **kwargs: Any) -> Any:
        key = (id(renderer), args, tuple(sorted(kwargs.items())))
        try:
            hash(key)
        except TypeError:  # an artist list or the like: measure afresh
            return measure(renderer, *args, **kwargs)
        if key not in kept:
            kept[key] = measure(renderer, *args, **kwargs)
        return kept[key]

    ax.get_tightbbox = measured
    try:
        TightLayoutEngine().execute(fig)
    finally:
        del ax.get_tightbbox  # the class's own again
    ax.apply_aspect()


def _fit_labels(fig, ax, texts: list[tuple[Any, np.ndarray]]) -> bool:
    """Bring back any label that runs off the picture (long exact values such as
    R = (−27/(19√14), …) can): onto two lines where it is, else to the other side of its
    point, else slid along the screen until it is inside. The layout must have run
    (:func:`_lay_out`). Returns whether a label moved."""
    renderer = fig.canvas.get_renderer()
    moved = False
    right, up = _screen(_eye(ax.elev, ax.azim))
    flip = {"left": "right", "right": "left", "center": "center"}
    for text, at in texts:
        if _overrun(fig, _label_box(fig, ax, text, renderer)) == (0.0, 0.0):
            continue
        moved = True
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
    return moved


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
