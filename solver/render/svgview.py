"""A diagram in two dimensions: the 3-D :class:`~.plotparts.Drawing` and the axes box
(:mod:`.svgaxes`) projected by the view's orthographic eye onto a 560 × 520 pixel picture, as
matplotlib's 3-D axes placed it (the same scale and middle, so each point lands on the pixel it
did), and the labels kept inside the picture. :mod:`.svgwrite` writes the :class:`Picture` as
SVG; :mod:`.svgpng` draws the same picture as a PNG.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import svgaxes, svgfont
from .plotparts import Drawing, Part
from .plotview import View, _screen, _two_lines

WIDTH, HEIGHT = 560, 520
PX = 100 / 72  # pixels per point (the figure's 100 dpi)
LABEL, TICK, NAME, HEADING = 8 * PX, 7 * PX, 10 * PX, 9 * PX  # font sizes, pixels
_MARGIN = 4.0  # pixels a label keeps from the edge of the picture
_PAD = 0.15  # a label's white box around its text, in ems

# Where matplotlib's tight layout put the square 3-D axes: its side (inches) with no title and
# with a title of 1 or 2 lines over the picture (each further line 0.175 in less), 15 pixels
# above the bottom and centred across; the cube's middle 1.3515 pixels per inch of side right
# of and above the axes' middle, its half side 145.709 / 4.9 pixels per inch of side.
_SIDES = (4.9, 4.60997, 4.4349)
_PX_PER_INCH_OF_AXES = 145.709 / 4.9


def _axes(lines: int) -> tuple[float, tuple[float, float]]:
    """The axes' side (inches) and the pixel of the cube's middle, under ``lines`` of title."""
    side = _SIDES[lines] if lines < len(_SIDES) else _SIDES[-1] - 0.175 * (lines - 2)
    shift = 1.3515 * side
    return side, (WIDTH / 2 + shift, HEIGHT - (15 + 50 * side + shift))


@dataclass(frozen=True)
class Mark:
    """One thing in the picture, in pixels (y down): a path (a polyline, or a filled polygon),
    a dot (``width`` its radius) or a text (``lines`` of it, ``anchor`` start/middle/end, its
    middle at ``points[0]``; ``boxed`` on a white box)."""

    kind: str
    points: np.ndarray
    color: str
    width: float = 1.0
    alpha: float = 1.0
    dashed: bool = False
    filled: bool = False
    role: str = ""
    lines: tuple[str, ...] = ()
    size: float = LABEL
    anchor: str = "start"
    boxed: bool = False


@dataclass
class Picture:
    """What :mod:`.svgwrite` and :mod:`.svgpng` draw, back to front."""

    marks: list[Mark] = field(default_factory=list)
    heading: tuple[str, ...] = ()
    width: int = WIDTH
    height: int = HEIGHT


@dataclass(frozen=True)
class Camera:
    """The view's orthographic projection onto the picture: x right and y down, in pixels."""

    view: View
    scale: float  # pixels per unit of the problem's coordinates
    centre: tuple[float, float]
    screen: np.ndarray  # 3 × 2: the problem's x, y, z to pixels (right, and down)
    offset: np.ndarray  # where the origin lands

    def __call__(self, pts: np.ndarray) -> np.ndarray:
        return np.atleast_2d(pts) @ self.screen + self.offset


def camera(view: View, lines: int = 0) -> Camera:
    """The projection of ``view`` under ``lines`` of title."""
    inches, centre = _axes(lines)
    scale = _PX_PER_INCH_OF_AXES * inches / view.half
    right, up = _screen(view.eye)
    screen = scale * np.stack([right, -up], 1)
    offset = np.array(centre) - view.mid @ screen
    return Camera(view, scale, centre, screen, offset)


def picture(drawing: Drawing, view: View, heading: str | None) -> Picture:
    """The drawing seen through ``view``: the axes box first, then the shape's wireframes and
    surfaces, its edges, the ray and the arrows (in the order drawn), the labels, each kept
    inside the picture, and the dots on top."""
    out = Picture(heading=heading_lines(heading) if heading is not None else ())
    cam = camera(view, len(out.heading))
    _axes_box(out, cam, svgaxes.frame(view, _axes(len(out.heading))[0]))
    parts = drawing.parts
    order = (
        [p for p in parts if p.kind in ("segments", "polygons") and p.role in ("wire", "surface")]
        + [p for p in parts if p.kind in ("line", "segments") and p.role not in ("wire", "leader")]
        + [p for p in parts if p.role == "leader"]
    )
    for part in order:
        out.marks.extend(_marks(part, cam))
    placed: list[Mark] = []
    for part in drawing.of("label"):
        at = cam(part.at)[0]
        fitted = _fit(_label(part, cam), at)
        label = _clear(fitted, placed)
        if label is not fitted:  # moved off another label: a thin line back to its point
            x0, y0, x1, y1 = box_of(label)
            edge = np.array([min(max(at[0], x0), x1), min(max(at[1], y0), y1)])
            line = np.array([at, edge])
            out.marks.append(Mark("path", line, part.color, 0.5 * PX, 0.6, role="leader"))
        placed.append(label)
        out.marks.append(label)
    for part in drawing.of("dot"):  # over the labels' white boxes, as they were
        out.marks.extend(_marks(part, cam))
    return out


