"""Comparing a float or adaptive solution with the exact one: its decisions and its numbers."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import sympy as sp

from ..core.exact import sign
from ..core.results import BoxResult, PlaneResult, ReflectResult, Solution, SphereResult
from ..core.vector import Vec3


def _faces(event: Any) -> tuple:
    return tuple(sorted((f.axis, sp.srepr(f.value)) for f in event.faces))


def decisions(solution: Solution) -> tuple:
    """Every yes/no the engine makes for a solution, as a comparable tuple.

    Plane: status, side, ahead. Box: status, entry and exit faces, sign of each t. Sphere:
    status, the sign of each root (so which one the ray meets first). Reflection: status,
    grazing, and off a sphere whether the hit is ahead.
    """
    r = solution.result
    if isinstance(r, PlaneResult):
        return (r.status, r.side, None if r.hit is None else sign(r.hit.t))
    if isinstance(r, BoxResult):
        if r.entry is None:
            return (r.status,)
        return (r.status, _faces(r.entry), _faces(r.exit), sign(r.entry.t), sign(r.exit.t))
    if isinstance(r, SphereResult):
        return (r.status, tuple(sign(h.t) for h in r.roots))
    if isinstance(r, ReflectResult):
        return (r.status, r.grazing if r.n_dot_l is not None else None)
    raise TypeError(f"no decisions for {type(r).__name__}")


def _numbers(solution: Solution) -> Iterator[sp.Expr]:
    """The numbers of a result, in a fixed order (empty where the result has none)."""
    r = solution.result

    def vec(v: Vec3 | None) -> Iterator[sp.Expr]:
        if v is not None:
            yield from v

    if isinstance(r, PlaneResult):
        yield r.n_dot_v
        if r.hit:
            yield r.hit.t
            yield from r.hit.point
    elif isinstance(r, BoxResult):
        for e in (r.entry, r.exit):
            if e is not None:
                yield e.t
                yield from e.point
    elif isinstance(r, SphereResult):
        for h in r.roots:
            yield h.t
            yield from h.point
    elif isinstance(r, ReflectResult):
        if r.hit:
            yield r.hit.t
            yield from r.hit.point
        yield from vec(r.normal)
        yield from vec(r.light)
        if r.n_dot_l is not None:
            yield r.n_dot_l
        yield from vec(r.reflected)


def errors(solution: Solution, exact: Solution) -> list[tuple[float, float]]:
    """(absolute error, |exact value|) for each number, to 40 digits; [] when shapes differ."""
    got, want = list(_numbers(solution)), list(_numbers(exact))
    if len(got) != len(want):
        return []
    out = []
    for g, w in zip(got, want, strict=True):
        w40 = sp.N(w, 40)
        out.append((float(abs(sp.N(g, 40) - w40)), float(abs(w40))))
    return out
