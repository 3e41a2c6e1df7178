"""A :class:`~.svgview.Picture` as a PNG: the same marks the SVG has (paths, dots, texts on
their white boxes, in the same order and at the same pixels), painted by matplotlib's Agg on
a plain 2-D canvas in pixel coordinates (a run of lines drawn alike as one collection), and
written by raysolve's own PNG writer (:mod:`solver.scene.png`). Matplotlib is imported only
here, when a PNG is asked for (``--plot FILE.png``, Markdown documents); an SVG never needs it.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Polygon, Rectangle

from ..scene.png import to_bytes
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
    runs: list[tuple[tuple, list, int]] = []
    last = -2  # the last line's place in the marks: a run is of lines one after another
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
        else:  # lines drawn alike (a wireframe, the grid) go in one collection
            style = (0, (3.7, 1.6)) if m.dashed else "-"
            key = (m.color, m.width, m.alpha, style)
            if runs and runs[-1][0] == key and last == z - 1:
                runs[-1][1].append(m.points)
            else:
                runs.append((key, [m.points], z))
            last = z
    for (color, width, alpha, style), lines, z in runs:
        ax.add_collection(
            LineCollection(
                lines,
                colors=color,
                linewidths=width / PX,
                alpha=alpha,
                linestyles=style,
                capstyle="round",
                joinstyle="round",
                zorder=z,
            ),
            autolim=False,
        )
    for i, line in enumerate(pic.heading):
        y = 0.02 * pic.height + HEADING * (0.5 + 1.2 * i)
        ax.text(
            pic.width / 2, y, line, fontsize=HEADING / PX, ha="center", va="center", family=_FONT
        )
    fig.canvas.draw()
    rgba = np.asarray(fig.canvas.buffer_rgba())
    return to_bytes(np.ascontiguousarray(rgba[..., :3]))
