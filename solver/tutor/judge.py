"""The tutor's one door into the judge: one line judged given the lines before it, what a line is
about (so the tutor can tell which step of the solution it reaches), and the answer the lines
reach, marked as ``raysolve check`` marks it.

This is the only module of the tutor that calls into :mod:`solver.check.working`; when the one
judge over the solution graph lands, it is the module to switch to it.
"""

from __future__ import annotations

from collections.abc import Iterable
from copy import deepcopy
from dataclasses import dataclass
from typing import Any

from ..core.results import Solution
from ..errors import RaysolveError
from ..words import tutor_line as _say


class TutorError(RaysolveError):
    """A problem or a session the tutor cannot take (one clear line, exit 2)."""


@dataclass(frozen=True)
class About:
    """What a line is about: the names it gives values to (``x``, ``P(2/3)``, ``n·v``, ``eq`` for
    an equation in t, ``role:first`` for a point given a role by words, ``words`` for words only)
    and the steps of the working its judgements name (``parametric``, ``collect``, ``side`` …)."""

    heads: frozenset[str]
    steps: frozenset[str]

    @property
    def loose(self) -> frozenset[str]:
        """The heads without their argument: P(2/3) is a P."""
        return frozenset(h.split("(", 1)[0] if not h.startswith("(") else h for h in self.heads)


@dataclass(frozen=True)
class Seen:
    """What the judge took from one line (numbered from 1): its equation in t (a TEquation),
    its t values, its point (t, P); None where the line gave none."""

    line: int
    equation: Any = None
    ts: tuple | None = None
    point: tuple | None = None


