"""The judge of each line: a line read, its maths (chains, equations in t, t values, intervals)
and its words (claims) judged against the facts and the student's own earlier lines, and given
a verdict (follows, wrong, unread, note). State in, verdict out; the state takes the line's
values for the lines after it."""

from __future__ import annotations

from dataclasses import replace

from ...core.exact import T
from ...core.results import Solution
from ...core.vector import Vec3
from ...errors import LimitError, NegativeRoot, RaysolveError
from ...parse import MAX_LENGTH
from ...parse.answers import MARKDOWN
from ...parse.working import (
    T_ENTRY,
    T_EXIT,
    Chain,
    Label,
    Line,
    places_of,
    read_line,
    written_of,
)
from ..graph import graph_of
from ..rules import DIGITS, Rules
from ..values import RULES, may_be_unit
from . import expect as E
from . import subjects as S
from .chains import check_member, judge_chain
from .claims import assign_roles, role_findings, t_relation, trailing_role, word_claims
from .equations import flat_faces, judge_either, judge_equation
from .findings import Finding, LineCheck, right, wrong
from .space import judge_interval
from .state import State, Stated, X, Y, Z, evaluate, symbols
from .subjects import is_t
from .tslips import negative_root
from .tvalues import judge_entry_t, judge_t

MAX_LINES = 200


def judge_lines(
    solution: Solution, text: str, rules: Rules = DIGITS
) -> tuple[tuple[LineCheck, ...], State]:
    """Every non-blank line of ``text`` judged in order (numbered from 1, blank lines counted)."""
    lines = text.splitlines()
    if len([ln for ln in lines if ln.strip()]) > MAX_LINES:
        raise LimitError(
            f"the working has more than {MAX_LINES} lines: raysolve checks at most that"
        )
    state = State(graph_of(solution), rules=rules)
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
    if raw.rstrip().endswith("?") or not MARKDOWN.sub("", raw).strip():
        return LineCheck(number, raw, "note", (right("note", ""),))  # a question; 'i.e.,' alone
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
    t_chains |= {id(c): run for run in _either_runs(line, state) for c in run}
    for i, part in enumerate(line.parts):
        if not isinstance(part, Chain):
            continue
        before = S.words_before(line, i)
        normal, unit = S.names_normal(line, i)
        if part.label is None and normal:  # "unit normal (…)", "the normal is (…)": n, not P
            part = replace(part, label=Label("n", None))
        try:
            found = _chain_findings(part, i, line, number, state, roles, t_chains, before)
            if unit and all(f.ok for f in found):
                found = _unit_normal(part, line, state) or found
        except RaysolveError:
            if not before & S.CONDITION:
                raise
            found = [right("note", "")]  # "on the side when ‖w⊥ + t v⊥‖ = r": a condition
        findings += found
    findings += word_claims(line, roles, number, state)
    state.keep_coordinates(line, number)  # for the answer's point
    return findings


def _unit_normal(part: Chain, line: Line, state: State) -> list[Finding] | None:
    """A vector the words call the unit normal must be one: on a sphere, P − C is n but not
    the unit normal (the catalogue's not-unit slip, as the answer checker marks it)."""
    span = part.members[-1]
    value = evaluate(line, span, state)[0]
    if state.facts.sphere is None or not isinstance(value, Vec3):
        return None
    if may_be_unit(value, places_of(line, span)):
        return None
    expect = E.normal(state)
    units = tuple(v for v in expect.true if isinstance(v, Vec3) and may_be_unit(v, ()))
    return check_member(replace(expect, true=units, own=(), multiples=""), line, span, state)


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
        run = t_chains[id(part)]
        if part is run[0] and _is_t_values(part):  # y = 10: 3 + t = 10, t = 7: after its equation
            findings += judge_t(run, line, number, state)
        elif part is run[0]:  # t − 2 = 1 or t − 2 = −1: one equation
            findings += judge_either(run, line, number, state)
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
            span = part.members[0]
            state.claims.append(
                (role, Stated(value, number, span.text, (), written_of(line, span, value)))
            )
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


def _either_runs(line: Line, state: State) -> list[list[Chain]]:
    """The runs of two or more equations in t joined by 'or' (``t − 2 = 1 or t − 2 = −1``):
    equations any of which may hold, judged as one."""
    runs: list[list[Chain]] = [[]]
    joined = False
    for part in line.parts:
        if not isinstance(part, Chain):
            joined = bool(runs[-1]) and part.words == ("or",)
            if not joined:
                runs.append([])
            continue
        equation = part.label is None and not part.continued and part.relation is None
        try:
            equation = equation and len(part.members) == 2 and _in_t(part, line, state)
        except RaysolveError:
            equation = False  # judged, and said, where it stands
        if equation and (joined or not runs[-1]):
            runs[-1].append(part)
        else:
            runs.append([part] if equation else [])
        joined = False
    return [run for run in runs if len(run) > 1]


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
    names = {tok.text for span in chain.members for tok in tokens[span.start : span.end]}
    names &= {tok.text for tok in tokens if tok.kind == "name"}
    true = state.facts.equation
    cancelled = true is not None and not true.free_symbols  # the ray's equation has no t
    cancelled = cancelled or bool(flat_faces(state.facts))  # a box face it runs parallel to
    cancelled = cancelled and (state.equation is not None or not names)  # 1 = 0, not n·v = 0
    return T in found or "t" in names or (cancelled and not found and len(chain.members) == 2)
