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


def _d(pts: np.ndarray, closed: bool) -> str:
    flat = (np.round(pts, 1) + 0.0).tolist()  # + 0.0: no −0
    d = "M" + "L".join(f"{x:g} {y:g}" for x, y in flat)
    return d + "Z" if closed else d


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


def _text(m: Mark) -> str:
    x, y = (float(c) for c in m.points[0])
    first = y - 0.6 * m.size * (len(m.lines) - 1) + _BASELINE * m.size
    anchor = "" if m.anchor == "start" else f' text-anchor="{m.anchor}"'
    size = f' font-size="{_n(m.size)}"'
    colour = "" if m.color == "#000000" else f' fill="{m.color}"'
    if len(m.lines) == 1:
        body = escape(m.lines[0])
    else:
        body = "".join(
            f'<tspan x="{_n(x)}" y="{_n(first + 1.2 * m.size * i)}">{escape(line)}</tspan>'
            for i, line in enumerate(m.lines)
        )
    text = f'<text x="{_n(x)}" y="{_n(first)}"{anchor}{size}{colour}>{body}</text>'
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


def svg(pic: Picture, title: str, desc: str, standalone: bool) -> str:
    """The picture as an ``<svg>`` element (with an XML declaration when ``standalone``)."""
    body = [_mark(m) for m in pic.marks]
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
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{pic.width}" height="{pic.height}"'
        f' viewBox="0 0 {pic.width} {pic.height}" role="img"'
        f' aria-labelledby="{ident}-title {ident}-desc" font-family="{FONT}"'
        ' stroke-linecap="round" stroke-linejoin="round">\n'
        f'<title id="{ident}-title">{escape(title)}</title>\n'
        f'<desc id="{ident}-desc">{escape(desc)}</desc>\n'
        f'<rect width="{pic.width}" height="{pic.height}" fill="#fff"/>\n'
    )
    text = head + inner + "\n</svg>\n"
    return '<?xml version="1.0" encoding="utf-8"?>\n' + text if standalone else text
