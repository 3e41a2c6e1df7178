"""Drawing, solving and keeping a practice problem: the loop behind every id.

Each candidate is solved by the engine; it is kept only when the engine finds what the problem
was built to have, every answer part is of the level's form, and the key's text reads back to
the engine's values. Otherwise the same seeded stream draws again, so the result is still fixed
by the id alone.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

from .. import registry
from ..answers import equal, read
from ..api import solve_text
from ..core.results import Solution
from ..errors import RaysolveError
from ..exercise import Exercise
from ..printing import fmt
from ..problems import of
from ..words import fill, wording
from . import box, cylinder, forms, key, plane, reflect, sphere, triangle
from .draft import Draft, agrees
from .ids import Draw, PracticeId

MAX_DRAWS = 500
#: the largest size of a coordinate of a ray's start or direction in any problem
LIMIT = 20


#: the generator modules a registration may name (no module is imported by a name in text)
MODULES = {
    m.__name__.rsplit(".", 1)[-1]: m for m in (plane, box, sphere, cylinder, triangle, reflect)
}


def generator(kind: str) -> Callable[[Draw, str], Draft | None]:
    """The generator of a kind, as its registration gives it: 'module:function' here, or the
    function itself (a shape registered at run time, by a plug-in or a test)."""
    named = registry.practice_kinds()[kind][0]
    return named if callable(named) else _named(named)


@lru_cache(maxsize=32)
def _named(name: str) -> Callable[[Draw, str], Draft | None]:
    module, function = name.split(":")
    return getattr(MODULES[module], function)


def section(kind: str) -> str:
    """The notes' section of a kind, from its registration."""
    return registry.practice_kinds()[kind][1]


class GenerationError(RaysolveError):
    """No acceptable problem in MAX_DRAWS draws (a bug in a generator, never the user's)."""


def accept(draft: Draft, solution: Solution, level: str) -> dict[str, str] | None:
    """The answer key's text when the engine's answer is what was built and of the level's
    form; None when the candidate must be drawn again."""
    found = key.values(solution, tuple(draft.expect))
    if not agrees(draft.expect, found):
        return None
    line = {name: found[name] for name in of(solution.kind).answer.fields(solution)}
    unit_vectors = of(solution.kind).answer.unit_vectors  # 1/√6 forms even at easy
    if not forms.all_fit(line, level, True if unit_vectors or draft.surds else None):
        return None
    if draft.surds and not forms.has_surd(line):
        return None
    parts = key.parts(solution)
    texts = key.texts(parts)
    if not all(equal(read(name, texts[name]), parts[name]) for name in texts):
        return None
    return texts


Solved = tuple[Draft, Solution, dict[str, str]]


def _inputs(draft: Draft) -> tuple[tuple[str, str], ...]:
    """What makes two problems the same problem: the text a student is given to solve."""
    return tuple(sorted(draft.input.items()))


def _draw(pid: PracticeId, taken: set) -> Solved:
    """The first candidate of the id's seeded stream that is accepted and is not one of the
    set's earlier problems (``taken``)."""
    d = pid.rng()
    for _ in range(MAX_DRAWS):
        draft = generator(pid.kind)(d, pid.level)
        if draft is None or _inputs(draft) in taken:
            continue
        try:
            solution = solve_text(pid.kind, **draft.input)
        except RaysolveError:
            continue
        if not _bounded(solution):
            continue
        answer = accept(draft, solution, pid.level)
        if answer is not None:
            return draft, solution, answer
    raise GenerationError(f"could not draw an acceptable problem for {pid}")


def _bounded(solution: Solution) -> bool:
    """Whether the ray's start and direction are within ±LIMIT, as docs/practice.md says."""
    ray = solution.problem.get("ray")
    values = list(ray.origin) + list(ray.direction) if ray is not None else []
    return all(abs(float(x)) <= LIMIT for x in values)


@lru_cache(maxsize=64)
def _set(kind: str, level: str, seed: int, student: str) -> tuple[list[Solved], set]:
    """The problems of one set drawn so far, in order, and the inputs they took (grown by
    :func:`solved`: each problem adds its own, so problem n costs the same at any n)."""
    return [], set()


def solved(pid: PracticeId) -> Solved:
    """Problem ``pid.index`` of its set: no problem of a set repeats an earlier one, so the
    problems before it are drawn first (each once; a set is kept while it is in use)."""
    problems, taken = _set(pid.kind, pid.level, pid.seed, pid.student)
    while len(problems) < pid.index:
        here = PracticeId(pid.kind, pid.level, pid.seed, len(problems) + 1, pid.student)
        problem = _draw(here, taken)
        problems.append(problem)
        taken.add(_inputs(problem[0]))
    return problems[pid.index - 1]


def words(section: str) -> dict[str, str]:
    return wording()[section]


def _show(value: Any) -> str:
    return value if isinstance(value, str) else fmt(value, "unicode")


def question_values(
    kind: str, problem: dict[str, Any], inputs: dict[str, str]
) -> tuple[str, dict[str, Any]]:
    """Which sentence of [practice-questions] states the problem (named as its working is
    titled), and the values it names: the problem's entities, a ray's start and direction,
    and each input as typed (``typed_box``, with − for -)."""
    values: dict[str, Any] = dict(problem)
    ray = problem.get("ray")
    if ray is not None:
        values |= {"start": ray.origin, "direction": ray.direction}
    values |= {f"typed_{name}": text.replace("-", "−") for name, text in inputs.items()}
    return of(kind).title(problem), values


def question(kind: str, problem: dict[str, Any], inputs: dict[str, str], show=None) -> str:
    """The problem statement, in the words of templates/steps-practice.toml."""
    name, values = question_values(kind, problem, inputs)
    return fill(words("practice-questions")[name], values, show or _show)


@lru_cache(maxsize=512)
def exercise(pid: PracticeId) -> Exercise:
    """The practice problem ``pid`` as a catalogue Exercise (its key in ``answer``)."""
    draft, solution, answer = solved(pid)
    titles = words("practice-titles")
    title = fill(
        titles["title"], {"what": titles[pid.kind], "level": pid.level, "n": str(pid.index)}, str
    )
    notes = words("practice-notes")
    note = notes.get(f"{pid.kind}-{draft.case}")
    return Exercise(
        id=str(pid),
        kind=pid.kind,
        section=section(pid.kind),
        title=title,
        question=question(pid.kind, solution.problem, draft.input),
        input=dict(draft.input),
        printed={},
        answer=answer,
        errata=(),
        notes=(note,) if note else (),
    )


def forget() -> None:
    """Drop every problem drawn so far (the next lookup draws its set again from the seed)."""
    _set.cache_clear()
    exercise.cache_clear()
