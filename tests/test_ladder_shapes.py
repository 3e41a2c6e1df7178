"""Adaptive's interval rungs for capped cylinders, boxes and triangles: their case analysis is
written once (solver/core/shapes/cases.py) over an arithmetic, so run in sympy it is the exact
engine's (checked here over random near-degenerate problems), and run in intervals a case it
decides is the exact one. Rims, corners, edges, far thin shapes and far scenes are decided by
an interval rung where float64's bounds cannot decide them."""

from __future__ import annotations

import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_adaptive_ladder import effects, ends, glass
from test_float_uncertain_props import box_problems, check, cylinder_problems, triangle_problems

from solver.core import Ray, Vec3
from solver.core import intervals as ci
from solver.core.crossings import Line, Start
from solver.core.exact import sign
from solver.core.shapes import cases
from solver.core.shapes.box import Box
from solver.core.shapes.cylinder import Cylinder
from solver.core.shapes.triangle import Triangle
from solver.modes import found_in, mode_info, shape_part, solve_in_mode
from solver.problems import solve_exact
from solver.scene import parse_scene, trace_ray
from solver.scene.trace import trace, trace_intervals
from solver.scene.tracer import Unsure

R = sp.Rational
SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
DRUM = Cylinder(Vec3(0, 0, 0), Vec3(0, 1, 0), 1, True)
CUBE = Box(Vec3(0, 0, 0), Vec3(1, 1, 1))


def same_as_exact(kind: str, problem: dict) -> None:
    """The case analysis in sympy gives the exact engine's line, parts, events and t."""
    shape, ray = problem[kind], problem["ray"]
    exact = solve_exact(kind, problem).result.crossings
    ar = cases.ExactArith()
    try:
        run = getattr(cases, kind)  # the case analysis of this shape, in sympy
        line, items = run(ar, shape, ar.vec(ray.origin), ar.vec(ray.direction))
    except cases.Lying as err:  # the exact engine's lying-in branch
        if str(err) == "cap-plane":
            assert shape.analyse(ray).in_cap_plane(shape) is not None, (problem, exact)
        else:
            assert exact.line in (Line.ALONG, Line.MISSES), (problem, exact)
        return
    except cases.Undecided as err:  # inside a tube along its axis: the start is exact's to say
        assert (str(err), exact.line, exact.start) == ("parallel", Line.MISSES, Start.INSIDE)
        return
    assert line is exact.line, (problem, exact)
    got = [(frozenset(shape_part(shape, bits)), event) for _, bits, event in items]
    assert got == [(frozenset(c.part), c.event) for c in exact.items], (problem, exact)
    for (t, _, _), c in zip(items, exact.items, strict=True):
        assert sp.N(t - c.t, 40) == 0 or abs(sp.N(t - c.t, 40)) < 1e-35


@SETTINGS
@given(cylinder_problems())
def test_the_cylinder_cases_in_sympy_are_the_exact_engine(problem):
    same_as_exact(*problem)


@SETTINGS
@given(box_problems())
def test_the_box_cases_in_sympy_are_the_exact_engine(problem):
    same_as_exact(*problem)


@SETTINGS
@given(triangle_problems())
def test_the_triangle_cases_in_sympy_are_the_exact_engine(problem):
    same_as_exact(*problem)


def float_rung(kind: str, problem: dict) -> bool:
    """float64's bounds cannot decide the problem."""
    shape, ray = problem[kind], problem["ray"]
    return found_in(shape, ray, "adaptive")[0] is None


def rung(kind: str, problem: dict) -> str:
    info = mode_info(solve_in_mode(kind, problem, "adaptive"))
    return "exact" if info["fell_back"] else info.get("rung", "float64")


def test_a_rim_is_decided_by_intervals_as_one_crossing_on_side_and_cap():
    """The issue's rim: float64 cannot tell side from top at t = 1; the 106-bit intervals
    compute (P − A)·u − u·u as an exact 0, so it is the rim, one crossing, as exact has it."""
    problem = {"ray": Ray(Vec3(0, 2, 2), Vec3(0, -1, -1)), "cylinder": DRUM}
    got = solve_in_mode("cylinder", problem, "adaptive")
    assert mode_info(got)["rung"] == "interval-106"
    assert [(float(c.t), c.part) for c in got.result.crossings] == [
        (1.0, ("side", "top")),
        (2.0, ("base",)),
    ]
    check("cylinder", problem)


