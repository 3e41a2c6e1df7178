"""The diagrams: one for every kind of problem in the catalogue, as PNG and SVG."""

from __future__ import annotations

import io

import pytest

pytest.importorskip("matplotlib", reason="matplotlib is not installed (pip install '.[plot]')")

from solver import catalogue  # noqa: E402
from solver.fileout import OutputExists  # noqa: E402
from solver.render import plot  # noqa: E402
from solver.render.documents import save_plot  # noqa: E402
from solver.render.svgview import box_of  # noqa: E402


@pytest.mark.parametrize("ex_id", list(catalogue.catalogue()))
def test_every_exercise_has_a_picture(ex_id):
    buf = io.BytesIO()
    plot.plot_solution(catalogue.get(ex_id).solve(), buf, fmt="png")
    assert buf.getvalue()[:8] == b"\x89PNG\r\n\x1a\n"


def _labels(solution, titled: bool = True) -> dict[str, str]:
    """The picture's labels as drawn (their lines joined), each with its anchor."""
    pic = plot.diagram(solution, titled).picture
    return {" ".join(m.lines): m.anchor for m in pic.marks if m.role == "label"}


def test_labels_axes_and_view():
    sol = catalogue.get("sphere-example").solve()
    dg = plot.diagram(sol)
    names = {m.lines[0] for m in dg.picture.marks if m.role == "axis-name"}
    assert names == {"x", "y", "z"}
    assert {"t = 1: (−2, 1, 0)", "t = 2: (−1, 2, 0)", "P₀"} <= set(_labels(sol))
    # the first hit (−2, 1, 0) is on the side of the sphere that faces the eye
    eye = plot._eye(dg.view.elev, dg.view.azim)
    assert eye @ [-2, 1, 0] > 0


def test_reflection_shows_normal_and_reflected_ray():
    texts = set(_labels(catalogue.get("reflect-sphere-example-1").solve()))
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
    save_plot(sol, tmp_path / "p.png")
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


LONG_LABELS = (
    "reflect-sphere-example-2",  # R = (−27/(19√14), −65/(19√14), −10/(19√14))
    "practice-sphere-hard-s2-4",  # t = √66/11 + 3: (−2 + √66/11, 1 + 3√66/11, 1 − √66/11)
    "practice-plane-hard-s3-6",  # t = (3 − 6√5)/19: (12√5/19 + 51/19, …)
    "practice-plane-hard-s3-2",
)


@pytest.mark.parametrize("ex_id", list(catalogue.catalogue()) + list(LONG_LABELS[1:]))
def test_labels_stay_inside_the_picture(ex_id):
    from solver.practice import lookup

    ex = lookup(ex_id) if ex_id.startswith("practice-") else catalogue.get(ex_id)
    for titled in (True, False):
        pic = plot.diagram(ex.solve(), titled=titled).picture
        for m in pic.marks:
            if m.role == "label":
                x0, y0, x1, y1 = box_of(m)
                assert x0 >= 0 and x1 <= pic.width and y0 >= 0 and y1 <= pic.height, (ex_id, m)


def test_a_long_label_goes_onto_two_lines_where_it_was():
    from solver.practice import lookup

    pic = plot.diagram(lookup("practice-sphere-hard-s2-4").solve()).picture
    (label,) = [m for m in pic.marks if m.role == "label" and m.lines[0].startswith("t = (33 +")]
    assert label.lines == ("t = (33 + √66)/11:", "((−22 + √66)/11, (11 + 3√66)/11, (11 − √66)/11)")
    assert label.anchor == "start"
    assert plot._two_lines("R = (1, 2, 3)") == "R =\n(1, 2, 3)"
    assert plot._two_lines("t = 4: (−2, −2, 7)") == "t = 4:\n(−2, −2, 7)"


@pytest.mark.parametrize("ex_id", list(catalogue.catalogue()))
def test_no_two_axes_along_one_line_of_the_screen(ex_id):
    # seen from straight along an axis, two axes' ticks pile up on one line (as x and z did
    # in plane-exercise-1 and box-exercise)
    view = plot.diagram(catalogue.get(ex_id).solve()).view
    right, up = plot._screen(plot._eye(view.elev, view.azim))
    assert plot._axes_overlap(right, up) == 0.0, (view.elev, view.azim)


def test_several_pictures_in_one_page_share_no_id():
    import re
    from collections import Counter

    from solver.render.documents import exercise_item, render_document

    ids = ("plane-example", "box-example-2", "sphere-example")
    page = render_document([exercise_item(catalogue.get(i)) for i in ids], "html")
    assert page.count("<svg ") == 3
    defined = Counter(re.findall(r'\bid="([^"]+)"', page))
    assert [k for k, n in defined.items() if n > 1] == []
    refs = {r for refs in re.findall(r'aria-labelledby="([^"]+)"', page) for r in refs.split()}
    assert len(refs) == 6 and refs <= set(defined)


def _meet(a, b) -> bool:
    return not (a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1])


@pytest.mark.parametrize("ex_id", list(catalogue.catalogue()) + list(LONG_LABELS[1:]))
def test_no_label_covers_another(ex_id):
    """reflect-sphere-example-2's R label, brought back inside the picture on the other side of
    its arrow, lay over 't = 4: (−2, −2, 7)': a label that meets one placed before it moves a
    line at a time, with a thin line back to its point."""
    from solver.practice import lookup

    ex = lookup(ex_id) if ex_id.startswith("practice-") else catalogue.get(ex_id)
    for titled in (True, False):
        pic = plot.diagram(ex.solve(), titled=titled).picture
        boxes = [box_of(m) for m in pic.marks if m.role == "label"]
        assert not [(a, b) for i, a in enumerate(boxes) for b in boxes[:i] if _meet(a, b)], ex_id


def test_a_moved_label_has_a_line_back_to_its_point():
    pic = plot.diagram(catalogue.get("reflect-sphere-example-2").solve()).picture
    (leader,) = [m for m in pic.marks if m.role == "leader"]
    (label,) = [m for m in pic.marks if m.role == "label" and m.lines[0].startswith("R =")]
    x0, y0, x1, y1 = box_of(label)
    end = leader.points[-1]
    assert x0 <= end[0] <= x1 and y0 <= end[1] <= y1


def test_a_title_breaks_between_words_never_inside_a_formula():
    from solver.render.svgview import heading_lines

    assert heading_lines(
        "Where does the ray P = (2, 10, 15) + t(−1, −3, −2) hit the mirror sphere"
        " x² + y² + z² = 57, and how is it reflected?"
    ) == (
        "Where does the ray P = (2, 10, 15) + t(−1, −3, −2) hit the mirror sphere",
        "x² + y² + z² = 57, and how is it reflected?",
    )
    assert heading_lines(
        "Does the ray P = (9, 0, 0) + t(−1, 1/2, −1/2) meet the box"
        " 0 ≤ x ≤ 5, 0 ≤ y ≤ 4, −2 ≤ z ≤ 0?"
    ) == (
        "Does the ray P = (9, 0, 0) + t(−1, 1/2, −1/2) meet the box 0 ≤ x ≤ 5,",
        "0 ≤ y ≤ 4, −2 ≤ z ≤ 0?",
    )
    assert heading_lines("a (" + "1, " * 40 + "2) b", 20) == ("a", "(" + "1, " * 40 + "2)", "b")
