"""The answer key of a solved problem: which parts it has, and each written as text that
:func:`solver.answers.read` reads back (the same fields as ``exercises/*.toml``)."""

from __future__ import annotations

from typing import Any

from ..answers import expected
from ..core.results import Solution
from ..core.vector import Vec3
from ..printing import fmt
from ..problems import of


def fields(solution: Solution) -> tuple[str, ...]:
    """The answer parts of a solution, by kind and by what happened (its kind's answer form)."""
    return of(solution.kind).answer.fields(solution)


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
