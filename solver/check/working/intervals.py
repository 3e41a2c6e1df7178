"""``0 ≤ x ≤ 5, t ∈ [−2, 8]`` (``0 <= x <= 5, t in [-2, 8]``): a line the box's working prints,
the line between a pair of faces while t is in that interval, judged on the student's own ray."""

from __future__ import annotations

import re

import sympy as sp

from ...core.exact import T, order_key, sign, simplest
from ...core.vector import AXES, Vec3
from ...core.working import Sym, eq
from ...parse.working import places_of, read_line
from .findings import Finding, right, wrong
from .numbers import agrees
from .state import State
from .values import evaluate

_LE = r"\s*(?:≤|<=)\s*"
_INTERVAL = re.compile(
    rf"\s*(?P<lo>[^,≤<]+?){_LE}(?P<axis>[xyz]){_LE}(?P<hi>[^,]+?)\s*,\s*t\s*(?:∈|in)\s*"
    r"[\[(](?P<a>[^,\])]+),(?P<b>[^,\])]+)[\])]\s*\Z"
)
_INFINITE = {"∞": 1, "+∞": 1, "inf": 1, "oo": 1, "−∞": -1, "-∞": -1, "-inf": -1, "-oo": -1}


def judge_interval(raw: str, state: State) -> list[Finding] | None:
    """The findings of an interval line, or None for a line that is not one."""
    found = _INTERVAL.match(raw)
    if found is None:
        return None
    values, places = {}, {}
    ends_given = tuple(_INFINITE.get(found.group(k).strip()) for k in ("a", "b"))
    for key in ("lo", "hi", "a", "b"):
        if key in ("a", "b") and any(ends_given):
            continue
        line = read_line(found.group(key))
        if len(line.chains) != 1 or len(line.chains[0].members) != 1 or line.words:
            return None
        span = line.chains[0].members[0]
        value = evaluate(line, span, state)[0]
        if isinstance(value, Vec3) or value.free_symbols:
            return None
        values[key], places[key] = value, places_of(line, span)
    axis = AXES.index(found.group("axis"))
    coords = state.coordinates()
    if coords is None:
        return [right("note", "face")]
    along = coords[axis]
    slope = sp.diff(along, T)
    if slope.free_symbols:
        return [right("note", "face")]
    if slope == 0 or any(ends_given):  # v has no such component: all t or none
        inside = sign(simplest(along - values["lo"])) >= 0 >= sign(simplest(along - values["hi"]))
        if slope == 0 and inside and ends_given == (-1, 1):
            return [right("follows-true", "face")]
        return (
            [right("note", "face")]
            if slope == 0 and not inside
            else [
                wrong("interval-all" if slope == 0 else "interval-finite", "face", axis=AXES[axis])
            ]
        )
    ends = sorted(
        (simplest((values[k] - along.subs(T, 0)) / slope) for k in ("lo", "hi")),
        key=order_key,
    )
    state.note_interval(axis, values["a"], values["b"], raw)  # their t_in, t_out follow
    if agrees(values["a"], ends[0], places["a"]) and agrees(values["b"], ends[1], places["b"]):
        return [right("follows-true", "face")]
    face = eq(Sym(AXES[axis]), values["lo"]), eq(Sym(AXES[axis]), values["hi"])
    return [wrong("interval-wrong", "face", lo=face[0], hi=face[1], a=ends[0], b=ends[1])]
