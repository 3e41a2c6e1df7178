"""float64 helpers shared by the shapes' float forms (numpy; imported only when a float form is
used, so ``solver.core`` itself still imports sympy alone).

A float form answers for N rays at once: origins ``O`` and directions ``D`` are (N, 3) arrays
(any non-zero length); a crossing that does not exist is NaN, never inf and never an exception.
"""

# ruff: noqa: E741 - O and D are origins and directions, as in pbrt
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .crossings import Event, Line

Array = np.ndarray

U = float(np.finfo(np.float64).eps) / 2  # unit roundoff 2⁻⁵³
EVENTS = tuple(Event)  # a crossing's event as a small integer: its index here
LINES = tuple(Line)
NONE = -1  # no crossing in this column
BLOCK = 8192  # rays per block: a block's temporaries stay in cache
NEAR = 64 * U  # a float form's allowance for rounding: a decision within it is called near


def gamma(n: int) -> float:
    """Higham's γₙ = nu/(1 − nu): the relative error bound of n chained float operations."""
    return n * U / (1 - n * U)


def dot(a: Array, b: Array) -> Array:
    return a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1] + a[:, 2] * b[:, 2]


def rows(x: object, dtype=None) -> Array:
    """(N, 3) rows in ``dtype`` (float64 unless the caller asks, say, for float32); an array
    already in a float dtype keeps it."""
    a = np.asarray(x)
    if dtype is None:
        dtype = a.dtype if a.dtype in (np.float32, np.float64) else np.float64
    return a.astype(dtype, copy=False).reshape(-1, 3)


def unit(v: Array) -> Array:
    v = rows(v)
    return v / np.sqrt(dot(v, v))[:, None]


def vec(values, dtype=np.float64) -> Array:
    """An exact vector as the nearest doubles (or floats of ``dtype``), shape (3,)."""
    return np.array([float(c) for c in values], dtype=dtype)


def blocked(kernel, O: Array, D: Array, *args) -> tuple[Array, ...]:
    """Run ``kernel(Ox, Oy, Oz, Dx, Dy, Dz, *args)`` on cache-sized blocks of columns.

    The outputs take the shape and dtype of the kernel's first block, per ray (N, …).
    """
    O, D = rows(O), rows(D)
    D = D.astype(O.dtype, copy=False)
    n = len(O)
    outs: list[Array] | None = None
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for i in range(0, max(n, 1), BLOCK):
            cols = (
                np.ascontiguousarray(O[i : i + BLOCK].T),
                np.ascontiguousarray(D[i : i + BLOCK].T),
            )
            got = kernel(*cols[0], *cols[1], *args)
            if outs is None:
                outs = [np.empty((n, *np.shape(g)[1:]), dtype=np.asarray(g).dtype) for g in got]
            for out, g in zip(outs, got, strict=True):
                out[i : i + BLOCK] = g
    return tuple(outs or ())


@dataclass
class FloatHits:
    """Where N lines meet one shape, in float64: up to m crossings per line, in order of t.

    ``t`` (N, m) is NaN where a column has no crossing; ``event`` (N, m) holds the index of the
    crossing's :class:`Event` in ``EVENTS`` (``NONE`` where there is none); ``part`` (N, m) a
    code the shape's module defines (a box's faces as bits, a cylinder's side or caps; 0 when
    the shape has one part); ``line`` (N,) the index of the :class:`Line` in ``LINES``;
    ``why`` (N,) names a decision the rounding could have turned ('' where none was near):
    the answer is float's best guess there, and ``--mode float`` says it is uncertain.
    """

    t: Array
    event: Array
    part: Array
    line: Array
    why: Array | None = None

    def uncertain(self) -> Array:
        """Where a decision was within the rounding (see ``why``)."""
        if self.why is None:
            return np.zeros(len(self.line), bool)
        return self.why != ""

    def nearest_ahead(self) -> tuple[Array, Array]:
        """(t, part) of the first crossing with t > 0 per line; NaN and 0 where there is none."""
        ahead = np.where(self.t > 0, self.t, np.inf)  # NaN compares False
        col = ahead.argmin(axis=1)
        idx = np.arange(len(ahead))
        t = ahead[idx, col]
        found = np.isfinite(t)
        return np.where(found, t, np.nan), np.where(found, self.part[idx, col], 0)


def hits(n: int, m: int) -> FloatHits:
    """An empty FloatHits for n lines and m columns: no crossings, every line misses."""
    return FloatHits(
        np.full((n, m), np.nan),
        np.full((n, m), NONE, dtype=np.int8),
        np.zeros((n, m), dtype=np.int64),
        np.full(n, LINES.index(Line.MISSES), dtype=np.int8),
        np.full(n, "", dtype=object),
    )


def near(why: Array, mask: Array, reason: str) -> Array:
    """``why`` with ``reason`` where ``mask`` holds and no earlier reason was given."""
    return np.where(mask & (why == ""), reason, why)


# --- reflection and refraction (the formulas of core/reflect.py and core/refract.py) ---------


def reflect(D: Array, N: Array) -> Array:
    """Unit R = 2(n·L)n − L for directions D (any length) and unit normals N; L = −D/|D|.

    R is renormalised, so |R| = 1 within an ulp or two even when N is only unit to rounding.
    """
    D = rows(D)
    N = np.broadcast_to(rows(N), D.shape)
    L = -unit(D)
    R = 2 * dot(N, L)[:, None] * N - L
    return unit(R)


def refract(D: Array, N: Array, inside: Array, outside: float = 1.0):
    """Snell's law for unit directions D at outward unit normals N: (T, R, tir, n1, n2, cos_i,
    cos_t), as :func:`solver.core.refract.refract` decides it. Entering when D·N < 0; total
    internal reflection when k = 1 − η²(1 − cos²θi) ≤ 0 — at the critical angle (k = 0, the
    refracted ray along the surface) too, and wherever k is within the rounding of 0
    (γ₈ here), so float and exact agree there."""
    D, N = rows(D), rows(N)
    dn = dot(D, N)
    entering = dn < 0
    nf = np.where(entering[:, None], N, -N)
    inside = np.broadcast_to(np.asarray(inside, dtype=np.float64), dn.shape)
    n1, n2 = np.where(entering, outside, inside), np.where(entering, inside, outside)
    eta = n1 / n2
    cos_i = -dot(nf, D)
    k = 1 - eta * eta * (1 - cos_i * cos_i)
    tir = k <= gamma(8) * (1 + eta * eta)
    cos_t = np.sqrt(np.where(tir, 0.0, k))
    T = eta[:, None] * D + (eta * cos_i - cos_t)[:, None] * nf
    R = D - 2 * dot(D, nf)[:, None] * nf
    return unit(T), unit(R), tir, n1, n2, cos_i, cos_t


def fresnel(method: str, n1: Array, n2: Array, cos_i: Array, cos_t: Array) -> Array:
    """The reflected share R (Schlick, or the full Fresnel equations for unpolarised light)."""
    if method == "schlick":
        r0 = ((n1 - n2) / (n1 + n2)) ** 2
        cos = np.where(n1 <= n2, cos_i, cos_t)
        return r0 + (1 - r0) * (1 - cos) ** 5
    with np.errstate(invalid="ignore", divide="ignore"):
        rs = ((n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t)) ** 2
        rp = ((n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i)) ** 2
    return (rs + rp) / 2
