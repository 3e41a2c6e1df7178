"""The next step worked out from the student's own accepted values: what a hint shows must be
true of their working, not only of the notes'. A value they stated on a line that was not marked
wrong is theirs (the normal of the other sign, right for a reflection; an equation in t that
follows from their own slip, or is the notes' scaled): the bottom-out line is the engine's line
worked out again from it, in the form of the notes' line (the judge gives the values, and fills
the teaching hint with them: :meth:`~solver.tutor.judge.Judge.accepted`, :meth:`~.Judge.own`).

A reflection is solved again from the student's normal (:func:`reworked`); every other line is
written again by what it is (:func:`own_line`): a collected equation from their latest equation,
the notes' division by their own common factor, t from their equation, b² − 4ac and the
quadratic formula from their a, b, c, a point at their t, an answer from their values.
"""

from __future__ import annotations

from functools import partial
from typing import Any

import sympy as sp

from ..core.exact import (
    T,
    coefficients,
    discriminant,
    is_unit,
    proportional,
    real_roots,
    sign,
    t_poly,
    times_t,
)
from ..core.raylines import P as POINT
from ..core.raylines import evaluated_point, point_at, point_lines
from ..core.results import ReflectResult, Solution
from ..core.shapes.sphere_working import discriminant_line, roots_line
from ..core.vector import AXES, Vec3
from ..core.working import Applied, Eq, eq
from ..printing import fmt
from ..words import fill, wording
from . import forms
from .judge import Judge
from .plan import Step, answer_line
from .reach import equations, mapped

SKIP = object()  # the step has nothing to do on the student's own values
MISSES = object()  # their own quadratic has no real root: what is left is to say it misses


def reworked(solution: Solution, own: dict[str, Any], style: str) -> dict[str, list[str]]:
    """The engine's lines of each derivation step (by key) worked out again from the student's
    own accepted values, where those differ from the solution's: {} when none differs (then
    the notes' lines are theirs too)."""
    result = solution.result
    if isinstance(result, ReflectResult) and result.normal is not None:
        return _reflection(solution, result, own, style)
    return {}


def _reflection(
    solution: Solution, result: ReflectResult, own: dict[str, Any], style: str
) -> dict[str, list[str]]:
    """A reflection with the student's own normal (of the other sign, or another multiple
    before it is made a unit vector): n·L, R and the unit normal, as the engine works them."""
    from ..core.reflect import reflect_direction
    from ..errors import RaysolveError

    n = own.get("n")
    if not isinstance(n, Vec3) or n.is_zero():
        return {}
    if n == result.normal or (not is_unit(n) and n == solution.problem.get("normal")):
        return {}
    ray = solution.problem.get("ray")
    direction = ray.direction if ray is not None else solution.problem.get("direction")
    if not isinstance(direction, Vec3):
        return {}
    try:
        again = reflect_direction(direction, normal=n)
    except (RaysolveError, ValueError, TypeError):
        return {}
    show = partial(fmt, style=style)
    out = {s.key: [show(m) for m in s.lines] for s in again.derivation if s.lines}
    template = wording()["tutor-answer"]["normal"]
    out["answer:normal"] = [fill(template, {"value": show(again.result.normal)}, str)]
    return out


def line_of(plan: tuple, i: int, lines: dict[str, list[str]]) -> str:
    """Step ``i`` of the plan as the student's own values make it (``lines``: :func:`reworked`),
    else as the notes have it: the engine's line of the same step, the same one of its lines."""
    step = plan[i]
    key = f"answer:{step.values.get('part')}" if step.key == "answer" else step.key
    mine = lines.get(key)
    if not mine:
        return step.text
    same = [j for j, s in enumerate(plan) if s.key == step.key and s.values == step.values]
    return mine[same.index(i)] if len(same) == len(mine) else step.text


def own_line(
    judge: Judge, plan: tuple[Step, ...], i: int, style: str, placed: dict[int, int]
) -> tuple[Any, dict]:
    """Step ``i`` of the plan worked out again from the student's own accepted values, in the
    form of the notes' line, and the values its hints are filled with (the common factor the
    student's own quadratic is divided by); None for the line when theirs give the notes' line,
    or the step is not one worked out from earlier lines; :data:`SKIP` when their own values
    make the step one with nothing to do (a quadratic with no common factor to divide by).
    ``placed``: the step each line's equation in t reached (by line): the student's latest
    equation is theirs to work from only for the steps of the same equation (a box's faces
    each have their own)."""
    step = plan[i]
    try:
        math, values = _own(judge, plan, i, style, placed)
    except (TypeError, ValueError, ZeroDivisionError, AttributeError, IndexError):
        return None, {}
    if math is None or math is SKIP or math is MISSES:
        return math, values
    text = math if isinstance(math, str) else fmt(math, style)
    if "".join(text.split()) == "".join(step.text.split()):
        return None, values
    return text, values


