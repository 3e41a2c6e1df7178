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

from . import kernels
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


def reflect(D: BVec, N: BVec) -> ReflectFloats:
    """L = −v/|v|, n = N/|N|, R = 2(n·L)n − L: certain unless n·L might be 0 (grazing)."""
    light = (-D).unit()
    n = N.unit()
    nl = n.dot(light)
    R = n.scale(nl * 2.0) - light
    grazing = nl.certain_sign() == 0
    return ReflectFloats(n, light, nl, R, ~grazing, np.where(grazing, "grazing", ""))


# --- vectorised over exact doubles: the bounds as fixed γ-terms in the blocked kernels -------
#
# These kernels take doubles as exact inputs (a scene, the random workload) and carry the error
# analysis of the stable formulas as a few extra array operations per block: each bound is a
# γₙ constant (computed once, at import) times magnitudes the kernel already has. The constants
# are rounded up (by 10% or more over the analysis) so that the rounding of the bounds
# themselves cannot make them too small; ``_TINY`` covers underflow. A NaN or inf makes every
# comparison false, so overflow comes out "uncertain", never "certain and wrong".

_TINY = 2.0**-960
_G2, _G4, _G8 = kernels.gamma(2), kernels.gamma(4), kernels.gamma(8)
_G9, _G52, _G128 = kernels.gamma(9), kernels.gamma(52), kernels.gamma(128)
_G16SQ = kernels.gamma(16) ** 2


def _sphere_block(Ox, Oy, Oz, Dx, Dy, Dz, cx, cy, cz, r2, ec0, eg0):
    fx, fy, fz = Ox - cx, Oy - cy, Oz - cz
    a = Dx * Dx
    a += Dy * Dy
    a += Dz * Dz
    b = fx * Dx
    b += fy * Dy
    b += fz * Dz
    F = fx * fx
    F += fy * fy
    F += fz * fz
    c = F - r2
    # |c̃ − c| ≤ γ₆F + u|c̃| ≤ γ₈F + u·r²  (ec0 = u·r² + tiny)
    ec = _G8 * F
    ec += ec0
    # |b̃ − b| ≤ γ₄Σ|fᵢDᵢ| ≤ γ₅√(F a)
    eb = F * a
    np.sqrt(eb, out=eb)
    eb *= _G8
    # l = f − (b/a)D, g = r² − |l|²; disc = a·g, so the sign of g decides hit or miss
    k = b / a
    tmp = k * Dx
    fx -= tmp
    np.multiply(k, Dy, out=tmp)
    fy -= tmp
    np.multiply(k, Dz, out=tmp)
    fz -= tmp
    L = np.multiply(fx, fx, out=k)
    np.multiply(fy, fy, out=tmp)
    L += tmp
    np.multiply(fz, fz, out=tmp)
    L += tmp
    g = np.subtract(r2, L, out=fz)
    # |g̃ − g| ≤ γ₆L + 2√2·γ₁₅√(F(L + γ₁₅²F)) + u(L + r²), from |l̃ − l| ≤ u|l̃| + γ₁₅√F;
    # the constants also cover the γ₄ that a·g and √ add, so eg/|g| bounds √(a g) too
    eg = np.multiply(_G16SQ, F, out=fx)
    eg += L
    eg *= F
    np.sqrt(eg, out=eg)
    eg *= _G52
    L *= _G9
    eg += L
    eg += eg0
    # which root is first: c < 0 inside (t0 < 0 < t1); c > 0 outside, then the sign of b
    ac = np.abs(c)
    first_known = np.abs(b, out=F) > eb
    first_known |= c < 0
    first_known &= ac > ec
    ag = np.abs(g, out=L)
    sure = ag > eg
    rel = np.divide(eg, ag, out=eg)
    # w = b + sign(b)√(a g); the roots −w/a and −c/w
    s = np.multiply(a, g, out=fy)
    np.sqrt(s, out=s)
    rel *= s  # the bound on √(a g)
    np.copysign(s, b, out=s)
    s += b
    rel += eb
    rel /= np.abs(s, out=ag)
    rel += _G8  # the relative bound of w
    first_known &= rel < 0.5
    first_known |= g < 0
    first_known &= sure
    t_a = np.divide(s, a, out=a)
    np.negative(t_a, out=t_a)
    t_b = np.divide(c, s, out=c)
    np.negative(t_b, out=t_b)
    # both roots within ρ = (rel_c + rel_w)/(1 − rel_w) + γ₈ of themselves (−w/a: rel_w + γ₅)
    np.divide(ec, ac, out=ec)
    ec += rel
    np.subtract(1.0 - _G2, rel, out=rel)
    ec /= rel
    ec += _G8
    t0, t1 = np.fmin(t_a, t_b, out=b), np.fmax(t_a, t_b, out=s)
    e0 = np.abs(t0, out=tmp)
    e0 *= ec
    np.abs(t1, out=ac)
    ac *= ec
    return t0, t1, e0, ac, first_known


