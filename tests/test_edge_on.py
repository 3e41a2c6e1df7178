"""A ray that lies in a surface: a triangle met edge-on, a cylinder's side met along a line.

The line and the ray are told apart as everywhere: where the line runs in the surface (the
stretch of t), where the ray itself reaches it, and what the float and adaptive modes say.
"""

from __future__ import annotations

import sympy as sp

from solver.api import solve_text
from solver.core.crossings import Event, Line, Start
from solver.core.vector import Vec3
from solver.modes import mode_info
from solver.printing import fmt
from solver.words import step_sentence

TRI = "(0, 0, 0), (1, 0, 0), (0, 1, 0)"
CAPPED = "from (0, 0, 0) to (0, 2, 0) radius 1"
R = sp.Rational


def last(solution) -> str:
    """The working's last sentence, as the terminal prints it."""
    return step_sentence(solution.derivation.steps[-1], lambda v: fmt(v, "unicode"))


def test_a_ray_in_a_triangles_plane_runs_across_it_between_two_edges():
    s = solve_text("triangle", ray="(-1, 1/10, 0) + t(1, 0, 0)", triangle=TRI)
    found = s.result.crossings
    assert (found.line, found.along) == (Line.ALONG, (1, R(19, 10)))
    assert [(c.t, c.point, c.event) for c in found.items] == [
        (1, Vec3(0, R(1, 10), 0), Event.TOUCH),
        (R(19, 10), Vec3(R(9, 10), R(1, 10), 0), Event.TOUCH),
    ]
    assert s.result.status == "along"
    assert last(s) == (
        "The ray itself reaches its surface at (0, 1/10, 0), when t = 1, and runs along it "
        "until (9/10, 1/10, 0), when t = 19/10."
    )


def test_a_ray_in_a_triangles_plane_from_inside_behind_or_past_it():
    inside = solve_text("triangle", ray="(1/2, 1/10, 0) + t(1, 0, 0)", triangle=TRI)
    assert last(inside) == (
        "The ray starts on its surface, at (1/2, 1/10, 0) (t = 0), and runs along it until it "
        "leaves it at (9/10, 1/10, 0), when t = 2/5."
    )
    behind = solve_text("triangle", ray="(2, 1/10, 0) + t(1, 0, 0)", triangle=TRI)
    assert behind.result.crossings.along == (-2, R(-11, 10))
    assert behind.result.first_hit is None
    past = solve_text("triangle", ray="(1, 1, 0) + t(1, -1, 0)", triangle=TRI)
    assert (past.result.crossings.line, past.result.status) == (Line.MISSES, "outside")
    assert [st.key for st in past.derivation.steps][-2:] == [
        "triangle-in-plane-outside",
        "ray-misses",
    ]
    corner = solve_text("triangle", ray="(-1, 1, 0) + t(1, 0, 0)", triangle=TRI)
    assert corner.result.crossings.along == (1, 1)
    assert [c.point for c in corner.result.crossings.items] == [Vec3(0, 1, 0)]
    assert last(corner) == "The ray itself meets it first at (0, 1, 0), when t = 1."
    assert corner.derivation.steps[-2].key == "triangle-in-plane-corner"
    edge = solve_text("triangle", ray="(-1, 2, 0) + t(1, -1, 0)", triangle=TRI)
    assert edge.result.crossings.along == (1, 2)  # along the edge BC, from C to B


def test_float_and_adaptive_do_not_call_an_edge_on_triangle_parallel():
    texts = {"ray": "(-1, 1/10, 0) + t(1, 0, 0)", "triangle": TRI}
    fl = solve_text("triangle", mode="float", **texts)
    assert fl.result.crossings.line is Line.LIES_IN
    assert last(fl).startswith("The line lies in its plane, edge-on: float64 does not follow it")
    ad = solve_text("triangle", mode="adaptive", **texts)
    assert mode_info(ad)["reason"] == "parallel" and ad.result.crossings.line is Line.ALONG
    off = solve_text("triangle", mode="adaptive", ray="(-1, 1/10, 1) + t(1, 0, 0)", triangle=TRI)
    assert mode_info(off)["fell_back"] is False and off.result.crossings.line is Line.PARALLEL


def test_a_ray_on_a_cylinders_side_runs_along_it_from_rim_to_rim():
    s = solve_text("cylinder", ray="(1, -1, 0) + t(0, 1, 0)", cylinder=CAPPED)
    found = s.result.crossings
    assert (found.line, found.along, found.start) == (Line.ALONG, (1, 3), Start.OUTSIDE)
    assert [(c.t, c.point, c.part) for c in found.items] == [
        (1, Vec3(1, 0, 0), ("side", "base")),
        (3, Vec3(1, 2, 0), ("side", "top")),
    ]
    assert s.result.status == "along"
    keys = [st.key for st in s.derivation.steps]
    assert "cylinder-parallel-on" in keys and "cylinder-parallel-inside" not in keys
    assert last(s) == (
        "The ray itself reaches its surface at (1, 0, 0), when t = 1, and runs along it until "
        "(1, 2, 0), when t = 3."
    )
    on = solve_text("cylinder", ray="(1, 1, 0) + t(0, 1, 0)", cylinder=CAPPED)
    assert on.result.crossings.start is Start.ON
    assert last(on) == (
        "The ray starts on its surface, at (1, 1, 0) (t = 0), and runs along it until it "
        "leaves it at (1, 2, 0), when t = 1."
    )


