"""The SVG diagrams have the geometry matplotlib's 3-D figures had: the same eye and cube, and
every line, wireframe, arrow, dot and shaded cell landing where matplotlib's own projection
(``proj3d.proj_transform`` with the axes' matrix) put it, up to the one scale and shift from
its coordinates to the picture's pixels. The reference is tests/data/plot/reference.json,
written by tests/data/plot/make_reference.py from the matplotlib figures before the SVG
drawing replaced them; the labels are the same texts."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from solver import api, catalogue, registry
from solver.render import plot
from solver.render.svgview import camera

REFERENCE = json.loads(
    (Path(__file__).parent / "data" / "plot" / "reference.json").read_text(encoding="utf-8")
)


def _solution(name: str):
    if name.startswith(("shape-", "reflect-")) and name.split("-", 1)[1] in registry.SHAPES:
        family, kind = name.split("-", 1)
        k = registry.SHAPES[kind]
        problem = kind if family == "shape" else "reflect"
        return api.solve_text(problem, ray=k.ray, **{kind: k.example})
    return catalogue.get(name).solve()


def _ours(dg) -> dict[str, list[np.ndarray]]:
    """Every point of the drawing in pixels, grouped as the reference groups matplotlib's."""
    cam = camera(dg.view)
    d = dg.drawing
    return {
        "lines": [cam(p.points[0]) for p in d.of("line")],
        "segments": [[cam(s) for s in p.points] for p in d.of("segments")],
        "points": [cam(p.points[0]) for p in d.of("dot")],
        "polygons": [[cam(f) for f in p.points] for p in d.of("polygons")],
    }


def _flat(group, depth: int) -> np.ndarray:
    items = group
    for _ in range(depth):
        items = [x for sub in items for x in sub]
    return np.array(items, dtype=float).reshape(-1, 2)


def test_the_reference_covers_every_kind_of_picture():
    names = set(REFERENCE)
    assert set(catalogue.catalogue()) <= names
    assert {f"shape-{k}" for k in registry.SHAPES} | {
        f"reflect-{k}" for k in registry.SHAPES
    } <= names


@pytest.mark.parametrize("name", sorted(REFERENCE))
def test_the_same_geometry_as_the_matplotlib_figure(name):
    ref = REFERENCE[name]
    dg = plot.diagram(_solution(name), titled=False)
    assert [dg.view.elev, dg.view.azim] == ref["view"]
    lo, hi = dg.view.mid - dg.view.half, dg.view.mid + dg.view.half
    assert np.allclose(np.stack([lo, hi], 1), ref["limits"], rtol=0, atol=1e-12)
    ours = _ours(dg)
    theirs: dict[str, list] = {k: ref[k] for k in ours}
    # the same parts, each with the same number of points
    assert [len(x) for x in ours["lines"]] == [len(x) for x in theirs["lines"]]
    assert [[len(s) for s in x] for x in ours["segments"]] == [
        [len(s) for s in x] for x in theirs["segments"]
    ]
    assert len(ours["points"]) == len(theirs["points"])
    assert [[len(f) for f in x] for x in ours["polygons"]] == [
        [len(f) for f in x] for x in theirs["polygons"]
    ]
    mine = np.concatenate(
        [_flat(ours["lines"], 1), _flat(ours["segments"], 2), _flat(ours["points"], 1)]
        + [_flat(ours["polygons"], 2)]
    )
    ref_pts = np.concatenate(
        [_flat(theirs["lines"], 1), _flat(theirs["segments"], 2), _flat(theirs["points"], 1)]
        + [_flat(theirs["polygons"], 2)]
    )
    # pixels = scale · matplotlib's (x, −y) + shift: one scale for both directions
    a = np.column_stack(
        [
            np.concatenate([ref_pts[:, 0], -ref_pts[:, 1]]),
            np.repeat([[1, 0], [0, 1]], len(ref_pts), 0),
        ]
    )
    b = np.concatenate([mine[:, 0], mine[:, 1]])
    (scale, dx, dy), *_ = np.linalg.lstsq(a, b, rcond=None)
    fitted = np.column_stack([scale * ref_pts[:, 0] + dx, -scale * ref_pts[:, 1] + dy])
    assert np.abs(fitted - mine).max() < 1e-3  # pixels (the reference is rounded to 1e-9)
    # and that scale and shift are matplotlib's figure's: its cube's middle where it was
    assert np.allclose(camera(dg.view)(dg.view.mid)[0], (286.62, 253.38), atol=0.01)
    labels = sorted(p.text for p in dg.drawing.of("label"))
    assert labels == ref["labels"]