def sphere_block_bounds(O, D, centre, r2: float):
    """Roots t0 ≤ t1, their error bounds, and ``certain``, for doubles taken as exact.

    ``certain`` is True where hit or miss and which root comes first (the signs of the roots)
    are certain; there the roots' signs are the exact ones and |t − t_exact| ≤ e.
    """
    cx, cy, cz = (float(x) for x in np.asarray(centre, dtype=np.float64))
    r2 = float(r2)
    ec0 = eg0 = _G2 * abs(r2) + _TINY
    return kernels._blocked(_sphere_block, O, D, 5, cx, cy, cz, r2, ec0, eg0)


def _plane_block(Ox, Oy, Oz, Dx, Dy, Dz, nx, ny, nz, k):
    nd = nx * Dx
    nd += ny * Dy
    nd += nz * Dz
    # |ñd − nd| ≤ γ₃Σ|nᵢDᵢ|;  |k − n·O computed − exact| ≤ γ₄Σ|nᵢOᵢ| + u|result|
    end = np.abs(nx * Dx)
    end += np.abs(ny * Dy)
    end += np.abs(nz * Dz)
    end *= _G4
    end += _TINY
    num = nx * Ox
    enum = np.abs(num)
    tmp = ny * Oy
    num += tmp
    enum += np.abs(tmp)
    np.multiply(nz, Oz, out=tmp)
    num += tmp
    enum += np.abs(tmp)
    np.subtract(k, num, out=num)
    enum *= _G8
    enum += _G2 * np.abs(num)
    enum += _TINY
    t = num / nd
    # |Δt| ≤ (|num| e_nd + |nd| e_num)/(|nd|(|nd| − e_nd)) + u|t|
    and_ = np.abs(nd)
    e = np.abs(num) * end
    e += and_ * enum
    room = and_ - end
    certain = (room > 0) & (np.abs(num) > enum) & np.isfinite(t)
    room *= and_
    e /= room
    e *= 1 + _G4
    e += _G2 * np.abs(t)
    return t, e, certain


def plane_block_bounds(O, D, normal, offset: float):
    """t, its bound, and ``certain`` (n·v ≠ 0 and the sign of t sure) for exact doubles."""
    nx, ny, nz = (float(x) for x in np.asarray(normal, dtype=np.float64))
    return kernels._blocked(_plane_block, O, D, 3, nx, ny, nz, float(offset))


def _box_block(Ox, Oy, Oz, Dx, Dy, Dz, lo, hi):
    # each slab t = fl(fl(a − o)/d) is within γ₂|t| of (a − o)/d, and has its exact sign
    nears, fars = [], []
    unsure = np.zeros(len(Ox), bool)
    outside = np.zeros(len(Ox), bool)
    for o, d, a, b in ((Ox, Dx, lo[0], hi[0]), (Oy, Dy, lo[1], hi[1]), (Oz, Dz, lo[2], hi[2])):
        flat = d == 0
        ta = (a - o) / d
        tb = (b - o) / d
        near, far = np.minimum(ta, tb), np.maximum(ta, tb)
        if flat.any():
            # lying in a face plane (o = a or b) is inside the slab, but a hit falls back
            inside = (a <= o) & (o <= b)
            unsure |= flat & ((o == a) | (o == b))
            outside |= flat & ((o < a) | (o > b))
            near[flat] = np.where(inside[flat], -np.inf, np.inf)
            far[flat] = np.where(inside[flat], np.inf, -np.inf)
        nears.append(near)
        fars.append(far)
    t_in = np.maximum(np.maximum(nears[0], nears[1]), nears[2])
    t_out = np.minimum(np.minimum(fars[0], fars[1]), fars[2])
    e_in, e_out = _G4 * np.abs(t_in), _G4 * np.abs(t_out)
    in_lo, out_hi = t_in - e_in, t_out + e_out
    # the entry face is sure when no other slab's near t could reach t_in's lower end
    close_in = sum((x + _G4 * np.abs(x) >= in_lo).astype(np.int8) for x in nears)
    close_out = sum((x - _G4 * np.abs(x) <= out_hi).astype(np.int8) for x in fars)
    with np.errstate(invalid="ignore"):
        miss = outside | (in_lo > out_hi)
        hit = ~outside & ~unsure & (t_in + e_in < t_out - e_out)
    hit &= (close_in == 1) & (close_out == 1) & (t_in != 0) & (t_out != 0)
    hit &= np.isfinite(t_in) & np.isfinite(t_out)
    t_in[~hit], t_out[~hit] = np.nan, np.nan
    return t_in, t_out, e_in, e_out, hit | miss


