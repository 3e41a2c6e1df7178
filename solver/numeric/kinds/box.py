"""The study's box: rays against an axis-aligned box (its float slabs are the shape's own)."""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

import math

import mpmath
import numpy as np
import sympy as sp

from ...core import Box, Ray, Vec3
from ...core.exact import sign
from ...core.floats import FloatHits
from ...core.results import BoxResult
from ...core.shapes.box_floats import entry_exit_bits
from ...modes import floats as doubles
from .draw import eps, scale, unit
from .entry import StudyKind, Workload, bv, float_inputs
from .exactnum import exact_tuple, fr, ray_doubles, vec
from .exactnum import sign as xsign


def _shape(obj: dict) -> Box:
    return Box(exact_tuple(obj["lo"]), exact_tuple(obj["hi"]))


def _random(rng: np.random.Generator, per: int, spread) -> tuple:
    lo = spread(3)
    hi = lo + np.abs(spread(3)) + 1e-3
    target = lo + rng.random((per, 3)) * 1.4 * (hi - lo) - 0.2 * (hi - lo)
    O = lo + spread((per, 3)) * 10
    return O, target, {"lo": lo, "hi": hi}


def _big_obj() -> dict:
    return {"lo": -np.ones(3), "hi": np.ones(3)}


def _floats(b: Workload, mode: str) -> tuple:
    if mode == "naive":
        return b.shape.floats().naive(b.O, b.D)
    form, O, D = float_inputs(b, mode)
    form.near = False  # the bare slab kernel: no second pass naming near decisions
    h = form.hits(O, D)
    touch = ~np.isnan(h.t[:, 0]) & np.isnan(h.t[:, 1])
    t_out = np.where(touch, h.t[:, 0], h.t[:, 1])
    return (h.t[:, 0], t_out, *entry_exit_bits(h, D))


def _bounded(b: Workload) -> tuple:
    h = b.shape.bounded().hits(bv(b.O), bv(b.D))
    t = h.t.v
    touch = ~np.isnan(t[:, 0]) & np.isnan(t[:, 1])
    floats = FloatHits(t, h.event, h.part, h.line)
    return (
        t[:, 0],
        np.where(touch, t[:, 0], t[:, 1]),
        *entry_exit_bits(floats, b.D),
    ), h.certain


def _codes(vals: tuple, b: Workload) -> tuple:
    t_in, t_out, *bits = vals
    status = np.where(np.isnan(t_in), 0, np.where(t_in == t_out, 1, 2))
    code = np.where(status == 0, 0, 10 * status + np.sign(np.nan_to_num(t_in)) + 2)
    if bits:
        code = code + np.where(status == 0, 0, 100 * _axis(bits[0]) + 1000 * _axis(bits[1]))
    return code.astype(int), np.stack([t_in, t_out], axis=1)


def _axis(bits: np.ndarray) -> np.ndarray:
    """The axis of a face's bits, or 3 when two or three faces share the t (an edge or a
    corner), as :func:`box_code` has them."""
    axes = np.stack([((bits >> (2 * i)) & 3) != 0 for i in range(3)], axis=1)
    return np.where(axes.sum(axis=1) > 1, 3, axes.argmax(axis=1))


def _face(ts: dict, t) -> int:
    """The axis whose slab gives t, or 3 when two or three do (an edge or a corner)."""
    axes = [i for i, x in ts.items() if x == t]
    return axes[0] if len(axes) == 1 else 3


def box_code(status: int, sign_in: int, nears: dict, fars: dict, t_in, t_out) -> int:
    """A box's decisions as one number: status, the sign of t_in, the entry and exit faces."""
    return 10 * status + sign_in + 2 + 100 * _face(nears, t_in) + 1000 * _face(fars, t_out)


