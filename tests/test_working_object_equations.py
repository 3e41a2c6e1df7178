"""A shape's own equation in x, y, z, written in a working, is judged against the surfaces the
shape lies on (``surface_equations`` in its own module): a cylinder's side and caps, a
triangle's plane; it was 'mixes a vector and a number' for any shape but a plane or a sphere."""

from __future__ import annotations

import pytest

from solver import api
from solver.check.working import check_working

CYLINDER = {"ray": "(-4, 1, -1) + t(2, 0, 1)", "cylinder": "from (0,0,0) to (0,0,4) radius 2"}
CAP = "z = 4 is the plane of a surface of the cylinder (a cap, or its own plane)."
TRIANGLE = {"ray": "(2, 2, 2) + t(-1, -1, -1)", "triangle": "(1, 0, 0), (0, 2, 0), (0, 0, 3)"}


@pytest.mark.parametrize(
    ("kind", "fields", "line", "verdict", "why"),
    [
        ("cylinder", CYLINDER, "x^2 + y^2 = 4", "follows", None),
        ("cylinder", CYLINDER, "z = 4", "follows", CAP),
        ("cylinder", CYLINDER, "x^2 + y^2 = 9", "wrong", None),
        ("triangle", TRIANGLE, "6x + 3y + 2z = 6", "follows", None),
        ("triangle", TRIANGLE, "the plane is 6x + 3y + 2z - 6 = 0", "follows", None),
        ("triangle", TRIANGLE, "6x + 3y + 2z = 5", "wrong", None),
    ],
)  # fmt: skip
def test_a_shapes_own_equation_is_judged(kind, fields, line, verdict, why):
    check = check_working(api.solve_text(kind, **fields), line + "\n")
    assert check.lines[0].verdict == verdict
    if why is not None:
        assert check.lines[0].why() == why


def test_a_triangle_working_through_its_plane_equation_reaches_the_right_answer():
    text = "6x + 3y + 2z = 6\n6(2 - t) + 3(2 - t) + 2(2 - t) = 6\n22 - 11t = 6\nt = 16/11\n"
    check = check_working(api.solve_text("triangle", **TRIANGLE), text + "P = (6/11, 6/11, 6/11)\n")
    assert [c.verdict for c in check.lines] == ["follows"] * 5
    assert check.answer.correct and check.exit_code == 0
