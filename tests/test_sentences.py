"""Every sentence true: the working of a corpus of edge problems — a crossing behind the start,
at it, ahead; parallel, in the plane; tangent, edge, corner, along a face; starting inside or
on the surface — for every kind and every mode, read against the JSON's facts. A sentence that
says what the ray does must agree with what the model says the ray does."""

from __future__ import annotations

import json

import pytest
from hostile_support import invoke

PLANE = "z = 3"
BOX = "(0,0,0) to (2,2,2)"
SPHERE = "x^2 + y^2 + z^2 = 4"
CYLINDER = "from (0, 0, 0) to (0, 2, 0) radius 1"
TRIANGLE = "(0, 0, 0), (1, 0, 0), (0, 1, 0)"

CORPUS = [
    ("plane", PLANE, "(0, 0, 0) + t(0, 0, 1)", "hits"),
    ("plane", PLANE, "(0, 0, 5) + t(0, 0, 1)", "behind"),
    ("plane", PLANE, "(0, 0, 3) + t(0, 0, 1)", "starts-on"),
    ("plane", PLANE, "(0, 0, 0) + t(1, 0, 0)", "parallel"),
    ("plane", PLANE, "(0, 0, 3) + t(1, 0, 0)", "lies-in"),
    ("box", BOX, "(-1, 1, 1) + t(1, 0, 0)", "hits"),
    ("box", BOX, "(5, 5, 5) + t(1, 1, 1)", "behind"),
    ("box", BOX, "(1, 1, 1) + t(1, 0, 0)", "starts-inside"),
    ("box", BOX, "(0, 1, 1) + t(1, 0, 0)", "starts-on"),
    ("box", BOX, "(2, 2, 1) + t(1, 1, 0)", "starts-on"),
    ("box", BOX, "(-1, 1, 1) + t(1, 1, 0)", "hits"),  # touches the edge x = 0, y = 2
    ("box", BOX, "(3, 3, 1) + t(-1, -1, 1)", "hits"),  # touches the corner (2, 2, 2)
    ("box", BOX, "(3, 3, -1) + t(1, 1, -1)", "behind"),  # a corner behind the start
    ("box", BOX, "(-1, 0, 0) + t(1, 0, 0)", "hits"),  # slides along the edge y = z = 0
    ("box", BOX, "(-1, 1, 0) + t(1, 0, 0)", "hits"),  # slides along the face z = 0
    ("box", BOX, "(1, 0, 0) + t(1, 0, 0)", "starts-on"),  # on that edge, sliding
    ("box", BOX, "(5, 1, 1) + t(0, 1, 0)", "misses"),
    ("box", BOX, "(5, 5, 5) + t(1, 0, 0)", "misses"),
    ("sphere", SPHERE, "(-3, 0, 0) + t(1, 0, 0)", "hits"),
    ("sphere", SPHERE, "(3, 0, 0) + t(1, 0, 0)", "behind"),
    ("sphere", SPHERE, "(0, 0, 0) + t(1, 0, 0)", "starts-inside"),
    ("sphere", SPHERE, "(2, 0, 0) + t(-1, 1, 0)", "starts-on"),
    ("sphere", SPHERE, "(2, 0, 0) + t(1, 0, 0)", "starts-on"),
    ("sphere", SPHERE, "(-3, 2, 0) + t(1, 0, 0)", "hits"),  # tangent ahead
    ("sphere", SPHERE, "(3, 2, 0) + t(1, 0, 0)", "behind"),  # tangent behind
    ("sphere", SPHERE, "(0, 2, 0) + t(1, 0, 0)", "starts-on"),  # tangent at the start
    ("sphere", SPHERE, "(-3, 3, 0) + t(1, 0, 0)", "misses"),
    ("cylinder", CYLINDER, "(-3, 1, 0) + t(1, 0, 0)", "hits"),
    ("cylinder", CYLINDER, "(3, 1, 0) + t(1, 0, 0)", "behind"),
    ("cylinder", CYLINDER, "(0, 1, 0) + t(1, 0, 0)", "starts-inside"),
    ("cylinder", CYLINDER, "(-3, 5, 0) + t(1, 0, 0)", "misses"),
    ("cylinder", CYLINDER, "(0, 5, 0) + t(0, -1, 0)", "hits"),  # through both caps
    ("triangle", TRIANGLE, "(1/4, 1/4, 5) + t(0, 0, -1)", "hits"),
    ("triangle", TRIANGLE, "(1/4, 1/4, -5) + t(0, 0, -1)", "behind"),
    ("triangle", TRIANGLE, "(1, 1, 5) + t(0, 0, -1)", "misses"),
    ("triangle", TRIANGLE, "(0, 0, 1) + t(1, 0, 0)", "parallel"),
    ("triangle", TRIANGLE, "(1/4, 1/4, 0) + t(0, 0, 1)", "starts-on"),
]