def box_block_bounds(O, D, lo, hi):
    """Entry and exit t (NaN unless a sure hit), bounds, and ``certain``, for exact doubles."""
    lo = tuple(float(x) for x in np.asarray(lo, dtype=np.float64))
    hi = tuple(float(x) for x in np.asarray(hi, dtype=np.float64))
    return kernels._blocked(_box_block, O, D, 5, lo, hi)


def _reflect_block(Nx, Ny, Nz, Dx, Dy, Dz):
    # the sign of n·L is −sign(N·D), within γ₃Σ|NᵢDᵢ| of its float value
    nd = Nx * Dx
    end = np.abs(nd)
    tmp = Ny * Dy
    nd += tmp
    end += np.abs(tmp)
    np.multiply(Nz, Dz, out=tmp)
    nd += tmp
    end += np.abs(tmp)
    end *= _G4
    end += _TINY
    certain = np.abs(nd) > end
    nn = Nx * Nx
    nn += Ny * Ny
    nn += Nz * Nz
    np.sqrt(nn, out=nn)
    Rx, Ry, Rz = kernels._reflect_block(Nx / nn, Ny / nn, Nz / nn, Dx, Dy, Dz)
    return Rx, Ry, Rz, np.negative(nd), certain


def reflect_block_bounds(D, N):
    """(R (N, 3), a number with the sign of n·L, ``certain``) for exact doubles.

    N need not be unit (it is normalised here); each component of R is within ``REFLECT_BOUND``
    of the exact unit reflection.
    """
    D = kernels._rows(D)
    N = np.broadcast_to(kernels._rows(N), D.shape)
    Rx, Ry, Rz, nl, certain = kernels._blocked(_reflect_block, N, D, 5)
    return np.stack([Rx, Ry, Rz], axis=1), nl, certain


REFLECT_BOUND = _G128  # |R̃ᵢ − Rᵢ| ≤ γ₁₂₀ from L, n (γ₄ each), n·L (γ₁₃), R (γ₄₀), renormalising


def reflect_sphere_bounds(O, D, centre, r2: float):
    """Reflection at the first hit ahead: (t0, t1, R, bound on each |Rᵢ − R_exact,ᵢ|, certain).

    The normal is n = (O − C) + tD, normalised; its error is at most
    E = u|f| + |D|e_t + γ₂(|t||D| + |n|) (f = O − C, e_t the root's bound), so the unit normal
    is within 2E/r and R within 8E/r + ``REFLECT_BOUND``. ``certain`` is the sphere's: a sure
    hit is never a tangent, so n·L ≠ 0.
    """
    O, D = kernels._rows(O), kernels._rows(D)
    c = np.asarray(centre, dtype=np.float64)
    t0, t1, e0, e1, certain = sphere_block_bounds(O, D, c, r2)
    ahead0 = t0 >= 0
    t = np.where(ahead0, t0, np.where(t1 >= 0, t1, np.nan))
    e_t = np.where(ahead0, e0, e1)
    f = O - c
    n = f + t[:, None] * D
    R, _, _ = reflect_block_bounds(D, n)
    norm = lambda v: np.sqrt((v * v).sum(axis=1))  # noqa: E731
    dn = norm(D)
    E = kernels.U * norm(f) + dn * e_t + _G4 * (np.abs(t) * dn + norm(n))
    bound = (8 * (1 + _G8)) * E / np.sqrt(r2) + REFLECT_BOUND
    return t0, t1, R, bound, certain
