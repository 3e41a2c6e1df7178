"""The diagrams: one for every kind of problem in the catalogue, as PNG and SVG."""

from __future__ import annotations

import io

import pytest

pytest.importorskip("matplotlib", reason="matplotlib is not installed (pip install '.[plot]')")

from solver import catalogue  # noqa: E402
from solver.fileout import OutputExists  # noqa: E402
from solver.render import plot  # noqa: E402
from solver.render.documents import save_plot  # noqa: E402


@pytest.mark.parametrize("ex_id", list(catalogue.catalogue()))
def test_every_exercise_has_a_picture(ex_id):
    buf = io.BytesIO()
    plot.plot_solution(catalogue.get(ex_id).solve(), buf, fmt="png")
    assert buf.getvalue()[:8] == b"\x89PNG\r\n\x1a\n"


def test_labels_axes_and_view():
    sol = catalogue.get("sphere-example").solve()
    fig = plot.figure(sol)
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()) == ("x", "y", "z")
    texts = {t.get_text() for t in ax.texts}
    assert {"t = 1: (−2, 1, 0)", "t = 2: (−1, 2, 0)", "P₀"} <= texts
    # the first hit (−2, 1, 0) is on the side of the sphere that faces the eye
    eye = plot._eye(ax.elev, ax.azim)
    assert eye @ [-2, 1, 0] > 0


def test_reflection_shows_normal_and_reflected_ray():
    fig = plot.figure(catalogue.get("reflect-sphere-example-1").solve())
    texts = {t.get_text() for t in fig.axes[0].texts}
    assert "R = (1/√3, −1/√3, −1/√3)" in texts and "n = (1, 0, 0)" in texts
    assert "t = 1: (4, 0, 0)" in texts


def test_svg_is_inline_ready_and_deterministic():
    sol = catalogue.get("plane-example").solve()
    a, b = plot.solution_svg(sol), plot.solution_svg(sol)
    assert a.startswith("<svg ") and "<?xml" not in a and a == b


def test_save_plot_picks_the_format_and_never_overwrites(tmp_path):
    sol = catalogue.get("box-example-1").solve()
    save_plot(sol, tmp_path / "p.svg")
    assert (tmp_path / "p.svg").read_text().lstrip().startswith("<?xml")
    with pytest.raises(OutputExists):
        save_plot(sol, tmp_path / "p.svg")
    save_plot(sol, tmp_path / "p.svg", force=True)
    with pytest.raises(Exception, match="needs a .png or .svg"):
        save_plot(sol, tmp_path / "p.gif")
