"""The kinds of problem, in one table: a ray and a shape (each shape of the registry), a ray
reflected off a shape, light along a direction reflected off a mirror, and a sphere's normal
at a point. Each kind says which family it is and how it is solved exactly; the API reads
text into it and the modes choose its arithmetic from the family, never from the name."""

from __future__ import annotations

from collections.abc import Callable
from enum import Enum
from typing import Any

from . import answer_forms, core, registry
from .errors import RaysolveError
from .record import frozen


class Family(Enum):
    SHAPE = "a ray and a shape"
    REFLECT_OFF = "a ray reflected off a shape"
    REFLECT = "light reflected off a mirror"
    NORMAL = "the normal to a sphere"


@frozen
class Problem:
    """A kind of problem: its name (the Solution's ``kind``), its family, its exact solver,
    the title of its working (which may depend on the problem), how the checker marks an
    answer to it (``mark(answer, context)``: the shape's own, or the reflection's), and what
    its answer consists of (``answer``: an :class:`~solver.answer_forms.AnswerForm`, read by
    the answer key, the one-line answer and the Moodle export)."""

    name: str
    family: Family
    exact: Callable[[dict[str, Any]], core.Solution]
    title: Callable[[dict[str, Any]], str]
    mark: Callable[..., Any]
    answer: answer_forms.AnswerForm
    graph: Callable[[Any], None] | None = None  # the kind's own quantities (Kind.graph)


def _shape(problem: dict) -> core.Solution:
    return registry.solve(problem["ray"], registry.shape_in(problem))


def _reflect_off(problem: dict) -> core.Solution:
    ray, shape = problem["ray"], registry.shape_in(problem)
    return core.reflect_off(ray, shape, registry.solve(ray, shape))


def _reflect(problem: dict) -> core.Solution:
    """Off the mirror plane when there is one, else off its normal."""
    if problem.get("mirror") is not None:
        return core.reflect_direction(problem["direction"], mirror=problem["mirror"])
    return core.reflect_direction(problem["direction"], normal=problem["normal"])


def _normal(problem: dict) -> core.Solution:
    return core.sphere_normal(problem["sphere"], problem["point"])


def _mark_reflect(answer, ctx):
    """R (and, off a shape, the hit point before it), for every reflect-<shape> and a mirror."""
    from .check.reflect import mark_reflect

    return mark_reflect(answer, ctx)


def _mark_normal(answer, ctx):
    from .check.reflect import mark_normal

    return mark_normal(answer, ctx)


def _named(name: str) -> Callable[[dict], str]:
    return lambda problem: name


def _shape_problems(s: registry.Kind) -> dict[str, Problem]:
    """The two problems of a shape: a ray and it, and a ray reflected off it."""
    k, off = s.name, f"reflect-{s.name}"
    return {
        k: Problem(k, Family.SHAPE, _shape, _named(k), s.mark, s.answer, s.graph),
        off: Problem(
            off,
            Family.REFLECT_OFF,
            _reflect_off,
            _named(off),
            _mark_reflect,
            s.answer.reflected,
            s.graph,
        ),
    }


KINDS: dict[str, Problem] = {
    **{s.name: _shape_problems(s)[s.name] for s in registry.SHAPES.values()},
    **{
        f"reflect-{s.name}": _shape_problems(s)[f"reflect-{s.name}"]
        for s in registry.SHAPES.values()
    },
    "reflect": Problem(
        "reflect",
        Family.REFLECT,
        _reflect,
        lambda p: "reflect" if p.get("mirror") is not None else "reflect-normal",
        _mark_reflect,
        answer_forms.MIRROR,
    ),
    "normal": Problem(
        "normal", Family.NORMAL, _normal, _named("normal"), _mark_normal, answer_forms.NORMAL
    ),
}


def register_shape(shape: registry.Kind) -> None:
    """Add a shape at run time (a plug-in, or a test's toy shape): its registry line and its
    two problems, exactly as the shapes of :data:`registry.SHAPES` get them."""
    registry.SHAPES[shape.name] = shape
    KINDS.update(_shape_problems(shape))


def of(kind: str) -> Problem:
    try:
        return KINDS[kind]
    except KeyError:
        raise RaysolveError(f"unknown kind of problem {kind!r}") from None


def solve_exact(kind: str, problem: dict[str, Any]) -> core.Solution:
    """The exact Solution of a problem of ``kind`` (entities, as in ``Solution.problem``)."""
    return of(kind).exact(problem)
