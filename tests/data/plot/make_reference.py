"""Writes reference.json: today's (matplotlib 3-D) diagrams' projected data, the golden arrays
that tests/test_plot_geometry.py compares the SVG drawing with.

It was run once, on the commit before the SVG drawing (3ea19d2, when solver.render.plot drew
with matplotlib's mplot3d); it needs that code to run again:

    git worktree add /tmp/old 3ea19d2 && cd /tmp/old && python tests/data/plot/make_reference.py

Each figure: the eye (elev, azim), the cube shown (limits), and every line, line collection
(wireframes, quivers), scatter point and polygon, its 3-D points projected by matplotlib's own
``proj3d.proj_transform`` with the axes' projection matrix: 2-D points, rounded to 1e-9.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
from mpl_toolkits.mplot3d import proj3d
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Path3DCollection, Poly3DCollection

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))

from solver import api, catalogue, registry  # noqa: E402
from solver.render import plot  # noqa: E402


def cases():
    for ex_id in catalogue.catalogue():
        yield ex_id, catalogue.get(ex_id).solve()
    for kind, k in registry.SHAPES.items():
        yield f"shape-{kind}", api.solve_text(kind, ray=k.ray, **{kind: k.example})
        yield f"reflect-{kind}", api.solve_text("reflect", ray=k.ray, **{kind: k.example})


def flat(xs, ys, zs, m) -> list[list[float]]:
    x, y, _ = proj3d.proj_transform(np.asarray(xs), np.asarray(ys), np.asarray(zs), m)
    return np.round(np.stack([x, y], 1), 9).tolist()


def record(solution) -> dict:
    fig = plot.figure(solution, titled=False)
    ax = fig.axes[0]
    m = ax.get_proj()
    out = {
        "view": [ax.elev, ax.azim],
        "limits": [list(ax.get_xlim()), list(ax.get_ylim()), list(ax.get_zlim())],
        "lines": [flat(*line.get_data_3d(), m) for line in ax.get_lines()],
        "segments": [],
        "points": [],
        "polygons": [],
        "labels": sorted(" ".join(t.get_text().split()) for t in ax.texts),
    }
    for c in ax.collections:
        if isinstance(c, Line3DCollection):
            out["segments"].append([flat(*np.asarray(s).T, m) for s in c._segments3d])
        elif isinstance(c, Path3DCollection):
            out["points"].append(flat(*c._offsets3d, m))
        elif isinstance(c, Poly3DCollection):
            faces = np.asarray(c._faces)  # n × k × 3
            out["polygons"].append([flat(*f.T, m) for f in faces])
    return out


def main() -> None:
    data = {name: record(sol) for name, sol in cases()}
    path = Path(__file__).with_name("reference.json")
    path.write_text(json.dumps(data, ensure_ascii=False, separators=(",", ":")) + "\n")
    print(path, path.stat().st_size, "bytes,", len(data), "figures")


if __name__ == "__main__":
    main()
