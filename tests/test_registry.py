"""Every shape of the registry goes through every path — the command, --json in every mode,
a worked document in every format, a reflection off it, a scene traced and drawn, and an
answer to it checked — so a new shape that skips a step fails here."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
import sympy as sp
from hostile_support import invoke

from solver import api, registry
from solver.check import check_solution
from solver.check.feedback import sentences
from solver.core.vector import Vec3
from solver.render.documents import render_document, solution_item
from solver.scene import parse_scene, trace_scene
from solver.scene.picture import render

SHAPES = list(registry.SHAPES)


@pytest.mark.parametrize("kind", SHAPES)
def test_the_command_solves_the_shapes_own_example(kind):
    k = registry.SHAPES[kind]
    result = invoke([kind, "--ray", k.ray, f"--{kind}", k.example, "--plain"])
    assert result.exit_code == 0, result.output
    assert result.stdout.splitlines()[0].startswith("Where does the ray") or kind == "box"


@pytest.mark.parametrize("kind", SHAPES)
@pytest.mark.parametrize("mode", ["exact", "float", "adaptive"])
def test_json_gives_the_models_facts_in_every_mode(kind, mode):
    k = registry.SHAPES[kind]
    result = invoke([kind, "--ray", k.ray, f"--{kind}", k.example, "--json", "--mode", mode])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert out["kind"] == kind
    assert out["ray"] in ("hits", "behind", "misses", "starts-on", "starts-inside")
    assert isinstance(out["crossings"], list) and out["steps"]
    exact = api.solve_text(kind, ray=k.ray, **{kind: k.example}).result.crossings
    assert out["ray"] == exact.fate()
    assert [c["where"] for c in out["crossings"]] == [c.where.value for c in exact]


@pytest.mark.parametrize("kind", SHAPES)
@pytest.mark.parametrize("fmt", ["md", "tex", "html"])
def test_a_worked_document_in_every_format(kind, fmt):
    k = registry.SHAPES[kind]
    solution = api.solve_text(kind, ray=k.ray, **{kind: k.example})
    text = render_document([solution_item(solution)], fmt, diagrams=False)
    assert "P(" in text or "P\\left(" in text or "<math" in text
    assert len(text) > 500


@pytest.mark.parametrize("kind", SHAPES)
def test_the_reflect_command_takes_it_as_the_mirror(kind):
    k = registry.SHAPES[kind]
    result = invoke(["reflect", "--ray", k.ray, k.option, k.example, "--json"])
    assert result.exit_code == 0, result.output
    exact = api.solve_text("reflect", ray=k.ray, **{kind: k.example}).result
    out = json.loads(result.stdout)
    assert out["status"] == exact.status
    assert out["reflected"] == (
        None if exact.reflected is None else [str(c) for c in exact.reflected]
    )


@pytest.mark.parametrize("kind", SHAPES)
def test_a_ray_reflects_off_it(kind):
    k = registry.SHAPES[kind]
    solution = api.solve_text("reflect", ray=k.ray, **{kind: k.example})
    assert solution.kind == f"reflect-{kind}"
    r = solution.result
    first = api.solve_text(kind, ray=k.ray, **{kind: k.example}).result.crossings.first_hit
    assert (r.status == "reflected") == (first is not None)
    if first is not None:
        assert r.hit.point == first.point
        assert r.normal == registry.SHAPES[kind].shape.normal_at(
            api.read(kind, k.example), first.point, first.part
        )


@pytest.mark.parametrize("kind", SHAPES)
def test_a_scene_holds_it_traced_exactly_and_drawn(kind):
    k = registry.SHAPES[kind]
    text = f"""
ray = "{k.ray}"
[camera]
eye = "(0, 3, 12)"
look_at = "(0, 0, 0)"
[[light]]
position = "(4, 6, 6)"
[[object]]
name = "it"
{kind} = "{k.example}"
"""
    sc = parse_scene(text)
    traced = trace_scene(sc)
    first = api.solve_text(kind, ray=k.ray, **{kind: k.example}).result.crossings.next
    assert (traced.segments[0].hit is not None) == (first is not None)
    if first is not None:
        assert traced.segments[0].t == first.t
    picture = render(sc, (16, 12))
    assert picture.shape == (12, 16, 3)


def _labels(dg) -> set[str]:
    """The picture's labels, a label moved onto two lines read as one."""
    return {" ".join(m.lines) for m in dg.picture.marks if m.role == "label"}


def _not_blank(png: bytes) -> float:
    """The share of the PNG's pixels that are not white."""
    import io

    from matplotlib.image import imread

    rgb = imread(io.BytesIO(png), format="png")[..., :3]
    return float((rgb.min(-1) < 0.9).mean())


def _draws_the_outline(dg, out) -> None:
    """Each edge and patch border of the shape's outline is a line of the picture (a path of
    the SVG where the view projects it), and each wireframe and patch is drawn."""
    import numpy as np

    from solver.render.svgview import camera

    assert out.edges or out.wires or out.patches
    lines = [p.points[0] for p in dg.drawing.of("line")]
    paths = [m.points for m in dg.picture.marks if m.kind == "path" and m.role == "edge"]
    borders = [p.border for p in out.patches if p.border is not None]
    cam = camera(dg.view, len(dg.picture.heading))
    for edge in (*out.edges, *borders):
        assert any(line.shape == edge.shape and np.allclose(line, edge) for line in lines)
        assert any(path.shape == (len(edge), 2) and np.allclose(path, cam(edge)) for path in paths)
    roles = [p.role for p in dg.drawing.parts]
    assert roles.count("wire") >= len(out.wires)
    assert roles.count("surface") >= len(out.patches)


