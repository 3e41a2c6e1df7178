"""The axes box of a diagram, as matplotlib's 3-D axes drew it around the picture: the three
back panes, the grid on them at the ticks, the axis lines along the front edges with their
ticks and numbers, and the axis names x, y, z. Pure geometry (numpy, no matplotlib): the
parts are 3-D, in the problem's coordinates, and :mod:`.svgview` projects them with the rest.

The rules are matplotlib's (``mpl_toolkits.mplot3d.axis3d``, z vertical, the default tick
positions) so the frame lands where it did: the pane of each axis on the side away from the
eye, the x and y axes along the lower front edges and z up a side edge, the ticks from
matplotlib's MaxNLocator (at most 9 steps of 1, 2, 2.5, 5 × 10ᵏ, shortened by 23/24 as its
3-D axes do).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .plotview import View

_PANE = ("#f9f9f9", "#f2f2f2", "#f5f5f5")  # x, y, z panes: 0.95, 0.90, 0.925 grey at alpha 0.5
_GRID = "#b0b0b0"
_JUGGLED = ((1, 0, 2), (0, 1, 2), (0, 2, 1))  # matplotlib's order of the coordinates per axis
_TICKDIR = (1, 0, 0)  # the coordinate each axis's ticks point along
_NAMES = ("x", "y", "z")


@dataclass(frozen=True)
class Frame:
    """The axes box in 3-D: panes (corners, colour), grid polylines, the axis lines and
    ticks (segments), the tick numbers and the axis names (where, text)."""

    panes: tuple[tuple[np.ndarray, str], ...]
    grid: tuple[np.ndarray, ...]
    lines: tuple[np.ndarray, ...]
    ticks: tuple[np.ndarray, ...]
    numbers: tuple[tuple[np.ndarray, str], ...]
    names: tuple[tuple[np.ndarray, str], ...]


def ticks(lo: float, hi: float) -> list[float]:
    """matplotlib's AutoLocator on a 3-D axis from ``lo`` to ``hi``: the ticks inside it."""
    nbins = 9
    span = hi - lo
    scale = 10 ** math.floor(math.log10(span / nbins))
    raw = span / nbins * 23 / 24
    steps = [s * scale for s in (1, 2, 2.5, 5, 10, 20)]
    step = next(s for s in steps if s >= raw)
    first = math.floor(lo / step + 1e-9)
    values = [k * step for k in range(first, math.ceil(hi / step - 1e-9) + 1)]
    tol = 1e-9 * span
    return [v for v in values if lo - tol <= v <= hi + tol]


def number(value: float, step: float) -> str:
    """A tick's number as matplotlib's ScalarFormatter writes it: as many decimals as the step
    needs (2.5 → 7.5, 0.25 → 0.75), − for minus."""
    decimals = next(d for d in range(7) if abs(step * 10**d - round(step * 10**d)) < 1e-6)
    text = f"{value:.{decimals}f}"
    if float(text) == 0:
        text = text.lstrip("-")
    return text.replace("-", "−")


def frame(view: View, axes_inches: float) -> Frame:
    """The axes box around ``view``'s cube; ``axes_inches`` is the axes' side in the figure
    (matplotlib sizes the ticks' and names' offsets by it)."""
    lo, hi = view.mid - view.half, view.mid + view.half
    eye = view.eye
    highs = eye < 0  # the pane of each axis is at its far end: the max where the eye is below
    back = np.where(highs, hi, lo)  # the corner behind the box
    front = np.where(highs, lo, hi)
    centres, deltas = (lo + hi) / 2, (hi - lo) / 12
    per_point = 48 / (72.0 * 2 * axes_inches)
    panes, grid, lines, tick_lines, numbers, names = [], [], [], [], [], []
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        corners = []
        for a, b in ((lo[j], lo[k]), (hi[j], lo[k]), (hi[j], hi[k]), (lo[j], hi[k])):
            p = np.empty(3)
            p[i], p[j], p[k] = back[i], a, b
            corners.append(p)
        panes.append((np.array(corners), _PANE[i]))
    for i in range(3):
        values = ticks(lo[i], hi[i])
        step = values[1] - values[0] if len(values) > 1 else 1.0
        for v in values:
            mid = back.copy()
            mid[i] = v
            a, b = mid.copy(), mid.copy()
            a[i - 2] = front[i - 2]
            b[i - 1] = front[i - 1]
            grid.append(np.array([a, mid, b]))
        juggled = _JUGGLED[i]
        p0 = back.copy()
        p0[juggled[0]] = front[juggled[0]]
        p1 = p0.copy()
        p1[juggled[1]] = front[juggled[1]]
        lines.append(np.array([p0, p1]))
        d = _TICKDIR[i]
        delta = deltas[d] if highs[d] else -deltas[d]
        away = [c for c in range(3) if c != i]
        for v in values:
            pos = p0.copy()
            pos[i] = v
            out, inward = pos.copy(), pos.copy()
            out[d] += 0.1 * delta
            inward[d] -= 0.2 * delta
            tick_lines.append(np.array([out, inward]))
            numbers.append(
                (_moved(pos, centres, (3.5 + 8) * per_point * deltas, away), number(v, step))
            )
        middle = (p0 + p1) / 2
        names.append((_moved(middle, centres, (4 + 21) * per_point * deltas, away), _NAMES[i]))
    return Frame(
        tuple(panes), tuple(grid), tuple(lines), tuple(tick_lines), tuple(numbers), tuple(names)
    )


def _moved(pos: np.ndarray, centres: np.ndarray, deltas: np.ndarray, coords: list[int]):
    """``pos`` moved away from the box's middle by ``deltas`` along ``coords``."""
    out = pos.copy()
    for c in coords:
        out[c] += deltas[c] if pos[c] >= centres[c] else -deltas[c]
    return out
