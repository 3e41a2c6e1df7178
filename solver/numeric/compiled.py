"""The stable ray–sphere kernel compiled with numba: the formulas of the sphere's float form
(:class:`solver.core.shapes.sphere_floats.SphereFloats`), one loop over the rays instead of a
dozen numpy passes over each block.

numba is an optional extra (``pip install 'raysolve[fast]'``) and is imported only here; only
``raysolve bench`` and the benchmarks import this module, so a plain solve never loads numba
(or LLVM). Without numba, :func:`available` is False and :func:`why_not` says how to get it.

The kernel does the same IEEE operations in the same order as the numpy kernel, with
``fastmath=False`` (no reassociation, no fused multiply–add) and ``error_model="numpy"`` (a
division by zero gives inf or NaN, as numpy's does, instead of raising), so its t0 and t1 are
the numpy kernel's bit for bit. The one freedom is the sign of a zero: where both candidate roots
are zeros of opposite sign numpy's own choice depends on the ray's place in its block (its SIMD
body and its scalar tail pick different operands); this kernel always picks the second.

Layout: the rays are (N, 3) arrays. Given in column-major order (``np.asfortranarray(O)``: all
the x, then all the y, then all the z) the loop runs four rays at a time in SIMD registers, about
twice as fast as on row-major (C-order) arrays, whose x, y, z of a ray sit together and must be
picked apart first; the arithmetic, and so every bit of the result, is the same either way.
An array in neither order is copied to column-major.

Compiled code is cached on disk (``cache=True``) next to this file, or in numba's user cache
when that folder is read-only (site-packages), or in ``NUMBA_CACHE_DIR``; when no folder is
writable the kernels compile in memory, once a process (about a second).
"""

# ruff: noqa: E741 - O and D (origins, directions) as in the float forms
from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

try:
    import numba
except ImportError:  # the optional extra is not installed
    numba = None

INSTALL_HINT = "pip install 'raysolve[fast]'"

_OPTIONS = {"fastmath": False, "error_model": "numpy", "nogil": True}


def available() -> bool:
    """True when numba is installed, so the compiled kernels can run."""
    return numba is not None


def why_not() -> str | None:
    """Why the compiled kernels cannot run (None when they can), with the command that fixes it."""
    return None if available() else f"numba is not installed ({INSTALL_HINT})"


def _jit(fn: Callable | None = None, **options) -> Callable:
    """``numba.njit(cache=True, fastmath=False, …)``, compiling in memory when no cache folder
    is writable (numba raises RuntimeError at decoration then); the plain function without numba.
    """

    def wrap(f: Callable) -> Callable:
        if numba is None:
            return f
        try:
            return numba.njit(cache=True, **_OPTIONS, **options)(f)
        except RuntimeError:  # "cannot cache function …: no locator available"
            return numba.njit(cache=False, **_OPTIONS, **options)(f)

    return wrap if fn is None else wrap(fn)


prange = numba.prange if numba is not None else range  # numba sees numba.prange


@_jit
def _one_ray(ox, oy, oz, dx, dy, dz, cx, cy, cz, r2):
    # f = O − C; a t² + 2b t + c = 0
    fx, fy, fz = ox - cx, oy - cy, oz - cz
    a = dx * dx + dy * dy + dz * dz
    b = fx * dx + fy * dy + fz * dz
    c = fx * fx + fy * fy + fz * fz - r2
    # disc = a(r² − |l|²), l = f − (b/a)D the part of f across the ray
    k = b / a
    lx, ly, lz = fx - k * dx, fy - k * dy, fz - k * dz
    disc = (r2 - (lx * lx + ly * ly + lz * lz)) * a
    # −q = b + sign(b)√disc; the roots are q/a and c/q (sqrt of a negative is NaN: a miss)
    s = math.copysign(math.sqrt(disc), b) + b
    ta = -(s / a)
    tb = -(c / s)
    # as numpy's fmin/fmax: a NaN candidate gives the other (0/0 on a tangent from the surface)
    t0 = ta if ta < tb or tb != tb else tb
    t1 = ta if ta > tb or tb != tb else tb
    return t0, t1


