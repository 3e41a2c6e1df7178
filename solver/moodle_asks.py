"""What a Moodle question asks for, line by line (:class:`Ask`), and the asks every answer form
shares: how the ray meets a shape (a drop-down of four), a number that decides it (t, n·v, the
discriminant), and the reflected directions the checker names a mistake for. The answer forms
(:mod:`solver.answer_forms`) choose them; the export (:mod:`solver.export`) writes them."""

from __future__ import annotations

from typing import Any

import sympy as sp

from .core.crossings import Crossings
from .core.vector import Vec3
from .record import frozen


@frozen
class Ask:
    """One line of a Moodle question: the part it asks for, its sentence (a key of
    ``[moodle]``), and either a vector (three numerical blanks) or a drop-down of ``choices``
    (keys of ``[moodle]``, the right one first), or one ``number`` (a numerical blank: t, n·v,
    the discriminant — what decides a side or a miss, so that a guess wins little). It weighs
    the exercise's weight of part ``weight`` shared among ``share`` lines, or 1 when ``weight``
    is None. ``mistakes`` are the values the checker names a mistake for (the far root, −R, the
    point behind the start …): the export makes each a wrong alternative with its sentence."""

    part: str
    sentence: str
    vector: Vec3 | None = None
    choices: tuple[str, ...] = ()
    weight: str | None = None
    share: int = 1
    number: sp.Expr | None = None
    mistakes: tuple[Any, ...] = ()


#: what a drop-down of how the ray meets a shape offers (a guess wins one in four)
STATUSES = ("status-miss", "status-meets", "status-touch", "status-inside")


def status_ask(right: str = "status-miss", *others: str) -> Ask:
    rest = others or tuple(k for k in STATUSES if k != right)
    return Ask("status", "status", choices=(right, *rest))


def number_ask(part: str, value: Any, weight: str | None = None, share: int = 1) -> Ask:
    return Ask(part, part, number=value, weight=weight, share=share)


def roots_behind(crossings: Crossings) -> tuple[Ask, ...]:
    """The t of each crossing of the line behind the ray's start: what says the ray misses."""
    behind = [c for c in crossings.items if not c.ahead]
    n = len(behind)
    names = ("t-first", "t-second") if n == 2 else ("t-only",)
    return tuple(number_ask(names[i], c.t, "t", n) for i, c in enumerate(behind[:2]))


def wrong_reflections(r: Any, solution: Any = None) -> tuple[Vec3, ...]:
    """The reflected directions the checker names a mistake for: −R, L and −L (= v/‖v‖); off
    a shape with a radius, R worked out with P − C over ‖v‖ or over r² instead of over r."""
    out = [-r.reflected, r.light, -r.light]
    radius = getattr(_shape(solution), "radius", None) if solution is not None else None
    if radius is not None and r.normal is not None:
        v = solution.problem["ray"].direction
        for n in (r.normal * (radius / sp.sqrt(v.dot(v))), r.normal * (1 / radius)):
            out.append(n * (2 * n.dot(r.light)) - r.light)
    return tuple(dict.fromkeys(w for w in out if w != r.reflected))


def _shape(solution: Any) -> Any:
    return next((v for v in solution.problem.values() if hasattr(v, "crossings")), None)


def crossing_asks(found: Crossings, names: tuple[str, str, str]) -> tuple[Ask, ...]:
    """A point for each crossing the ray reaches (``names``: the ``[moodle]`` keys of the
    first, second and only point), each with the line's points behind the start as the
    mistakes; a drop-down and the t's behind the start when the ray reaches none."""
    ahead = [c for c in found.items if c.ahead]
    if not ahead:
        return (status_ask(), *roots_behind(found))
    behind = tuple(c.point for c in found.items if not c.ahead)
    first, second, only = names
    if len(ahead) == 1:
        return (Ask("point", only, ahead[0].point, weight="points", mistakes=behind),)
    n = len(ahead)
    return tuple(
        Ask(
            f"point {i}",
            second if i > 1 else first,
            c.point,
            weight="points",
            share=n,
            mistakes=behind,
        )
        for i, c in enumerate(ahead, 1)
    )


def discriminant_ask(solution: Any) -> Ask:
    """The discriminant b² − 4ac of a sphere's quadratic in t: negative says the line misses."""
    from .core.shapes.sphere_working import quadratic

    a, b, c = quadratic(solution.problem["ray"], solution.problem["sphere"])
    return number_ask("discriminant", b * b - 4 * a * c, "t")
