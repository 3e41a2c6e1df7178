"""A 3-D picture of a solved problem (matplotlib, Agg): the object, the ray from its start with
an arrow, the points found labelled with their exact values, the normal at the hit and the
reflected ray. Imported only when a picture is asked for; pyplot is never touched, so a
notebook's own backend is left alone. What is drawn is in :mod:`.plotparts`, the view and the
labels in :mod:`.plotview`.

A figure is drawn once: :func:`figure` runs the tight layout itself (twice, without drawing)
and fits the labels to it, and leaves no layout engine behind, so saving draws the picture once
(a layout engine made savefig lay out and draw twice, after a first draw to place the labels).
"""

from __future__ import annotations

import hashlib
import io
import os
import re
import textwrap
from typing import IO, Any

from matplotlib import rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (Axes3D registers "3d")

from ..core.results import Solution
from ..words import title
from .plotparts import _Scene, _show, can_draw, draw

# the tests reach _axes_overlap, _eye, _label_box, _screen and _two_lines through plot
from .plotview import _axes_overlap as _axes_overlap
from .plotview import _eye as _eye
from .plotview import _fit_labels, _frame, _lay_out
from .plotview import _label_box as _label_box
from .plotview import _screen as _screen
from .plotview import _two_lines as _two_lines

PLOT_FORMATS = ("png", "svg")


def can_plot(solution: Solution) -> bool:
    """True when the problem's family has a picture (every kind of problem has)."""
    return can_draw(solution)


def figure(solution: Solution, titled: bool = True) -> Figure:
    """The picture of ``solution`` as a matplotlib Figure (never shown, unknown to pyplot)."""
    if not can_plot(solution):
        raise ValueError(f"no picture for a {solution.kind!r} problem")
    fig = Figure(figsize=(5.6, 5.2))  # no layout engine: laid out once below, not at each draw
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    scene = _Scene()
    draw(ax, scene, solution)
    texts = _frame(ax, scene)
    if titled:
        fig.suptitle(textwrap.fill(title(solution.derivation, _show), 80), fontsize=9)
    for _ in range(_LAYOUTS):
        _lay_out(fig, ax)
    if _fit_labels(fig, ax, texts):
        _lay_out(fig, ax)  # a label moved: lay out again around it
    return fig


# The tight layout moves the axes, which moves the ticks it measured: a second pass settles it
# (and gives the same PNG, byte for byte, as drawing three times did).
_LAYOUTS = 2


def _save(solution: Solution, target: Any, kind: str, titled: bool = True) -> None:
    if kind not in PLOT_FORMATS:
        raise ValueError(f"unknown picture format {kind!r}; use png or svg")
    fig = figure(solution, titled)  # laid out, never drawn: the one draw is the save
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