# the steps that say what the ray itself does, and the fates each may be said of
SAYS = {
    "plane-ahead": {"hits"},
    "plane-at-start": {"starts-on"},
    "plane-behind-start": {"behind"},
    "plane-parallel": {"parallel"},
    "plane-contained": {"lies-in"},
    "box-ahead": {"hits"},
    "box-along-ahead": {"hits"},
    "box-touch-ahead": {"hits"},
    "box-behind-start": {"behind"},
    "box-touch-behind": {"behind"},
    "box-starts-inside": {"starts-inside"},
    "box-starts-on-going-in": {"starts-on"},
    "box-starts-on-leaving": {"starts-on"},
    "box-starts-on-along": {"starts-on"},
    "box-touch-start": {"starts-on"},
    "box-miss": {"misses"},
    "box-miss-slab": {"misses"},
    "box-misses": {"misses"},
    "sphere-first": {"hits"},
    "sphere-tangent": {"hits"},
    "sphere-behind-start": {"behind"},
    "sphere-tangent-behind": {"behind"},
    "sphere-starts-inside": {"starts-inside"},
    "sphere-starts-on-going-in": {"starts-on"},
    "sphere-starts-on-leaving": {"starts-on"},
    "sphere-tangent-start": {"starts-on"},
    "sphere-disc-miss": {"misses"},
    "sphere-misses": {"misses"},
    "ray-hits": {"hits"},
    "ray-behind": {"behind"},
    "ray-starts-inside": {"starts-inside"},
    "ray-starts-on": {"starts-on"},
    "ray-starts-on-next": {"starts-on"},
    "ray-misses": {"misses"},
    "ray-parallel": {"parallel"},
    "ray-lies-in": {"lies-in"},
}
# sentences that say the ray (not the line) reaches the shape, and ones that say it does not
REACHES = ("the ray itself meets", "the ray itself touches", "the ray itself reaches")
NEVER = ("the ray itself does not", "the ray itself never", "so neither does the ray")


def _ids(case):
    return f"{case[0]} {case[2]}"


@pytest.mark.parametrize("mode", ["exact", "float", "adaptive"])
@pytest.mark.parametrize("case", CORPUS, ids=[_ids(c) for c in CORPUS])
def test_every_sentence_agrees_with_the_facts(case, mode):
    kind, shape, ray, fate = case
    result = invoke([kind, "--ray", ray, f"--{kind}", shape, "--json", "--mode", mode])
    assert result.exit_code == 0, result.output
    out = json.loads(result.stdout)
    assert out["ray"] == fate
    said = [s["key"] for s in out["steps"] if s["key"] in SAYS]
    assert said, f"no sentence says what the ray does: {[s['key'] for s in out['steps']]}"
    for key in said:
        assert fate in SAYS[key], f"{key} said of a ray that {fate}"
    text = " ".join(s["text"] for s in out["steps"])
    reached = out["first_hit"] is not None
    for phrase in REACHES:
        assert reached or phrase not in text, phrase
    for phrase in NEVER:
        assert not reached or phrase not in text, phrase
    side = [s["key"] for s in out["steps"] if s["key"].startswith(("plane-side", "plane-line"))]
    for key in side:  # the side is the ray's only when the ray gets there
        assert key.startswith("plane-side") == reached


@pytest.mark.parametrize(
    ("ray", "words"),
    [
        ("(-1, 1, 1) + t(1, 1, 0)", "the edge where x = 0 and y = 2 meet"),
        ("(3, 3, 1) + t(-1, -1, 1)", "the corner where x = 2, y = 2 and z = 2 meet"),
    ],
)
def test_a_touch_says_whether_it_is_an_edge_or_a_corner(ray, words):
    result = invoke(["box", "--ray", ray, "--box", BOX, "--plain"])
    assert words in " ".join(result.stdout.split())
