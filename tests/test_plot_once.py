"""A diagram is projected and written by raysolve itself: an SVG loads no matplotlib, a PNG is
the same picture painted once, and the eye chosen by the vectorised scoring is exactly the eye
the one-by-one scoring chooses."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from solver import catalogue
from solver.practice import practice_set
from solver.render import plotview
from solver.render.plotparts import Drawing, _Scene, draw


def test_an_svg_loads_no_matplotlib():
    code = (
        "import sys\n"
        "from solver import catalogue\n"
        "from solver.render import plot\n"
        "svg = plot.solution_svg(catalogue.get('sphere-example').solve())\n"
        "print(len(svg) > 1000, sorted(m for m in sys.modules if m.startswith('matplotlib')))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout == "True []\n"


@pytest.mark.parametrize("ex_id", ["plane-example", "box-example-2", "reflect-sphere-example-1"])
def test_a_png_is_painted_once_from_the_same_picture(ex_id, monkeypatch):
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    from solver.render import plot

    count = {"n": 0}
    original = Figure.draw

    def counted(self, renderer):
        count["n"] += 1
        return original(self, renderer)

    monkeypatch.setattr(Figure, "draw", counted)
    png = plot.solution_png(catalogue.get(ex_id).solve())
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 1000
    assert count["n"] == 1


def _scene(solution) -> tuple[_Scene, float]:
    scene = _Scene()
    draw(Drawing(), scene, solution)
    pts = np.array(scene.points)
    size = 2 * max(float((pts.max(0) - pts.min(0)).max()) / 2 * 1.1, 1.0)
    return scene, size


def _solutions():
    sols = [catalogue.get(i).solve() for i in catalogue.catalogue()]
    for kind in ("plane", "box", "sphere", "reflect", "reflect-sphere"):
        sols += [e.solve() for e in practice_set(kind, "hard", 3, 3)]
    return sols


def test_the_vectorised_view_is_the_one_by_one_view():
    for solution in _solutions():
        scene, size = _scene(solution)
        one_by_one = max(
            plotview._CANDIDATES,
            key=lambda ea, sc=scene: plotview._score(plotview._eye(*ea), ea[0], sc, size),
        )
        assert plotview._view(scene, size) == one_by_one
        exact = [
            plotview._score(plotview._eye(*ea), ea[0], scene, size) for ea in plotview._CANDIDATES
        ]
        assert np.allclose(plotview._scores(scene, size), exact, rtol=0, atol=1e-12)
