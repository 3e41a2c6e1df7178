"""Adaptive solving, vectorised: floats with rigorous bounds, and a mask of what they decided.

Each function takes :class:`~solver.numeric.bounded.BVec` inputs (N rays, values and bounds
from :func:`~solver.numeric.bounded.to_float`) and returns the float answers with their bounds
and ``certain``: True where every decision the exact engine makes (hit or miss, tangent, which
root is first, which face, front or back, parallel or not, ahead or behind) is certain from the
bounds. Where ``certain`` is False the caller asks the exact engine (:mod:`.modes` does).
An exact zero (a tangent, a touch, t = 0, n·v = 0) can never be certain in floats, so it
always falls back.
"""

# ruff: noqa: E741 - O and D are origins and directions, as in kernels.py
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .bounded import Bounded, BVec


@dataclass
class SphereFloats:
    """``status``: 'two' / 'miss' per ray ('?' where uncertain); roots t0 ≤ t1 with bounds."""

    status: np.ndarray
    t0: Bounded
    t1: Bounded
    certain: np.ndarray
    why: np.ndarray  # the decision floats could not make (a reason code), '' where certain


def sphere(O: BVec, D: BVec, C: BVec, r2: Bounded) -> SphereFloats:
    """The stable sphere formulas of :func:`.kernels.sphere_hits`, with bounds and certainty."""
    f = O - C
    a = D.dot(D)
    b = f.dot(D)
    c = f.dot(f) - r2
    lperp = f - D.scale(b / a)
    disc = a * (r2 - lperp.dot(lperp))
    where = disc.certain_sign()
    root = disc.sqrt()
    sb = np.where(b.v < 0, -1.0, 1.0)
    s = b + root * Bounded(sb)  # −q; either sign is a valid root pair, the bounds follow
    ta = -s / a
    tb = -c / s
    swap = ta.v > tb.v
    t0 = Bounded(np.where(swap, tb.v, ta.v), np.where(swap, tb.e, ta.e))
    t1 = Bounded(np.where(swap, ta.v, tb.v), np.where(swap, ta.e, tb.e))
    apart = t0.hi() < t1.lo()
    signs = (t0.certain_sign() != 0) & (t1.certain_sign() != 0)
    two = (where > 0) & apart & signs
    miss = where < 0
    why = np.where(
        where == 0,
        "tangent",
        np.where(~apart, "first-root", np.where(~signs, "ahead", "")),
    )
    why = np.where(miss, "", why)
    status = np.where(two, "two", np.where(miss, "miss", "?"))
    return SphereFloats(status, t0, t1, two | miss, why)


@dataclass
class PlaneFloats:
    n_dot_v: Bounded
    t: Bounded
    certain: np.ndarray
    why: np.ndarray


def plane(O: BVec, D: BVec, n: BVec, k: Bounded) -> PlaneFloats:
    """t = (k − n·P0)/(n·v): certain when n·v ≠ 0 and the sign of t are both certain."""
    nd = n.dot(D)
    t = (k - n.dot(O)) / nd
    parallel = nd.certain_sign() == 0
    behind = t.certain_sign() == 0
    why = np.where(parallel, "parallel", np.where(behind, "ahead", ""))
    return PlaneFloats(nd, t, ~parallel & ~behind, why)


@dataclass
class BoxFloats:
    """``status`` 'hit' / 'miss' ('?' uncertain); entry and exit t, and their face axes."""

    status: np.ndarray
    t_in: Bounded
    t_out: Bounded
    axis_in: np.ndarray
    axis_out: np.ndarray
    certain: np.ndarray
    why: np.ndarray


def _extreme(ts: list[Bounded], largest: bool) -> tuple[Bounded, np.ndarray, np.ndarray]:
    """The max (or min) of the slab values, the axis giving it, and whether that axis is sure."""
    sign = 1.0 if largest else -1.0
    vals = np.stack([sign * t.v for t in ts])
    errs = np.stack([t.abs_bound() for t in ts])
    best = np.argmax(vals, axis=0)
    cols = np.arange(vals.shape[1])
    bv, be = vals[best, cols], errs[best, cols]
    others = np.where(np.arange(3)[:, None] == best[None], -np.inf, vals + errs)
    unique = bv - be > others.max(axis=0)
    return Bounded(sign * bv, be), best, unique


def box(O: BVec, D: BVec, lo: BVec, hi: BVec) -> BoxFloats:
    """The slab test of :func:`.kernels.box_hits` with bounds; faces decided by a clear margin."""
    n = O.x.v.shape
    nears, fars, uncertain_slab, outside = [], [], np.zeros(n, bool), np.zeros(n, bool)
    for o, d, a, b in zip(O, D, lo, hi, strict=True):
        flat = (d.v == 0) & (d.e == 0)
        d_unsure = d.certain_sign() == 0
        below, above = (o - a).certain_sign(), (b - o).certain_sign()
        inside = flat & (below > 0) & (above > 0)
        out = flat & ((below < 0) | (above < 0))
        uncertain_slab |= (flat & ~inside & ~out) | (~flat & d_unsure)
        outside |= out
        safe = Bounded(np.where(flat, 1.0, d.v), np.where(flat, 0.0, d.e))
        ta, tb = (a - o) / safe, (b - o) / safe
        pos = d.v > 0
        near = Bounded(np.where(pos, ta.v, tb.v), np.where(pos, ta.e, tb.e))
        far = Bounded(np.where(pos, tb.v, ta.v), np.where(pos, tb.e, ta.e))
        nears.append(Bounded(np.where(flat, -np.inf, near.v), np.where(flat, 0.0, near.e)))
        fars.append(Bounded(np.where(flat, np.inf, far.v), np.where(flat, 0.0, far.e)))
    t_in, axis_in, in_sure = _extreme(nears, largest=True)
    t_out, axis_out, out_sure = _extreme(fars, largest=False)
    with np.errstate(invalid="ignore"):
        miss = outside | (t_in.lo() > t_out.hi())
        hit = ~outside & ~uncertain_slab & (t_in.hi() < t_out.lo())
    signs = (t_in.certain_sign() != 0) & (t_out.certain_sign() != 0)
    hit &= in_sure & out_sure & signs
    why = np.where(
        uncertain_slab,
        "slab",
        np.where(
            ~(in_sure & out_sure),
            "face",
            np.where(~signs, "ahead", "touch"),
        ),
    )
    why = np.where(hit | miss, "", why)
    status = np.where(hit, "hit", np.where(miss, "miss", "?"))
    return BoxFloats(status, t_in, t_out, axis_in, axis_out, hit | miss, why)


@dataclass
class ReflectFloats:
    normal: BVec
    light: BVec
    n_dot_l: Bounded
    reflected: BVec
    certain: np.ndarray
    why: np.ndarray


def _unit(v: BVec) -> BVec:
    return v.scale(1 / v.dot(v).sqrt())


def reflect(D: BVec, N: BVec) -> ReflectFloats:
    """L = −v/|v|, n = N/|N|, R = 2(n·L)n − L: certain unless n·L might be 0 (grazing)."""
    light = _unit(BVec(-D.x, -D.y, -D.z))
    n = _unit(N)
    nl = n.dot(light)
    R = n.scale(nl * 2.0) - light
    grazing = nl.certain_sign() == 0
    return ReflectFloats(n, light, nl, R, ~grazing, np.where(grazing, "grazing", ""))
