"""The pictures of a cylinder and a triangle, from their own cases: the points labelled with
their exact values, a cap's crossings as well as the side's, a triangle's normal, and a ray
that misses a triangle drawn with no point found."""

from __future__ import annotations

from solver import api
from solver.render import plot


def _labels(solution) -> set[str]:
    return {p.text for p in plot.diagram(solution).drawing.of("label")}


def _dashed(solution) -> int:
    """How many dashed lines the picture has (the ray behind its start)."""
    return sum(p.dashed for p in plot.diagram(solution).drawing.of("line"))


CAPPED = "from (0, 0, 0) to (0, 2, 0) radius 1"


def test_a_cylinder_met_on_its_side():
    sol = api.solve_text("cylinder", ray="(-5, 1, 0) + t(1, 0, 0)", cylinder=CAPPED)
    assert _labels(sol) == {"P₀", "t = 4: (−1, 1, 0)", "t = 6: (1, 1, 0)"}
    assert _dashed(sol) == 0


def test_a_cylinder_met_through_its_caps():
    sol = api.solve_text("cylinder", ray="(0, -3, 1/2) + t(0, 1, 0)", cylinder=CAPPED)
    assert [c.part for c in sol.result.crossings] == [("base",), ("top",)]
    assert _labels(sol) == {"P₀", "t = 3: (0, 0, 1/2)", "t = 5: (0, 2, 1/2)"}


def test_a_ray_from_inside_an_infinite_cylinder_shows_the_crossing_behind_it():
    sol = api.solve_text("cylinder", ray="(0, 0, 0) + t(2, 0, 0)", cylinder="x^2 + z^2 = 9")
    assert _labels(sol) == {"P₀", "t = −3/2: (−3, 0, 0)", "t = 3/2: (3, 0, 0)"}
    assert _dashed(sol) == 1


def test_a_triangle_hit_shows_the_point_and_its_normal():
    sol = api.solve_text(
        "triangle", ray="(0, 0, 0) + t(1, 1, 1)", triangle="(1, 0, 0), (0, 1, 0), (0, 0, 1)"
    )
    assert _labels(sol) == {"P₀", "t = 1/3: (1/3, 1/3, 1/3)", "n = (1, 1, 1)"}


def test_a_triangle_missed_shows_no_point():
    sol = api.solve_text(
        "triangle", ray="(2, 2, 5) + t(0, 0, -1)", triangle="(1, 0, 0), (0, 1, 0), (0, 0, 1)"
    )
    assert sol.result.status == "outside"
    assert _labels(sol) == {"P₀", "n = (1, 1, 1)"}
    lines = plot.diagram(sol).drawing.of("line")
    assert {p.role for p in lines} >= {"edge", "ray"}  # the triangle's edges and the ray


def test_a_reflection_off_a_cylinder_shows_the_normal_and_r():
    sol = api.solve_text("reflect", ray="(-5, 1, 0) + t(1, 0, 0)", cylinder=CAPPED)
    assert _labels(sol) == {"P₀", "t = 4: (−1, 1, 0)", "n = (−1, 0, 0)", "R = (−1, 0, 0)"}
