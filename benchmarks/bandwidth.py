"""A tiny memory-bandwidth probe: what one core can stream from memory on this machine.

    python benchmarks/bandwidth.py [--mb 256]

Three loops over arrays much larger than the caches, compiled with numba when it is installed
(numpy otherwise), each the best of several runs in CPU time:

- ``read``: sum one array (bytes read per second);
- ``copy``: b[i] = a[i] (read + write);
- ``rays``: the sphere kernel's traffic with no arithmetic: read six float64 streams
  (x, y, z of origins and directions, column-major) and write two (t0, t1) — 64 bytes a ray.
  Its rays per second is the ceiling for any kernel that streams the rays from memory.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

try:
    import numba
except ImportError:
    numba = None


def _jit(f):
    return numba.njit(fastmath=False, nogil=True)(f) if numba is not None else None


@_jit
def _read(a):
    s0 = s1 = s2 = s3 = s4 = s5 = s6 = s7 = 0.0  # eight chains: the adds keep up with memory
    for i in range(0, a.shape[0] - 7, 8):
        s0 += a[i]
        s1 += a[i + 1]
        s2 += a[i + 2]
        s3 += a[i + 3]
        s4 += a[i + 4]
        s5 += a[i + 5]
        s6 += a[i + 6]
        s7 += a[i + 7]
    return s0 + s1 + s2 + s3 + s4 + s5 + s6 + s7


@_jit
def _copy(a, b):
    for i in range(a.shape[0]):
        b[i] = a[i]


@_jit
def _rays(origins, directions, t0, t1):
    for i in range(origins.shape[0]):
        t0[i] = origins[i, 0] + origins[i, 1] + origins[i, 2]
        t1[i] = directions[i, 0] + directions[i, 1] + directions[i, 2]


def _best(fn, repeats: int = 5) -> float:
    fn()
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        fn()
        best = min(best, time.process_time() - start)
    return best


def probe(mb: int = 256) -> dict[str, float]:
    """GB/s of read and copy, and rays/s of the kernel's traffic (64 B a ray), one core."""
    n = mb * 2**20 // 8
    a, b = np.ones(n), np.empty(n)
    rays = mb * 2**20 // 64
    origins = np.asfortranarray(np.ones((rays, 3)))
    directions = np.asfortranarray(np.ones((rays, 3)))
    t0, t1 = np.empty(rays), np.empty(rays)
    if numba is not None:
        read = _best(lambda: _read(a))
        copy = _best(lambda: _copy(a, b))
        ray = _best(lambda: _rays(origins, directions, t0, t1))
    else:  # numpy: the same traffic, several passes
        read = _best(lambda: a.sum())
        copy = _best(lambda: np.copyto(b, a))
        ray = _best(
            lambda: (
                np.add(origins[:, 0], origins[:, 1], out=t0),
                np.add(directions[:, 0], directions[:, 1], out=t1),
            )
        )
    return {
        "read_gb_s": n * 8 / read / 1e9,
        "copy_gb_s": 2 * n * 8 / copy / 1e9,
        "rays_per_s": rays / ray,
        "ray_gb_s": rays * 64 / ray / 1e9,
        "compiled": numba is not None,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mb", type=int, default=256, help="size of each array (MB)")
    args = ap.parse_args()
    f = probe(args.mb)
    load = os.getloadavg()
    how = "numba" if f["compiled"] else "numpy (numba not installed)"
    print(f"one core, {args.mb} MB arrays, {how}; load average {load[0]:.2f}")
    print(f"read   {f['read_gb_s']:6.1f} GB/s")
    print(f"copy   {f['copy_gb_s']:6.1f} GB/s (read + write)")
    print(f"rays   {f['rays_per_s']:.3g} rays/s = {f['ray_gb_s']:.1f} GB/s (6 streams in, 2 out)")


if __name__ == "__main__":
    main()