def test_a_corner_and_an_edge_of_a_box_are_decided_by_intervals():
    corner = {"ray": Ray(Vec3(2, 2, 2), Vec3(-1, -1, -1)), "box": CUBE}
    edge = {"ray": Ray(Vec3(2, 2, R(1, 2)), Vec3(-1, -1, 0)), "box": CUBE}
    for problem, faces in ((corner, 3), (edge, 2)):
        got = solve_in_mode("box", problem, "adaptive")
        assert mode_info(got)["rung"] == "interval-106"
        assert len(got.result.crossings.items[0].part) == faces
        check("box", problem)


def test_a_triangle_corner_is_decided_by_intervals():
    tri = Triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0))
    problem = {"ray": Ray(Vec3(1, 0, 1), Vec3(0, 0, -1)), "triangle": tri}
    got = solve_in_mode("triangle", problem, "adaptive")
    assert mode_info(got)["rung"] == "interval-106"
    assert [(float(c.t), c.event) for c in got.result.crossings] == [(1.0, "front")]
    check("triangle", problem)


def test_lying_in_goes_to_exact_at_once():
    """A line in a cap's plane or in a box's face: a stretch, the exact engine's, not retried at
    every precision."""
    cap = {"ray": Ray(Vec3(-2, 1, 0), Vec3(1, 0, 0)), "cylinder": DRUM}
    face = {"ray": Ray(Vec3(2, 0, 1), Vec3(-1, 1, 0)), "box": CUBE}
    for kind, problem in (("cylinder", cap), ("box", face)):
        assert rung(kind, problem) == "exact"
        assert solve_in_mode(kind, problem, "adaptive").result.crossings.line is Line.ALONG


def test_far_thin_shapes_are_decided_by_intervals_and_agree_with_exact():
    """A drum, a box and a triangle of size 10⁻³ at 10⁸, met 10⁻²⁰ from a rim or an edge:
    float64's bounds cannot decide; an interval rung does, with exact's answer."""
    far, near = 10**8, R(1, 1000) - R(1, 10**20)
    drum = Cylinder(Vec3(far, 0, 0), Vec3(0, R(1, 1000), 0), R(1, 10**6), True)
    box = Box(Vec3(far, 0, 0), Vec3(far + R(1, 1000), R(1, 1000), R(1, 1000)))
    tri = Triangle(Vec3(far, 0, 0), Vec3(far, R(1, 1000), 0), Vec3(far, 0, R(1, 1000)))
    problems = [
        ("cylinder", Ray(Vec3(0, 0, 0), Vec3(far, R(1, 1000), near)), drum),
        ("box", Ray(Vec3(0, 0, 0), Vec3(far, near, R(1, 2000))), box),
        ("triangle", Ray(Vec3(0, 0, 0), Vec3(far, near / 2, R(1, 2000))), tri),
    ]
    assert all(float_rung(kind, {"ray": ray, kind: shape}) for kind, ray, shape in problems)
    problems = [(kind, {"ray": ray, kind: shape}) for kind, ray, shape in problems]
    for kind, problem in problems:
        assert rung(kind, problem).startswith("interval-"), kind
        check(kind, problem)


def scene(obj: str, material: str) -> str:
    extra = '\nior = 1.5\nfresnel = "schlick"' if material == "glass" else ""
    return f"""
max_bounces = 3
background = [0.2, 0.2, 0.3]
ray = "(0.3, 0.4, -6) + t(0.01, 0.02, 1)"
[[object]]
name = "thing"
{obj}
material = "{material}"{extra}
[[object]]
name = "floor"
plane = "y = -3"
[[light]]
position = "(0, 5, -5)"
"""


