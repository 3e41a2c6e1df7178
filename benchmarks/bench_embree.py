"""Embree (through embreex) on triangulated spheres against raysolve's sphere kernels.

    pip install embreex numba      # neither is a dependency of raysolve
    python benchmarks/bench_embree.py [--rays 1000000] [--levels 1 3 5 7] [--repeats 5]

The workload is the bench's (``study.big_batch("sphere", …)``, seed 4): 10⁶ rays from origins
N(0, 5²) towards points N(0, 1), against the unit sphere at the origin. Embree intersects an
icosphere (vertices on the sphere, 20·4^level triangles) in float32, as it must; raysolve's
kernels intersect the sphere itself in float64. Rays per second are the best of ``--repeats``
runs with every path interleaved (``study.rays_per_second``); Embree's inputs are converted to
float32 and its BVH built before the timing (both favour Embree). Each path's t is the first
hit ahead (t ≥ 0), compared on a sample of 10⁴ rays with the exact reference of ``raysolve
bench`` (rational arithmetic, mpmath at 60 digits): the largest and the median relative error
where both hit, and the rays whose hit or miss differs from exact. A benchmark, not a test.
"""

# ruff: noqa: E741 - O and D (origins, directions) as in solver/core/shapes/sphere_floats.py
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.core.floats import blocked  # noqa: E402
from solver.core.shapes.sphere_floats import _stable_block  # noqa: E402
from solver.numeric import compiled, study  # noqa: E402

SAMPLE = 10_000
MISS = np.float32(1e37)  # embreex's tfar when a ray hits nothing


def icosphere(level: int) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (on the unit sphere) and triangles of the icosahedron split ``level`` times."""
    p = (1 + 5**0.5) / 2
    v = np.array(
        [
            [-1, p, 0],
            [1, p, 0],
            [-1, -p, 0],
            [1, -p, 0],
            [0, -1, p],
            [0, 1, p],
            [0, -1, -p],
            [0, 1, -p],
            [p, 0, -1],
            [p, 0, 1],
            [-p, 0, -1],
            [-p, 0, 1],
        ],
        dtype=np.float64,
    )
    f = np.array(
        [
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ]
    )
    v /= np.linalg.norm(v, axis=1)[:, None]
    for _ in range(level):
        # one new vertex per edge, at the edge's midpoint pushed out onto the sphere
        edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        unique, inverse = np.unique(edges, axis=0, return_inverse=True)
        mid = v[unique].mean(axis=1)
        mid /= np.linalg.norm(mid, axis=1)[:, None]
        m = len(v) + inverse.reshape(3, -1)  # the midpoints of edges 01, 12, 20 of each face
        v = np.concatenate([v, mid])
        a, b, c = f.T
        f = np.concatenate(
            [np.stack(t, axis=1) for t in ((a, m[0], m[2]), (b, m[1], m[0]), (c, m[2], m[1]))]
            + [m.T]
        )
    return v.astype(np.float32), f.astype(np.int32)


def embree_scene(level: int):
    from embreex import rtcore_scene
    from embreex.mesh_construction import TriangleMesh

    scene = rtcore_scene.EmbreeScene()
    v, f = icosphere(level)
    TriangleMesh(scene, v, f)
    return scene, len(f)


def sphere_hits(O, D, c, r2) -> tuple[np.ndarray, np.ndarray]:
    """The sphere's stable float64 form (the one every raysolve path uses), on raw arrays."""
    return blocked(_stable_block, O, D, *c, r2)


def first_ahead(t0: np.ndarray, t1: np.ndarray) -> np.ndarray:
    """The first root with t > 0, NaN where neither is."""
    return np.where(t0 > 0, t0, np.where(t1 > 0, t1, np.nan))


