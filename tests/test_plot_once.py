"""A diagram is drawn once (laid out without drawing, then saved), and the eye chosen by the
vectorised scoring is exactly the eye the one-by-one scoring chooses."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("matplotlib", reason="matplotlib is not installed (pip install '.[plot]')")

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from solver import catalogue  # noqa: E402
from solver.practice import practice_set  # noqa: E402
from solver.render import plot, plotview  # noqa: E402
from solver.render.plotparts import _Scene, draw  # noqa: E402


@pytest.fixture
def draws(monkeypatch):
    """How many times a figure is drawn (rendered or not) while the test runs."""
    count = {"n": 0}
    original = Figure.draw

    def counted(self, renderer):
        count["n"] += 1
        return original(self, renderer)

    monkeypatch.setattr(Figure, "draw", counted)
    return count


@pytest.mark.parametrize("ex_id", ["plane-example", "box-example-2", "reflect-sphere-example-1"])
@pytest.mark.parametrize("save", [plot.solution_svg, plot.solution_png])
def test_each_picture_is_drawn_once(draws, ex_id, save):
    out = save(catalogue.get(ex_id).solve())
    assert len(out) > 1000
    assert draws["n"] == 1


def test_a_figure_is_laid_out_but_not_drawn(draws):
    fig = plot.figure(catalogue.get("sphere-example").solve())
    assert draws["n"] == 0
    assert fig.get_layout_engine() is None  # saving does not lay it out (and draw) again
    left, bottom = fig.subplotpars.left, fig.subplotpars.bottom
    assert (left, bottom) != (0.125, 0.11)  # matplotlib's defaults: the tight layout ran


def _scene(solution) -> tuple[_Scene, float]:
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d")
    scene = _Scene()
    draw(ax, scene, solution)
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