@_jit
def _serial(O, D, cx, cy, cz, r2, t0, t1):
    for i in range(O.shape[0]):
        t0[i], t1[i] = _one_ray(
            O[i, 0], O[i, 1], O[i, 2], D[i, 0], D[i, 1], D[i, 2], cx, cy, cz, r2
        )


@_jit(parallel=True)
def _parallel(O, D, cx, cy, cz, r2, t0, t1):
    for i in prange(O.shape[0]):
        t0[i], t1[i] = _one_ray(
            O[i, 0], O[i, 1], O[i, 2], D[i, 0], D[i, 1], D[i, 2], cx, cy, cz, r2
        )


def _rays(a) -> np.ndarray:
    """(N, 3) float64, row- or column-major as given; a strided view becomes column-major."""
    a = np.asarray(a, dtype=np.float64).reshape(-1, 3)
    return a if a.flags.c_contiguous or a.flags.f_contiguous else np.asfortranarray(a)


def _run(loop: Callable, O, D, centre, r2: float, out) -> tuple[np.ndarray, np.ndarray]:
    if numba is None:
        raise RuntimeError(why_not())
    O, D = _rays(O), _rays(D)
    if O.shape != D.shape:
        raise ValueError(f"O has {len(O)} rays and D {len(D)}")
    cx, cy, cz = (float(x) for x in np.asarray(centre, dtype=np.float64).reshape(3))
    if out is None:
        out = np.empty(len(O)), np.empty(len(O))
    elif not all(
        isinstance(t, np.ndarray)
        and t.dtype == np.float64
        and t.shape == (len(O),)
        and t.flags.c_contiguous
        and t.flags.writeable
        for t in out
    ):
        raise ValueError(f"out must be two writable contiguous float64 arrays of {len(O)}")
    t0, t1 = out
    loop(O, D, cx, cy, cz, float(r2), t0, t1)
    return t0, t1


def sphere_hits(O, D, centre, r2: float, out=None) -> tuple[np.ndarray, np.ndarray]:
    """The sphere's float roots compiled, on one core: t0 ≤ t1 (a tangent's root twice), NaN
    in both on a miss.

    ``out``: two float64 arrays of N to write t0 and t1 into (and return). Reusing them saves
    the first-touch page faults of fresh 8 MB arrays, about a quarter of the time at 10⁶ rays.
    Column-major ``O`` and ``D`` (``np.asfortranarray``) run about twice as fast (see above).
    """
    return _run(_serial, O, D, centre, r2, out)


#: Below this many rays the threads cost more to wake than the work: the serial loop runs.
PARALLEL_FROM = 16_384


def sphere_hits_parallel(O, D, centre, r2: float, out=None) -> tuple[np.ndarray, np.ndarray]:
    """The same, the rays shared among numba's threads (``NUMBA_NUM_THREADS``, all cores);
    fewer than :data:`PARALLEL_FROM` rays run on one (the same bits either way)."""
    many = np.shape(O)[0] >= PARALLEL_FROM if np.ndim(O) == 2 else False
    return _run(_parallel if many else _serial, O, D, centre, r2, out)


def threads() -> int:
    """How many threads :func:`sphere_hits_parallel` uses (0 without numba)."""
    return numba.get_num_threads() if numba is not None else 0


def warm_up() -> None:
    """Compile (or load from the cache) both loops for both layouts, so no timing includes
    the compiler."""
    rows = np.array([[0.0, 0.0, -5.0]]), np.array([[0.0, 0.0, 1.0]])
    two = np.array([[0.0, 0.0, -5.0], [0.0, 3.0, -5.0]]), np.array([[0.0, 0.0, 1.0]] * 2)
    columns = tuple(np.asfortranarray(a) for a in two)  # (2, 3): not also C-contiguous
    for loop in (_serial, _parallel):
        _run(loop, *rows, np.zeros(3), 1.0, None)
        _run(loop, *columns, np.zeros(3), 1.0, None)
