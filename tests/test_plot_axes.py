"""The axes box of a diagram numbers its ticks as matplotlib's 3-D axes did: the same ticks
(its AutoLocator) and the same numbers (its ScalarFormatter), for the cube of every reference
figure and for spans of their own."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from solver.render import svgaxes

pytest.importorskip("matplotlib", reason="matplotlib is the reference here")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

REFERENCE = json.loads(
    (Path(__file__).parent / "data" / "plot" / "reference.json").read_text(encoding="utf-8")
)
LIMITS = sorted({tuple(lim) for fig in REFERENCE.values() for lim in fig["limits"]})
OWN = [(-1.0, 1.0), (0.0, 3.3), (-7.7, 8.1), (-40.0, 35.0), (2.5, 6.2), (-0.9, 12.0), (95, 130)]


def _matplotlib(lo: float, hi: float) -> tuple[list[float], list[str]]:
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    ax.set_xlim(lo, hi)
    values = [v for v in ax.xaxis.get_major_locator()() if lo - 1e-9 <= v <= hi + 1e-9]
    return values, ax.xaxis.get_major_formatter().format_ticks(values)


@pytest.mark.parametrize(("lo", "hi"), LIMITS + OWN)
def test_ticks_and_numbers_are_matplotlibs(lo, hi):
    values, numbers = _matplotlib(lo, hi)
    ours = svgaxes.ticks(lo, hi)
    assert np.allclose(ours, values, rtol=0, atol=1e-9)
    step = ours[1] - ours[0]
    assert [svgaxes.number(v, step) for v in ours] == numbers
