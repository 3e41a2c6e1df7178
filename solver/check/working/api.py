"""The entry points: a working (text) checked against a solved problem or a catalogue exercise,
and the judge they share: each line read, its maths and its words judged against the facts and
the student's own earlier lines, and given a verdict (follows, wrong, unread, note)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import sympy as sp

from ...core.exact import T
from ...core.results import Solution
from ...core.vector import Vec3
from ...errors import LimitError, NegativeRoot, RaysolveError
from ...filein import read_regular, read_stdin
from ...limits import MAX_WORKING_BYTES
from ...parse import MAX_LENGTH
from ...parse.answer.grammar import hint
from ...parse.working import T_ENTRY, T_EXIT, Chain, Line, read_line
from ...tutor.transcript import working_of
from ..engine import check_solution, solved
from ..rules import DIGITS, Rules, relative_option
from ..settings import NO_COURSE, Course, settings_for
from . import facts
from . import subjects as S
from .answer import answer_text, keep_coordinates
from .chains import evaluate, judge_chain, judge_interval, symbols
from .claims import assign_roles, role_findings, t_relation, trailing_role, word_claims
from .equations import judge_entry_t, judge_equation, judge_t
from .facts import State, Stated
from .findings import Finding, LineCheck, WorkingCheck, right, say, wrong
from .numbers import RULES
from .subjects import is_t
from .tslips import negative_root

MAX_LINES = 200
X, Y, Z = (sp.Symbol(a, real=True) for a in "xyz")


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
    final = answer if answer is not None else answer_text(state)
    if final is None:
        return WorkingCheck(solution.kind, lines, None, None, _no_answer(solution.kind), exercise)
    try:
        verdict = check_solution(
            solution, final, tolerance, require=require, exercise=exercise, settings=settings
        )
    except (ValueError, TypeError) as err:  # ParseError, and anything else the marker refuses
        # an answer the lines gave that is no answer (R = 2(n·L)n − L): nothing to mark
        said = str(err) if answer is not None else _no_answer(solution.kind)
        return WorkingCheck(solution.kind, lines, None, final, said, exercise)
    return WorkingCheck(solution.kind, lines, verdict, final, None, exercise)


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
        self.state = State(facts.facts_of(solution), rules=rules or relative_option(None))
        self.lines: list = []

    @property
    def graph(self):
        """The solution graph (:class:`solver.check.graph.Graph`) the lines are judged against."""
        return self.state.facts.graph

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
        """The final answer the lines reach so far, as ``raysolve check`` reads it."""
        return answer_text(self.state)


# ----- the judge of each line ------------------------------------------------------------------


def judge_lines(
    solution: Solution, text: str, rules: Rules = DIGITS
) -> tuple[tuple[LineCheck, ...], State]:
    """Every non-blank line of ``text`` judged in order (numbered from 1, blank lines counted)."""
    lines = text.splitlines()
    if len([ln for ln in lines if ln.strip()]) > MAX_LINES:
        raise LimitError(
            f"the working has more than {MAX_LINES} lines: raysolve checks at most that"
        )
    state = State(facts.facts_of(solution), rules=rules)
    out = []
    for number, raw in enumerate(lines, 1):
        if raw.strip():
            out.append(judge_line(number, raw.rstrip(), state))
    return tuple(out), state


def judge_line(number: int, raw: str, state: State) -> LineCheck:
    """One line's verdict, given the state the lines before it left (state in, verdict out; the
    state takes the line's values). A line that cannot be read is 'unread', and the rest goes
    on. Every number is judged under ``state.rules``."""
    token = RULES.set(state.rules)
    state.number = number
    try:
        check = _judge_line(number, raw, state)
    finally:
        RULES.reset(token)
    if check.verdict == "wrong":
        state.wrong_lines.add(number)
    return check


def _judge_line(number: int, raw: str, state: State) -> LineCheck:
    if raw.rstrip().endswith("?"):  # a question (the problem as asked) claims nothing
        return LineCheck(number, raw, "note", (right("note", ""),))
    try:
        if len(raw) > MAX_LENGTH:
            raise RaysolveError(f"the line is longer than {MAX_LENGTH} characters")
        findings = judge_interval(raw, state)  # 0 ≤ x ≤ 5, t ∈ [−2, 8]
        if findings is None:
            findings = _findings(read_line(raw), number, state)
    except NegativeRoot as err:  # t = (12 ± √(144 − 180))/12: their own Δ, worked out negative
        findings = negative_root(err.value, raw, number, state)
        if findings is None:
            return _unread(number, raw, str(err))
    except (RaysolveError, ValueError, TypeError, ZeroDivisionError) as err:
        message = str(err) if isinstance(err, RaysolveError) else None  # sympy refusing a value
        return _unread(
            number, raw, message or f"this line cannot be worked out ({type(err).__name__})"
        )
    judged = [f for f in findings if f.key != "note"]
    if not judged:
        return LineCheck(number, raw, "note", (right("note", ""),))
    verdict = "follows" if all(f.ok for f in judged) else "wrong"
    return LineCheck(number, raw, verdict, tuple(judged))


def _unread(number: int, raw: str, message: str) -> LineCheck:
    """A line that cannot be read: 'unread', and why."""
    return LineCheck(number, raw, "unread", (Finding(False, "unread", {"message": message}),))


def _findings(line: Line, number: int, state: State) -> list[Finding]:
    roles = assign_roles(line, state.carried)
    state.carried = trailing_role(line)
    findings: list[Finding] = []
    t_chains = {id(c): run for run in _t_runs(line) for c in run}
    for i, part in enumerate(line.parts):
        if not isinstance(part, Chain):
            continue
        before = S.words_before(line, i)
        try:
            found = _chain_findings(part, i, line, number, state, roles, t_chains, before)
        except RaysolveError:
            if not before & S.CONDITION:
                raise
            found = [right("note", "")]  # "on the side when ‖w⊥ + t v⊥‖ = r": a condition
        findings += found
    findings += word_claims(line, roles, number, state)
    keep_coordinates(line, number, state)  # for the answer's point
    return findings


def _chain_findings(part, i, line, number, state, roles, t_chains, before) -> list[Finding]:
    findings: list[Finding] = []
    if before & S.DENIED and part.relation is not None and part.label is None:
        held = [f for f in judge_chain(part, line, number, state, "") if f.key != "note"]
        if not held:
            return [right("note", "")]  # outside 0 ≤ x ≤ 8: a slab of space, no claim
        if all(f.ok for f in held):
            last = (part.relation, *part.more)[-1][1]
            said = line.text[part.members[0].column : last.column + len(last.text)]
            return [wrong("relation-denied", "sign", given=said)]
        return [right("follows-true", "sign")]
    if not roles.get(i) and S.restated(part, line, state):
        return [right("note", "")]
    if id(part) in t_chains:
        if part is t_chains[id(part)][0]:  # y = 10: 3 + t = 10, t = 7: after its equation
            findings += judge_t(t_chains[id(part)], line, number, state)
            state.last = None
        return findings
    if part.label is not None and part.label.name in T_ENTRY | T_EXIT and not part.continued:
        findings += judge_entry_t(part, line, number, state)  # t_in = 5, t_out = 7
        return findings
    if is_t(part, line, state):  # t > 0 among words: a claim about the line's t
        findings.append(t_relation(part, line, state))
        return findings
    split = _coordinate_equation(part, line, state)
    if split is not None:  # x = 8 − t = 5: the ray's x, then an equation for its face
        findings += judge_chain(split[0], line, number, state, "")
        findings += judge_equation(split[1], line, number, state)
        state.last = None
        return findings
    if not part.continued and part.label is None and _in_t(part, line, state):
        findings += judge_equation(part, line, number, state)
        state.last = None  # an equation is not carried on by a line that starts with '='
        return findings
    role = roles.get(i, "")
    findings += judge_chain(part, line, number, state, role)
    if role and part.label is not None:
        findings += role_findings(part, role, line, number, state)
    elif role and part.label is None and len(part.members) == 1:
        value = evaluate(line, part.members[0], state)[0]
        if isinstance(value, Vec3):
            state.claims.append((role, Stated(value, number, part.members[0].text)))
    return findings


def _coordinate_equation(chain: Chain, line: Line, state: State) -> tuple[Chain, Chain] | None:
    """``x = 8 − t = 5`` as ``x = 8 − t`` and ``8 − t = 5`` (None for any other chain)."""
    label, members = chain.label, chain.members
    if label is None or label.name not in "xyz" or len(members) < 2 or chain.continued:
        return None
    first, last = (symbols(evaluate(line, m, state)) for m in (members[0], members[-1]))
    if T not in first or last:
        return None
    return Chain(members[:-1], label), Chain((members[-2], members[-1]))


def _t_runs(line: Line) -> list[list[Chain]]:
    """The runs of t = … chains, each judged where it stands; a lone number after 'or' or
    'and' lists the run on (t = (6 ± 2)/4 = 2 or 1)."""
    runs: list[list[Chain]] = [[]]
    listing = False
    for part in line.parts:
        if not isinstance(part, Chain):
            listing = bool(runs[-1]) and set(getattr(part, "words", ())) <= {"or", "and"}
            continue
        lone = part.label is None and len(part.members) == 1 and part.relation is None
        lone = lone and "," not in part.members[0].text  # a number, not a point
        if _is_t_values(part) or (listing and lone):
            runs[-1].append(part)
        elif runs[-1]:
            runs.append([])
        listing = False
    return runs


def _is_t_values(chain: Chain) -> bool:
    return chain.label is not None and chain.label.name == "t" and not chain.continued


def _in_t(chain: Chain, line: Line, state: State) -> bool:
    """An equation whose sides are in t only (not x, y, z): t as written, though its terms may
    cancel (a ray parallel to the plane), or an equation of numbers only after the ray's
    equation has lost its t (0 = −5)."""
    if len(chain.members) < 2:
        return False
    found = set()
    for span in chain.members:
        found |= symbols(evaluate(line, span, state))
    if found & {X, Y, Z}:
        return False
    tokens = line.parsers[0].tokens
    written = any(
        tok.kind == "name" and tok.text == "t"
        for span in chain.members
        for tok in tokens[span.start : span.end]
    )
    true = state.facts.equation
    cancelled = true is not None and not true.free_symbols and state.equation is not None
    return T in found or written or (cancelled and not found and len(chain.members) == 2)