class Judge:
    """One session's judge: the facts of the problem and what the lines so far have said."""

    def __init__(
        self,
        solution: Solution,
        exercise: str | None = None,
        tolerance: float | None = None,
        require: Iterable[str] = (),
        course: Any = None,
    ) -> None:
        from ..check.settings import NO_COURSE
        from ..check.working import Session, rules_in_force

        self.solution = solution
        self.exercise = exercise
        self.tolerance = tolerance
        self.require = tuple(require)
        self.course = course  # None: no course file
        rules = rules_in_force(solution.kind, exercise, tolerance, course or NO_COURSE)
        try:  # the judge's own session: a line in, its verdict out, the graph's next step
            self.session = Session(solution, rules)
        except (KeyError, AttributeError, TypeError):
            raise TutorError(_say("cannot-judge", kind=solution.kind)) from None
        self.state = self.session.state  # the lines under the answer's number rule
        self.seen: list[Seen] = []  # what each line gave, in order

    def line(self, number: int, text: str) -> Any:
        """The verdict of one line (a LineCheck: verdict, findings, why()), given the lines
        judged before it (numbered from 1, ``number`` being the next); the line's values are
        remembered for those after it."""
        assert number == len(self.session.lines) + 1, (number, len(self.session.lines))
        try:
            check = self.session.judge(text)
        except (KeyError, AttributeError, IndexError) as err:  # a kind the checker half-knows
            raise TutorError(_say("cannot-judge-line", kind=self.solution.kind)) from err
        self.seen.append(_seen(self.state, number))
        return check

    def trial(self, text: str) -> str:
        """The verdict ``text`` would get as the next line, the session left as it was (the
        judge works on a copy of its state: a bottom-out line is tried before it is given)."""
        from ..check.working.api import judge_line

        st = self.state
        memo = {id(st.facts): st.facts, id(st.rules): st.rules}
        copy = deepcopy(st, memo)
        try:
            return judge_line(len(self.session.lines) + 1, text, copy).verdict
        except (RaysolveError, KeyError, AttributeError, IndexError, ValueError, TypeError):
            return "unread"

    def latest(self, what: str) -> Seen | None:
        """The latest line that gave ``what`` (equation, ts, point) and is not marked wrong."""
        wrong = self.state.wrong_lines
        return next(
            (
                s
                for s in reversed(self.seen)
                if getattr(s, what) is not None and s.line not in wrong
            ),
            None,
        )

    def own_ts(self) -> tuple | None:
        """The student's own t values: the real roots of their latest equation in t not marked
        wrong, else the values of their latest t line not marked wrong (None: neither)."""
        from ..core.exact import T, real_roots

        eq = self.latest("equation")
        if eq is not None and T in eq.equation.expr.free_symbols:
            return real_roots(eq.equation.expr) or None
        ts = self.latest("ts")
        return ts.ts if ts is not None else None

    def reached(self) -> frozenset[str]:
        """The solution graph's quantities the lines that follow have reached (with what each
        follows from)."""
        return frozenset(self.session.reached())

    def about(self, text: str, check: Any) -> About:
        """What the line ``text`` (judged as ``check``) is about."""
        from ..check.working.claims import role_of
        from ..parse.working import Chain, Words, canon, read_line

        steps = frozenset(f.step for f in check.findings if f.step)
        heads: set[str] = set()
        try:
            line = read_line(text)
        except (RaysolveError, ValueError, TypeError):
            return About(frozenset(), steps)
        for part in line.parts:
            if isinstance(part, Words):
                role = role_of(part.words)
                if role:
                    heads.add(f"role:{role}")
            elif isinstance(part, Chain) and part.members:
                heads.add(_head(part, canon))
        return About(frozenset(heads or {"words"}), steps)

    def answer_text(self) -> str | None:
        """The answer the lines so far reach, as ``check`` shows it (None: none yet)."""
        final = self._answer()
        return final.text if final is not None else None

    def _answer(self) -> Any:
        """The answer the lines reach, read as ``--working`` reads it (its last line's own text
        where that holds only answer claims, else the claims its lines built)."""
        from ..check.working.api import reached_answer

        return reached_answer(self.solution, tuple(self.session.lines), self.state)

    def final(self) -> Any:
        """The answer the lines reach, marked as ``check`` marks it (a Verdict), or None."""
        answer = self._answer()  # the lines' final claims, as the pieces check marks
        if answer is None or not answer.pieces:
            return None
        from ..check.engine import check_exercise, check_solution
        from ..check.settings import NO_COURSE, settings_for

        course = self.course if self.course is not None else NO_COURSE
        try:
            if self.exercise is not None:
                return check_exercise(self.exercise, answer, self.tolerance, course=course)
            settings = settings_for(None, self.solution.kind, course)
            return check_solution(
                self.solution, answer, self.tolerance, require=self.require, settings=settings
            )
        except (ValueError, TypeError):  # a ParseError: the answer cannot be marked yet
            return None

    def own(self) -> dict[str, Any]:
        """The student's own accepted values of the problem's names (where they gave none, the
        graph's value worked out again from theirs, else the true one), and a, b, c of their
        quadratic: the numbers a teaching hint is written with."""
        state, own = self.state, self.accepted()
        graph = state.facts
        out: dict[str, Any] = dict(state.facts.names)
        out.update((k, graph.value(k, own)) for k in list(out) if k in graph)
        out.update(own)
        mine = state.equation is not None and state.equation.line not in state.wrong_lines
        out.update((k, v) for k, v in state.coefficients(own=mine).items() if k != "Δ")
        return out

    def accepted(self, exact: bool = False) -> dict[str, Any]:
        """The values the student stated on lines not marked wrong (``exact``: and written
        exactly, not as decimals to the digits written), by name: n, L, P, n·L, n·v …"""
        from ..check.working.state import PRODUCTS

        state = self.state
        found = dict(state.names)
        found.update((k, state.quantities[p]) for k, p in PRODUCTS.items() if p in state.quantities)
        out: dict[str, Any] = {}
        for name, stated in found.items():
            if stated.line in state.wrong_lines:
                continue
            if exact and any(p is not None for p in stated.places):
                continue
            out[name] = stated.value
        return out


def _seen(state: Any, number: int) -> Seen:
    """What the state took from line ``number``."""

    def at(st: Any) -> bool:
        return st is not None and st.line == number

    equation = state.equation.value if at(state.equation) else None
    ts = tuple(state.tvals.value[0]) if at(state.tvals) else None
    point = state.points[-1].value if state.points and at(state.points[-1]) else None
    return Seen(number, equation, ts, point)


def _head(chain: Any, canon: Any) -> str:
    label = chain.label
    if label is not None:
        name = canon(label.name)
        if label.arg is not None:
            return f"{name}({''.join(label.arg.text.split())})"
        return name
    first = "".join(chain.members[0].text.split())
    if len(chain.members) > 1 and "t" in first and not set(first) & set("xyzPnLR"):
        return "eq"
    return first
