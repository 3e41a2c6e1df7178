"""The numba sphere kernel on one core, in cache and streaming, beside the bandwidth limit.

    python benchmarks/kernel.py [--repeats 7]

Rays per second of ``compiled.sphere_hits`` (the serial loop, one core), best of ``--repeats``
in CPU time, for rays in column-major order (the fast layout) and in row-major order:

- in cache: 4,096 rays (256 KB of rays and results), the loop called again and again;
- streaming: 4·10⁶ rays (256 MB), every ray read from memory;

and the numpy stable kernel (the sphere's float form) on the same rays, and the probe of
benchmarks/bandwidth.py: the most rays per second any kernel can stream (its six input and two
output streams). Target (issue 14): ≥ 10⁸ rays/s in cache, with the numpy kernel's accuracy
(the same bits here).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import sympy as sp  # noqa: E402
from bandwidth import probe  # noqa: E402

from solver.core import Sphere, Vec3  # noqa: E402
from solver.numeric import compiled  # noqa: E402


def _rate(fn, rays: int, calls: int, repeats: int) -> float:
    fn()
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        for _ in range(calls):
            fn()
        best = min(best, (time.process_time() - start) / calls)
    return rays / best


CENTRE, R2 = (0.5, -0.25, 0.0), 2.0


def measure(repeats: int) -> dict[str, float]:
    compiled.warm_up()
    rng = np.random.default_rng(4)
    figures = {}
    for where, n, calls in (("in cache", 4096, 400), ("streaming", 4_000_000, 1)):
        origins = rng.normal(size=(n, 3)) * 5
        directions = rng.normal(size=(n, 3))
        out = np.empty(n), np.empty(n)
        for layout, o, d in (
            ("columns", np.asfortranarray(origins), np.asfortranarray(directions)),
            ("rows", origins, directions),
        ):
            # the compiled loop itself (the wrapper's checks cost ~2 µs a call)
            figures[f"numba {layout} {where}"] = _rate(
                lambda o=o, d=d, out=out: compiled._serial(o, d, *CENTRE, R2, *out),
                n,
                calls,
                repeats,
            )
        floats = Sphere(Vec3(*(sp.Rational(c) for c in CENTRE)), sp.Rational(R2)).floats()
        figures[f"numpy stable {where}"] = _rate(
            lambda o=origins, d=directions, f=floats: f.hits(o, d),
            n,
            max(1, calls // 20),
            repeats,
        )
    return figures


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    if not compiled.available():
        print(compiled.why_not())
        return
    figures = measure(args.repeats)
    limit = probe()
    load = os.getloadavg()
    print(f"one core, CPU time, best of {args.repeats}; load average {load[0]:.2f} {load[1]:.2f}")
    for name, rate in figures.items():
        print(f"{name:28} {rate:10.3g} rays/s")
    print(
        f"{'bandwidth limit (streaming)':28} {limit['rays_per_s']:10.3g} rays/s "
        f"({limit['ray_gb_s']:.1f} GB/s; read {limit['read_gb_s']:.1f}, "
        f"copy {limit['copy_gb_s']:.1f})"
    )


if __name__ == "__main__":
    main()
