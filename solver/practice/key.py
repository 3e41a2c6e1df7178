"""The answer key of a solved problem: which parts it has, and each written as text that
:func:`solver.answers.read` reads back (the same fields as ``exercises/*.toml``)."""

from __future__ import annotations

from typing import Any

from ..answers import expected
from ..core.results import Solution
from ..core.vector import Vec3
from ..printing import fmt


def fields(solution: Solution) -> tuple[str, ...]:
    """The answer parts of a solution, by kind and by what happened."""
    r = solution.result
    if solution.kind == "plane":
        return ("t", "point", "side") if r.status == "hit" else ("status",)
    if solution.kind == "box":
        if r.status == "miss":
            return ("status",)
        return ("status", "entry_t", "entry", "entry_faces", "exit_t", "exit", "exit_faces")
    if solution.kind == "sphere":
        return ("status", "first") if r.status == "miss" else ("status", "roots", "points", "first")
    if solution.kind == "reflect":
        return ("normal", "reflected")
    if r.status == "miss":  # reflect-sphere that never reaches the sphere
        line = solution.derivation
        has_roots = any(step.key == "sphere-roots" for step in line)
        return ("status", "roots", "points", "first") if has_roots else ("status", "first")
    return ("roots", "points", "first", "normal", "reflected")


def values(solution: Solution, extra: tuple[str, ...] = ()) -> dict[str, Any]:
    """Each answer part (and any ``extra`` parts) as the engine found it."""
    return {name: expected(solution, name) for name in dict.fromkeys(fields(solution) + extra)}


def _text(value: Any) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, frozenset):  # faces
        faces = sorted(value, key=lambda f: (f[0], float(f[1])))
        return ", ".join(f"{'xyz'[i]} = {fmt(v, 'ascii')}" for i, v in faces)
    if isinstance(value, list):
        return ", ".join(_text(v) for v in value)
    if isinstance(value, Vec3):
        return fmt(value, "ascii")
    return fmt(value, "ascii")


def texts(found: dict[str, Any]) -> dict[str, str]:
    """The answer parts as text, e.g. {'t': '2/3', 'point': '(5/3, 0, -4/3)', 'side': 'behind'}."""
    return {name: _text(value) for name, value in found.items()}
