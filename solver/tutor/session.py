"""A tutoring session: the student writes the working one line at a time; each line is judged at
once (follows, wrong with why, not read, note, with follow-through), and help comes on request,
for the first step of the solution the student has not yet reached, in three hints: pointing
(what to do), teaching (how, with the student's own numbers) and bottom-out (the line itself).

Library first: :class:`solver.api.Tutor` builds one from an id, a question or typed-in inputs;
then ``.question``, ``.answer(line)``, ``.hint()``, ``.why()``, ``.summary()``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..check.jsonout import line_json
from ..core.results import Solution
from ..words import tutor_line, wording
from .asking import request
from .course import LEVELS, HintCosts
from .follow import MISSES, SKIP, line_of, own_line, reworked
from .judge import Judge, TutorError
from .plan import Step, hint_words, plan_of
from .reach import place, reach
from .records import Hint, Reply, Summary

MAX_LINES = 200


def say(key: str, style: str = "unicode", **values: Any) -> str:
    return tutor_line(key, style == "ascii", **values)


@dataclass
class _Entry:
    check: Any
    given: bool = False


@dataclass
class Session:
    """One session on one problem's solution (:class:`Tutor` builds one from what a student
    types)."""

    solution: Solution
    question: str
    exercise: str | None = None
    costs: HintCosts = field(default_factory=HintCosts)
    style: str = "unicode"
    course: Any = None
    tolerance: float | None = None

    def __post_init__(self) -> None:
        require = ("side",) if "side" in self._fields() else ()
        if self.exercise is not None:
            from .. import catalogue

            require = ("side",) if "side" in catalogue.get(self.exercise).answer else ()

        def judge() -> Judge:
            return Judge(self.solution, self.exercise, self.tolerance, require, self.course)

        self._new_judge = judge
        self._judge = judge()  # a kind the judge cannot take is refused here, at once
        self._plan: tuple[Step, ...] | None = None
        self._pending: list[tuple[str, Any]] = []  # lines judged before the plan was made
        self._reached: set[int] = set()
        self._given: set[int] = set()  # the steps a bottom-out hint gave
        self._by_hints = False  # the line that ended the session was a bottom-out hint
        self._entries: list[_Entry] = []
        self._level: dict[int, int] = {}
        self._placed: dict[int, int] = {}  # a line's equation in t: the step it reached
        self._slip: tuple[int, str, int | None] | None = None  # the last line, when wrong
        self.hints_used = dict.fromkeys(LEVELS, 0)
        self.events: list[dict[str, Any]] = []
        self.done = False
        self._final: Any = None

    # ----- building ------------------------------------------------------------------------

    @property
    def plan(self) -> tuple[Step, ...]:
        """The steps of the solution, made the first time they are needed (after the first
        verdict, so that it is printed at once), then the lines judged before are placed."""
        if self._plan is None:
            self._plan = plan_of(self._new_judge, self.solution, self.style)
            if not self._plan:
                raise TutorError(say("no-steps", kind=self.solution.kind))
            pending, self._pending = self._pending, []
            for text, check in pending:
                self._reach(text, check)
        return self._plan

    def _fields(self) -> tuple[str, ...]:
        from ..problems import of

        return of(self.solution.kind).answer.fields(self.solution)

    # ----- the session -----------------------------------------------------------------------

    @property
    def number(self) -> int:
        """The number the next line gets (from 1)."""
        return len(self._entries) + 1

    def answer(self, text: str) -> Reply | Hint:
        """Judge one line of the student's working, given the lines before it. A line that asks
        for a hint ("Hint?", "I'm stuck": :func:`~.asking.request`, as ``raysolve tutor`` reads
        it) is no line of working: it gets the next hint, a :class:`Hint`. Another command
        (why, show, answer, quit, help) is refused: it has its own method."""
        command = request(text)
        if command == "hint":
            return self.hint()
        if command is not None:
            raise TutorError(say("command-not-line", command=command))
        if self.done:
            raise TutorError(say("done"))
        if len(self._entries) >= MAX_LINES:
            raise TutorError(say("too-long", count=MAX_LINES))
        check = self._judge.line(self.number, text)
        self._entries.append(_Entry(check))
        if self._plan is None:
            self._pending.append((text, check))
        else:
            self._reach(text, check)
        reply = self._reply(check)
        self.events.append({"event": "line", **line_json(check)})
        return reply

    def _reply(self, check: Any) -> Reply:
        self._update_done()
        return Reply(
            check.line, check.text, check.verdict, check.why(self.style), check.step, self.done
        )

    def _reach(self, text: str, check: Any) -> None:
        """Mark the steps this line reaches (:func:`~solver.tutor.reach.place`) and those the
        graph counts as reached."""
        self._slip = None
        if check.verdict == "unread":
            return
        found = place(self.plan, self._reached, self._judge, text, check)
        self._placed_at(check.line, found)
        self._reach_names()
        if check.verdict == "wrong":  # the next hint is about this line: how to redo its step
            self._slip = (check.line, check.text, found)
            if found is not None:
                self._level[found] = 0

    def _reach_names(self) -> None:
        """The steps whose quantities the graph counts as reached (a value reached reaches what
        it follows from: t reaches the equation in t)."""
        reached = self._judge.reached()
        for i, step in enumerate(self.plan):
            said = step.final and step.math is None  # an answer line: reached by a line saying it
            if step.names and step.names <= reached and not said:
                self._reached.add(i)

    def _reach_step(self, found: int, heads: frozenset[str]) -> None:
        reach(self.plan, self._reached, found, heads)

    def _placed_at(self, line: int, found: int | None) -> None:
        """Remember the step a line's equation in t reached: the t and the points after it
        are worked out from the student's equation only for the steps that follow from it."""
        if found is not None and self._judge.seen[line - 1].equation is not None:
            self._placed[line] = found

    def _update_done(self) -> None:
        """The session is over when the working's answer, marked as ``check`` marks it, has
        every part the question asks for, and is right or the lines stating the answer (the
        last steps of the solution) are reached: a working with a slip ends when it states its
        own answer, not when the checker could first piece one together from it."""
        verdict = self._judge.final()
        self._final = verdict
        if verdict is None or not verdict.parts:
            return
        if any(p.how == "missing" for p in verdict.parts):
            return
        if verdict.correct:
            self.done = True
            return
        finals = [i for i, s in enumerate(self.plan) if s.final]
        self.done = all(i in self._reached for i in finals)

    def next_step(self) -> int | None:
        """The step to help with: the first not yet reached after the furthest step the student
        has reached (the steps they went past are another route, not a step they owe), else the
        first not reached at all; None when every step is reached. (The steps are the lines of
        the engine's working, finer than the solution graph's quantities, which mark them
        reached: see :meth:`_reach_names`.)"""
        todo = [i for i in range(len(self.plan)) if i not in self._reached]
        if not todo:
            return None
        furthest = max(self._reached, default=-1)
        return next((i for i in todo if i > furthest), todo[0])

    def hint(self) -> Hint:
        """The next hint for the next step: pointing, then teaching, then the line itself (which
        then joins the working, so the next hint is about the step after it). After a line
        marked wrong the step is the one that line took, to be done again, and the first hint
        names the line."""
        plan = self.plan  # made now, placing the lines judged before it (and their slip)
        slip = self._slip if not self.done else None
        i = slip[2] if slip is not None and slip[2] is not None else self.next_step()
        if i is None or self.done:
            return Hint("none", say("hint-none", self.style), "")
        mine, values = own_line(
            self._judge, plan, i, self.style, self._placed
        )  # from the student's values
        while mine is SKIP and slip is None:  # nothing to do on their values: the step after
            self._reached.add(i)
            i = self.next_step()
            if i is None:
                return Hint("none", say("hint-none", self.style), "")
            mine, values = own_line(self._judge, plan, i, self.style, self._placed)
        if mine is SKIP:
            mine = None
        level = self._level.get(i, 0)
        step = plan[i]
        name = LEVELS[level]
        if mine is MISSES:  # no real root on their values: the rest is that it misses
            return self._misses(i, level, values)
        if name == "bottom-out":
            own = self._judge.accepted(exact=True)
            text = line_of(plan, i, reworked(self.solution, own, self.style))
            if mine is not None and self._judge.trial(mine) != "unread":
                text = mine  # their own values' line (the notes' would contradict their lines)
        else:
            text = self._words(step, name, values)
        if slip is not None and name == "pointing":
            text = say("pointing-redo", self.style, number=slip[0], line=slip[1], hint=text)
        self.hints_used[name] += 1
        self._level[i] = min(level + 1, 2)
        hint = Hint(name, text, step.key, text if name == "bottom-out" else "")
        self.events.append({"event": "hint", "level": name, "step": step.key, "text": text})
        if name == "bottom-out":
            self._slip = None
            check = self._judge.line(self.number, text)
            self._entries.append(_Entry(check, given=True))
            self._given.add(i)
            self._reach_step(i, step.about.heads)
            self._placed_at(check.line, i)
            self._reach_names()
            self._update_done()
            self._by_hints = self.done
            self.events.append({"event": "line", "given": True, **line_json(check)})
        return hint

    def _misses(self, i: int, level: int, values: dict[str, Any]) -> Hint:
        """The hint when the student's own quadratic has no real root though the notes' has:
        say that the ray misses (their own conclusion, which the judge follows through); once
        given, the steps that stand on the roots are not theirs to take."""
        name = LEVELS[level]
        text = say(f"misses-{name}", self.style, **values)
        self.hints_used[name] += 1
        self._level[i] = min(level + 1, 2)
        self.events.append({"event": "hint", "level": name, "step": "misses", "text": text})
        if name == "bottom-out":
            check = self._judge.line(self.number, text)
            self._entries.append(_Entry(check, given=True))
            self._reached.update(range(len(self.plan)))  # their working is at its own end
            self._update_done()
            self.done = self.done or self._judge.answer_text() is not None
            self._by_hints = self.done
            self.events.append({"event": "line", "given": True, **line_json(check)})
        return Hint(name, text, "misses", text if name == "bottom-out" else "")

    def _words(self, step: Step, level: str, mine: dict[str, Any]) -> str:
        values = {**self._judge.own(), **step.values, **mine}
        section = "tutor-pointing" if level == "pointing" else "tutor-teaching"
        found = hint_words(section, step.key, values, self.style)
        if found is not None:
            return found
        if step.final:
            part = wording()["tutor-part"].get(step.values.get("part", ""), "")
            return say(f"{level}-answer", self.style, part=part)
        head = ", ".join(sorted(step.about.heads - {"eq", "words"})) or step.text.split("=")[0]
        key = f"{level}-default"
        lines = any(e.check.verdict in ("follows", "wrong") for e in self._entries)
        if level == "teaching" and not lines:
            key = "teaching-default-question"  # no earlier lines: it comes from the question
        return say(key, self.style, head=head, sentence=step.sentence.rstrip(":"))

    def why(self) -> str:
        """Why the last line got its verdict, in the words of ``check --working``."""
        mine = [e for e in self._entries if not e.given]
        if not mine:
            return say("why-none", self.style)
        last = mine[-1].check
        return say("why-line", self.style, number=last.line, why=last.why(self.style))

    def working(self) -> list[tuple[Any, bool]]:
        """Every line so far with its verdict (a LineCheck), and whether a hint gave it."""
        return [(e.check, e.given) for e in self._entries]

    def solution_lines(self) -> list[str]:
        """The engine's working, a line per step of the plan (what `answer` shows)."""
        return [s.text for s in self.plan]

    def reveal(self) -> list[str]:
        """End the session by showing the solution (the `answer` command)."""
        self.events.append({"event": "answer"})
        return self.solution_lines()

    def summary(self) -> Summary:
        import sympy as sp

        mine = [e.check for e in self._entries if not e.given]
        verdict = self._final if self._final is not None else self._judge.final()
        answer_score = verdict.score if verdict is not None else sp.Integer(0)
        cost = self.costs.total(self.hints_used)
        score = max(sp.Integer(0), answer_score - cost)
        result = Summary(
            lines=len(mine),
            follows=sum(1 for c in mine if c.verdict == "follows"),
            slips=tuple(c.line for c in mine if c.verdict == "wrong"),
            unread=sum(1 for c in mine if c.verdict == "unread"),
            hints=dict(self.hints_used),
            given=sum(1 for e in self._entries if e.given),
            answer=self._judge.answer_text(),
            answer_score=answer_score,
            cost=cost,
            score=score,
            done=self.done,
            by_hints=self._by_hints,
        )
        return result

    def transcript(self) -> list[dict[str, Any]]:
        """The session as JSON objects, one per event (a line judged, a hint shown), then the
        summary: what ``--transcript FILE`` writes, a line each."""
        return [*self.events, {"event": "summary", **self.summary().json()}]


