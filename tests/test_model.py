"""One model of where a ray meets a shape: the facts decided once (Crossings), and every path
agreeing where they used to disagree — a mirror cube's edge, a light at the hit point, the
critical angle — and the float modes never solving exactly first."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp

from solver import api, registry
from solver.core import Box, Cylinder, Plane, Ray, Sphere, Triangle, Vec3
from solver.core.crossings import Event, Line, Start, Where
from solver.scene import parse_scene, trace_pixel, trace_ray
from solver.scene.picture import render_rgb8
from solver.scene.png import to_rgb8
from solver.scene.trace import trace

R = sp.Rational
MODES = ("exact", "float", "adaptive")


def facts(found):
    return [(c.t, c.where, c.event) for c in found], found.line, found.start, found.fate()


# --- the crossings of each shape, classified once ---------------------------------------


def test_plane_crossing_behind_the_start_is_the_lines_not_the_rays():
    found = Plane((0, 0, 1), 0, 3).crossings(Ray((0, 0, 5), (0, 0, 1)))
    assert facts(found) == ([(-2, Where.BEHIND, Event.BACK)], Line.MEETS, None, "behind")
    assert found.first_hit is None and found.next is None


def test_plane_parallel_and_lying_in_it():
    assert Plane((0, 0, 1)).crossings(Ray((0, 0, 1), (1, 0, 0))).fate() == "parallel"
    assert Plane((0, 0, 1)).crossings(Ray((0, 0, 0), (1, 0, 0))).fate() == "lies-in"


def test_box_behind_inside_on_an_edge_and_along_a_face():
    box = Box((0, 0, 0), (2, 2, 2))
    behind = box.crossings(Ray((5, 5, 5), (1, 1, 1)))
    assert facts(behind) == (
        [(-5, Where.BEHIND, Event.ENTER), (-3, Where.BEHIND, Event.LEAVE)],
        Line.MEETS,
        Start.OUTSIDE,
        "behind",
    )
    inside = box.crossings(Ray((1, 1, 1), (1, 0, 0)))
    assert inside.fate() == "starts-inside" and inside.first_hit.t == 1
    edge = box.crossings(Ray((2, 2, 1), (1, 1, 0)))  # starts on an edge and leaves at once
    assert facts(edge)[1:] == (Line.MEETS, Start.ON, "starts-on")
    assert edge.next is None and [f.name for f in edge.at_start.part] == ["x", "y"]
    along = box.crossings(Ray((-1, 0, 0), (1, 0, 0)))  # slides along the edge y = z = 0
    assert along.line is Line.ALONG and [c.t for c in along] == [1, 3]
    assert [c.event for c in along] == [Event.TOUCH, Event.TOUCH]
    corner = box.crossings(Ray((-1, -1, -1), (1, 1, -1)))  # touches the corner (0, 0, −2)? no:
    assert corner.line is Line.MISSES


def test_box_touch_at_an_edge_and_at_a_corner_names_the_faces():
    box = Box((0, 0, -2), (5, 4, 0))
    touch = box.crossings(Ray((9, 0, 0), (-1, R(1, 2), R(-1, 2))))
    (c,) = touch.items
    assert c.event is Event.TOUCH and c.t == 4
    assert sorted((f.axis, f.value) for f in c.part) == [(0, 5), (2, -2)]
    corner = Box((0, 0, 0), (1, 1, 1)).crossings(Ray((2, 2, 0), (-1, -1, 1)))
    assert [len(x.part) for x in corner] == [3]  # meets only the corner (1, 1, 1)


def test_box_normal_rule_at_an_edge_and_a_corner():
    box = Box((0, 0, 0), (1, 1, 1))
    s2, s3 = sp.sqrt(2) / 2, sp.sqrt(3) / 3
    assert box.normal_at(Vec3(1, R(1, 2), 0)) == Vec3(s2, 0, -s2)
    assert box.normal_at(Vec3(1, 1, 1)) == Vec3(s3, s3, s3)
    assert box.normal_at(Vec3(R(1, 2), R(1, 2), 1)) == Vec3(0, 0, 1)


def test_sphere_starting_on_it_and_going_in_meets_it_next():
    found = Sphere((0, 0, 0), 4).crossings(Ray((2, 0, 0), (-1, 1, 0)))
    assert facts(found)[2:] == (Start.ON, "starts-on")
    assert found.at_start.t == 0 and found.next.t == 2 and found.next.point == Vec3(0, 2, 0)


def test_sphere_tangent_behind_and_inside():
    tangent = Sphere((0, 0, 0), 25).crossings(Ray((0, 0, 5), (1, 0, 0)))
    assert facts(tangent) == ([(0, Where.START, Event.TOUCH)], Line.MEETS, Start.ON, "starts-on")
    inside = Sphere((0, 0, 0), 1).crossings(Ray((0, 0, 0), (1, 0, 0)))
    assert inside.fate() == "starts-inside" and inside.first_hit.t == 1


def test_cylinder_and_triangle_have_crossings_too():
    cyl = Cylinder(Vec3(0, 0, 0), Vec3(0, 2, 0), 4, True)
    found = cyl.crossings(Ray((0, 5, 0), (1, -4, 0)))
    assert [(c.t, c.part, c.event) for c in found] == [
        (R(3, 4), ("top",), Event.ENTER),
        (R(5, 4), ("base",), Event.LEAVE),
    ]
    tri = Triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0))
    assert tri.crossings(Ray((R(1, 4), R(1, 4), 5), (0, 0, -1))).fate() == "hits"
    assert tri.crossings(Ray((1, 1, 5), (0, 0, -1))).fate() == "misses"


# --- the modes: the shape computes in the mode's arithmetic; nothing is solved twice -------


# a problem of each kind whose every decision the bounds can certify (no tie, no zero)
CLEAR = {
    "plane": ("(1, 0, 0) + t(1, 0, -2)", "x + 2y - z - 3 = 0"),
    "box": ("(1, 3, 5) + t(1/2, 1, -1)", "x=0, x=5, y=0, y=10, z=0, z=-3"),
    "sphere": ("(-3, 0, 0) + t(1, 1, 0)", "x^2 + y^2 + z^2 = 5"),
    "cylinder": ("(-5, 1, 0) + t(1, 0, 0)", "through (0, 0, 0) axis (0, 1, 0) radius 2"),
    "triangle": ("(1/4, 1/4, 5) + t(0, 0, -1)", "(0, 0, 0), (1, 0, 0), (0, 1, 0)"),
}


def test_every_shape_of_the_registry_has_a_clear_problem_here():
    assert set(CLEAR) == set(registry.SHAPES)


@pytest.mark.parametrize("kind", list(registry.SHAPES))
@pytest.mark.parametrize("mode", ["float", "adaptive"])
def test_a_float_mode_never_calls_the_exact_engine(kind, mode, monkeypatch):
    k = registry.SHAPES[kind]

    def boom(*args, **kw):
        raise AssertionError("solved exactly in a float mode")

    monkeypatch.setitem(registry.SHAPES, kind, dataclasses.replace(k, solve=boom))
    monkeypatch.setattr(k.shape, "crossings", boom)
    ray, shape = CLEAR[kind]
    solution = api.solve_text(kind, mode=mode, ray=ray, **{kind: shape})
    assert solution.derivation.steps[0].key == f"mode-{mode}"


@pytest.mark.parametrize("kind", list(registry.SHAPES))
def test_every_mode_reaches_the_same_facts(kind):
    ray, shape = CLEAR[kind]
    got = {m: api.solve_text(kind, mode=m, ray=ray, **{kind: shape}) for m in MODES}
    found = {m: s.result.crossings for m, s in got.items()}
    for m in ("float", "adaptive"):
        assert found[m].fate() == found["exact"].fate()
        assert [c.where for c in found[m]] == [c.where for c in found["exact"]]
        for a, b in zip(found[m], found["exact"], strict=True):
            assert abs(float(a.t) - float(b.t)) < 1e-12
            assert a.part == b.part


# --- scenes: the paths that used to disagree now agree --------------------------------------

EDGE = """
name = "mirror cube edge"
max_bounces = 2
background = [0.2, 0.4, 0.6]
[camera]
eye = "(1, 0, 1)"
look_at = "(0, 0, 0)"
up = "(0, 1, 0)"
width = 1
[[object]]
name = "cube"
box = "(-1, -1, -1) to (0, 1, 0)"
material = "mirror"
[[object]]
name = "floor"
plane = "x = 3"
colour = [0.9, 0.1, 0.1]
[[object]]
name = "wall"
plane = "z = 3"
colour = [0.1, 0.9, 0.1]
"""


def test_a_mirror_cube_edge_pixel_is_the_same_colour_in_render_and_trace_pixel():
    """The centre pixel's ray meets the cube exactly on its edge x = 0, z = 0: the normal is
    the two faces' normals added, made unit, in both paths, so it goes straight back."""
    sc = parse_scene(EDGE)
    picture = render_rgb8(sc, (3, 3))
    traced = trace_pixel(sc, 1, 1, (3, 3))
    first = traced.segments[0]
    assert first.hit.name == "cube" and first.point == Vec3(0, 0, 0)
    assert first.normal == Vec3(sp.sqrt(2) / 2, 0, sp.sqrt(2) / 2)
    assert traced.segments[1].direction == Vec3(sp.sqrt(2) / 2, 0, sp.sqrt(2) / 2)
    exact = to_rgb8(np.array([float(c) for c in traced.colour]))
    assert (picture[1, 1] == exact).all()
    floats = trace_pixel(sc, 1, 1, (3, 3), mode="float")
    assert [s.effect for s in floats.segments] == [s.effect for s in traced.segments]
    assert [s.hit.name for s in floats.segments] == [s.hit.name for s in traced.segments]
    # bounded floats cannot tell an edge from a face (the two slabs tie): the exact tracer decides
    adaptive = trace(sc, traced.segments[0].ray, "adaptive")
    assert adaptive.fallback.decision == "which face of a box the ray enters or leaves by"
    assert adaptive.colour == traced.colour
    assert "scene-normal-edge" in traced.derivation.keys()  # noqa: SIM118 (a list of keys)


