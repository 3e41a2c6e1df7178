"""Which step of the solution a student's line reaches, so that the next hint is about the step
after it: the step the line writes out word for word; else the step whose values the judge took
from it (the same t, the same point, an equation of the same form: 4t² − 12t + 8 = 0 is the
collected quadratic, scaled, t = 1.0 is t = 1); else, for each thing it is about, the first step
not yet reached that is about the same (P = … reaches the first P(t) = … not yet reached).
"""

from __future__ import annotations

from typing import Any

from ..core.exact import proportional, real_roots
from . import forms
from .judge import Judge, Seen
from .plan import Step


def place(plan: tuple[Step, ...], reached: set[int], judge: Judge, text: str, check: Any):
    """Reach the steps the line ``text`` (judged as ``check``) is about, in ``reached``; the
    first of them (None: none)."""
    plain = _plain(text)
    found = next(
        (i for i, s in enumerate(plan) if i not in reached and _plain(s.text) == plain), None
    )
    if found is None and check.verdict == "follows":  # a wrong line: redo from the first step
        many = _by_values(plan, reached, judge.seen[check.line - 1], judge)
        for i in many:
            reach(plan, reached, i, plan[i].about.heads)
        found = many[0] if many else None
    elif found is not None:
        reach(plan, reached, found, plan[found].about.heads)
    if found is not None:
        return found
    about = judge.about(text, check)
    first = None
    for head in sorted(about.heads):
        one = type(about)(frozenset({head}), about.steps)
        found = _first(plan, reached, one, loose=False)
        if found is None and "(" not in head:
            found = _first(plan, reached, one, loose=True)
        if found is not None:
            reach(plan, reached, found, one.heads)
            first = found if first is None else min(first, found)
    return first


def reach(plan: tuple[Step, ...], reached: set[int], found: int, heads: frozenset[str]) -> None:
    """Step ``found`` reached, and the earlier steps it stands on: those with the same name,
    and for a value of t the equations in t before it (t is found from them)."""
    reached.add(found)
    behind = set(heads) | ({"eq"} if "t" in heads else set())
    for i, step in enumerate(plan[:found]):
        if i not in reached and step.about.heads & behind:
            reached.add(i)


def _first(plan: tuple[Step, ...], reached: set[int], about: Any, loose: bool) -> int | None:
    return next(
        (i for i, s in enumerate(plan) if i not in reached and s.matches(about, loose)), None
    )


def _by_values(plan: tuple[Step, ...], reached: set[int], seen: Seen, judge: Judge) -> list[int]:
    """The steps whose values the judge took from the line: an equation of the same form (the
    furthest, for a collected one: the student may skip the notes' middle lines), the same t
    values (or, from their own equation, the t that stand where the notes' do), the same point;
    the first not yet reached."""
    if seen.equation is not None:
        found = _equation(plan, reached, seen.equation)
        return [found] if found is not None else []
    todo = [i for i in range(len(plan)) if i not in reached]
    if seen.ts:
        mine = set(seen.ts)
        same = next((i for i in todo if _ts(plan[i]) == mine), None)
        if same is not None:
            return [same]
        own = judge.own_ts()
        return [i for i in todo if len(_ts(plan[i]) or ()) == 1 and _own_t(plan, i, own) in mine]
    if seen.point is not None:
        point = seen.point[1]
        return [i for i in todo if _point(plan[i]) == point][:1]
    return []


def _own_t(plan: tuple[Step, ...], i: int, own: tuple | None) -> Any:
    """The student's own t for the notes' t of step ``i`` (:func:`mapped`)."""
    before = [e for j, e, _ in equations(plan) if j < i]
    step = plan[i]
    if not before or step.seen is None or not step.seen.ts:
        return None
    return mapped(step.seen.ts[0], tuple(real_roots(before[-1].expr) or ()), own)


def mapped(t: Any, true: tuple, own: tuple | None) -> Any:
    """The student's own t that stands where the notes' ``t`` stands among the roots of the
    equation before it (the smaller root, the larger); None when theirs has no such root."""
    if not own:
        return None
    if t in own:
        return t
    if t in true and len(true) == len(own):
        return own[list(true).index(t)]
    return own[0] if len(own) == 1 else None


def _ts(step: Step) -> set | None:
    return set(step.seen.ts) if step.seen is not None and step.seen.ts is not None else None


def _point(step: Step) -> Any:
    return step.seen.point[1] if step.seen is not None and step.seen.point is not None else None


def equations(plan: tuple[Step, ...]) -> list[tuple[int, Any, bool]]:
    """The solution's equations in t: (step, its equation, whether it is the notes' division
    of the collected equation before it, as t² − 3t + 2 = 0 after 2t² − 6t + 4 = 0)."""
    out: list[tuple[int, Any, bool]] = []
    for i, step in enumerate(plan):
        e = step.seen.equation if step.seen is not None else None
        if e is None:
            continue
        before = out[-1][1] if out else None
        divided = (
            before is not None
            and forms.collected(e)
            and forms.collected(before)
            and not forms.primitive(before.expr)
            and proportional(e.expr, before.expr)
        )
        out.append((i, e, divided))
    return out


def _equation(plan: tuple[Step, ...], reached: set[int], mine: Any):
    """The step of the solution a student's equation in t reaches: of the same solutions when
    it is true of the problem, else (a line that follows from their own slip) the first of its
    form after the furthest equation reached."""
    steps = equations(plan)
    true = [s for s in steps if proportional(mine.expr, s[1].expr)]
    if true:
        fits = [i for i, e, d in true if forms.reaches(mine, e, True, d)]
        if not fits:
            return None
        if forms.collected(mine):
            return fits[-1]
        return next((i for i in fits if i not in reached), fits[-1])
    furthest = max((i for i, _, _ in steps if i in reached), default=-1)
    return next(
        (i for i, e, d in steps if i >= furthest and forms.reaches(mine, e, False, d)), None
    )


def _plain(text: str) -> str:
    """A line with its spaces taken out, and - as −: to find a step written out as it is."""
    return "".join(text.split()).replace("-", "−")


__all__ = ["equations", "mapped", "place", "reach"]
