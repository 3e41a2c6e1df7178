"""A :class:`~.svgview.Picture` as a PNG: the same marks the SVG has (paths, dots, texts on
their white boxes, in the same order and at the same pixels), painted by matplotlib's Agg on
a plain 2-D canvas in pixel coordinates. Matplotlib is imported only here, when a PNG is asked
for (``--plot FILE.png``, Markdown documents); an SVG never needs it.
"""

from __future__ import annotations

import io

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon, Rectangle

from .svgview import HEADING, PX, Picture, box_of

_ALIGN = {"start": "left", "middle": "center", "end": "right"}
_FONT = "DejaVu Sans"


def png(pic: Picture) -> bytes:
    fig = Figure(figsize=(pic.width / 100, pic.height / 100), dpi=100)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, pic.width)
    ax.set_ylim(pic.height, 0)
    ax.set_axis_off()
    for z, m in enumerate(pic.marks):
        if m.kind == "dot":
            x, y = m.points[0]
            ax.add_patch(Circle((x, y), m.width, color=m.color, lw=0, zorder=z))
        elif m.kind == "text":
            if m.boxed:
                x0, y0, x1, y1 = box_of(m)
                box = Rectangle((x0, y0), x1 - x0, y1 - y0, fc="white", ec="none", alpha=0.8)
                box.set_zorder(z)
                ax.add_patch(box)
            x, y = m.points[0]
            ax.text(
                x,
                y,
                "\n".join(m.lines),
                fontsize=m.size / PX,
                color=m.color,
                ha=_ALIGN[m.anchor],
                va="center",
                family=_FONT,
                zorder=z,
                linespacing=1.2,
            )
        elif m.filled:
            ax.add_patch(Polygon(m.points, closed=True, fc=m.color, alpha=m.alpha, lw=0, zorder=z))
        else:
            style = (0, (3.7, 1.6)) if m.dashed else "-"
            ax.plot(
                *m.points.T,
                color=m.color,
                lw=m.width / PX,
                alpha=m.alpha,
                ls=style,
                zorder=z,
                solid_capstyle="round",
                solid_joinstyle="round",
            )
    for i, line in enumerate(pic.heading):
        y = 0.02 * pic.height + HEADING * (0.5 + 1.2 * i)
        ax.text(
            pic.width / 2, y, line, fontsize=HEADING / PX, ha="center", va="center", family=_FONT
        )
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    return buf.getvalue()