def errors(t: np.ndarray, exact: np.ndarray) -> tuple[float, float, int]:
    """(max, median relative error where both hit; rays whose hit or miss differs)."""
    both = ~np.isnan(t) & ~np.isnan(exact)
    rel = np.abs(t[both] - exact[both]) / np.abs(exact[both])
    return float(rel.max()), float(np.median(rel)), int((np.isnan(t) != np.isnan(exact)).sum())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rays", type=int, default=1_000_000)
    parser.add_argument("--levels", type=int, nargs="+", default=[1, 3, 5, 7])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    try:
        import embreex
    except ImportError:
        sys.exit("embreex is not installed: pip install embreex")
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")

    big = study.big_batch("sphere", args.rays, np.random.default_rng(4))
    O, D, c, r2 = big.O, big.D, big.obj["centre"], big.obj["r2"]
    O32, D32 = O.astype(np.float32), D.astype(np.float32)
    sample = study.Batch("sphere", O[:SAMPLE], D[:SAMPLE], big.obj)
    _, ref = study.exact_reference(sample)
    exact = first_ahead(ref[:, 0], ref[:, 1])

    paths = {"raysolve f64 stable (numpy)": lambda: sphere_hits(O, D, c, r2)}
    answers = {"raysolve f64 stable (numpy)": first_ahead(*sphere_hits(O, D, c, r2))}
    triangles = {"raysolve f64 stable (numpy)": "sphere"}
    if compiled.available():
        compiled.warm_up()
        for name, fn in (
            ("raysolve f64 numba", compiled.sphere_hits),
            (f"raysolve f64 numba ×{compiled.threads()}", compiled.sphere_hits_parallel),
        ):
            paths[name] = lambda fn=fn: fn(O, D, c, r2)
            answers[name] = first_ahead(*fn(O, D, c, r2))
            triangles[name] = "sphere"
        # the same kernel into reused outputs: no first-touch page faults of fresh arrays
        name, out = "raysolve f64 numba, outputs reused", (np.empty(len(O)), np.empty(len(O)))
        paths[name] = lambda: compiled.sphere_hits(O, D, c, r2, out=out)
        answers[name] = first_ahead(*compiled.sphere_hits(O, D, c, r2, out=out))
        triangles[name] = "sphere"
    else:
        print(f"(the numba rows are left out: {compiled.why_not()})")
    builds = {}
    for level in args.levels:
        scene, n = embree_scene(level)
        start = time.perf_counter()
        scene.run(O32[:1], D32[:1], query="DISTANCE")  # the first run builds the BVH
        builds[level] = time.perf_counter() - start
        name = f"Embree {embreex.__version__}, icosphere level {level}"
        paths[name] = lambda s=scene: s.run(O32, D32, query="DISTANCE")
        t = scene.run(O32, D32, query="DISTANCE")
        answers[name] = np.where(t == MISS, np.nan, t.astype(np.float64))
        triangles[name] = f"{n:,}"
    rates = study.rays_per_second(paths, args.rays, args.repeats)

    base = rates["raysolve f64 stable (numpy)"]
    f64 = answers["raysolve f64 stable (numpy)"]
    print(
        f"{'path':<44}{'triangles':>10}{'rays / s':>11}{'× numpy':>9}"
        f"{'max rel. t error':>18}{'median':>10}{'wrong':>7}{'differs':>9}"
    )
    for name, rate in rates.items():
        t = answers[name]
        worst, median, wrong = errors(t[:SAMPLE], exact)
        differs = int((np.isnan(t) != np.isnan(f64)).sum())
        print(
            f"{name:<44}{triangles[name]:>10}{rate:>11.3g}{rate / base:>8.2f}×"
            f"{worst:>18.1e}{median:>10.1e}{wrong:>7d}{differs:>9d}"
        )
    print(
        f"errors and 'wrong' (hit or miss unlike exact) on {SAMPLE:,} rays against the exact "
        f"reference; 'differs': hit or miss unlike f64 stable, of {args.rays:,} rays"
    )
    print(
        "Embree BVH build: " + ", ".join(f"level {k} {s * 1e3:.1f} ms" for k, s in builds.items())
    )
    print(f"load average after:  {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
