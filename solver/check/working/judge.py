"""A whole working, line by line: read each line, judge its maths and its words against the
facts and the student's own earlier lines, and give it a verdict (follows, wrong, unread, note)."""

from __future__ import annotations

import sympy as sp

from ...core.exact import T
from ...core.results import Solution
from ...core.vector import Vec3
from ...errors import LimitError, RaysolveError
from ...parse import MAX_LENGTH
from ..rules import DIGITS, Rules
from .chains import evaluate, judge_chain, symbols
from .claims import assign_roles, role_findings, word_claims
from .equations import judge_equation, judge_t
from .facts import facts_of
from .findings import Finding, LineCheck, right
from .numbers import RULES
from .read import Chain, Line, read_line
from .state import State

MAX_LINES = 200
X, Y, Z = (sp.Symbol(a, real=True) for a in "xyz")


def judge_lines(
    solution: Solution, text: str, rules: Rules = DIGITS
) -> tuple[tuple[LineCheck, ...], State]:
    """Every non-blank line of ``text`` judged in order (numbered from 1, blank lines counted)."""
    lines = text.splitlines()
    if len([ln for ln in lines if ln.strip()]) > MAX_LINES:
        raise LimitError(
            f"the working has more than {MAX_LINES} lines: raysolve checks at most that"
        )
    state = State(facts_of(solution), rules=rules)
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
    if len(raw) > MAX_LENGTH:
        return LineCheck(
            number,
            raw,
            "unread",
            (
                Finding(
                    False, "unread", {"message": f"the line is longer than {MAX_LENGTH} characters"}
                ),
            ),
        )
    try:
        line = read_line(raw)
        findings = _findings(line, number, state)
    except RaysolveError as err:
        return LineCheck(number, raw, "unread", (Finding(False, "unread", {"message": str(err)}),))
    except (ValueError, TypeError, ZeroDivisionError) as err:  # sympy refusing a value
        message = f"this line cannot be worked out ({type(err).__name__})"
        return LineCheck(number, raw, "unread", (Finding(False, "unread", {"message": message}),))
    judged = [f for f in findings if f.key != "note"]
    if not judged:
        return LineCheck(number, raw, "note", (right("note", ""),))
    verdict = "follows" if all(f.ok for f in judged) else "wrong"
    return LineCheck(number, raw, verdict, tuple(judged))


def _findings(line: Line, number: int, state: State) -> list[Finding]:
    roles = assign_roles(line)
    findings: list[Finding] = []
    t_chains = [c for c in line.chains if _is_t_values(c)]
    if t_chains:
        findings += judge_t(t_chains, line, number, state)
        state.last = None
    for i, part in enumerate(line.parts):
        if not isinstance(part, Chain) or part in t_chains:
            continue
        split = _coordinate_equation(part, line, state)
        if split is not None:  # x = 8 − t = 5: the ray's x, then an equation for its face
            findings += judge_chain(split[0], line, number, state, "")
            findings += judge_equation(split[1], line, number, state)
            state.last = None
            continue
        if not part.continued and part.label is None and _in_t(part, line, state):
            findings += judge_equation(part, line, number, state)
            state.last = None  # an equation is not carried on by a line that starts with '='
            continue
        role = roles.get(i, "")
        findings += judge_chain(part, line, number, state, role)
        if role and part.label is not None:
            findings += role_findings(part, role, line, number, state)
        elif role and part.label is None and len(part.members) == 1:
            value = evaluate(line, part.members[0], state)[0]
            if isinstance(value, Vec3):
                from .state import Stated

                state.claims.append((role, Stated(value, number, part.members[0].text)))
    findings += word_claims(line, roles, number, state)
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


def _is_t_values(chain: Chain) -> bool:
    return chain.label is not None and chain.label.name == "t" and not chain.continued


def _in_t(chain: Chain, line: Line, state: State) -> bool:
    """An equation whose sides are in t only (not x, y, z)."""
    if len(chain.members) < 2:
        return False
    found = set()
    for span in chain.members:
        found |= symbols(evaluate(line, span, state))
    return T in found and not found & {X, Y, Z}
