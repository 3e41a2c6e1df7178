"""Every diagram's SVG is readable: parsed as XML, it has a <title> naming the problem and a
<desc> saying in words what is drawn (the ray, where it meets the shape, the normal, R), both
named by aria-labelledby, and every label, tick number and axis name is a <text>."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from solver import api, catalogue, registry
from solver.printing import fmt
from solver.render import plot
from solver.words import title

NS = {"svg": "http://www.w3.org/2000/svg"}


def _show(value) -> str:
    return fmt(value, "unicode")


def _parse(svg: str) -> ET.Element:
    root = ET.fromstring(svg)
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    return root


def _texts(root: ET.Element) -> list[str]:
    """Each <text>'s words, its lines (tspans) joined by a space."""
    return [" ".join("".join(t.itertext()).split()) for t in root.iter(f"{{{NS['svg']}}}text")]


def _cases():
    for ex_id in catalogue.catalogue():
        yield ex_id, catalogue.get(ex_id).solve()
    for kind, k in registry.SHAPES.items():
        yield f"shape-{kind}", api.solve_text(kind, ray=k.ray, **{kind: k.example})
        yield f"reflect-{kind}", api.solve_text("reflect", ray=k.ray, **{kind: k.example})


CASES = dict(_cases())


@pytest.mark.parametrize("name", list(CASES))
def test_every_svg_has_a_title_a_desc_and_its_labels_as_text(name):
    solution = CASES[name]
    root = _parse(plot.solution_svg(solution, titled=False))
    t, d = root.find("svg:title", NS), root.find("svg:desc", NS)
    assert t.text == "Diagram: " + title(solution.derivation, _show)
    assert root.get("role") == "img"
    assert root.get("aria-labelledby") == f"{t.get('id')} {d.get('id')}"
    desc = d.text
    texts = _texts(root)
    assert {"x", "y", "z"} <= set(texts)
    drawn = {p.text for p in plot.diagram(solution, titled=False).drawing.of("label")}
    assert drawn and drawn <= set(texts)  # every label of the picture is a <text>
    r = solution.result
    crossings = getattr(r, "crossings", None)
    reflected = getattr(r, "reflected", None)
    if crossings is not None and reflected is not None:  # a reflection: where the light meets it
        first = crossings.first_hit
        assert f"at t = {_show(first.t)}, the point {_show(first.point)};" in desc
    elif crossings is not None:  # a shape: the ray, and each crossing in words and as a label
        ray = solution.problem["ray"]
        assert f"P₀ = {_show(ray.origin)} and runs along v = {_show(ray.direction)}." in desc
        for c in crossings:
            assert f"at t = {_show(c.t)}, the point {_show(c.point)}." in desc
            assert f"t = {_show(c.t)}: {_show(c.point)}" in texts
        if not crossings.items:
            assert "It does not meet the" in desc
    if reflected is not None:  # a reflection: n and R, said and labelled
        assert f"R = {_show(r.reflected)}" in desc and f"R = {_show(r.reflected)}" in texts
        assert f"n = {_show(r.normal)}" in desc and f"n = {_show(r.normal)}" in texts


def test_a_sphere_is_described_exactly():
    root = _parse(plot.solution_svg(catalogue.get("sphere-example").solve()))
    assert root.find("svg:desc", NS).text == (
        "The ray starts at P₀ = (−3, 0, 0) and runs along v = (1, 1, 0). "
        "It enters the sphere at t = 1, the point (−2, 1, 0). "
        "It leaves the sphere at t = 2, the point (−1, 2, 0)."
    )
    # titled: the question over the picture, as a text too
    assert "Where does the ray P = (−3, 0, 0) + t(1, 1, 0) meet the sphere" in " ".join(
        _texts(root)
    )


def test_a_crossing_behind_the_start_and_a_miss_are_said():
    behind = api.solve_text("cylinder", ray="(0, 0, 0) + t(2, 0, 0)", cylinder="x^2 + z^2 = 9")
    desc = _parse(plot.solution_svg(behind)).find("svg:desc", NS).text
    assert "It leaves the cylinder at t = 3/2, the point (3, 0, 0)." in desc
    assert "behind the ray's start" in desc
    missed = api.solve_text(
        "triangle", ray="(2, 2, 5) + t(0, 0, -1)", triangle="(1, 0, 0), (0, 1, 0), (0, 0, 1)"
    )
    desc = _parse(plot.solution_svg(missed)).find("svg:desc", NS).text
    assert "It does not meet the triangle." in desc
    assert "The triangle's normal n = (1, 1, 1) is drawn as an arrow." in desc


def test_a_mirror_and_a_normal_are_said():
    mirror = catalogue.get("reflect-example").solve()
    desc = _parse(plot.solution_svg(mirror)).find("svg:desc", NS).text
    r = mirror.result
    assert desc == (
        f"Light along v = {_show(mirror.problem['direction'])} meets a mirror whose normal is "
        f"n = {_show(r.normal)}, and leaves along R = {_show(r.reflected)}."
    )
    normal = catalogue.get("normal-example-1").solve()
    desc = _parse(plot.solution_svg(normal)).find("svg:desc", NS).text
    assert desc.startswith(f"The point {_show(normal.result.point)} on the sphere, and the unit")


def test_a_standalone_svg_file_is_xml_with_its_declaration():
    svg = plot.solution_svg(catalogue.get("box-example-1").solve(), standalone=True)
    assert svg.startswith('<?xml version="1.0" encoding="utf-8"?>\n<svg ')
    _parse(svg.split("\n", 1)[1])


@pytest.mark.parametrize(
    ("kind", "ray", "inputs", "said"),
    [
        ("plane", "(0, 0, 0) + t(1, 0, 0)", {"plane": "z = 0"}, "It lies in the plane:"),
        ("plane", "(0, 0, 1) + t(1, 0, 0)", {"plane": "z = 0"}, "It runs parallel to the plane"),
        (
            "box",
            "(0, 0, 0) + t(1, 0, 0)",
            {"box": "0 <= x <= 1, 0 <= y <= 1, 0 <= z <= 1"},
            "along",
        ),
        ("cylinder", "(0, 1, 0) + t(0, 0, 1)", {"cylinder": "x^2 + y^2 = 1"}, "along"),
        ("sphere", "(0, 0, 5) + t(1, 0, 0)", {"sphere": "x^2 + y^2 + z^2 = 1"}, "does not meet"),
    ],
)
def test_how_the_whole_line_meets_the_shape_is_said(kind, ray, inputs, said):
    solution = api.solve_text(kind, ray=ray, **inputs)
    desc = _parse(plot.solution_svg(solution)).find("svg:desc", NS).text
    expected = {
        "along": f"It runs along the surface of the {kind} for a stretch.",
        "does not meet": f"It does not meet the {kind}.",
    }.get(said, said)
    assert expected in desc
    assert ("does not meet" in desc) == (said == "does not meet")  # never "misses" wrongly
