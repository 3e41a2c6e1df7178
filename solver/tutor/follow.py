"""The next step worked out from the student's own accepted values: what a hint shows must be
true of their working, not only of the notes'. A value they stated on a line that was not marked
wrong is theirs (the normal of the other sign, right for a reflection): the bottom-out line is
the engine's line worked out again from it (the judge gives the values, and fills the teaching
hint with them: :meth:`~solver.tutor.judge.Judge.accepted`, :meth:`~.Judge.own`).
"""

from __future__ import annotations

from functools import partial
from typing import Any

from ..core.exact import is_unit
from ..core.results import ReflectResult, Solution
from ..core.vector import Vec3
from ..printing import fmt
from ..words import fill, wording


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