def _own(
    judge: Judge, plan: tuple[Step, ...], i: int, style: str, placed: dict[int, int]
) -> tuple[Any, dict]:
    step = plan[i]
    if step.final and step.math is None:
        return _answer(judge, step, style), {}
    eqs = equations(plan)
    before = [(j, e) for j, e, _ in eqs if j <= i]
    mine = judge.latest("equation")
    at = placed.get(mine.line) if mine is not None else None
    if (
        at is None
        or not before
        or not proportional(plan[at].seen.equation.expr, before[-1][1].expr)
    ):
        mine = None  # their equation is not this step's (another face of a box), or none
    before = [(j, e) for j, e in before if j < i]
    if mine is not None and _misses(mine.equation.expr) and _after_discriminant(plan, i):
        return MISSES, {"noun": judge.state.facts.noun}
    if step.seen is not None and step.seen.equation is not None:
        divided = any(j == i and d for j, _, d in eqs)
        if mine is None or not forms.collected(step.seen.equation):
            return None, {}
        return _collected(mine.equation, step.seen.equation, divided)
    if "b²−4ac" in step.about.heads and mine is not None:
        return _discriminant(mine.equation.expr, step.math), {}
    if "t" in step.about.heads and "quadratic-formula" in step.about.steps and mine is not None:
        return _formula(mine.equation.expr), {}
    if not before:
        return None, {}
    true = real_roots(before[-1][1].expr) or ()
    own = (real_roots(mine.equation.expr) or None) if mine is not None else None
    if "t" in step.about.heads and step.seen is not None and step.seen.ts:
        t = mapped(step.seen.ts[0], true, own)
        return (eq(T, t) if t is not None else None), {}
    ray = judge.solution.problem.get("ray")
    if ray is None:
        return None, {}
    if step.seen is not None and step.seen.point is not None:
        t = mapped(step.seen.point[0], true, own)
        if t is None:
            return None, {}
        long = isinstance(step.math, Eq) and len(step.math.items) == 3
        return (evaluated_point(ray, t) if long else eq(Applied(POINT, t), point_at(ray, t))), {}
    axis = next((AXES.index(h) for h in step.about.heads if h in AXES), None)
    if axis is not None and "point" in step.about.steps and own and len(own) == 1:
        return point_lines(ray, own[0])[axis], {}
    return None, {}


def _misses(expr: sp.Expr) -> bool:
    """A quadratic with no real root (b² − 4ac < 0)."""
    cs = coefficients(expr)
    return len(cs) == 3 and sign(discriminant(*cs)) < 0


def _after_discriminant(plan: tuple[Step, ...], i: int) -> bool:
    """Step ``i`` comes after the notes' b² − 4ac, so stands on the roots it says there are."""
    return any("b²−4ac" in s.about.heads for s in plan[:i])


def _collected(mine: Any, notes: Any, divided: bool) -> tuple[Any, dict]:
    """The notes' collected equation (or its division) made from the student's own."""
    expr = sp.expand(mine.expr)
    if divided:
        k = forms.content(expr)
        if k == 1:
            return SKIP, {}
        return eq(t_poly(*(c / k for c in coefficients(expr))), 0), {"by": k}
    cs = list(coefficients(expr))
    lead = coefficients(sp.expand(notes.expr))
    if not cs or not lead or len(cs) != len(lead):
        return None, {}
    if notes.rhs != 0 and len(cs) == 2:  # (n·v)t = k − n·P₀: their t on the left, as written
        return eq(times_t(cs[0]), -cs[1]), {}
    if sign(cs[0]) != sign(lead[0]):  # a quadratic = 0, its first sign as the notes' is
        cs = [-c for c in cs]
    return eq(t_poly(*cs), 0), {}


def _discriminant(expr: sp.Expr, notes: Any) -> Any:
    cs = coefficients(expr)
    if len(cs) != 3:
        return None
    short = isinstance(notes, Eq) and len(notes.items) == 2  # the notes' line as they wrote it
    return discriminant_line(*cs, worked=not short)


def _formula(expr: sp.Expr) -> Any:
    cs = coefficients(expr)
    if len(cs) != 3:
        return None
    a, b, c = cs
    disc = discriminant(a, b, c)
    return None if sign(disc) < 0 else roots_line(a, b, disc)


def _answer(judge: Judge, step: Step, style: str) -> str | None:
    """An answer line of the plan with the student's own value of its part."""
    part = step.values.get("part")
    own = judge.own_ts()
    graph = judge.state.facts
    mine: dict[str, Any] = {"t": own} if own else {}
    value: Any = None
    if part == "roots" and own:
        value = list(own)
    elif part in ("first", "point") and own:
        value = graph.value("first", mine)
    elif part == "side":
        nv = judge.accepted().get("n·v")
        value = graph.value("side", {"n·v": nv}) if nv is not None else None
    return answer_line(part, value, style) if value is not None else None
