"""A cylinder given by its radius and a coordinate axis — 'the cylinder of radius 2 whose axis
is the y-axis' — read as the infinite cylinder about that axis (x² + z² = 4): the cylinder's
reader takes an axis with no ends, and the reading line says the cylinder is read as infinite."""

from __future__ import annotations

import re

import sympy as sp

from ..solids import parse_cylinder
from .found import Found
from .scan import Piece

_AXES = "xyz"
#: 'whose axis is the y-axis', 'with axis the y axis', 'about the z-axis', 'along the x-axis'
_ABOUT = re.compile(
    r"\b(?:(?:whose|with|its) axis (?:is |being )?(?:the )?|(?:about|around|along|on) the )"
    r"([xyz])[- ]?axis\b",
    re.IGNORECASE,
)


def axis_cylinders(text: str, found: list[Found]) -> list[Found]:
    """``found`` with a cylinder named by words and one radius ('of radius 2') about a coordinate
    axis read as that infinite cylinder, in place of its radius; as it was otherwise."""
    if any(f.what == "cylinder" for f in found):
        return found
    radii = [
        f for f in found if f.what == "number" and f.role == "radius" and f.named == "cylinder"
    ]
    about = list(_ABOUT.finditer(text))
    if len(radii) != 1 or len(about) != 1:
        return found
    radius, axis = radii[0], about[0][1].lower()
    assert radius.piece is not None
    if about[0].start() < radius.piece.start - 40:  # the axis is said of something else
        return found
    a, b = (c for c in _AXES if c != axis)
    source = f"{a}^2 + {b}^2 = {sp.sstr(sp.nsimplify(radius.value) ** 2)}"
    start, end = min(radius.piece.start, about[0].start()), max(radius.piece.end, about[0].end())
    piece = Piece(text[start:end], start, end, radius.piece.label, radius.piece.lead)
    cylinder = Found("cylinder", source, parse_cylinder(source), "", piece, None, "cylinder")
    inside = about[0].start(), about[0].end()  # the 'z' of 'the z axis' is not a number
    kept = [f for f in found if f.piece is None or not inside[0] <= f.piece.start < inside[1]]
    return [cylinder if f is radius else f for f in kept]


def about_axis(f: Found) -> str:
    """'y-axis' when ``f`` is a cylinder read by :func:`axis_cylinders`, else ''."""
    if f.what != "cylinder" or f.piece is None or f.piece.text == f.text:
        return ""
    m = _ABOUT.search(f.piece.text)
    return "" if m is None else f"{m[1].lower()}-axis"
