"""Check an answer against a solved problem: parse it, mark it under each reading, keep the best."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from functools import lru_cache

from .. import catalogue
from ..core.results import Solution
from .box import mark_box
from .grammar import Answer, parse_answer
from .marks import Context, Marked
from .numbers import Rules
from .plane import mark_plane
from .reflect import mark_normal, mark_reflect
from .sphere import mark_sphere
from .verdict import Remark, Verdict

MARKERS: dict[str, Callable[[Answer, Context], list[Marked]]] = {
    "plane": mark_plane,
    "box": mark_box,
    "sphere": mark_sphere,
    "reflect": mark_reflect,
    "reflect-sphere": mark_reflect,
    "normal": mark_normal,
}


def rules_for(tolerance: float | None) -> Rules:
    """The digits rule, or a relative tolerance (a positive number below 1)."""
    if tolerance is None:
        return Rules()
    from ..errors import RaysolveError

    if not (0 < tolerance < 1):
        raise RaysolveError(f"--tolerance must be between 0 and 1 (such as 0.01), not {tolerance}")
    return Rules(relative=float(tolerance))


def check_solution(
    solution: Solution,
    answer_text: str,
    tolerance: float | None = None,
    *,
    require: Iterable[str] = (),
    exercise: str | None = None,
) -> Verdict:
    """Mark ``answer_text`` as an answer to ``solution``; raises ParseError for unreadable text.

    ``tolerance`` is a relative tolerance (None: the digits rule); ``require`` names parts the
    question asks for beyond the main one (``"side"`` for a plane question that asks it).
    """
    rules = rules_for(tolerance)
    answer = parse_answer(answer_text)
    ctx = Context(solution, rules, frozenset(require))
    marked = MARKERS[solution.kind](answer, ctx)
    best = max(marked, key=lambda m: m.score)  # the first reading wins a tie
    remarks = list(best.remarks)
    # An answer that scores the same under every reading does not say which one it used.
    tie = len(marked) > 1 and all(m.score == best.score for m in marked)
    if len(marked) > 1 and best.score > 0 and not tie:
        remarks.append(Remark(f"reading-{best.reading}"))
    if tie and best.score == 0:  # wrong either way: say what the other reading expects too
        for other in (m for m in marked[1:] if m.expected != best.expected):
            remarks.append(Remark(f"other-reading-{other.reading}", {"items": other.expected}))
    readings = tuple((m.reading, tuple(m.expected)) for m in marked) if len(marked) > 1 else ()
    return Verdict(
        kind=solution.kind,
        answer=answer_text,
        parts=tuple(best.parts),
        diagnoses=tuple(best.diagnoses),
        expected=tuple(best.expected),
        remarks=tuple(remarks),
        reading=best.reading if len(marked) > 1 and not tie else None,
        rules=rules,
        exercise=exercise,
        readings=readings,
    )


@lru_cache(maxsize=256)
def solved(exercise_id: str) -> tuple[catalogue.Exercise, Solution]:
    """An exercise of the catalogue (or a practice set) and its solution, solved once."""
    ex = catalogue.get(exercise_id)
    return ex, ex.solve()


def check_exercise(exercise_id: str, answer_text: str, tolerance: float | None = None) -> Verdict:
    """Mark an answer to an exercise by its id (``raysolve check ID ANSWER``)."""
    ex, solution = solved(exercise_id)
    require = ("side",) if "side" in ex.answer else ()
    return check_solution(solution, answer_text, tolerance, require=require, exercise=ex.id)