OBJECTS = {
    "drum": 'cylinder = { from = "(0, -1, 0)", to = "(0, 1, 0)", radius = "1" }',
    "box": 'box = "(-1, -1, -1) to (1, 1, 1)"',
    "triangle": 'triangle = ["(-2, -2, 0)", "(2, -2, 0)", "(0, 2, 0)"]',
}


def test_the_interval_rung_takes_the_exact_path_through_drums_boxes_and_triangles():
    for name, obj in OBJECTS.items():
        for material in ("mirror", "glass", "matte"):
            sc = parse_scene(scene(obj, material))
            got = trace_intervals(sc, sc.ray, 106)
            exact = trace_ray(sc, sc.ray, "exact")
            assert effects(got) == effects(exact), (name, material)
            assert effects(got)[0][0] == "thing"
            for a, b in zip(got.colour, exact.colour, strict=True):
                assert abs(a - float(b)) <= 2.0**-40 * max(1.0, float(b)), (name, material)


def test_a_far_glass_drum_is_answered_by_the_106_bit_rung():
    """The glass tube at 10⁴ that float64 cannot certify, capped as a drum (the ray meets its
    side between the caps): the 106-bit rung decides it, the same path and colour as the tube's
    (which test_adaptive_ladder checks against the exact tracer)."""
    tube = glass("tube", "10000", "0.0001", "0.0000000025", 1)
    drum = tube.replace(
        'through = "(10000, 0, 0)", axis = "(0, 1, 0)"',
        'from = "(10000, -1, 0)", to = "(10000, 1, 0)"',
    )
    assert "from = " in drum
    tubes, drums = (parse_scene(t) for t in (tube, drum))
    got = trace(drums, drums.ray, "adaptive")
    assert got.rung == "interval-106" and [(r, e.code) for r, e in got.ladder] == [
        ("float64", "tir")
    ]
    want = trace(tubes, tubes.ray, "adaptive")
    assert effects(got) == effects(want)
    assert got.colour == want.colour


def test_a_far_glass_drum_at_ten_to_the_eight_with_four_bounces():
    far = glass("tube", "100000000", "0.001", "0.000000000005", 4).replace(
        'through = "(100000000, 0, 0)", axis = "(0, 1, 0)"',
        'from = "(100000000, -1, 0)", to = "(100000000, 1, 0)"',
    )
    sc = parse_scene(far)
    got = trace(sc, sc.ray, "adaptive")
    assert got.rung == "interval-106"
    assert got.segments[0].t == 99999999.99913397  # the tube's entry: its side, between the caps
    assert sum(s.effect == "fresnel-split" for s in got.segments) >= 3


def test_the_interval_forms_name_their_undecided_decisions():
    with ci.at(106):
        form = ci.form(DRUM)
        tenth = Ray(Vec3(0, R(11, 10), R(11, 10)), Vec3(0, -1, -1))  # a rim in tenths
        o, d = ci.vec(tenth.origin), ci.vec(tenth.direction)
        try:
            form.line(o, d)
        except ci.Unsure as err:
            assert str(err) == "rim"
        else:
            raise AssertionError("a rim in tenths is no binary fraction: undecided")
    assert rung("cylinder", {"ray": tenth, "cylinder": DRUM}) == "exact"


def interval_facts(kind: str, problem: dict, left: int = 0, shift=0):
    """The interval form's crossings at 106 bits as (t interval, part, event), or None where
    it cannot decide; with ``left``, the tracer's form from a start on that part."""
    shape, ray = problem[kind], problem["ray"]
    with ci.at(106):
        form = ci.form(shape)
        o, d = ci.vec(ray.origin), ci.vec(ray.direction)
        try:
            if left:
                return [
                    (t, frozenset(shape_part(shape, b)), None)
                    for t, b in form.hits(o, d, True, left)
                ]
            line, items = form.line(o, d)
        except ci.Unsure:
            return None
        return line, [(t, frozenset(shape_part(shape, b)), e) for t, b, e in items]


def holds(t, value) -> bool:
    """The interval holds the exact value (decided exactly)."""
    lo, hi = ends(t)
    return sign(value - lo) >= 0 and sign(hi - value) >= 0