def _shown(value) -> str:
    from solver.printing import fmt

    return fmt(value, "unicode")


@pytest.mark.parametrize("kind", SHAPES)
def test_a_picture_of_it_shows_the_shape_and_every_crossing(kind):
    pytest.importorskip("matplotlib")
    from solver.render import plot

    k = registry.SHAPES[kind]
    solution = api.solve_text(kind, ray=k.ray, **{kind: k.example})
    found = solution.result.crossings
    assert found.items  # each example meets its shape
    dg = plot.diagram(solution)
    assert {f"t = {_shown(c.t)}: {_shown(c.point)}" for c in found} | {"P₀"} <= _labels(dg)
    _draws_the_outline(dg, api.read(kind, k.example).outline(solution.problem["ray"], found))
    png = plot.solution_png(solution)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert _not_blank(png) > 0.02


@pytest.mark.parametrize("kind", SHAPES)
def test_a_picture_of_a_reflection_off_it(kind):
    pytest.importorskip("matplotlib")
    from solver.render import plot

    k = registry.SHAPES[kind]
    solution = api.solve_text("reflect", ray=k.ray, **{kind: k.example})
    r = solution.result
    dg = plot.diagram(solution)
    hit = f"t = {_shown(r.hit.t)}: {_shown(r.hit.point)}"
    assert {hit, f"n = {_shown(r.normal)}", f"R = {_shown(r.reflected)}"} <= _labels(dg)
    shape, ray = api.read(kind, k.example), solution.problem["ray"]
    _draws_the_outline(dg, shape.outline(ray, shape.crossings(ray)))
    assert _not_blank(plot.solution_png(solution)) > 0.02


@pytest.mark.parametrize("kind", SHAPES)
def test_a_document_embeds_its_picture(kind):
    pytest.importorskip("matplotlib")
    import base64
    import re

    k = registry.SHAPES[kind]
    solution = api.solve_text(kind, ray=k.ray, **{kind: k.example})
    md = render_document([solution_item(solution)], "md", diagrams=True)
    (data,) = re.findall(r"\(data:image/png;base64,([A-Za-z0-9+/=]+)\)", md)
    assert base64.b64decode(data)[:8] == b"\x89PNG\r\n\x1a\n"
    html = render_document([solution_item(solution)], "html", diagrams=True)
    assert html.count('<svg xmlns="http://www.w3.org/2000/svg"') == 1
    assert html.count('role="img" aria-labelledby="') == 1


def _right_answer(crossings) -> str:
    """The answer the crossings give, as a student writes it: the points the ray meets ahead
    of its start, in order of t (a box's entry then exit), or no intersection."""
    ahead = [c.point for c in crossings.items if c.ahead]
    if not ahead:
        return "no intersection"
    return ", ".join("(" + ", ".join(sp.sstr(x) for x in p) + ")" for p in ahead)


def _reversed_ray(text: str) -> str:
    """The same ray turned round: its line meets the shape only behind its start, or never."""
    ray = api.read("ray", text)
    o, v = ray.origin, ray.direction
    return f"({', '.join(sp.sstr(x) for x in o)}) + t({', '.join(sp.sstr(-x) for x in v)})"


@pytest.mark.parametrize("kind", SHAPES)
def test_the_checker_marks_the_shapes_own_example_from_its_crossings(kind):
    k = registry.SHAPES[kind]
    solution = api.solve_text(kind, ray=k.ray, **{kind: k.example})
    found = solution.result.crossings
    right = check_solution(solution, _right_answer(found))
    assert (right.score, right.codes) == (1, [])
    first = found.first_hit
    assert first is not None  # the registry's example ray meets its shape
    wrong = first.point + Vec3(1, 0, 0)
    given = "(" + ", ".join(sp.sstr(x) for x in wrong) + ")"
    answer = _right_answer(found).replace(_right_answer(replace(found, items=(first,))), given, 1)
    v = check_solution(solution, answer)
    assert v.score < 1 and "coordinate" in v.codes
    assert f"In {given} the x-coordinate is wrong" in " ".join(sentences(v, "ascii"))


@pytest.mark.parametrize("kind", SHAPES)
def test_the_checker_says_no_intersection_for_a_ray_that_misses_each_shape(kind):
    k = registry.SHAPES[kind]
    away = _reversed_ray(k.ray)
    solution = api.solve_text(kind, ray=away, **{kind: k.example})
    assert solution.result.crossings.first_hit is None
    for answer in ("no intersection", "misses", "no hit"):
        v = check_solution(solution, answer)
        assert (v.score, v.codes) == (1, []), answer
    v = check_solution(solution, "(100, 100, 100)")  # a point the ray never reaches
    assert v.score == 0 and v.codes


@pytest.mark.parametrize("kind", SHAPES)
def test_the_checker_marks_a_reflection_off_each_shape(kind):
    k = registry.SHAPES[kind]
    solution = api.solve_text("reflect", ray=k.ray, **{kind: k.example})
    r = solution.result
    point = "(" + ", ".join(sp.sstr(x) for x in r.hit.point) + ")"
    big_r = "(" + ", ".join(sp.sstr(x) for x in r.reflected) + ")"
    assert check_solution(solution, f"{point}, R = {big_r}").score == 1
    flipped = "(" + ", ".join(sp.sstr(-x) for x in r.reflected) + ")"
    v = check_solution(solution, f"{point}, R = {flipped}")
    assert (v.score, v.codes) == (sp.Rational(1, 2), ["reflected-sign"])
