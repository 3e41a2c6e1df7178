"""The answer key of a solved problem: which parts it has, and each written as text that
:func:`solver.answers.read` reads back (the same fields as ``exercises/*.toml``).

One status: a key's ``status`` says what the ray itself does, as its one-line answer does. When
the ray never reaches the shape (the line meets it only behind the start) the status is 'miss'
(or 'parallel', a plane's own word) and the key keeps only the line's facts that say they are
the line's (t, the roots, their points), never an entry, an exit or a side the ray does not
reach."""

from __future__ import annotations

from typing import Any

from ..answers import expected
from ..core.results import Solution
from ..core.vector import Vec3
from ..printing import fmt
from ..problems import of

#: the parts a key keeps when the ray misses: facts of the line, named as the line's
LINE_FACTS = ("t", "point", "roots", "points", "first")


def fields(solution: Solution) -> tuple[str, ...]:
    """The parts of the key, by kind and by what the ray does (its kind's answer form)."""
    form = of(solution.kind).answer
    names = form.fields(solution)
    if form.reaches(solution):
        return names
    return ("status",) + tuple(n for n in names if n in LINE_FACTS)


def values(solution: Solution, extra: tuple[str, ...] = ()) -> dict[str, Any]:
    """Each of the line's answer parts (and any ``extra`` parts) as the engine found it."""
    names = of(solution.kind).answer.fields(solution) + extra
    return {name: expected(solution, name) for name in dict.fromkeys(names)}


#: the statuses that say the ray meets nothing (a key keeps the kind's own word for it)
MISSES = ("miss", "parallel")


def parts(solution: Solution) -> dict[str, Any]:
    """The parts of the key: the line's facts it keeps, and the ray's status (see the
    module's docstring)."""
    form = of(solution.kind).answer
    found = {name: expected(solution, name) for name in fields(solution)}
    if not form.reaches(solution) and found.get("status") not in MISSES:
        found["status"] = "miss"
    return found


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
