"""Adaptive's ladder on far thin glass (tubes, beads, capped drums): which rung decides each
traced ray and what each rung costs (float64 bounds, mpmath intervals at 106/212/424 bits,
exact).

    python benchmarks/ladder.py            # the far tube and bead, and a nearer tube
    python benchmarks/ladder.py --exact    # also time the exact tracer where it is feasible

Prints one line a scene: the rung that decided, the rungs below it with the decision each could
not make, the seconds the certified trace took (every rung tried included), and the largest
point bound on the path.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from solver.scene import parse_scene, trace_ray  # noqa: E402
from solver.scene.trace import trace  # noqa: E402

CASES = (  # (name, shape, x, radius, dz, bounces, exact feasible)
    ("tube r 1e-3 at 1e8", "tube", "100000000", "0.001", "0.000000000005", 4, False),
    ("bead r 1e-3 at 1e8", "bead", "100000000", "0.001", "0.000000000005", 4, False),
    ("tube r 1e-3 at 1e20", "tube", "1" + "0" * 20, "0.001", "0." + "0" * 23 + "5", 4, False),
    ("drum r 1e-3 at 1e8", "drum", "100000000", "0.001", "0.000000000005", 4, False),
    ("tube r 1e-4 at 1e4", "tube", "10000", "0.0001", "0.0000000025", 1, True),
    ("drum r 1e-4 at 1e4", "drum", "10000", "0.0001", "0.0000000025", 1, True),
)


def scene(shape: str, x: str, radius: str, dz: str, bounces: int) -> str:
    r = f'radius = "{radius}"'
    obj = {
        "tube": f'cylinder = {{ through = "({x}, 0, 0)", axis = "(0, 1, 0)", {r} }}',
        "drum": f'cylinder = {{ from = "({x}, -1, 0)", to = "({x}, 1, 0)", {r} }}',
        "bead": f'sphere = "centre ({x}, 0, 0) radius {radius}"',
    }[shape]
    return (
        f"max_bounces = {bounces}\nbackground = [0.2, 0.2, 0.3]\n"
        f'ray = "(0, 0, 0) + t(1, 0, {dz})"\n'
        f'[[object]]\nname = "glass"\n{obj}\nmaterial = "glass"\nior = 1.5\nfresnel = "schlick"\n'
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--exact", action="store_true", help="time the exact tracer where feasible")
    args = ap.parse_args()
    for name, shape, x, r, dz, bounces, feasible in CASES:
        sc = parse_scene(scene(shape, x, r, dz, bounces))
        start = time.perf_counter()
        got = trace(sc, sc.ray, "adaptive")
        took = time.perf_counter() - start
        below = ", ".join(f"{rung}: {err.code}" for rung, err in got.ladder) or "-"
        bound = max((s.point_bound or 0.0) for s in got.segments)
        line = (
            f"{name}: decided by {got.rung} in {took:.2f} s ({len(got.segments)} segments, "
            f"largest point bound {bound:.2g}); below it: {below}"
        )
        if args.exact and feasible:
            start = time.perf_counter()
            exact = trace_ray(sc, sc.ray, "exact")
            diff = max(abs(a - float(b)) for a, b in zip(got.colour, exact.colour, strict=True))
            line += f"; exact {time.perf_counter() - start:.1f} s, colour differs by {diff:.1g}"
        print(line, flush=True)


if __name__ == "__main__":
    main()
