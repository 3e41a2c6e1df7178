"""Check an answer against a solved problem: parse it, mark it under each reading, keep the best."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from fractions import Fraction
from functools import lru_cache

from .. import catalogue, problems
from ..core.results import Solution
from ..parse.answer.grammar import Answer, hint, parse_answer
from ..record import frozen
from .anyshape import named_faces
from .graph import graph_of
from .marks import T_LABELS, Context, Marked
from .rules import Rules, relative_option
from .scoring import finish, score
from .settings import NO_COURSE, Course, Settings, settings_for
from .verdict import Remark, Verdict


def rules_for(tolerance: float | None) -> Rules:
    """The default rule, or a relative tolerance (a positive number below 1)."""
    return relative_option(tolerance)


def check_solution(
    solution: Solution,
    answer_text: str | Answer,
    tolerance: float | None = None,
    *,
    require: Iterable[str] = (),
    exercise: str | None = None,
    settings: Settings | None = None,
) -> Verdict:
    """Mark ``answer_text`` as an answer to ``solution``; raises ParseError for unreadable text.
    An :class:`Answer` already in pieces (a working's final claims) is marked as it is.

    ``tolerance`` is a relative tolerance that overrides every other rule (``--tolerance``);
    ``require`` names parts the question asks for beyond the main one (``"side"`` for a plane
    question that asks it); ``settings`` are the teacher's rule, weights and sentences.
    """
    setup = _setup(solution, tolerance, frozenset(require), exercise, settings or Settings())
    return _mark(setup, answer_text)


@frozen
class _Setup:
    """What marking an answer to one problem needs that is the same for every answer: the
    problem's kind, the rule in force, the marking context (its solution graph) and the hint
    of a message about an answer not read. An exercise's is made once (:data:`_SETUPS`)."""

    solution: Solution
    exercise: str | None
    settings: Settings
    rules: Rules
    how: str
    ctx: Context
    mark: Callable[[Answer, Context], list[Marked]]


def _setup(solution, tolerance, require, exercise, settings: Settings) -> _Setup:
    rules = relative_option(tolerance, settings.rules)
    problem = problems.of(solution.kind)
    graph = graph_of(solution)  # what each claim is marked against, as a working's lines are
    ctx = Context(solution, rules, require, settings.weights, problem.answer.asked, graph)
    how = hint(solution.kind)
    return _Setup(solution, exercise, settings, rules, how, ctx, problem.mark)


def _mark(setup: _Setup, given: str | Answer) -> Verdict:
    """One answer marked under each reading, the best kept (see :func:`check_solution`)."""
    solution, rules, ctx, settings = setup.solution, setup.rules, setup.ctx, setup.settings
    exercise = setup.exercise
    answer = given if isinstance(given, Answer) else parse_answer(given, setup.how)
    marked: list[Marked] = setup.mark(answer, ctx)  # the kind's marker
    for m in marked:
        named_faces(m, answer, ctx)
        finish(m, ctx)
    scores = [score(m) for m in marked]
    at, tie = _best(scores)  # the first reading wins a tie
    best, best_score = marked[at], scores[at]
    remarks = list(best.remarks)
    # An answer that scores the same under every reading does not say which one it used.
    if len(marked) > 1 and best_score != 0 and not tie:
        remarks.append(Remark(f"reading-{best.reading}", {}))
    if tie and best_score == 0:  # wrong either way: say what the other reading expects too
        for other in (m for m in marked[1:] if m.expected != best.expected):
            remarks.append(Remark(f"other-reading-{other.reading}", {"items": other.expected}))
    if _t_only(answer):
        remarks.append(Remark("t-as-points", {}))
    if _has_decimal(answer) or rules.source != "default":
        remarks.append(Remark("rule", {"rules": rules}))
    readings = tuple((m.reading, tuple(m.expected)) for m in marked) if len(marked) > 1 else ()
    verdict = Verdict(  # every field in order: the record's quick __init__
        solution.kind,
        answer.text,
        tuple(best.parts),
        tuple(best.diagnoses),
        tuple(best.expected),
        tuple(remarks),
        best.reading if len(marked) > 1 and not tie else None,
        rules,
        exercise,
        readings,
        (),  # the teacher's sentences: below
        best_score,
    )
    teacher = _teacher(verdict, settings)
    if teacher:
        from dataclasses import replace

        verdict = replace(verdict, teacher=teacher)
    return verdict


def _best(scores: list) -> tuple[int, bool]:
    """The first highest score's place, and whether every reading scores it (a tie): compared
    as Python's fractions when they are all Rationals (sympy's ``>`` is several calls each)."""
    if len(scores) == 1:
        return 0, False
    if all(s.is_Rational for s in scores):
        ranks = [Fraction(int(s.p), int(s.q)) for s in scores]
    else:
        ranks = scores
    top = max(ranks)
    return ranks.index(top), all(r == top for r in ranks)


def _t_only(answer: Answer) -> bool:
    """t values and no point: each t is read as the point of the ray there, for every kind."""
    has_t = False
    for p in answer.pieces:  # a loop, not generators: once an answer
        if p.kind == "point":
            return False
        has_t = has_t or (p.kind == "number" and p.label in T_LABELS)
    return has_t


def _has_decimal(answer: Answer) -> bool:
    for p in answer.pieces:
        for w in p.comps:
            if w.literal == "decimal":
                return True
    return False


def _teacher(verdict: Verdict, settings: Settings) -> tuple[str, ...]:
    """The teacher's own sentences that apply: by status, then by each diagnosis found."""
    table = settings.feedback
    if not table:
        return ()
    out = []
    if verdict.status in table:
        out.append(table[verdict.status])
    for d in verdict.diagnoses:
        text = table.get(d.key) or table.get(d.code)
        if text is not None:
            out.append(text)
    return tuple(dict.fromkeys(out))


@lru_cache(maxsize=256)
def solved(exercise_id: str) -> tuple[catalogue.Exercise, Solution]:
    """An exercise of the catalogue (or a practice set) and its solution, solved once."""
    ex = catalogue.get(exercise_id)
    return ex, ex.solve()


def check_exercise(
    exercise_id: str,
    answer_text: str | Answer,
    tolerance: float | None = None,
    *,
    course: Course = NO_COURSE,
) -> Verdict:
    """Mark an answer to an exercise by its id (``raysolve check ID ANSWER``); the id is read
    whatever its case, and ``course`` is the teacher's course file."""
    try:
        ex, solution = solved(exercise_id.strip().lower())
    except catalogue.UnknownExercise:
        catalogue.find(exercise_id)  # raises it again, naming the id as typed
        raise
    settings = settings_for(ex.id, ex.kind, course)
    key = (ex.id, tolerance, course)
    setup = _SETUPS.get(key)
    if setup is None or setup.solution is not solution or setup.settings is not settings:
        if len(_SETUPS) >= 256:
            _SETUPS.clear()
        require = frozenset(("side",) if "side" in ex.answer else ())
        setup = _SETUPS[key] = _setup(solution, tolerance, require, ex.id, settings)
    return _mark(setup, answer_text)


#: each exercise's setup (by id, tolerance and course), made once for every answer to it (a
#: class's batch); made again when its solution or its settings are no longer the ones in force
_SETUPS: dict[tuple, _Setup] = {}
