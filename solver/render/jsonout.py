"""The ``--json`` object of every solving command: exact values as sympy strings, floats beside.

Field names are documented in the README and pinned by tests: keep them stable.
"""

from __future__ import annotations

from functools import partial
from typing import Any

import sympy as sp

from .. import registry
from ..core.crossings import Crossing, Crossings
from ..core.results import (
    BoxEvent,
    BoxResult,
    Face,
    Hit,
    NormalResult,
    PlaneResult,
    ReflectResult,
    Solution,
    SphereResult,
)
from ..core.vector import Vec3
from ..core.working import Eq, Sym
from ..printing import fmt, to_sympy_str
from ..words import step_sentence


def exact(value: Any) -> Any:
    """ "5/3", or a list of such strings for a vector; None stays None."""
    return None if value is None else to_sympy_str(value)


def number(value: Any) -> Any:
    """The float twin of an exact value (a list for a vector)."""
    if value is None:
        return None
    if isinstance(value, Vec3):
        return [float(sp.N(c, 17)) for c in value]
    return float(sp.N(value, 17))


def _pair(out: dict, name: str, value: Any) -> None:
    out[name] = exact(value)
    out[f"{name}_float"] = number(value)


def hit_json(hit: Hit | BoxEvent | None) -> dict | None:
    if hit is None:
        return None
    out: dict[str, Any] = {}
    _pair(out, "t", hit.t)
    _pair(out, "point", hit.point)
    out["ahead"] = hit.ahead
    if isinstance(hit, BoxEvent):
        out["faces"] = _part(hit.faces)
    return out


def _part(part: tuple) -> list[str]:
    """A crossing's part: a box's faces as 'x = 5', a cylinder's 'side', 'base', 'top'."""
    return [
        fmt(Eq((Sym(f.name), f.value)), "ascii") if isinstance(f, Face) else str(f) for f in part
    ]


def crossing_json(c: Crossing) -> dict[str, Any]:
    out: dict[str, Any] = {}
    _pair(out, "t", c.t)
    _pair(out, "point", c.point)
    out["where"] = c.where.value
    out["event"] = c.event.value
    out["part"] = _part(c.part)
    return out


def crossings_json(found: Crossings) -> dict[str, Any]:
    """The model's facts: every crossing of the line, and what the ray itself does."""
    first = found.first_hit
    return {
        "line": found.line.value,
        "ray": found.fate(),
        "start": None if found.start is None else found.start.value,
        "crossings": [crossing_json(c) for c in found.items],
        "first_hit": None if first is None else hit_json(first),
    }


def result_json(solution: Solution) -> dict[str, Any]:
    r = solution.result
    out: dict[str, Any] = {
        "kind": "reflect" if solution.kind.startswith("reflect") else solution.kind
    }
    if isinstance(r, PlaneResult):
        out["status"] = r.status
        hit = r.hit
        _pair(out, "t", hit and hit.t)
        _pair(out, "point", hit and hit.point)
        out["side"] = r.side
        out["ahead"] = None if hit is None else hit.ahead
        _pair(out, "n_dot_v", r.n_dot_v)
    elif isinstance(r, BoxResult):
        out["status"] = r.status
        out["entry"] = hit_json(r.entry)
        out["exit"] = hit_json(r.exit)
    elif isinstance(r, SphereResult):
        out["status"] = r.status
        out["roots"] = [hit_json(h) for h in r.roots]
        out["first_hit"] = hit_json(r.first_hit)
    elif isinstance(r, ReflectResult):
        out["status"] = r.status
        for name in ("normal", "light", "n_dot_l", "reflected"):
            _pair(out, name, getattr(r, name))
        out["grazing"] = r.grazing
        shape = registry.shape_in(solution.problem)
        if shape is not None:  # a ray reflected off a shape: where it hit it
            out["hit"] = hit_json(r.hit)
            out["off"] = shape.kind
    elif isinstance(r, NormalResult):
        _pair(out, "point", r.point)
        _pair(out, "normal", r.normal)
        _pair(out, "unit_normal", r.unit_normal)
    elif hasattr(r, "status"):  # a shape beyond the notes' three: its status, then the model
        out["status"] = r.status
    if getattr(r, "crossings", None) is not None:
        out |= crossings_json(r.crossings)
    return out


def solution_json(solution: Solution, steps: bool = True) -> dict[str, Any]:
    """The result's fields, and (``steps=True``) the working as sentences and ASCII maths."""
    out = result_json(solution)
    if steps:
        show = partial(fmt, style="ascii")
        out["steps"] = [
            {"key": s.key, "text": step_sentence(s, show), "math": [show(m) for m in s.lines]}
            for s in solution.derivation
        ]
    return out
