"""Every shape of the registry goes through every path — the command, --json in every mode,
a worked document in every format, a reflection off it, and a scene traced and drawn — so a
new shape that skips a step fails here."""

from __future__ import annotations

import json

import pytest
from hostile_support import invoke

from solver import api, registry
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
