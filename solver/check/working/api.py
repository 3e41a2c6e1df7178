"""The entry points: a working (a file, standard input or text) checked against a solved problem
or a catalogue exercise, its final answer marked as ``raysolve check`` marks it, and the tutor's
:class:`Session`, which takes one line at a time; every line is judged by :mod:`.judge`."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path

from ...core.results import Solution
from ...errors import RaysolveError
from ...filein import read_regular, read_stdin
from ...limits import MAX_WORKING_BYTES
from ...parse.answer.grammar import Answer, hint
from ...tutor.transcript import working_of
from ..engine import check_solution, solved
from ..graph import graph_of
from ..rules import Rules, relative_option
from ..settings import NO_COURSE, Course, settings_for
from .final import final_answer, said_answer
from .findings import WorkingCheck, say, wrong
from .judge import judge_line, judge_lines
from .state import State


class WorkingError(RaysolveError):
    """A working that cannot be checked at all: no file, not text, or no line in it."""


def read_working(source: str) -> str:
    """The text of ``--working FILE`` (``-`` for standard input)."""
    most = MAX_WORKING_BYTES
    if source == "-":
        text = read_stdin(most, "working")
        size = len(text.encode("utf-8", "surrogateescape"))
    else:
        path = Path(source)
        try:
            data = read_regular(path, most, "working")
            size = len(data)
            text = data[:most].decode("utf-8") if size <= most else ""
        except FileNotFoundError:
            raise WorkingError(f"cannot read the working {source}: there is no such file") from None
        except IsADirectoryError:
            raise WorkingError(f"cannot read the working {source}: it is a folder") from None
        except UnicodeDecodeError:
            raise WorkingError(f"the working {source} is not a UTF-8 text file") from None
        except OSError as err:
            raise WorkingError(f"cannot read the working {source}: {err.strerror or err}") from None
    if size > most:
        raise WorkingError(
            f"the working is more than {most:,} bytes long; raysolve reads at most {most:,} "
            "(a working is one step a line)"
        )
    text = text.removeprefix("\ufeff")  # a byte-order mark (Notepad's), from a file or stdin
    if "\x00" in text:
        raise WorkingError("the working is not plain text (it has NUL bytes in it)")
    text = working_of(text)  # a tutor's transcript (raysolve tutor --transcript) is its lines
    if not text.strip():
        raise WorkingError("the working is empty: write one step a line")
    return text


def check_working(
    solution: Solution,
    text: str,
    *,
    answer: str | None = None,
    tolerance: float | None = None,
    require: Iterable[str] = (),
    exercise: str | None = None,
    course: Course = NO_COURSE,
) -> WorkingCheck:
    """Check every line of ``text`` against ``solution``, and mark the final answer (``answer``,
    or the one the working reaches) as ``check_solution`` marks it: the lines and the answer
    under one number rule (the course's, the exercise's, or ``tolerance``)."""
    if not text.strip():
        raise WorkingError("the working is empty: write one step a line")
    settings = settings_for(exercise, solution.kind, course)
    rules = rules_in_force(solution.kind, exercise, tolerance, course)
    lines, state = judge_lines(solution, text, rules)
    final = answer if answer is not None else reached_answer(solution, lines, state)
    if final is None:
        return WorkingCheck(solution.kind, lines, None, None, _no_answer(solution.kind), exercise)
    shown = final if isinstance(final, str) else final.text
    if not isinstance(final, str) and not final.pieces:  # R = 2(n·L)n − L: nothing to mark
        return WorkingCheck(solution.kind, lines, None, shown, _no_answer(solution.kind), exercise)
    try:
        verdict = check_solution(
            solution, final, tolerance, require=require, exercise=exercise, settings=settings
        )
    except (ValueError, TypeError) as err:  # ParseError, and anything else the marker refuses
        said = str(err) if answer is not None else _no_answer(solution.kind)
        return WorkingCheck(solution.kind, lines, None, shown, said, exercise)
    return WorkingCheck(
        solution.kind, _as_marked(lines, final, verdict), verdict, shown, None, exercise
    )


def _as_marked(lines: tuple, final: str | Answer, verdict) -> tuple:
    """The lines, the last one marked as ``raysolve check`` marks it when it is the answer
    marked (its own text): a part of it that check marks wrong makes it ✗, with check's
    reasons, even where the line judge found each claim true of the problem (``unit normal
    (5, 0, 0)``, a root given twice). A part it leaves out does not (a working may stop
    short), nor a line with no point (``t = −1`` is a step), nor one after a slip (it is judged
    on the student's own values: the slip is marked once, where it was made) or after a note
    (``the point is off the cap:``, the point a step aside)."""
    if isinstance(final, str) or not lines or final.text != lines[-1].text:
        return lines
    last = lines[-1]
    if not final.of("point") or last.verdict == "wrong" or not marked_wrong(verdict):
        return lines
    if _own(last) or any(ln.verdict in ("wrong", "note") for ln in lines[:-1]):
        return lines
    code = verdict.codes[0] if verdict.codes else ""
    finding = wrong("answer-marked", "answer", code, verdict=verdict)
    return (*lines[:-1], replace(last, verdict="wrong", findings=(*last.findings, finding)))


def _own(line) -> bool:
    """The line follows from the student's own values (after a slip, marked once there)."""
    return any(f.key.startswith("follows-own") for f in line.findings)


def marked_wrong(verdict) -> bool:
    """Whether check marks a part the answer gives wrong (not one it leaves out)."""
    return any(p.given is not None and not p.credit for p in verdict.parts)


def reached_answer(solution: Solution, lines: tuple, state: State) -> Answer | None:
    """The answer the working reaches: its last line's own text where it holds only answer
    claims (read as ``raysolve check`` reads it) and gives every claim the working reached;
    else the claims its lines built, as pieces."""
    said = said_answer(lines[-1].text, hint(solution.kind)) if lines else None
    built = final_answer(state)
    if said is None or (built is not None and _short_of(said, built)):
        return built  # the last line gives only some of what the working reached
    return said


def _short_of(said: Answer, built: Answer) -> bool:
    """The last line gives fewer claims of some kind than the working built: fewer points
    (``P(6) = B`` after ``P(3) = A``), or no side where an earlier line said it (``behind``
    before ``P = (…)``)."""
    return any(len(said.of(k)) < len(built.of(k)) for k in {p.kind for p in built.pieces})


def _no_answer(kind: str) -> str:
    """What a working that reaches no answer to mark is told: how to end it with one."""
    return say("no-answer", {"hint": hint(kind)})


def rules_in_force(
    kind: str, exercise: str | None, tolerance: float | None, course: Course = NO_COURSE
) -> Rules:
    """The number rule that marks an answer to this exercise (or problem): the same for its
    working's lines."""
    return relative_option(tolerance, settings_for(exercise, kind, course).rules)


def check_exercise_working(
    exercise_id: str,
    text: str,
    answer: str | None = None,
    tolerance: float | None = None,
    course: Course = NO_COURSE,
) -> WorkingCheck:
    """Check a working of a catalogue exercise (``raysolve check ID --working FILE``): its lines
    under the exercise's rule, its final answer as :func:`solver.check.check_exercise` marks it
    (the side too where the exercise asks it)."""
    ex, solution = solved(exercise_id)
    require = ("side",) if "side" in ex.answer else ()
    return check_working(
        solution,
        text,
        answer=answer,
        tolerance=tolerance,
        require=require,
        exercise=ex.id,
        course=course,
    )


class Session:
    """A working judged one line at a time, as a tutor takes it: the state the lines before
    left goes in, the line's verdict comes out (``judge``), and the solution graph says what is
    still to reach (``next_unreached``). The same judge as :func:`check_working`.

    ``solution``: the solved problem; ``rules``: the number rule (the course's, the exercise's
    or ``tolerance``: :func:`rules_in_force`)."""

    def __init__(self, solution: Solution, rules: Rules | None = None) -> None:
        self.state = State(graph_of(solution), rules=rules or relative_option(None))
        self.solution = solution
        self.lines: list = []

    @property
    def graph(self):
        """The solution graph (:class:`solver.check.graph.Graph`) the lines are judged against."""
        return self.state.facts

    def judge(self, text: str):
        """The verdict (a :class:`LineCheck`) of the next line, judged after the lines before it
        (numbered from 1); the state takes its values for the lines after it."""
        if not text.strip():
            raise WorkingError("a line of working is empty: write one step")
        check = judge_line(len(self.lines) + 1, text.rstrip(), self.state)
        self.lines.append(check)
        return check

    def reached(self) -> set[str]:
        """The names of the graph's quantities that lines which follow have stated."""
        s, ok = self.state, lambda st: st is not None and st.line not in self.state.wrong_lines
        found = {name for name, st in s.names.items() if ok(st)}
        found |= {"P(t)"} if ok(s.coords) else set()
        found |= {"equation"} if ok(s.equation) else set()
        found |= {"t"} if ok(s.tvals) else set()
        found |= {"points"} if any(ok(p) for p in s.points) else set()
        found |= {"side"} if ok(s.side) else set()
        for role, st in s.claims:
            if ok(st):
                found.add({"miss": "fate", "touch": "fate", "hit": "points"}.get(role, role))
        if "first" in found or ("points" in found and len(self.graph.get("t", ())) <= 1):
            found |= {"first", "points"}
        for key, st in s.quantities.items():
            if ok(st):
                found.add(str(key).replace("*", "·").replace("L·n", "n·L").replace("v·n", "n·v"))
        g = self.graph
        if {"entry", "exit"} & set(g.quantities) and all(
            k in found for k in ("entry", "exit") if k in g
        ):
            found |= {"points", "first"}  # a solid's points are where it enters and leaves
        if "fate" not in found and "first" in found:
            found.add("fate")  # saying where it first meets it says what the ray does
        for name in list(found):  # a value reached means what it follows from was reached
            found |= g.upstream(name)
        return found & set(g.quantities)

    def next_unreached(self):
        """The next step of the solution the lines have not reached (a graph Quantity), or None
        when the working is complete."""
        return self.graph.next_unreached(self.reached())

    def answer(self) -> str | None:
        """The final answer the lines reach so far, as ``raysolve check`` shows it."""
        final = reached_answer(self.solution, tuple(self.lines), self.state)
        return final.text if final is not None else None
