"""The one-line answer of a practice problem: what the ray itself does, in words.

The answer key's parts keep the line's facts (a box's ``status`` is the line's: 'hit' even when
the box is behind the ray's start); this line says what the ray does, read from the engine's
result (whether each crossing has t ≥ 0, ``BoxEvent.ahead``, ``SphereResult.first_hit``), never
decided again here. Its sentences are in ``[practice-answers]`` of templates/steps-practice.toml.

    answer(solution)                 -> (template, values) for any output format
    answer_text(solution, "unicode") -> 'Answer: the ray hits the front of the plane at …'
"""

from __future__ import annotations

from functools import partial
from typing import Any

from ..core.exact import sign
from ..core.results import Solution
from ..core.working import Eq, Sym
from ..printing import fmt
from ..words import ascii_text, fill, wording

Answer = tuple[str, dict[str, Any]]


def _words(key: str) -> str:
    return wording()["practice-answers"][key]


def _faces(faces) -> tuple[Eq, ...]:
    return tuple(Eq((Sym(f.name), f.value)) for f in faces)


def _plane(r) -> tuple[str, dict[str, Any]]:
    if r.status != "hit":
        return f"plane-{r.status}", {}
    hit = r.hit
    values = {"point": hit.point, "t": hit.t}
    if not hit.ahead:
        return "plane-behind-start", values
    if sign(hit.t) == 0:
        return "plane-at-start", values
    return f"plane-{r.side}", values


def _box(r) -> tuple[str, dict[str, Any]]:
    if r.status == "miss":
        return "box-miss", {}
    entry, exit_ = r.entry, r.exit
    values = {
        "entry": entry.point,
        "entry_t": entry.t,
        "entry_faces": _faces(entry.faces),
        "exit": exit_.point,
        "exit_t": exit_.t,
        "exit_faces": _faces(exit_.faces),
    }
    if r.status == "touch":
        values["faces"] = _faces(tuple(dict.fromkeys(entry.faces + exit_.faces)))
        if not entry.ahead:
            return "box-touch-behind", values
        return ("box-touch-at-start" if sign(entry.t) == 0 else "box-touch"), values
    if not exit_.ahead:
        return "box-behind", values
    if sign(exit_.t) == 0:
        return "box-leaves-at-start", values
    if not entry.ahead:
        return "box-starts-inside", values
    return ("box-starts-on" if sign(entry.t) == 0 else "box-hit"), values


def _sphere(r, start) -> tuple[str, dict[str, Any]]:
    if r.status == "miss":
        return "sphere-miss", {}
    first = r.first_hit
    if r.status == "tangent":
        hit = r.roots[0]
        values = {"point": hit.point, "t": hit.t}
        if first is None:
            return "sphere-tangent-behind", values
        return ("sphere-tangent-at-start" if sign(hit.t) == 0 else "sphere-tangent"), values
    near, far = r.roots
    if first is None:
        return "sphere-behind", {"t1": near.t, "t2": far.t}
    if sign(first.t) == 0:
        if first is far:
            return "sphere-leaves-at-start", {"start": start}
        return "sphere-starts-on", {"start": start, "point": far.point, "t": far.t}
    if first is far:
        return "sphere-starts-inside", {"point": far.point, "t": far.t}
    values = {"point": near.point, "t": near.t, "point2": far.point, "t2": far.t}
    return "sphere-two", values


def _reflect(r) -> tuple[str, dict[str, Any]]:
    if r.status == "miss":
        return "reflect-sphere-miss", {}
    values = {"reflected": r.reflected}
    if r.hit is not None:
        values |= {"point": r.hit.point, "t": r.hit.t}
        return ("reflect-sphere-grazing" if r.grazing else "reflect-sphere"), values
    return ("reflect-grazing" if r.grazing else "reflect"), values


def answer(solution: Solution) -> Answer:
    """The sentence of [practice-answers] that says what the ray does, and its values."""
    r = solution.result
    if solution.kind == "plane":
        key, values = _plane(r)
    elif solution.kind == "box":
        key, values = _box(r)
    elif solution.kind == "sphere":
        key, values = _sphere(r, solution.problem["ray"].origin)
    else:
        key, values = _reflect(r)
    return _words(key), values


def answer_text(solution: Solution, style: str = "unicode") -> str:
    """The one-line answer with its values printed in ``style``: unicode, or ascii (its words
    spelt in ASCII too, as --plain writes them)."""
    template, values = answer(solution)
    text = fill(template, values, partial(fmt, style=style))
    return ascii_text(text) if style == "ascii" else text