def _slabs(o, d, obj, num) -> tuple:
    """The slab test in the arithmetic ``num`` (Fraction of a double, or mpf)."""
    nears, fars = {}, {}
    for i in range(3):
        p, v, lo, hi = num(o[i]), num(d[i]), num(obj["lo"][i]), num(obj["hi"][i])
        if v == 0:
            if not lo <= p <= hi:
                return 0, [math.nan, math.nan]
            continue
        ta, tb = (lo - p) / v, (hi - p) / v
        nears[i], fars[i] = min(ta, tb), max(ta, tb)
    t_in, t_out = max(nears.values()), min(fars.values())
    if t_in > t_out:
        return 0, [math.nan, math.nan]
    status = 1 if t_in == t_out else 2
    return box_code(status, xsign(t_in), nears, fars, t_in, t_out), [t_in, t_out]


def _exact(o, d, obj) -> tuple:
    return _slabs(o, d, obj, fr)


def _peer(o, d, obj) -> tuple:
    return _slabs(o, d, obj, mpmath.mpf)


def _from_problem(problem: dict) -> tuple:
    box = problem["box"]
    return (*ray_doubles(problem), {"lo": doubles(box.lo)[0], "hi": doubles(box.hi)[0]})


def _to_problem(b: Workload, i: int) -> dict:
    return {"ray": Ray(vec(b.O[i]), vec(b.D[i])), "box": Box(vec(b.obj["lo"]), vec(b.obj["hi"]))}


def _solution_codes(r: BoxResult) -> tuple[int, list[float]]:
    if r.entry is None:
        return 0, [math.nan, math.nan]
    status = 1 if r.status == "touch" else 2
    ts = [float(sp.N(r.entry.t, 20)), float(sp.N(r.exit.t, 20))]
    faces = sum(
        weight * (e.faces[0].axis if len(e.faces) == 1 else 3)
        for e, weight in ((r.entry, 100), (r.exit, 1000))
    )
    return 10 * status + sign(r.entry.t) + 2 + faces, ts


def _hard() -> list[dict]:
    q = sp.Rational
    unit_box = Box(Vec3(0, 0, 0), Vec3(1, 1, 1))
    face = Box(
        Vec3(q(3223, 1000), q(241, 1000), q(2119, 1000)),
        Vec3(q(3225, 1000), q(243, 1000), q(2121, 1000)),
    )
    return [
        {
            "ray": Ray(Vec3(q(3225, 1000), q(243, 1000), q(2221, 1000)), Vec3(0, 0, -1)),
            "box": face,
        },
        {"ray": Ray(Vec3(q(1, 2), -1, q(1, 2)), Vec3(0, 1, 0)), "box": unit_box},
        {"ray": Ray(Vec3(-1, 0, q(1, 2)), Vec3(1, 1, 0)), "box": unit_box},
    ]


def _near_ties(rng: np.random.Generator, n: int) -> tuple:
    """Rays through a point on an edge (two coordinates at a bound) or a corner (three),
    moved by ε."""
    s = scale(rng)
    lo = rng.normal(size=3) * s
    hi = lo + (np.abs(rng.normal(size=3)) + 0.1) * s
    target = lo + rng.random((n, 3)) * (hi - lo)
    for k in range(n):
        axes = rng.permutation(3)[: 3 if rng.random() < 0.2 else 2]
        for a in axes:
            bound = lo[a] if rng.random() < 0.5 else hi[a]
            target[k, a] = bound + eps(rng, 1)[0] * (hi[a] - lo[a])
    d = unit(rng.normal(size=(n, 3)))
    O = target - (2 + rng.random((n, 1)) * 8) * np.linalg.norm(hi - lo) * d
    return O, d, {"lo": lo, "hi": hi}


BOX = StudyKind(
    name="box",
    exact_shape=_shape,
    random=_random,
    big_obj=_big_obj,
    floats=_floats,
    bounded=_bounded,
    codes=_codes,
    exact=_exact,
    peer=_peer,
    unit_values=False,
    from_problem=_from_problem,
    to_problem=_to_problem,
    solution_codes=_solution_codes,
    hard=_hard,
    near_ties=_near_ties,
    scored=lambda codes, mode: np.asarray(codes) % 100 if mode == "naive" else codes,
)