LAMP_AT_POINT = """
ray = "(0, 5, 0) + t(0, -1, 0)"
ambient = 0.25
[[object]]
name = "ground"
plane = "y = 0"
[[light]]
name = "buried"
position = "(0, 0, 0)"
[[light]]
name = "sun"
position = "(0, 4, 3)"
"""


def test_a_light_at_the_hit_point_lights_nothing_in_every_mode_and_says_so():
    sc = parse_scene(LAMP_AT_POINT)
    colours = {}
    for mode in MODES:
        r = trace(sc, sc.ray, mode)
        colours[mode] = [float(c) for c in r.colour]
        shadows = r.segments[0].shadows
        assert [s.at_point for s in shadows] == [True, False]
        assert [s.cast for s in shadows] == [False, True]
    # the albedo 0.8 times (ambient 0.25 + the sun's cos θ = 4/5); the buried light adds none
    assert colours["exact"] == pytest.approx([0.8 * (0.25 + 0.8)] * 3)
    assert colours["float"] == pytest.approx(colours["exact"]) == colours["adaptive"]
    # adaptive: float64's bounds cannot tell, the 106-bit intervals can
    assert r.fallback is None and r.rung == "interval-106"
    assert [(rung, u.decision) for rung, u in r.ladder] == [
        ("float64", "whether a light is at the point it lights")
    ]
    assert "scene-light-at-point" in trace_ray(sc, sc.ray).derivation.keys()  # noqa: SIM118
