"""A 3-D picture of a solved problem: the object, the ray from its start with an arrow, the
points found labelled with their exact values, the normal at the hit and the reflected ray,
inside the axes box matplotlib's 3-D axes drew (the same eye, scale and place, pixel for pixel).

What is drawn is in :mod:`.plotparts`, the eye and the labels in :mod:`.plotview`; the picture
is projected by :mod:`.svgview` and written as SVG by :mod:`.svgwrite` — numpy only, a few
milliseconds a diagram, with a ``<title>``, a ``<desc>`` in words (templates/steps-diagram.toml)
and the labels as ``<text>``. A PNG is the same picture drawn by :mod:`.svgpng` (matplotlib's
Agg, imported only for a PNG).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import IO

from ..core.results import Solution
from ..words import fill, title, wording
from . import svgwrite
from .plotparts import Drawing, _Scene, _show, can_draw, draw

# the tests reach _axes_overlap, _eye, _screen and _two_lines through plot
from .plotview import View, _frame
from .plotview import _axes_overlap as _axes_overlap
from .plotview import _eye as _eye
from .plotview import _screen as _screen
from .plotview import _two_lines as _two_lines
from .svgview import Picture, picture

PLOT_FORMATS = ("png", "svg")


def can_plot(solution: Solution) -> bool:
    """True when the problem's family has a picture (every kind of problem has)."""
    return can_draw(solution)


@dataclass(frozen=True)
class Diagram:
    """A problem's diagram: what is drawn in 3-D, the view of it, the 2-D picture, and what
    it shows in words (the SVG's title and description)."""

    drawing: Drawing
    view: View
    picture: Picture
    title: str
    desc: str


def diagram(solution: Solution, titled: bool = True) -> Diagram:
    """The diagram of ``solution``; ``titled`` puts the problem's title over the picture."""
    if not can_plot(solution):
        raise ValueError(f"no picture for a {solution.kind!r} problem")
    d, scene = Drawing(), _Scene()
    draw(d, scene, solution)
    view = _frame(d, scene)
    heading = title(solution.derivation, _show)
    pic = picture(d, view, heading if titled else None)
    words = wording()["diagram"]
    name = fill(words["title"], {"title": heading}, str)
    desc = " ".join(fill(words[key], values, str) for key, values in scene.said)
    return Diagram(d, view, pic, name, desc)


def solution_svg(solution: Solution, titled: bool = True, standalone: bool = False) -> str:
    """The picture as an <svg> element to put inside HTML (no XML declaration unless
    ``standalone``, as a .svg file has)."""
    dg = diagram(solution, titled)
    return svgwrite.svg(dg.picture, dg.title, dg.desc, standalone)


def solution_png(solution: Solution, titled: bool = True) -> bytes:
    """The same picture as a PNG (matplotlib's Agg draws it: imported only here)."""
    from . import svgpng

    return svgpng.png(diagram(solution, titled).picture)


def plot_solution(
    solution: Solution, path_or_fileobj: str | os.PathLike | IO[bytes], fmt: str = "png"
) -> None:
    """Draw ``solution`` as a PNG or SVG into a file path or a binary file object.

    A path is written as given; ``solver.render.documents.save_plot`` is the atomic,
    never-overwrite-unasked write that ``--plot`` uses.
    """
    if fmt not in PLOT_FORMATS:
        raise ValueError(f"unknown picture format {fmt!r}; use png or svg")
    if fmt == "svg":
        data = solution_svg(solution, standalone=True).encode("utf-8")
    else:
        data = solution_png(solution)
    if hasattr(path_or_fileobj, "write"):
        path_or_fileobj.write(data)
    else:
        with open(path_or_fileobj, "wb") as f:
            f.write(data)