def heading_lines(heading: str, width: int = 80) -> tuple[str, ...]:
    """The title in lines of at most ``width`` characters, broken only at a space between
    words: never inside brackets or beside an operator, so ``x² + y² + z² = 57`` and
    ``(2, 10, 15)`` stay whole on one line (a piece longer than a line is a line of its own)."""
    words: list[str] = []
    depth, start = 0, 0
    for i, ch in enumerate(heading):
        depth += (ch in "([") - (ch in ")]")
        if ch == " " and depth <= 0 and _breaks(heading, i):
            words.append(heading[start:i])
            start = i + 1
    words.append(heading[start:])
    lines: list[str] = []
    for word in filter(None, words):
        if lines and len(lines[-1]) + 1 + len(word) <= width:
            lines[-1] += " " + word
        else:
            lines.append(word)
    return tuple(lines)


_OPERATORS = "+−-=×·/≤≥<>"


def _breaks(text: str, i: int) -> bool:
    """A line may break at the space ``text[i]``: no operator on either side of it."""
    before, after = text[:i].rstrip()[-1:], text[i + 1 :].lstrip()[:1]
    return before not in _OPERATORS and after not in _OPERATORS


def _clear(mark: Mark, placed: list[Mark]) -> Mark:
    """``mark`` moved up or down the picture, a line at a time, until its box meets no label
    placed before it (nor the edge of the picture); as it is when it meets none, or when no
    move within four lines clears them all."""
    if not any(_meet(box_of(mark), box_of(p)) for p in placed):
        return mark
    step = box_of(mark)[3] - box_of(mark)[1] + 1
    for k in (1, -1, 2, -2, 3, -3, 4, -4):
        moved = Mark(**{**mark.__dict__, "points": mark.points + np.array([0.0, k * step])})
        box = box_of(moved)
        if _overrun(box) == (0.0, 0.0) and not any(_meet(box, box_of(p)) for p in placed):
            return moved
    return mark


def _meet(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    return not (a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1])


def _marks(part: Part, cam: Camera) -> list[Mark]:
    width = part.width * PX
    if part.kind == "dot":
        return [Mark("dot", cam(part.points[0]), part.color, width / 2, role=part.role)]
    if part.kind == "polygons":
        return [
            Mark("path", cam(f), part.color, 0, part.alpha, filled=True, role=part.role)
            for f in part.points
        ]
    return [
        Mark("path", cam(pts), part.color, width, part.alpha, part.dashed, role=part.role)
        for pts in part.points
    ]


def _axes_box(out: Picture, cam: Camera, box: svgaxes.Frame) -> None:
    for corners, colour in box.panes:
        out.marks.append(Mark("path", cam(corners), colour, 0, 1.0, filled=True, role="pane"))
    for line in box.grid:
        out.marks.append(Mark("path", cam(line), svgaxes._GRID, 0.8 * PX, role="grid"))
    for line in (*box.lines, *box.ticks):
        out.marks.append(Mark("path", cam(line), "#000000", 0.8 * PX, role="axis"))
    for at, text in box.numbers:
        out.marks.append(
            Mark("text", cam(at), "#000000", lines=(text,), size=TICK, anchor="middle", role="tick")
        )
    for at, text in box.names:
        out.marks.append(
            Mark(
                "text",
                cam(at),
                "#000000",
                lines=(text,),
                size=NAME,
                anchor="middle",
                role="axis-name",
            )
        )


def _label(part: Part, cam: Camera) -> Mark:
    anchor = "end" if part.align == "right" else "start"
    return Mark(
        "text",
        cam(part.points[0]),
        part.color,
        lines=(part.text,),
        anchor=anchor,
        boxed=True,
        role="label",
    )


def box_of(mark: Mark) -> tuple[float, float, float, float]:
    """A text's box in pixels (x0, y0, x1, y1; y down), its white box included."""
    pad = _PAD * mark.size
    w = max(svgfont.width(line, mark.size) for line in mark.lines) + 2 * pad
    h = mark.size * (svgfont.LINE + 1.2 * (len(mark.lines) - 1)) + 2 * pad
    x, y = (float(c) for c in mark.points[0])
    x0 = {"start": x, "end": x - w, "middle": x - w / 2}[mark.anchor]
    return x0, y - h / 2, x0 + w, y + h / 2


def _overrun(box: tuple[float, float, float, float]) -> tuple[float, float]:
    """How far (pixels, signed) a box must move to lie inside the picture."""
    dx = max(0.0, _MARGIN - box[0]) - max(0.0, box[2] - (WIDTH - _MARGIN))
    dy = max(0.0, _MARGIN - box[1]) - max(0.0, box[3] - (HEIGHT - _MARGIN))
    return dx, dy


def _fit(mark: Mark, at: np.ndarray) -> Mark:
    """A label that runs off the picture (long exact values such as R = (−27/(19√14), …)
    can) brought back: onto two lines where it is, else to the other side of its point, else
    on two lines slid along the screen until it is inside."""
    if _overrun(box_of(mark)) == (0.0, 0.0):
        return mark
    text = mark.lines[0]
    flip = {"start": "end", "end": "start", "middle": "middle"}[mark.anchor]
    pos = mark.points[0]
    mirrored = np.array([[2 * at[0] - pos[0], pos[1]]])  # across the point, on the screen
    two = tuple(_two_lines(text).split("\n"))
    tries = [(mark.points, mark.anchor, two), (mirrored, flip, (text,)), (mirrored, flip, two)]
    for where, anchor, lines in tries:
        moved = Mark(**{**mark.__dict__, "points": where, "anchor": anchor, "lines": lines})
        if _overrun(box_of(moved)) == (0.0, 0.0):
            return moved
    moved = Mark(**{**mark.__dict__, "lines": two})
    dx, dy = _overrun(box_of(moved))
    return Mark(**{**moved.__dict__, "points": mark.points + np.array([dx, dy])})