def title_of(solution: Solution, style: str = "unicode") -> str:
    """The question of a problem typed in: its working's title (where does the ray … meet …?)."""
    from functools import partial

    from ..printing import fmt
    from ..words import title

    return title(solution.derivation, partial(fmt, style=style))


class Tutor(Session):
    """A tutoring session (``raysolve tutor``): ``Tutor("plane-example")`` (a catalogue or
    practice id), ``Tutor.for_question(text)`` or ``Tutor.for_problem("sphere", ray=…,
    sphere=…)``; then ``.question``, ``.answer(line)`` (a verdict; the hint for "Hint?"),
    ``.hint()``, ``.why()``, ``.summary()`` and ``.transcript()``. Options: ``costs``
    (HintCosts), ``course``, ``style``."""

    def __init__(self, exercise_id: str | None = None, **options: Any) -> None:
        if exercise_id is not None:
            from .. import catalogue

            ex = catalogue.find(exercise_id)  # any case; an unknown id named as typed
            found = {"solution": ex.solve(), "question": ex.question, "exercise": ex.id}
            options = found | options
        super().__init__(**options)

    @classmethod
    def for_exercise(cls, exercise_id: str, **options: Any) -> Tutor:
        return cls(exercise_id, **options)

    @classmethod
    def for_question(cls, text: str, **options: Any) -> Tutor:
        """A session on a question pasted as printed."""
        from ..api import solve_text
        from ..parse.question import read_question

        reading = read_question(text)
        solution = solve_text(reading.kind, **reading.inputs)
        return cls(solution=solution, question=" ".join(text.split()), **options)

    @classmethod
    def for_problem(cls, kind: str, **texts: Any) -> Tutor:
        """A session on a problem typed in as the solving commands take it (``kind``: a shape,
        'reflect' or 'normal'; ``texts``: ray=…, sphere=…, direction=…, mirror=…)."""
        from ..api import solve_text

        options = {k: texts.pop(k) for k in ("costs", "style", "course", "tolerance") if k in texts}
        solution = solve_text(kind, **texts)
        style = options.get("style", "unicode")
        return cls(solution=solution, question=title_of(solution, style), **options)
