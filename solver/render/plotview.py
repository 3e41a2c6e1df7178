"""The view of a problem's picture (see :mod:`.plot`): the eye that shows the scene best, equal
scales around it (the cube :class:`View` frames), and the labels placed beside their points,
clear of each other (:mod:`.svgview` keeps them inside the picture).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from .plotparts import Drawing, _Scene, _unit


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


def _place_labels(d: Drawing, scene: _Scene, eye: np.ndarray, half: float, mid: np.ndarray):
    """Each label beside its point (past an arrow's tip, else on the side away from the edge
    of the picture), moved up or down the screen until it clears the others; a label moved
    gets a thin line back to its point."""
    right, up = _screen(eye)
    h, per_char = 0.11 * half, 0.05 * half
    centre = float(np.dot(mid, right))
    placed: list[tuple[float, float, float, float]] = []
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
            d.line([at, pos], color, 0.5, alpha=0.6, role="leader")
        d.label(pos, text, color, "right" if leftward else "left", at)


def _two_lines(text: str) -> str:
    """'t = 4: (…)' as 't = 4:' over '(…)'; 'R = (…)' as 'R =' over '(…)'."""
    for sep in (": ", " = "):
        head, found, rest = text.partition(sep)
        if found and rest:
            return f"{head}{found.rstrip()}\n{rest}"
    return text


@dataclass(frozen=True)
class View:
    """The cube the picture shows (its middle and half its side: equal scales on x, y, z) and
    the eye it is seen from (degrees: elevation, azimuth), looking orthographically."""

    mid: np.ndarray
    half: float
    elev: float
    azim: float

    @property
    def eye(self) -> np.ndarray:
        return _eye(self.elev, self.azim)


def _frame(d: Drawing, scene: _Scene) -> View:
    """Equal scales on x, y, z around everything drawn, seen from the best of a few eyes; the
    labels placed for that eye."""
    pts = np.array(scene.points)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    mid, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2 * 1.1, 1.0)
    elev, azim = _view(scene, 2 * half)
    _place_labels(d, scene, _eye(elev, azim), half, mid)
    return View(mid, half, elev, azim)
