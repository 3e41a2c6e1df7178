"""Bounding volumes for the one tracer: which objects a ray can meet at all.

A scene of many objects keeps a bounding-volume hierarchy of their boxes (axis-aligned, in
float64): a binary tree whose leaves are the objects that have an extent (``shape.extent()``:
spheres, boxes, triangles, capped cylinders) and whose nodes each hold the box of everything
below them. A batch of rays walks it all at once, one level of the tree per array operation
(:meth:`Hierarchy.candidates`), and the tracer then asks each object about only the rays that
reach its box. Planes and infinite cylinders have no extent and meet every ray's test.

The boxes are widened (by ``WIDEN`` of their size and position, and of each ray's origin), so
a ray whose exact, bounded or float crossing exists always reaches the box: culling can only
skip a test whose answer was "no crossing ahead", whatever the arithmetic, and the nearest hit
— with its tie rule, the object listed first wins — is the one the full loop finds.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

#: relative widening of every box (and of each ray's origin), far above float64's rounding
WIDEN = 1e-7


def nearest_double(x) -> float:
    """An exact number as the nearest double: a rational by Python's division of its integers
    (correctly rounded, as sympy's own ``float`` is, and many times faster), anything else (a
    surd, a rational beyond the normal doubles) by ``float``."""
    p, q = getattr(x, "p", None), getattr(x, "q", None)
    if type(p) is int and type(q) is int:
        try:
            f = p / q
        except OverflowError:
            return float(x)
        if p == 0 or abs(f) >= 2.2250738585072014e-308:  # not a subnormal (rounded twice)
            return f
    return float(x)


def extent_box(shape) -> tuple[np.ndarray, np.ndarray] | None:
    """The widened float box (lo, hi) around ``shape``, or None if it has no extent."""
    extent = getattr(shape, "extent", None)
    found = extent() if extent is not None else None
    if found is None:
        return None
    points, radius = found
    axes = list(zip(*([nearest_double(c) for c in p] for p in points), strict=True))
    r = abs(nearest_double(radius))
    lo, hi = [min(a) - r for a in axes], [max(a) + r for a in axes]  # in plain floats: small
    if not all(math.isfinite(v) for v in (*lo, *hi)):
        return None
    size = max(h - low for low, h in zip(lo, hi, strict=True))
    pad = WIDEN * (1.0 + max(abs(v) for v in lo) + max(abs(v) for v in hi) + size)
    return np.array(lo) - pad, np.array(hi) + pad


class Hierarchy:
    """A binary tree of boxes over the objects of a scene that have an extent."""

    def __init__(self, shapes: Sequence) -> None:
        boxes = [extent_box(s) for s in shapes]
        #: the objects with no extent: every ray is tested against them
        self.unbounded = np.array([k for k, b in enumerate(boxes) if b is None], dtype=np.int64)
        ids = [k for k, b in enumerate(boxes) if b is not None]
        self.bounded = len(ids)
        self.lo: list[np.ndarray] = []
        self.hi: list[np.ndarray] = []
        self.left: list[int] = []
        self.right: list[int] = []
        self.obj: list[int] = []
        if ids:
            lo = np.array([boxes[k][0] for k in ids])
            hi = np.array([boxes[k][1] for k in ids])
            self._build(np.array(ids), lo, hi)
        self._lo, self._hi = np.array(self.lo).reshape(-1, 3), np.array(self.hi).reshape(-1, 3)
        self._lo_axes = [np.ascontiguousarray(self._lo[:, a]) for a in range(3)]
        self._hi_axes = [np.ascontiguousarray(self._hi[:, a]) for a in range(3)]
        self._left, self._right = np.array(self.left, np.int64), np.array(self.right, np.int64)
        self._obj = np.array(self.obj, np.int64)

    def _build(self, ids: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> int:
        """Add the node over these objects (and its subtree); its index."""
        node = len(self.obj)
        self.lo.append(lo.min(axis=0))
        self.hi.append(hi.max(axis=0))
        self.left.append(-1)
        self.right.append(-1)
        if len(ids) == 1:
            self.obj.append(int(ids[0]))
            return node
        self.obj.append(-1)
        centre = (lo + hi) / 2
        axis = int(np.argmax(centre.max(axis=0) - centre.min(axis=0)))
        order = np.argsort(centre[:, axis], kind="stable")
        half = len(ids) // 2
        a, b = order[:half], order[half:]
        self.left[node] = self._build(ids[a], lo[a], hi[a])
        self.right[node] = self._build(ids[b], lo[b], hi[b])
        return node

    def candidates(
        self, O: np.ndarray, D: np.ndarray, tmax: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(ray, object, entry t) of every ray that reaches a bounded object's box ahead of
        its start (and, with ``tmax``, before that t): the tree walked one level at a time.
        ``O`` and ``D`` are float (n, 3) approximations of the rays."""
        n = len(O)
        if not self.bounded or n == 0:
            empty = np.empty(0, np.int64)
            return empty, empty, np.empty(0)
        slack = WIDEN * (1.0 + np.abs(O).max(axis=1))
        # 1/D, with a direction parallel to a pair of faces as a tiny step instead of none: its
        # t there is ±huge (or 0 on the face), so "inside that slab or never in it" falls out
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            inv = np.clip(1.0 / np.where(D == 0, 1e-300, D), -1e300, 1e300)
        columns = [
            (np.ascontiguousarray(O[:, a]), np.ascontiguousarray(inv[:, a])) for a in range(3)
        ]
        rays = np.arange(n)
        nodes = np.zeros(n, np.int64)
        found_r, found_k, found_t = [], [], []
        while len(rays):
            entry, reach = self._slab(columns, slack, rays, nodes)
            if tmax is not None:
                limit = tmax[rays]
                reach &= ~(entry > limit + WIDEN * (1.0 + np.abs(limit)))
            rays, nodes, entry = rays[reach], nodes[reach], entry[reach]
            objects = self._obj[nodes]
            leaf = objects >= 0
            found_r.append(rays[leaf])
            found_k.append(objects[leaf])
            found_t.append(entry[leaf])
            inner = ~leaf
            rays, nodes = rays[inner], nodes[inner]
            rays = np.concatenate([rays, rays])
            nodes = np.concatenate([self._left[nodes], self._right[nodes]])
        return np.concatenate(found_r), np.concatenate(found_k), np.concatenate(found_t)

    def _slab(self, columns, slack, rays, nodes) -> tuple[np.ndarray, np.ndarray]:
        """Each ray against its node's box: (entry t, whether it reaches the box at t ≥ 0).
        ``columns``: each axis's (origins, 1/directions) of every ray; an axis at a time, on
        flat arrays (the same values as the (n, 3) arrays' rows, and faster)."""
        s = slack[rays]
        entry = leave = None
        with np.errstate(invalid="ignore", over="ignore"):
            for (o, inv), lo, hi in zip(columns, self._lo_axes, self._hi_axes, strict=True):
                o, inv = o[rays], inv[rays]
                t1 = (lo[nodes] - s - o) * inv
                t2 = (hi[nodes] + s - o) * inv
                near, far = np.fmin(t1, t2), np.fmax(t1, t2)
                entry = near if entry is None else np.maximum(entry, near)
                leave = far if leave is None else np.minimum(leave, far)
        return entry, (entry <= leave) & (leave >= 0)
