"""Reading one line of a working: which parts are maths and which are words, and each maths part
as a chain ``head = member = member …``, read by the problem parser (never evaluated as text).

Reading is in two stages, as pbrt intersects before it shades: :func:`read_line` finds the
structure once (token spans, labels such as ``P(3) =`` or ``n =``, runs of words), and
:meth:`Line.values` reads a span into sympy values with the names bound to the values in force at
that line, through :class:`~.names.WorkParser`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

import sympy as sp

from ...core.vector import Vec3
from ...errors import ParseError, RaysolveError
from .. import VARIABLES, Token, tokenize
from .. import values as V
from ..letters import writes_basis
from ..values import Term, Value
from .names import (
    _COMPONENT,
    DERIVED,
    SCALARS,
    T_ENTRY,
    T_EXIT,
    T_NAMED,
    VECTORS,
    WorkParser,
    canon,
    is_math_name,
)
from .text import BarError, phrase, prepare

__all__ = ["Chain", "Label", "Line", "Span", "Words", "read_line"]


# ----- the structure of a line -------------------------------------------------------------------


@dataclass(frozen=True)
class Span:
    """Tokens [start, end) of the line, and the text they came from."""

    start: int
    end: int
    text: str
    column: int


@dataclass(frozen=True)
class Label:
    """The name a chain gives a value to: ``t``, ``n``, ``P`` or ``P(3)`` (``arg`` is the 3)."""

    name: str
    arg: Span | None = None


@dataclass(frozen=True)
class Chain:
    """``head = m1 = m2 …``: ``label`` when the head names a value, else the head is
    ``members[0]``; ``continued`` when the line starts with '=' (the last line's chain goes on)."""

    members: tuple[Span, ...]
    label: Label | None = None
    continued: bool = False
    relation: tuple[str, Span] | None = None  # a trailing "> 0", as in n·v = 3 > 0
    more: tuple[tuple[str, Span], ...] = ()  # the relations after it: 0 ≤ 3 ≤ 4
    clause: int = 0  # which clause of its sentence (split at ':', ';' and brackets of words)

    @property
    def text(self) -> str:
        return " = ".join(m.text for m in self.members)


@dataclass(frozen=True)
class Words:
    """A run of words (lower-cased), such as 'so it hits from behind'."""

    words: tuple[str, ...]
    column: int
    clause: int = 0


Part = Chain | Words


@dataclass
class Line:
    """A read line: its parts in order, and a parser per reading (two when it has ±)."""

    text: str
    parts: tuple[Part, ...]
    parsers: tuple[WorkParser, ...]

    @property
    def chains(self) -> list[Chain]:
        return [p for p in self.parts if isinstance(p, Chain)]

    @property
    def words(self) -> list[str]:
        return [w for p in self.parts if isinstance(p, Words) for w in p.words]

    @property
    def has_pm(self) -> bool:
        return len(self.parsers) > 1

    def values(
        self, span: Span, env: Mapping[str, Value], quantities: Mapping[sp.Expr, sp.Expr]
    ) -> tuple[sp.Expr | Vec3, ...]:
        """The value(s) of a span with names bound by ``env``: two for a span with ±."""
        out: list[sp.Expr | Vec3] = []
        for p in self.parsers:
            p.env, p.quantities, p.symbolic = env, quantities, False
            with V.sympy_guard():
                value = V.unwrap(p.span(span.start, span.end))
            if value not in out:
                out.append(value)
        return tuple(out)

    def formula(self, span: Span) -> sp.Expr | None:
        """The span with every name a symbol (R = 2(n·L)n − L → 2·L·n² − L), or None when it
        mixes names with written-out vectors (those are read by value instead)."""
        p = self.parsers[0]
        p.env, p.quantities, p.symbolic = {}, {}, True
        try:
            with V.sympy_guard():
                value = p.span(span.start, span.end)
        except RaysolveError:
            return None
        finally:
            p.symbolic = False
        return value.expr if isinstance(value, Term) else None


def read_line(raw: str) -> Line:
    """The structure of one line; raises ParseError for a line that cannot be read."""
    try:
        prepared = prepare(raw)
    except BarError as err:
        raise ParseError(phrase("lone-bar"), raw, err.column, phrase("bar-hint")) from None
    tokens = tokenize(prepared.text)
    kinds = _classify(tokens, writes_basis(prepared.text))
    words = frozenset(t.text.lower() for t, k in zip(tokens, kinds, strict=True) if k == "word")
    parts = tuple(_parts(tokens, kinds, raw))
    parsers = tuple(WorkParser(text, words, prepared.norms) for text in prepared.texts)
    return Line(raw, parts, parsers)


def _classify(tokens: list[Token], basis: bool = False) -> list[str]:
    """'word', 'punct' (a comma or colon among words) or 'math' for each token; ``basis``: the
    line writes vectors with i, j, k (5/3 i − 4/3 k), which are then maths."""
    units = ("i", "j", "k") if basis else ()
    basic = ["math" if t.kind == "name" and t.text in units else _basic(t) for t in tokens]
    _prose_brackets(tokens, basic)
    for i, tok in enumerate(tokens[:-1]):  # sin(t), sqrt(2): a name touching '(' is maths,
        after = tokens[i + 1]  # so the parser says what it knows of it (point(s) is words)
        if basic[i] == "word" and after.kind == "(" and after.pos == tok.end:
            basic[i] = "math" if basic[i + 1] != "punct" else "word"
    kinds = list(basic)
    for i, tok in enumerate(tokens):
        if basic[i] != "math" or tok.kind != "name" or len(canon(tok.text)) != 1:
            continue
        before = basic[i - 1] if i else "edge"
        after = tokens[i + 1] if i + 1 < len(tokens) else None
        after_kind = basic[i + 1] if after is not None and after.kind != "end" else "edge"
        if after is not None and after.kind in (",", ";", ":") and before != "edge":
            after_kind = "edge"  # "the terms in t:", "the smallest exit t,": a word
        lone = before in ("word", "edge", "punct") and after_kind in ("word", "edge")
        article = tok.text == "a" and after_kind == "word"
        if lone or article:
            kinds[i] = "word"
    for i, tok in enumerate(tokens):  # a comma or colon between two words is punctuation
        if tok.kind in (",", ";", ":") and ((i and kinds[i - 1] == "word") or tok.kind == ":"):
            kinds[i] = "punct"
    return kinds


def _prose_brackets(tokens: list[Token], kinds: list[str]) -> None:
    """A bracket in a sentence around words or a step of its own — "(t < 0: behind the start)",
    "(‖v‖ = √3)" — is punctuation: what is inside is read as words and steps of their own."""
    opens: list[int] = []
    for k, tok in enumerate(tokens):
        if tok.kind == "(":
            opens.append(k)
        elif tok.kind == ")" and opens:
            start, depth, prose = opens.pop(), 0, False
            for j in range(start + 1, k):
                depth += {"(": 1, ")": -1}.get(tokens[j].kind, 0)
                direct = depth == 0 and tokens[j].kind in ("=", ":", ";", "rel")
                prose = prose or direct or (depth == 0 and kinds[j] == "word")
            if prose:
                kinds[start] = kinds[k] = "punct"
                if _worded(tokens, kinds, start, k):  # (n·(edge × (P − corner)) ≥ 0 for AB …)
                    for j in range(start + 1, k):
                        kinds[j] = "word" if tokens[j].kind == "name" else "punct"


def _worded(tokens: list[Token], kinds: list[str], start: int, end: int) -> bool:
    """A bracket of words with a formula in it whose terms are words (``n·(edge × (P −
    corner))``): a rule said in words, not a value (a bracket of words right after an
    operator)."""
    return any(
        tokens[j].kind == "(" and kinds[j] == "punct" and tokens[j - 1].kind == "op"
        for j in range(start + 2, end)
    )


def _basic(tok: Token) -> str:
    if tok.kind == "end":
        return "edge"
    if tok.kind == "name":
        return "math" if is_math_name(tok.text) else "word"
    if tok.kind == ":":
        return "punct"
    return "math"


def _parts(tokens: list[Token], kinds: list[str], raw: str) -> list[Part]:
    """The line's runs of words and chains, each with the number of its clause: a sentence's
    clauses end at ':' and ';' and at a bracket round words ("(this point is outside the box)")."""
    parts: list[Part] = []
    i, n, clause = 0, len(tokens) - 1, 0  # the last token is 'end'
    while i < n:
        j = i
        if kinds[i] in ("word", "punct"):
            words: list[str] = []
            start = tokens[i].pos
            while j < n and kinds[j] in ("word", "punct"):
                if kinds[j] == "word":
                    words.append(tokens[j].text.lower())
                elif tokens[j].kind in (":", ";", "(", ")"):
                    if words:
                        parts.append(Words(tuple(words), start, clause))
                    words, start, clause = [], tokens[j].end, clause + 1
                j += 1
            if words:
                parts.append(Words(tuple(words), start, clause))
        else:
            while j < n and kinds[j] == "math":
                j += 1
            parts.extend(replace(c, clause=clause) for c in _clauses(tokens, i, j, raw))
        i = j
    return parts


def _clauses(tokens: list[Token], start: int, end: int, text: str) -> list[Chain]:
    """Split a run of maths at top-level commas into chains; each chain at top-level '='."""
    out: list[Chain] = []
    for chain in _split(tokens, start, end, text):
        if out and chain.label is None and len(chain.members) == 1 and _is_t(out[-1]):
            chain = Chain(chain.members, out[-1].label)  # t = 1, 2: the 2 is a t too
        out.append(chain)
    return out


def _is_t(chain: Chain) -> bool:
    return chain.label is not None and chain.label.name == "t" and not chain.continued


def _split(tokens: list[Token], start: int, end: int, text: str) -> list[Chain]:
    out: list[Chain] = []
    depth, begin = 0, start
    for k in range(start, end + 1):
        kind = tokens[k].kind if k < end else ","
        depth += {"(": 1, ")": -1}.get(kind, 0)
        if depth == 0 and kind in (",", ";"):
            if k > begin:
                out.append(_chain(tokens, begin, k, text))
            begin = k + 1
        elif depth == 0 and k > begin + 2 and _starts_equation(tokens, k):
            out.append(_chain(tokens, begin, k, text))  # x = 1 + t y = 0: a space is enough
            begin = k
    return out


def _starts_equation(tokens: list[Token], k: int) -> bool:
    """``y =`` after a space, where the value before it has ended (as the parser reads it)."""
    tok, before = tokens[k], tokens[k - 1]
    return (
        tok.kind == "name"
        and canon(tok.text) in VARIABLES
        and tokens[k + 1].kind == "="
        and before.end < tok.pos
        and before.kind in ("num", "name", ")", "sup")
        and any(t.kind == "=" for t in tokens[:k])
    )


def _chain(tokens: list[Token], start: int, end: int, text: str) -> Chain:
    relations, depth = [], 0
    for k in range(start, end):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0 and tokens[k].kind == "rel":
            relations.append(k)
    compared = []
    for n, k in enumerate(relations):  # a ≤ b ≤ c: b after the first, c after the second
        stop = relations[n + 1] if n + 1 < len(relations) else end
        if k + 1 >= stop:
            message = phrase("relation-empty", relation=tokens[k].typed or tokens[k].text)
            raise ParseError(message, text, tokens[k].pos, phrase("hint"))
        compared.append((tokens[k].text, _span(tokens, k + 1, stop, text)))
    relation = compared[0] if compared else None
    end = relations[0] if relations else end
    cuts, depth = [], 0
    for k in range(start, end):
        depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
        if depth == 0 and tokens[k].kind == "=":
            cuts.append(k)
    continued = bool(cuts) and cuts[0] == start
    bounds = [start - 1, *cuts, end] if not continued else [*cuts, end]
    members = []
    for a, b in zip(bounds, bounds[1:], strict=False):
        if b - a <= 1:
            tok = tokens[min(b, end - 1)] if b < len(tokens) else tokens[-1]
            raise ParseError(phrase("equals-empty"), text, tok.pos, phrase("hint"))
        members.append(_span(tokens, a + 1, b, text))
    label = _label(tokens, members[0], text) if len(members) > 1 and not continued else None
    if label is not None:
        members = members[1:]
    return Chain(tuple(members), label, continued, relation, tuple(compared[1:]))


def _span(tokens: list[Token], start: int, end: int, text: str) -> Span:
    first, last = tokens[start], tokens[end - 1]
    return Span(start, end, text[first.pos : last.end], first.pos)


def _label(tokens: list[Token], head: Span, text: str) -> Label | None:
    """``t``, ``n``, ``v_z`` … alone, or ``P(…)`` / ``Q(…)``, before the first '='."""
    first = tokens[head.start]
    if first.kind != "name":
        return None
    name = canon(first.text)
    if T_NAMED.match(name) and head.end - head.start == 1:  # t₁ = 2: a value of t, named;
        return Label(name if name in T_ENTRY | T_EXIT else "t")  # t_in = 5: the entry's t
    labelled = name in VECTORS or name in SCALARS or name in DERIVED or name in VARIABLES
    labelled = labelled or _COMPONENT.match(name)
    if not labelled:
        return None
    if head.end - head.start == 1:
        return Label(name)
    if (
        name in ("P", "Q")
        and tokens[head.start + 1].kind == "("
        and tokens[head.end - 1].kind == ")"
    ):
        depth = 0
        for k in range(head.start + 1, head.end):
            depth += {"(": 1, ")": -1}.get(tokens[k].kind, 0)
            if depth == 0 and k != head.end - 1:
                return None  # P(1)(2): not one bracket
        if head.end - 1 <= head.start + 2:
            return None
        return Label(name, _span(tokens, head.start + 2, head.end - 1, text))
    return None