def decided_as_exact(kind: str, problem: dict) -> None:
    exact = solve_exact(kind, problem).result.crossings
    got = interval_facts(kind, problem)
    if got is None:
        return
    line, items = got
    assert line is exact.line, (problem, exact)
    assert [(p, e) for _, p, e in items] == [(frozenset(c.part), c.event) for c in exact.items]
    for (t, _, _), c in zip(items, exact.items, strict=True):
        assert holds(t, c.t), (problem, c.t)
    # from each exact crossing, leaving that part: the other crossings, at t less that one's
    shape, ray = problem[kind], problem["ray"]
    for c in exact.items:
        if not shape.solid or exact.line is not Line.MEETS:
            break
        bits = shape.part_code(c.part)
        moved = {"ray": Ray(c.point, ray.direction), kind: shape}
        rest = interval_facts(kind, moved, left=bits)
        if rest is None:
            continue
        others = [x for x in exact.items if x is not c]
        assert sorted(p for _, p, _ in rest) == sorted(frozenset(x.part) for x in others)
        for t, p, _ in rest:
            (x,) = [x for x in others if frozenset(x.part) == p]
            assert holds(t, x.t - c.t), (problem, c, x)


@SETTINGS
@given(cylinder_problems())
def test_the_cylinder_intervals_decide_as_exact_or_not_at_all(problem):
    decided_as_exact(*problem)


@SETTINGS
@given(box_problems())
def test_the_box_intervals_decide_as_exact_or_not_at_all(problem):
    decided_as_exact(*problem)


@SETTINGS
@given(triangle_problems())
def test_the_triangle_intervals_decide_as_exact_or_not_at_all(problem):
    decided_as_exact(*problem)


SCENE = """
max_bounces = 2
background = [0.2, 0.2, 0.3]
ray = "(0, 0, 9) + t(0, 0, -1)"
[[object]]
name = "thing"
{obj}
material = "{material}"
[[object]]
name = "floor"
plane = "y = -3"
[[light]]
position = "(0, 5, -5)"
"""


def _text(v: Vec3) -> str:
    return "(" + ", ".join(str(c) for c in v) + ")"


@st.composite
def scenes(draw):
    """A drum, a box or a triangle met near a rim, an edge or a corner (the hypothesis
    problems' rays), mirror or matte, over a floor with a light."""
    kind, problem = draw(st.sampled_from(["cylinder", "box", "triangle"]).flatmap(_problems))
    shape, ray = problem[kind], problem["ray"]
    if kind == "cylinder":
        if not shape.capped:
            shape = Cylinder(shape.point, shape.axis, shape.r2, True)
        top = shape.point + shape.axis
        obj = (
            f'cylinder = {{ from = "{_text(shape.point)}", to = "{_text(top)}", '
            f'radius = "{sp.sqrt(shape.r2)}" }}'
        )
    elif kind == "box":
        obj = f'box = "{_text(shape.lo)} to {_text(shape.hi)}"'
    else:
        obj = "triangle = [" + ", ".join(f'"{_text(p)}"' for p in shape.corners) + "]"
    material = draw(st.sampled_from(["mirror", "matte"]))
    return SCENE.format(obj=obj, material=material), ray


def _problems(kind: str):
    return {"cylinder": cylinder_problems, "box": box_problems, "triangle": triangle_problems}[
        kind
    ]()


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenes())
def test_a_scene_ray_the_interval_rung_certifies_takes_the_exact_path(drawn):
    text, ray = drawn
    sc = parse_scene(text)
    try:
        got = trace_intervals(sc, ray, 106)
    except Unsure:  # a decision the 106 bits cannot make: the next rung's
        return
    exact = trace_ray(sc, ray, "exact")
    assert effects(got) == effects(exact)
    for mine, theirs in zip(got.segments, exact.segments, strict=True):
        if theirs.hit is not None:
            assert mine.part is not None
            shape = theirs.hit.shape
            assert frozenset(shape_part(shape, int(mine.part))) == frozenset(theirs.part or ())
    for a, b in zip(got.colour, exact.colour, strict=True):
        assert abs(a - float(b)) <= 2.0**-40 * max(1.0, float(b))
