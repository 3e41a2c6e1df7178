"""A :class:`~.svgview.Picture` as SVG text, written directly: paths, circles and real
``<text>`` (a screen reader and a search read the labels), under a ``<title>`` and a ``<desc>``
saying what the diagram shows. Coordinates to a tenth of a pixel; the ids are the picture's
own (a hash of it), so several diagrams in one page never share one.
"""

from __future__ import annotations

import hashlib
from html import escape

import numpy as np

from .svgview import HEADING, Mark, Picture, box_of

FONT = "DejaVu Sans, Verdana, Arial, sans-serif"
_BASELINE = 0.36  # a line's baseline below its middle, in ems (DejaVu Sans)


def _n(x: float) -> str:
    text = f"{x:.1f}"
    text = text[:-2] if text.endswith(".0") else text
    return "0" if text == "-0" else text


def _join(numbers: list[float]) -> str:
    """Numbers as SVG path data: a space between them, none before a minus sign."""
    return " ".join(map("{:g}".format, numbers)).replace(" -", "-")


def _d(pts: np.ndarray, closed: bool) -> str:
    """A polyline as path data: a move to its first point, then relative lines (to 0.1 px)."""
    at = np.round(np.asarray(pts, dtype=float) * 10).astype(np.int64)
    steps = np.diff(at, axis=0) / 10
    d = "M" + _join((at[0] / 10).tolist())
    if len(steps):
        d += "l" + _join(steps.ravel().tolist())
    return d + "z" if closed else d


def _style(m: Mark) -> str:
    if m.filled:
        alpha = f' fill-opacity="{m.alpha:g}"' if m.alpha < 1 else ""
        return f'fill="{m.color}"{alpha}'
    out = f'stroke="{m.color}" stroke-width="{m.width:.2f}"'
    if m.alpha < 1:
        out += f' stroke-opacity="{m.alpha:g}"'
    if m.dashed:
        out += f' stroke-dasharray="{3.7 * m.width:.1f} {1.6 * m.width:.1f}"'
    return out


def _text(m: Mark, size: float = 0.0) -> str:
    """A text; with ``size``, one whose size (and colour and anchor) its group says."""
    size = size or m.size
    x, y = (float(c) for c in m.points[0])
    first = y - 0.6 * size * (len(m.lines) - 1) + _BASELINE * size
    anchor = "" if m.anchor == "start" else f' text-anchor="{m.anchor}"'
    size_attr = f' font-size="{_n(m.size)}"' if m.size else ""
    colour = "" if m.color == "#000000" else f' fill="{m.color}"'
    if len(m.lines) == 1:
        body = escape(m.lines[0])
    else:
        body = "".join(
            f'<tspan x="{_n(x)}" y="{_n(first + 1.2 * size * i)}">{escape(line)}</tspan>'
            for i, line in enumerate(m.lines)
        )
    text = f'<text x="{_n(x)}" y="{_n(first)}"{anchor}{size_attr}{colour}>{body}</text>'
    if not m.boxed:
        return text
    x0, y0, x1, y1 = box_of(m)
    rect = (
        f'<rect x="{_n(x0)}" y="{_n(y0)}" width="{_n(x1 - x0)}" height="{_n(y1 - y0)}"'
        ' rx="2" fill="#fff" fill-opacity="0.8"/>'
    )
    return f'<g class="label">{rect}{text}</g>'


def _mark(m: Mark) -> str:
    role = f' class="{m.role}"' if m.role else ""
    if m.kind == "dot":
        x, y = m.points[0]
        return f'<circle{role} cx="{_n(x)}" cy="{_n(y)}" r="{m.width:.2f}" fill="{m.color}"/>'
    if m.kind == "text":
        return _text(m)
    fill = "" if m.filled else ' fill="none"'
    return f'<path{role} d="{_d(m.points, m.filled)}"{fill} {_style(m)}/>'


def _same_stroke(a: Mark, b: Mark) -> bool:
    return (a.kind, a.role, a.color, a.width, a.alpha, a.dashed, a.filled) == (
        b.kind,
        b.role,
        b.color,
        b.width,
        b.alpha,
        b.dashed,
        b.filled,
    )


def _marks(marks: list[Mark]) -> list[str]:
    """The marks as elements; a run of lines drawn alike (a wireframe, the grid, the ticks) is
    one path of several pieces."""
    out: list[str] = []
    i = 0
    while i < len(marks):
        m = marks[i]
        j = i + 1
        if m.kind == "path" and not m.filled:
            while j < len(marks) and _same_stroke(m, marks[j]):
                j += 1
        elif m.kind == "text" and not m.boxed:
            while j < len(marks) and _same_text(m, marks[j]):
                j += 1
        if j - i > 1 and m.kind == "path":
            d = "".join(_d(x.points, False) for x in marks[i:j])
            out.append(f'<path class="{m.role}" d="{d}" fill="none" {_style(m)}/>')
        elif j - i > 1:  # texts alike: their size, colour and anchor said once
            plain = [
                Mark(**{**x.__dict__, "size": 0, "color": "#000000", "anchor": "start"})
                for x in marks[i:j]
            ]
            texts = "".join(_text(x, m.size) for x in plain)
            anchor = "" if m.anchor == "start" else f' text-anchor="{m.anchor}"'
            colour = "" if m.color == "#000000" else f' fill="{m.color}"'
            out.append(f'<g class="{m.role}" font-size="{_n(m.size)}"{anchor}{colour}>{texts}</g>')
        else:
            out.append(_mark(m))
        i = j
    return out


def _same_text(a: Mark, b: Mark) -> bool:
    keys = ("kind", "role", "color", "size", "anchor", "boxed")
    return all(getattr(a, k) == getattr(b, k) for k in keys)


def svg(pic: Picture, title: str, desc: str, standalone: bool) -> str:
    """The picture as an ``<svg>`` element (with an XML declaration when ``standalone``)."""
    body = _marks(pic.marks)
    if pic.heading:
        y0 = 0.02 * pic.height + HEADING
        for i, line in enumerate(pic.heading):
            y = _n(y0 + 1.2 * HEADING * i)
            size = _n(HEADING)
            body.insert(
                i,
                f'<text x="{pic.width / 2:g}" y="{y}" text-anchor="middle" font-size="{size}">'
                f"{escape(line)}</text>",
            )
    inner = "\n".join(body)
    ident = "rs" + hashlib.sha256((title + desc + inner).encode("utf-8")).hexdigest()[:8]
    head = (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{_n(pic.width * 0.72)}pt"'
        f' height="{_n(pic.height * 0.72)}pt"'
        f' viewBox="0 0 {pic.width} {pic.height}" role="img"'
        f' aria-labelledby="{ident}-title {ident}-desc" font-family="{FONT}"'
        ' stroke-linecap="round" stroke-linejoin="round">\n'
        f'<title id="{ident}-title">{escape(title)}</title>\n'
        f'<desc id="{ident}-desc">{escape(desc)}</desc>\n'
        f'<rect width="{pic.width}" height="{pic.height}" fill="#fff"/>\n'
    )
    text = head + inner + "\n</svg>\n"
    return '<?xml version="1.0" encoding="utf-8"?>\n' + text if standalone else text