def test_a_ray_on_an_infinite_tube_runs_along_it_for_ever():
    s = solve_text("cylinder", ray="(0, 0, 2) + t(0, 1, 0)", cylinder="x^2 + z^2 = 4")
    found = s.result.crossings
    assert (found.line, found.along, found.items) == (Line.ALONG, (-sp.oo, sp.oo), ())
    assert last(s) == (
        "The ray starts on its surface, at (0, 0, 2) (t = 0), and runs along it for every t ≥ 0."
    )
    inside = solve_text("cylinder", ray="(0, 0, 1) + t(0, 1, 0)", cylinder="x^2 + z^2 = 4")
    assert inside.result.status == "parallel"
    assert "cylinder-parallel-inside" in [st.key for st in inside.derivation.steps]


def test_a_ray_in_a_caps_plane_runs_across_the_disc_from_rim_to_rim():
    s = solve_text("cylinder", ray="(0, 0, 0) + t(1, 0, 0)", cylinder=CAPPED)
    found = s.result.crossings
    assert (found.line, found.along, found.start) == (Line.ALONG, (-1, 1), Start.ON)
    assert [(c.point, c.part) for c in found.items] == [
        (Vec3(-1, 0, 0), ("side", "base")),
        (Vec3(1, 0, 0), ("side", "base")),
    ]
    assert "cylinder-in-cap" in [st.key for st in s.derivation.steps]
    assert found.fate() == "starts-on"
    ad = solve_text("cylinder", mode="adaptive", ray="(0, 0, 0) + t(1, 0, 0)", cylinder=CAPPED)
    assert mode_info(ad)["fell_back"] is True and ad.result.crossings.along == (-1, 1)
    mid = solve_text("cylinder", mode="adaptive", ray="(0, 1, 0) + t(1, 0, 0)", cylinder=CAPPED)
    assert mode_info(mid)["fell_back"] is False  # off the caps' planes: certain as before


def test_a_stretch_that_ends_where_the_ray_starts_leaves_nothing_ahead():
    for kind, ray, shape in [
        ("triangle", "(1, 0, 0) + t(1, 0, 0)", TRI),
        ("cylinder", "(1, 2, 0) + t(0, 1, 0)", CAPPED),
    ]:
        s = solve_text(kind, ray=ray, **{kind: shape})
        start = ray.split(" + ")[0]
        assert last(s) == (
            f"The ray starts on its surface, at {start} (t = 0), and meets it nowhere else ahead."
        )
    box = solve_text("box", ray="(2, 0, 0) + t(1, 0, 0)", box="(0,0,0) to (2,2,2)")
    assert [st.key for st in box.derivation.steps][-1] == "box-starts-on-leaving"


def test_the_json_and_the_practice_answer_read_a_stretch_as_the_working_does():
    from solver.practice.summary import answer_text

    s = solve_text("triangle", ray="(1/4, 1/4, 0) + t(1, 0, 0)", triangle=TRI)
    assert s.result.crossings.fate() == "starts-on"
    assert answer_text(s) == (
        "Answer: the ray starts on the triangle, at (1/4, 1/4, 0), and runs along its surface "
        "until it leaves it at (3/4, 1/4, 0) (t = 1/2)."
    )
    tube = solve_text("cylinder", ray="(0, 0, 2) + t(0, 1, 0)", cylinder="x^2 + z^2 = 4")
    assert answer_text(tube) == (
        "Answer: the ray starts on the cylinder, at (0, 0, 2), and runs along its surface for "
        "every t ≥ 0."
    )
    edge = solve_text("box", ray="(1, 0, 0) + t(1, 0, 0)", box="(0,0,0) to (2,2,2)")
    assert answer_text(edge) == (
        "Answer: the ray starts on the surface of the box and runs along it, leaving it through "
        "x = 2 at (2, 0, 0) (t = 1)."
    )


def test_adaptive_leaves_a_ray_along_an_infinite_tubes_axis_to_the_exact_engine():
    for ray in ("(0, 0, 0) + t(0, 1, 0)", "(1, 0, 0) + t(0, 1, 0)"):
        ad = solve_text("cylinder", mode="adaptive", ray=ray, cylinder="x^2 + z^2 = 1")
        ex = solve_text("cylinder", ray=ray, cylinder="x^2 + z^2 = 1")
        assert mode_info(ad)["fell_back"] is True
        assert ad.result.crossings.start == ex.result.crossings.start


def test_float_mode_sees_a_line_lying_in_a_cylinders_side():
    tube = solve_text(
        "cylinder", mode="float", ray="(1, 0, -5) + t(0, 0, 1)", cylinder="x^2 + y^2 = 1"
    )
    found = tube.result.crossings
    assert (found.line, found.along, found.start) == (Line.ALONG, (-sp.oo, sp.oo), Start.ON)
    assert found.fate() == "starts-on"
    capped = solve_text("cylinder", mode="float", ray="(1, -1, 0) + t(0, 1, 0)", cylinder=CAPPED)
    found = capped.result.crossings
    assert (found.line, found.start) == (Line.ALONG, Start.OUTSIDE)
    assert tuple(float(t) for t in found.along) == (1.0, 3.0)
    assert found.fate() == "hits"
