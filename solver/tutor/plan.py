"""The steps of a problem's solution, in the notes' order, as lines the judge reads: the engine's
own working (each line of maths under each step) and then the answer, a line per part the
question asks for. Each step knows what it is about, so the tutor can tell which steps a
student's line reaches, in whatever order they take them.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import partial
from typing import Any

from ..core.results import Solution
from ..printing import fmt
from ..words import fill, step_sentence, wording
from .judge import About, Judge, Seen


@dataclass(frozen=True)
class Step:
    """One line of the solution: the derivation step it belongs to (``key``, its ``values``),
    the line itself, what it is about, and whether it states the answer (``final``)."""

    key: str
    text: str
    values: dict[str, Any]
    about: About
    sentence: str = ""
    final: bool = False
    names: frozenset[str] = frozenset()  # the solution graph's quantities this line first reaches
    math: Any = None  # the derivation's line (an Eq of core.working), None for an answer line
    seen: Seen | None = None  # what the judge took from the line: its equation, t, point

    def matches(self, about: About, loose: bool = False) -> bool:
        """Whether a line about ``about`` reaches this step (the same name, the same kind of
        step); ``loose``: P(2/3) is a P."""
        heads = (self.about.loose, about.loose) if loose else (self.about.heads, about.heads)
        if not heads[0] & heads[1]:
            return False
        return not self.about.steps or not about.steps or bool(self.about.steps & about.steps)


def _answer_lines(solution: Solution, style: str) -> list[tuple[str, dict[str, Any]]]:
    """The answer, a line per part of it ([tutor-answer] of templates/steps-tutor.toml)."""
    from ..answers import expected
    from ..problems import of

    out = []
    for name in of(solution.kind).answer.fields(solution):
        try:
            value = expected(solution, name)
        except (AttributeError, KeyError, TypeError, IndexError):
            continue
        line = answer_line(name, value, style)
        if line is not None:
            out.append((line, {"part": name}))
    return out


def answer_line(name: str, value: Any, style: str) -> str | None:
    """The line stating answer part ``name`` as ``value`` (None: the part has no line)."""
    words = wording()["tutor-answer"]
    key = f"{name}-{value}" if isinstance(value, str) else name
    template = words.get(key)
    if not template:
        return None
    if isinstance(value, list):
        shown = words["roots-joiner"].join(fmt(v, style) for v in value)
    else:
        shown = value if isinstance(value, str) else fmt(value, style)
    return fill(template, {"value": shown}, str)


def _candidates(solution: Solution, style: str) -> list[tuple]:
    show = partial(fmt, style=style)
    out = []
    for step in solution.derivation:
        sentence = step_sentence(step, show) if step.lines else ""
        for math in step.lines:
            out.append((step.key, fmt(math, style), dict(step.values), sentence, False, math))
    for text, values in _answer_lines(solution, style):
        out.append(("answer", text, values, "", True, None))
    return out


def plan_of(judge_for: Any, solution: Solution, style: str = "unicode") -> tuple[Step, ...]:
    """The solution's lines that the judge, reading them in order, finds follow: the others
    (a line the judge cannot read yet, such as a box's ranges of t) are left out, and the rest
    are read again without them, so every step of the plan follows from those before it."""
    candidates = _candidates(solution, style)
    for _ in range(3):
        judge: Judge = judge_for()
        kept, dropped = [], False
        seen = judge.reached()
        for n, item in enumerate(candidates, 1):
            check = judge.line(n, item[1])
            if check.verdict == "follows":
                now = judge.reached()
                kept.append((item, judge.about(item[1], check), now - seen, judge.seen[-1]))
                seen = now
            else:
                dropped = True
        candidates = [item for item, *_ in kept]
        if not dropped:
            break
    steps = [
        Step(key, text, values, about, sentence, final, names, math, seen)
        for (key, text, values, sentence, final, math), about, names, seen in kept
    ]
    return _without_repeats(steps)


def _without_repeats(steps: list[Step]) -> tuple[Step, ...]:
    """An answer line that only says again what a line of the working said (P = (5/3, 0, −4/3)
    after P(2/3) = (5/3, 0, −4/3)) is left out, and that line states the answer instead."""
    out: list[Step] = []
    for step in steps:
        last = step.text.split("=", 1)[-1].strip()
        twin = next(
            (
                i
                for i, s in enumerate(out)
                if step.final
                and not s.final
                and s.matches(step.about, loose=True)
                and s.text.split("=", 1)[-1].strip() == last
            ),
            None,
        )
        if twin is None:
            out.append(step)
        else:
            s = out[twin]
            out[twin] = replace(s, final=True)
    return tuple(out)


def hint_words(section: str, key: str, values: dict[str, Any], style: str) -> str | None:
    """A hint of ``section`` ([tutor-pointing] or [tutor-teaching]) for the derivation step
    ``key``, filled with ``values``; None when there is none or a value it names is missing."""
    template = wording().get(section, {}).get(key)
    if not template:
        return None
    try:
        return fill(template, values, partial(fmt, style=style))
    except KeyError:
        return None
